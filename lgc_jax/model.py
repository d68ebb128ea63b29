"""LGC-Net: depthwise-separable dilated convolutions with large kernel attention (SPEC.md section 2).

The network is a Flax NNX module; the rest of the library uses it through a pure functional interface
on plain nested dicts (what orbax and npz weight files store directly)::

    params, model_state = init(config, key, imu_mean_6, imu_std_6)
    w_tilde_BxTx3, model_state = apply(config, params, model_state, imu_BxTx6, train=True, rng=key)

``params`` holds everything trainable (including ``C`` of ``A = I + C``); ``model_state`` holds what is
not: the BatchNorm running statistics and the input normalisation mean/std. ``apply`` merges them into
the module at trace time (the graph definition is cached per config), so it is an ordinary pure
function for ``jax.jit`` / ``jax.grad``.

Layout is channels-last, ``[B, T, C]``: the 1x1 convolutions are then plain matrix products. Kernel
layouts, for copying weights from / to PyTorch: a depthwise kernel is ``[K, C]`` (torch ``[C, 1, K]``),
a 1x1 kernel ``[C_in, C_out]`` (torch ``[C_out, C_in, 1]``).

Speed on XLA's CPU backend decides the formulation (measurements in ``benchmarks/bench_inference.py``):
a depthwise convolution is a sum of K shifted slices times per-channel weights, not a grouped
``lax.conv_general_dilated`` (~15x slower forward and backward); the depthwise and 1x1 convolutions
and the BatchNorm + GELU pairs have hand-written VJPs, since the ones autodiff derives make XLA
materialise a shifted copy of the input per kernel tap and write transposed copies on one thread;
dropout masks come from an integer hash instead of threefry bits. Being ``jax.custom_vjp`` functions,
they support reverse-mode differentiation (``jax.grad``, ``jax.vjp``) but not ``jax.jvp``. XLA's CPU
backend fuses no zero padding into its consumers, so the zero-padded correlations (the LKA's, and every
depthwise input gradient) are computed as edges + valid interior, concatenated (``_correlate_padded``);
and in eval mode each DSC block's output is written out once (``materialise``), not recomputed per tap
of the next depthwise convolution. ``ModelConfig.precision="bfloat16"`` rounds the 1x1 products' operands
to bfloat16 (float32 accumulation, AMX on CPUs that have it); the default float32 is the faithful recipe.
"""

from __future__ import annotations

import dataclasses
import functools
import math

import jax
import jax.numpy as jnp
import numpy as np
from flax import nnx
from jax import lax

VARIANTS = ("faithful", "causal", "no_lka", "calibration")
PRECISIONS = ("float32", "bfloat16")

KERNEL = 7  # depthwise kernel of the DSC blocks
DILATIONS = (1, 4, 16, 64)
CHANNELS = (6, 16, 32, 64, 128)
# Causal replication padding = the past reach of the DSC stack: 6 * (1 + 4 + 16 + 64) (SPEC.md 2.1-2.2).
RECEPTIVE_PAST = (KERNEL - 1) * sum(DILATIONS)
# LKA (SPEC.md 2.3): depthwise kernel 5 then kernel 7 dilated by 3; symmetric padding sees 2 + 9 ahead.
LKA_KERNELS = ((5, 1), (7, 3))
LOOKAHEAD = sum((k - 1) * d // 2 for k, d in LKA_KERNELS)

BN_EPS = 1e-5
BN_MOMENTUM = 0.1  # PyTorch convention: weight of the new batch in the running statistics


@dataclasses.dataclass(frozen=True)
class ModelConfig:
    """Static model choices; hashable, so it can be a ``jax.jit`` static argument.

    variant: "faithful" (SPEC.md 2, symmetric LKA padding: 11 samples of lookahead), "causal" (all LKA
      padding on the left: no lookahead), "no_lka" (the paper's ablation without step 3), or
      "calibration" (``w_tilde = A w + b``, 12 parameters, no network).
    gyro_std_deg: scale of the network output per gyro axis, deg/s (EuRoC (1, 2, 5); TUM-VI 0.2 each).
    dropout: rate after each DSC block (training only).
    c_init_std: ``C`` of ``A = I + C`` starts as ``c_init_std * N(0, 1)``.
    zero_output: the output layer starts at zero, so that with ``c_init_std`` 0 the untrained network is the
      identity (``w_tilde = w``): a residual that training moves only where the loss asks. Trained through the
      filter with the weights kept on validation, the kept network is never worse there than the filter alone
      (issue #29).
    start_bias_rad_s: with ``zero_output``, a bias the untrained network already takes out (``w_tilde = w - b``,
      the output layer's bias set so): a dataset estimator's prior, so that a short schedule need not learn
      EuRoC's 0.08 rad/s from zero (Adam moves a weight by about the learning rate a step).
    precision: "float32" (the faithful recipe) or "bfloat16": the operands of the 1x1 products of the DSC
      blocks and the LKA (activations, kernels, and in the backward pass the cotangents) are rounded to
      bfloat16, the products accumulate in float32; everything else (depthwise sums, BatchNorm, GELU, the
      output layer, ``A w``, weights, the loss) stays as in float32. Faster inference (~0.8x), but it moves
      the shipped EuRoC weights' AOE by up to 0.016 deg: see ``benchmarks/bench_inference.py``.
    """

    variant: str = "faithful"
    gyro_std_deg: tuple[float, float, float] = (1.0, 2.0, 5.0)
    dropout: float = 0.1
    c_init_std: float = 0.05
    zero_output: bool = False
    start_bias_rad_s: tuple[float, float, float] = (0.0, 0.0, 0.0)
    precision: str = "float32"

    def __post_init__(self):
        if self.variant not in VARIANTS:
            raise ValueError(f"unknown model variant {self.variant!r}; expected one of {VARIANTS}")
        if self.precision not in PRECISIONS:
            raise ValueError(f"unknown precision {self.precision!r}; expected one of {PRECISIONS}")
        if len(self.gyro_std_deg) != 3:
            raise ValueError(f"gyro_std_deg needs 3 values, got {self.gyro_std_deg!r}")
        if not 0.0 <= self.dropout < 1.0:
            raise ValueError(f"dropout must be in [0, 1), got {self.dropout}")
        if len(self.start_bias_rad_s) != 3 or (any(self.start_bias_rad_s) and not self.zero_output):
            raise ValueError(f"start_bias_rad_s needs 3 values and zero_output, got {self.start_bias_rad_s!r}")
        object.__setattr__(self, "gyro_std_deg", tuple(float(s) for s in self.gyro_std_deg))
        object.__setattr__(self, "start_bias_rad_s", tuple(float(b) for b in self.start_bias_rad_s))


def receptive_field(config: ModelConfig) -> tuple[int, int]:
    """(past, future): output n depends on inputs n - past .. n + future (before the start padding)."""
    if config.variant == "calibration":
        return 0, 0
    if config.variant == "no_lka":
        return RECEPTIVE_PAST, 0
    lka_reach = sum((k - 1) * d for k, d in LKA_KERNELS)
    if config.variant == "causal":
        return RECEPTIVE_PAST + lka_reach, 0
    return RECEPTIVE_PAST + LOOKAHEAD, LOOKAHEAD


def param_count(params) -> int:
    return sum(int(np.prod(leaf.shape)) for leaf in jax.tree.leaves(params))


def forward_flops(config: ModelConfig, batch: int, length: int) -> int:
    """FLOPs (2 per multiply-add) of the convolutions of one forward pass on ``batch x length`` samples.

    Counts the padded lengths each layer really computes; leaves out the elementwise work (BatchNorm,
    GELU, dropout), about 20 % more. The backward pass costs about twice this.
    """
    if config.variant == "calibration":
        return 2 * 9 * batch * length
    flops, t = 0, length + RECEPTIVE_PAST
    for c_in, c_out, d in zip(CHANNELS[:-1], CHANNELS[1:], DILATIONS):
        t -= (KERNEL - 1) * d
        flops += 2 * t * (KERNEL * c_in + c_in * c_out)
    c = CHANNELS[-1]
    if config.variant != "no_lka":
        flops += 2 * t * (sum(k for k, _ in LKA_KERNELS) * c + c * c)
    flops += 2 * t * (c * 3 + 9)
    return batch * flops


# --- kernels -----------------------------------------------------------------------------------------------

_SQRT_HALF = 1.0 / math.sqrt(2.0)
_INV_SQRT_2PI = 1.0 / math.sqrt(2.0 * math.pi)


def gelu(y):
    """Exact (erf) GELU, as PyTorch's default ``nn.GELU()``."""
    return 0.5 * y * (1.0 + lax.erf(y * _SQRT_HALF))


@functools.partial(jax.custom_vjp, nondiff_argnums=(2,))
def depthwise_conv(x_BxTxC, w_KxC, dilation: int):
    """Valid depthwise cross-correlation (PyTorch ``Conv1d(groups=C)``, no padding, no bias).

    out[b, t, c] = sum_k w[k, c] x[b, t + k dilation, c]; the output is (K - 1) dilation shorter.
    """
    k = w_KxC.shape[0]
    t_out = x_BxTxC.shape[1] - (k - 1) * dilation
    return sum(x_BxTxC[:, j * dilation : j * dilation + t_out] * w_KxC[j] for j in range(k))


def _depthwise_fwd(x_BxTxC, w_KxC, dilation):
    return depthwise_conv(x_BxTxC, w_KxC, dilation), (x_BxTxC, w_KxC)


def _depthwise_bwd(dilation, residuals, g_BxSxC):
    x_BxTxC, w_KxC = residuals
    reach = (w_KxC.shape[0] - 1) * dilation
    # The input gradient is the full correlation with the flipped kernel: the same shifted-slice sum.
    dx = _correlate_padded(g_BxSxC, w_KxC[::-1], dilation, reach, reach)
    return dx, _tap_sums(x_BxTxC, g_BxSxC, w_KxC.shape[0], dilation)


def _correlate_padded(x_BxTxC, w_KxC, dilation: int, left: int, right: int):
    """``depthwise_conv(zero_pad_time(x, left, right), w, dilation)`` without the padded copy.

    XLA's CPU backend fuses no pad into its consumers: it would write the padded input out (~30 ms a
    128-channel tensor). Computed as [left edge | the valid correlation of x | right edge] instead, the
    edges from short padded slices: the same sums in the same order, and the concatenation fuses.
    """
    reach = (w_KxC.shape[0] - 1) * dilation
    if x_BxTxC.shape[1] < reach or not (left or right):  # too short for the split, or nothing to pad
        return depthwise_conv(zero_pad_time(x_BxTxC, left, right), w_KxC, dilation)
    pieces = [depthwise_conv(x_BxTxC, w_KxC, dilation)]
    if left:
        pieces.insert(0, depthwise_conv(zero_pad_time(x_BxTxC[:, :reach], left, 0), w_KxC, dilation))
    if right:
        pieces.append(depthwise_conv(zero_pad_time(x_BxTxC[:, x_BxTxC.shape[1] - reach :], 0, right), w_KxC, dilation))
    return jnp.concatenate(pieces, axis=1)


@functools.partial(jax.custom_vjp, nondiff_argnums=(2, 3, 4))
def depthwise_conv_padded(x_BxTxC, w_KxC, dilation: int, left: int, right: int):
    """``depthwise_conv`` of ``x`` zero-padded by ``left`` / ``right`` samples (the LKA's convolutions).

    No padded copy of ``x`` is written, neither for the forward sums (``_correlate_padded``) nor kept for
    the backward pass (whose kernel gradient splits the same way into interior and edges).
    """
    return _correlate_padded(x_BxTxC, w_KxC, dilation, left, right)


def _depthwise_padded_fwd(x_BxTxC, w_KxC, dilation, left, right):
    return depthwise_conv_padded(x_BxTxC, w_KxC, dilation, left, right), (x_BxTxC, w_KxC)


def _depthwise_padded_bwd(dilation, left, right, residuals, g_BxSxC):
    x_BxTxC, w_KxC = residuals
    k = w_KxC.shape[0]
    reach = (k - 1) * dilation
    t_len, s_len = x_BxTxC.shape[1], g_BxSxC.shape[1]
    # y[s] = sum_j w[j] x[s + j d - left]: dx is the correlation of g padded by (reach - left, reach - right)
    # with the flipped kernel, dw[j] = sum_s x_padded[s + j d] g[s]: outputs left <= s < s_len - right
    # read x unpadded (the interior), the others short padded slices of its ends.
    dx = _correlate_padded(g_BxSxC, w_KxC[::-1], dilation, reach - left, reach - right)
    if t_len < reach:
        dw = _tap_sums(zero_pad_time(x_BxTxC, left, right), g_BxSxC, k, dilation)
    else:
        dw = _tap_sums(x_BxTxC, g_BxSxC, k, dilation, g_start=left, s_len=s_len - left - right)
        if left:
            dw = dw + _tap_sums(zero_pad_time(x_BxTxC[:, :reach], left, 0), g_BxSxC[:, :left], k, dilation)
        if right:
            ends = zero_pad_time(x_BxTxC[:, t_len - reach :], 0, right)
            dw = dw + _tap_sums(ends, g_BxSxC[:, s_len - right :], k, dilation)
    return dx, dw


depthwise_conv_padded.defvjp(_depthwise_padded_fwd, _depthwise_padded_bwd)


def _tap_sums(x_BxTxC, g_BxSxC, k: int, dilation: int, g_start: int = 0, s_len: int | None = None, chunk: int = 512):
    """Kernel gradient dw[j, c] = sum_{b,s} x[b, s + j dilation, c] g[b, g_start + s, c], s < s_len (default: all
    of g), chunk by chunk along time.

    Summing tap by tap over whole arrays makes XLA's CPU backend materialise every shifted slice and
    read x and g K times from memory; a loop over time chunks reads each chunk K times from cache.
    """
    s_len = g_BxSxC.shape[1] - g_start if s_len is None else s_len
    n_chunks = s_len // chunk
    reach = (k - 1) * dilation

    def taps(x_chunk, g_chunk):  # -> [B, K, C]: the batch is summed once at the end, so a batch
        n = g_chunk.shape[1]  # sharded over devices needs one all-reduce, not one per chunk and tap
        return jnp.stack([jnp.sum(x_chunk[:, j * dilation : j * dilation + n] * g_chunk, axis=1) for j in range(k)], 1)

    def body(i, acc_BxKxC):
        x_chunk = lax.dynamic_slice_in_dim(x_BxTxC, i * chunk, chunk + reach, axis=1)
        g_chunk = lax.dynamic_slice_in_dim(g_BxSxC, g_start + i * chunk, chunk, axis=1)
        return acc_BxKxC + taps(x_chunk, g_chunk)

    done = n_chunks * chunk
    acc_BxKxC = jnp.zeros((g_BxSxC.shape[0], k, g_BxSxC.shape[2]), g_BxSxC.dtype)
    if n_chunks:
        acc_BxKxC = lax.fori_loop(0, n_chunks, body, acc_BxKxC)
    if done < s_len:
        acc_BxKxC = acc_BxKxC + taps(x_BxTxC[:, done : s_len + reach], g_BxSxC[:, g_start + done : g_start + s_len])
    return jnp.sum(acc_BxKxC, axis=0)


depthwise_conv.defvjp(_depthwise_fwd, _depthwise_bwd)


@jax.custom_vjp
def batchnorm_gelu_train(z_BxTxC, scale_C, bias_C):
    """GELU(BatchNorm(z)) with batch statistics over (B, T) -> (a, batch mean, biased batch variance).

    Normalises with the biased variance, as PyTorch's BatchNorm1d does in training.
    """
    return _batchnorm_gelu_fwd(z_BxTxC, scale_C, bias_C)[0]


def _batchnorm_gelu_fwd(z_BxTxC, scale_C, bias_C):
    mean = jnp.mean(z_BxTxC, axis=(0, 1))
    var = jnp.mean(jnp.square(z_BxTxC - mean), axis=(0, 1))
    rstd = lax.rsqrt(var + BN_EPS)
    a = gelu((z_BxTxC - mean) * (rstd * scale_C) + bias_C)
    return (a, mean, var), (z_BxTxC, mean, rstd, scale_C, bias_C)


def _batchnorm_gelu_bwd(residuals, cotangents):
    z_BxTxC, mean, rstd, scale_C, bias_C = residuals
    da, dmean, dvar = cotangents
    n = z_BxTxC.shape[0] * z_BxTxC.shape[1]
    u = (z_BxTxC - mean) * rstd
    y = u * scale_C + bias_C
    gelu_grad = 0.5 * (1.0 + lax.erf(y * _SQRT_HALF)) + y * _INV_SQRT_2PI * jnp.exp(-0.5 * y * y)
    dy = da * gelu_grad
    dbias = jnp.sum(dy, axis=(0, 1))
    dscale = jnp.sum(dy * u, axis=(0, 1))
    # d/dz of the normalisation, plus the (usually zero) cotangents of the returned statistics.
    dz = (scale_C * rstd) * (dy - dbias / n - u * (dscale / n)) + (dmean + 2.0 * dvar * u / rstd) / n
    return dz, dscale, dbias


batchnorm_gelu_train.defvjp(_batchnorm_gelu_fwd, _batchnorm_gelu_bwd)


def _matmul(a, b):
    """a @ b accumulated and returned in float32 (for float32 operands: plain ``a @ b``)."""
    return jnp.matmul(a, b, preferred_element_type=jnp.float32)


@jax.custom_vjp
def pointwise_conv(x_BxTxCi, w_CixCo):
    """Conv1d with kernel 1, no bias: a matrix product over channels, in ``x``'s dtype, float32 result.

    bfloat16 ``x``: the kernel is cast to bfloat16 and the product accumulates in float32 (as do the
    gradient products, which take the cotangent in bfloat16).
    """
    return _matmul(x_BxTxCi, w_CixCo.astype(x_BxTxCi.dtype))


def _pointwise_fwd(x_BxTxCi, w_CixCo):
    return pointwise_conv(x_BxTxCi, w_CixCo), (x_BxTxCi, w_CixCo)


def _pointwise_bwd(residuals, g_BxTxCo):
    x_BxTxCi, w_CixCo = residuals
    n = x_BxTxCi.shape[0] * x_BxTxCi.shape[1]
    g = g_BxTxCo.astype(x_BxTxCi.dtype)
    # An explicit x^T g on the flattened arrays: for autodiff's einsum, XLA writes a transposed copy
    # of the cotangent from inside the BatchNorm-backward fusion, on one thread.
    dw = _matmul(x_BxTxCi.reshape(n, -1).T, g.reshape(n, -1))
    dx = _matmul(g, w_CixCo.astype(x_BxTxCi.dtype).T).astype(x_BxTxCi.dtype)
    return dx, dw


pointwise_conv.defvjp(_pointwise_fwd, _pointwise_bwd)


def materialise(fn, x):
    """``fn(x)``, written out to memory once instead of recomputed inside each of its consumers.

    XLA's CPU backend fuses an elementwise producer into every shifted slice of a depthwise convolution
    that reads it: the GELU (erf) that ends a DSC block would be evaluated once per kernel tap of the next
    block. ``lax.optimization_barrier`` does not stop that (XLA drops it before fusion); a conditional is
    never fused, so ``fn`` runs inside one whose predicate (``v == v or v is NaN``, for one element v of
    ``x``) is always true but not known to the compiler. The result is exactly ``fn(x)``, computed in the
    branch, so no copy is made either.
    """
    v = x.reshape(-1)[0]
    return lax.cond((v == v) | jnp.isnan(v), fn, lambda y: -fn(y), x)


def replication_pad_left(x_BxTxC, n: int):
    """Repeats the first sample n times in front (PyTorch ``ReplicationPad1d((n, 0))``)."""
    first = jnp.broadcast_to(x_BxTxC[:, :1], (x_BxTxC.shape[0], n, x_BxTxC.shape[2]))
    return jnp.concatenate([first, x_BxTxC], axis=1)


def zero_pad_time(x_BxTxC, left: int, right: int):
    return jnp.pad(x_BxTxC, ((0, 0), (left, right), (0, 0)))


def _fmix32(h):
    """MurmurHash3's 32-bit finaliser: a bijection of uint32 with full avalanche."""
    h = h ^ (h >> 16)
    h = h * jnp.uint32(0x85EBCA6B)
    h = h ^ (h >> 13)
    h = h * jnp.uint32(0xC2B2AE35)
    return h ^ (h >> 16)


def dropout(key, x, rate: float):
    """Inverted dropout, as PyTorch: zeroes with probability ``rate``, scales the rest by 1 / (1 - rate).

    The mask is a keyed hash (two MurmurHash3 finalisers) of each element's index rather than
    ``jax.random.bernoulli``: threefry bits for the 23 M activations of a training step cost about as
    much on a CPU as the rest of the forward pass, while the hash fuses into the multiply for free.
    """
    seed = jax.random.bits(key, (2,), jnp.uint32)
    index = lax.iota(jnp.uint32, x.size).reshape(x.shape)
    bits = _fmix32(_fmix32(index ^ seed[0]) + seed[1])
    keep = bits >= jnp.uint32(min(round(rate * 2.0**32), 2**32 - 1))
    return jnp.where(keep, x * (1.0 / (1.0 - rate)), 0.0)


# --- modules -----------------------------------------------------------------------------------------------


class InputStat(nnx.Variable):
    """Input normalisation statistics: part of ``model_state``, never trained."""


def _torch_uniform(rngs: nnx.Rngs, shape, fan_in: int):
    """PyTorch's Conv1d init for weights (kaiming_uniform, a = sqrt(5)) and biases: U(+-1/sqrt(fan_in))."""
    bound = 1.0 / math.sqrt(fan_in)
    return jax.random.uniform(rngs.params(), shape, jnp.float32, -bound, bound)


class DepthwiseConv(nnx.Module):
    """Depthwise Conv1d, zero padding ``pad`` = (left, right); fan_in = kernel size (one input channel per group)."""

    def __init__(self, channels: int, kernel_size: int, dilation: int, *, use_bias: bool, rngs: nnx.Rngs, pad=(0, 0)):
        self.dilation = dilation
        self.pad = tuple(pad)
        self.kernel = nnx.Param(_torch_uniform(rngs, (kernel_size, channels), kernel_size))
        self.bias = nnx.Param(_torch_uniform(rngs, (channels,), kernel_size)) if use_bias else None

    def __call__(self, x_BxTxC):
        if any(self.pad):
            y = depthwise_conv_padded(x_BxTxC, self.kernel[...], self.dilation, *self.pad)
        else:
            y = depthwise_conv(x_BxTxC, self.kernel[...], self.dilation)
        return y if self.bias is None else y + self.bias[...]


class PointwiseConv(nnx.Module):
    """Conv1d with kernel 1: a matrix product over channels; fan_in = input channels."""

    def __init__(self, c_in: int, c_out: int, *, use_bias: bool, rngs: nnx.Rngs, dtype=jnp.float32):
        self.kernel = nnx.Param(_torch_uniform(rngs, (c_in, c_out), c_in))
        self.bias = nnx.Param(_torch_uniform(rngs, (c_out,), c_in)) if use_bias else None
        self.dtype = jnp.dtype(dtype)  # of the product's operands (ModelConfig.precision); float32 result

    def __call__(self, x_BxTxC):
        y = pointwise_conv(x_BxTxC.astype(self.dtype), self.kernel[...])
        return y if self.bias is None else y + self.bias[...]


class BatchNormGELU(nnx.Module):
    """BatchNorm1d (eps 1e-5, momentum 0.1, PyTorch semantics) followed by exact GELU.

    Training normalises with the batch mean and biased variance and moves the running statistics by
    0.1 towards the batch mean and the *unbiased* batch variance (as PyTorch does); evaluation
    normalises with the running statistics.
    """

    def __init__(self, channels: int):
        self.scale = nnx.Param(jnp.ones((channels,), jnp.float32))
        self.bias = nnx.Param(jnp.zeros((channels,), jnp.float32))
        self.mean = nnx.BatchStat(jnp.zeros((channels,), jnp.float32))
        self.var = nnx.BatchStat(jnp.ones((channels,), jnp.float32))

    def __call__(self, z_BxTxC, *, train: bool):
        if train:
            a, mean, var = batchnorm_gelu_train(z_BxTxC, self.scale[...], self.bias[...])
            n = z_BxTxC.shape[0] * z_BxTxC.shape[1]
            self.mean[...] = (1.0 - BN_MOMENTUM) * self.mean[...] + BN_MOMENTUM * mean
            self.var[...] = (1.0 - BN_MOMENTUM) * self.var[...] + BN_MOMENTUM * var * (n / (n - 1))
            return a
        s = self.scale[...] * lax.rsqrt(self.var[...] + BN_EPS)
        return gelu(z_BxTxC * s + (self.bias[...] - self.mean[...] * s))


class DSCBlock(nnx.Module):
    """Depthwise (K=7, dilated) -> BN -> GELU -> 1x1 -> BN -> GELU -> dropout (SPEC.md 2.2)."""

    def __init__(self, c_in: int, c_out: int, dilation: int, rate: float, *, rngs: nnx.Rngs, dtype=jnp.float32):
        self.depthwise = DepthwiseConv(c_in, KERNEL, dilation, use_bias=False, rngs=rngs)
        self.norm_depthwise = BatchNormGELU(c_in)
        self.pointwise = PointwiseConv(c_in, c_out, use_bias=False, rngs=rngs, dtype=dtype)
        self.norm_pointwise = BatchNormGELU(c_out)
        self.rate = rate

    def __call__(self, x_BxTxC, *, train: bool, key):
        h = self.pointwise(self.norm_depthwise(self.depthwise(x_BxTxC), train=train))
        if train:  # the output is kept for the backward pass, so it is written out anyway
            h = self.norm_pointwise(h, train=True)
            return dropout(key, h, self.rate) if self.rate > 0 else h
        # Written out once: else the next block's depthwise would evaluate this GELU once per tap.
        return materialise(lambda z: self.norm_pointwise(z, train=False), h)


class LargeKernelAttention(nnx.Module):
    """out = F * Conv1x1(DWDConv(DWConv(F))) with zero padding and biases (SPEC.md 2.3).

    ``causal`` puts all the padding on the left, so no output sees a later input.
    """

    def __init__(self, channels: int, *, causal: bool, rngs: nnx.Rngs, dtype=jnp.float32):
        (k1, d1), (k2, d2) = LKA_KERNELS
        pads = [(r, 0) if causal else (r // 2, r // 2) for r in ((k - 1) * d for k, d in LKA_KERNELS)]
        self.depthwise = DepthwiseConv(channels, k1, d1, use_bias=True, rngs=rngs, pad=pads[0])
        self.depthwise_dilated = DepthwiseConv(channels, k2, d2, use_bias=True, rngs=rngs, pad=pads[1])
        self.pointwise = PointwiseConv(channels, channels, use_bias=True, rngs=rngs, dtype=dtype)

    def __call__(self, f_BxTxC):
        return f_BxTxC * self.pointwise(self.depthwise_dilated(self.depthwise(f_BxTxC)))


class LGCNet(nnx.Module):
    """w_tilde = A w + gyro_std * y, y = network(normalised IMU) (SPEC.md 2)."""

    def __init__(self, config: ModelConfig, imu_mean_6, imu_std_6, *, rngs: nnx.Rngs):
        self.imu_mean = InputStat(jnp.asarray(imu_mean_6, jnp.float32))
        self.imu_std = InputStat(jnp.asarray(imu_std_6, jnp.float32))
        self.blocks = nnx.Dict(
            {
                f"dsc{i + 1}": DSCBlock(c_in, c_out, d, config.dropout, rngs=rngs, dtype=config.precision)
                for i, (c_in, c_out, d) in enumerate(zip(CHANNELS[:-1], CHANNELS[1:], DILATIONS))
            }
        )
        self.lka = (
            LargeKernelAttention(CHANNELS[-1], causal=config.variant == "causal", rngs=rngs, dtype=config.precision)
            if config.variant != "no_lka"
            else None
        )
        self.out = PointwiseConv(CHANNELS[-1], 3, use_bias=True, rngs=rngs)
        self.gyro_std_rad = tuple(math.radians(s) for s in config.gyro_std_deg)
        if config.zero_output:  # delta = out(h) * gyro_std (below): the bias that makes it -start_bias
            start = -jnp.asarray(config.start_bias_rad_s, jnp.float32) / jnp.asarray(self.gyro_std_rad, jnp.float32)
            self.out.kernel[...], self.out.bias[...] = jnp.zeros_like(self.out.kernel[...]), start.reshape(self.out.bias[...].shape)
        self.C = nnx.Param(config.c_init_std * jax.random.normal(rngs.params(), (3, 3), jnp.float32))

    def __call__(self, imu_BxTx6, *, train: bool, rng):
        x = (imu_BxTx6 - self.imu_mean[...]) / self.imu_std[...]
        h = replication_pad_left(x, RECEPTIVE_PAST)
        for i, block in enumerate(self.blocks.values()):
            h = block(h, train=train, key=None if rng is None else jax.random.fold_in(rng, i))
        if self.lka is not None:
            h = self.lka(h)
        delta = self.out(h) * jnp.asarray(self.gyro_std_rad, jnp.float32)
        return _calibrate(self.C[...], imu_BxTx6[..., :3]) + delta


class Calibration(nnx.Module):
    """The plain calibration baseline w_tilde = A w + b, A = I + C, b = 0 at first (12 parameters)."""

    def __init__(self, config: ModelConfig, *, rngs: nnx.Rngs):
        self.C = nnx.Param(config.c_init_std * jax.random.normal(rngs.params(), (3, 3), jnp.float32))
        self.b = nnx.Param(jnp.zeros((3,), jnp.float32))

    def __call__(self, imu_BxTx6, *, train: bool, rng):
        del train, rng  # nothing random and no statistics
        return _calibrate(self.C[...], imu_BxTx6[..., :3]) + self.b[...]


def _calibrate(c_3x3, gyro_BxTx3):
    """(I + C) @ w for every sample (SPEC.md 2.5)."""
    return gyro_BxTx3 + gyro_BxTx3 @ c_3x3.T


# --- functional interface ----------------------------------------------------------------------------------


def _build(config: ModelConfig, key, imu_mean_6, imu_std_6) -> nnx.Module:
    rngs = nnx.Rngs(params=key)
    if config.variant == "calibration":
        return Calibration(config, rngs=rngs)
    return LGCNet(config, imu_mean_6, imu_std_6, rngs=rngs)


@functools.cache
def _graphdef(config: ModelConfig) -> nnx.GraphDef:
    abstract = nnx.eval_shape(lambda: _build(config, jax.random.key(0), np.zeros(6), np.ones(6)))
    return nnx.split(abstract)[0]


def init(config: ModelConfig, key, imu_mean_6, imu_std_6) -> tuple[dict, dict]:
    """(params, model_state) as plain nested dicts of float32 arrays with str keys.

    ``imu_mean_6`` / ``imu_std_6``: per-channel mean and population std of the training inputs
    ([gyro, acc]); they are stored in ``model_state`` (the calibration variant has no state).
    """
    model = _build(config, key, imu_mean_6, imu_std_6)
    _, params, model_state = nnx.split(model, nnx.Param, ...)
    return nnx.to_pure_dict(params), nnx.to_pure_dict(model_state)


def apply(config: ModelConfig, params: dict, model_state: dict, imu_BxTx6, *, train: bool, rng=None):
    """Calibrated angular rate ``w_tilde_BxTx3 = A @ gyro + delta`` and the new model state.

    imu_BxTx6: raw ``[gyro, acc]``, any length T; the output has the same length. ``train=True`` uses
    batch statistics, updates the running statistics and applies dropout with ``rng``; ``train=False``
    uses the running statistics and returns ``model_state`` unchanged.
    """
    if train and config.dropout > 0 and config.variant != "calibration" and rng is None:
        raise ValueError("apply(train=True) needs rng for dropout")
    model = nnx.merge(_graphdef(config), params, model_state)
    w_tilde = model(jnp.asarray(imu_BxTx6, jnp.float32), train=train, rng=rng if train else None)
    if not train:
        return w_tilde, model_state
    return w_tilde, nnx.to_pure_dict(nnx.state(model, nnx.Not(nnx.Param)))
