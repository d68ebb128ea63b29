"""Shared benchmark helpers: timing medians, the machine's matmul GFLOP/s, peak memory, JSON output.

Every benchmark warms up (compiles) first, then times several runs and reports the median, because the
machines these run on are shared and noisy.
"""

from __future__ import annotations

import argparse
import collections
import glob
import gzip
import json
import os
import platform
import re
import resource
import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

# EuRoC's published normalisation factors (SPEC.md section 2): realistic input scales for synthetic IMU data.
EUROC_MEAN = np.array([0.01734, 0.02799, 0.07248, 9.2166, -0.004154, -3.2857], np.float32)
EUROC_STD = np.array([0.3047, 0.2667, 0.2077, 1.3101, 0.6130, 0.9021], np.float32)


def block(x):
    """Waits for every array in a pytree (JAX dispatch is asynchronous)."""
    return jax.block_until_ready(x)


def time_call(fn: Callable[[], object], repeats: int = 7, warmup: int = 1) -> dict:
    """Median / min / max wall seconds of ``fn()`` over ``repeats`` runs after ``warmup`` runs."""
    for _ in range(warmup):
        block(fn())
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        block(fn())
        times.append(time.perf_counter() - start)
    return {"median_s": statistics.median(times), "min_s": min(times), "max_s": max(times), "runs": repeats}


def time_compile(fn: Callable[[], object]) -> float:
    """Seconds of the first call (trace + compile + one run) of a jitted function."""
    start = time.perf_counter()
    block(fn())
    return time.perf_counter() - start


def matmul_gflops(n: int = 2048, repeats: int = 5) -> float:
    """float32 GFLOP/s of an n x n matrix product through XLA: the practical ceiling of this CPU."""
    a = jax.random.normal(jax.random.key(0), (n, n), jnp.float32)
    f = jax.jit(lambda x: x @ x)
    stats = time_call(lambda: f(a), repeats=repeats)
    return 2.0 * n**3 / stats["median_s"] / 1e9


def memory_gbps(mib: int = 512, repeats: int = 5) -> float:
    """GB/s (10^9 bytes read + written) of XLA streaming a ``mib``-MiB float32 array in place (``x * c``).

    The practical ceiling of memory traffic here: the input is donated, so no page is faulted in the loop.
    """
    f = jax.jit(lambda x: x * 1.000001, donate_argnums=0)
    box = [jnp.ones((mib * 2**18,), jnp.float32)]

    def call():
        box[0] = f(box[0])
        return box[0]

    stats = time_call(call, repeats=repeats)
    return 2 * mib * 2**20 / stats["median_s"] / 1e9


def bytes_accessed(compiled) -> float:
    """XLA's estimate of the bytes a compiled program reads and writes (its cost analysis), 0 if unknown."""
    cost = compiled.cost_analysis()
    cost = cost[0] if isinstance(cost, (list, tuple)) else cost
    return float((cost or {}).get("bytes accessed", 0.0))


def limit_figures(flops: float, nbytes: float, seconds: float, stream_mib: int) -> dict:
    """The achieved fraction of this machine's limits: FLOP/s against a large float32 matrix product's, bytes
    moved (``bytes_accessed``) per second against ``memory_gbps(stream_mib)``; the larger fraction says which
    limit binds. ``stream_mib``: about the size of the program's large tensors, since the rate depends on
    where they live (2-core VM: ~45 GB/s streaming 16 MiB, which stays in the L3, ~7-13 GB/s for 64 MiB and
    more, loaded machine)."""
    matmul, memory = matmul_gflops(), memory_gbps(stream_mib)
    return {
        "achieved_gflops": flops / seconds / 1e9,
        "matmul_gflops": matmul,
        "fraction_of_matmul_rate": flops / seconds / 1e9 / matmul,
        "xla_bytes_accessed_gb": nbytes / 1e9,
        "achieved_gbps": nbytes / seconds / 1e9,
        "memory_gbps": memory,
        "stream_mib": stream_mib,
        "fraction_of_memory_bandwidth": nbytes / seconds / 1e9 / memory,
        "time_at_matmul_rate_s": flops / (matmul * 1e9),
        "time_at_memory_bandwidth_s": nbytes / (memory * 1e9),
    }


def profile_ops(call: Callable[[], object], hlo_text: str, runs: int = 3, top: int = 25) -> list[dict]:
    """Where a compiled call spends its time: the ``top`` XLA ops by wall time per call.

    Traces ``runs`` calls of ``call()`` (an already compiled function) with the JAX profiler and joins the
    trace events with ``hlo_text``, its optimised HLO (``jitted.lower(...).compile().as_text()``), for
    each op's result shape and the jaxpr op it came from. An op's event spans its execution on the
    calling thread; work that Eigen hands to its own threads is under-counted.
    """
    described = {}
    for m in re.finditer(r"^\s*(?:ROOT )?%?([\w.\-]+) = (\S+?)(?:\{[^ ]*\})? [\w-]+\(.*$", hlo_text, re.MULTILINE):
        op_name = re.search(r'op_name="([^"]+)"', m[0])
        described[m[1]] = (m[2], op_name[1] if op_name else "")
    with tempfile.TemporaryDirectory() as trace_dir:
        with jax.profiler.trace(trace_dir, create_perfetto_trace=True):
            for _ in range(runs):
                block(call())
        (path,) = glob.glob(f"{trace_dir}/**/*.trace.json.gz", recursive=True)
        with gzip.open(path) as f:
            events = json.load(f)["traceEvents"]
    total_us, calls = collections.Counter(), collections.Counter()
    for e in events:
        if e.get("ph") == "X" and e["name"] in described:
            total_us[e["name"]] += e["dur"]
            calls[e["name"]] += 1
    return [
        {"op": name, "ms": us / runs / 1e3, "calls": calls[name] // runs, "shape": described[name][0],
         "from": described[name][1].removeprefix("jit(")}
        for name, us in total_us.most_common(top)
    ]  # fmt: skip


def print_profile(rows: list[dict]) -> None:
    print(f"{'ms/call':>8} {'calls':>5}  {'op':<34} {'shape':<22} from")
    for r in rows:
        print(f"{r['ms']:8.2f} {r['calls']:5d}  {r['op']:<34} {r['shape']:<22} {r['from'][:60]}")


def peak_rss_mib() -> float:
    """Peak resident memory of this process so far (MiB)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def machine() -> dict:
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "jax": jax.__version__,
        "devices": [str(d) for d in jax.devices()],
        "cpu_count": os.cpu_count(),
    }


def parser(description: str) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(description=description)
    p.add_argument("--json", type=Path, default=None, help="also write the figures to this JSON file")
    p.add_argument("--repeats", type=int, default=7, help="timed runs after warm-up (median reported)")
    p.add_argument("--profile", type=int, default=0, metavar="N", help="also print the N slowest XLA ops of a call")
    p.add_argument(
        "--allocator", choices=ALLOCATORS, default=None,
        help="glibc's malloc as it is, tuned heap (lgc_jax.runtime.tune_malloc) or transparent huge pages "
        "(lgc_jax.runtime.use_transparent_hugepages); default: what the lgc_jax entry point for this task uses",
    )  # fmt: skip
    return p


ALLOCATORS = ("default", "tuned", "hugepages")


def parse(p: argparse.ArgumentParser, allocator: str = "tuned") -> argparse.Namespace:
    """Parses the command line and sets up the allocator (``--allocator``, else ``allocator``).

    Call first thing in ``main``: "hugepages" restarts the process (glibc reads that setting at start-up)
    and "tuned" must come before any large allocation.
    """
    from lgc_jax import runtime

    args = p.parse_args()
    args.allocator = args.allocator or allocator
    if args.allocator == "hugepages":
        runtime.use_transparent_hugepages()
        if runtime.HUGETLB_TUNABLE not in os.environ.get("GLIBC_TUNABLES", ""):
            args.allocator = "default"  # this machine cannot have them (see use_transparent_hugepages)
    elif args.allocator == "tuned" and not runtime.tune_malloc():
        args.allocator = "default"
    return args


def report(figures: dict, json_path: Path | None) -> None:
    """Prints ``figures`` one per line and writes them (plus the machine description) as JSON."""
    for key, value in figures.items():
        if isinstance(value, float):
            print(f"{key:>32}: {value:.6g}")
        else:
            print(f"{key:>32}: {value}")
    if json_path is not None:
        json_path.parent.mkdir(parents=True, exist_ok=True)
        payload = dict(figures, machine=machine())
        json_path.write_text(json.dumps(payload, indent=2, default=_jsonable) + "\n")
        print(f"wrote {json_path}")


def _jsonable(x):
    if isinstance(x, (np.floating, np.integer)):
        return x.item()
    raise TypeError(type(x))
