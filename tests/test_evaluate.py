"""Evaluation: raw-gyro AOE of SPEC.md section 5 through evaluate's path, ground-truth rates score zero, the
baselines' ordering, the TUM writer, shipped-weights export / load, and the CLI end to end on a random model."""

import dataclasses
import io
import json
import os
import subprocess
import sys
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from experiments import evaluate as evaluate_cli
from lgc_jax import (
    bias,
    data,
    evaluate,
    metrics,
    model,
    pretrained,
    runs,
    so3,
    train,
    trajectory,
)
from lgc_jax import config as config_lib
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import ExperimentConfig
from lgc_jax.research import reproduce

# SPEC.md section 5, with the tolerances of tests/test_integrate.py (room2 measures 2.758 against 2.70).
RAW_AOE_DEG = {
    "MH_02_easy": (123.05, 0.05),
    "MH_04_difficult": (130.33, 0.05),
    "V1_01_easy": (114.10, 0.05),
    "V2_02_medium": (116.92, 0.05),
    "V1_03_difficult": (120.14, 0.05),
    "room2": (2.70, 0.07),
    "room4": (1.67, 0.05),
    "room6": (0.97, 0.05),
}
# SPEC.md section 2, the published EuRoC factors.
EUROC_MEAN = [0.01734, 0.02799, 0.07248, 9.2166, -0.004154, -3.2857]
EUROC_STD = [0.3047, 0.2667, 0.2077, 1.3101, 0.6130, 0.9021]
CLI_SEQUENCE = "MH_04_difficult"  # the shortest EuRoC test sequence
REPO_ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def baselines(data_dir):
    """raw, static_bias and the ground-truth rates on every test sequence, by sequence name (no x64 fixture:
    evaluate must integrate in float64 by itself)."""
    seqs = data.load_sequences("euroc", "test", data_dir) + data.load_sequences("tumvi", "test", data_dir)
    methods = evaluate.BASELINES | {"gt": evaluate.ground_truth_rates}
    return {r.window.name: r for r in evaluate.evaluate(methods, seqs)}


@pytest.mark.parametrize("name", sorted(RAW_AOE_DEG))
def test_raw_gyro_aoe_matches_spec(baselines, name):
    expected, tolerance = RAW_AOE_DEG[name]
    result = baselines[name]
    assert (result.window.n - 1) % 32 == 0 and result.estimates["raw"].rots.dtype == np.float64
    assert result.estimates["raw"].metrics["aoe_deg"] == pytest.approx(expected, abs=tolerance)


def test_ground_truth_rates_score_zero_and_baselines_do_not(baselines):
    for name, result in baselines.items():
        gt, raw = result.estimates["gt"].metrics, result.estimates["raw"].metrics
        assert gt["aoe_deg"] < 0.01 and gt["yaw_rms_deg"] < 0.01, name
        roe_gt, roe_raw = np.array(list(gt["roe_deg"].values())), np.array(list(raw["roe_deg"].values()))
        finite = ~np.isnan(roe_gt)
        assert finite[0] and np.array_equal(finite, ~np.isnan(roe_raw)), name  # every sequence spans 7 m
        assert np.all(roe_gt[finite] < 1e-4) and np.all(roe_raw[finite] > 0.1), name
        assert raw["yaw_rms_deg"] > 0.1, name
    # The static-start bias helps where the sequence really starts at rest (its assumption): V1_01, V2_02, V1_03.
    at_rest = [name for name, r in baselines.items() if np.abs(r.estimates["gt"].rates[:400]).mean() < 0.02]
    assert sorted(at_rest) == ["V1_01_easy", "V1_03_difficult", "V2_02_medium"]
    for name in at_rest:
        ests = baselines[name].estimates
        assert ests["static_bias"].metrics["aoe_deg"] < 0.2 * ests["raw"].metrics["aoe_deg"], name


def test_evaluation_window_is_the_test_batch(baselines, data_dir):
    seq = data.load_sequences("euroc", [CLI_SEQUENCE], data_dir)[0]
    window, batch = evaluate.evaluation_window(seq), data.test_batch(seq)
    assert window.n - 1 == batch.imu.shape[1] == 19744
    np.testing.assert_array_equal(window.imu[:-1], batch.imu[0])
    np.testing.assert_array_equal(window.q_gt_wxyz, batch.q_gt_wxyz[0])


def test_tum_writer_reads_back(tmp_path):
    rng = np.random.default_rng(0)
    t = 1_403_636_579.763555527 + np.cumsum(rng.uniform(0.0049, 0.0051, 5000))
    q = Rotation.random(5000, random_state=1).as_quat(scalar_first=True)
    path = tmp_path / "traj" / "seq.txt"
    trajectory.write_tum(path, t, q)
    first = path.read_text().splitlines()[1].split()
    assert len(first) == 8 and first[1:4] == ["0.000000000"] * 3
    savetxt = io.StringIO()  # the writer's one-call format against numpy's row-by-row writer
    np.savetxt(savetxt, np.column_stack([t, np.zeros((5000, 3)), q[:, 1:], q[:, :1]]), fmt="%.9f", header=trajectory.HEADER)
    assert path.read_text() == savetxt.getvalue()
    t_back, p_back, q_back = trajectory.read_tum(path)
    assert np.max(np.abs(t_back - t)) < 1e-6 and np.all(p_back == 0)
    angle = (Rotation.from_quat(q, scalar_first=True).inv() * Rotation.from_quat(q_back, scalar_first=True)).magnitude()
    assert angle.max() < 1e-6


# --- a training run of a random model: export / load, and the CLI ---------------------------------------------------


@pytest.fixture(scope="module")
def fake_run(tmp_path_factory):
    """A run directory as training writes it, holding a randomly initialised model as its best weights."""
    return _untrained_run(tmp_path_factory.mktemp("fake") / "run", ExperimentConfig())


def _untrained_run(run_dir: Path, cfg: ExperimentConfig) -> Path:
    """A run directory of ``cfg`` whose best weights (epoch 5) are the model as initialised."""
    run_dir.mkdir()
    config_lib.dump(cfg, run_dir / runs.CONFIG)
    runs.write_normalisation(run_dir, np.array(EUROC_MEAN), np.array(EUROC_STD))
    params, model_state = model.init(cfg.model, jax.random.PRNGKey(1), np.array(EUROC_MEAN), np.array(EUROC_STD))
    best = Checkpoints(run_dir / runs.BEST, keep=1)
    best.save(5, runs.Weights(params, model_state))
    best.close()
    return run_dir


def test_flatten_round_trip():
    params = {"block1": {"dw": {"kernel": np.ones((7, 6), np.float32)}}, "c": np.zeros((3, 3), np.float32)}
    tree = {"params": params, "state": {}}  # an empty dict, like the calibration variant's model state
    flat = pretrained.flatten(tree)
    assert sorted(flat) == ["params/block1/dw/kernel", "params/c"]
    back = pretrained.unflatten_like(flat, tree)
    assert jax.tree.structure(back) == jax.tree.structure(tree) and back["state"] == {}
    assert jax.tree.all(jax.tree.map(lambda a, b: a.dtype == b.dtype and np.array_equal(a, b), back, tree))
    with pytest.raises(ValueError, match="contains"):
        pretrained.flatten({"a/b": np.ones(1)})


def assert_reproduces_recorded_aoe(shipped: pretrained.Pretrained, data_dir, estimator=None):
    """The issue's check of shipped weights: evaluated again, they give the AOE recorded at export (0.01 deg),
    alone and, where they carry a bias estimator, followed by it online and offline (every form is checked on
    the raw gyro, ``test_shipped_estimators_reproduce_their_recorded_aoe``; all of them here cost CI ~30 s)."""
    seqs = data.load_sequences(shipped.info["dataset"], list(shipped.info["aoe_deg"]), data_dir)
    net = evaluate.network(shipped.config.model, shipped.weights)
    methods, recorded = {"lgc_net": net}, {"lgc_net": shipped.info["aoe_deg"]}
    if estimator is not None:  # the default form too (the shipped tumvi's attitude filter)
        forms = {"online", "offline", shipped.info.get("default_bias", "none")} - {"none"}
        recorded |= {form: shipped.info[f"aoe_deg_{form}"] for form in forms}
        methods |= {form: evaluate.with_bias(net, estimator, form) for form in forms}
    for r in evaluate.evaluate(methods, seqs):
        for name in methods:
            got = r.estimates[name].metrics["aoe_deg"]
            assert got == pytest.approx(recorded[name][r.window.name], abs=0.01), (name, r.window.name)


def test_export_and_load_round_trip(fake_run, tmp_path, data_dir):
    cfg, weights = runs.load_best_weights(fake_run)
    seq = data.load_sequences("euroc", [CLI_SEQUENCE], data_dir)
    (result,) = evaluate.evaluate({"lgc_net": evaluate.network(cfg.model, weights)}, seq)
    aoe = {CLI_SEQUENCE: result.estimates["lgc_net"].metrics["aoe_deg"]}
    folder = pretrained.export(fake_run, "euroc", aoe, root=tmp_path)
    assert sorted(p.name for p in folder.iterdir()) == sorted([pretrained.WEIGHTS, pretrained.CONFIG, pretrained.INFO])
    loaded = pretrained.load("euroc", root=tmp_path)
    assert loaded.config == cfg
    assert jax.tree.structure(loaded.weights) == jax.tree.structure(weights)
    same = jax.tree.map(lambda a, b: a.dtype == b.dtype and np.array_equal(a, b), loaded.weights, weights)
    assert jax.tree.all(same)
    info = loaded.info
    assert info["aoe_deg"] == aoe and info["seed"] == cfg.train.seed and info["best_epoch"] == 5
    assert {"epochs", "commit", "normalisation", "parameters", "dataset"} <= set(info)
    assert info["parameters"] == 31_090  # SPEC.md section 2
    assert_reproduces_recorded_aoe(loaded, data_dir)
    with pytest.raises(FileNotFoundError, match="available: euroc"):
        pretrained.load("tumvi", root=tmp_path)


def test_a_network_trained_through_a_filter_is_chosen_and_shipped_with_that_filter(tmp_path, data_dir, monkeypatch):
    """A residual on the tumvi attitude filter (issue #29) starts as the identity: followed by the filter it was
    trained through, as the shipping choice follows it, it scores the raw gyro's figures in every form (a prior
    refit on its output would not); exported with that filter and the chosen form, it applies that form by default."""
    cfg = ExperimentConfig()
    cfg = dataclasses.replace(cfg, data=dataclasses.replace(cfg.data, dataset="tumvi"),
                              model=dataclasses.replace(cfg.model, zero_output=True, c_init_std=0.0),
                              loss=dataclasses.replace(cfg.loss, through_filter="tumvi", through_prior=True))  # fmt: skip
    run_dir = _untrained_run(tmp_path / "run", cfg)
    load = data.load_sequences  # one training sequence, 2,000 samples of its validation tail: seconds, not minutes
    monkeypatch.setattr(data, "load_sequences", lambda *a, **k: [s.slice(0, cfg.data.val_start + 2000) for s in load(*a, **k)[:1]])
    scores = reproduce.selection_scores("tumvi", [str(run_dir)], data_dir)
    assert set(scores[str(run_dir)]) == {"none", *bias.load_estimator("tumvi").forms}
    for row, aoe in scores["raw"].items():
        assert scores[str(run_dir)][row] == pytest.approx(aoe, abs=1e-3), row
    _, form = reproduce.online_choice(scores)
    assert evaluate.mode(f"lgc_net+{form}") == "online"
    pretrained.export(run_dir, "residual", {}, root=tmp_path, estimator=train.through_estimator(cfg.loss), default_bias=form)
    assert pretrained.load_info("residual", tmp_path)["default_bias"] == form
    shipped = pretrained.load_estimator("residual", tmp_path)
    assert shipped == train.through_estimator(cfg.loss) and shipped.prior == bias.load_estimator("tumvi").prior


@pytest.mark.parametrize("name", ["euroc-faithful", "tumvi-faithful", "tumvi-control", "tumvi"])
def test_shipped_networks_reproduce_their_recorded_aoe(data_dir, name):
    """Each carries the estimator refit on its output, applied on request; ``tumvi-control`` (the network started
    as the identity, 100 epochs: issue #29's control) runs alone by default, causally; ``tumvi`` is that network
    followed by the attitude filter refit to it, its velocity trust chosen on the validation tails (what won on
    held-out training rooms, session 33)."""
    assert name in pretrained.available(), f"no weights {name!r} shipped in {pretrained.WEIGHTS_ROOT}"
    estimator = pretrained.load_estimator(name)
    assert pretrained.has_network(name) and estimator is not None
    shipped = pretrained.load(name)
    if name in ("tumvi-control", "tumvi"):
        assert shipped.config.model.zero_output and shipped.info["default_bias"] == ("none" if name == "tumvi-control" else "attitude")
        assert evaluate.mode(f"lgc_net+{shipped.info['default_bias']}") == "online"
    assert_reproduces_recorded_aoe(shipped, data_dir, estimator)


# The no-network pipelines: the raw gyro and each form of lgc_jax/configs/bias_<dataset>.yaml, as scored on the
# test split when that estimator was chosen (`python -m experiments.score_estimator`, rows <version>+<form>).
RECORDED_ESTIMATORS = {"euroc": ("reports/euroc-v9.6/results.json", "v9.6"),
                       "tumvi": ("reports/tumvi-v10/results.json", "v10")}


@pytest.mark.parametrize("dataset", sorted(RECORDED_ESTIMATORS))
def test_shipped_estimators_reproduce_their_recorded_aoe(data_dir, dataset):
    path, version = RECORDED_ESTIMATORS[dataset]
    table = json.loads((REPO_ROOT / path).read_text())
    estimator = bias.load_estimator(dataset)
    recorded = {form: table[f"{version}+{form}"] for form in estimator.forms}
    methods = {form: evaluate.with_bias(evaluate.raw_gyro, estimator, form) for form in estimator.forms}
    seqs = data.load_sequences(dataset, "test", data_dir)
    assert sorted(s.name for s in seqs) == sorted(n for n in recorded["online"] if n != "average")
    # Where no network beat it on held-out training sequences (euroc) it ships under the dataset's name alone, its
    # info.json recording the same figures; where one did (tumvi), that network ships with its own estimator.
    alone = not pretrained.has_network(dataset)
    assert alone == (dataset == "euroc") and (pretrained.load_estimator(dataset) == estimator) == alone
    shipped = pretrained.load_info(dataset)
    if alone:
        assert evaluate.mode(f"raw+{shipped['default_bias']}") == "online"  # what a robot runs
        with pytest.raises(ValueError, match="a bias estimator alone"):
            pretrained.load(dataset)
    for r in evaluate.evaluate(methods, seqs):
        for form in methods:
            got = r.estimates[form].metrics["aoe_deg"]
            assert got == pytest.approx(recorded[form][r.window.name]["aoe_deg"], abs=0.01), (form, r.window.name)
            assert not alone or got == pytest.approx(shipped[f"aoe_deg_{form}"][r.window.name], abs=0.01), (form, r.window.name)


def test_bias_rows_on_a_real_sequence(fake_run, tmp_path, data_dir, monkeypatch, capsys):
    """Every input followed by the estimator, online and offline (fit and smoother) and the steered attitude
    filter (online), and the oracle, as named rows with their mode; on MH_04 the estimator takes the raw gyro
    from 130 deg to a few, and the oracle is lower still. Without matplotlib (an extra) the report is written
    but its figures, and says so."""
    import lgc_jax

    monkeypatch.delattr(lgc_jax, "plots", raising=False)
    monkeypatch.setitem(sys.modules, "lgc_jax.plots", None)  # its import fails, as without matplotlib
    cfg, weights = runs.load_best_weights(fake_run)
    with jax.enable_x64(True):
        table = evaluate.evaluate_to_dir(tmp_path, "euroc", {"lgc_net": (cfg.model, weights)}, {"lgc_net": "random"},
                                         [CLI_SEQUENCE], data_dir, priors={"lgc_net": {"prior": (0.0, 0.0, 0.0)}})  # fmt: skip
    rows = [m for m in table if m != "paper"]
    forms = ("online", "offline", "smoother", "attitude")
    assert rows == ["raw", "first_rest", "static_bias", "lgc_net", *(f"{x}+{f}" for x in ("raw", "lgc_net") for f in forms), "oracle_bias"]
    assert [evaluate.mode(m) for m in rows] == ["online", "offline", "offline", "online", *(("online", "offline", "offline", "online") * 2), "bound"]
    aoe = {m: table[m][CLI_SEQUENCE]["aoe_deg"] for m in rows}
    assert aoe["raw"] > 100 and max(aoe[f"raw+{f}"] for f in forms) < 10
    assert aoe["oracle_bias"] < min(aoe[f"raw+{f}"] for f in forms)
    md = (tmp_path / "results.md").read_text()
    assert "| `raw+offline` | offline |" in md and "| `oracle_bias` | bound |" in md
    assert not (tmp_path / "figures").exists() and (tmp_path / "trajectories" / "raw" / f"{CLI_SEQUENCE}.txt").exists()
    assert "figures skipped: matplotlib is not installed" in capsys.readouterr().err


def test_an_ensemble_of_one_is_that_model(fake_run, data_dir):
    """Evaluated on the same samples (the network method sees all but the last of a sequence)."""
    from lgc_jax import ensemble

    seq = data.load_sequences("euroc", [CLI_SEQUENCE], data_dir)[0].slice(0, 3000)
    cfg, weights = runs.load_best_weights(fake_run)
    one = ensemble.load([fake_run])
    single = np.asarray(evaluate.network(cfg.model, weights)(seq), np.float64)
    np.testing.assert_allclose(ensemble.rates(one, seq.imu[:-1]), single, rtol=0, atol=0)
    two = ensemble.load([fake_run, fake_run])
    np.testing.assert_allclose(ensemble.rates(two, seq.imu[:-1]), single, rtol=0, atol=1e-7)  # the mean of equals


@pytest.mark.parametrize("name, says", [("no-such", "no pretrained weights 'no-such'"), ("euroc", "a bias estimator alone")])
def test_cli_names_shipped_weights_it_cannot_score(tmp_path, name, says):
    cmd = [sys.executable, "-m", "experiments.evaluate", "--weights", name, "--out", str(tmp_path)]
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=120, env=os.environ)
    assert proc.returncode == 2 and says in proc.stderr and len(proc.stderr.splitlines()) == 1, proc.stderr


@pytest.mark.filterwarnings("error:constrained_layout not applied:UserWarning")
def test_cli_scores_a_model_with_the_estimator_it_is_given(fake_run, tmp_path, data_dir, x64):
    """``--estimator YAML``: the `lgc_net+online` row is that estimator's online filter after the network, as the
    library computes it (here a prior 5 mrad/s off on every axis, which no measured prior would be). Its figure
    has a dozen rows: their legends wrap (``plots.LEGEND_COLUMNS``), the panels keep their size."""
    seq = evaluate.evaluation_window(data.load_sequences("euroc", [CLI_SEQUENCE], data_dir)[0])
    given = dataclasses.replace(bias.load_estimator("euroc"), prior=(5e-3, 5e-3, 5e-3), prior_cov=())
    bias.write_estimator(given, tmp_path / "est.yaml", "test")
    out = tmp_path / "eval"
    # In this process (the command's programs are the library's, compiled once for both), as the CLI runs it.
    assert evaluate_cli.main(["--run", str(fake_run), "--estimator", str(tmp_path / "est.yaml"), "--data-dir", str(data_dir),
                              "--out", str(out), "--sequences", CLI_SEQUENCE]) == 0  # fmt: skip
    table = json.loads((out / "results.json").read_text())
    cfg, weights = runs.load_best_weights(fake_run)
    method = evaluate.with_bias(evaluate.network(cfg.model, weights), given, "online")
    expected = evaluate.score(evaluate.reference(seq), evaluate.attitude(seq, method(seq)))["aoe_deg"]
    assert table["lgc_net+online"][CLI_SEQUENCE]["aoe_deg"] == pytest.approx(expected, abs=1e-6)


def test_cli_end_to_end_on_a_random_model(fake_run, tmp_path, data_dir):
    out = tmp_path / "eval"
    cmd = [sys.executable, "-m", "experiments.evaluate", "--run", str(fake_run), "--extra-run", f"no_lka={fake_run}", "--no-bias",
           "--data-dir", str(data_dir), "--out", str(out), "--sequences", CLI_SEQUENCE]  # fmt: skip
    proc = subprocess.run(cmd, cwd=REPO_ROOT, capture_output=True, text=True, timeout=300, env=os.environ)
    assert proc.returncode == 0, proc.stderr
    table = json.loads((out / "results.json").read_text())
    methods = ["raw", "first_rest", "static_bias", "lgc_net", "no_lka"]
    assert list(table) == methods + ["paper"]
    for m in methods:
        assert list(table[m]) == [CLI_SEQUENCE, "average"]
        assert set(table[m][CLI_SEQUENCE]) == {"aoe_deg", "yaw_rms_deg", "roe_deg"}
        assert list(table[m][CLI_SEQUENCE]["roe_deg"]) == ["7", "14", "21", "28", "35"]
        assert table[m]["average"] == table[m][CLI_SEQUENCE]
    assert table["lgc_net"] == table["no_lka"]  # the same run twice
    assert table["raw"][CLI_SEQUENCE]["aoe_deg"] == pytest.approx(130.33, abs=0.05)
    assert table["paper"]["LGC-Net"][CLI_SEQUENCE] == 1.32 and table["paper"]["LGC-Net"]["average"] == 2.25
    md = (out / "results.md").read_text()
    assert f"| {CLI_SEQUENCE} |" in md and "| average |" in md and "LGC-Net (paper)" in md
    attitudes = {}
    for m in methods + [evaluate.GROUND_TRUTH]:
        t, _, q = trajectory.read_tum(out / "trajectories" / m / f"{CLI_SEQUENCE}.txt")
        assert len(t) == 19745
        attitudes[m] = q
    # The written attitude is the one scored: its AOE against the written ground truth is the table's.
    with jax.enable_x64(True):
        rots = {m: so3.quat_to_matrix_wxyz(jnp.array(q)) for m, q in attitudes.items()}
        aoe = metrics.aoe_deg(rots["lgc_net"], rots[evaluate.GROUND_TRUTH])
    assert float(aoe) == pytest.approx(table["lgc_net"][CLI_SEQUENCE]["aoe_deg"], abs=1e-3)
    png = out / "figures" / f"{CLI_SEQUENCE}.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_gravity_disagreement_is_the_angle_between_the_accelerometer_and_the_ground_truth_vertical(data_dir):
    """On the first second of MH_01 (what the disagreement averages over) with the specific force replaced by the ground truth's gravity, ``R_gt^T (0, 0,
    g)`` (scipy, float64), the disagreement is 0; turned by 2 deg about a body axis normal to its mean, 2 deg.
    ``tilt_errors_deg`` of attitudes turned 2 deg about a horizontal world axis is 2 deg at every sample."""
    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0].slice(0, 200)
    rots = Rotation.from_quat(np.roll(np.asarray(seq.q_gt_wxyz, np.float64), -1, axis=1))  # scipy: x, y, z, w
    gravity = rots.inv().apply([0.0, 0.0, 9.81])
    axis = np.cross(gravity.mean(axis=0), [0.0, 1.0, 0.0])
    turn = Rotation.from_rotvec(np.radians(2.0) * axis / np.linalg.norm(axis))
    assert evaluate.gravity_disagreement_deg(dataclasses.replace(seq, acc=gravity)) == pytest.approx(0.0, abs=1e-9)
    assert evaluate.gravity_disagreement_deg(dataclasses.replace(seq, acc=turn.apply(gravity))) == pytest.approx(2.0, abs=1e-9)
    turned = (Rotation.from_rotvec([np.radians(2.0), 0.0, 0.0]) * rots).as_matrix()
    np.testing.assert_allclose(evaluate.tilt_errors_deg(turned, rots.as_matrix()), 2.0, atol=1e-9)


def test_error_parts_split_a_heading_turn_from_a_tilt(data_dir):
    """On MH_01's first second, the ground truth turned 3 deg about the world vertical is 3 deg of AOE, all
    heading (yaw RMS 3, tilt 0); turned 2 deg about a horizontal world axis, 2 deg, all tilt (yaw ~0: a small
    tilt changes the error's heading angle at second order only)."""
    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0].slice(0, 201)
    ref = evaluate.reference(seq)
    rots = Rotation.from_matrix(ref.rots)
    heading = evaluate.error_parts(ref, (Rotation.from_rotvec([0.0, 0.0, np.radians(3.0)]) * rots).as_matrix())
    tilt = evaluate.error_parts(ref, (Rotation.from_rotvec([np.radians(2.0), 0.0, 0.0]) * rots).as_matrix())
    assert heading["aoe_deg"] == pytest.approx(3.0, abs=1e-6) and heading["yaw_rms_deg"] == pytest.approx(3.0, abs=1e-6)
    assert heading["tilt_rms_deg"] == pytest.approx(0.0, abs=1e-6)
    assert tilt["aoe_deg"] == pytest.approx(2.0, abs=1e-6) and tilt["tilt_rms_deg"] == pytest.approx(2.0, abs=1e-6)
    assert tilt["yaw_rms_deg"] < 1e-3


def test_rest_seconds_count_the_blocks_that_rest(data_dir):
    """Five seconds of MH_01's clock with the gyro at the expected bias and the specific force gravity: all five
    at rest; the gyro shaken (0.1 rad/s samples) over the first two: three."""
    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0].slice(0, 1001)
    expected = np.array([-0.002, 0.02, 0.08])
    rng = np.random.default_rng(0)
    still = dataclasses.replace(seq, gyro=np.tile(expected, (1001, 1)) + 1e-4 * rng.standard_normal((1001, 3)),
                                acc=np.tile([0.0, 0.0, 9.81], (1001, 1)))
    shaken = dataclasses.replace(still, gyro=still.gyro + np.where(np.arange(1001)[:, None] < 400, 0.1, 0.0) * rng.standard_normal((1001, 3)))
    config = bias.RestConfig(block=100)
    seconds = float(seq.t[1000] - seq.t[0])
    assert evaluate.rest_seconds(still, config, expected) == pytest.approx(seconds, abs=1e-9)
    assert evaluate.rest_seconds(shaken, config, expected) == pytest.approx(float(seq.t[1000] - seq.t[400]), abs=1e-9)
