"""The IMU identity check: rest, noise and bias measured at any rate; the recorded identities are what the
command measures; a real EuRoC log passes, the same log offset, noisier or scaled as another sensor is refused,
by the library and by ``lgc-jax correct``."""

import dataclasses

import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lgc_jax import bias, cli, data, identity

DENSITY = 1e-3  # rad/s/sqrt(Hz)
BIAS = np.array([0.004, -0.002, 0.006])  # rad/s


def synthetic(rate_hz: float, rest_s: float = 10.0, seconds: float = 40.0, seed: int = 0):
    """``rest_s`` at rest, level, then a tilting, turning motion; the gyro reads rate + BIAS + white noise of
    DENSITY, the accelerometer the specific force of gravity in the body frame (the attitude integrated from the
    true rate, scipy) + its own noise, shaken by the motion."""
    rng = np.random.default_rng(seed)
    t = np.arange(int(seconds * rate_hz)) / rate_hz
    moving = t >= rest_s
    rate = np.where(moving[:, None], 0.5 * np.stack([np.sin(t), np.cos(2 * t), np.sin(3 * t)], 1), 0.0)
    steps = Rotation.from_rotvec(rate[:-1] / rate_hz)
    attitude = [Rotation.identity()]
    for step in steps:
        attitude.append(attitude[-1] * step)
    up_in_body = Rotation.concatenate(attitude).inv().apply([0.0, 0.0, 9.80665])
    gyro = rate + BIAS + rng.normal(0, DENSITY * np.sqrt(rate_hz), (len(t), 3))
    acc = up_in_body + rng.normal(0, 0.02, (len(t), 3))
    acc[moving] += rng.normal(0, 1.0, (moving.sum(), 3))  # motion shakes the accelerometer
    return t, gyro, acc


@pytest.mark.parametrize("rate_hz", [100.0, 200.0, 400.0])
def test_rest_noise_and_bias_are_measured_alike_at_any_rate(rate_hz):
    m = identity.measure(*synthetic(rate_hz))
    assert m.rate_hz == pytest.approx(rate_hz)
    assert 8.5 <= m.rest_s <= 10.0  # the rest blocks (a few of the quietest part may fall out), none of the motion
    assert m.gyro_noise == pytest.approx(DENSITY, rel=0.1)
    np.testing.assert_allclose(m.bias_at_rest, BIAS, atol=4 * DENSITY / np.sqrt(8.5))


def test_a_log_that_never_rests_shows_no_noise_and_no_bias():
    t, gyro, acc = synthetic(200.0, rest_s=0.0)
    m = identity.measure(t, gyro, acc)
    assert m.bias_at_rest is None and m.gyro_noise is None and m.rest_s < identity.MIN_REST_SECONDS
    assert identity.check(identity.ImuIdentity("x", 200.0, DENSITY, 0.01, (0.1, 0.1, 0.1)), m) == []


@pytest.mark.parametrize("dataset", ["euroc", "tumvi"])
def test_the_recorded_identities_are_what_the_command_measures(data_dir, dataset):
    seqs = data.load_sequences(dataset, "train", data_dir)
    estimator = bias.load_estimator(dataset)
    std = np.sqrt(np.diag(np.asarray(estimator.prior_cov))) if estimator.prior_cov else np.zeros(3)
    fresh = identity.of_logs(dataset, [identity.measure(s.t, s.gyro, s.acc) for s in seqs], estimator.prior, std)
    recorded = identity.load(dataset)
    assert dataclasses.replace(recorded, how="") == fresh
    assert (recorded.gyro_noise is None) == (dataset == "tumvi")  # TUM-VI's hand-held sequences never rest


@pytest.fixture(scope="module")
def euroc_log(data_dir):
    """The first 60 s of a EuRoC test sequence (not one the identity was measured on): it starts at rest."""
    seq = data.load_npz(data_dir / "euroc" / "MH_04_difficult.npz").slice(0, 12000)
    return seq.t, seq.gyro.astype(np.float64), seq.acc.astype(np.float64)


def test_a_real_euroc_log_passes_and_another_sensor_is_refused(euroc_log):
    t, gyro, acc = euroc_log
    recorded = identity.load("euroc")
    assert identity.check(recorded, identity.measure(t, gyro, acc)) == []
    offset = identity.check(recorded, identity.measure(t, gyro - recorded.bias, acc))  # a gyro with no bias
    assert len(offset) == 1 and "at rest this gyro reads" in offset[0] and "z = " in offset[0]
    rng = np.random.default_rng(1)
    noisy = identity.check(recorded, identity.measure(t, gyro + rng.normal(0, 0.04, gyro.shape), acc))
    assert len(noisy) == 1 and "gyro noise" in noisy[0]  # 2.8e-3 rad/s/sqrt(Hz): beyond twice EuRoC's noisiest
    scaled = identity.check(recorded, identity.measure(t, 3.0 * gyro, acc))  # another scale, another sensor
    assert len(scaled) == 1 and "at rest this gyro reads" in scaled[0]
    assert identity.rate_warning(recorded, identity.measure(t, gyro, acc)) is None
    slow = identity.rate_warning(recorded, identity.measure(2.0 * t, gyro, acc))
    assert slow is not None and "-50.0%" in slow


def test_correct_refuses_another_sensor_unless_forced(euroc_log, tmp_path, capsys):
    t, gyro, acc = euroc_log
    csv = tmp_path / "other.csv"  # the EuRoC log with no gyro bias: another sensor's
    np.savetxt(csv, np.column_stack([t - t[0], gyro - identity.load("euroc").bias, acc]), delimiter=",", fmt="%.9f",
               header="time [s],gx,gy,gz,ax,ay,az", comments="")
    args = [str(csv), "--weights", "euroc", "--no-network", "--out", str(tmp_path / "out.csv")]
    assert cli.correct_main(args) == 2
    err = capsys.readouterr().err
    assert "not the IMU the euroc weights and estimator were fitted to" in err and "--force" in err
    assert not (tmp_path / "out.csv").exists()
    assert cli.correct_main([*args, "--force"]) == 0
    assert "(--force: corrected anyway)" in capsys.readouterr().err


def test_a_run_is_checked_against_the_imu_it_was_trained_on(euroc_log, tmp_path, capsys):
    """``--weights RUN``: the run's own ``imu.yaml`` (what training records), not its dataset's, says which IMU
    its weights fit; a EuRoC log is refused by a run of a bias-free IMU."""
    import jax
    from fixtures_runs import write_run

    from lgc_jax import config, model, runs
    from lgc_jax.config import ExperimentConfig

    t, gyro, acc = euroc_log
    cfg = ExperimentConfig()
    imu = np.column_stack([gyro, acc]).astype(np.float32)[:2000]
    weights = runs.Weights(*model.init(cfg.model, jax.random.PRNGKey(0), imu.mean(0), imu.std(0)))  # refused before it runs
    run = write_run(tmp_path / "run", cfg, weights, imu)
    mine = dataclasses.replace(identity.load("euroc"), name="my_imu", bias=(0.0, 0.0, 0.0))
    config.dump(mine, run / runs.IDENTITY)
    assert cli.identity_path(str(run), cfg.data.dataset) == run / runs.IDENTITY
    csv = tmp_path / "euroc.csv"
    np.savetxt(csv, np.column_stack([t - t[0], gyro, acc]), delimiter=",", fmt="%.9f", header="time [s],gx,gy,gz,ax,ay,az", comments="")
    assert cli.correct_main([str(csv), "--weights", str(run), "--out", str(tmp_path / "out.csv")]) == 2
    err = capsys.readouterr().err
    assert "not the IMU the my_imu weights and estimator were fitted to" in err and "z = +0.07" in err


def test_a_hand_held_still_is_not_a_rest_at_any_rate(data_dir):
    """Real data at 400 Hz (``rate_study.at_rate``, band-limited): TUM-VI's room6, held still by hand for a
    second, passed the two half-second blocks' test by chance (their means 2.4 noise spreads apart) and set a
    noise floor from the hand's tremor; its tenths of a second do not agree (21 spreads). EuRoC's V1_01 rests
    there as at 200 Hz, its band-limited noise's tenths within 1.7 spreads."""
    from lgc_jax.research.rate_study import at_rate

    room6, v101 = (data.load_sequences(ds, [name], data_dir)[0] for ds, name in (("tumvi", "room6"), ("euroc", "V1_01_easy")))
    logs = [room6, v101.slice(0, 4001)]  # the whole room (its quietest blocks set the floor), V1_01's first 20 s
    held, rests = (identity.measure(s.t, s.gyro, s.acc) for s in (at_rate(seq, 2.0) for seq in logs))
    assert held.gyro_noise is None and held.rest_s == 0.0
    assert rests.rest_s >= 2.0 and rests.bias_at_rest is not None
