"""Bias estimators (lgc_jax.bias) on synthetic IMU data with a known bias, made by an independent integrator
(scipy's Rotation, float64): the gravity fit recovers the bias components gravity sees, rest recovers all
three, the online filter streams exactly its batch output, and the oracle fit finds the constant exactly."""

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lgc_jax import bias, integrate

RATE_HZ = 200.0
BIAS = np.array([1.5e-3, -2.0e-3, 0.8e-3])  # rad/s
G = bias.GRAVITY


def synthetic(seconds: float, tilting: bool, rest_seconds: float = 0.0, seed: int = 0, gyro_noise: float = 1e-3,
              speed: float = 0.0):
    """``(gyro [N, 3], acc [N + 1, 3], dt [N], rots [N + 1])``: a smooth rotation, gyro = rate + BIAS + noise,
    acc = R^T (a + (0, 0, g)) + noise, the first ``rest_seconds`` at rest. The world acceleration ``a`` moves
    the platform back and forth, ``speed`` (m/s) its horizontal velocity's amplitude (0: none)."""
    rng = np.random.default_rng(seed)
    n = int(seconds * RATE_HZ)
    t = np.arange(n) / RATE_HZ
    moving = (t >= rest_seconds)[:, None]
    amp = np.array([0.4, 0.3, 0.5]) if tilting else np.array([0.0, 0.0, 0.5])
    rates = moving * amp * np.sin(2 * np.pi * np.array([0.11, 0.07, 0.05]) * (t[:, None] - rest_seconds))
    dt = np.full(n, 1 / RATE_HZ)
    # Level at the start when not tilting: the body z axis, the rotation axis, is then the world vertical.
    rots = [Rotation.from_euler("xyz", [0.1, -0.05, 0.3] if tilting else [0.0, 0.0, 0.3])]
    for w, d in zip(rates, dt):
        rots.append(rots[-1] * Rotation.from_rotvec(w * d))
    matrices = np.stack([r.as_matrix() for r in rots])
    t1 = np.arange(n + 1) / RATE_HZ
    freq = np.array([0.13, 0.09])  # Hz: v = speed sin(2 pi f t) per horizontal axis
    force = np.zeros((n + 1, 3)) + [0.0, 0.0, G]
    force[:, :2] += speed * 2 * np.pi * freq * np.cos(2 * np.pi * freq * t1[:, None])
    acc = np.einsum("nji,nj->ni", matrices, force) + rng.normal(0, 0.02, (n + 1, 3))
    gyro = rates + BIAS + rng.normal(0, gyro_noise, (n, 3))
    return gyro, acc, dt, matrices


@pytest.fixture(scope="module")
def tilting():
    return synthetic(120.0, tilting=True)


def test_tilt_from_acc_takes_the_specific_force_to_vertical(x64):
    rot = np.asarray(bias.tilt_from_acc(jnp.array([1.0, -2.0, 9.5])))
    up = rot @ np.array([1.0, -2.0, 9.5])
    np.testing.assert_allclose(up / np.linalg.norm(up), [0, 0, 1], atol=1e-12)
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-12)
    np.testing.assert_allclose(np.asarray(bias.tilt_from_acc(jnp.array([0.0, 0.0, 9.8]))), np.eye(3), atol=1e-12)


def test_offline_gravity_fit_recovers_the_horizontal_bias(x64):
    """Level, yawing only: gravity sees the x and y components (body horizontal) to 4e-5 rad/s from a prior
    1.5 and 2 mrad/s off (the gyro noise's angle random walk, 8e-4 rad over the 120 s, alone is worth ~1e-5); z, which gravity cannot see, stays at the prior's (an error there would turn the
    heading, and with it, to second order, the horizontal estimate)."""
    gyro, acc, dt, _ = synthetic(120.0, tilting=False)
    prior = np.array([0.0, 0.0, BIAS[2]])
    estimate, info = jax.jit(bias.offline_bias, static_argnums=0)(bias.OfflineConfig(), gyro, acc, dt, prior)
    np.testing.assert_allclose(np.asarray(estimate)[:2], BIAS[:2], atol=4e-5)
    assert float(info["rest_s"]) == 0.0  # it never rests


def test_offline_fit_with_tilting_motion_sees_all_three(x64, tilting):
    gyro, acc, dt, _ = tilting
    estimate, _ = jax.jit(bias.offline_bias, static_argnums=0)(bias.OfflineConfig(), gyro, acc, dt, np.zeros(3))
    np.testing.assert_allclose(np.asarray(estimate), BIAS, atol=5e-5)


def test_rest_gives_all_three_components_at_once(x64):
    """10 s at rest then yawing: the vertical component too comes from the rest, to 1e-4 rad/s (the gyro noise
    averaged over 10 s is 2e-5), with a prior 0.8 to 2 mrad/s off on every axis."""
    gyro, acc, dt, _ = synthetic(60.0, tilting=False, rest_seconds=10.0)
    rest = bias.rest_blocks(bias.RestConfig(), gyro[:4000].reshape(-1, 100, 3), acc[:4000].reshape(-1, 100, 3), BIAS)
    assert np.asarray(rest[:19]).all() and not np.asarray(rest[21:]).any()  # blocks 0-19 are the first 10 s
    estimate, info = jax.jit(bias.offline_bias, static_argnums=0)(bias.OfflineConfig(), gyro, acc, dt, np.zeros(3))
    assert float(info["rest_s"]) == pytest.approx(10.0, abs=0.5)
    np.testing.assert_allclose(np.asarray(estimate), BIAS, atol=1e-4)


def test_prior_std_no_rest_applies_only_to_a_log_that_never_rests(x64):
    """``OfflineConfig.prior_std_no_rest``: a log with no rest is fitted as with that prior spread, a log with
    rest as with ``prior_std``; on the log with no rest the two spreads give two different fits."""
    prior = BIAS + np.array([1e-3, -1e-3, 2e-3])
    either = bias.OfflineConfig(prior_std=0.03, prior_std_no_rest=0.001)
    for rest_seconds, same_as in ((0.0, 0.001), (10.0, 0.03)):
        gyro, acc, dt, _ = synthetic(60.0, tilting=False, rest_seconds=rest_seconds)
        fitted = {std: bias.BiasEstimator(prior=tuple(prior), offline=cfg).offline_rates(gyro, acc, dt)
                  for std, cfg in (("either", either), (0.001, bias.OfflineConfig(prior_std=0.001)),
                                   (0.03, bias.OfflineConfig(prior_std=0.03)))}
        np.testing.assert_allclose(fitted["either"], fitted[same_as], rtol=0, atol=1e-12)
        if not rest_seconds:
            assert np.abs(fitted[0.001] - fitted[0.03]).max() > 1e-5


def test_gravity_std_rest_refits_only_a_log_that_rests(x64):
    """``OfflineConfig.gravity_std_rest``: a log with rest is fitted a second time, to the minimum of the fit with
    that gravity (on this log the fit from the start reaches the same); a log with no rest is fitted once, as
    without it."""
    loose, tight = bias.OfflineConfig(gravity_std=0.3), bias.OfflineConfig(gravity_std=0.003)
    both = dataclasses.replace(loose, gravity_std_rest=tight.gravity_std)
    fit = lambda cfg, log: bias.BiasEstimator(offline=cfg).offline_rates(*log[:3])  # the prior: zero
    resting = synthetic(60.0, tilting=True, rest_seconds=10.0, speed=0.5)
    assert np.abs(fit(loose, resting) - fit(tight, resting)).max() > 1e-5  # the gravity weight matters on this log
    np.testing.assert_allclose(fit(both, resting), fit(tight, resting), rtol=0, atol=1e-8)
    moving = synthetic(60.0, tilting=True, speed=0.5)
    np.testing.assert_allclose(fit(both, moving), fit(loose, moving), rtol=0, atol=1e-12)


REST_OFFSET = np.array([0.3e-3, -0.6e-3, 1.2e-3])  # rad/s: the gyro at rest reads BIAS + this (EuRoC's size)


@pytest.fixture(scope="module")
def offset_at_rest():
    """10 s at rest, where the gyro reads ``BIAS + REST_OFFSET``, then yawing with ``BIAS``."""
    gyro, acc, dt, rots = synthetic(60.0, tilting=False, rest_seconds=10.0)
    gyro[: int(10 * RATE_HZ)] += REST_OFFSET
    return gyro, acc, dt, rots


def test_a_rest_offset_takes_the_bias_at_rest_to_the_bias_in_motion(x64, offset_at_rest):
    """The offline fit and the online filter take z, which gravity cannot see, from the rest alone: off by the
    offset's 1.2 mrad/s without it, within 1e-4 rad/s with it (the prior 0.8 to 2 mrad/s off)."""
    gyro, acc, dt, _ = offset_at_rest
    rest = bias.RestConfig(offset=tuple(REST_OFFSET))
    fit = jax.jit(bias.offline_bias, static_argnums=0)
    for config, error in ((bias.RestConfig(), REST_OFFSET[2]), (rest, 0.0)):
        estimate, _ = fit(bias.OfflineConfig(rest=config), gyro, acc, dt, np.zeros(3))
        assert float(estimate[2]) - BIAS[2] == pytest.approx(error, abs=1e-4)
        filt = bias.OnlineFilter(bias.OnlineConfig(prior_std=5e-3, rest=config))
        after_rest = (gyro - np.asarray(filt.rates(gyro, acc[:-1], dt, np.zeros(3))))[int(10 * RATE_HZ) + 1]
        assert after_rest[2] - BIAS[2] == pytest.approx(error, abs=1e-4)


def test_rest_offsets_are_measured_where_there_is_rest(x64, offset_at_rest):
    """``tuning.rest_offsets`` finds the offset of a window with rest (to the gyro noise over 10 s) and NaN for
    one without; each window's held-out offset is the mean of the others' that rest."""
    from types import SimpleNamespace

    from lgc_jax.research import tuning

    gyro, acc, *_ = offset_at_rest
    moving, moving_acc, *_ = synthetic(30.0, tilting=True)
    windows = [SimpleNamespace(acc=acc), SimpleNamespace(acc=moving_acc), SimpleNamespace(acc=acc)]
    inputs, fits = [gyro, moving, gyro + 1e-3], np.array([BIAS, BIAS, BIAS])
    config = bias.OfflineConfig()
    offsets = tuning.rest_offsets(config, inputs, windows, fits)
    np.testing.assert_allclose(offsets[0], REST_OFFSET, atol=5e-5)
    np.testing.assert_allclose(offsets[2], REST_OFFSET + 1e-3, atol=5e-5)
    assert np.isnan(offsets[1]).all()
    held_out = tuning.held_out_rest_offsets(inputs, windows, fits)(config)
    np.testing.assert_allclose(held_out[0].rest.offset, offsets[2], rtol=1e-12)
    np.testing.assert_allclose(held_out[1].rest.offset, (offsets[0] + offsets[2]) / 2, rtol=1e-12)
    assert held_out[1].window == config.window  # the rest of the config as it was


def test_online_filter_converges_and_streams_its_batch_output(x64, tilting):
    gyro, acc, dt, _ = tilting
    filt = bias.OnlineFilter(bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0))
    batch = np.asarray(filt.rates(gyro, acc[:-1], dt, np.zeros(3)))
    state, pieces = filt.init(np.zeros(3)), []
    for a, b in [(0, 1), (1, 250), (250, 7001), (7001, len(dt))]:  # chunk sizes 1, 249, 6751, rest
        state, out = filt.step(state, gyro[a:b], acc[a:b], dt[a:b])
        pieces.append(np.asarray(out))
    np.testing.assert_allclose(np.concatenate(pieces), batch, rtol=0, atol=1e-12)  # float64 round-off
    np.testing.assert_allclose(batch[0], gyro[0])  # the prior, zero here
    estimated = gyro - batch  # b_n, the bias in use at each sample
    np.testing.assert_allclose(estimated[-1], BIAS, atol=1e-4)
    assert np.abs(estimated[-1] - BIAS).max() < 0.1 * np.abs(estimated[100] - BIAS).max()


@pytest.mark.parametrize("steer", ["attitude", "tilt"])
def test_steered_output_integrates_to_the_filters_attitude_and_streams(x64, tilting, steer):
    """``OnlineFilter(steer=...)``: started 3 deg off in tilt, the output integrated (scipy, from that start)
    is the attitude the filter carries for it (``out_rot``), and gravity brings its tilt to the truth, where
    the bias-only output keeps the start's error; in chunks it gives its batch output."""
    from lgc_jax import evaluate

    gyro, acc, dt, rots = tilting
    rot0 = (Rotation.from_rotvec([0.05, 0.0, 0.0]) * Rotation.from_matrix(rots[0])).as_matrix()
    config = bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0)
    filt = bias.OnlineFilter(config, steer=steer)
    batch = np.asarray(filt.rates(gyro, acc[:-1], dt, np.zeros(3), rot0_3x3=rot0))
    state, pieces = filt.init(np.zeros(3), rot0_3x3=rot0), []
    for a, b in [(0, 1), (1, 250), (250, 7001), (7001, len(dt))]:
        state, out = filt.step(state, gyro[a:b], acc[a:b], dt[a:b])
        pieces.append(np.asarray(out))
    np.testing.assert_allclose(np.concatenate(pieces), batch, rtol=0, atol=1e-12)

    def integrated(rates_Nx3):
        out = [Rotation.from_matrix(rot0)]
        for step in Rotation.from_rotvec(rates_Nx3 * dt[:, None]):
            out.append(out[-1] * step)
        return np.stack([r.as_matrix() for r in out])

    steered = integrated(batch)
    done = len(dt) // config.block * config.block  # the samples of the blocks completed
    np.testing.assert_allclose(steered[done], np.asarray(state.core.out_rot), atol=1e-9)
    unsteered = integrated(np.asarray(bias.OnlineFilter(config).rates(gyro, acc[:-1], dt, np.zeros(3), rot0_3x3=rot0)))
    tail = slice(len(dt) // 2, None)
    assert np.radians(evaluate.tilt_errors_deg(steered, rots))[0] == pytest.approx(0.05, abs=1e-6)
    assert np.radians(evaluate.tilt_errors_deg(steered, rots))[tail].max() < 0.005
    assert np.radians(evaluate.tilt_errors_deg(unsteered, rots))[tail].min() > 0.04


def test_smoother_carries_the_whole_log_back_to_its_start(x64, tilting):
    """The offline smoother (``OnlineFilter.smoothed_rates``): at the first block, where the filter still has
    only its prior (2 mrad/s off), the smoothed bias is within 1e-4 rad/s already. With no bias walk the bias
    is a constant, and a smoothed constant is the filter's last estimate at every block (the linear RTS
    identity; the EKF's relinearisation leaves ~5e-7 rad/s)."""
    gyro, acc, dt, _ = tilting
    estimates = {}
    for walk in (0.0, 2e-5):
        filt = bias.OnlineFilter(bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0, bias_walk=walk))
        filtered = gyro - np.asarray(filt.rates(gyro, acc[:-1], dt, np.zeros(3)))
        smoothed = gyro - filt.smoothed_rates(gyro, acc[:-1], dt, np.zeros(3))
        assert np.abs(filtered[50]).max() == 0.0  # the first block: the prior
        np.testing.assert_allclose(smoothed[[0, -1]], [BIAS, BIAS], atol=1e-4)
        estimates[walk] = filtered, smoothed
    filtered, smoothed = estimates[0.0]
    assert np.ptp(smoothed, axis=0).max() < 1e-12
    np.testing.assert_allclose(smoothed[0], filtered[-1], atol=2e-6)
    assert np.ptp(estimates[2e-5][1], axis=0).max() > 1e-7  # with a walk it may move


def test_velocity_update_sees_the_horizontal_bias_through_accelerations(x64):
    """Level, yawing, moving back and forth at up to 1.5 m/s, so that each block's mean specific force is
    off the vertical by up to 0.13 rad: with the gravity update switched off (its noise 100 rad), the velocity
    update alone (the platform's velocity bounded) recovers the two bias components gravity sees; without it
    they stay at the prior (zero)."""
    gyro, acc, dt, _ = synthetic(240.0, tilting=False, speed=1.5)
    blind = bias.OnlineConfig(block=25, prior_std=5e-3, gravity_std=100.0)
    for tau in (3.0, 30.0):  # a short and a long correlation time (the second near the gravity update)
        moving = dataclasses.replace(blind, velocity_std=1.5, velocity_time=tau)
        with_velocity = (gyro - np.asarray(bias.OnlineFilter(moving).rates(gyro, acc[:-1], dt, np.zeros(3))))[-1]
        np.testing.assert_allclose(with_velocity[:2], BIAS[:2], atol=2.5e-4)
    without = (gyro - np.asarray(bias.OnlineFilter(blind).rates(gyro, acc[:-1], dt, np.zeros(3))))[-1]
    assert np.abs(without[:2]).max() < 1e-4


def test_a_correlated_prior_carries_what_gravity_sees_to_what_it_cannot(x64):
    """Level, yawing: gravity sees x and y, not z. A prior whose covariance ties z to x (correlation 1, as the
    biases of one IMU move together with temperature) and is 1 mrad/s off on both: the estimate of z follows
    the x that gravity measured, offline and online (linear-Gaussian conditioning: z - prior_z = x - prior_x).
    Without the covariance z stays at the prior's, 1 mrad/s off."""
    gyro, acc, dt, _ = synthetic(120.0, tilting=False)
    tied = 4e-6 * np.array([[1.0, 0.0, 1.0], [0.0, 1.0, 0.0], [1.0, 0.0, 1.0]])  # (2 mrad/s)^2, x and z as one
    offset = np.array([1e-3, 0.0, 1e-3])
    base = bias.BiasEstimator(prior=tuple(BIAS - offset), online=bias.OnlineConfig(prior_std=1e-5),
                              offline=bias.OfflineConfig(prior_std=1e-5))
    correlated = dataclasses.replace(base, prior_cov=tuple(map(tuple, tied)))
    offline = (gyro - correlated.offline_rates(gyro, acc, dt)).mean(axis=0)
    np.testing.assert_allclose(offline, BIAS, atol=5e-5)
    online = (gyro - correlated.online_rates(gyro, acc[:-1], dt))[-1]
    np.testing.assert_allclose(online, BIAS, atol=1.5e-4)
    alone = (gyro - base.offline_rates(gyro, acc, dt)).mean(axis=0)
    assert abs(alone[2] - BIAS[2]) > 0.9e-3


def test_prior_weight_shrinks_the_prior_mean(x64):
    """Level, yawing (gravity blind to z): a prior at twice the true bias, halved by ``prior_weight=0.5``, puts z
    at the truth; unshrunk, z stays at the prior's, 0.8 mrad/s off. The shrunk covariance grows along the
    prior (rank one), where gravity measures no disagreement, so z keeps the shrunk mean."""
    gyro, acc, dt, _ = synthetic(120.0, tilting=False)
    online, offline = bias.OnlineConfig(prior_std=1e-5), bias.OfflineConfig(prior_std=1e-5)
    full = bias.BiasEstimator(prior=tuple(2 * BIAS), online=online, offline=offline)
    half = dataclasses.replace(full, online=dataclasses.replace(online, prior_weight=0.5),
                               offline=dataclasses.replace(offline, prior_weight=0.5))
    np.testing.assert_allclose((gyro - half.offline_rates(gyro, acc, dt)).mean(axis=0), BIAS, atol=5e-5)
    np.testing.assert_allclose((gyro - half.online_rates(gyro, acc[:-1], dt))[-1], BIAS, atol=1.5e-4)
    assert abs((gyro - full.offline_rates(gyro, acc, dt)).mean(axis=0)[2] - BIAS[2]) > 0.7e-3


def test_prior_covariance_must_be_a_covariance():
    with pytest.raises(ValueError, match="3 rows"):
        bias.BiasEstimator(prior_cov=((1.0, 0.0, 0.0),))
    with pytest.raises(ValueError, match="negative eigenvalue"):
        bias.BiasEstimator(prior_cov=((1.0, 2.0, 0.0), (2.0, 1.0, 0.0), (0.0, 0.0, 1.0)))


def test_held_out_priors_leave_each_window_out():
    from lgc_jax.research import tuning

    fits = np.random.default_rng(0).normal(size=(4, 3))
    for i, prior in enumerate(tuning.held_out_priors(fits, covariance=True)):
        others = np.delete(fits, i, axis=0)
        np.testing.assert_allclose(prior["prior"], others.mean(axis=0), rtol=1e-12)
        np.testing.assert_allclose(prior["prior_cov"], np.cov(others.T), rtol=1e-12)
        bias.BiasEstimator(**prior)  # a valid estimator prior
    assert tuning.prior_from(fits, covariance=False)["prior_cov"] == ()


def test_coordinate_search_moves_one_setting_at_a_time_to_the_minimum():
    """A separable bowl with its minimum on the grid (block 50, gravity_std 0.1, rest.gyro_std 0.04): reached in
    the first sweep, confirmed by the second; every configuration tried is in the trace."""
    from lgc_jax.research import tuning

    def objective(c):
        return (c.block - 50) ** 2 / 1e3 + (np.log(c.gravity_std) - np.log(0.1)) ** 2 + 1e3 * (c.rest.gyro_std - 0.04) ** 2
    space = {"block": (10, 25, 50, 100), "gravity_std": (0.01, 0.1, 1.0), "rest.gyro_std": (0.01, 0.02, 0.04)}
    best, trace = tuning.coordinate_search(objective, bias.OnlineConfig(), space, sweeps=3, log=lambda _: None)
    assert (best.block, best.gravity_std, best.rest.gyro_std) == (50, 0.1, 0.04)
    assert trace[0] == ("start", None, objective(bias.OnlineConfig()))
    # Two sweeps (the second improves nothing), each trying every value but the one in use at that moment. From
    # the defaults (block 100, gravity_std 0.05, off the grid, rest.gyro_std 0.02): block 10, 25, 50 (each better)
    # and then 100, 3 gravity values, 2 rest values; then 3 + 2 + 2.
    assert len(trace) == 1 + 9 + 7


def test_nested_scores_leave_each_window_out_of_its_search(x64, data_dir, monkeypatch):
    """``tuning.nested_scores`` on a one-setting space (the offline prior weight, 1 or 0): window i is scored with
    the weight of lowest held-out mean over the *other* windows, recomputed here, and with the prior of those
    windows. Zero is a poor prior mean for EuRoC's raw gyro (78 mrad/s on z), so every fold keeps 1."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 3000), name=f"w{k}"))
               for k, a in enumerate((0, 6000, 12000))]
    monkeypatch.setattr(tuning, "SPACES", {"offline": {"prior_weight": (0.0, 1.0)}})
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    nested = tuning.nested_scores(evaluate.raw_gyro, windows, fits, True, tuning.Search(forms=("offline",)), log=lambda _: None)["offline"]
    priors = tuning.held_out_priors(fits, True)
    for i, window in enumerate(windows):
        others = [j for j in range(3) if j != i]
        inner = tuning.held_out_objectives([windows[j] for j in others], [evaluate.raw_gyro(windows[j]) for j in others],
                                           tuning.held_out_priors(fits[others], True), bias.BiasEstimator())["offline"]
        weight = min((0.0, 1.0), key=lambda w: inner(bias.OfflineConfig(prior_weight=w)))
        assert weight == 1.0
        own = tuning.held_out_objectives([window], [evaluate.raw_gyro(window)], [priors[i]], bias.BiasEstimator())["offline"]
        assert nested[window.name] == pytest.approx(own(bias.OfflineConfig(prior_weight=weight)), abs=1e-9)
        assert nested[window.name] < own(bias.OfflineConfig(prior_weight=0.0))


def test_bagged_nested_scores_leave_each_window_out_twice(x64, data_dir, monkeypatch):
    """``tuning.bagged_nested_scores`` on a one-setting space (the attitude form's prior weight, 1 or 0): every
    search on EuRoC's raw gyro keeps 1 (zero is a poor prior mean for it), so the single choice, the bag and the
    median all score window i as the form with weight 1 and the prior of the other windows does."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 2000), name=f"w{k}"))
               for k, a in enumerate((0, 5000, 10000, 15000))]
    monkeypatch.setattr(tuning, "SPACES", {"attitude": {"prior_weight": (0.0, 1.0)}})
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    search = tuning.Search(forms=("attitude",), sweeps=1, bag=True)
    scores = tuning.bagged_nested_scores(evaluate.raw_gyro, windows, fits, True, search, log=lambda _: None)
    assert list(scores) == ["attitude", "attitude bag", "attitude median"]
    priors = tuning.held_out_priors(fits, True)
    for i, window in enumerate(windows):
        own = tuning.held_out_objectives([window], [evaluate.raw_gyro(window)], [priors[i]], bias.BiasEstimator())["attitude"]
        kept, dropped = own(bias.OnlineConfig(prior_weight=1.0)), own(bias.OnlineConfig(prior_weight=0.0))
        assert kept < dropped
        for row in scores.values():
            assert row[window.name] == pytest.approx(kept, abs=1e-9)
    with pytest.raises(ValueError, match=">= 4 windows"):
        tuning.bagged_nested_scores(evaluate.raw_gyro, windows[:3], fits[:3], True, search, log=lambda _: None)


def test_nested_scores_with_tails_judge_each_tail_with_its_sequence(x64, data_dir, monkeypatch):
    """With ``tails_from`` every fold's search scores the other windows' tails too, and window i's tail (which
    keeps its sequence's name: ``lookup`` tells them apart) is scored, beside it, with what that search chose."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 3000), name=f"w{k}"))
               for k, a in enumerate((0, 6000, 12000))]
    tails = [evaluate.evaluation_window(w.slice(1000, w.n)) for w in windows]
    monkeypatch.setattr(tuning, "SPACES", {"offline": {"prior_weight": (0.0, 1.0)}})
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    nested = tuning.nested_scores(evaluate.raw_gyro, windows, fits, True, tuning.Search(forms=("offline",), tails_from=1000),
                                  log=lambda _: None)["offline"]
    assert list(nested) == ["w0", "w0 tail", "w1", "w1 tail", "w2", "w2 tail"]
    priors = tuning.held_out_priors(fits, True)
    for i in range(3):
        others = [j for j in range(3) if j != i]
        scored = [windows[j] for j in others] + [tails[j] for j in others]
        inner = tuning.held_out_objectives(scored, [evaluate.raw_gyro(w) for w in scored],
                                           tuning.held_out_priors(fits[others], True) * 2, bias.BiasEstimator())["offline"]
        weight = min((0.0, 1.0), key=lambda w: inner(bias.OfflineConfig(prior_weight=w)))
        own = tuning.held_out_objectives([tails[i]], [evaluate.raw_gyro(tails[i])], [priors[i]], bias.BiasEstimator())["offline"]
        assert nested[f"w{i} tail"] == pytest.approx(own(bias.OfflineConfig(prior_weight=weight)), abs=1e-9)
    with pytest.raises(KeyError, match="no input computed for w0"):
        tuning.lookup(windows, [evaluate.raw_gyro(w) for w in windows])(tails[0])


def test_a_search_over_fewer_settings_tries_only_those(x64, data_dir, monkeypatch):
    """``settings`` restricts every form's space (``tuning.spaces``): the trace of ``tune`` names no other
    setting, and a name no form knows is refused with the known ones listed."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    assert set(tuning.spaces(["prior_std", "window"])["offline"]) == {"prior_std", "window"}
    assert set(tuning.spaces(["prior_std", "window"])["online"]) == {"prior_std"}
    assert tuning.spaces() is tuning.SPACES
    with pytest.raises(ValueError, match="unknown bogus; known: bias_walk"):
        tuning.spaces(["prior_std", "bogus"])
    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 3000), name=f"w{k}"))
               for k, a in enumerate((0, 6000))]
    monkeypatch.setattr(tuning, "SPACES", {"offline": {"prior_weight": (0.0, 1.0), "window": (500, 1000)}})
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    search = tuning.Search(forms=("offline",), sweeps=1, settings=("prior_weight",))
    chosen, traces = tuning.tune(evaluate.raw_gyro, windows, fits, True, search, log=lambda _: None)
    # the flags that repeat it; offline is every form of the patched SPACES, so --forms is left out
    assert search.flags("s.yaml") == " --start s.yaml --sweeps 1 --settings prior_weight"
    assert [name for name, _, _ in traces["offline"]] == ["start", "prior_weight"]  # 0.0; 1.0 is the default
    assert chosen.offline.window == bias.OfflineConfig().window


def test_estimator_commands_refuse_bad_arguments(capsys, tmp_path):
    """``tune_bias --settings`` names an unknown setting before any data is read; ``score_estimator`` wants
    NAME=YAML and names a missing file."""
    from experiments import score_estimator, tune_bias

    with pytest.raises(SystemExit) as exit_:
        tune_bias.main(["--dataset", "euroc", "--nested", "--settings", "prior_std", "bogus"])
    assert exit_.value.code == 2 and "unknown bogus" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        score_estimator.main(["--dataset", "euroc", "--estimator", "v8", "--out", str(tmp_path)])
    assert exit_.value.code == 2 and "NAME=YAML, got 'v8'" in capsys.readouterr().err
    missing = tmp_path / "none.yaml"
    assert score_estimator.main(["--dataset", "euroc", "--estimator", f"v8={missing}", "--out", str(tmp_path)]) == 2
    assert str(missing) in capsys.readouterr().err


def test_refit_prior_keeps_or_drops_a_rest_offset_on_its_held_out_score(x64, data_dir, monkeypatch):
    """For a network's output (here the raw gyro itself) ``refit_prior`` measures the online form's rest offset
    again, or drops it: what it returns scores no worse, held out, than every weight with either choice."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 3000), name=f"w{k}"))
               for k, a in enumerate((0, 3000, 4500))]  # MH_01 rests from 20 s to 30 s: samples 4,000-6,000
    monkeypatch.setattr(tuning, "SPACES", {"online": {"prior_weight": (0.0, 1.0)}})
    base = bias.BiasEstimator(online=bias.OnlineConfig(rest=bias.RestConfig(offset=(1e-3, 1e-3, 1e-3))))
    refit = tuning.refit_prior(base, evaluate.raw_gyro, windows)
    inputs = [evaluate.raw_gyro(w) for w in windows]
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    offsets = tuning.rest_offsets(base.online, inputs, windows, fits)
    assert not np.isnan(offsets).all()  # some window rests
    objective = tuning.held_out_objectives(windows, inputs, tuning.held_out_priors(fits, False), refit,
                                           tuning.held_out_rest_offsets(inputs, windows, fits, where_set=True))["online"]
    dropped = tuning._replace(refit.online, "rest.offset", (0.0, 0.0, 0.0))
    kept = tuning._replace(refit.online, "rest.offset", (1.0, 1.0, 1.0))  # any non-zero: measured again
    assert refit.online.rest.offset in ((0.0, 0.0, 0.0), tuning.with_rest_offset(base.online, offsets).rest.offset)
    best = objective(dropped if not any(refit.online.rest.offset) else kept)
    for weight in (0.0, 1.0):
        for cfg in (dropped, kept):
            assert best <= objective(dataclasses.replace(cfg, prior_weight=weight)) + 1e-12


def test_best_constant_bias_finds_the_bias_from_ground_truth(x64):
    gyro, _, dt, rots = synthetic(30.0, tilting=True, gyro_noise=0.0)
    valid = np.ones(len(rots), bool)
    estimate = jax.jit(bias.best_constant_bias)(gyro, dt, rots, valid)
    np.testing.assert_allclose(np.asarray(estimate), BIAS, atol=1e-9)


def test_estimator_yaml_round_trip(tmp_path):
    cov = ((4e-6, 0.0, 1e-6), (0.0, 1e-6, 0.0), (1e-6, 0.0, 2e-6))
    online = bias.OnlineConfig(block=50, rest=bias.RestConfig(offset=(1e-4, -2e-4, 3e-4)))
    est = bias.BiasEstimator(prior=(1e-3, 2e-3, 3e-3), prior_cov=cov, online=online, attitude=online,
                             attitude_bag=(online, dataclasses.replace(online, gravity_std=0.1)))
    bias.write_estimator(est, tmp_path / "b.yaml", "a header\nof two lines")
    assert bias.load_estimator(tmp_path / "b.yaml") == est
    for dataset in ("euroc", "tumvi"):
        assert isinstance(bias.load_estimator(dataset), bias.BiasEstimator)  # the shipped ones load


def test_tilt_steering_turns_the_vertical_and_no_heading(x64):
    """``_tilt_rotation``: ``R exp(c)`` has the target vertical, ``c`` is normal to both verticals (no turn about
    them), and at equal verticals it is zero with a finite gradient; an unknown steering is refused."""
    rng = np.random.default_rng(3)
    for _ in range(5):
        rot = Rotation.random(random_state=rng).as_matrix()
        target = (Rotation.from_rotvec(rng.normal(0, 0.05, 3)) * Rotation.from_matrix(rot)).as_matrix()[2]
        c = np.array(bias._tilt_rotation(jnp.asarray(rot[2]), jnp.asarray(target)))  # a copy: scipy wants it writable
        np.testing.assert_allclose((rot @ Rotation.from_rotvec(c).as_matrix())[2], target, atol=1e-12)
        assert abs(c @ rot[2]) < 1e-12 and abs(c @ target) < 1e-12
    up = jnp.asarray([0.0, 0.0, 1.0])
    assert not np.asarray(bias._tilt_rotation(up, up)).any()
    assert np.isfinite(np.asarray(jax.jacfwd(bias._tilt_rotation)(up, up))).all()
    with pytest.raises(ValueError, match="steer='yaw'"):
        bias.OnlineFilter(steer="yaw")
    with pytest.raises(ValueError, match="steer: expected one of"):
        bias.BiasEstimator(steer="yaw")


def test_accelerometer_bias_is_measured_and_taken_out(x64, tilting):
    """``tuning.accelerometer_biases`` recovers a known accelerometer bias from the ground truth of a moving,
    tilting platform; ``OnlineConfig.acc_bias`` takes it from the accelerometer, so the filter on the biased
    accelerometer gives what it gives on the true one."""
    from lgc_jax import data
    from lgc_jax.research import tuning

    acc_bias, speed = np.array([0.05, -0.12, 0.08]), 1.0
    gyro, acc, dt, rots = synthetic(60.0, tilting=True, speed=speed)
    t = np.concatenate([[0.0], np.cumsum(dt)])
    freq = np.array([0.13, 0.09])  # synthetic's: v = speed sin(2 pi f t) per horizontal axis
    p = np.zeros((len(t), 3))
    p[:, :2] = -speed / (2 * np.pi * freq) * np.cos(2 * np.pi * freq * t[:, None])
    seq = data.make_sequence("synthetic", "euroc", "a test", t=t, gyro=np.vstack([gyro, gyro[-1:]]), acc=acc + acc_bias,
                             q_gt_wxyz=Rotation.from_matrix(rots).as_quat(scalar_first=True), p_gt=p,
                             v_gt=np.zeros((len(t), 3)), gt_valid=np.ones(len(t), bool))
    np.testing.assert_allclose(tuning.accelerometer_biases([seq])[0], acc_bias, atol=3e-3)

    gyro, acc, dt, _ = tilting
    config = bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0)
    true_acc = np.asarray(bias.OnlineFilter(config).rates(gyro, acc[:-1], dt, np.zeros(3)))
    corrected = bias.OnlineFilter(dataclasses.replace(config, acc_bias=tuple(acc_bias)))
    np.testing.assert_allclose(np.asarray(corrected.rates(gyro, acc[:-1] + acc_bias, dt, np.zeros(3))), true_acc, rtol=0, atol=1e-12)
    assert np.abs(np.asarray(bias.OnlineFilter(config).rates(gyro, acc[:-1] + acc_bias, dt, np.zeros(3))) - true_acc).max() > 1e-5


def test_attitude_bag_outputs_the_mean_of_its_filters(x64, tilting):
    """``BiasEstimator.attitude_bag``: a bag of one gives the attitude form's rates, a bag of two the mean of its
    two filters' (each with its own settings), a bag with another block size too; a new ``attitude`` (``tuning.with_forms``) drops the bag; a bag
    with no attitude form, or a bagged search of another form, is refused."""
    from lgc_jax.research import tuning

    gyro, acc, dt, rots = tilting
    a, b = bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0), bias.OnlineConfig(prior_std=1e-3, gravity_std=0.2)
    est = bias.BiasEstimator(prior=tuple(BIAS), attitude=a, steer="tilt")

    def rates(e):
        return e.rates("attitude", gyro, acc, dt, rots[0])

    single = rates(est)
    np.testing.assert_array_equal(rates(dataclasses.replace(est, attitude_bag=(a,))), single)
    other = rates(dataclasses.replace(est, attitude=b))
    assert np.abs(other - single).max() > 1e-4  # the two settings differ enough to tell the mean apart
    np.testing.assert_allclose(rates(dataclasses.replace(est, attitude_bag=(a, b))), (single + other) / 2, rtol=0, atol=1e-12)
    # Filters of other block sizes: the same mean, sample by sample.
    c = dataclasses.replace(b, block=50)
    three = rates(dataclasses.replace(est, attitude_bag=(a, b, c)))
    np.testing.assert_allclose(three, (single + other + rates(dataclasses.replace(est, attitude=c))) / 3, rtol=0, atol=1e-12)
    assert tuning.with_forms(dataclasses.replace(est, attitude_bag=(a, b)), {"attitude": b}) == dataclasses.replace(est, attitude=b)
    with pytest.raises(ValueError, match="no attitude form"):
        bias.BiasEstimator(attitude_bag=(a,))
    with pytest.raises(ValueError, match="only the attitude form"):
        tuning.Search(forms=("online",), bag=True)
    with pytest.raises(ValueError, match=">= 2 windows"):
        tuning.held_out_priors(np.zeros((1, 3)), True)


def test_accelerometer_bias_after_the_search_leaves_the_search_as_it_was(x64, data_dir, monkeypatch):
    """``Search(acc_bias_after=True)``: the settings the search chooses without the accelerometer bias, then the
    bias measured on all the windows (``accelerometer_biases``) in the chosen filter; not with ``acc_bias``."""
    from lgc_jax import data, evaluate
    from lgc_jax.research import tuning

    seq = data.load_sequences("euroc", ["MH_01_easy"], data_dir)[0]
    windows = [evaluate.evaluation_window(dataclasses.replace(seq.slice(a, a + 2000), name=f"w{k}"))
               for k, a in enumerate((4000, 9000, 14000))]
    assert tuning.Search(forms=("attitude",), acc_bias_after=True).flags() == " --forms attitude --acc-bias after"
    monkeypatch.setattr(tuning, "SPACES", {"attitude": {"prior_weight": (0.0, 1.0)}})
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    plain, after = (tuning.tune(evaluate.raw_gyro, windows, fits, True, tuning.Search(forms=("attitude",), sweeps=1, acc_bias_after=a),
                                log=lambda _: None)[0] for a in (False, True))
    measured = tuning.accelerometer_biases(windows).mean(axis=0)
    assert np.abs(measured).max() > 0.05  # EuRoC's accelerometer reads ~0.1 m/s^2 too much on y
    np.testing.assert_allclose(after.attitude.acc_bias, measured, rtol=1e-12)
    assert after == tuning.with_forms(plain, {"attitude": dataclasses.replace(plain.attitude, acc_bias=after.attitude.acc_bias)})
    with pytest.raises(ValueError, match="one or the other"):
        tuning.Search(acc_bias=True, acc_bias_after=True)


def test_with_tilt_of_takes_one_heading_and_the_other_tilt(x64):
    """``with_tilt_of`` (scipy, float64): attitudes turned 3 deg about the world vertical (another heading) and
    others turned 4 deg about a world horizontal axis (another tilt) give the second's vertical, turned from the
    first about world-horizontal axes only; ``integrate.rates_between`` integrates back (scipy) to the attitudes it came from."""
    rng = np.random.default_rng(7)
    base = Rotation.random(50, random_state=rng)
    heading = Rotation.from_rotvec([0.0, 0.0, np.radians(3.0)]) * base
    tilted = Rotation.from_rotvec(np.radians(4.0) * np.array([0.6, 0.8, 0.0])) * base
    out = np.asarray(bias.with_tilt_of(jnp.asarray(heading.as_matrix()), jnp.asarray(tilted.as_matrix())))
    np.testing.assert_allclose(out[:, 2], tilted.as_matrix()[:, 2], atol=1e-12)
    turn = (Rotation.from_matrix(out) * heading.inv()).as_rotvec()  # world frame
    assert np.abs(turn[:, 2]).max() < 1e-12 and np.linalg.norm(turn, axis=1).max() > np.radians(3.9)

    # A smooth path this time: consecutive attitudes 0.6 deg or less apart.
    path = Rotation.from_rotvec(np.cumsum(rng.normal(0, 0.005, (201, 3)), axis=0)) * Rotation.from_matrix(out[0])
    dt = rng.uniform(4e-3, 6e-3, 200)
    rates = np.asarray(integrate.rates_between(jnp.asarray(path.as_matrix()), jnp.asarray(dt)))
    rebuilt = [path[0]]
    for w, d in zip(rates, dt):
        rebuilt.append(rebuilt[-1] * Rotation.from_rotvec(w * d))
    np.testing.assert_allclose(np.stack([r.as_matrix() for r in rebuilt]), path.as_matrix(), atol=1e-12)


def test_composite_form_has_the_smoothers_heading_and_the_attitude_forms_tilt(x64, tilting):
    """``BiasEstimator(composite=True).rates("composite", ...)``, integrated (scipy) from the start attitude: its
    vertical is the attitude form's and its heading the smoother's (the turn between them is horizontal); with no
    attitude form it is refused, and an estimator without the flag does not list the form; its rows are offline."""
    from lgc_jax import evaluate

    gyro, acc, dt, rots = tilting
    n = 6000  # 30 s
    gyro, acc, dt, rots = gyro[:n], acc[: n + 1], dt[:n], rots[: n + 1]
    config = bias.OnlineConfig(prior_std=5e-3, velocity_std=1.0)
    est = bias.BiasEstimator(prior=(0.0, 0.0, 0.0), smoother=config, attitude=dataclasses.replace(config, gravity_std=0.2),
                             steer="tilt", composite=True)
    assert est.forms == ("online", "offline", "smoother", "attitude", "composite")
    assert "composite" not in dataclasses.replace(est, composite=False).forms

    def integrated(rates_Nx3):
        out = [Rotation.from_matrix(rots[0])]
        for step in Rotation.from_rotvec(rates_Nx3 * dt[:, None]):
            out.append(out[-1] * step)
        return out

    composite, steered, smoothed = (integrated(est.rates(f, gyro, acc, dt, rots[0])) for f in ("composite", "attitude", "smoother"))
    verticals = [np.stack([r.as_matrix()[2] for r in x]) for x in (composite, steered)]
    np.testing.assert_allclose(verticals[0], verticals[1], atol=1e-9)
    turn = np.stack([(c * s.inv()).as_rotvec() for c, s in zip(composite, smoothed)])  # world frame
    assert np.abs(turn[:, 2]).max() < 1e-7 and np.linalg.norm(turn, axis=1).max() > 1e-4
    with pytest.raises(ValueError, match="composite: set, but there is no attitude form"):
        bias.BiasEstimator(composite=True)
    assert evaluate.mode("raw+composite") == "offline" and evaluate.mode("raw+attitude") == "online"  # its rows' mode


def test_the_median_of_the_masked_rows_is_numpy_s_lower_median(x64):
    """``bias._median_of`` (bisection, no sort: a sort does not serialise into a stored program) against numpy."""
    rng = np.random.default_rng(8)
    values = rng.normal(size=(41, 3))
    for mask in (rng.random(41) < 0.5, np.ones(41, bool), np.eye(41, dtype=bool)[3]):
        kept = np.sort(values[mask], axis=0)
        lower = kept[(len(kept) - 1) // 2]
        np.testing.assert_allclose(bias._median_of(values, mask), lower, atol=1e-12)
    np.testing.assert_array_equal(bias._median_of(values, np.zeros(41, bool)), 0.0)
