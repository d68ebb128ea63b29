"""The first piece of training through the estimator (issue #29): the causal filter as a pure, differentiable
function (``bias.filtered_rates``) gives the batch filter's output, its gradient matches central finite
differences on a short synthetic log, and the increment loss after it on the raw gyro (a network that corrects
nothing) is the two-stage pipeline's loss."""

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from scipy.spatial.transform import Rotation

from lgc_jax import bias, data, losses, train
from tests.test_identity import synthetic

RATE_HZ = 100.0


@pytest.fixture(scope="module")
def log():
    """12 s at 100 Hz (5 s at rest), the filter's config with 0.5-s blocks, its ground-truth attitudes."""
    t, gyro, acc = synthetic(RATE_HZ, rest_s=5.0, seconds=12.0)
    config = bias.generic_estimator(RATE_HZ, 1e-3).online
    rate = gyro - np.array([0.004, -0.002, 0.006])  # the true rate (the synthetic bias removed; noise kept)
    rots = [Rotation.identity()]
    for step in Rotation.from_rotvec(rate[:-1] / RATE_HZ):
        rots.append(rots[-1] * step)
    q_gt = np.roll(Rotation.concatenate(rots).as_quat(), 1, axis=1)
    return t, gyro, acc, config, q_gt


def test_the_pure_filter_is_the_batch_filter(log, x64):
    t, gyro, acc, config, _ = log
    prior = np.zeros(3)
    batch = bias.OnlineFilter(config).rates(gyro[:-1], acc[:-1], np.diff(t), prior)
    pure = jax.jit(bias.filtered_rates, static_argnums=0)(config, gyro[:-1], acc[:-1], np.diff(t), prior)
    np.testing.assert_allclose(np.asarray(pure), batch, rtol=0, atol=1e-12)
    assert np.abs(gyro[:-1] - batch).max() > 1e-3  # it did remove a bias


@pytest.fixture(scope="module")
def loss_after_filter(log):
    """The increment loss of the rates after the filter, jitted once for the module (float64)."""
    t, _, acc, config, q_gt = log

    def loss(rates_Nx3):
        dt = jnp.asarray(np.diff(t))  # float64 where the loss is traced (the tests run with x64 on)
        out = bias.filtered_rates(config, rates_Nx3, jnp.asarray(acc[:-1]), dt, jnp.zeros(3))
        return losses.increment_loss(out[None], dt[None], jnp.asarray(q_gt)[None], jnp.ones((1, len(t)), bool))

    return jax.jit(loss)


def test_the_loss_after_the_filter_is_the_two_stage_loss_when_the_network_corrects_nothing(log, loss_after_filter, x64):
    t, gyro, acc, config, q_gt = log
    dt = jnp.asarray(np.diff(t))
    end_to_end = loss_after_filter(jnp.asarray(gyro[:-1]))
    two_stage = bias.OnlineFilter(config).rates(gyro[:-1], acc[:-1], np.diff(t), np.zeros(3))
    valid = jnp.ones((1, len(dt) + 1), bool)
    expected = losses.increment_loss(jnp.asarray(two_stage)[None], dt[None], jnp.asarray(q_gt)[None], valid)
    assert float(end_to_end) == pytest.approx(float(expected), rel=1e-10)


def test_gradients_through_the_filter_match_finite_differences(log, loss_after_filter, x64):
    t, gyro, acc, config, q_gt = log
    dt = jnp.asarray(np.diff(t))
    loss = loss_after_filter
    rates = jnp.asarray(gyro[:-1] + np.random.default_rng(0).normal(0, 0.01, gyro[:-1].shape))
    grad = np.asarray(jax.jit(jax.grad(loss))(rates))
    assert np.isfinite(grad).all()
    h = 1e-6
    for idx in [(120, 0), (555, 1), (801, 2), (1000, 0)]:  # at rest, in motion, in the last blocks
        e = np.zeros(rates.shape)
        e[idx] = h
        fd = (float(loss(rates + e)) - float(loss(rates - e))) / (2 * h)
        assert grad[idx] == pytest.approx(fd, rel=1e-4, abs=1e-10), idx
    # Not the loss on the rates alone: the filter's bias, estimated from the samples, is in the gradient.
    valid = jnp.ones((1, len(dt) + 1), bool)
    plain = np.asarray(jax.jit(jax.grad(lambda r: losses.increment_loss(r[None], dt[None], jnp.asarray(q_gt)[None], valid)))(rates))
    assert np.abs(grad - plain).max() > 0.01 * np.abs(plain).max()


@pytest.mark.parametrize("through_prior", [False, True])
def test_the_training_loss_sees_each_window_through_the_shipped_steered_filter(log, x64, through_prior):
    """``train.through_filter`` (``LossConfig.through_filter``): every window filtered on its own, from a zero
    prior (``through_prior``: the estimator's own) and its first ground-truth attitude, as the shipped attitude
    form streams it."""
    t, gyro, acc, _, q_gt = log
    estimator = bias.load_estimator("euroc")
    lc = losses.LossConfig(through_filter="euroc", through_form="attitude", through_prior=through_prior)
    prior = estimator.prior_for(estimator.attitude) if through_prior else (np.zeros(3), None)
    assert not through_prior or abs(prior[0][2]) > 0.05  # EuRoC's z bias: a prior that changes the output
    starts, n = (0, 400), 650  # two windows, the second starting in motion; 50 samples after the last block
    imu = np.stack([np.concatenate([gyro[s : s + n], acc[s : s + n]], axis=1) for s in starts])
    batch = data.Batch(jnp.asarray(imu), jnp.asarray(np.stack([np.diff(t)[s : s + n] for s in starts])),
                       jnp.asarray(np.stack([q_gt[s : s + n + 1] for s in starts])), jnp.ones((2, n + 1), bool))
    rates = jnp.asarray(imu[..., :3])
    out = np.asarray(jax.jit(train.through_filter, static_argnums=0)(lc, rates, batch.imu, batch))
    for row, s in enumerate(starts):
        rot0 = Rotation.from_quat(np.roll(q_gt[s], -1)).as_matrix()
        expected = bias.OnlineFilter(estimator.attitude, steer=estimator.steer).rates(gyro[s : s + n], acc[s : s + n], np.diff(t)[s : s + n],
                                                                                       *prior, rot0_3x3=rot0)
        np.testing.assert_allclose(out[row], expected, rtol=0, atol=1e-9)
    assert train.through_filter(losses.LossConfig(), rates, batch.imu, batch) is rates  # unset: the rates as they are


def test_the_recipe_on_a_dataset_folder_goes_through_its_own_estimator(tmp_path):
    """``experiments.end_to_end --dataset DIR``: the folder's recipe, its loss after the folder's estimator: the
    generic one until ``tune_bias --dataset DIR`` writes ``DIR/bias.yaml``, then that one."""
    from lgc_jax.research import end_to_end, synthetic

    folder = synthetic.write_dataset(tmp_path / "mine", synthetic.Calibration.example(), sequences=3, seconds=20.0)
    cfg = end_to_end.recipe(str(folder), variant="calibration", epochs=40)
    assert cfg.data.dataset == str(folder) and cfg.loss.through_filter == str(folder) and cfg.model.variant == "calibration"
    assert not cfg.loss.debias and cfg.train.select_on == "aoe" and cfg.optim.restart_period == cfg.train.epochs == 40
    assert bias.load_estimator(cfg.loss.through_filter) == bias.generic_estimator(200.0, None, bias.generic_settings())
    tuned = dataclasses.replace(bias.load_estimator("euroc"), prior=(0.01, 0.0, 0.0), prior_cov=())
    bias.write_estimator(tuned, folder / "bias.yaml", "a test estimator")
    assert bias.load_estimator(cfg.loss.through_filter) == tuned


def test_the_residuals_control_differs_from_it_by_the_loss_alone():
    """``--residual --no-filter-in-loss``: the same recipe (model, schedule, selection) with no filter in the
    loss, so that a gain of the residual is the filter's in the loss, not the identity start's."""
    from lgc_jax.research import end_to_end

    residual, control = (end_to_end.recipe("tumvi", residual=True, filter_in_loss=f) for f in (True, False))
    assert residual.loss.through_filter == "tumvi" and residual.loss.through_prior and residual.model.zero_output
    assert control.loss.through_filter == "" and not control.loss.through_prior
    assert dataclasses.replace(control, loss=residual.loss) == residual
    at_prior = end_to_end.recipe("euroc", residual=True, filter_in_loss=False, start_at_prior=True)  # the gyro less the prior
    assert at_prior.model.start_bias_rad_s == bias.dataset_estimator("euroc").prior and at_prior.model.zero_output


def test_the_debiased_control_differs_from_the_control_by_its_blindness_to_a_constant():
    """``--no-filter-in-loss --debias``: the control's recipe with a loss blind to each window's constant and the
    weights kept on the validation AOE with that constant taken out; refused with the filter in the loss."""
    from lgc_jax.research import end_to_end

    control, debiased = (end_to_end.recipe("euroc", residual=True, filter_in_loss=False, debias=d) for d in (False, True))
    assert debiased.loss.debias and debiased.train.select_on == "aoe_debiased"
    assert not control.loss.debias and control.train.select_on == "aoe"
    assert dataclasses.replace(debiased, loss=control.loss, train=control.train) == control
    with pytest.raises(ValueError, match="debias goes with no filter in the loss"):
        end_to_end.recipe("euroc", residual=True, debias=True)
