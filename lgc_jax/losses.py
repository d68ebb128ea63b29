"""The training loss: log-cosh of orientation-increment residuals at two time scales (SPEC.md section 3).

For blocks of ``k = 16`` samples, ``Omega^(16)_j = Omega_{16j} ... Omega_{16j+15}`` (pairwise products) is the
rotation integrated from the corrected rates and ``X_j = R_gt(16j)^T R_gt(16j+16)`` the ground truth; the
residual is ``r_j = log(Omega^(16)_j^T X_j)``. The 32-sample scale multiplies pairs of 16-blocks of both.
The first ``skip_blocks`` blocks of every window are dropped at both scales (they see the padding), and a
block counts only where ``gt_valid`` holds over all of it (both scales, all components: the reference masked
the 32-sample yaw only).

    L = sum logcosh(r^(16)) + 1/2 sum logcosh(r^(32))      (sums over components, blocks and windows)

Beyond the paper (issue #12, each off by default): ``long_horizons`` adds the same residuals over blocks of
hundreds to thousands of samples (``long_weight`` each), which see the slow errors that decide the absolute
attitude; ``debias`` removes from each window's rates, before the loss, the constant offset that best fits
the ground truth there (the mean of ``w_tilde - w_gt`` over valid samples), so that the loss is blind to a
constant bias: what a network is trained for when a long-memory bias estimator (``lgc_jax.bias``) follows it.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp

from lgc_jax import integrate, so3


@dataclasses.dataclass(frozen=True)
class LossConfig:
    block: int = 16  # samples per block at the first scale; the second scale is 2 * block
    skip_blocks: int = 5  # blocks dropped at the start of each window, at each scale
    second_scale_weight: float = 0.5
    dtype: str = "float64"  # products and logs; see benchmarks/bench_loss_precision.py for float32
    long_horizons: tuple[int, ...] = ()  # extra block sizes (samples), each ``block`` times a power of two
    long_weight: float = 1.0  # weight of each long horizon's sum
    debias: bool = False  # remove each window's best constant offset first (the loss ignores a constant bias)
    # Issue #29: the rates go through a bias estimator's causal filter before the loss (``lgc_jax.train`` applies
    # it: this module knows no estimator): "" none, else a shipped dataset's name or a bias YAML's path; its
    # steered ``attitude`` form or its ``online`` one, started at each window's first ground-truth attitude.
    through_filter: str = ""
    through_form: str = "attitude"
    # The filter starts from that estimator's own prior (a network trained as a residual on the estimator as it is
    # shipped), not from zero (a network that carries no known bias: it must learn the sensor's bias itself).
    through_prior: bool = False

    def __post_init__(self):
        if self.through_form not in ("online", "attitude"):
            raise ValueError(f"through_form: expected 'online' or 'attitude', got {self.through_form!r}")


def logcosh(x: jax.Array) -> jax.Array:
    """``log(cosh(x))``, accurate for tiny ``x`` (residuals are ~1e-3 rad) and free of overflow for large ``x``."""
    ax = jnp.abs(x)
    small = ax < 1e-2  # the series below is exact to float64 round-off there
    x_small = jnp.where(small, x, 0.0)
    ax_large = jnp.where(small, 1.0, ax)  # double-where keeps the unused branch's gradient finite
    series = x_small**2 / 2 - x_small**4 / 12 + x_small**6 / 45
    stable = ax_large + jnp.log1p(jnp.exp(-2 * ax_large)) - jnp.log(2.0).astype(x.dtype)
    return jnp.where(small, series, stable)


def _block_mask(valid_BxTp1: jax.Array, k: int, skip: int) -> jax.Array:
    """``[B, T // k]``: ground truth valid on samples ``kj .. kj + k`` (both ends), and ``j >= skip``."""
    b, tp1 = valid_BxTp1.shape
    n_blocks = (tp1 - 1) // k
    inner = valid_BxTp1[:, :-1].reshape(b, n_blocks, k).all(axis=-1)
    ends = valid_BxTp1[:, k::k]
    return inner & ends & (jnp.arange(n_blocks) >= skip)


# Jitted: op by op one call on a 12-s window took ~10 s, its gradient ~18 s (inlined where it is traced).
@functools.partial(jax.jit, static_argnames="config")
def increment_loss(
    rates_BxTx3: jax.Array,
    dt_BxT: jax.Array,
    q_gt_wxyz_BxTp1x4: jax.Array,
    valid_BxTp1: jax.Array,
    config: LossConfig = LossConfig(),
) -> jax.Array:
    """The two-scale log-cosh loss (SPEC.md section 3), a scalar in ``config.dtype``.

    Args:
      rates_BxTx3: corrected angular rates ``w_tilde`` (rad/s); any ``T`` (each scale uses its whole blocks).
      dt_BxT: ``t_{n+1} - t_n`` (s).
      q_gt_wxyz_BxTp1x4: ground-truth attitude at samples ``0 .. T``.
      valid_BxTp1: ground-truth validity at samples ``0 .. T`` (False also on padding).
    """
    dtype = jnp.dtype(config.dtype)
    k = config.block
    rates, dt, q_gt = rates_BxTx3.astype(dtype), dt_BxT.astype(dtype), q_gt_wxyz_BxTp1x4.astype(dtype)
    if config.debias:
        rates = rates - window_offsets(rates, dt, q_gt, valid_BxTp1)[:, None, :]
    whole = rates.shape[1] // k * k  # any length: the samples after the last whole k-block are left out
    rates, dt, q_gt, valid_BxTp1 = rates[:, :whole], dt[:, :whole], q_gt[:, : whole + 1], valid_BxTp1[:, : whole + 1]
    omega_k = integrate.block_increments(rates, dt, k)  # [B, T // k, 3, 3]
    rots_gt = so3.quat_to_matrix_wxyz(q_gt)
    # The paper's two scales drop their first skip_blocks blocks each; a long block is dropped when it
    # starts inside those first skip_blocks * k samples.
    scales = [(k, 1.0, config.skip_blocks), (2 * k, config.second_scale_weight, config.skip_blocks)]
    scales += [(h, config.long_weight, -(-config.skip_blocks * k // h)) for h in config.long_horizons]
    total = 0.0
    for h, weight, skip in scales:
        r = horizon_residuals(omega_k, rots_gt, k, h)
        mask = _block_mask(valid_BxTp1[:, : r.shape[1] * h + 1], h, skip)
        total = total + weight * jnp.sum(jnp.where(mask[..., None], logcosh(r), 0.0))
    return total


def horizon_residuals(omega_k_BxJx3x3: jax.Array, rots_gt_BxTp1x3x3: jax.Array, k: int, h: int) -> jax.Array:
    """``[B, J_h, 3]`` residuals over blocks of ``h`` samples (``h / k`` a power of two), from the ``k``-blocks
    ``Omega^(k)``; the samples after the last whole block are left out (any window length works)."""
    per = h // k
    if per * k != h or per & (per - 1):
        raise ValueError(f"loss horizon {h} must be the block size {k} times a power of two")
    j_h = omega_k_BxJx3x3.shape[1] // per
    omega_h = integrate.block_products(omega_k_BxJx3x3[:, : j_h * per], per)
    gt_h = integrate.relative_increments(rots_gt_BxTp1x3x3[:, : j_h * h + 1], h)
    return so3.log(so3.relative(omega_h, gt_h))


def window_offsets(rates_BxTx3, dt_BxT, q_gt_wxyz_BxTp1x4, valid_BxTp1) -> jax.Array:
    """``[B, 3]`` mean of ``rates - w_gt`` over the samples whose both ends have valid ground truth, with
    ``w_gt = log(R_n^T R_{n+1}) / dt_n`` (0 where ``dt_n = 0``: padding)."""
    rots = so3.quat_to_matrix_wxyz(q_gt_wxyz_BxTp1x4)
    steps = so3.log(so3.relative(rots[:, :-1], rots[:, 1:]))
    positive = dt_BxT > 0
    w_gt = steps / jnp.where(positive, dt_BxT, 1.0)[..., None]
    use = (valid_BxTp1[:, :-1] & valid_BxTp1[:, 1:] & positive)[..., None]
    count = jnp.maximum(use.sum(axis=1), 1)
    return jnp.where(use, rates_BxTx3 - w_gt, 0.0).sum(axis=1) / count
