"""A synthetic IMU dataset with a known calibration, written as a dataset folder (CSV pairs and a dataset.yaml):
the check that training and tuning on a user's own folder recover what is there to recover.

    truth = write_dataset("runs/synthetic", Calibration.example(), sequences=4, seconds=120)

Motion: smooth random body rates (a sum of sinusoids per axis) from a level start, after ``rest_s`` at rest.
The IMU reads ``gyro = M w + b + noise`` (``M`` = scale and misalignment) and the specific force of gravity
alone, at ``imu_hz``; the ground truth (the integrated attitude, positions at zero) at ``gt_hz`` with gaps of
``gap_s`` (a motion capture that lost the body), as a mocap CSV.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import yaml

from lgc_jax.data import spec

GRAVITY = 9.81


@dataclasses.dataclass(frozen=True)
class Calibration:
    """The IMU's gyro model: ``gyro = M w + b + N(0, noise^2 rate)``."""

    m_3x3: tuple[tuple[float, float, float], ...]
    bias_3: tuple[float, float, float]
    gyro_noise: float = 2e-4  # rad/s/sqrt(Hz)
    acc_noise: float = 2e-3  # m/s^2/sqrt(Hz)

    @staticmethod
    def example() -> Calibration:
        scale = np.diag([1.02, 0.97, 1.01])
        misalign = np.array([[1.0, 0.01, -0.02], [0.015, 1.0, 0.01], [-0.01, 0.02, 1.0]])
        return Calibration(tuple(map(tuple, (misalign @ scale).tolist())), (0.02, -0.015, 0.03))

    def inverse(self) -> tuple[np.ndarray, np.ndarray]:
        """``(A, c)`` with ``w = A gyro + c`` (noise aside): what the ``calibration`` variant should learn."""
        a = np.linalg.inv(np.asarray(self.m_3x3))
        return a, -a @ np.asarray(self.bias_3)


def _rotvec_exp(v_Nx3: np.ndarray) -> np.ndarray:
    """[N, 3, 3] Rodrigues' formula, float64."""
    theta = np.linalg.norm(v_Nx3, axis=1)[:, None, None]
    k = np.zeros((len(v_Nx3), 3, 3))
    k[:, 0, 1], k[:, 0, 2], k[:, 1, 2] = -v_Nx3[:, 2], v_Nx3[:, 1], -v_Nx3[:, 0]
    k = k - k.transpose(0, 2, 1)
    small = theta < 1e-8
    a = np.where(small, 1.0, np.sin(theta) / np.where(small, 1.0, theta))
    b = np.where(small, 0.5, (1 - np.cos(theta)) / np.where(small, 1.0, theta**2))
    return np.eye(3) + a * k + b * k @ k


def _quat_wxyz(r_Nx3x3: np.ndarray) -> np.ndarray:
    """[N, 4] (w, x, y, z) of proper rotations (Shepperd's method on the largest of the four)."""
    q = np.empty((len(r_Nx3x3), 4))
    tr = np.trace(r_Nx3x3, axis1=1, axis2=2)
    cands = np.stack([tr, r_Nx3x3[:, 0, 0], r_Nx3x3[:, 1, 1], r_Nx3x3[:, 2, 2]], axis=1)
    for i, r in enumerate(r_Nx3x3):
        j = int(np.argmax(cands[i]))
        if j == 0:
            s = 2 * np.sqrt(1 + tr[i])
            q[i] = [s / 4, (r[2, 1] - r[1, 2]) / s, (r[0, 2] - r[2, 0]) / s, (r[1, 0] - r[0, 1]) / s]
        else:
            a, b, c = j - 1, j % 3, (j + 1) % 3
            s = 2 * np.sqrt(1 + r[a, a] - r[b, b] - r[c, c])
            v = np.empty(3)
            v[a], v[b], v[c] = s / 4, (r[b, a] + r[a, b]) / s, (r[c, a] + r[a, c]) / s
            q[i] = [(r[c, b] - r[b, c]) / s, *v]
    return q


def sequence(truth: Calibration, seconds: float, imu_hz: float, seed: int, rest_s: float = 2.0):
    """(t [N], gyro [N, 3], acc [N, 3], rotations [N, 3, 3] body -> world) of one recording."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * imu_hz)) / imu_hz
    freqs, amps, phases = rng.uniform(0.05, 1.5, (3, 4)), rng.uniform(0.1, 0.6, (3, 4)), rng.uniform(0, 2 * np.pi, (3, 4))
    moving = np.clip((t - rest_s) / 2.0, 0.0, 1.0)[:, None]  # ramps up from rest over 2 s
    w = moving * np.sum(amps[None] * np.sin(2 * np.pi * freqs[None] * t[:, None, None] + phases[None]), axis=2)  # [N, 3]
    rots = np.empty((len(t), 3, 3))
    rots[0] = np.eye(3)
    steps = _rotvec_exp(w[:-1] / imu_hz)
    for n in range(len(t) - 1):
        rots[n + 1] = rots[n] @ steps[n]
    noise = lambda density: density * np.sqrt(imu_hz) * rng.standard_normal((len(t), 3))
    gyro = w @ np.asarray(truth.m_3x3).T + np.asarray(truth.bias_3) + noise(truth.gyro_noise)
    acc = np.einsum("nji,j->ni", rots, [0.0, 0.0, GRAVITY]) + noise(truth.acc_noise)
    return t, gyro, acc, rots


def write_dataset(root, truth: Calibration, sequences: int = 4, seconds: float = 120.0, imu_hz: float = 200.0,
                  gt_hz: float = 120.0, gap_s: tuple[float, float] = (30.0, 31.5), seed: int = 0) -> Path:
    """The dataset folder: ``seq<i>.csv`` (IMU) and ``seq<i>_gt.csv`` (mocap) per sequence, the first half of
    them ``train``, one ``validation``, the rest ``test``, and its ``dataset.yaml``."""
    root = Path(root)
    root.mkdir(parents=True, exist_ok=True)
    roles = {}
    for i in range(sequences):
        name = f"seq{i}"
        t, gyro, acc, rots = sequence(truth, seconds, imu_hz, seed + i)
        t0 = 1_700_000_000.0 + 1000.0 * i
        with open(root / f"{name}.csv", "w") as f:
            f.write("t,gx,gy,gz,ax,ay,az\n")
            np.savetxt(f, np.column_stack([t0 + t, gyro, acc]), delimiter=",", fmt="%.9f")
        k = np.arange(0, len(t), imu_hz / gt_hz).astype(int)  # the mocap samples at the IMU's clock (nearest)
        k = k[(t[k] < gap_s[0]) | (t[k] > gap_s[1])]
        with open(root / f"{name}_gt.csv", "w") as f:
            f.write("t,px,py,pz,qw,qx,qy,qz\n")
            np.savetxt(f, np.column_stack([t0 + t[k], np.zeros((len(k), 3)), _quat_wxyz(rots[k])]), delimiter=",", fmt="%.9f")
        roles[name] = {"role": "train" if i < sequences // 2 else "validation" if i == sequences // 2 else "test"}
    body = {"name": "synthetic", "imu": f"synthetic: M {truth.m_3x3}, b {truth.bias_3}", "rate_hz": imu_hz,
            "format": "csv", "sequences": roles}  # fmt: skip
    (root / spec.FILENAME).write_text(yaml.safe_dump(body, sort_keys=False))
    return root


def recover(truth: Calibration, root, epochs: int, sequences: int = 4, seconds: float = 120.0) -> dict:
    """Writes the dataset under ``root/data``, trains the ``calibration`` variant into ``root/run`` (resumed
    when it is there) and returns what was recovered: ``{"A", "c", "fitted_bias", "a_error", "c_error"}``."""
    from lgc_jax import config, data, evaluate, runs, train

    folder = write_dataset(Path(root) / "data", truth, sequences, seconds)
    cfg = config.load(config.ExperimentConfig, Path(__file__).resolve().parents[2] / "experiments" / "configs" / "dataset.yaml",
                      {"data": {"dataset": str(folder)}, "model": {"variant": "calibration"},
                       "train": {"epochs": epochs, "val_every": max(epochs // 4, 1)}})  # fmt: skip
    run = Path(root) / "run"
    train.train(cfg, run, resume=run.exists(), quiet=True)
    _, weights = runs.load_best_weights(run)
    a = np.eye(3) + np.asarray(weights.params["C"], np.float64)
    c = np.asarray(weights.params["b"], np.float64)
    a_true, c_true = truth.inverse()
    fitted = [np.asarray(evaluate.fitted_bias(s, evaluate.raw_gyro(s))) for s in data.load_sequences(str(folder), "train")]
    return {"A": a.tolist(), "c": c.tolist(), "fitted_bias": [f.tolist() for f in fitted],
            "a_error": float(np.abs(a - a_true).max()), "c_error": float(np.abs(c - c_true).max())}  # fmt: skip


def markdown(truth: Calibration, result: dict, how: str) -> str:
    a_true, c_true = truth.inverse()
    fmt = lambda m: "; ".join(" ".join(f"{v:+.4f}" for v in row) for row in np.atleast_2d(m))
    fitted = np.array(result["fitted_bias"])
    return "\n".join([
        "# A synthetic dataset folder: what training and tuning recover", "",
        f"Made by `{how}` (`lgc_jax.research.synthetic`). The gyro reads `M w + b + noise`; the `calibration`",
        "variant learns `w = A gyro + c` from the increment loss through the integration, trained on the folder's",
        "training sequences with `experiments/configs/dataset.yaml`; the estimator's prior is made of each training",
        "sequence's best constant bias fitted to its ground truth.", "",
        "| quantity | truth | recovered | largest error |", "| --- | --- | --- | --- |",
        f"| A = M^-1 (rows) | {fmt(a_true)} | {fmt(result['A'])} | {result['a_error']:.2e} |",
        f"| c = -M^-1 b (rad/s) | {fmt(c_true)} | {fmt(result['c'])} | {result['c_error']:.2e} |",
        f"| b, the best constant bias of each training sequence (rad/s) | {fmt(truth.bias_3)} | {fmt(fitted)} | "
        f"{np.abs(fitted - np.asarray(truth.bias_3)).max():.2e} |", "",
        "The constant bias absorbs the scale and misalignment's mean effect over each sequence's motion, so it is",
        "off from b by about |M - I| times the mean rate; the calibration variant models both.", ""])
