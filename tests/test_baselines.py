"""The classical baselines: they recover a known constant bias on a synthetic static sequence (Mahony only the
components gravity makes observable), are causal, run on a real sequence through the evaluation protocol, and
their gains in the code are the ones the recorded grid search chose."""

import json

import numpy as np
import pytest
from conftest import REPO_ROOT
from scipy.spatial.transform import Rotation

from lgc_jax import baselines, data, evaluate

pytest.importorskip("imufusion", reason="the baselines extra is not installed")
pytest.importorskip("ahrs", reason="the baselines extra is not installed")

BIAS = np.radians([0.5, -0.3, 0.2])  # rad/s
BIAS_BASELINES = [name for name, b in baselines.BASELINES.items() if not b.from_start]  # the VQF rows: an attitude


@pytest.fixture(scope="module")
def static():
    """60 s at rest, level (gravity along body z), gyro = a constant bias, 200 Hz."""
    t = 1.4e9 + np.arange(12000) / 200.0
    return t, np.tile(BIAS, (len(t), 1)), np.tile([0.0, 0.0, 9.81], (len(t), 1))


@pytest.mark.parametrize("name", BIAS_BASELINES)
def test_a_constant_bias_at_rest_is_recovered(static, name):
    t, gyro, acc = static
    rates = baselines.BASELINES[name].rates(t, gyro, acc, **baselines.BASELINES[name].defaults)
    np.testing.assert_allclose(rates[0], BIAS, rtol=1e-6)  # nothing is known at the first sample
    observable = slice(0, 3) if name == "fusion_offset" else slice(0, 2)  # Mahony: not about gravity (z)
    assert np.abs(rates[-1, observable]).max() < 0.01 * np.abs(BIAS).max()
    if name == "mahony_bias":
        np.testing.assert_allclose(rates[:, 2], BIAS[2])  # yaw bias: no information, no change


@pytest.fixture(scope="module")
def window(data_dir):
    seq = data.load_npz(data_dir / "euroc" / "V1_01_easy.npz", dataset="euroc")
    return evaluate.evaluation_window(seq.slice(0, 8001))


@pytest.mark.parametrize("name", BIAS_BASELINES)
def test_runs_on_a_real_sequence_and_is_causal(window, name):
    rates = baselines.method(name)(window)
    assert rates.shape == (window.n - 1, 3) and np.isfinite(rates).all()
    prefix = baselines.method(name)(window.slice(0, 3001))
    np.testing.assert_array_equal(prefix, rates[:3000])  # the first 3000 outputs do not see what follows
    ref = evaluate.reference(window)
    aoe = evaluate.score(ref, evaluate.attitude(window, rates))["aoe_deg"]
    raw = evaluate.score(ref, evaluate.attitude(window, evaluate.raw_gyro(window)))["aoe_deg"]
    assert np.isfinite(aoe) and aoe < 1.5 * raw
    if name == "mahony_bias":  # the accelerometer sees roll and pitch bias from the first second on
        assert aoe < 0.8 * raw


def test_vqf_at_rest_stays_at_its_start(static, x64):
    """At rest with a 0.5 deg/s bias (within VQF's clip), VQF's rates end near zero: it estimated the bias."""
    t, gyro, acc = static
    rates = baselines.vqf_rates(t, gyro, acc, rot0_3x3=np.eye(3))
    assert np.abs(rates[-1000:]).max() < 0.05 * np.abs(BIAS).max()


def test_vqf_rates_integrate_to_its_attitude_turned_to_the_start(window, x64):
    """The VQF rows: integrated from the start attitude, the rates give VQF's own attitude (its library's
    output, read here again) turned about the vertical to the start's heading; online VQF is causal (its rate
    is the median period of what it has seen, so to round-off); offline VQF is not."""
    vqf = pytest.importorskip("vqf")
    rot0 = evaluate.start_attitude(window)
    t, gyro, acc = window.t[:-1], window.gyro[:-1], window.acc[:-1]
    period = float(np.median(np.diff(t)))
    scaled = np.ascontiguousarray(gyro * (np.diff(t, append=t[-1] + period) / period)[:, None], np.float64)
    own = Rotation.from_quat(vqf.VQF(period).updateBatch(scaled, np.ascontiguousarray(acc, np.float64))["quat6D"], scalar_first=True)
    rates = baselines.method("vqf")(window)
    rots = Rotation.from_matrix(np.asarray(evaluate.attitude(window, rates)))
    # one turn about the world vertical takes VQF's attitudes onto the integrated ones, at every sample
    turn = rots[1:] * own.inv()
    assert np.abs(turn.as_rotvec()[:, :2]).max() < 1e-6
    assert np.ptp(turn.as_rotvec()[:, 2]) < 1e-6
    assert np.allclose((rots[0].inv() * Rotation.from_matrix(rot0)).magnitude(), 0.0, atol=1e-9)
    prefix = baselines.method("vqf")(window.slice(0, 3001))
    np.testing.assert_allclose(prefix[:-1], rates[:2999], atol=1e-6)
    offline = baselines.method("vqf_offline")(window)
    assert np.abs(baselines.method("vqf_offline")(window.slice(0, 3001))[:2999] - offline[:2999]).max() > 1e-6


def test_the_gains_are_the_recorded_search(x64):
    recorded = json.loads((REPO_ROOT / "reports" / "baselines" / "gains.json").read_text())
    assert baselines.tuned(recorded) == baselines.GAINS
    for by in recorded.values():
        for dataset, result in by.items():
            assert {s for row in result["grid"] for s in row["aoe_deg"]} == set(data.split_names(dataset, "train"))


def test_unknown_baseline():
    with pytest.raises(ValueError, match="unknown baseline 'kalman'; known: fusion_offset, mahony_bias, vqf"):
        baselines.methods(["kalman"])
