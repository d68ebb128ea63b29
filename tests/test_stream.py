"""Streaming inference equals the batch model: exactly aligned for the causal variant, 11 samples late for the
faithful one (and flush gives the rest), whatever the chunk sizes; the state never grows. The shipped tumvi pipeline (network, then its filter) streams too."""

import numpy as np
import pytest
from fixtures_runs import random_weights

from lgc_jax import bias, data, evaluate, model, pretrained, stream

SAMPLES = 1200  # 6 s of MH_04: more than the 532-sample history, and quick to compile
TOL = 1e-5  # rad/s


@pytest.fixture(scope="module")
def imu(data_dir):
    return data.load_npz(data_dir / "euroc" / "MH_04_difficult.npz").imu[:SAMPLES]


@pytest.fixture(scope="module")
def models(imu):
    """variant -> (Streamer, batch output [SAMPLES, 3])."""
    out = {}
    for variant in ("causal", "faithful"):
        cfg = model.ModelConfig(variant=variant)
        weights = random_weights(cfg, imu, seed=3)
        out[variant] = stream.Streamer(cfg, *weights), np.asarray(stream.batch_rates(cfg, *weights, imu))
    return out


def run(streamer: stream.Streamer, imu_Nx6, sizes) -> np.ndarray:
    """Every output of a stream fed chunks of ``sizes`` (cycled) then flushed: ``[N + lag, 3]``."""
    state, outs, start, i = streamer.init(), [], 0, 0
    while start < len(imu_Nx6):
        stop = min(start + sizes[i % len(sizes)], len(imu_Nx6))
        state, rates = streamer.step(state, imu_Nx6[start:stop])
        assert rates.shape == (stop - start, 3)
        outs.append(np.asarray(rates))
        start, i = stop, i + 1
    return np.concatenate(outs + [np.asarray(streamer.flush(state))])


@pytest.mark.parametrize("chunk", [1, 7, 200, SAMPLES])
def test_causal_stream_equals_batch(models, imu, chunk):
    streamer, batch = models["causal"]
    assert streamer.lag == 0
    np.testing.assert_allclose(run(streamer, imu, [chunk]), batch, rtol=0, atol=TOL)


def test_the_stream_start_is_not_history(models, imu):
    """What the Streamer's start window is for: a history of repeated first samples reproduces the DSC stack's
    replication padding but not the zeros the attention pads with, which reach the first 22 causal outputs."""
    streamer, batch = models["causal"]
    history = model.receptive_field(streamer.config)[0]
    padded = np.concatenate([np.repeat(imu[:1], history, 0), imu])
    naive = np.asarray(stream.batch_rates(streamer.config, streamer.params, streamer.model_state, padded))[history:]
    error = np.abs(naive - batch).max(axis=1)
    start = history - model.RECEPTIVE_PAST
    assert start == 22 and error[:start].max() > 10 * TOL and error[start:].max() < TOL


@pytest.mark.parametrize("sizes", [[7], [SAMPLES], [1, 200, 7, 3, 1, 1, 200]])
def test_faithful_stream_lags_by_the_lookahead(models, imu, sizes):
    streamer, batch = models["faithful"]
    assert streamer.lag == model.LOOKAHEAD == 11
    out = run(streamer, imu, sizes)
    assert out.shape == (SAMPLES + 11, 3) and np.isnan(out[:11]).all()
    np.testing.assert_allclose(out[11:], batch, rtol=0, atol=TOL)


@pytest.mark.parametrize("n", [5, 21])
def test_short_faithful_streams(models, imu, n):
    """Shorter than the lookahead plus the attention's start: flush pads with NaN and still ends like the batch."""
    streamer, _ = models["faithful"]
    out = run(streamer, imu[:n], [7])
    expected = stream.batch_rates(streamer.config, streamer.params, streamer.model_state, imu[:n])
    assert out.shape == (n + 11, 3) and np.isnan(out[:11]).all()
    np.testing.assert_allclose(out[11:], expected, rtol=0, atol=TOL)


def test_state_has_constant_size(models, imu):
    streamer, _ = models["faithful"]
    state = streamer.init()
    shapes = [x.shape for x in state]
    for start in range(0, SAMPLES, 200):
        state, _ = streamer.step(state, imu[start : start + 200])
        assert [x.shape for x in state] == shapes and int(state.seen) == min(start + 200, 532)
    assert state.history_Hx6.shape == (sum(model.receptive_field(streamer.config)), 6)
    np.testing.assert_array_equal(state.history_Hx6, imu[-532:])


def test_bad_chunks_are_refused(models):
    streamer, _ = models["causal"]
    for shape in [(0, 6), (4, 3), (6,), ()]:
        with pytest.raises(ValueError, match="chunk"):
            streamer.step(streamer.init(), np.zeros(shape, np.float32))


def test_the_shipped_tumvi_pipeline_streams_its_batch_output(x64, data_dir):
    """``--weights tumvi``, what a robot runs: the network streamed chunk by chunk (11 samples late), each output
    fed on to the steered attitude filter refit to it, equals the batch pipeline (network, then filter)."""
    shipped, estimator = pretrained.load("tumvi"), pretrained.load_estimator("tumvi")
    assert shipped.info["default_bias"] == "attitude" and not estimator.attitude_bag
    seq = data.load_npz(data_dir / "tumvi" / "room2.npz").slice(0, SAMPLES + 1)
    imu, acc, dt = seq.imu[:-1], seq.acc[:-1].astype(np.float64), np.diff(seq.t)
    rot0 = evaluate.start_attitude(seq)
    net = np.asarray(stream.batch_rates(shipped.config.model, shipped.weights.params, shipped.weights.model_state, imu), np.float64)
    batch = estimator.attitude_rates(net, acc, dt, rot0)
    streamer = stream.Streamer(shipped.config.model, shipped.weights.params, shipped.weights.model_state)
    filt = bias.OnlineFilter(estimator.attitude, steer=estimator.steer)
    rates_state, filter_state = streamer.init(), filt.init(*estimator.prior_for(estimator.attitude), rot0_3x3=rot0)
    out, done = [], 0
    for start in range(0, SAMPLES, 300):
        rates_state, rates = streamer.step(rates_state, imu[start : start + 300])
        rates = np.asarray(rates, np.float64)[np.isfinite(np.asarray(rates)).all(axis=1)]  # the first 11: not yet
        filter_state, corrected = filt.step(filter_state, rates, acc[done : done + len(rates)], dt[done : done + len(rates)])
        out.append(np.asarray(corrected))
        done += len(rates)
    rates = np.asarray(streamer.flush(rates_state), np.float64)
    filter_state, corrected = filt.step(filter_state, rates, acc[done:], dt[done:])
    out.append(np.asarray(corrected))
    np.testing.assert_allclose(np.concatenate(out), batch, rtol=0, atol=TOL)
