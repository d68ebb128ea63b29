"""Inference speed: correcting a whole 30,000-sample sequence with the jit-compiled model (eval mode).

Run: ``python -m benchmarks.bench_inference [--json PATH] [--allocator A] [--variant causal] [--profile N]
[--precision P]``.
Also times what ``lgc-jax correct --weights euroc`` runs by default, the network followed by its online
bias filter (``lgc_jax.bias``, float64; the weights' bias.yaml), and the same with the dataset's filter
(``lgc_jax/configs/bias_euroc.yaml``, with the velocity update), and prints their ratios to the network alone
(issue #12: at most 3); the offline smoother after the network (``--bias smoother``: the filter forwards,
the Rauch-Tung-Striebel pass backwards, one 9 x 9 solve per block); and the dataset's steered filter
(``--bias attitude``: the output's own attitude integrated too, one more quaternion prefix product per block;
since v9.5 EuRoC's is a bag of six filters run one after the other, 16 -> 86 ms alone on 30,000 samples; run
side by side in one ``jax.vmap``-ed scan they took 51 ms against one filter's 8.6, plus 5 ms to stack their
configs: the block body is compute-bound on 2 cores, so the bag stays a loop).
The filter's loop body (one block of 25 samples) first compiled to ~140 kernel calls: 35 small ``dot``s
and two LU solves, each with a pivoting ``while`` of its own. Written as broadcast sums, quaternion prefix
products and scalar Kalman updates it fuses into a few kernels, with the same output (3e-16 rad/s on the test
sequences): the filter alone 33 -> 6.3 ms on 30,000 samples, and network + filter 3.41x -> 1.39x the
network alone (both with two trainings on the machine; a quiet run is in the #12 note).

Prints the compile time, the median time of a compiled call, the number of parameters, and the fraction
of the machine's limits reached (``common.limit_figures``): GFLOP/s of the convolutions
(``model.forward_flops``) against a 2048^2 float32 matrix product's, and XLA's bytes accessed per second
against an in-place XLA stream over 16 MiB (the size of its 128-channel tensors), both measured in the
same run; then the peak memory.
Targets: issue 7, a third of PyTorch's ~63 ms on 2 cores; issue 15, 10 ms.

Formulations measured for this model (2-core Xeon VM shared with other jobs, jax 0.10.2, default
glibc malloc unless said; best of several runs; "infer" = eval on 1 x 30,000, "step" = ``jax.grad`` of
a scalar of ``apply(train=True)`` on 6 x 16,000; PyTorch on the same machine: ~63 ms and ~1.6 s).
The first five rows have no dropout; the "->" rows are A/B pairs measured in one process, at
whatever load the machine had then (the hash dropout itself costs nothing measurable: 0.467 s
without dropout, 0.470 s with):

    grouped lax.conv_general_dilated, [B, C, T]          infer 800 ms   step 7.4 s
    grouped lax.conv_general_dilated, [B, T, C]          infer 710 ms   step 6.7 s
    shifted-slice sum, [B, C, T], autodiff               infer  65 ms   step 3.0 s
    shifted-slice sum, [B, T, C] (1x1 convs as dots)     infer  25 ms   step 0.91 s
    + hand-written VJPs: depthwise (dx as a slice sum of
      the padded cotangent) and BatchNorm + GELU           -            step 0.91 -> 0.74 s
    + kernel gradient by time chunks (``_tap_sums``)       -            step 0.91 -> 0.77 s
    + 1x1 VJP with an explicit x^T g                      -            step CPU 1.49 -> 1.12 s (loaded)
    + dropout mask from an integer hash                   -            threefry bits cost 50-100 ms
                                                                         per 12 M-element mask
    this model, quiet machine                            infer  25 ms   step 0.45 s, compile 3 s
    this model, tuned heap, other jobs on one core      infer  32 ms   (45 ms without)

Issue 15 (jax 0.10.2; the machine was loaded by 4-7 other jobs throughout, so only same-process ratios,
medians of 21-31 interleaved calls, count; "main" = the model before issue 15):
    each DSC block's output written once in eval (``model.materialise``, a conditional XLA cannot fuse
      through; the GELU is no longer evaluated once per tap of the next depthwise)  39.8 -> 30.5 ms
    + its BatchNorm + GELU inside the conditional (no copy), + the zero-padded LKA correlations as edges +
      valid interior (``model._correlate_padded``: XLA fuses no pad)   main 45.2 -> 28.3 ms (0.63), minima
      41.6 -> 26.1 ms (heavier load: 220 -> 148 ms, 0.67); the output is bit-identical to main's (the
      shipped weights, every test sequence)
    the same for the LKA's intermediate feature                    no gain (34 ms against 30): not kept
    ``precision="bfloat16"`` (1x1 operands rounded, float32 accumulation)   30.5 -> 24.5 ms (0.80); the
      [30000, 128] x [128, 128] product 6.8 -> 1.8 ms. But the corrected rates move by up to 1e-3 rad/s and
      the shipped euroc-faithful weights' AOE by 0.011 / 0.003 / 0.002 / 0.016 / 0.011 deg (MH_02, MH_04,
      V1_01, V2_02, V1_03): over the issue's 0.01 deg, so it is a switch, not the default
    bfloat16 activations between layers too (GELU outputs stored in bfloat16)   slower (96 against 88 ms):
      XLA's CPU backend converts f32 <-> bf16 inside its loop fusions slowly (a GELU fusion with a bf16
      output 2.4x the time of the float32 one; a 183 k-element convert 1.3 ms), so not kept
AMX: a 2048^3 bfloat16 product (float32 accumulation) runs 4-5x the float32 one (357 against 86 GFLOP/s;
on one core 214 against 41), more than the 2x AVX512-BF16 (``vdpbf16ps``) could give over float32 FMAs:
YNNPACK's AMX tiles. Not more direct: this VM has no performance counters (``perf stat``: not supported),
and the XTILEDATA permission (``arch_prctl(ARCH_GET_XCOMP_PERM)``) is taken at the first product of any dtype.
Where the float32 time goes now (``--profile``): the 1x1 products, ~45 % (the 128 x 128 one at the float32
matrix-product rate measured in the same run), then the LKA's depthwise sums and the BatchNorm + GELU
fusions. XLA counts 0.47 GB moved per call: 10.6 ms at the 44 GB/s of a 16 MiB stream measured in the
same run, so 10 ms is also the traffic floor of this program; it needs the products on AMX (bfloat16
operands, which miss the accuracy bar above) and fewer bytes (cross-layer fusion, a hand-written kernel).

What did not help: ``lax.optimization_barrier`` (XLA's CPU pipeline drops it before fusion);
saving GELU'(y) and the normalised input for the backward pass instead of recomputing them (XLA
compiles both to the same program); a time-major [T, B, C] layout (same speed, also for B = 1);
sharding the 6 windows over 2 CPU devices (0.52 s, 0.46 s once the chunk loop kept per-window sums,
against 0.45 s on one device: each op ran about twice as slowly); one reduction over a stacked
[B, T, K, C] of the taps (2x slower) or a variadic ``lax.reduce`` of the taps (slower); ``rbg`` /
``unsafe_rbg`` keys (40 % cheaper than threefry, still ~55 ms a mask) and 8 / 16-bit random bits (no
cheaper); ``jax.nn.gelu(approximate=False)`` (erfc-based, slower than erf); XLA flags
``--xla_cpu_prefer_vector_width=512`` and ``--xla_cpu_enable_fast_math`` (no change).

Where the time goes now (``--profile 12`` prints the slowest ops): XLA's CPU backend runs the
tall-skinny dots and the elementwise fusions on one thread, so the second core only takes independent
ops; exact GELU is ~27 % of inference (an identity in its place gives 17 ms), because XLA fuses the
GELU that ends each DSC block into the 7 shifted slices of the next block's depthwise convolution and
evaluates erf once per tap: the three fusions ``multiply_bitcast_fusion.1-3`` (depthwise of DSC 2-4)
are ~40 % of the profile. Measured on block 3's output (1 x 30,096 x 64, dilation 16): 1x1 conv + GELU
+ depthwise in one jit 6.9 ms, the same as two jits (GELU materialised) 1.6 + 0.7 ms. Nothing tried
keeps XLA from fusing it inside one program: ``lax.optimization_barrier`` (dropped), a GELU that ends in
a division (XLA's "expensive producer" rule does not fire for slices), the depthwise as a loop over
time chunks (8.2 ms), ``--xla_cpu_experimental_ynn_fusion_type=DOT,ELTWISE`` (dot and GELU in one
YNNPACK fusion: 29 ms); ``...=INDIVIDUAL_CONVOLUTION`` does not take grouped convolutions. Splitting the
whole model into one jit per DSC block (so each block's GELU is materialised) did not pay either: 55-61 ms
against 53-54 ms in one jit, on a loaded machine. Large XLA buffers are mmapped and
page-faulted on every call by glibc's malloc as it is; the tuned heap (``lgc_jax.runtime.tune_malloc``,
the default here and in ``lgc-jax correct`` / ``experiments.evaluate``) keeps them: quiet machine,
medians of 15, 19.5 ms against 39.8-40.8 ms (``--allocator default``); with transparent huge pages
(``--allocator hugepages``, what training uses) 26 ms, with both 90 ms.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np

from benchmarks import common
from lgc_jax import bias, model, pretrained


def main() -> None:
    p = common.parser(__doc__.splitlines()[0])
    p.add_argument("--length", type=int, default=30_000, help="samples in the sequence")
    p.add_argument("--variant", default="faithful", choices=model.VARIANTS)
    p.add_argument("--precision", default="float32", choices=model.PRECISIONS, help="ModelConfig.precision")
    args = common.parse(p, allocator="tuned")

    cfg = model.ModelConfig(variant=args.variant, precision=args.precision)
    params, state = model.init(cfg, jax.random.key(0), common.EUROC_MEAN, common.EUROC_STD)
    noise = np.asarray(jax.random.normal(jax.random.key(1), (1, args.length, 6)))
    imu_1xTx6 = jnp.asarray(common.EUROC_MEAN + common.EUROC_STD * noise, jnp.float32)

    correct = jax.jit(lambda params, state, imu: model.apply(cfg, params, state, imu, train=False)[0])
    compile_s = common.time_compile(lambda: correct(params, state, imu_1xTx6))
    stats = common.time_call(lambda: correct(params, state, imu_1xTx6), repeats=args.repeats)
    acc = np.asarray(imu_1xTx6[0, :, 3:], np.float64)
    dt = np.full(args.length, 1 / 200.0)

    def then(estimator, form):  # the network, then a bias form on its output (as lgc-jax correct: --bias FORM)
        remove_bias = getattr(estimator, f"{form}_rates")
        return lambda: remove_bias(np.asarray(correct(params, state, imu_1xTx6)[0], np.float64), acc, dt)

    timed = {}
    # The shipped euroc-faithful's own estimator (its bias.yaml), the dataset's (lgc-jax correct --weights euroc), and the
    # shipped smoother (offline: --bias smoother).
    shipped = pretrained.load_estimator("euroc-faithful")
    dataset = bias.load_estimator("euroc")
    for name, estimator, form in (("with_online_bias", shipped, "online"), ("with_dataset_filter", dataset, "online"),
                                  ("with_smoother", shipped, "smoother"), ("with_attitude_filter", dataset, "attitude")):
        common.time_compile(then(estimator, form))
        timed[name] = common.time_call(then(estimator, form), repeats=args.repeats)["median_s"]
    compiled = correct.lower(params, state, imu_1xTx6).compile()
    temp_bytes = compiled.memory_analysis().temp_size_in_bytes
    flops = model.forward_flops(cfg, 1, args.length)

    common.report(
        {
            "variant": args.variant,
            "precision": args.precision,
            "samples": args.length,
            "params": model.param_count(params),
            "inference_s": stats["median_s"],
            "inference_min_s": stats["min_s"],
            "inference_max_s": stats["max_s"],
            "runs": stats["runs"],
            "compile_s": compile_s,
            **{f"{name}_s": t for name, t in timed.items()},
            **{f"{name}_ratio": t / stats["median_s"] for name, t in timed.items()},
            "gflop": flops / 1e9,
            **common.limit_figures(flops, common.bytes_accessed(compiled), stats["median_s"], stream_mib=16),
            "xla_temp_mib": temp_bytes / 2**20,
            "peak_rss_mib": common.peak_rss_mib(),
            "allocator": args.allocator,
        },
        args.json,
    )
    if args.profile:
        hlo_text = compiled.as_text()
        common.print_profile(common.profile_ops(lambda: correct(params, state, imu_1xTx6), hlo_text, top=args.profile))


if __name__ == "__main__":
    main()
