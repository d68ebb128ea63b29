"""Open-loop attitude integration of (corrected) gyro rates, and block increments for the loss.

``R_{n+1} = R_n exp(w_n dt_n)`` (SPEC.md section 1), with ``dt_n = t_{n+1} - t_n`` from the real
timestamps. ``T`` rates give ``T + 1`` orientations ``R_0 .. R_T``.

Two schedules compute the same product:
* ``method="scan"``: ``lax.scan``, the sequential recursion, O(T) steps.
* ``method="associative"``: ``lax.associative_scan`` of the matrix products, O(log T) depth; its rounding
  grows like ``log T`` instead of ``T``.

All functions are pure, take any leading batch shape, and are differentiable with respect to the rates.
"""

from __future__ import annotations

from functools import partial

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax import programs, so3

METHODS = ("scan", "associative")


def increments(rates_NxTx3: jax.Array, dt: jax.Array | float) -> jax.Array:
    """``Omega_n = exp(w_n dt_n)``: ``[..., T, 3]`` rates and scalar / ``[..., T]`` periods -> ``[..., T, 3, 3]``."""
    dt = jnp.asarray(dt, rates_NxTx3.dtype)
    if dt.ndim > 0:
        dt = dt[..., None]
    return so3.exp(rates_NxTx3 * dt)


def _initial_matrix(rot0: jax.Array, dtype) -> jax.Array:
    rot0 = jnp.asarray(rot0, dtype)
    if rot0.shape[-1] == 4:
        return so3.quat_to_matrix_wxyz(rot0)
    if rot0.shape[-2:] != (3, 3):
        raise ValueError(f"initial rotation must be [..., 3, 3] or a (w, x, y, z) quaternion [..., 4], got {rot0.shape}")
    return rot0


@partial(jax.jit, static_argnames=("method",))
def integrate(rates_NxTx3: jax.Array, dt: jax.Array | float, rot0: jax.Array, method: str = "scan") -> jax.Array:
    """Every orientation ``R_0 .. R_T`` from ``R_0 = rot0`` (matrix ``[..., 3, 3]`` or quaternion (w, x, y, z)).

    Args:
      rates_NxTx3: angular rates in rad/s, ``[..., T, 3]``.
      dt: sample periods in s, a scalar or ``[..., T]`` (``dt_n = t_{n+1} - t_n``).
      rot0: the initial attitude, broadcastable to the batch shape ``...``.
      method: ``"scan"`` (sequential) or ``"associative"`` (parallel prefix product).

    Returns:
      ``[..., T + 1, 3, 3]`` rotation matrices, in the rates' dtype.
    """
    omegas = increments(rates_NxTx3, dt)  # [..., T, 3, 3]
    r0 = jnp.broadcast_to(_initial_matrix(rot0, omegas.dtype), omegas.shape[:-3] + (3, 3))
    if method == "scan":
        step = lambda r, omega: (r @ omega,) * 2
        # scan runs over the leading axis: move time first.
        _, rots = jax.lax.scan(step, r0, jnp.moveaxis(omegas, -3, 0))
        rots = jnp.moveaxis(rots, 0, -3)
    elif method == "associative":
        prefix = jax.lax.associative_scan(jnp.matmul, omegas, axis=omegas.ndim - 3)
        rots = r0[..., None, :, :] @ prefix
    else:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    return jnp.concatenate([r0[..., None, :, :], rots], axis=-3)


def block_products(mats_NxTx3x3: jax.Array, k: int) -> jax.Array:
    """Products of ``k`` consecutive matrices, by ``log2 k`` levels of pairwise products (SPEC.md section 3).

    ``[..., T, 3, 3] -> [..., T // k, 3, 3]`` with block ``j`` equal to ``M_{kj} M_{kj+1} ... M_{kj+k-1}``.
    ``k`` must be a power of two and divide ``T``.
    """
    if k < 1 or k & (k - 1):
        raise ValueError(f"block size must be a power of two, got {k}")
    t = mats_NxTx3x3.shape[-3]
    if t % k:
        raise ValueError(f"sequence length {t} is not a multiple of the block size {k}")
    m = mats_NxTx3x3
    while m.shape[-3] > t // k:
        pairs = m.reshape(m.shape[:-3] + (m.shape[-3] // 2, 2, 3, 3))
        m = pairs[..., 0, :, :] @ pairs[..., 1, :, :]
    return m


@jax.jit
def rates_between(rots_Np1x3x3: jax.Array, dt_N: jax.Array) -> jax.Array:
    """``[N, 3]`` the constant rates that take each attitude to the next, ``log(R_n^T R_{n+1}) / dt_n``: the
    inverse of ``integrate``, which turns them back into ``rots`` from ``rots[0]``."""
    return so3.log(so3.relative(rots_Np1x3x3[:-1], rots_Np1x3x3[1:])) / dt_N[:, None]


def block_increments(rates_NxTx3: jax.Array, dt: jax.Array | float, k: int) -> jax.Array:
    """``Omega^(k)_j``, the integrated rotation over samples ``kj .. kj+k-1``: ``[..., T // k, 3, 3]``."""
    return block_products(increments(rates_NxTx3, dt), k)


def relative_increments(rots_NxTp1x3x3: jax.Array, k: int) -> jax.Array:
    """Ground-truth block increments ``X_j = R(kj)^T R(kj + k)`` from ``[..., T + 1, 3, 3]`` attitudes.

    Returns ``[..., T // k, 3, 3]``; ``T`` must be a multiple of ``k``.
    """
    t = rots_NxTp1x3x3.shape[-3] - 1
    if t % k:
        raise ValueError(f"{t} rates are not a multiple of the block size {k}")
    ends = rots_NxTp1x3x3[..., ::k, :, :]
    return so3.relative(ends[..., :-1, :, :], ends[..., 1:, :, :])


# --- logs of any length: a few compiled programs -------------------------------------------------------------


def bucket(n: int) -> int:
    """The padded length of ``n``: the smallest of 1, 2, 3, 4, 6, 8, 12, ... (``2^i`` and ``3 * 2^i``) that
    holds it. Logs of any lengths then compile a few programs each (a jit compiles once per shape, ~5 s on
    CPU), at most a third of them padding."""
    size = 1
    while size < n:
        size = size * 3 // 2 if size & (size - 1) == 0 and size > 1 else size * 4 // 3 if size > 2 else size + 1
    return size


def padded(x_Kx_, size: int):
    """``x`` grown to ``size`` rows along its first axis by repeating its last row (finite values: a masked
    step's arithmetic stays finite, and so do gradients through the ``where`` that drops it)."""
    xp = np if isinstance(x_Kx_, np.ndarray) else jnp  # numpy stays numpy: no program compiled per length
    x = xp.asarray(x_Kx_)
    return xp.concatenate([x, xp.repeat(x[-1:], size - x.shape[0], axis=0)]) if size > x.shape[0] else x


@jax.jit
def _attitudes_wxyz(rates_Nx3, dt_N, q0_wxyz):
    return so3.quat_wxyz_from_matrix(integrate(rates_Nx3, dt_N, q0_wxyz))


def attitudes_wxyz(t_s_N, rates_Nx3, q0_wxyz) -> np.ndarray:
    """``[N, 4]`` float64 attitudes (w, x, y, z) of a log: ``R_0 = q0``, ``R_{n+1} = R_n exp(w_n dt_n)`` with
    ``w_n = rates_Nx3[n]`` and ``dt_n = t_{n+1} - t_n``, computed on the log padded to its ``bucket`` (periods
    of 0 s), so that logs of any length compile a few programs."""
    n = len(t_s_N) - 1
    size = bucket(n)
    rates = padded(np.asarray(rates_Nx3, np.float64)[:n], size)  # in numpy: only the bucket's shapes reach JAX
    dt = np.where(np.arange(size) < n, padded(np.diff(np.asarray(t_s_N, np.float64)), size), 0.0)
    with jax.enable_x64(True):
        return np.asarray(programs.call(_attitudes_wxyz, rates, dt, np.asarray(q0_wxyz, np.float64)))[: n + 1]
