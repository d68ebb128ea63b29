"""ROS bags through ``lgc-jax correct`` and the dataset converter: ROS 1, ROS 2 sqlite3 and mcap bags written here
with rosbags from a real EuRoC segment, plus an unrelated topic and a Vicon-like pose topic. The oracle of the
corrected rates is ``lgc-jax correct`` on the same samples as an ASL CSV; the other topics must be the same bytes.
"""

import numpy as np
import pytest
from fixtures_runs import random_weights, write_run
from scipy.spatial.transform import Rotation, Slerp

from lgc_jax import cli, data, trajectory
from lgc_jax.config import ExperimentConfig

rosbags = pytest.importorskip("rosbags", reason="the ros extra (rosbags) is not installed")
from fixtures_bags import write_bag  # noqa: E402
from rosbags.highlevel import AnyReader  # noqa: E402

SAMPLES = 2000
KINDS = ("ros1", "sqlite3", "mcap")


@pytest.fixture(scope="module")
def seq(data_dir):
    return data.load_npz(data_dir / "euroc" / "V1_01_easy.npz", dataset="euroc").slice(0, SAMPLES)


@pytest.fixture(scope="module")
def run_dir(seq, tmp_path_factory):
    cfg = ExperimentConfig()
    return write_run(tmp_path_factory.mktemp("run") / "run", cfg, random_weights(cfg.model, seq.imu, seed=2), seq.imu)


def bag_path(tmp_path, kind: str, name: str = "in"):
    return tmp_path / (f"{name}.bag" if kind == "ros1" else name)


def read_all(path):
    """topic -> [(bag time, raw bytes, message)] and topic -> msgtype."""
    out = {}
    with AnyReader([path]) as reader:
        for conn, t, raw in reader.messages():
            out.setdefault(conn.topic, []).append((t, bytes(raw), reader.deserialize(raw, conn.msgtype)))
        return out, {c.topic: c.msgtype for c in reader.connections}


def rates_of(messages) -> np.ndarray:
    return np.array([[m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z] for _, _, m in messages])


def unchanged_fields(m) -> tuple:
    """What correcting must not touch in an Imu message (rosbags' messages do not compare with ==)."""
    v = m.linear_acceleration
    return (m.header.frame_id, (v.x, v.y, v.z), m.orientation.w, tuple(m.angular_velocity_covariance),
            tuple(m.linear_acceleration_covariance), tuple(m.orientation_covariance))  # fmt: skip


def stamps_of(messages) -> list[int]:
    return [m.header.stamp.sec * 10**9 + m.header.stamp.nanosec for _, _, m in messages]


def correct(capsys, *argv):
    rc = cli.main(["correct", *map(str, argv)])
    out, err = capsys.readouterr()
    return rc, out, err


@pytest.fixture(scope="module")
def csv_oracle(seq, run_dir, tmp_path_factory):
    """``lgc-jax correct`` of the same samples as EuRoC's ASL CSV: (rates [N, 3], attitude quaternions [N, 4])."""
    folder = tmp_path_factory.mktemp("asl")
    data.write_asl(seq, folder, "euroc")
    argv = [folder / "mav0/imu0/data.csv", "--weights", run_dir, "--out", folder / "rates.csv", "--integrate", folder / "traj.txt"]
    assert cli.main(["correct", *map(str, argv)]) == 0
    rates = np.loadtxt(folder / "rates.csv", delimiter=",", skiprows=1)[:, 1:]
    return rates, trajectory.read_tum(folder / "traj.txt")[2]


@pytest.mark.parametrize("kind", KINDS)
def test_correct_a_bag_in_place(capsys, seq, run_dir, csv_oracle, tmp_path, kind):
    src = write_bag(bag_path(tmp_path, kind), seq, kind)
    dst = bag_path(tmp_path, kind, "out")
    rc, out, err = correct(capsys, src, "--weights", run_dir, "--out", dst, "--integrate", tmp_path / "traj.txt")
    assert rc == 0 and err == "", err
    assert f"{SAMPLES} samples" in out and "ROS bag topic /imu0" in out
    before, types_before = read_all(src)
    after, types_after = read_all(dst)
    assert types_after == types_before  # same topics, same types
    assert {t: len(m) for t, m in after.items()} == {t: len(m) for t, m in before.items()}
    assert [m[:2] for m in after["/chatter"]] == [m[:2] for m in before["/chatter"]]  # byte-identical
    imu_before, imu_after = before["/imu0"], after["/imu0"]
    assert [t for t, _, _ in imu_after] == [t for t, _, _ in imu_before]  # bag times
    assert stamps_of(imu_after) == stamps_of(imu_before) == list(np.round(seq.t * 1e9).astype(np.int64))
    rates, q_csv = csv_oracle
    np.testing.assert_allclose(rates_of(imu_after), rates, rtol=0, atol=1e-6)  # the CSV's 9 significant digits
    assert np.abs(rates_of(imu_after) - seq.gyro).max() > 1e-3  # the network did change them
    for (_, _, a), (_, _, b) in zip(imu_after, imu_before):  # everything but angular_velocity as it was
        assert unchanged_fields(a) == unchanged_fields(b)
    np.testing.assert_allclose(trajectory.read_tum(tmp_path / "traj.txt")[2], q_csv, atol=1e-6)


def test_correct_a_bag_beside(capsys, seq, run_dir, csv_oracle, tmp_path):
    src = write_bag(bag_path(tmp_path, "ros1"), seq, "ros1")
    dst = tmp_path / "out.bag"
    rc, _, err = correct(capsys, src, "--weights", run_dir, "--out", dst, "--topic", "/imu0", "--as", "/imu0_corrected")
    assert rc == 0 and err == "", err
    before, _ = read_all(src)
    after, types = read_all(dst)
    assert types["/imu0_corrected"] == "sensor_msgs/msg/Imu" and set(after) == set(before) | {"/imu0_corrected"}
    assert [m[:2] for m in after["/imu0"]] == [m[:2] for m in before["/imu0"]]  # the raw topic untouched
    assert stamps_of(after["/imu0_corrected"]) == stamps_of(before["/imu0"])
    np.testing.assert_allclose(rates_of(after["/imu0_corrected"]), csv_oracle[0], rtol=0, atol=1e-6)


def _truncated(tmp_path, seq, kind):
    src = write_bag(bag_path(tmp_path, kind), seq, kind)
    file = src if kind == "ros1" else next(src.glob("*.db3"))
    file.write_bytes(file.read_bytes()[: file.stat().st_size // 2])
    return src


# case -> (makes the bag, more arguments, what the one-line error says)
BAD_BAGS = {
    "no IMU topic": (lambda d, s: write_bag(d / "in.bag", s, "ros1", imu=False), [], "no sensor_msgs/Imu topic (topics: /chatter)"),
    "wrong --topic": (lambda d, s: write_bag(d / "in.bag", s, "ros1"), ["--topic", "/imu1"], "no sensor_msgs/Imu topic '/imu1'; its IMU topics: /imu0"),
    "truncated ROS 1 bag": (lambda d, s: _truncated(d, s, "ros1"), [], "not a readable ROS bag"),
    "truncated ROS 2 bag": (lambda d, s: _truncated(d, s, "sqlite3"), [], "not a readable ROS bag"),
    "--topic on a CSV": (lambda d, s: data.write_asl(s, d / "asl", "euroc") or d / "asl", ["--topic", "/imu0"], "--topic and --as are for ROS bags"),
}  # fmt: skip


@pytest.mark.parametrize("case", list(BAD_BAGS))
def test_bad_bag_is_one_line_error_writing_nothing(capsys, seq, run_dir, tmp_path, case):
    make, more, says = BAD_BAGS[case]
    src = make(tmp_path, seq)
    before = sorted(p.name for p in tmp_path.iterdir())
    rc, _, err = correct(capsys, src, "--weights", run_dir, "--out", tmp_path / "out.bag", "--integrate", tmp_path / "t.txt", *more)
    assert rc == 2
    (line,) = err.splitlines()
    assert line.startswith(f"error: {src}") and says in line, line
    assert sorted(p.name for p in tmp_path.iterdir()) == before  # no output, no partial bag, no trajectory


def test_an_existing_output_bag_is_not_overwritten(capsys, seq, run_dir, tmp_path):
    src = write_bag(tmp_path / "in.bag", seq, "ros1")
    (tmp_path / "out.bag").write_text("mine")
    rc, _, err = correct(capsys, src, "--weights", run_dir, "--out", tmp_path / "out.bag")
    assert rc == 2 and "out.bag: exists" in err and (tmp_path / "out.bag").read_text() == "mine"


@pytest.mark.parametrize("kind", ["ros1", "mcap"])
def test_convert_a_bag_to_npz(seq, tmp_path, kind):
    src = write_bag(tmp_path / ("V1_01_easy.bag" if kind == "ros1" else "V1_01_easy"), seq, kind, pose=True)
    assert data.download.main(["--dataset", "euroc", "--dest", str(tmp_path / "out"), "--from", str(src)]) == 0
    got = data.load_npz(tmp_path / "out" / "euroc" / "V1_01_easy.npz", dataset="euroc")
    last = (seq.n - 1) // 4 * 4 + 1  # the IMU samples within the pose topic's time span
    assert got.n == last
    np.testing.assert_array_equal(got.gyro, seq.gyro[:last])
    np.testing.assert_array_equal(got.acc, seq.acc[:last])
    assert np.abs(got.t - seq.t[:last]).max() < 1e-9
    # The oracle of the ground truth: scipy's slerp and numpy's interp between the pose samples (every 4th).
    poses = np.arange(0, last, 4)
    want_q = Slerp(seq.t[poses], Rotation.from_quat(seq.q_gt_wxyz[poses], scalar_first=True))(seq.t[:last])
    assert (want_q.inv() * Rotation.from_quat(got.q_gt_wxyz, scalar_first=True)).magnitude().max() < 1e-6
    want_p = np.stack([np.interp(seq.t[:last], seq.t[poses], seq.p_gt[poses, a]) for a in range(3)], axis=1)
    np.testing.assert_allclose(got.p_gt, want_p - want_p[0], atol=1e-6)


def test_convert_a_bag_without_attitude_says_why(seq, tmp_path, capsys):
    src = write_bag(tmp_path / "MH_01_easy.bag", seq, "ros1")
    assert data.download.main(["--dataset", "euroc", "--dest", str(tmp_path / "out"), "--from", str(src)]) == 2
    err = capsys.readouterr().err
    assert "0 ground-truth pose topics" in err and "/chatter (std_msgs/msg/String)" in err and "Leica" in err
    assert not (tmp_path / "out" / "euroc").exists()
