"""Streaming inference on one core: time per 200-sample chunk (one second of EuRoC data) of ``Streamer.step``.

Run: ``python -m benchmarks.bench_stream [--json PATH] [--variant causal] [--chunk 200] [--chunks 300]``.

A robot runs the streamer beside other work, so this measures one core: before JAX starts, the process is
pinned to one CPU (``os.sched_setaffinity``, as ``taskset -c 0`` would) and XLA is told to use one thread
(``XLA_FLAGS=--xla_cpu_multi_thread_eigen=false intra_op_parallelism_threads=1``). After a warm-up (the
compile, then the first chunks, which also run the start window), it reports the median over ``--chunks``
steps, each waited for, and the real-time factor (seconds of data per second of compute).

Measured (shared 2-core Intel Xeon, load ~5, jax 0.10.2): 1.03 ms per 200-sample chunk for faithful,
1.01 ms for causal (median of 300; p90 1.1 ms), about 1000 times faster than real time; one sample per step
(``--chunk 1``) costs 0.81 ms, the price of re-running the 532-sample history for every sample.
"""

from __future__ import annotations

import os

# Before JAX is imported (benchmarks.common imports it): one core, one XLA thread.
_CORE = min(os.sched_getaffinity(0))
os.sched_setaffinity(0, {_CORE})
os.environ["XLA_FLAGS"] = " ".join(
    [os.environ.get("XLA_FLAGS", ""), "--xla_cpu_multi_thread_eigen=false", "intra_op_parallelism_threads=1"]
).strip()

import statistics  # noqa: E402
import time  # noqa: E402

import jax  # noqa: E402
import numpy as np  # noqa: E402

from benchmarks import common  # noqa: E402
from lgc_jax import model, stream  # noqa: E402

RATE_HZ = 200.0


def main() -> None:
    p = common.parser(__doc__.splitlines()[0])
    p.add_argument("--variant", default="faithful", choices=model.VARIANTS)
    p.add_argument("--chunk", type=int, default=200, help="samples per step (default: 200, one second)")
    p.add_argument("--chunks", type=int, default=300, help="timed steps (median reported)")
    args = common.parse(p)

    cfg = model.ModelConfig(variant=args.variant)
    streamer = stream.Streamer(cfg, *model.init(cfg, jax.random.key(0), common.EUROC_MEAN, common.EUROC_STD))
    warmup = 10
    noise = np.random.default_rng(0).standard_normal(((warmup + args.chunks) * args.chunk, 6))
    imu = (common.EUROC_MEAN + common.EUROC_STD * noise).astype(np.float32).reshape(-1, args.chunk, 6)

    state = streamer.init()
    compile_s = common.time_compile(lambda: streamer.step(state, imu[0]))
    times = []
    for i, chunk in enumerate(imu):
        start = time.perf_counter()
        state, rates = streamer.step(state, chunk)
        common.block(rates)
        if i >= warmup:
            times.append(time.perf_counter() - start)
    median = statistics.median(times)
    common.report(
        {
            "variant": args.variant,
            "chunk_samples": args.chunk,
            "cpu_core": _CORE,
            "compile_s": compile_s,
            "step_median_ms": median * 1e3,
            "step_min_ms": min(times) * 1e3,
            "step_p90_ms": float(np.percentile(times, 90)) * 1e3,
            "steps_timed": len(times),
            "realtime_factor": args.chunk / RATE_HZ / median,
            "lag_samples": streamer.lag,
        },
        args.json,
    )


if __name__ == "__main__":
    main()
