"""Gradients through the attitude integrator: fit a gyro bias and misalignment, and the Jacobian of the attitude.

    python -m experiments.grad_through_integration [--data-dir D] [--sequence V1_01_easy] [--seconds 40]

The corrected gyro is ``w = (I + M) w_raw - b`` (12 numbers: the calibration baseline's). Its loss is the mean
squared angle between the integrated attitude ``R_{n+1} = R_n exp(w_n dt_n)`` and the ground truth over the first
``--seconds``; ``jax.grad`` goes back through every product of ``lgc_jax.integrate.integrate``'s scan, and Adam
descends it. The fit is then scored on the whole sequence, most of which it never saw. Last, ``jax.jacfwd``
gives ``d log(R_T) / d w_n`` for the rates of one second, checked against a finite difference.
"""

from __future__ import annotations

import argparse
import time
from pathlib import Path


def main(argv: list[str] | None = None) -> None:
    p = argparse.ArgumentParser(prog="python -m experiments.grad_through_integration", description=__doc__.split("\n")[0])
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding euroc/<sequence>.npz")
    p.add_argument("--sequence", default="V1_01_easy", help="EuRoC sequence (default: %(default)s)")
    p.add_argument("--seconds", type=float, default=40.0, help="length of the fitted window, s (default: %(default)s)")
    p.add_argument("--steps", type=int, default=300, help="Adam steps (default: %(default)s)")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    import jax
    import jax.numpy as jnp
    import numpy as np
    import optax

    from lgc_jax import data, integrate, metrics, so3

    seq = data.load_sequences("euroc", [args.sequence], args.data_dir)[0]
    gyro_Nx3 = jnp.asarray(seq.gyro, jnp.float64)
    dt_Nm1 = jnp.asarray(np.diff(seq.t))
    rots_gt_Nx3x3 = so3.quat_to_matrix_wxyz(jnp.asarray(seq.q_gt_wxyz, jnp.float64))
    n = int(args.seconds * seq.rate_hz)  # rates fitted: samples 0 .. n - 1, attitudes 0 .. n

    def attitude(theta, stop):
        """``[stop + 1, 3, 3]`` from the ground truth at sample 0 with the corrected rates of samples ``< stop``."""
        rates = gyro_Nx3[:stop] @ (jnp.eye(3) + theta["M"]).T - theta["b"]
        return integrate.integrate(rates, dt_Nm1[:stop], rots_gt_Nx3x3[0])

    def loss(theta):
        return jnp.mean(metrics.orientation_errors(attitude(theta, n), rots_gt_Nx3x3[: n + 1]) ** 2)

    optimiser = optax.adam(optax.cosine_decay_schedule(3e-3, args.steps))

    @jax.jit
    def step(theta, opt_state):
        value, grads = jax.value_and_grad(loss)(theta)
        updates, opt_state = optimiser.update(grads, opt_state)
        return optax.apply_updates(theta, updates), opt_state, value

    theta = {"M": jnp.zeros((3, 3)), "b": jnp.zeros(3)}
    raw = theta
    opt_state = optimiser.init(theta)
    start = time.perf_counter()
    for i in range(args.steps):
        theta, opt_state, value = step(theta, opt_state)
        if i % 50 == 0 or i == args.steps - 1:
            print(f"step {i:4d}: loss {float(value):.3e} rad^2 (RMS {np.degrees(np.sqrt(float(value))):.3f} deg)")
    print(f"{args.steps} steps through {n} integration steps in {time.perf_counter() - start:.1f} s")
    print(f"bias b = {np.array2string(np.asarray(theta['b']), precision=5)} rad/s")
    print(f"misalignment and scale M =\n{np.array2string(np.asarray(theta['M']), precision=5)}")
    end = seq.n - 1
    for name, th in (("raw gyro", raw), ("fitted", theta)):
        fit = metrics.aoe_deg(attitude(th, n), rots_gt_Nx3x3[: n + 1])
        whole = metrics.aoe_deg(attitude(th, end), rots_gt_Nx3x3)
        span = f"{float(seq.t[-1] - seq.t[0]):.0f} s"
        print(f"{name:>8}: AOE {float(fit):7.3f} deg on the fitted {args.seconds:g} s, {float(whole):7.3f} deg on all {span}")

    # d log(R_T) / d w_n over one second: [3, T, 3]. Each 3x3 block is J_r^-1(log R_T) R_{n+1..T}^T dt_n, the
    # same matrix rotated: its singular values are those of J_r^-1 times dt for every n.
    m = int(seq.rate_hz)
    rates = gyro_Nx3[:m] @ (jnp.eye(3) + theta["M"]).T - theta["b"]
    final = lambda w: so3.log(integrate.integrate(w, dt_Nm1[:m], rots_gt_Nx3x3[0])[-1])
    jac = jax.jacfwd(final)(rates)
    eps, k = 1e-6, m // 2
    bump = jnp.zeros_like(rates).at[k, 2].set(eps)
    fd = (final(rates + bump) - final(rates - bump)) / (2 * eps)
    sv = np.linalg.svd(np.moveaxis(np.asarray(jac), 1, 0), compute_uv=False) / np.asarray(dt_Nm1[:m])[:, None]
    print(f"jacfwd of log R_T wrt the {m} x 3 rates of the first second: shape {jac.shape}; "
          f"column ({k}, z) minus a finite difference: {float(jnp.max(jnp.abs(jac[:, k, 2] - fd))):.1e}")
    print(f"singular values / dt of its blocks: {np.array2string(sv[0], precision=4)} at n = 0, "
          f"spread {float(np.ptp(sv, axis=0).max()):.1e} over n")

if __name__ == "__main__":
    main()
