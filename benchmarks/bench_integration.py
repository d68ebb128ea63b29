"""Integration speed: R_{n+1} = R_n exp(w_n dt_n) over a 30,000-sample sequence.

Run: ``python -m benchmarks.bench_integration [--json PATH]``.

Prints, for ``lax.scan`` and ``lax.associative_scan`` in float32 and float64, the compile time, the median
time once compiled, and the maximum angle error against a float64 plain-numpy sequential loop timed in the
same run. Target (issue 2): under 2 ms a sequence once compiled.

Findings on the 2-core CPU machine (see the closing notes for the figures):
* ``scan`` is the faster schedule here (1.4-2.1 ms, i.e. ~50-70 ns a step): the per-step work is one 3x3
  product, while ``associative_scan`` does ~2x the products plus slicing at each of its 15 levels (2.5-3.7 ms).
* ``scan(..., unroll=k)`` did not help: 3.4-4.7 ms for k in 4, 8, 16, 32 against 1.4 ms for k = 1.
* ``associative_scan`` is the more accurate in float32 (rounding grows with log T instead of T).
"""

from __future__ import annotations

import time

import jax
import jax.numpy as jnp
import numpy as np
from scipy.spatial.transform import Rotation

from benchmarks import common
from lgc_jax import integrate, so3

T = 30_000


def numpy_loop(rates_Tx3: np.ndarray, dt_T: np.ndarray, rot0: np.ndarray) -> np.ndarray:
    omegas = Rotation.from_rotvec(rates_Tx3 * dt_T[:, None]).as_matrix()
    rots = np.empty((len(rates_Tx3) + 1, 3, 3))
    rots[0] = rot0
    for n, omega in enumerate(omegas):
        rots[n + 1] = rots[n] @ omega
    return rots


def main() -> None:
    args = common.parse(common.parser(__doc__.splitlines()[0]))
    jax.config.update("jax_enable_x64", True)
    rng = np.random.default_rng(0)
    rates = np.cumsum(rng.normal(size=(T, 3)) * 0.006, axis=0) + rng.normal(size=(T, 3)) * 0.05
    dt = 0.005 + rng.uniform(-1e-4, 1e-4, T)
    rot0 = Rotation.from_rotvec([0.3, -1.0, 2.0]).as_matrix()

    reference = numpy_loop(rates, dt, rot0)
    figures = {"samples": T}
    loop_times = []
    for _ in range(3):
        start = time.perf_counter()
        numpy_loop(rates, dt, rot0)
        loop_times.append(time.perf_counter() - start)
    figures["numpy_loop_s"] = float(np.median(loop_times))

    for dtype in ("float32", "float64"):
        args_jax = (jnp.array(rates, dtype), jnp.array(dt, dtype), jnp.array(rot0, dtype))
        for method in integrate.METHODS:
            run = lambda args=args_jax, method=method: integrate.integrate(*args, method=method)
            key = f"{method}_{dtype}"
            figures[f"{key}_compile_s"] = common.time_compile(run)
            figures[f"{key}_s"] = common.time_call(run, repeats=args.repeats)["median_s"]
            errors = so3.geodesic_angle(jnp.array(reference), jnp.asarray(run(), jnp.float64))
            figures[f"{key}_max_angle_error_rad"] = float(errors.max())
            figures[f"{key}_speedup_vs_numpy"] = figures["numpy_loop_s"] / figures[f"{key}_s"]
    figures["peak_rss_mib"] = common.peak_rss_mib()
    common.report(figures, args.json)


if __name__ == "__main__":
    main()
