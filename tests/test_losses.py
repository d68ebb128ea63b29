"""The two-scale log-cosh loss of SPEC.md section 3 on real EuRoC ground truth."""

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lgc_jax import losses, so3
from lgc_jax.data import load_npz
from lgc_jax.losses import increment_loss

T = 512  # 32 blocks of 16, 16 of 32: 27 + 11 count after the 5 skipped at each scale


@pytest.fixture(scope="module")
def window(data_dir):
    """Samples 1000 .. 1000 + T of MH_01_easy: (dt [T], q_gt [T + 1, 4], ground-truth rates [T, 3]) in float64."""
    seq = load_npz(data_dir / "euroc" / "MH_01_easy.npz")
    sl = slice(1000, 1000 + T + 1)
    q = seq.q_gt_wxyz[sl].astype(np.float64)
    dt = np.diff(seq.t[sl])
    with jax.enable_x64(True):
        rots = so3.quat_to_matrix_wxyz(jnp.array(q))
        rates = np.asarray(so3.log(so3.relative(rots[:-1], rots[1:]))) / dt[:, None]
    return dt, q, rates


def loss64(rates, dt, q, valid=None):
    valid = np.ones((1, T + 1), bool) if valid is None else valid
    return increment_loss(jnp.array(rates)[None], jnp.array(dt)[None], jnp.array(q)[None], jnp.array(valid))


def test_logcosh_is_accurate_and_smooth(x64):
    x = jnp.array([0.0, 1e-6, 1e-3, 9.99e-3, 1e-2, 0.5, 3.0, 50.0, -2.0])
    # log cosh x = log1p(cosh x - 1) = log1p(2 sinh^2(x / 2)): no cancellation in float64.
    expected = np.log1p(2 * np.sinh(np.asarray(x) / 2) ** 2)
    np.testing.assert_allclose(losses.logcosh(x), expected, rtol=1e-12, atol=1e-300)
    np.testing.assert_allclose(jax.vmap(jax.grad(losses.logcosh))(x), np.tanh(np.asarray(x)), rtol=1e-12, atol=1e-300)
    assert np.isfinite(losses.logcosh(jnp.array(1e4)))


def test_zero_for_ground_truth_rates_and_grows_with_bias(x64, window):
    dt, q, rates = window
    assert float(loss64(rates, dt, q)) < 1e-20
    biases = [1e-4, 1e-3, 1e-2, 1e-1]
    values = [float(loss64(rates + np.array([b, -b, 0.5 * b]), dt, q)) for b in biases]
    assert all(a < b for a, b in zip(values, values[1:])), values
    # Small residuals: log cosh r ~ r^2 / 2, so 10x the bias gives ~100x the loss.
    assert values[1] / values[0] == pytest.approx(100.0, rel=0.05)


def test_gradient_matches_finite_differences(x64, window):
    dt, q, rates = window
    rng = np.random.default_rng(0)
    perturbed = rates + rng.normal(scale=0.02, size=rates.shape)
    grad = np.asarray(jax.grad(lambda r: loss64(r, dt, q))(jnp.array(perturbed)))
    h = 1e-6
    for idx in [(100, 0), (255, 1), (300, 2), (511, 0), (40, 1)]:  # 40: inside a skipped block
        e = np.zeros_like(perturbed)
        e[idx] = h
        fd = (float(loss64(perturbed + e, dt, q)) - float(loss64(perturbed - e, dt, q))) / (2 * h)
        assert grad[idx] == pytest.approx(fd, rel=1e-4, abs=1e-9), idx
    assert np.all(grad[: 5 * 16] == 0.0)  # the first 5 blocks of 16 (and of 32) are dropped


def test_masked_blocks_have_no_effect(x64, window):
    dt, q, rates = window
    rng = np.random.default_rng(1)
    base = rates + rng.normal(scale=0.01, size=rates.shape)
    valid = np.ones((1, T + 1), bool)
    valid[0, 200] = False  # kills the 16-block 12 (192..208) and the 32-block 6 (192..224)
    changed = base.copy()
    changed[192:208] += 0.5  # inside the masked blocks only
    assert float(loss64(changed, dt, q, valid)) == pytest.approx(float(loss64(base, dt, q, valid)), rel=1e-12)
    assert float(loss64(changed, dt, q)) > 100 * float(loss64(base, dt, q))
    # A block-end flag counts too: sample 224 ends 16-block 13 and 32-block 6.
    end_only = np.ones((1, T + 1), bool)
    end_only[0, 224] = False
    changed_end = base.copy()
    changed_end[208:224] += 0.5
    assert float(loss64(changed_end, dt, q, end_only)) == pytest.approx(float(loss64(base, dt, q, end_only)), rel=1e-12)


def test_long_horizons_add_the_residuals_of_long_blocks(x64, window):
    """A constant rate error seen over 128-sample blocks, against scipy's rotations in float64; any length."""
    from scipy.spatial.transform import Rotation

    dt, q, rates = window
    err = np.array([2e-3, -1e-3, 5e-4])
    n = 500  # not a multiple of 128: the samples after the last whole block are left out
    cfg = losses.LossConfig(long_horizons=(128,), long_weight=1.0, second_scale_weight=0.0)
    got = increment_loss(jnp.array(rates[:n] + err)[None], jnp.array(dt[:n])[None], jnp.array(q[: n + 1])[None],
                                jnp.ones((1, n + 1), bool), cfg)  # fmt: skip
    short = increment_loss(jnp.array(rates[:n - n % 16] + err)[None], jnp.array(dt[:n - n % 16])[None],
                                  jnp.array(q[: n - n % 16 + 1])[None], jnp.ones((1, n - n % 16 + 1), bool),
                                  losses.LossConfig(second_scale_weight=0.0))  # fmt: skip
    gt = Rotation.from_quat(q[:, [1, 2, 3, 0]])  # scipy is (x, y, z, w)
    expected = 0.0
    for j in range(1, n // 128):  # block 0 starts inside the first skip_blocks * 16 = 80 samples: dropped
        est = Rotation.identity()
        for i in range(128 * j, 128 * (j + 1)):
            est = est * Rotation.from_rotvec((rates[i] + err) * dt[i])
        r = ((gt[128 * j].inv() * gt[128 * (j + 1)]).inv() * est).as_rotvec()
        expected += np.sum(np.log(np.cosh(r)))
    assert float(got) - float(short) == pytest.approx(expected, rel=1e-6)


def test_debiased_loss_ignores_a_constant_bias_only(x64, window):
    dt, q, rates = window
    cfg = losses.LossConfig(debias=True, long_horizons=(256,))
    noisy = rates + np.random.default_rng(0).normal(0, 1e-3, rates.shape)

    def loss(r):
        return float(increment_loss(jnp.array(r)[None], jnp.array(dt)[None], jnp.array(q)[None], jnp.ones((1, T + 1), bool), cfg))

    base = loss(noisy)
    assert loss(noisy + [3e-3, -2e-3, 1e-2]) == pytest.approx(base, rel=1e-9)
    assert loss(noisy + np.linspace(0, 1e-2, T)[:, None]) > 2 * base  # a ramp is not constant: seen
