"""Training speed: one full training step on 6 EuRoC windows of 16,000 samples.

Run: ``python -m benchmarks.bench_train_step [--devices N] [--json PATH] [--allocator A] [--profile N]
[--precision P] [--through ESTIMATOR [--through-form F]]``.

The step is the library's own (``lgc_jax.train.train_step``, jit-compiled, state donated): augmentation,
forward in train mode (batch statistics, dropout), the two-scale loss in float64, backward, Adam update.
Prints the compile time, the median step time, the projected wall time of the paper's 4,000 epochs, the
fraction of the machine's limits reached (``common.limit_figures``: GFLOP/s, forward + backward ~ 3x
``model.forward_flops``, against a 2048^2 float32 matrix product's, and XLA's bytes accessed per second against
an in-place XLA stream over 64 MiB, about its 50 MB tensors, both measured in the same run), and peak memory.
``--devices 2`` shards the 6 windows over 2 CPU devices (``jax_num_cpu_devices``); ``--precision bfloat16``
times ``ModelConfig.precision``. ``--through euroc`` also times the step with the loss taken after that
estimator's causal filter (``LossConfig.through_filter``, issue #29) in the same process, and prints the ratio
(the goal: <= 2x the plain step).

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

Issue 15 (jax 0.10.2, machine loaded by 4-7 other jobs: same-process ratios only, medians of 7-9 interleaved
steps, "main" = before issue 15). XLA's CPU backend does split its large loop fusions over both cores now
(``outer_dimension_partitions: 2`` on 159 of them in the step's HLO), so "one thread" above holds only for
reductions and small fusions.
    zero-padded depthwise correlations without padded copies (``model._correlate_padded`` / ``depthwise_conv_
      padded``: the LKA's forward and its kept residual, every depthwise input gradient)   main 1.17 ->
      1.09 s (medians of 15; minima 0.857 -> 0.843 s): a few per cent, near the noise; the profile loses its
      30-120 ms ``wrapped_pad`` / pad fusions
    ``precision="bfloat16"``, activations stored in bfloat16   1.13 -> 1.54 s: slower (converts outside the
      fusions, ~120-175 ms each for [6, 16000, 128]; a convert hoisted out of the kernel-gradient chunk loop;
      the bf16 [96000, 128] x [128, 128] product no faster than float32's in this step)
    ``precision="bfloat16"``, only the 1x1 operands rounded   1.06 -> 1.00 s: within the noise
    DSC outputs written once (``model.materialise``, what pays in inference)   0.83 -> 0.87 s: no gain (the
      training forward keeps them for the backward pass anyway): eval only
The 0.20 s goal is missed, and it is the floor of the program XLA builds: XLA's cost analysis counts
7.7 GB read and written per step, 0.198 s at the 39 GB/s of a 64 MiB in-place stream measured in the same
run (the arithmetic, 17.3 GFLOP, is 0.13 s at that run's 132 GFLOP/s). What is left (profile): the
128-channel tensors' BatchNorm + GELU + dropout fusions forward and backward, the 1x1 products on
[96000, 128], the kernel-gradient chunk loops, the output layer's 128 x 3 weight gradient (not on YNNPACK):
no single op above ~15 % of the step, each moving [6, 16510, C] float32 tensors. Under 0.2 s needs fewer
bytes: the per-layer chain fused over time tiles (recomputed in the backward pass), which XLA's CPU
backend does not do; a hand-written kernel (XLA FFI) would.
"""

from __future__ import annotations

import argparse
import atexit
import dataclasses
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
    p.add_argument("--precision", default="float32", choices=model.PRECISIONS, help="ModelConfig.precision")
    p.add_argument("--through", default="", help="also time the step through this estimator's filter (LossConfig.through_filter)")
    p.add_argument("--through-form", default="attitude", choices=("online", "attitude"))
    args = common.parse(p, allocator="hugepages")

    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / "euroc.yaml", {"model": {"precision": args.precision}})
    seqs = data.load_sequences("euroc", "train", args.data_dir)
    place = train.Placement.over_devices(len(seqs))
    source = place.put_batch(data.train_source(seqs, cfg.data.window, cfg.data.max_offset))
    state = place.put_replicated(train.init_state(cfg, *data.normalisation(seqs)))
    step = jax.jit(train.train_step, static_argnums=0, donate_argnums=1)
    batch = data.sample_train_batch(source, jax.random.PRNGKey(0), cfg.data.window, cfg.data.max_offset)
    key = jax.random.PRNGKey(1)

    def timed(step_cfg):
        carried = {"state": jax.tree.map(jax.numpy.copy, state)}  # donated on every call: each step takes the last one's

        def run_step():
            carried["state"], metrics = step(step_cfg, carried["state"], batch, key)
            return metrics

        compile_s = common.time_compile(run_step)
        jax.clear_caches()  # as in a new process: the step comes back from the on-disk cache
        compile_cached_s = common.time_compile(run_step)
        return compile_s, compile_cached_s, common.time_call(run_step, repeats=args.repeats), carried["state"]

    compile_s, compile_cached_s, stats, last = timed(cfg)
    through = {}
    if args.through:
        through_cfg = dataclasses.replace(cfg, loss=dataclasses.replace(cfg.loss, through_filter=args.through, through_form=args.through_form))
        t_compile, _, t_stats, _ = timed(through_cfg)
        through = {"through": f"{args.through} {args.through_form}", "through_step_s": t_stats["median_s"], "through_compile_s": t_compile,
                   "through_over_plain": t_stats["median_s"] / stats["median_s"]}
    median = stats["median_s"]
    flops = 3 * model.forward_flops(cfg.model, len(seqs), cfg.data.window)
    compiled = step.lower(cfg, last, batch, key).compile()
    common.report(
        {
            "devices": jax.device_count(),
            "precision": args.precision,
            "windows": len(seqs),
            "window": cfg.data.window,
            "train_step_s": median,
            "train_step_min_s": stats["min_s"],
            "train_step_max_s": stats["max_s"],
            "runs": stats["runs"],
            "compile_s": compile_s,
            "compile_cached_s": compile_cached_s,
            "projected_4000_epochs_min": 4000 * median / 60,
            **common.limit_figures(flops, common.bytes_accessed(compiled), median, stream_mib=64),
            "peak_rss_mib": common.peak_rss_mib(),
            "allocator": args.allocator,
            **through,
        },
        args.json,
    )
    if args.profile:
        def run_step():
            return step(cfg, jax.tree.map(jax.numpy.copy, last), batch, key)[1]

        common.print_profile(common.profile_ops(run_step, compiled.as_text(), top=args.profile))


if __name__ == "__main__":
    sys.exit(main())
