"""lgc_jax.resample: a band-limited signal survives 200 -> 100 -> 200 Hz and 200 -> 400 -> 200 Hz (oracle: the
signal's own formula at the new times), a constant passes exactly, and the correction comes back at the log's
own timestamps."""

import numpy as np
import pytest

from lgc_jax import resample

RNG_SEED = 14
RATE_HZ = 200.0
SECONDS = 40.0
TOLERANCE = 5e-4  # of the signal's peak, away from the ends; measured 6e-5 (uniform) .. 4e-4 (1 us jitter)


def signal(t_N, freqs_Cx8, phases_Cx8, amps_Cx8, t0):
    """[N, C] sums of sinusoids, all below the slower rate's cutoff: band-limited."""
    arg = 2 * np.pi * freqs_Cx8[None] * (t_N[:, None, None] - t0) + phases_Cx8[None]
    return (amps_Cx8[None] * np.sin(arg)).sum(axis=2) + 0.01


@pytest.fixture(scope="module")
def log():
    rng = np.random.default_rng(RNG_SEED)
    n = int(SECONDS * RATE_HZ)
    t = 1.4e9 + np.arange(n) / RATE_HZ + rng.normal(0.0, 1e-6, n)  # EuRoC/TUM-VI stamps jitter ~1 us
    shape = (6, 8)
    params = rng.uniform(0.05, 30.0, shape), rng.uniform(0, 2 * np.pi, shape), rng.uniform(0.1, 1.0, shape)
    return t, (lambda tt: signal(tt, *params, t[0]))


@pytest.mark.parametrize("rate_hz", [100.0, 400.0])
def test_band_limited_round_trip(log, rate_hz):
    t, f = log
    x = f(t)
    cutoff = resample.CUTOFF * min(rate_hz, RATE_HZ)
    t_mid = resample.uniform_times(t, rate_hz)
    mid = resample.band_limited(t, x, t_mid, cutoff)
    back = resample.band_limited(t_mid, mid, t, cutoff)
    edge_s = resample.ZEROS / (2 * cutoff)  # the documented less accurate ends
    inner, inner_mid = np.abs(t - t[0] - SECONDS / 2) < SECONDS / 2 - 2 * edge_s, np.abs(t_mid - t[0] - SECONDS / 2) < SECONDS / 2 - 2 * edge_s
    peak = np.abs(x).max()
    assert np.abs(mid - f(t_mid))[inner_mid].max() < TOLERANCE * peak
    assert np.abs(back - x)[inner].max() < TOLERANCE * peak
    assert np.abs(np.diff(t_mid) - 1 / rate_hz).max() < 1e-6


def test_a_constant_passes_exactly_and_a_bias_correction_comes_back(log):
    t, f = log
    imu = f(t).astype(np.float32)
    const = np.full((len(t), 2), 0.37)
    np.testing.assert_allclose(resample.band_limited(t, const, t[::3] + 1e-3, 45.0), 0.37, rtol=1e-12)
    # A "network" that only removes a bias: the correction is constant, so the log's own gyro minus the bias
    # comes back at the log's own timestamps, whatever the rates.
    bias = np.array([0.01, -0.02, 0.03])
    rates = resample.corrected_at_rate(lambda imu_Mx6: imu_Mx6[:, :3] - bias, t, imu, 150.0)
    assert rates.shape == (len(t), 3)
    np.testing.assert_allclose(rates, imu[:, :3].astype(np.float64) - bias, atol=1e-6)  # the network gets float32


def test_a_sequence_at_another_rate(data_dir):
    """``rate_study.at_rate``: 1/2 keeps every other sample and its ground truth exactly; 1.5 (not an integer
    ratio) puts samples at 1.5x the rate with the ground-truth attitude slerped between its two neighbours
    (oracle: scipy's Slerp in float64 at the new stamps) and the IMU band-limited."""
    from scipy.spatial.transform import Rotation, Slerp

    from lgc_jax import data
    from lgc_jax.research.rate_study import at_rate

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0].slice(0, 2001)  # 10 s at 200 Hz
    half = at_rate(seq, 0.5)
    np.testing.assert_array_equal(half.t, seq.t[::2])
    np.testing.assert_array_equal(half.q_gt_wxyz, seq.q_gt_wxyz[::2])
    np.testing.assert_array_equal(half.gt_valid, seq.gt_valid[::2])

    faster = at_rate(seq, 1.5)
    assert faster.n == 3001 and np.median(np.diff(faster.t)) == pytest.approx(np.median(np.diff(seq.t)) / 1.5, rel=1e-3)
    gt = Rotation.from_quat(seq.q_gt_wxyz.astype(np.float64), scalar_first=True)
    expected = Slerp(seq.t, gt)(faster.t)
    ours = Rotation.from_quat(faster.q_gt_wxyz.astype(np.float64), scalar_first=True)
    assert np.abs((expected.inv() * ours).magnitude()).max() < 1e-6  # float32 storage
    edge = int(resample.ZEROS / (2 * resample.CUTOFF * seq.rate_hz) * seq.rate_hz * 1.5) + 1
    inner = slice(edge, -edge)  # the resampler's documented less accurate ends
    span = (seq.t >= faster.t[inner][0]) & (seq.t <= faster.t[inner][-1])  # the same seconds of the old log
    np.testing.assert_allclose(faster.gyro[inner].mean(axis=0), seq.gyro[span].mean(axis=0), atol=1e-3)
