"""A screen (session 35, docs/accuracy.md): the generic offline fit trusting gravity more where the log rests, since a
rest holds the bias's vertical part, which gravity cannot see: the fit refitted, where the log rests, with a tighter
gravity (``GenericSettings.offline_gravity_std_rest``, ``OfflineConfig.gravity_std_rest``). Session 19 found a
tight gravity good for EuRoC's offline fit (its logs rest) and bad for TUM-VI (its rooms never rest: the prior and
gravity alone hold the vertical bias). A hand-held IMU that starts at rest (issue #27's third IMU) is both: TUM-VI's
rooms with a synthetic rest put before their first sample stand in for it (the gyro its best constant bias plus
white noise at TUM-VI's datasheet density, the accelerometer gravity at the first attitude plus noise, the ground
truth still).

Run from the repository root: python reports/generic/gravity-at-rest.py euroc|tumvi > OUT.txt
(gravity-at-rest-offline.txt holds both datasets, EuRoC first). The same screen of the online attitude form's gravity
after its first rest (``OnlineConfig.gravity_std_rest``, not adopted) was this script at commit 180ea5d, which had
that setting: ``python reports/generic/gravity-at-rest.py online euroc|tumvi`` there (gravity-at-rest-online.txt).
"""

import dataclasses
import sys

import numpy as np

from lgc_jax import bias, data, evaluate, so3
from lgc_jax.data import Sequence
from lgc_jax.research import generic

VALUES = (0.0, 0.01, 0.02, 0.03, 0.05)  # rad: offline_gravity_std_rest; 0: one pass
REST_S = (2.0, 10.0)
GYRO_NOISE, ACC_NOISE = 1.6e-4, 2.8e-3  # TUM-VI's IMU (BMI160) datasheet densities, rad/s/sqrt(Hz), m/s^2/sqrt(Hz)


def with_rest_before(seq: Sequence, seconds: float, rng) -> Sequence:
    """``seq`` with ``seconds`` of synthetic rest before its first sample, at its own rate."""
    dt = float(np.median(np.diff(seq.t)))
    k = int(round(seconds / dt))
    rots_gt = so3.quat_to_matrix_wxyz(np.asarray(seq.q_gt_wxyz, np.float64))
    bias_3 = np.asarray(bias.best_constant_bias(seq.gyro[:-1].astype(np.float64), np.diff(seq.t), rots_gt, seq.gt_valid))
    up = np.asarray(rots_gt[0]).T @ np.array([0.0, 0.0, bias.GRAVITY])
    gyro = bias_3 + rng.normal(0.0, GYRO_NOISE / np.sqrt(dt), (k, 3))
    acc = up + rng.normal(0.0, ACC_NOISE / np.sqrt(dt), (k, 3))
    still = lambda x: np.repeat(np.asarray(x)[:1], k, axis=0)
    return Sequence(f"{seq.name}+rest{seconds:g}s", np.concatenate([seq.t[0] - dt * np.arange(k, 0, -1), seq.t]),
                    np.concatenate([gyro, seq.gyro]).astype(np.float32), np.concatenate([acc, seq.acc]).astype(np.float32),
                    np.concatenate([still(seq.q_gt_wxyz), seq.q_gt_wxyz]), np.concatenate([still(seq.p_gt), seq.p_gt]),
                    np.concatenate([np.zeros((k, 3), np.float32), seq.v_gt]), np.concatenate([np.ones(k, bool), seq.gt_valid]),
                    seq.dataset)


def main():
    dataset = sys.argv[1]
    settings = bias.generic_settings()
    rng = np.random.default_rng(0)
    groups = {split: [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, split)] for split in ("train", "test")}
    if dataset == "tumvi":
        groups |= {f"{split}+rest{s:g}s": [evaluate.evaluation_window(with_rest_before(w, s, rng)) for w in groups[split]]
                   for s in REST_S for split in ("train", "test")}  # fmt: skip
    print(f"generic offline AOE (deg), gravity_std_rest in {VALUES} (0: one pass, as shipped before this screen)")
    for group, windows in groups.items():
        rows = {v: generic._aoe(windows, generic.generic_method(dataclasses.replace(settings, offline_gravity_std_rest=v), "offline"))
                for v in VALUES}  # fmt: skip
        for w in windows:
            print(f"{dataset} {group} {w.name:22s} " + " ".join(f"{rows[v][w.name]:7.3f}" for v in VALUES), flush=True)
        print(f"{dataset} {group} {'mean':22s} " + " ".join(f"{np.mean(list(rows[v].values())):7.3f}" for v in VALUES), flush=True)


if __name__ == "__main__":
    main()
