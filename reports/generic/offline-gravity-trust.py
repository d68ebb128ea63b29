"""Tried and left (docs/accuracy.md, session 19): how much the generic offline fit should trust gravity, measured
from the log itself. Each sequence's fit as shipped (pass 1), then refit from pass 1's solution (pass 2):
- "rms<floor>x<mult>": gravity std = max(floor, mult x the RMS of pass 1's window residuals);
- "g<std>a<sa>": gravity std fixed, with a joint accelerometer bias (prior std sa, m/s^2; 0: none).
Run from the repository root: python reports/generic/offline-gravity-trust.py [DATASET ...] > OUT.txt (default both;
each fit compiles its own program, and one process of all 17 sequences ran XLA out of section memory after 12:
offline-gravity-trust.txt holds EuRoC's, offline-gravity-trust-tumvi.txt TUM-VI's, from `... tumvi`).
"""

import dataclasses
import sys

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax import bias, data, evaluate, so3
from lgc_jax.research import generic

jax.config.update("jax_enable_x64", True)


def fit(config: bias.OfflineConfig, gyro, acc, dt, prior, cov, p_init, acc_std: float):
    """The offline fit (bias.offline_bias's residuals) of p = [gyro bias (3), tilt (2), acc bias (3)] from p_init;
    acc_std 0: no acc bias. Returns p and the RMS of its window residuals."""
    m = config.rest.block
    gyro_blocks, acc_blocks = bias.blocks(gyro, m), bias.blocks(acc[:-1], m)
    rest = bias.rest_blocks(config.rest, gyro_blocks, acc_blocks, prior)
    n_rest = rest.sum()
    chol = jnp.linalg.cholesky(bias.prior_covariance(config.prior_std, cov))
    rest_mean = jnp.where(n_rest > 0, (gyro_blocks.mean(1) * rest[:, None]).sum(0) / jnp.maximum(n_rest, 1), prior)
    rest_s = n_rest * m * dt.mean()
    rot_init = bias.tilt_from_acc(acc[: config.tilt_samples].mean(0))

    def directions(p):
        rot0 = so3.exp(jnp.concatenate([p[3:5], jnp.zeros(1)])) @ rot_init
        force = bias.window_forces(gyro - p[:3], dt, acc - p[5:], rot0, config.window)
        return (force / jnp.linalg.norm(force, axis=-1, keepdims=True))[:, :2]

    def residuals(p):
        return jnp.concatenate([directions(p).ravel() / config.gravity_std, (rest_mean - p[:3]) * jnp.sqrt(rest_s) / config.rest_std,
                                jax.scipy.linalg.solve_triangular(chol, p[:3] - prior, lower=True),
                                p[5:] / acc_std if acc_std else p[5:] * 1e9])  # fmt: skip

    p, _ = bias._levenberg_marquardt(jax.jit(residuals), jnp.asarray(p_init), config.iterations)
    return np.asarray(p), float(jnp.sqrt(jnp.mean(directions(p) ** 2)))


def sequence_scores(w, settings: bias.GenericSettings) -> dict[str, float]:
    """The AOE of each variant on the evaluation window ``w``, and pass 1's residual RMS."""
    est = generic.generic_for(w, settings)
    off = est.offline
    gyro, acc, dt = w.gyro[:-1].astype(np.float64), w.acc.astype(np.float64), np.diff(w.t)
    prior, cov = est._prior(off.prior_weight)

    def aoe(p):
        return evaluate.score(evaluate.reference(w), evaluate.attitude(w, gyro - p[:3]))["aoe_deg"]

    p1, rms = fit(off, gyro, acc, dt, prior, cov, np.zeros(8), 0.0)
    row = {"residual_rms": rms, "shipped": aoe(p1)}
    for floor in (0.01, 0.03):
        for mult in (1.0, 2.0):
            config = dataclasses.replace(off, gravity_std=max(floor, mult * rms))
            row[f"rms{floor:g}x{mult:g}"] = aoe(fit(config, gyro, acc, dt, prior, cov, p1, 0.0)[0])
    for gravity_std in (0.1, 0.03):
        for acc_std in (0.0, 0.05, 0.3):
            config = dataclasses.replace(off, gravity_std=gravity_std)
            row[f"g{gravity_std:g}a{acc_std:g}"] = aoe(fit(config, gyro, acc, dt, prior, cov, p1, acc_std)[0])
    return row


def main():
    settings = bias.generic_settings()
    datasets = sys.argv[1:] or ["euroc", "tumvi"]
    rows = {}
    for ds in datasets:
        for split in ("train", "test"):
            for seq in data.load_sequences(ds, split):
                w = evaluate.evaluation_window(seq)
                rows[ds, split, w.name] = row = sequence_scores(w, settings)
                print(ds, split, w.name, " ".join(f"{k} {v:.3f}" for k, v in row.items()), flush=True)
    for ds in datasets:
        for split in ("train", "test"):
            group = [v for k, v in rows.items() if k[:2] == (ds, split)]
            print("mean", ds, split, " ".join(f"{k} {np.mean([r[k] for r in group]):.3f}" for k in group[0]))


if __name__ == "__main__":
    main()
