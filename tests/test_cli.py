"""The lgc-jax console script: `correct` on an ASL file and on plain CSVs (with the rate warning), a one-line error
with exit code 2 for every bad input, the subcommands that reach the experiments, and the lazy research API.

Most cases call ``cli.main(argv)`` in this process (the console script's JAX start costs seconds); one test runs
the installed script for real."""

import dataclasses
import os
import shutil
import subprocess
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from fixtures_runs import random_weights, write_run
from scipy.spatial.transform import Rotation

import lgc_jax
from lgc_jax import cli, data, pretrained, stream, trajectory
from lgc_jax.config import ExperimentConfig
from lgc_jax.data import imu_log

SAMPLES = 1200
Q0 = "0.9,0.1,-0.3,0.2"  # not normalised: the tool normalises it


@pytest.fixture(scope="module")
def seq(data_dir):
    return data.load_npz(data_dir / "euroc" / "MH_04_difficult.npz").slice(0, SAMPLES)


@pytest.fixture(scope="module")
def run_dir(seq, tmp_path_factory):
    cfg = ExperimentConfig()  # faithful, trained on EuRoC (200 Hz)
    weights = random_weights(cfg.model, seq.imu, seed=1)
    return write_run(tmp_path_factory.mktemp("run") / "run", cfg, weights, seq.imu)


@pytest.fixture(scope="module")
def expected(seq, run_dir):
    cfg, weights = lgc_jax.load_run(run_dir)
    return np.asarray(stream.batch_rates(cfg.model, *weights, seq.imu))


@pytest.fixture(scope="module")
def asl_dir(seq, tmp_path_factory):
    folder = tmp_path_factory.mktemp("asl") / "MH_04_difficult"
    data.write_asl(seq, folder, "euroc")
    return folder


def write_plain(path: Path, seq, header: str, time_text) -> Path:
    """A CSV with the columns of ``header`` (a temperature, time, acc, gyro: not the ASL order)."""
    rows = [f"21.5,{t}," + ",".join(f"{v:.9g}" for v in (*a, *g)) for t, a, g in zip(time_text, seq.acc, seq.gyro)]
    path.write_text(header + "\n" + "\n".join(rows) + "\n")
    return path


def seconds(seq, scale: float = 1.0):
    return [f"{t * scale:.9f}" for t in seq.t]


def correct(capsys, *argv) -> tuple[int, str, str]:
    rc = cli.main(["correct", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


def read_output(path: Path) -> tuple[list[str], list[str], np.ndarray]:
    lines = path.read_text().splitlines()
    cells = [line.split(",") for line in lines[1:]]
    return lines[0].split(","), [c[0] for c in cells], np.array([c[1:] for c in cells], np.float64)


def test_correct_an_asl_file_with_its_attitude(capsys, seq, run_dir, asl_dir, expected, tmp_path):
    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    rc, out, err = correct(capsys, imu_csv, "--weights", run_dir, "--out", tmp_path / "rates.csv",
                           "--integrate", tmp_path / "traj.txt", "--q0", Q0)  # fmt: skip
    assert rc == 0 and err == "", err
    assert "1200 samples" in out and "time in ns" in out and "variant faithful, trained on euroc at 200 Hz" in out
    header, times, rates = read_output(tmp_path / "rates.csv")
    assert header == ["#timestamp [ns]", "w_RS_S_x [rad s^-1]", "w_RS_S_y [rad s^-1]", "w_RS_S_z [rad s^-1]"]
    assert times == [line.split(",")[0] for line in imu_csv.read_text().splitlines()[1:]]  # copied as written
    np.testing.assert_allclose(rates, expected, rtol=0, atol=1e-6)

    t, p, q = trajectory.read_tum(tmp_path / "traj.txt")
    assert len(t) == SAMPLES and np.abs(t - seq.t).max() < 1e-6 and not p.any()
    # The oracle: scipy's rotations, R_{n+1} = R_n exp(w_n dt_n) from the normalised q0.
    rot = Rotation.from_quat([float(v) for v in Q0.split(",")], scalar_first=True)  # normalises
    steps = Rotation.from_rotvec(rates[:-1] * np.diff(seq.t)[:, None])
    for n in range(SAMPLES - 1):
        rot = rot * steps[n]
    q0 = np.array([float(v) for v in Q0.split(",")])
    np.testing.assert_allclose(q[0], q0 / np.linalg.norm(q0), atol=1e-9)
    assert (rot.inv() * Rotation.from_quat(q[-1], scalar_first=True)).magnitude() < 1e-6

    # The folder holding mav0/ is the same log.
    rc, _, _ = correct(capsys, asl_dir, "--weights", run_dir, "--out", tmp_path / "again.csv")
    assert rc == 0 and (tmp_path / "again.csv").read_text() == (tmp_path / "rates.csv").read_text()


@pytest.mark.parametrize(
    "header, stamps, stated",
    [
        ("temp,t,ax,ay,az,gx,gy,gz", "s", "in s (detected from the median step 0.00499"),
        ("Temp [C],Time_ns,acc_x,acc_y,acc_z,gyro_x,gyro_y,gyro_z", "ns", "in ns (named in the header)"),
        ("temp,timestamp,a_RS_S_x,a_RS_S_y,a_RS_S_z,wx,wy,wz", "ns", "in ns (detected from the median step 4.99"),
    ],
)  # fmt: skip
def test_correct_a_plain_csv(capsys, seq, run_dir, expected, tmp_path, header, stamps, stated):
    text = seconds(seq) if stamps == "s" else [str(n) for n in np.round(seq.t * 1e9).astype(np.int64)]
    log = write_plain(tmp_path / "log.csv", seq, header, text)
    rc, out, err = correct(capsys, log, "--weights", run_dir, "--out", tmp_path / "out" / "rates.csv")
    assert rc == 0 and err == "", err
    assert stated in out and "channels from columns [6, 7, 8, 3, 4, 5]" in out
    head, times, rates = read_output(tmp_path / "out" / "rates.csv")
    assert head[0] == header.split(",")[1] and times == text
    np.testing.assert_allclose(rates, expected, rtol=0, atol=1e-6)


def test_plain_csv_read_fast_and_checked_alike(seq, tmp_path):
    """numpy's C reader and the cell-by-cell one give the same log (blank lines and spaces about cells included)."""
    log = write_plain(tmp_path / "log.csv", seq, "temp,t,ax,ay,az,gx,gy,gz", seconds(seq))
    lines = log.read_text().splitlines()
    lines[3], lines[40] = lines[3].replace(",", " , "), ""
    header = [f.strip() for f in lines[0].split(",")]
    cols, _ = imu_log._columns(header, "log")
    order = [cols[r] for r in ("time",) + imu_log.CHANNELS]
    fast, checked = imu_log._numbers(lines, len(header), order), imu_log._numbers_checked(lines, header, order, "log")
    for a, b in zip(fast, checked, strict=True):
        np.testing.assert_array_equal(a, b)
    assert fast[0][39] == 42 and fast[1][2] == seconds(seq)[2]  # line numbers skip the blank line 41
    lines[9] = lines[9].replace("21.5", "warm")  # an unused column the checked reader accepts: the fast one declines
    assert imu_log._numbers(lines, len(header), order) is None


def test_a_different_rate_is_resampled_or_warned_about(capsys, seq, run_dir, tmp_path):
    log = write_plain(tmp_path / "slow.csv", seq, "temp,t,ax,ay,az,gx,gy,gz", seconds(seq, 1.05))
    rc, out, err = correct(capsys, log, "--weights", run_dir, "--out", tmp_path / "rates.csv")
    assert rc == 0 and "correcting 1200 samples, resampled to 200 Hz and back" in out
    assert len(read_output(tmp_path / "rates.csv")[1]) == SAMPLES  # at the log's own times
    (line,) = err.splitlines()  # the rate is warned about in every path, resampled or not
    assert line.startswith(f"warning: {log}: sample rate 190.4") and "-4.8% from the 200.00 Hz of the euroc IMU" in line
    for path in (["--no-resample"], ["--no-network"]):
        rc, _, err = correct(capsys, log, "--weights", run_dir, "--out", tmp_path / "rates.csv", *path)
        assert rc == 0 and (tmp_path / "rates.csv").is_file()
        (line,) = err.splitlines()
        assert line.startswith(f"warning: {log}: sample rate 190.4") and "-4.8%" in line, path


def _edited(path: Path, edit) -> Path:
    lines = path.read_text().splitlines()
    if edit is not None:
        edit(lines)
    path.write_text("".join(line + "\n" for line in lines))
    return path


def plain(edit=None, scale=1.0):
    """The input maker of a plain CSV of the test slice (times scaled by ``scale``) with ``edit(lines)`` applied."""
    return lambda seq, d: _edited(write_plain(d / "log.csv", seq, "temp,t,ax,ay,az,gx,gy,gz", seconds(seq, scale)), edit)


def asl(edit):
    def make(seq, d):
        data.write_asl(seq, d, "euroc")
        return _edited(d / "mav0" / "imu0" / "data.csv", edit)

    return make


def npz(folder="", drop=None, scale=1.0):
    def make(seq, d):
        arrays = {"t": seq.t * scale, "gyro": seq.gyro, "acc": seq.acc, "q_gt": seq.q_gt_wxyz, "p_gt": seq.p_gt,
                  "v_gt": seq.v_gt, "gt_valid": seq.gt_valid}  # fmt: skip
        arrays.pop(drop, None)
        (d / folder).mkdir(exist_ok=True)
        np.savez(d / folder / "log.npz", **arrays)
        return d / folder / "log.npz"

    return make


def cell(row: int, column: int, value: str):
    def edit(lines):
        cells = lines[row].split(",")
        cells[column] = value
        lines[row] = ",".join(cells)

    return edit


def swap_times(column: int):
    """Swaps the times of data rows 99 and 100 (file lines 101 and 102)."""

    def edit(lines):
        a, b = lines[100].split(",")[column], lines[101].split(",")[column]
        cell(100, column, b)(lines)
        cell(101, column, a)(lines)

    return edit


# case -> (makes the input from (seq, tmp_path), more arguments, what the message says)
BAD_INPUTS = {
    "missing file": (lambda seq, d: d / "nowhere.csv", [], "no such file"),
    "empty file": (plain(list.clear), [], "empty file"),
    "missing header": (plain(lambda ls: ls.pop(0)), [], "missing header"),
    "wrong header": (plain(cell(0, 7, "gq")), [], "no column for gyro z"),
    "duplicate column": (plain(cell(0, 0, "gz")), [], "columns 1 and 8 are both gyro z"),
    "unknown time unit": (plain(cell(0, 1, "t [min]")), [], "time unit 'min'"),
    "gyro in degrees": (plain(cell(0, 5, "gx [deg/s]")), [], "the gyro is in deg/s; give rad/s"),
    "ASL wrong header": (asl(cell(0, 0, "#timestamp [ns] x")), [], "no column for time"),
    "short row": (plain(lambda ls: ls.__setitem__(5, "1,2,3")), [], "line 6: 3 fields, the header has 8"),
    "non-numeric field": (plain(cell(9, 6, "abc")), [], "line 10, column 7 (gy): 'abc' is not a finite number"),
    "NaN field": (plain(cell(9, 3, "nan")), [], "line 10, column 4 (ay): 'nan' is not a finite number"),
    "ASL non-numeric field": (asl(cell(3, 2, "x")), [], "line 4, column 3 (w_RS_S_y): 'x' is not a finite number"),
    "non-increasing time": (plain(swap_times(1)), [], "line 102: time"),
    "ASL non-increasing time": (asl(swap_times(0)), [], "line 102: timestamp"),
    "wrong sample rate": (plain(scale=10.0), [], "sample rate 20.00 Hz is more than a factor 8 from the 200 Hz"),
    "wrong sample rate, not resampled": (plain(scale=2.5), ["--no-resample"], "factor 2 from the 200 Hz the weights were trained at (euroc); try --resample"),
    "wrong sample rate of an EuRoC npz": (npz("euroc", scale=1.5), [], "sample rate 133.33 Hz is far from"),
    "npz lacking a key": (npz(drop="q_gt"), [], "missing key(s) ['q_gt']"),
    "zero-norm quaternion": (plain(), ["--q0", "0,0,0,0"], "--q0 '0,0,0,0': zero-norm quaternion"),
    "three-number quaternion": (plain(), ["--q0", "1,0,0"], "--q0 '1,0,0': expected 4 finite numbers"),
    "no such run": (plain(), ["--weights", "nowhere"], "--weights nowhere: neither generic, shipped weights"),
    "not a run": (plain(), ["--weights", "."], "is not a training run directory (no config.yaml)"),
}


@pytest.mark.parametrize("case", list(BAD_INPUTS))
def test_bad_input_is_one_line_error(capsys, seq, run_dir, tmp_path, case):
    make, more, says = BAD_INPUTS[case]
    path = make(seq, tmp_path)
    weights = [] if "--weights" in more else ["--weights", run_dir]
    rc, _, err = correct(capsys, path, *weights, "--out", tmp_path / "rates.csv", *more)
    assert rc == 2
    (line,) = err.splitlines()
    assert line.startswith("error: ") and says in line, line
    assert more or str(path) in line  # the message names the file
    assert not (tmp_path / "rates.csv").exists()


def test_unknown_weights_are_refused_before_the_log_is_read(capsys, seq, tmp_path):
    log = plain()(seq, tmp_path)
    rc, _, err = correct(capsys, log, "--weights", "tumvi-best", "--out", tmp_path / "rates.csv")
    assert rc == 2 and err.startswith("error: --weights tumvi-best: neither generic") and len(err.splitlines()) == 1
    assert "euroc, euroc-faithful, tumvi, tumvi-control, tumvi-faithful" in err and not (tmp_path / "rates.csv").exists()


@pytest.mark.parametrize(
    "argv, says",
    [
        (["--help"], "correct"),
        (["correct", "--help"], "--q0 W,X,Y,Z"),
        (["correct", "--help"], "--resample, --no-resample"),
        (["evaluate", "--help"], "--extra-run NAME=RUN_DIR"),
        (["evaluate", "--help"], "usage: lgc-jax evaluate"),
        (["train", "--help"], "--resume"),
        (["train", "--help"], "usage: lgc-jax train"),
        (["download", "--help"], "--from PATH"),
        (["download", "--help"], "usage: lgc-jax download"),
    ],
)
def test_help_explains_each_command(capsys, argv, says):
    with pytest.raises(SystemExit) as exit_:
        cli.main(argv)
    assert exit_.value.code == 0 and says in capsys.readouterr().out


def test_usage_errors(capsys):
    for argv in ([], ["bogus"], ["correct", "log.csv"], ["dataset"]):
        with pytest.raises(SystemExit) as exit_:
            cli.main(argv)
        assert exit_.value.code == 2, argv
    capsys.readouterr()
    assert cli.main(["train", "kitti"]) == 2  # neither shipped nor a dataset folder
    assert "kitti: neither a shipped dataset (euroc, tumvi) nor a folder holding a dataset.yaml" in capsys.readouterr().err
    assert cli.main(["train"]) == 2
    assert "name the dataset" in capsys.readouterr().err


def test_subcommands_reach_the_experiments(capsys, tmp_path):
    assert cli.main(["evaluate", "--run", str(tmp_path / "no_run"), "--out", str(tmp_path / "eval")]) == 2
    assert "no_run is not a training run directory" in capsys.readouterr().err
    assert cli.main(["train", "euroc", "--config", str(tmp_path / "none.yaml")]) == 2
    assert "config file not found" in capsys.readouterr().err
    assert cli.main(["download", "--dataset", "euroc", "--dest", str(tmp_path), "--from", str(tmp_path / "none")]) == 2
    assert "none" in capsys.readouterr().err


def test_console_script(seq, run_dir, tmp_path):
    script = shutil.which("lgc-jax", path=f"{Path(sys.executable).parent}{os.pathsep}{os.environ.get('PATH', '')}")
    if script is None:
        pytest.skip("the console script is not installed (pip install -e .)")
    log = write_plain(tmp_path / "log.csv", seq, "temp,t,ax,ay,az,gx,gy,gz", seconds(seq))
    argv = [script, "correct", log, "--weights", run_dir, "--out", tmp_path / "rates.csv", "--integrate", tmp_path / "t.txt"]
    proc = subprocess.run(list(map(str, argv)), cwd=tmp_path, capture_output=True, text=True, timeout=120, check=False)
    assert proc.returncode == 0, proc.stderr
    assert [line.split()[0] for line in proc.stdout.splitlines() if not line.startswith(" ")] == [
        "reading", "loading", "correcting", "wrote", "wrote"]  # fmt: skip
    assert len(trajectory.read_tum(tmp_path / "t.txt")[0]) == SAMPLES


def test_import_is_cheap_and_the_api_resolves():
    code = "import sys, lgc_jax; assert 'jax' not in sys.modules, 'import lgc_jax started JAX'"
    subprocess.run([sys.executable, "-c", code], check=True, timeout=60)
    for name in lgc_jax.__all__:
        assert getattr(lgc_jax, name) is not None, name
    assert lgc_jax.Streamer is stream.Streamer and lgc_jax.read_imu_log is imu_log.read
    assert lgc_jax.block_increments.__doc__ and "jax" in sys.modules
    with pytest.raises(AttributeError):
        lgc_jax.not_a_name  # noqa: B018


def test_shipped_networks_apply_their_bias_estimator_on_request(capsys, seq, asl_dir, run_dir, tmp_path):
    """--weights euroc-faithful: the network alone by default; --bias online / offline add the estimator refit on
    its output, against the library called directly on the network's rates; a run with no bias.yaml refuses them."""
    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    outputs = {}
    for mode in ("none", "online", "offline"):
        rc, _, err = correct(capsys, imu_csv, "--weights", "euroc-faithful", "--bias", mode, "--out", tmp_path / f"{mode}.csv")
        assert rc == 0, err
        outputs[mode] = read_output(tmp_path / f"{mode}.csv")[2]
    rc, _, _ = correct(capsys, imu_csv, "--weights", "euroc-faithful", "--out", tmp_path / "default.csv")
    np.testing.assert_array_equal(read_output(tmp_path / "default.csv")[2], outputs["none"])
    estimator = pretrained.load_estimator("euroc-faithful")
    dt = np.diff(seq.t)
    dt = np.append(dt, dt[-1])
    acc = seq.acc.astype(np.float64)
    online = estimator.online_rates(outputs["none"], acc, dt)
    offline = estimator.offline_rates(outputs["none"], np.concatenate([acc, acc[-1:]]), dt)
    np.testing.assert_allclose(outputs["online"], online, rtol=0, atol=1e-8)  # the CSV's 9 digits
    np.testing.assert_allclose(outputs["offline"], offline, rtol=0, atol=1e-8)
    assert np.abs(outputs["online"] - outputs["none"]).max() > 1e-5  # the filter moved the bias
    rc, _, err = correct(capsys, imu_csv, "--weights", run_dir, "--bias", "online", "--out", tmp_path / "x.csv")
    assert rc == 2 and "carry no bias estimator" in err and not (tmp_path / "x.csv").exists()


def test_shipped_estimator_alone_is_the_raw_gyro_and_its_attitude_filter(capsys, asl_dir, tmp_path):
    """--weights euroc ships no network (none beat the raw gyro on validation): by default it is exactly
    --weights euroc-faithful --no-network --bias attitude, and --bias none is refused."""
    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--out", tmp_path / "shipped.csv")
    assert rc == 0, err
    rc, out, err = correct(capsys, imu_csv, "--weights", "euroc-faithful", "--no-network", "--out", tmp_path / "raw.csv")
    assert rc == 0 and "bias estimator (attitude)" in out, err
    np.testing.assert_array_equal(read_output(tmp_path / "shipped.csv")[2], read_output(tmp_path / "raw.csv")[2])
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--bias", "none", "--out", tmp_path / "n.csv")
    assert rc == 2 and "a bias estimator alone" in err and not (tmp_path / "n.csv").exists()


def test_each_shipped_name_defaults_to_what_validation_chose():
    """(dataset, network, default --bias) from the shipped files (what won on held-out training sequences):
    euroc its estimator alone, attitude form; tumvi the network started as the identity followed by the attitude
    filter refit to it (session 33); tumvi-control that network alone; --no-network the raw gyro and the attitude
    form, which both datasets' estimators have; the paper's networks alone."""
    assert cli._weights_source("euroc", True) == ("euroc", False, "attitude")
    assert cli._weights_source("tumvi", True) == ("tumvi", True, "attitude")
    assert cli._weights_source("tumvi-control", True) == ("tumvi", True, "none")
    for name in ("euroc", "tumvi", "tumvi-control", "euroc-faithful"):
        assert cli._weights_source(name, False)[1:] == (False, "attitude"), name
    assert cli._weights_source("tumvi-faithful", True) == ("tumvi", True, "none")


def test_no_network_is_the_raw_gyro_and_the_datasets_estimator(capsys, seq, asl_dir, tmp_path):
    from lgc_jax import bias

    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    estimator = bias.load_estimator("euroc")
    dt = np.diff(seq.t)
    dt = np.append(dt, dt[-1])
    acc, gyro = seq.acc.astype(np.float64), seq.gyro.astype(np.float64)
    expected = {"offline": estimator.offline_rates(gyro, np.concatenate([acc, acc[-1:]]), dt),
                "smoother": estimator.smoother_rates(gyro, acc, dt)}
    for mode, rates in expected.items():
        rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", mode, "--out", tmp_path / "o.csv")
        assert rc == 0, err
        np.testing.assert_allclose(read_output(tmp_path / "o.csv")[2], rates, rtol=0, atol=1e-8)
    assert np.abs(expected["offline"] - expected["smoother"]).max() > 1e-6  # two different estimates
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "none", "--out", tmp_path / "n.csv")
    assert rc == 2 and "--no-network --bias none" in err and not (tmp_path / "n.csv").exists()
    # --estimator: another estimator's YAML instead (here the dataset's with another prior)
    other = dataclasses.replace(estimator, prior=(0.0, 0.02, 0.08))
    bias.write_estimator(other, tmp_path / "other.yaml", "a test estimator")
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "offline", "--estimator",
                         tmp_path / "other.yaml", "--out", tmp_path / "e.csv")
    assert rc == 0, err
    wanted = other.offline_rates(gyro, np.concatenate([acc, acc[-1:]]), dt)
    np.testing.assert_allclose(read_output(tmp_path / "e.csv")[2], wanted, rtol=0, atol=1e-8)
    assert np.abs(wanted - expected["offline"]).max() > 1e-6
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--bias", "none", "--estimator", tmp_path / "other.yaml",
                         "--out", tmp_path / "x.csv")
    assert rc == 2 and "with --bias none" in err
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--estimator", tmp_path / "none.yaml", "--out", tmp_path / "x.csv")
    assert rc == 2 and "none.yaml" in err


def test_attitude_form_starts_where_its_rates_are_integrated_from(capsys, seq, asl_dir, tmp_path):
    """``--bias attitude``: the steered filter's rates, started at ``--q0`` when given, else at the first
    sample's accelerometer tilt, which ``--integrate`` then starts from too; an estimator with no attitude
    section is refused by name."""
    from lgc_jax import bias, so3
    from lgc_jax.research import tuning

    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    base = bias.load_estimator("euroc")
    steered = tuning.with_forms(base, {"attitude": base.online})
    bias.write_estimator(steered, tmp_path / "steered.yaml", "a test estimator")
    bias.write_estimator(tuning.with_forms(base, {"attitude": None}), tmp_path / "plain.yaml", "a test estimator")
    dt = np.diff(seq.t)
    dt = np.append(dt, dt[-1])
    acc, gyro = seq.acc.astype(np.float64), seq.gyro.astype(np.float64)
    with jax.enable_x64(True):
        tilt = np.asarray(bias.tilt_from_acc(jnp.asarray(acc[0])))
        q0 = np.array([float(v) for v in Q0.split(",")])
        given = np.asarray(so3.quat_to_matrix_wxyz(jnp.asarray(q0 / np.linalg.norm(q0))))
    for extra, rot0 in (([], tilt), (["--q0", Q0], given)):
        rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "attitude", "--estimator",
                               tmp_path / "steered.yaml", "--out", tmp_path / "a.csv", "--integrate", tmp_path / "a.txt", *extra)
        assert rc == 0, err
        np.testing.assert_allclose(read_output(tmp_path / "a.csv")[2], steered.attitude_rates(gyro, acc, dt, rot0), rtol=0, atol=1e-8)
        q_first = trajectory.read_tum(tmp_path / "a.txt")[2][0]
        with jax.enable_x64(True):
            np.testing.assert_allclose(np.asarray(so3.quat_to_matrix_wxyz(jnp.asarray(q_first))), rot0, atol=1e-6)
    assert np.abs(read_output(tmp_path / "a.csv")[2] - steered.online_rates(gyro, acc, dt)).max() > 1e-5  # steered
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "attitude", "--estimator",
                         tmp_path / "plain.yaml", "--out", tmp_path / "p.csv")
    assert rc == 2 and "plain.yaml has no attitude form" in err and not (tmp_path / "p.csv").exists()


def test_composite_form_from_the_first_tilt_and_refused_where_not_set(capsys, seq, asl_dir, tmp_path):
    """``--bias composite``: the estimator's composite rates (the smoother's heading, the attitude form's tilt),
    integrated from the first sample's accelerometer tilt; an estimator without ``composite: true`` is refused by
    name and writes nothing."""
    from lgc_jax import bias
    from lgc_jax.research import tuning

    imu_csv = asl_dir / "mav0" / "imu0" / "data.csv"
    base = tuning.with_forms(bias.load_estimator("euroc"), {"attitude": bias.load_estimator("euroc").online})
    bias.write_estimator(dataclasses.replace(base, composite=True), tmp_path / "composite.yaml", "a test estimator")
    bias.write_estimator(base, tmp_path / "plain.yaml", "a test estimator")
    dt = np.diff(seq.t)
    dt = np.append(dt, dt[-1])
    acc, gyro = seq.acc.astype(np.float64), seq.gyro.astype(np.float64)
    with jax.enable_x64(True):
        tilt = np.asarray(bias.tilt_from_acc(jnp.asarray(acc[0])))
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "composite", "--estimator",
                         tmp_path / "composite.yaml", "--out", tmp_path / "c.csv")
    assert rc == 0, err
    expected = dataclasses.replace(base, composite=True).composite_rates(gyro, np.concatenate([acc, acc[-1:]]), dt, tilt)
    np.testing.assert_allclose(read_output(tmp_path / "c.csv")[2], expected, rtol=0, atol=1e-8)
    rc, _, err = correct(capsys, imu_csv, "--weights", "euroc", "--no-network", "--bias", "composite", "--estimator",
                         tmp_path / "plain.yaml", "--out", tmp_path / "p.csv")
    assert rc == 2 and "plain.yaml has no composite form" in err and not (tmp_path / "p.csv").exists()
