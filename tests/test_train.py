"""Training: schedule and optimiser against independent formulas, a tiny end-to-end run on real data,
exact resume after an interruption, and one step on 1 vs 2 CPU devices."""

import dataclasses
import json
import math
import os
import shutil
import subprocess
import sys
import textwrap
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import optax
import pytest

from lgc_jax import data, identity, runs, runtime, train
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import DataConfig, ExperimentConfig, OptimConfig, TrainConfig

# Two training sequences (even, for the 2-device test), short windows, validation on a short tail.
TINY = ExperimentConfig(
    data=DataConfig(dataset="euroc", train=("MH_01_easy", "V1_02_medium"), window=1024, max_offset=32, val_start=14000),
    optim=OptimConfig(lr=3e-3, weight_decay=1e-3, lr_floor=1e-4, restart_period=20),
    train=TrainConfig(epochs=30, seed=3, val_every=15, checkpoint_every=4, log_every=10),
)


def torch_cosine_warm_restarts(epoch: int, lr: float, floor: float, t0: int, mult: int) -> float:
    """PyTorch's CosineAnnealingWarmRestarts closed form, written out independently."""
    if epoch >= t0:
        if mult == 1:
            t_cur, t_i = epoch % t0, t0
        else:
            n = int(math.log(epoch / t0 * (mult - 1) + 1, mult))
            t_cur, t_i = epoch - t0 * (mult**n - 1) / (mult - 1), t0 * mult**n
    else:
        t_cur, t_i = epoch, t0
    return floor + (lr - floor) * (1 + math.cos(math.pi * t_cur / t_i)) / 2


@pytest.mark.parametrize("floor", [1e-3, 1e-5])
def test_schedule_is_cosine_with_warm_restarts(floor):
    optim = OptimConfig(lr=8e-4, lr_floor=floor, restart_period=600, period_mult=2)
    schedule = jax.jit(train.lr_schedule(optim))
    for epoch in [0, 1, 299, 599, 600, 601, 1200, 1799, 1800, 1801, 3000, 3999, 4199, 4200]:
        expected = torch_cosine_warm_restarts(epoch, 8e-4, floor, 600, 2)
        assert float(schedule(epoch)) == pytest.approx(expected, rel=1e-5), epoch
    if floor > optim.lr:  # the reference's setting: the rate only moves between lr and the floor
        rates = np.array([float(schedule(e)) for e in range(4000)])
        assert rates.min() == pytest.approx(8e-4) and rates.max() <= 1e-3


def test_optimizer_is_adam_with_l2_added_to_the_gradient():
    """Against Adam written out in numpy: g += wd * p; m, v moments; bias correction; eps outside the sqrt."""
    optim = OptimConfig(lr=1e-2, weight_decay=0.1, lr_floor=1e-2, restart_period=10)
    tx = train.optimizer(optim)
    p = {"w": jnp.array([1.0, -2.0, 0.5])}
    state = tx.init(p)
    p_np, m, v = np.array([1.0, -2.0, 0.5]), np.zeros(3), np.zeros(3)
    for t in range(1, 6):
        grad = np.array([0.3, -0.1, 2.0]) * t
        updates, state = tx.update({"w": jnp.array(grad)}, state, p)
        p = optax.apply_updates(p, updates)
        g = grad + 0.1 * p_np
        m = 0.9 * m + 0.1 * g
        v = 0.999 * v + 0.001 * g**2
        p_np = p_np - 1e-2 * (m / (1 - 0.9**t)) / (np.sqrt(v / (1 - 0.999**t)) + 1e-8)
        np.testing.assert_allclose(p["w"], p_np, rtol=1e-6)


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory, data_dir):
    run_dir = tmp_path_factory.mktemp("tiny") / "run"
    with jax.enable_x64(True):
        result = train.train(TINY, run_dir, data_dir=data_dir, quiet=True)
    return run_dir, result


def test_tiny_training_run_end_to_end(tiny_run):
    run_dir, result = tiny_run
    assert result.epochs == 30
    for name in [runs.CONFIG, runs.RUN_INFO, runs.NORMALISATION, runs.IDENTITY, runs.METRICS, runs.CHECKPOINTS, runs.BEST]:
        assert (run_dir / name).exists(), name
    metrics = runs.read_metrics(run_dir)
    steps = [m for m in metrics if "loss" in m]
    vals = [m for m in metrics if "val_loss" in m]
    assert [m["epoch"] for m in steps] == list(range(1, 31))
    assert [m["epoch"] for m in vals] == [0, 15, 30]
    assert all(np.isfinite(m["loss"]) and m["lr"] > 0 and m["step_s"] > 0 for m in steps)
    # Training helps: the validation loss goes down from the untrained model's.
    assert vals[-1]["val_loss"] < vals[0]["val_loss"]
    assert result.best_val_loss == pytest.approx(min(v["val_loss"] for v in vals), rel=1e-6)  # stored in float32
    assert vals[-1]["best_val"] == pytest.approx(result.best_val_loss)
    info = json.loads((run_dir / runs.RUN_INFO).read_text())
    assert info["seed"] == 3 and info["git_commit"]
    assert runs.read_config(run_dir) == TINY
    # The best weights restore, and evaluate to the recorded best validation loss.
    cfg, weights = runs.load_best_weights(run_dir)
    seqs = data.load_sequences("euroc", list(TINY.data.train))
    with jax.enable_x64(True):
        # The loop's own compiled program (op by op it took ~30 s).
        val_batch = data.validation_batch(seqs, TINY.data.val_start)
        val = train._validation_jit(train._step_config(cfg), weights.params, weights.model_state, val_batch)["loss"]
    assert float(val) == pytest.approx(result.best_val_loss, rel=1e-5)


def test_euroc_as_a_users_folder_trains_to_the_same_digits(tiny_run, tmp_path, data_dir):
    """EuRoC's shipped dataset.yaml copied beside links to its npz files, trained as a user's folder: the same
    losses to the last digit as the registered path (its first 4 epochs), and the same IMU identity."""
    reference_dir, _ = tiny_run
    root = tmp_path / "euroc"
    root.mkdir()
    shutil.copy(data.spec.SHIPPED / "euroc" / data.spec.FILENAME, root)
    for name in TINY.data.train:
        (root / f"{name}.npz").symlink_to(data_dir / "euroc" / f"{name}.npz")
    cfg = dataclasses.replace(TINY, data=dataclasses.replace(TINY.data, dataset=str(root)),
                              train=dataclasses.replace(TINY.train, epochs=4))  # fmt: skip
    with jax.enable_x64(True):
        train.train(cfg, tmp_path / "run", quiet=True)
    ours, registered = runs.read_metrics(tmp_path / "run"), runs.read_metrics(reference_dir)
    assert [m["loss"] for m in ours if "loss" in m] == [m["loss"] for m in registered if "loss" in m][:4]
    assert ours[0]["val_loss"] == registered[0]["val_loss"]  # the untrained model's validation, epoch 0
    load = lambda run: dataclasses.replace(identity.load(run / runs.IDENTITY), how="")
    assert load(tmp_path / "run") == load(reference_dir) and load(reference_dir).bias != (0.0, 0.0, 0.0)


def test_existing_run_directory_is_not_overwritten(tiny_run, data_dir):
    run_dir, _ = tiny_run
    with pytest.raises(FileExistsError, match="--resume"):
        train.train(TINY, run_dir, data_dir=data_dir, quiet=True)


class Interrupted(Exception):
    pass


def test_interrupted_run_resumes_to_the_same_parameters(tiny_run, tmp_path, data_dir):
    """Killed after epoch 1 (only the untrained model's checkpoint 0 written), resumed, killed again after epoch
    23 (last checkpoint at 20), resumed: the same final state as the uninterrupted run."""
    reference_dir, reference = tiny_run

    def crash_after(at):
        def hook(epoch):
            if epoch == at:
                raise Interrupted

        return hook

    run_dir = tmp_path / "run"
    with jax.enable_x64(True):
        for at, resume in [(1, False), (23, True)]:
            with pytest.raises(Interrupted):
                train.train(TINY, run_dir, data_dir=data_dir, resume=resume, quiet=True, on_epoch_end=crash_after(at))
        resumed = train.train(TINY, run_dir, data_dir=data_dir, resume=True, quiet=True)
    assert resumed.epochs == 30 and resumed.best_epoch == reference.best_epoch
    _, ref_weights = runs.load_best_weights(reference_dir)
    _, weights = runs.load_best_weights(run_dir)
    jax.tree.map(np.testing.assert_array_equal, weights, ref_weights)
    # Final states too (the latest checkpoints), and the metrics file has each epoch once.
    like = train.init_state(TINY, *runs.read_normalisation(run_dir))
    final = Checkpoints(run_dir / runs.CHECKPOINTS).restore(like)
    final_ref = Checkpoints(reference_dir / runs.CHECKPOINTS).restore(like)
    jax.tree.map(np.testing.assert_array_equal, final, final_ref)
    epochs = [m["epoch"] for m in runs.read_metrics(run_dir) if "loss" in m]
    assert epochs == list(range(1, 31))
    losses = [m["loss"] for m in runs.read_metrics(run_dir) if "loss" in m]
    assert losses == [m["loss"] for m in runs.read_metrics(reference_dir) if "loss" in m]


def one_step(data_dir) -> dict:
    """TINY's first optimiser step (float64 on) over all of this process's devices: loss, gradient norm, device
    count and every parameter array after the step. The step is the training loop's program, so that the one
    device run here loads what ``tiny_run`` compiled."""
    seqs = data.load_sequences("euroc", list(TINY.data.train), data_dir)
    place = train.Placement.over_devices(len(seqs))
    state = place.put_replicated(train.init_state(TINY, *data.normalisation(seqs)))
    source = place.put_batch(data.train_source(seqs, TINY.data.window, TINY.data.max_offset))
    k_window, k_step = train.epoch_keys(state.rng, 1)
    batch = data.sample_train_batch(source, k_window, TINY.data.window, TINY.data.max_offset)
    assert len(batch.imu.sharding.device_set) == jax.device_count()
    state, metrics = train._train_step_jit(train._step_config(TINY), state, batch, k_step)
    flat = {jax.tree_util.keystr(k): np.asarray(v) for k, v in jax.tree_util.tree_leaves_with_path(state.params)}
    return dict(loss=np.asarray(metrics["loss"]), grad_norm=np.asarray(metrics["grad_norm"]), devices=jax.device_count(), **flat)


TWO_DEVICES = textwrap.dedent(
    """
    import sys
    from lgc_jax import runtime
    runtime.configure(devices=2, x64=True, compilation_cache=True)  # the test run's cache
    import numpy as np
    from tests.test_train import one_step
    np.savez(sys.argv[1], **one_step(sys.argv[2]))
    """
)


def test_one_step_on_one_and_two_devices_agree(tmp_path, data_dir, x64):
    """One device in this process, two in a fresh one."""
    env = dict(os.environ, PYTHONPATH=str(Path(__file__).resolve().parents[1]))
    subprocess.run([sys.executable, "-c", TWO_DEVICES, str(tmp_path / "2.npz"), str(data_dir)], check=True, env=env, timeout=300)
    results = {1: one_step(data_dir), 2: dict(np.load(tmp_path / "2.npz"))}
    assert results[1].pop("devices") == 1 and results[2].pop("devices") == 2
    assert results[2]["loss"] == pytest.approx(float(results[1]["loss"]), rel=1e-5)
    assert len(results[1]) > 10  # the loss and every parameter array
    # Adam's first step is lr * g / (|g| + eps): for the few near-zero gradients, float32 round-off of the
    # reduction order (an all-reduce on 2 devices) moves the update; bound it at 1e-3 of the step size lr.
    for key in results[1]:
        np.testing.assert_allclose(results[2][key], results[1][key], rtol=1e-5, atol=1e-3 * TINY.optim.lr, err_msg=key)


def test_compilation_cache_folder_follows_the_environment(monkeypatch, tmp_path):
    monkeypatch.setenv(runtime.CACHE_ENV, str(tmp_path / "xla"))
    assert runtime.compilation_cache_dir() == tmp_path / "xla"
    monkeypatch.setenv(runtime.CACHE_ENV, "")
    assert runtime.compilation_cache_dir() is None
    monkeypatch.delenv(runtime.CACHE_ENV)
    assert runtime.compilation_cache_dir() == Path.home() / ".cache" / "lgc_jax" / "xla"


@pytest.mark.parametrize("opt_out", [False, True])
def test_training_restarts_itself_once_with_transparent_hugepages(opt_out):
    code = textwrap.dedent("""
        import os, sys
        from lgc_jax import runtime
        print("start", flush=True)
        runtime.use_transparent_hugepages()
        print("tunables", os.environ.get("GLIBC_TUNABLES", ""), sys.argv[1:])
    """)
    env = {k: v for k, v in os.environ.items() if k not in ("GLIBC_TUNABLES", runtime.HUGEPAGES_ENV)}
    if opt_out:
        env[runtime.HUGEPAGES_ENV] = "0"
    proc = subprocess.run([sys.executable, "-c", code, "arg"], env=env, capture_output=True, text=True, timeout=60, check=False)
    assert proc.returncode == 0, proc.stderr
    restarted = runtime.hugepages_on_request() and not opt_out
    lines = proc.stdout.splitlines()
    assert lines.count("start") == (2 if restarted else 1)  # restarted once, with the same arguments, no loop
    want = f"{runtime.HUGETLB_TUNABLE}=1" if restarted else ""
    assert lines[-1] == f"tunables {want} ['arg']"


# --- the beyond recipe's switches (issue #12) ------------------------------------------------------------------


@pytest.mark.parametrize("dataset", ["euroc", "tumvi"])
def test_beyond_configs_load_and_their_variants_build(dataset):
    from lgc_jax import cli, config, model

    cfg = config.load(ExperimentConfig, cli.recipe_config(dataset, "beyond"))
    assert cfg.loss.debias and cfg.loss.long_horizons and cfg.optim.decay_mask == "no_bn_inputs"
    assert cfg.optim.ema_decay > 0 and cfg.train.val_every <= 50 and cfg.train.select_on == "aoe_debiased"
    assert cfg.optim.lr_floor < cfg.optim.lr and cfg.data.windows_per_sequence > 1
    for variant in ("faithful", "causal"):
        params, _ = model.init(model.ModelConfig(variant), jax.random.PRNGKey(0), np.zeros(6), np.ones(6))
        assert sum(np.size(p) for p in jax.tree.leaves(params)) == 31_090
    with pytest.raises(config.ConfigError, match="decay_mask"):
        config.from_dict(ExperimentConfig, {"optim": {"decay_mask": "some"}})


def test_decay_mask_spares_exactly_the_kernels_that_feed_a_batchnorm():
    from lgc_jax import model

    params, _ = model.init(model.ModelConfig(), jax.random.PRNGKey(0), np.zeros(6), np.ones(6))
    mask = train.decay_mask(params, "no_bn_inputs")
    spared = sorted(jax.tree_util.keystr(p) for p, m in jax.tree_util.tree_leaves_with_path(mask) if not m)
    expected = sorted(f"['blocks']['dsc{i}']['{k}']['kernel']" for i in range(1, 5) for k in ("depthwise", "pointwise"))
    assert spared == expected
    assert all(jax.tree.leaves(train.decay_mask(params, "all")))
    # In the optimiser: with a zero gradient, only the decayed weights move (those that are not zero).
    tx = train.optimizer(OptimConfig(lr=1e-2, weight_decay=0.1, decay_mask="no_bn_inputs"))
    updates, _ = tx.update(jax.tree.map(jnp.zeros_like, params), tx.init(params), params)
    moved = jax.tree.map(lambda u: bool(jnp.any(u != 0)), updates)
    nonzero = jax.tree.map(lambda p: bool(jnp.any(p != 0)), params)
    assert jax.tree.leaves(moved) == [m and n for m, n in zip(jax.tree.leaves(mask), jax.tree.leaves(nonzero))]


def test_ema_and_several_windows_per_sequence_in_the_real_step(data_dir):
    """Two steps with ema_decay 0.5: ema = 0.25 p0 + 0.25 p1 + 0.5 p2 (p_k the weights after k steps); the
    batch holds 2 windows of each sequence, each a slice of its own sequence."""
    cfg = dataclasses.replace(
        TINY,
        data=dataclasses.replace(TINY.data, windows_per_sequence=2),
        optim=dataclasses.replace(TINY.optim, ema_decay=0.5, decay_mask="no_bn_inputs"),
    )
    seqs = data.load_sequences("euroc", list(cfg.data.train), data_dir)
    source = data.train_source(seqs, cfg.data.window, cfg.data.max_offset)
    batch = data.sample_train_batch(source, jax.random.PRNGKey(1), cfg.data.window, cfg.data.max_offset, per_sequence=2)
    assert batch.imu.shape == (4, cfg.data.window, 6)
    for b in range(4):  # window b is a slice of sequence b // 2
        seq_imu = np.asarray(source.imu[b // 2])
        start = next(o for o in range(cfg.data.max_offset) if np.array_equal(seq_imu[o : o + 8], batch.imu[b, :8]))
        np.testing.assert_array_equal(batch.imu[b], seq_imu[start : start + cfg.data.window])
    mean, std = data.normalisation(seqs)
    state = train.init_state(cfg, mean, std)
    history = [state.params]
    step = jax.jit(train.train_step, static_argnums=0)
    with jax.enable_x64(True):
        for k in range(2):
            state, _ = step(cfg, state, batch, jax.random.PRNGKey(k))
            history.append(state.params)
    expected = jax.tree.map(lambda p0, p1, p2: 0.25 * p0 + 0.25 * p1 + 0.5 * p2, *history)
    jax.tree.map(lambda e, g: np.testing.assert_allclose(g, e, rtol=1e-6, atol=1e-9), expected, state.ema_params)
    assert not jax.tree.all(jax.tree.map(lambda a, b: bool(jnp.all(a == b)), history[0], history[2]))  # it trained
