"""A dataset as a folder: its dataset.yaml (unknown keys refused, files named), each reader (npz, ASL, a CSV pair,
HDF5, ROS bag) on files written here from one synthetic recording, ground truth at 120 Hz with a gap (oracle:
scipy's Rotation of the analytic attitude), the frames, ``lgc-jax dataset check``, and the shipped datasets read
through their own dataset.yaml from a copied folder, bit for bit."""

import dataclasses
import shutil

import numpy as np
import pytest
import yaml
from scipy.spatial.transform import Rotation

from lgc_jax import cli, data
from lgc_jax.config import ConfigError
from lgc_jax.data import folder, readers, spec

IMU_HZ, GT_HZ, SECONDS = 200.0, 120.0, 3.0
GAP = (1.0, 1.5)  # s: no ground truth in between (the mocap lost the body)


def attitude(t):
    """The analytic attitude (body -> world) of the synthetic motion at times ``t`` (s), and its body rates."""
    rotvec = np.stack([0.3 * np.sin(1.3 * t), 0.2 * np.sin(0.7 * t + 0.4), 0.8 * t], axis=1)
    return Rotation.from_rotvec(rotvec)


def body_rates(t, h=1e-6):
    """Central differences of the attitude: the body-frame angular rate (rad/s) at ``t``."""
    return (attitude(t - h).inv() * attitude(t + h)).as_rotvec() / (2 * h)


def wxyz(r: Rotation) -> np.ndarray:
    return np.roll(r.as_quat(), 1, axis=1)


@pytest.fixture(scope="module")
def recording():
    """(IMU ns, [N, 6] IMU, GT ns, positions, quaternions w,x,y,z): an IMU at 200 Hz from t0 = 1.7e9 s, its
    ground truth at 120 Hz, starting before the IMU and ending after it, with no sample in ``GAP``."""
    t0 = 1_700_000_000_000_000_000
    t_imu = np.arange(int(SECONDS * IMU_HZ)) / IMU_HZ
    rng = np.random.default_rng(0)
    gyro = body_rates(t_imu) + 0.01 + 1e-3 * rng.standard_normal((len(t_imu), 3))
    acc = attitude(t_imu).inv().apply([0.0, 0.0, 9.81]) + 0.02 * rng.standard_normal((len(t_imu), 3))
    t_gt = np.arange(-0.05, SECONDS + 0.05, 1.0 / GT_HZ)
    t_gt = t_gt[(t_gt < GAP[0]) | (t_gt > GAP[1])]
    p = np.stack([np.cos(t_gt), np.sin(t_gt), 0.1 * t_gt], axis=1)
    ns = lambda t: t0 + np.round(t * 1e9).astype(np.int64)
    return ns(t_imu), np.concatenate([gyro, acc], 1), ns(t_gt), p, wxyz(attitude(t_gt))


def write_dataset(root, fmt: str, sequences: dict, **extra):
    root.mkdir(parents=True, exist_ok=True)
    body = {"name": "synthetic", "imu": "made up", "rate_hz": IMU_HZ, "format": fmt, "sequences": sequences} | extra
    (root / spec.FILENAME).write_text(yaml.safe_dump(body))
    return root


def write_csv(path, header, columns):
    lines = [",".join(header)] + [",".join(repr(float(v)) for v in row) for row in np.stack(columns, 1)]
    path.write_text("\n".join(lines) + "\n")


def csv_pair(root, name, recording, gt_columns=("t", "px", "py", "pz", "qw", "qx", "qy", "qz")):
    imu_ns, imu, gt_ns, p, q = recording
    # Another column order than the spec's, and a column it does not name (a temperature).
    write_csv(root / f"{name}.csv", ["temp", "gz", "gy", "gx", "t", "ax", "ay", "az"],
              [np.full(len(imu_ns), 25.0), imu[:, 2], imu[:, 1], imu[:, 0], (imu_ns - imu_ns[0]) * 1e-9 + 1000.0,
               imu[:, 3], imu[:, 4], imu[:, 5]])  # fmt: skip
    write_csv(root / f"{name}_gt.csv", list(gt_columns), [(gt_ns - imu_ns[0]) * 1e-9 + 1000.0, *p.T, *q.T])


def check_against_truth(seq, recording, imu_exact=True):
    """The sequence holds the recording's IMU samples in the GT span, its attitude the analytic one where the
    ground truth is valid, and invalid exactly across the gap."""
    imu_ns, imu, gt_ns, _, _ = recording
    keep = (imu_ns >= gt_ns[0]) & (imu_ns <= gt_ns[-1])
    assert seq.n == keep.sum() == len(imu_ns)
    tol = 0 if imu_exact else 1e-6
    np.testing.assert_allclose(seq.gyro, imu[keep, :3].astype(np.float32), rtol=0, atol=tol)
    np.testing.assert_allclose(seq.acc, imu[keep, 3:].astype(np.float32), rtol=0, atol=tol)
    t = (imu_ns - imu_ns[0]) * 1e-9
    in_gap = (t > GAP[0] + 0.01) & (t < GAP[1] - 0.01)
    np.testing.assert_array_equal(seq.gt_valid, ~((t > GAP[0]) & (t < GAP[1]) & in_gap) & seq.gt_valid)
    assert not seq.gt_valid[in_gap].any() and seq.gt_valid[~((t > GAP[0] - 0.01) & (t < GAP[1] + 0.01))].all()
    got = Rotation.from_quat(np.roll(seq.q_gt_wxyz[seq.gt_valid].astype(np.float64), -1, axis=1))
    error_deg = np.degrees((got.inv() * attitude(t[seq.gt_valid])).magnitude())
    k = np.searchsorted(gt_ns, imu_ns[seq.gt_valid], side="right")
    regular = (gt_ns[np.minimum(k, len(gt_ns) - 1)] - gt_ns[k - 1]) < 2e9 / GT_HZ  # between two 120 Hz samples
    assert error_deg[regular].max() < 0.01  # slerp between 120 Hz samples of a smooth motion
    # Within 10 ms of the gap's edges: valid by definition (a measured sample that near), interpolated across the
    # gap, so off by at most the motion in 10 ms (< 0.9 rad/s here).
    assert error_deg[~regular].max() < np.degrees(0.9 * 0.01)


def test_csv_pair_with_named_columns_and_a_ground_truth_gap(tmp_path, recording):
    root = write_dataset(tmp_path / "ds", "csv", {"run1": {"role": "train"}})
    csv_pair(root, "run1", recording)
    s = spec.load(root)
    seq = folder.read_one(s, root, "run1")
    assert seq.dataset == "synthetic" and seq.name == "run1"
    check_against_truth(seq, recording, imu_exact=False)  # repr of float64, read back as float32


def test_hdf5_with_mapped_names(tmp_path, recording):
    h5py = pytest.importorskip("h5py")
    imu_ns, imu, gt_ns, p, q = recording
    mapping = {"time": "imu/stamp_ns", "time_unit": "ns", "gyro": "imu/w", "acc": "imu/a", "gt_time": "mocap/t",
               "q_wxyz": "mocap/q", "p": "mocap/p"}  # fmt: skip
    root = write_dataset(tmp_path / "ds", "hdf5", {"run1": {"role": "test", "path": "logs/run1.hdf5"}}, hdf5=mapping)
    (root / "logs").mkdir()
    with h5py.File(root / "logs" / "run1.hdf5", "w") as f:
        f["imu/stamp_ns"], f["imu/w"], f["imu/a"] = imu_ns, imu[:, :3], imu[:, 3:]
        f["mocap/t"], f["mocap/q"], f["mocap/p"] = gt_ns * 1e-9, q, p  # float64 Unix seconds: ~0.2 us, fine at 120 Hz
    s = spec.load(root)
    check_against_truth(folder.read_one(s, root, "run1"), recording)
    wrong_unit = dataclasses.replace(s, hdf5=dataclasses.replace(s.hdf5, gt_time_unit="ns"))
    with pytest.raises(data.DataError, match=r"run1\.hdf5: 'mocap/t' does not increase at row 1"):  # s read as ns
        folder.read_one(wrong_unit, root, "run1")
    wrong_key = dataclasses.replace(s, hdf5=dataclasses.replace(s.hdf5, p="mocap/position"))
    with pytest.raises(data.DataError, match=r"run1\.hdf5: no dataset 'mocap/position' \(hdf5\.p in dataset\.yaml\)"):
        folder.read_one(wrong_key, root, "run1")


def test_npz_asl_and_bag_read_the_same_samples(tmp_path, recording):
    """One recording written in three more formats (through the CSV reader's Sequence): the same samples back."""
    root = write_dataset(tmp_path / "ds", "csv", {"run1": {}})
    csv_pair(root, "run1", recording)
    seq = folder.read_one(spec.load(root), root, "run1")
    readers.save_npz(seq, root / "run1.npz")
    readers.write_asl(seq.slice(0, seq.n), root / "run1_asl", "tumvi")  # ground truth where valid: the gap stays
    seqs = {"npz": {"format": "npz", "path": "run1.npz"}, "asl": {"format": "asl", "path": "run1_asl"}}
    rosbags = pytest.importorskip("rosbags")
    del rosbags
    from fixtures_bags import write_bag

    write_bag(root / "run1.bag", seq, "ros1", pose=True)
    seqs["bag"] = {"format": "bag", "path": "run1.bag"}
    root = write_dataset(root, "csv", seqs, asl={"imu_csv": "mav0/imu0/data.csv", "gt_csv": "mav0/mocap0/data.csv"},
                         bag={"imu_topic": "/imu0", "pose_topic": "/vicon/body"})  # fmt: skip
    s = spec.load(root)
    for name in seqs:
        got = folder.read_one(s, root, name)
        # The bag's pose is every 4th sample: the IMU samples after its last one are dropped.
        assert got.name == name and got.n == (seq.n - (seq.n - 1) % 4 if name == "bag" else seq.n), name
        ref = seq.slice(0, got.n)
        np.testing.assert_array_equal(got.gyro, ref.gyro, err_msg=name)
        np.testing.assert_array_equal(got.acc, ref.acc, err_msg=name)
        valid = got.gt_valid & ref.gt_valid
        assert valid.mean() > 0.75, name  # the gap and its edges stay invalid
        err = np.degrees((Rotation.from_quat(np.roll(got.q_gt_wxyz[valid], -1, 1)).inv()
                          * Rotation.from_quat(np.roll(ref.q_gt_wxyz[valid], -1, 1))).magnitude())  # fmt: skip
        assert err.max() < (0.05 if name == "bag" else 1e-3), name  # the bag's poses at 50 Hz, re-interpolated


def test_frames_turn_the_axes_and_apply_the_extrinsic(tmp_path, recording):
    root = write_dataset(tmp_path / "ds", "csv", {"run1": {}})
    csv_pair(root, "run1", recording)
    plain = folder.read_one(spec.load(root), root, "run1")
    q_body_imu = Rotation.from_euler("zyx", [30, -10, 5], degrees=True)
    frames = {"imu_axes": ["y", "-x", "z"], "gt_body": "extrinsic", "q_body_imu_wxyz": np.roll(q_body_imu.as_quat(), 1).tolist()}
    write_dataset(root, "csv", {"run1": {}}, frames=frames)
    turned = folder.read_one(spec.load(root), root, "run1")
    np.testing.assert_array_equal(turned.gyro, np.stack([plain.gyro[:, 1], -plain.gyro[:, 0], plain.gyro[:, 2]], 1))
    np.testing.assert_array_equal(turned.acc[:, 1], -plain.acc[:, 0])
    expected = Rotation.from_quat(np.roll(plain.q_gt_wxyz.astype(np.float64), -1, 1)) * q_body_imu
    got = Rotation.from_quat(np.roll(turned.q_gt_wxyz.astype(np.float64), -1, 1))
    assert np.degrees((got.inv() * expected).magnitude()).max() < 1e-4


@pytest.mark.parametrize(
    "body, match",
    [
        ({"sequences": {"a": {}}, "rate_hz": 100.0, "name": "x", "colour": "red"}, r"unknown key\(s\) \['colour'\]"),
        ({"sequences": {"a": {"role": "training"}}, "rate_hz": 100.0, "name": "x"}, r"sequences\.a: role must be one of"),
        ({"sequences": {"a": {"samples": "many"}}, "rate_hz": 100.0, "name": "x"}, r"sequences\.a\.samples: expected an integer"),
        ({"sequences": {}, "rate_hz": 100.0, "name": "x"}, "at least one sequence"),
        ({"sequences": {"a": {}}, "rate_hz": 100.0, "name": "x", "frames": {"imu_axes": ["x", "x", "z"]}}, "imu_axes"),
        ({"sequences": {"a": {}}, "name": "x"}, "rate_hz"),
        ({"sequences": {"a": {}}, "rate_hz": 100.0, "name": "x", "csv": {"gyro": ["a", "b"]}}, r"csv\.gyro: expected 3 values"),
    ],
)
def test_a_bad_dataset_yaml_names_the_file_and_the_key(tmp_path, body, match):
    (tmp_path / spec.FILENAME).write_text(yaml.safe_dump(body))
    with pytest.raises((ConfigError, TypeError), match=match) as e:
        spec.load(tmp_path)
    if e.type is ConfigError:
        assert str(tmp_path / spec.FILENAME) in str(e.value)


def test_missing_files_are_named(tmp_path, recording):
    with pytest.raises(data.DataNotFoundError, match="nor a folder holding a dataset.yaml"):
        data.load_sequences(str(tmp_path / "nothing"), "train")
    root = write_dataset(tmp_path / "ds", "csv", {"run1": {"role": "train"}, "run2": {"role": "test"}})
    csv_pair(root, "run1", recording)
    with pytest.raises(data.DataNotFoundError, match=r"run2\.csv: no such file"):
        data.load_sequences(str(root), "test")
    with pytest.raises(ValueError, match="no sequence has the role 'validation'|no sequence run9"):
        data.load_sequences(str(root), ["run9"])
    assert [s.name for s in data.load_sequences(str(root), "train")] == ["run1"]
    assert data.load_sequences(str(root), "validation") == []


def test_dataset_check_prints_each_sequence_and_each_problem(tmp_path, recording, capsys):
    imu_ns, imu, gt_ns, p, q = recording
    root = write_dataset(tmp_path / "ds", "csv", {"good": {"role": "train"}, "missing": {"role": "test"},
                                                  "nan": {"role": "test"}, "count": {"role": "train", "samples": 7}})  # fmt: skip
    for name in ("good", "nan", "count"):
        csv_pair(root, name, recording)
    lines = (root / "nan.csv").read_text().splitlines()
    lines[5] = lines[5].replace(lines[5].split(",")[2], "nan", 1)
    (root / "nan.csv").write_text("\n".join(lines) + "\n")
    assert cli.main(["dataset", "check", str(root)]) == 2
    out, err = capsys.readouterr()
    assert "dataset 'synthetic'" in out and "4 sequences" in out
    row = next(line for line in out.splitlines() if line.strip().startswith("good"))
    assert "train" in row and "600" in row and "200.00" in row
    errors = err.strip().splitlines()
    assert any("missing.csv: no such file" in e for e in errors)
    assert any("nan.csv: line 6, column 3 (gy): 'nan' is not a finite number" in e for e in errors)
    assert any("count: 600 samples, dataset.yaml expects 7" in e for e in errors)
    assert errors[-1] == f"3 problem(s) in {root}"


@pytest.mark.parametrize("name", ["euroc", "tumvi"])
def test_a_shipped_dataset_yaml_works_as_a_users_folder(tmp_path, data_dir, name):
    """Copied beside (links to) the npz files, the shipped dataset.yaml reads the same sequences, bit for bit."""
    root = tmp_path / name
    root.mkdir()
    shutil.copy(spec.SHIPPED / name / spec.FILENAME, root / spec.FILENAME)
    split = data.split_names(name, "test")[:2]
    for n in split:
        (root / f"{n}.npz").symlink_to(data_dir / name / f"{n}.npz")
    ours, registered = data.load_sequences(str(root), split), data.load_sequences(name, split, data_dir)
    for a, b in zip(ours, registered):
        assert a.dataset == b.dataset == name and a.name == b.name
        for field in ("t", "gyro", "acc", "q_gt_wxyz", "p_gt", "v_gt", "gt_valid"):
            np.testing.assert_array_equal(getattr(a, field), getattr(b, field))
    assert data.split_names(str(root), "train") == data.split_names(name, "train")


def test_training_on_a_synthetic_folder_recovers_its_calibration(tmp_path, x64):
    """A folder of CSV pairs from an IMU with known scale, misalignment, bias and noise, 120 Hz mocap with a gap:
    the calibration variant trained through ``train.train`` on it learns ``M^-1`` and ``-M^-1 b`` (the full
    run, 300 epochs of 90-s sequences: 2.5e-4 and 1.3e-4, reports/synthetic/calibration.md)."""
    from lgc_jax.research import synthetic

    truth = synthetic.Calibration.example()
    result = synthetic.recover(truth, tmp_path, epochs=250, sequences=4, seconds=40.0)
    a_true, c_true = synthetic.Calibration.example().inverse()
    assert np.abs(np.asarray(result["A"]) - np.eye(3)).max() > 0.02  # it moved from the identity ...
    assert result["a_error"] < 1e-3 and result["c_error"] < 5e-4  # ... to the truth (measured 4.0e-4, 1.6e-4)
    assert np.abs(np.array(result["fitted_bias"]) - truth.bias_3).max() < 3e-3  # the constant bias of each
