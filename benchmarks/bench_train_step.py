"""Training speed: one full training step on 6 EuRoC windows of 16,000 samples.

Run: ``python -m benchmarks.bench_train_step [--devices N] [--json PATH] [--allocator A] [--profile N]``.

The step is the library's own (``lgc_jax.train.train_step``, jit-compiled, state donated): augmentation,
forward in train mode (batch statistics, dropout), the two-scale loss in float64, backward, Adam update.
Prints the compile time, the median step time, the projected wall time of the paper's 4,000 epochs, achieved
GFLOP/s (forward + backward ~ 3x ``model.forward_flops``) beside a large matrix product's GFLOP/s measured in
the same run, and peak memory. ``--devices 2`` shards the 6 windows over 2 CPU devices (``jax_num_cpu_devices``).

By default it runs as training does, with transparent huge pages (``lgc_jax.runtime.use_transparent_hugepages``,
which restarts the process); ``--allocator default`` / ``tuned`` measure glibc's malloc as it is / with its heap
tuned. ``--profile N`` prints the N slowest XLA ops of one step.

Findings (see ``bench_inference.py`` for the model's formulation): sharding the windows over 2 CPU devices
on 2 cores did not help (each op ran about twice as slowly, 0.46-0.52 s against 0.45 s); the float64 loss
costs ~15 ms of the step (``bench_loss_precision.py``). The allocator matters more than anything tried in
the model since: XLA's 735 MiB of temporaries are page-faulted afresh on every step. Medians of 10 steps,
quiet 2-core VM, one process each (glibc 2.36, THP ``madvise``): glibc as it is 0.550 s; tuned heap
(``runtime.tune_malloc``) 0.539-0.551 s, the blocks come from per-thread arenas that cannot hold them;
tuned heap + ``glibc.malloc.arena_max=1`` 0.486 s (compile 7.7 -> 11.2 s); ``arena_max=1`` alone
0.619 s; transparent huge pages (``glibc.malloc.hugetlb=1``) 0.443 s, with the tuned heap 0.441 s, with
``arena_max=1`` 0.508 s. Huge pages it is. Profile (``--profile 20``, glibc as it is, 0.56 s step):
the 1x1 products of the LKA and DSC 4 layers (forward, input and weight gradients) ~120 ms, BatchNorm +
GELU + dropout forward and backward of the 128-channel layers ~100 ms, the LKA's zero padding ~30 ms,
the kernel-gradient chunk loop ~60 ms; the 128 x 3 output layer's weight gradient 10 ms (not on YNNPACK).
The step is bound by memory traffic of [6, 16510, C] activations and by XLA running its elementwise
fusions on one thread, not by arithmetic: 31 GFLOP/s against 286 GFLOP/s for a 2048^2 matrix product.
"""

from __future__ import annotations

import argparse
import atexit
import shutil
import sys
import tempfile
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
    args = common.parse(p, allocator="hugepages")

    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / "euroc.yaml")
    seqs = data.load_sequences("euroc", "train", args.data_dir)
    place = train.Placement.over_devices(len(seqs))
    source = place.put_batch(data.train_source(seqs, cfg.data.window, cfg.data.max_offset))
    state = place.put_replicated(train.init_state(cfg, *data.normalisation(seqs)))
    step = jax.jit(train.train_step, static_argnums=0, donate_argnums=1)
    batch = data.sample_train_batch(source, jax.random.PRNGKey(0), cfg.data.window, cfg.data.max_offset)
    key = jax.random.PRNGKey(1)
    carried = {"state": state}  # donated on every call: each step takes the state the last one returned

    def run_step():
        carried["state"], metrics = step(cfg, carried["state"], batch, key)
        return metrics

    compile_s = common.time_compile(run_step)
    jax.clear_caches()  # as in a new process: the step comes back from the on-disk cache
    compile_cached_s = common.time_compile(run_step)
    stats = common.time_call(run_step, repeats=args.repeats)
    median = stats["median_s"]
    flops = 3 * model.forward_flops(cfg.model, len(seqs), cfg.data.window)
    compiled = step.lower(cfg, carried["state"], batch, key).compile()
    common.report(
        {
            "devices": jax.device_count(),
            "windows": len(seqs),
            "window": cfg.data.window,
            "train_step_s": median,
            "train_step_min_s": stats["min_s"],
            "train_step_max_s": stats["max_s"],
            "runs": stats["runs"],
            "compile_s": compile_s,
            "compile_cached_s": compile_cached_s,
            "projected_4000_epochs_min": 4000 * median / 60,
            **common.limit_figures(flops, common.bytes_accessed(compiled), median),
            "peak_rss_mib": common.peak_rss_mib(),
            "allocator": args.allocator,
        },
        args.json,
    )
    if args.profile:
        hlo_text = compiled.as_text()
        common.print_profile(common.profile_ops(run_step, hlo_text, top=args.profile))


if __name__ == "__main__":
    sys.exit(main())
