"""Does the loss need float64? Loss value, gradient and time in float32 vs float64 on real EuRoC windows.

Run: ``python -m benchmarks.bench_loss_precision [--json PATH]``.

The rates fed to the loss are the ground-truth rates plus a fraction ``f`` of the raw gyro's error
(``w_gt + f (w_raw - w_gt)``): ``f = 1`` is the untrained raw gyro, ``f = 0.01`` roughly a well-trained model
(residuals of ~1e-4 rad a block). For each, the relative error of the float32 loss and of its gradient with
respect to the rates are measured against float64, and the forward+backward time of each on 6 windows of
16,000 samples.

Measured on the 2-core CPU machine (median of 7):

| rates             | loss (f64) | float32 loss rel. err | float32 gradient rel. err |
| ----------------- | ---------- | --------------------- | ------------------------- |
| raw gyro, f = 1   | 0.257      | 1.4e-5                | 1.1e-5                    |
| f = 0.1           | 2.57e-3    | 4.5e-7                | 1.1e-4                    |
| f = 0.01          | 2.57e-5    | 6.1e-6                | 1.1e-3                    |

Loss + gradient take 19 ms in float32 and 34 ms in float64 (6 x 16,000), against ~300+ ms for the network's
forward and backward. Float32 rounding of 3x3 products is ~1e-7 rad against residuals of ~1e-4 rad, so the
gradient of a well-trained model is off by ~0.1 % in float32: the default stays float64 (as the reference),
at a cost of ~15 ms a step; ``loss.dtype: float32`` is available.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np

from benchmarks import common
from lgc_jax import data, losses, so3

WINDOW = 16_000


def main() -> None:
    args = common.parse(common.parser(__doc__.splitlines()[0]))
    jax.config.update("jax_enable_x64", True)
    seqs = data.load_sequences("euroc", "train")
    batch = data.sample_train_batch(data.train_source(seqs, WINDOW), jax.random.PRNGKey(0), WINDOW)
    rots = so3.quat_to_matrix_wxyz(batch.q_gt_wxyz.astype(jnp.float64))
    rates_gt = so3.log(so3.relative(rots[:, :-1], rots[:, 1:])) / batch.dt.astype(jnp.float64)[..., None]
    raw = batch.imu[..., :3].astype(jnp.float64)

    def loss_and_grad(dtype):
        cfg = dataclasses.replace(losses.LossConfig(), dtype=dtype)
        f = lambda r: losses.increment_loss(r, batch.dt, batch.q_gt_wxyz, batch.valid, cfg)
        return jax.jit(jax.value_and_grad(f))

    runs = {dtype: loss_and_grad(dtype) for dtype in ("float32", "float64")}
    figures = {}
    for fraction in (1.0, 0.1, 0.01):
        rates = (rates_gt + fraction * (raw - rates_gt)).astype(jnp.float32)
        (l64, g64), (l32, g32) = runs["float64"](rates), runs["float32"](rates)
        g64, g32 = np.asarray(g64, np.float64), np.asarray(g32, np.float64)
        figures[f"f{fraction:g}_loss"] = float(l64)
        figures[f"f{fraction:g}_loss_rel_err_f32"] = abs(float(l32) - float(l64)) / float(l64)
        figures[f"f{fraction:g}_grad_rel_err_f32"] = float(np.linalg.norm(g32 - g64) / np.linalg.norm(g64))
    rates = rates_gt.astype(jnp.float32)
    for dtype, run in runs.items():
        figures[f"loss_grad_{dtype}_s"] = common.time_call(lambda run=run: run(rates), repeats=args.repeats)["median_s"]
    figures["peak_rss_mib"] = common.peak_rss_mib()
    common.report(figures, args.json)


if __name__ == "__main__":
    main()
