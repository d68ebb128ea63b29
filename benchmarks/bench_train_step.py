"""Training speed: one full training step on 6 EuRoC windows of 16,000 samples.

Run: ``python -m benchmarks.bench_train_step [--devices N] [--json PATH]``.

The step is the library's own (``lgc_jax.train.train_step``, jit-compiled, state donated): augmentation,
forward in train mode (batch statistics, dropout), the two-scale loss in float64, backward, Adam update.
Prints the compile time, the median step time, the projected wall time of the paper's 4,000 epochs, achieved
GFLOP/s (forward + backward ~ 3x ``model.forward_flops``) beside a large matrix product's GFLOP/s measured in
the same run, and peak memory. ``--devices 2`` shards the 6 windows over 2 CPU devices (``jax_num_cpu_devices``).

Findings (see ``bench_inference.py`` for the model's formulation): sharding the windows over 2 CPU devices
on 2 cores did not help (each op ran about twice as slowly, 0.46-0.52 s against 0.45 s); the float64 loss
costs ~15 ms of the step (``bench_loss_precision.py``). Quiet 2-core machine: 0.487 s a step (min 0.483, max
0.496), compile 6.4 s, 35.5 GFLOP/s against 345 GFLOP/s for a 2048^2 matrix product, peak RSS 1.8 GiB: the
step is bound by memory traffic of [6, 16510, C] activations and by XLA running its elementwise fusions and
tall-skinny products on one thread, not by arithmetic.
"""

from __future__ import annotations

import argparse
import atexit
import shutil
import sys
import tempfile
import time
from pathlib import Path

CONFIGS = Path(__file__).resolve().parents[1] / "experiments" / "configs"


def main() -> None:
    pre = argparse.ArgumentParser(add_help=False)
    pre.add_argument("--devices", type=int, default=1)
    devices = pre.parse_known_args()[0].devices
    from lgc_jax import runtime

    runtime.configure(devices=devices, x64=True)
    import jax

    cache_dir = tempfile.mkdtemp(prefix="lgc_jax_bench_cache_")  # empty: the first compile is cold
    atexit.register(shutil.rmtree, cache_dir, ignore_errors=True)
    jax.config.update("jax_compilation_cache_dir", cache_dir)
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)

    from benchmarks import common
    from lgc_jax import config as config_lib
    from lgc_jax import data, model, train

    p = common.parser(__doc__.splitlines()[0])
    p.add_argument("--devices", type=int, default=1, help="CPU devices to shard the 6 windows over")
    p.add_argument("--data-dir", default=None)
    args = common.parse(p)

    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / "euroc.yaml")
    seqs = data.load_sequences("euroc", "train", args.data_dir)
    place = train.Placement.over_devices(len(seqs))
    source = place.put_batch(data.train_source(seqs, cfg.data.window, cfg.data.max_offset))
    state = place.put_replicated(train.init_state(cfg, *data.normalisation(seqs)))
    step = jax.jit(train.train_step, static_argnums=0, donate_argnums=1)
    batch = data.sample_train_batch(source, jax.random.PRNGKey(0), cfg.data.window, cfg.data.max_offset)
    key = jax.random.PRNGKey(1)

    def compile_and_run(state):
        start = time.perf_counter()
        state, metrics = step(cfg, state, batch, key)
        common.block(metrics)
        return state, time.perf_counter() - start

    state, compile_s = compile_and_run(state)
    jax.clear_caches()  # a new process: the step comes back from the on-disk cache
    step = jax.jit(train.train_step, static_argnums=0, donate_argnums=1)
    state, compile_cached_s = compile_and_run(state)

    times = []
    for _ in range(args.repeats + 1):  # the first call after compiling is a warm-up
        start = time.perf_counter()
        state, metrics = step(cfg, state, batch, key)
        common.block(metrics)
        times.append(time.perf_counter() - start)
    times = sorted(times[1:])
    median = times[len(times) // 2]
    flops = 3 * model.forward_flops(cfg.model, len(seqs), cfg.data.window)
    common.report(
        {
            "devices": jax.device_count(),
            "windows": len(seqs),
            "window": cfg.data.window,
            "train_step_s": median,
            "train_step_min_s": times[0],
            "train_step_max_s": times[-1],
            "runs": len(times),
            "compile_s": compile_s,
            "compile_cached_s": compile_cached_s,
            "projected_4000_epochs_min": 4000 * median / 60,
            "achieved_gflops": flops / median / 1e9,
            "matmul_gflops": common.matmul_gflops(),
            "peak_rss_mib": common.peak_rss_mib(),
            "malloc_tuned": args.malloc_tuned,
        },
        args.json,
    )
    if args.profile:
        hlo_text = step.lower(cfg, state, batch, key).compile().as_text()
        carried = {"state": state}

        def call():
            carried["state"], metrics = step(cfg, carried["state"], batch, key)
            return metrics

        common.print_profile(common.profile_ops(call, hlo_text, top=args.profile))


if __name__ == "__main__":
    sys.exit(main())
