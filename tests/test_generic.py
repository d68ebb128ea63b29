"""The generic estimator: settings in seconds, so that a 100, 200 or 400 Hz log behaves alike; a known bias
recovered at each rate with no prior (the online filter at each rate, the offline fit through the tool); the
online form streams its batch output; ``lgc-jax correct`` with no ``--weights`` uses it and changes a foreign
gyro by its bias."""

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lgc_jax import bias, cli, data, identity, integrate
from tests.test_identity import BIAS, DENSITY, synthetic

LARGE_BIAS = BIAS + np.array([0.0, 0.0, 0.07])  # rad/s: EuRoC-sized on z, far from any prior


def log_at(rate_hz: float):
    t, gyro, acc = synthetic(rate_hz, rest_s=10.0, seconds=30.0)
    return t, gyro + (LARGE_BIAS - BIAS), acc


@pytest.mark.parametrize("rate_hz", [100.0, 200.0, 400.0])
def test_a_known_bias_is_recovered_alike_at_any_rate(rate_hz, x64):
    t, gyro, acc = log_at(rate_hz)
    measured = identity.measure(t, gyro, acc)
    estimator = bias.generic_estimator(rate_hz, measured.gyro_noise, bias.generic_settings())
    assert estimator.online.block == round(bias.generic_settings().block_s * rate_hz)  # seconds, not samples
    assert estimator.offline.window == round(bias.generic_settings().window_s * rate_hz)
    dt = np.diff(t)
    online = estimator.online_rates(gyro[:-1], acc[:-1], dt)
    rest = (t[:-1] > 5.0) & (t[:-1] < 10.0)  # the last seconds of rest: the output should read zero
    np.testing.assert_allclose(online[rest].mean(axis=0), 0.0, atol=2e-3)  # the noise of 5 s of samples, ~0.5e-3


def test_rest_on_a_shaking_platform_is_found_by_the_accelerometer_s_own_noise(x64):
    """A MAV waiting with its rotors spinning: the accelerometer shakes at rest (0.4 m/s^2, beyond the fixed 0.3
    bound). With the log's measured accelerometer noise the online filter still finds that rest and reads the
    large z bias there; with the fixed bound alone it misses it, and gravity cannot see z on a level IMU."""
    t, gyro, acc = log_at(200.0)
    rest = t < 10.0
    acc[rest] += np.random.default_rng(1).normal(0, 0.4, (rest.sum(), 3))
    measured = identity.measure(t, gyro, acc)
    assert measured.acc_noise is not None
    dt, late_rest = np.diff(t), (t[:-1] > 5.0) & (t[:-1] < 10.0)
    z_at_rest = {}
    for acc_noise in (measured.acc_noise, None):
        estimator = bias.generic_estimator(200.0, measured.gyro_noise, bias.generic_settings(), acc_noise)
        z_at_rest[acc_noise] = abs(estimator.online_rates(gyro[:-1], acc[:-1], dt)[late_rest, 2].mean())
    assert z_at_rest[measured.acc_noise] < 2e-3 < 0.03 < z_at_rest[None]  # rad/s, measured 0.7e-3, 0.077


def test_v2_02_rests_at_its_start_with_its_rotors_spinning(data_dir):
    """Real data: EuRoC V2_02's first 2 s are at rest (ground-truth rate < 0.006 rad/s) on a shaking MAV, its
    accelerometer spread 0.36-0.40 m/s^2. The online forms' rest bound, from the log's own noise, takes them; the
    fixed bound (the offline fit's) does not."""
    (seq,) = data.load_sequences("euroc", ["V2_02_medium"], data_dir)
    measured = identity.measure(seq.t, seq.gyro, seq.acc)
    estimator = bias.generic_estimator(measured.rate_hz, measured.gyro_noise, bias.generic_settings(), measured.acc_noise)
    m = estimator.online.rest.block
    first = slice(0, 4 * m)  # the first four blocks, 2 s
    gyro, acc = seq.gyro[first].reshape(4, m, 3), seq.acc[first].reshape(4, m, 3)
    assert np.asarray(bias.rest_blocks(estimator.online.rest, gyro, acc, np.zeros(3))).all()
    assert not np.asarray(bias.rest_blocks(estimator.offline.rest, gyro, acc, np.zeros(3))).any()


def test_the_gyro_noise_in_motion_is_measured_from_each_block(x64):
    """``motion_noise``: a gyro whose white noise is ten times what the filter was told follows, block by block,
    the filter told the true density (its second differences measure it), and not the one told too little."""
    t, gyro, acc = log_at(200.0)
    gyro = gyro + np.random.default_rng(2).normal(0, 10 * DENSITY * np.sqrt(200.0), gyro.shape)
    gyro, acc, dt = gyro[:-1], acc[:-1], np.diff(t)
    config = bias.generic_estimator(200.0, DENSITY, bias.generic_settings()).attitude
    out = {(noise, k): bias.OnlineFilter(dataclasses.replace(config, gyro_noise=noise, motion_noise=k, wide_std=0.0)).rates(
               gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3)) for noise, k in ((DENSITY, 1.0), (DENSITY, 0.0), (10 * DENSITY, 0.0))}  # fmt: skip
    measured, told_wrong = (np.abs(out[key] - out[10 * DENSITY, 0.0]).max() for key in ((DENSITY, 1.0), (DENSITY, 0.0)))
    assert measured < 0.2 * told_wrong  # rad/s off the filter told the truth, measured 3.0e-4 and 2.4e-3


def test_on_logs_that_start_at_rest_the_online_form_is_no_worse_than_the_first_rest_mean(data_dir):
    """Issue #27: never more than 10 % worse than the gyro less its first-rest mean on a sequence that starts at
    rest (EuRoC's V1_01, V2_02 and V1_03: measured 4.46 / 5.15, 2.16 / 4.08, 1.30 / 1.86 deg)."""
    from lgc_jax import evaluate
    from lgc_jax.research import generic

    windows = [evaluate.evaluation_window(s) for s in data.load_sequences("euroc", ["V1_01_easy", "V2_02_medium", "V1_03_difficult"], data_dir)]
    online = generic._aoe(windows, generic.generic_method(bias.generic_settings(), "attitude"))
    first_rest = generic._aoe(windows, evaluate.first_rest)
    assert all(online[name] <= 1.1 * first_rest[name] for name in online), (online, first_rest)


def test_the_online_form_streams_its_batch_output(x64):
    t, gyro, acc = log_at(200.0)
    gyro, acc, dt = gyro[:-1], acc[:-1], np.diff(t)
    estimator = bias.generic_estimator(200.0, DENSITY)
    filt = bias.OnlineFilter(estimator.online)  # the steered forms stream alike: test_bias.py
    batch = filt.rates(gyro, acc, dt, estimator.prior, rot0_3x3=np.eye(3))
    state, chunks, start = filt.init(estimator.prior, rot0_3x3=np.eye(3)), [], 0
    for size in (37, 500, 1, 2200, 999999):
        state, out = filt.step(state, gyro[start : start + size], acc[start : start + size], dt[start : start + size])
        chunks.append(out)
        start += size
    np.testing.assert_allclose(np.concatenate(chunks), batch, rtol=0, atol=1e-9)


def test_correct_without_weights_is_the_generic_estimator(tmp_path, capsys):
    t, gyro, acc = log_at(200.0)
    csv = tmp_path / "robot.csv"
    np.savetxt(csv, np.column_stack([t, gyro, acc]), delimiter=",", fmt="%.9f", header="time [s],gx,gy,gz,ax,ay,az", comments="")
    assert cli.correct_main([str(csv), "--out", str(tmp_path / "out.csv")]) == 0  # the offline fit
    out = capsys.readouterr().out
    assert "the generic estimator (offline" in out and "measured over" in out
    corrected = np.loadtxt(tmp_path / "out.csv", delimiter=",", skiprows=1)[:, 1:4]
    assert np.median(np.abs(corrected - gyro)) < 0.1  # a bias, not a rewrite of the motion
    np.testing.assert_allclose(np.median(gyro - corrected, axis=0), LARGE_BIAS, atol=1.5e-3)  # 2 % of the largest
    assert cli.correct_main([str(csv), "--out", str(tmp_path / "online.csv"), "--bias", "online"]) == 0
    corrected = np.loadtxt(tmp_path / "online.csv", delimiter=",", skiprows=1)[:, 1:4]
    np.testing.assert_allclose(np.median(gyro - corrected, axis=0), LARGE_BIAS, atol=3e-3)  # the causal filter
    datasheet = tmp_path / "datasheet.csv"  # a stiffer bias walk: a different filter, the same bias at rest
    assert cli.correct_main([str(csv), "--out", str(datasheet), "--bias", "online", "--bias-instability", "1e-5"]) == 0
    stiff = np.loadtxt(datasheet, delimiter=",", skiprows=1)[:, 1:4]
    assert np.abs(stiff - corrected).max() > 1e-5  # rad/s, measured 6.7e-5: the flag reaches the filter
    np.testing.assert_allclose(np.median(gyro - stiff, axis=0), LARGE_BIAS, atol=3e-3)
    assert cli.correct_main([str(csv), "--out", str(tmp_path / "x.csv"), "--bias", "none"]) == 2
    assert "--weights generic --bias none" in capsys.readouterr().err


def test_a_thousand_logs_of_other_lengths_compile_a_few_programs_in_flat_memory(x64):
    """What ``lgc-jax correct`` does with the generic estimator (its attitude form, every twentieth log its offline
    fit, and the integration), for 1,000 logs of 1,000 lengths in one process: the programs of the first logs'
    buckets serve all the others, and the memory does not grow (each length compiled anew, XLA ran out of code
    memory after ~200 logs)."""
    import resource

    import jax

    from lgc_jax import integrate

    t_all, gyro_all, acc_all = log_at(200.0)
    compiles = []
    jax.monitoring.register_event_duration_secs_listener(
        lambda event, seconds, **_: compiles.append(event) if event == "/jax/core/compile/backend_compile_duration" else None
    )
    lengths = np.random.default_rng(0).permutation(np.arange(1000, 2000))  # 5 to 10 s: 3 buckets of blocks, 2 of the fit
    counts, peak_mib = [], []
    for i, n in enumerate(lengths):
        t, gyro, acc = t_all[:n], gyro_all[:n], acc_all[:n]
        measured = identity.measure(t, gyro, acc)
        estimator = bias.generic_estimator(measured.rate_hz, measured.gyro_noise, bias.generic_settings())
        dt_N = np.append(np.diff(t), t[1] - t[0])
        form = "offline" if i % 20 == 0 else "attitude"  # the offline fit costs ~0.15 s a log: a twentieth of them
        rates = estimator.rates(form, gyro.astype(np.float64), np.concatenate([acc, acc[-1:]]).astype(np.float64), dt_N, np.eye(3))
        q = integrate.attitudes_wxyz(t, rates, (1.0, 0.0, 0.0, 0.0))
        assert q.shape == (n, 4) and np.isfinite(q).all()
        counts.append(len(compiles))
        peak_mib.append(resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024)
    assert counts[-1] - counts[199] == 0, counts[-1] - counts[199]  # no compilation after the first 200 logs
    assert counts[-1] < 150
    assert peak_mib[-1] - peak_mib[199] < 50  # MiB


def moving_then_rest(gyro_bias_3, moving_s: float = 20.0, seconds: float = 30.0, rate_hz: float = 200.0, amplitude: float = 0.5):
    """A log that tilts and turns for ``moving_s`` (rates of ``amplitude`` rad/s) and then rests: ``(t, gyro, acc,
    dt, truth)``, the first three of the periods (the last sample dropped), ``truth`` the attitudes at every
    sample (scipy)."""
    rng = np.random.default_rng(1)
    t = np.arange(int(seconds * rate_hz)) / rate_hz
    rate = np.where((t < moving_s)[:, None], amplitude * np.stack([np.sin(t + 1), np.cos(2 * t), np.sin(3 * t)], 1), 0.0)
    truth = [Rotation.identity()]
    for step in Rotation.from_rotvec(rate[:-1] / rate_hz):
        truth.append(truth[-1] * step)
    truth = Rotation.concatenate(truth)
    gyro = rate + gyro_bias_3 + rng.normal(0, DENSITY * np.sqrt(rate_hz), rate.shape)
    acc = truth.inv().apply([0.0, 0.0, 9.80665]) + rng.normal(0, 0.02, rate.shape)
    return t[:-1], gyro[:-1], acc[:-1], np.diff(t), truth


def attitude_error(rates, dt, truth, n: int) -> float:
    """rad: the attitude the rates integrate to from the truth's start, against the truth, at sample ``n``."""
    end = Rotation.from_matrix(np.asarray(integrate.integrate(rates[:n], dt[:n], np.eye(3))[-1]))
    return (end * truth[n].inv()).magnitude()


def test_the_first_rest_replaces_the_guess_and_turns_the_heading_it_cost(x64):
    """A log that tilts and turns for 20 s before it first rests, with a gyro bias far outside the generic prior:
    at the first rest block the filter takes the bias from it and turns its heading by what the guess cost
    (``anchor_std``); without that, the prior holds the bias back and the heading error is undone more slowly.
    (A steady turn about the vertical would look like rest to any detector: gyro and accelerometer constant.)"""
    t, gyro, acc, dt, truth = moving_then_rest(LARGE_BIAS)
    estimator = bias.generic_estimator(200.0, DENSITY, bias.generic_settings())
    first_block_after = (t > 20.5) & (t < 21.0)  # the bias the first rest block gave
    bias_error, end_error = {}, {}
    for anchor in (estimator.attitude.anchor_std, 0.0):
        config = dataclasses.replace(estimator.attitude, anchor_std=anchor, wide_std=0.0)
        unsteered = bias.OnlineFilter(config).rates(gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3))
        bias_error[anchor] = np.abs((gyro - unsteered)[first_block_after].mean(axis=0) - LARGE_BIAS).max()
        rates = bias.OnlineFilter(config, steer="attitude").rates(gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3))
        end_error[anchor] = attitude_error(rates, dt, truth, len(dt))
    assert bias_error[estimator.attitude.anchor_std] < 2e-3 < 5e-3 < bias_error[0.0]  # measured 0.7e-3, 9.5e-3 rad/s
    # rad; before the rest the guess (zero) cost 1.3 rad (0.076 rad/s x 20 s, where z stays near the vertical)
    assert end_error[estimator.attitude.anchor_std] < 0.04 < end_error[0.0]  # measured 0.029, 0.062


def test_the_wide_twin_takes_over_a_bias_the_prior_rules_out_and_leaves_one_it_allows(x64):
    """``wide_std``: moving from the start with a bias far outside the tight prior, the twin's innovations win
    within seconds and its state is taken, so the attitude is held before any rest; with a bias the prior allows,
    it never takes over (the output is the tight filter's, to round-off). Streamed in chunks, the same numbers."""
    config = bias.generic_estimator(200.0, DENSITY, bias.generic_settings()).attitude
    twin, alone = dataclasses.replace(config, wide_std=0.2), dataclasses.replace(config, wide_std=0.0)
    t, gyro, acc, dt, truth = moving_then_rest(LARGE_BIAS, amplitude=1.0)
    before_rest = int(np.searchsorted(t, 20.0))
    errors = {}
    for name, c in (("twin", twin), ("alone", alone)):
        rates = bias.OnlineFilter(c, steer="attitude").rates(gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3))
        errors[name] = attitude_error(rates, dt, truth, before_rest)
    assert errors["twin"] < 0.05 < 0.5 < errors["alone"]  # rad at 20 s, measured 0.011, 0.79
    t, gyro, acc, dt, _ = moving_then_rest(BIAS, amplitude=1.0)
    filt = bias.OnlineFilter(twin, steer="attitude")
    batch = filt.rates(gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3))
    alone_rates = bias.OnlineFilter(alone, steer="attitude").rates(gyro, acc, dt, np.zeros(3), rot0_3x3=np.eye(3))
    np.testing.assert_allclose(batch, alone_rates, rtol=0, atol=1e-12)  # round-off: the pair is stepped as a batch
    state, chunks, start = filt.init(np.zeros(3), rot0_3x3=np.eye(3)), [], 0
    for size in (37, 2500, 1, 999999):
        state, out = filt.step(state, gyro[start : start + size], acc[start : start + size], dt[start : start + size])
        chunks.append(out)
        start += size
    np.testing.assert_allclose(np.concatenate(chunks), batch, rtol=0, atol=1e-9)


@pytest.mark.parametrize("flags", [["--weights", "euroc", "--gyro-noise", "1e-3"], ["--weights", "euroc", "--bias-instability", "1e-5"],
                                   ["--gyro-noise", "-1"], ["--bias-instability", "0"]])
def test_datasheet_figures_are_refused_where_they_mean_nothing(tmp_path, capsys, flags):
    """Refused before the log is read (it does not exist): for tuned weights, or not positive."""
    assert cli.correct_main([str(tmp_path / "missing.csv"), "--out", str(tmp_path / "x.csv"), *flags]) == 2
    assert flags[-2] in capsys.readouterr().err


def test_a_datasheet_bias_instability_is_the_walk_over_its_time():
    settings = bias.with_datasheet(bias.generic_settings(), 1e-4)
    assert settings.bias_walk == pytest.approx(1e-4 / np.sqrt(bias.INSTABILITY_TIME_S))
    assert bias.with_datasheet(bias.generic_settings(), None) == bias.generic_settings()


def test_a_slow_turn_that_looks_at_rest_is_not_taken_for_a_bias(x64):
    """Rest 10 s, move 10 s, turn slowly and smoothly about the vertical for 2 s (0.05 rad/s: gyro and
    accelerometer as quiet as at rest, what a hovering MAV shows), move again: the rest tests take the turn for a
    rest. Online, it disagrees with the bias the first rest gave (``rest_gate``); offline, with the median of the
    rests (``offline_rest_agree``). Without those checks the turn is read as bias (EuRoC V1_01 at 100 Hz: 33 deg
    online, 23 offline, against 4.5 and 3.3 at 200 Hz)."""
    rng, rate_hz = np.random.default_rng(5), 200.0
    t = np.arange(int(32 * rate_hz)) / rate_hz
    wave = 0.5 * np.stack([np.sin(t + 1), np.cos(2 * t), np.sin(3 * t)], 1)
    moving = ((t >= 10) & (t < 20)) | (t >= 22)
    rate = np.where(moving[:, None], wave, 0.0) + np.where(((t >= 20) & (t < 22))[:, None], [0.0, 0.0, 0.05], 0.0)
    truth = [Rotation.identity()]
    for step in Rotation.from_rotvec(rate[:-1] / rate_hz):
        truth.append(truth[-1] * step)
    gyro = rate + LARGE_BIAS + rng.normal(0, DENSITY * np.sqrt(rate_hz), rate.shape)
    acc = Rotation.concatenate(truth).inv().apply([0.0, 0.0, 9.80665]) + rng.normal(0, 0.02, rate.shape)
    acc[moving] += rng.normal(0, 1.0, (moving.sum(), 3))
    dt, after = np.diff(t), t[:-1] >= 22.5
    error = {}
    for checked in (True, False):
        settings = bias.generic_settings()
        if not checked:
            settings = dataclasses.replace(settings, rest_gate=0.0, offline_rest_agree=0.0)
        estimator = bias.generic_estimator(rate_hz, DENSITY, settings)
        online = estimator.online_rates(gyro[:-1], acc[:-1], dt)
        offline = estimator.offline_rates(gyro[:-1], acc, dt)
        error[checked] = [abs((out - rate[:-1])[after, 2].mean()) for out in (online, offline)]
    assert max(error[True]) < 2e-3  # rad/s: measured 0.29e-3 online, 0.22e-3 offline
    assert min(error[False]) > 5e-3  # 0.013, 0.0085


def test_shipping_a_new_grid_choice_keeps_the_settings_its_grids_do_not_search():
    """``experiments.generic --ship`` writes what its grids chose; the settings chosen by their own screens (the
    rest checks at five rates, the offline fit's second pass where a log rests) keep the values shipped."""
    from lgc_jax.research import generic

    online = dataclasses.replace(bias.DEFAULT_GENERIC, prior_std=0.004)
    offline = dataclasses.replace(bias.DEFAULT_GENERIC, offline_prior_std=0.03, window_s=20.0)
    ship = generic.shipped({("both", "online"): online, ("both", "offline"): offline})
    assert (ship.prior_std, ship.offline_prior_std, ship.window_s) == (0.004, 0.03, 20.0)
    assert all(getattr(ship, k) == getattr(bias.generic_settings(), k) > 0 for k in generic.KEPT)


def test_a_choice_between_equal_scores_keeps_the_first_whatever_the_round_off():
    """TUM-VI's rooms never rest, so the wide twin changes their scores by round-off alone (1e-13 deg): the first
    point is kept, as between exact equals, and a real gain still wins."""
    from lgc_jax.research import generic

    scores = [({"wide_std": 0.0}, {"room1": 1.3843768295822172}), ({"wide_std": 0.05}, {"room1": 1.3843768295822159})]
    assert generic.choose(scores, ["room1"]).wide_std == 0.0
    assert generic.choose(scores + [({"wide_std": 0.2}, {"room1": 1.38})], ["room1"]).wide_std == 0.2


def test_a_kalman_update_with_a_share_of_its_gain_against_the_joseph_form(x64):
    """``bias._kalman_scalar`` with ``trust_S``: the state estimate moves by that share of the optimal gain, and the
    covariance is the Joseph form's ``(I - K h^T) P (I - K h^T)^T + r K K^T`` for that gain (numpy, float64); all
    shares 1: the plain update."""
    rng = np.random.default_rng(7)
    a = rng.normal(size=(9, 9))
    cov, h, dx, z, r = a @ a.T + np.eye(9), rng.normal(size=9), rng.normal(size=9) * 1e-2, 0.3, 0.05
    trust = np.ones(9)
    trust[2] = 0.0
    new_dx, new_cov, _ = bias._kalman_scalar(dx, cov, h, z, r, trust)
    gain = trust * (cov @ h) / (h @ cov @ h + r)
    i_kh = np.eye(9) - np.outer(gain, h)
    np.testing.assert_allclose(new_cov, i_kh @ cov @ i_kh.T + r * np.outer(gain, gain), rtol=1e-10, atol=1e-12)
    np.testing.assert_allclose(new_dx, dx + gain * (z - h @ dx), rtol=1e-12)
    assert new_dx[2] == dx[2]
    plain = bias._kalman_scalar(dx, cov, h, z, r)
    for ours, theirs in zip(bias._kalman_scalar(dx, cov, h, z, r, np.ones(9)), plain):
        np.testing.assert_array_equal(ours, theirs)


def test_after_the_first_rest_the_flight_does_not_turn_the_heading(data_dir, x64):
    """EuRoC MH_03's first 45 s (it rests at 8-11 s, then flies): fully trusted, the velocity updates turned the
    generic attitude filter's heading 10 deg between 25 and 35 s (its bias stayed within 0.001 rad/s); with the
    shipped ``heading_trust`` they do not."""
    from lgc_jax import evaluate

    seq = evaluate.evaluation_window(data.load_sequences("euroc", ["MH_03_medium"], data_dir)[0]).slice(0, 45 * 200 + 1)
    gyro, dt, start = seq.gyro[:-1].astype(np.float64), np.diff(seq.t), evaluate.start_attitude(seq)
    truth = Rotation.from_quat(seq.q_gt_wxyz.astype(np.float64), scalar_first=True)[[7000, 8000, -1]]  # 35, 40, 45 s
    heading = {}
    for trust in (bias.generic_settings().heading_trust, 1.0):
        settings = dataclasses.replace(bias.generic_settings(), heading_trust=trust)
        estimator, _ = bias.generic_for_log(seq.t, seq.gyro, seq.acc, settings)
        rates = estimator.attitude_rates(gyro, seq.acc[:-1].astype(np.float64), dt, start)
        ends = np.asarray(integrate.integrate(rates, dt, np.asarray(start)))[[7000, 8000, -1]]
        heading[trust] = np.abs(np.degrees((Rotation.from_matrix(ends) * truth.inv()).as_rotvec()[:, 2])).max()
    assert heading[bias.generic_settings().heading_trust] < 4.0 < 8.0 < heading[1.0]  # deg: measured 3.0, 10.6
