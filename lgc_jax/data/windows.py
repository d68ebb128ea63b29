"""Training inputs of SPEC.md section 4: normalisation, windows, augmentation, eval batches.

Shapes: S sequences, B windows in a batch, N IMU samples per window (ground truth has N + 1:
the attitude at both ends of every sample period).
"""

from __future__ import annotations

import typing

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax.data.sequence import Sequence

TRAIN_WINDOW = 16_000  # samples (80 s at 200 Hz), SPEC.md section 4
MAX_OFFSET = 32  # training windows start at a random offset in [0, MAX_OFFSET)
VAL_START = TRAIN_WINDOW + MAX_OFFSET  # validation: the rest of each training sequence
MULTIPLE = 32  # eval lengths are a multiple of the loss's coarsest scale (SPEC.md section 3)


def normalisation(seqs: typing.Sequence[Sequence]) -> tuple[np.ndarray, np.ndarray]:
    """Per-channel mean [6] and population std [6] (float64) of ``[gyro, acc]`` over the full
    sequences concatenated (SPEC.md section 2)."""
    x = np.concatenate([s.imu for s in seqs]).astype(np.float64)
    return x.mean(axis=0), x.std(axis=0)


class Batch(typing.NamedTuple):
    """Windows ready for jit (a pytree of arrays)."""

    imu: jax.Array  # [B, N, 6] float32 raw [gyro, acc]
    dt: jax.Array  # [B, N] float32 s, dt[n] = t[n+1] - t[n]
    q_gt_wxyz: jax.Array  # [B, N+1, 4] float32 ground truth at samples 0..N
    valid: jax.Array  # [B, N+1] bool gt_valid, False on padding


class TrainSource(typing.NamedTuple):
    """The first L = window + max_offset + 1 samples of each training sequence, stacked."""

    imu: jax.Array  # [S, L, 6] float32
    dt: jax.Array  # [S, L-1] float32
    q_gt_wxyz: jax.Array  # [S, L, 4] float32
    valid: jax.Array  # [S, L] bool


def _dt(t: np.ndarray) -> np.ndarray:
    """[N] float64 s -> [N-1] float32: differences of Unix times need float64 (ulp 2e-7 s)."""
    return np.diff(t).astype(np.float32)


def train_source(seqs: typing.Sequence[Sequence], window: int = TRAIN_WINDOW, max_offset: int = MAX_OFFSET):
    """Stack the head of every training sequence once, so each epoch only slices on device."""
    length = window + max_offset + 1
    short = [f"{s.name} ({s.n})" for s in seqs if s.n < length]
    if short:
        raise ValueError(f"sequences shorter than window + max_offset + 1 = {length}: {', '.join(short)}")
    return TrainSource(
        imu=jnp.asarray(np.stack([s.imu[:length] for s in seqs])),
        dt=jnp.asarray(np.stack([_dt(s.t[:length]) for s in seqs])),
        q_gt_wxyz=jnp.asarray(np.stack([s.q_gt_wxyz[:length] for s in seqs])),
        valid=jnp.asarray(np.stack([s.gt_valid[:length] for s in seqs])),
    )


def train_offsets(key: jax.Array, n_windows: int, max_offset: int = MAX_OFFSET) -> jax.Array:
    """[B] int32 window starts, uniform in [0, max_offset); what sample_train_batch draws."""
    return jax.random.randint(key, (n_windows,), 0, max_offset)


def sample_train_batch(
    source: TrainSource, key: jax.Array, window: int = TRAIN_WINDOW, max_offset: int = MAX_OFFSET, per_sequence: int = 1
):
    """``per_sequence`` windows of each sequence, each at its own random start: Batch with B = S * per_sequence
    (sequence-major), N = ``window``.

    Pure and jit-able (``window``, ``max_offset`` and ``per_sequence`` static). With ``per_sequence = 1`` the
    draws are those of the paper's one window per sequence.
    """
    offsets = train_offsets(key, source.imu.shape[0] * per_sequence, max_offset)
    if per_sequence > 1:
        source = jax.tree.map(lambda a: jnp.repeat(a, per_sequence, axis=0), source)

    def one(imu, dt, q, valid, o):
        cut = lambda a, n: jax.lax.dynamic_slice_in_dim(a, o, n, axis=0)
        return Batch(cut(imu, window), cut(dt, window), cut(q, window + 1), cut(valid, window + 1))

    return jax.vmap(one)(source.imu, source.dt, source.q_gt_wxyz, source.valid, offsets)


def augment(
    key: jax.Array,
    imu: jax.Array,
    gyro_noise_std: float = 8e-5,
    acc_noise_std: float = 1e-3,
    bias_max: float = 1e-3,
) -> jax.Array:
    """[B, N, 6] raw imu -> same plus Gaussian noise per sample and a constant bias per window
    and channel, uniform in [-bias_max, bias_max] (SPEC.md section 4; before normalisation)."""
    k_noise, k_bias = jax.random.split(key)
    std = jnp.array([gyro_noise_std] * 3 + [acc_noise_std] * 3, imu.dtype)
    noise = jax.random.normal(k_noise, imu.shape, imu.dtype) * std
    bias = jax.random.uniform(k_bias, (imu.shape[0], 1, imu.shape[2]), imu.dtype, -bias_max, bias_max)
    return imu + noise + bias


def validation_ranges(seqs: typing.Sequence[Sequence], start: int = VAL_START, multiple: int = MULTIPLE):
    """[(start, M)] per sequence: M = ((n - start - 1) // multiple) * multiple samples, so the
    ground truth at the end sample start + M exists."""
    ranges = [(start, ((s.n - start - 1) // multiple) * multiple) for s in seqs]
    empty = [s.name for s, (_, m) in zip(seqs, ranges) if m <= 0]
    if empty:
        raise ValueError(f"no validation samples after sample {start} in: {', '.join(empty)}")
    return ranges


def padded_batch(seqs: typing.Sequence[Sequence], ranges) -> Batch:
    """Batch of ``seqs[b]`` samples ``start_b .. start_b + M_b`` padded at the end to max M_b.

    Padding repeats the last real imu sample and attitude, with dt = 0 and valid = False, so it
    adds nothing to an integral and is masked out of any loss or metric.
    """
    n = max(m for _, m in ranges)
    imu = np.empty((len(seqs), n, 6), np.float32)
    dt = np.zeros((len(seqs), n), np.float32)
    q = np.empty((len(seqs), n + 1, 4), np.float32)
    valid = np.zeros((len(seqs), n + 1), bool)
    for b, (s, (a, m)) in enumerate(zip(seqs, ranges)):
        imu[b, :m] = s.imu[a : a + m]
        imu[b, m:] = imu[b, m - 1]
        dt[b, :m] = _dt(s.t[a : a + m + 1])
        q[b, : m + 1] = s.q_gt_wxyz[a : a + m + 1]
        q[b, m + 1 :] = q[b, m]
        valid[b, : m + 1] = s.gt_valid[a : a + m + 1]
    return Batch(jnp.asarray(imu), jnp.asarray(dt), jnp.asarray(q), jnp.asarray(valid))


def validation_batch(seqs: typing.Sequence[Sequence], start: int = VAL_START, multiple: int = MULTIPLE) -> Batch:
    """The tails of the training sequences after the training windows, one padded Batch."""
    return padded_batch(seqs, validation_ranges(seqs, start, multiple))


def test_batch(seq: Sequence, multiple: int = MULTIPLE) -> Batch:
    """The whole sequence as a B = 1 Batch, N = ((n - 1) // multiple) * multiple."""
    return padded_batch([seq], [(0, ((seq.n - 1) // multiple) * multiple)])


test_batch.__test__ = False  # not a pytest test, despite the name
