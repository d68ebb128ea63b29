"""Other sample rates: a log resampled to the rate the weights were trained at, corrected, and the correction
brought back to the log's own timestamps.

Weights trained at 200 Hz see a 100 Hz or 400 Hz log as a different signal (their kernels span a fixed number
of samples, not of seconds). ``corrected_at_rate`` resamples the log to the weights' rate with an
anti-aliasing low-pass, runs the network there, and adds the correction it made, low-passed back onto the
log's timestamps, to the log's own gyro: what the log holds above the weights' band is kept, not cut.

``band_limited`` is the one resampler, for any timestamps (jittered ones included): a Kaiser-windowed sinc
sum normalised by its weights, so a constant, a gyro bias, passes exactly.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

CUTOFF = 0.45  # the low-pass cutoff, as a fraction of the slower of the two rates (its Nyquist is 0.5)
ZEROS = 32  # the kernel's half-width, in zero crossings of its sinc
KAISER_BETA = 8.0  # the window's shape: about 80 dB of stop band
_CHUNK = 4096  # output samples per block: bounds the [chunk, taps] intermediate


def uniform_times(t_s_N, rate_hz: float) -> np.ndarray:
    """``[M]`` times from ``t_s_N[0]`` at exactly ``rate_hz``, up to ``t_s_N[-1]``."""
    return t_s_N[0] + np.arange(int(np.floor((t_s_N[-1] - t_s_N[0]) * rate_hz + 1e-9)) + 1) / rate_hz


def band_limited(t_src_N, x_NxC, t_dst_M, cutoff_hz: float) -> np.ndarray:
    """``[M, C]`` float64: ``x`` low-passed at ``cutoff_hz`` and read at the times ``t_dst_M``.

    ``y(t) = sum_k x_k h(t - t_k) c_k / sum_k h(t - t_k) c_k`` with ``h`` a windowed sinc of cutoff ``cutoff_hz``,
    ``ZEROS`` zero crossings each side, and ``c_k`` the time around sample ``k`` (so jittered samples are
    weighted by the time they stand for); near the ends fewer samples take part (the normalisation keeps the
    gain at 1), so the first and last ``ZEROS / (2 cutoff_hz)`` seconds are less accurate.
    """
    t_src, t_dst = np.asarray(t_src_N, np.float64), np.asarray(t_dst_M, np.float64)
    x = np.asarray(x_NxC, np.float64)
    cell = np.gradient(t_src) if len(t_src) > 1 else np.ones(1)  # each sample's share of time: jitter-proof
    half_s = ZEROS / (2.0 * cutoff_hz)
    min_step = float(np.min(np.diff(t_src))) if len(t_src) > 1 else half_s
    taps = int(np.ceil(2.0 * half_s / min_step)) + 2  # every source sample within +-half_s of a target
    out = np.empty((len(t_dst), x.shape[1]))
    for start in range(0, len(t_dst), _CHUNK):
        t = t_dst[start : start + _CHUNK]
        first = np.searchsorted(t_src, t - half_s)
        idx = np.minimum(first[:, None] + np.arange(taps), len(t_src) - 1)  # [chunk, taps]
        tau = t[:, None] - t_src[idx]
        inside = (np.abs(tau) < half_s) & (first[:, None] + np.arange(taps) < len(t_src))
        window = np.i0(KAISER_BETA * np.sqrt(np.clip(1.0 - (tau / half_s) ** 2, 0.0, 1.0))) / np.i0(KAISER_BETA)
        h = np.where(inside, np.sinc(2.0 * cutoff_hz * tau) * window * cell[idx], 0.0)
        out[start : start + _CHUNK] = np.einsum("mk,mkc->mc", h, x[idx]) / h.sum(axis=1, keepdims=True)
    return out


def corrected_at_rate(
    rates_of: Callable[[np.ndarray], np.ndarray], t_s_N, imu_Nx6, rate_hz: float
) -> np.ndarray:
    """``[N, 3]`` corrected rates of a log at any rate, from ``rates_of``: ``[M, 6]`` raw ``[gyro, acc]`` at
    ``rate_hz`` -> ``[M, 3]`` corrected rates (the network at its own rate).

    The log is low-passed to ``CUTOFF`` of the slower rate and read on a uniform ``rate_hz`` grid; the
    correction ``rates_of(imu) - gyro`` there goes back through the same low-pass to ``t_s_N`` and is added to
    the log's gyro (float64).
    """
    t_s_N = np.asarray(t_s_N, np.float64)
    log_rate = 1.0 / float(np.median(np.diff(t_s_N)))
    cutoff = CUTOFF * min(log_rate, rate_hz)
    t_M = uniform_times(t_s_N, rate_hz)
    imu_Mx6 = band_limited(t_s_N, imu_Nx6, t_M, cutoff)
    correction_Mx3 = np.asarray(rates_of(imu_Mx6.astype(np.float32)), np.float64) - imu_Mx6[:, :3]
    return np.asarray(imu_Nx6, np.float64)[:, :3] + band_limited(t_M, correction_Mx3, t_s_N, cutoff)
