"""The training loop (SPEC.md section 4): optax, sharded over CPU devices, orbax checkpoints, resumable.

One epoch is one optimiser step on a batch holding one window per training sequence. The state is one pytree
(``TrainState``), the step a pure jit-compiled function ``(state, batch, key) -> (state, metrics)``; the per-
epoch keys are ``fold_in(state.rng, epoch)``, so a run resumed from any checkpoint repeats the uninterrupted
run exactly.

Run directory::

    RUN/config.yaml          the resolved ExperimentConfig
    RUN/run.json             seed, devices (of all processes), processes, git commit, versions, start time
    RUN/normalisation.json   input mean / std over the training sequences (also inside the model state)
    RUN/imu.yaml             the identity of the IMU trained on (lgc_jax.identity): lgc-jax correct checks a log with it
    RUN/metrics.jsonl        one JSON line per epoch (loss, lr, step time) and per validation (val_loss)
    RUN/checkpoints/<epoch>  orbax: the whole TrainState, the newest two
    RUN/best/<epoch>         orbax: params + model_state with the lowest validation loss so far
"""

from __future__ import annotations

import dataclasses
import json
import math
import os
import subprocess
import sys
import time
import typing
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np
import optax
from jax.sharding import NamedSharding
from jax.sharding import PartitionSpec as P

from lgc_jax import bias, data, distributed, evaluate, identity, integrate, losses, metrics, model, runs, so3
from lgc_jax import config as config_lib
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import ExperimentConfig
from lgc_jax.runs import Weights


class TrainState(typing.NamedTuple):
    params: dict
    model_state: dict  # BatchNorm running statistics and the input normalisation
    opt_state: typing.Any
    ema_params: dict  # the moving average of params (OptimConfig.ema_decay); params itself when off
    epoch: jax.Array  # optimiser steps done
    rng: jax.Array  # the run's base key (raw uint32[2]); per-epoch keys are fold_in(rng, epoch)
    best_val_loss: jax.Array  # lowest validation loss so far (inf before the first validation)
    best_epoch: jax.Array


# --- optimiser -------------------------------------------------------------------------------------------------


def lr_schedule(optim: config_lib.OptimConfig) -> optax.Schedule:
    """PyTorch's CosineAnnealingWarmRestarts(T_0, T_mult, eta_min) evaluated at the epoch index.

    ``lr = floor + (lr0 - floor) (1 + cos(pi t / T_i)) / 2`` with ``t`` the epochs into the current period
    ``T_i = T_0 T_mult^i``. With the reference's floor above ``lr0`` the rate rises from ``lr0`` to the floor.
    """
    t0, mult = optim.restart_period, optim.period_mult

    def schedule(epoch):
        epoch = jnp.asarray(epoch, jnp.float32)
        if mult == 1:
            cycle = jnp.floor(epoch / t0)
            start, period = cycle * t0, jnp.float32(t0)
        else:
            cycle = jnp.floor(jnp.log1p(epoch * (mult - 1) / t0) / math.log(mult))
            start = t0 * (mult**cycle - 1) / (mult - 1)
            period = t0 * mult**cycle
        # Guard the log's rounding at period boundaries.
        over = epoch - start >= period
        start, period = jnp.where(over, start + period, start), jnp.where(over, period * mult, period)
        t = epoch - start
        return optim.lr_floor + (optim.lr - optim.lr_floor) * (1 + jnp.cos(jnp.pi * t / period)) / 2

    return schedule


def decay_mask(params: dict, which: str) -> dict:
    """The pytree of bools saying which weights L2 decays (``OptimConfig.decay_mask``).

    ``"no_bn_inputs"`` spares the depthwise and pointwise kernels of the DSC blocks: each feeds a BatchNorm,
    which undoes their scale, so decay only shrinks them (and with them the activations the running
    statistics must follow) without changing the loss.
    """

    def decayed(path, _):
        keys = [getattr(k, "key", None) for k in path]
        feeds_norm = keys[0] == "blocks" and keys[-2] in ("depthwise", "pointwise") and keys[-1] == "kernel"
        return which == "all" or not feeds_norm

    return jax.tree_util.tree_map_with_path(decayed, params)


def optimizer(optim: config_lib.OptimConfig) -> optax.GradientTransformation:
    """Adam with L2 weight decay added to the gradient before the moments (PyTorch ``Adam(weight_decay=)``)."""
    return optax.chain(
        optax.add_decayed_weights(optim.weight_decay, mask=lambda p: decay_mask(p, optim.decay_mask)),
        optax.scale_by_adam(b1=0.9, b2=0.999, eps=1e-8),
        optax.scale_by_learning_rate(lr_schedule(optim)),
    )


# --- pure steps ------------------------------------------------------------------------------------------------


def init_state(cfg: ExperimentConfig, imu_mean_6, imu_std_6) -> TrainState:
    rng, k_init = jax.random.split(jax.random.PRNGKey(cfg.train.seed))
    params, model_state = model.init(cfg.model, k_init, imu_mean_6, imu_std_6)
    return TrainState(
        params=params,
        model_state=model_state,
        opt_state=optimizer(cfg.optim).init(params),
        ema_params=jax.tree.map(jnp.copy, params),  # its own buffers: the step donates both
        epoch=jnp.array(0, jnp.int32),
        rng=rng,
        best_val_loss=jnp.array(jnp.inf, jnp.float32),
        best_epoch=jnp.array(-1, jnp.int32),
    )


def epoch_keys(rng: jax.Array, epoch: int) -> tuple[jax.Array, jax.Array]:
    """(window key, step key) of an epoch: a function of the run's key and the epoch alone."""
    k_window, k_step = jax.random.split(jax.random.fold_in(rng, epoch))
    return k_window, k_step


def train_step(cfg: ExperimentConfig, state: TrainState, batch: data.Batch, key: jax.Array):
    """One optimiser step on ``batch``: augmentation, forward (train mode), loss, backward, Adam update."""
    k_augment, k_dropout = jax.random.split(key)
    aug = cfg.augment
    imu = data.augment(k_augment, batch.imu, aug.gyro_noise_std, aug.acc_noise_std, aug.bias_max)

    def loss_fn(params):
        rates, model_state = model.apply(cfg.model, params, state.model_state, imu, train=True, rng=k_dropout)
        rates = through_filter(cfg.loss, rates, imu, batch)
        return losses.increment_loss(rates, batch.dt, batch.q_gt_wxyz, batch.valid, cfg.loss), model_state

    (loss, model_state), grads = jax.value_and_grad(loss_fn, has_aux=True)(state.params)
    updates, opt_state = optimizer(cfg.optim).update(grads, state.opt_state, state.params)
    params = optax.apply_updates(state.params, updates)
    decay = cfg.optim.ema_decay
    ema = jax.tree.map(lambda e, p: decay * e + (1 - decay) * p, state.ema_params, params)  # decay 0: a copy
    new_state = state._replace(
        params=params,
        model_state=model_state,
        opt_state=opt_state,
        ema_params=ema,
        epoch=state.epoch + 1,
    )
    metrics = {"loss": loss, "lr": lr_schedule(cfg.optim)(state.epoch), "grad_norm": optax.tree.norm(grads)}
    return new_state, metrics


def through_estimator(lc: losses.LossConfig) -> bias.BiasEstimator:
    """The estimator a network with this loss was trained through (``through_filter``), as it follows that
    network: one filter (no bag), a zero prior unless ``lc.through_prior``."""
    estimator = dataclasses.replace(bias.load_estimator(lc.through_filter), attitude_bag=())
    return estimator if lc.through_prior else dataclasses.replace(estimator, prior=(0.0, 0.0, 0.0), prior_cov=())


def loss_filter(lc: losses.LossConfig) -> tuple[bias.OnlineConfig, str | None, tuple[np.ndarray, np.ndarray]]:
    """The causal filter the loss runs (``lc.through_form`` of ``through_estimator``): its config, its steering
    (None: the online form) and the prior mean and covariance it starts from."""
    estimator = through_estimator(lc)
    steer = estimator.steer if lc.through_form == "attitude" else None
    config = estimator.attitude if steer else estimator.online
    return config, steer, estimator.prior_for(config)


def through_filter(lc: losses.LossConfig, rates_BxTx3, imu_BxTx6, batch: data.Batch) -> jax.Array:
    """``[B, T, 3]`` float64: the network's rates after the causal filter of ``lc.through_filter`` (issue #29),
    each window filtered on its own from a zero prior (the network's output carries no known bias; with
    ``lc.through_prior`` the estimator's own) and its first ground-truth attitude, gradients through the filter;
    the rates as they are when it is unset."""
    if not lc.through_filter:
        return rates_BxTx3
    config, steer, (prior_3, prior_cov_3x3) = loss_filter(lc)
    f64 = jnp.float64
    rot0 = so3.quat_to_matrix_wxyz(batch.q_gt_wxyz[:, 0].astype(f64))

    def one(rates_Tx3, acc_Tx3, dt_T, rot0_3x3):
        return bias.filtered_rates(config, rates_Tx3, acc_Tx3, dt_T, jnp.asarray(prior_3, f64), prior_cov_3x3, rot0_3x3=rot0_3x3, steer=steer)

    return jax.vmap(one)(rates_BxTx3.astype(f64), imu_BxTx6[..., 3:].astype(f64), batch.dt.astype(f64), rot0)


def validation_metrics(cfg: ExperimentConfig, params: dict, model_state: dict, batch: data.Batch) -> dict:
    """On ``batch`` in eval mode (running statistics, no dropout, no augmentation): the training loss, and the
    AOE (deg, mean over windows) of the attitude integrated from each window's first ground truth, as is and
    after removing each window's best constant bias (``losses.window_offsets``): ``TrainConfig.select_on``."""
    rates, _ = model.apply(cfg.model, params, model_state, batch.imu, train=False)
    rates = through_filter(cfg.loss, rates, batch.imu, batch)
    offsets = losses.window_offsets(rates, batch.dt, batch.q_gt_wxyz, batch.valid)
    rots_gt = so3.quat_to_matrix_wxyz(batch.q_gt_wxyz)

    def aoe(rates_BxTx3):
        rots = integrate.integrate(rates_BxTx3, batch.dt, rots_gt[:, 0])
        return jax.vmap(metrics.aoe_deg)(rots, rots_gt, batch.valid).mean()

    return {
        "loss": losses.increment_loss(rates, batch.dt, batch.q_gt_wxyz, batch.valid, cfg.loss),
        "aoe": aoe(rates),
        "aoe_debiased": aoe(rates - offsets[:, None, :]),
    }


# Compiled once per process and config (the config is a static, hashable argument); the state is donated.
_train_step_jit = jax.jit(train_step, static_argnums=0, donate_argnums=1)
_validation_jit = jax.jit(validation_metrics, static_argnums=0)
_sample_jit = jax.jit(data.sample_train_batch, static_argnames=("window", "max_offset", "per_sequence"))


def _step_config(cfg: ExperimentConfig) -> ExperimentConfig:
    """``cfg`` without what the steps do not read (seed, epochs, which sequences), so that runs differing only
    in those share the compiled steps."""
    return dataclasses.replace(cfg, data=config_lib.DataConfig(), train=config_lib.TrainConfig())


# --- sharding --------------------------------------------------------------------------------------------------


class Placement(typing.NamedTuple):
    """A one-axis mesh over all devices (of every process): batches split along the window axis, everything
    else replicated."""

    mesh: jax.sharding.Mesh
    batch: NamedSharding
    replicated: NamedSharding

    @classmethod
    def over_devices(cls, n_windows: int) -> Placement:
        n = jax.device_count()
        if n_windows % n:
            layout = f"{jax.process_count()} processes x {jax.local_device_count()}" if jax.process_count() > 1 else f"--devices {n}"
            raise ValueError(
                f"{n_windows} windows a batch cannot be split evenly over {n} devices ({layout}); use a count that divides {n_windows}"
            )
        # Auto axes: XLA propagates the batch sharding through the step (BatchNorm's batch statistics become
        # an all-reduce); explicit axes would require every intermediate's sharding to be spelled out.
        mesh = jax.make_mesh((n,), ("windows",), axis_types=(jax.sharding.AxisType.Auto,))
        return cls(mesh, NamedSharding(mesh, P("windows")), NamedSharding(mesh, P()))

    def put_batch(self, tree):
        return distributed.put(tree, self.batch)

    def put_replicated(self, tree):
        return distributed.put(tree, self.replicated)


# --- the loop --------------------------------------------------------------------------------------------------


@dataclasses.dataclass
class RunResult:
    run_dir: Path
    epochs: int
    final_loss: float
    best_val_loss: float
    best_epoch: int
    wall_s: float  # this process only (a resumed run counts from the resume)
    median_step_s: float


def _git_commit() -> str:
    try:
        root = Path(__file__).resolve().parents[1]
        out = subprocess.run(["git", "-C", str(root), "rev-parse", "HEAD"], capture_output=True, text=True, timeout=5)
        dirty = subprocess.run(["git", "-C", str(root), "status", "--porcelain"], capture_output=True, text=True, timeout=5)
        return out.stdout.strip() + ("-dirty" if dirty.stdout.strip() else "") if out.returncode == 0 else "unknown"
    except (OSError, subprocess.SubprocessError):
        return "unknown"


def fit_to_data(dc: config_lib.DataConfig, train_seqs) -> config_lib.DataConfig:
    """``dc`` with its automatic sizes resolved (a dataset folder's recipe, ``experiments/configs/dataset.yaml``):
    ``window: 0`` is the shortest training sequence less ``max_offset + 1``, at most the paper's 16,000 samples;
    ``val_start: 0`` is ``window + max_offset`` (the paper's 16,032)."""
    window = dc.window or min(data.windows.TRAIN_WINDOW, min(s.n for s in train_seqs) - dc.max_offset - 1)
    if window < data.windows.MULTIPLE:
        raise ValueError(f"{dc.dataset}: its shortest training sequence ({min(s.n for s in train_seqs)} samples) is too short for a window")
    return dataclasses.replace(dc, window=window, val_start=dc.val_start or window + dc.max_offset)


def imu_identity(dataset: str, train_seqs) -> identity.ImuIdentity:
    """The identity of the IMU of ``train_seqs`` (``lgc_jax.identity``); the bias where fewer than two rest is
    their best constant bias fitted to the ground truth (mean and spread over the sequences)."""
    measured = [identity.measure(s.t, s.gyro, s.acc) for s in train_seqs]
    fallback = (None, None)
    if sum(m.bias_at_rest is not None for m in measured) < 2:
        fitted = np.array([np.asarray(evaluate.fitted_bias(s, evaluate.raw_gyro(s))) for s in train_seqs])
        fallback = (fitted.mean(axis=0), fitted.std(axis=0, ddof=1) if len(fitted) > 1 else np.zeros(3))
    names = ", ".join(s.name for s in train_seqs)
    return identity.of_logs(train_seqs[0].dataset, measured, *fallback, how=f"the training sequences of {dataset} ({names})")


def _write_run_files(cfg: ExperimentConfig, run_dir: Path, mean: np.ndarray, std: np.ndarray, imu: identity.ImuIdentity) -> None:
    config_lib.dump(cfg, run_dir / runs.CONFIG)
    runs.write_normalisation(run_dir, mean, std)
    config_lib.dump(imu, run_dir / runs.IDENTITY, "the IMU this run was trained on (lgc_jax.identity)")
    info = {
        "seed": cfg.train.seed,
        "devices": jax.device_count(),
        "processes": jax.process_count(),
        "git_commit": _git_commit(),
        "jax": jax.__version__,
        "python": sys.version.split()[0],
        "glibc_tunables": os.environ.get("GLIBC_TUNABLES", ""),  # huge pages or not: see lgc_jax/runtime.py
        "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
    }
    (run_dir / runs.RUN_INFO).write_text(json.dumps(info, indent=1))


def _check_resumable(cfg: ExperimentConfig, run_dir: Path) -> None:
    """A run resumes with the config it started with; only the number of epochs may change."""
    saved = runs.read_config(run_dir)
    same_but_epochs = dataclasses.replace(saved, train=dataclasses.replace(saved.train, epochs=cfg.train.epochs))
    if same_but_epochs != cfg:
        old, new = config_lib.to_dict(same_but_epochs), config_lib.to_dict(cfg)
        changed = [f"{k}.{f}" for k in new for f in new[k] if new[k][f] != old[k][f]]
        raise ValueError(f"{run_dir} was started with another config (differs in {', '.join(changed)}); resume it with its own")


def _truncate_metrics(path: Path, after_epoch: int) -> None:
    """Drops the lines of epochs a resumed run will redo (written after its last checkpoint)."""
    if path.exists():
        kept = [line for line in path.read_text().splitlines() if line and json.loads(line)["epoch"] <= after_epoch]
        path.write_text("".join(line + "\n" for line in kept))


class Progress:
    """A terminal line with the epoch, the loss and the time left; a newline at most every ``every`` epochs."""

    def __init__(self, total: int, every: int, quiet: bool = False, stream=sys.stderr):
        self.total, self.every, self.quiet, self.stream = total, every, quiet, stream
        self.tty = stream.isatty()

    def show(self, epoch: int, loss: float, lr: float, step_s: float, val: float | None = None) -> None:
        """A step line every ``every`` epochs (not at the final epoch: its validation line follows)."""
        if self.quiet or (val is None and (epoch % self.every or epoch == self.total)):
            return
        left = (self.total - epoch) * step_s
        loss_text = f"{loss:10.4f}" if epoch else f"{'-':>10}"  # no training step yet (a NaN later still shows)
        text = f"epoch {epoch:5d}/{self.total}  loss {loss_text}  lr {lr:.2e}  {step_s * 1e3:5.0f} ms/epoch"
        text += f"  left {int(left // 60):3d}m{int(left % 60):02d}s"
        if val is not None:
            text += f"  val {val:.4f}"
        end = "\r" if self.tty and val is None else "\n"
        print(text.ljust(100), end=end, file=self.stream, flush=True)


def train(
    cfg: ExperimentConfig,
    run_dir: str | Path,
    data_dir: str | Path | None = None,
    resume: bool = False,
    on_epoch_end: typing.Callable[[int], None] | None = None,
    quiet: bool = False,
) -> RunResult:
    """Trains ``cfg`` into ``run_dir`` (created); ``resume=True`` continues from its latest checkpoint.

    ``on_epoch_end(epoch)`` is called after each epoch's bookkeeping (tests use it to interrupt a run).
    """
    run_dir = Path(run_dir).absolute()
    if run_dir.exists() and any(run_dir.iterdir()) and not resume:
        raise FileExistsError(f"run directory {run_dir} is not empty: pass --resume to continue it, or another --out")
    distributed.barrier("run directory checked")  # by every process, before process 0 writes into it
    primary = distributed.is_primary()  # the one process that writes the run files and the progress line
    run_dir.mkdir(parents=True, exist_ok=True)

    train_seqs = data.load_sequences(cfg.data.dataset, list(cfg.data.train) or "train", data_dir)
    cfg = dataclasses.replace(cfg, data=fit_to_data(cfg.data, train_seqs))
    dc = cfg.data
    mean, std = data.normalisation(train_seqs)
    place = Placement.over_devices(len(train_seqs) * dc.windows_per_sequence)
    source = place.put_batch(data.train_source(train_seqs, dc.window, dc.max_offset))
    # Validation: a dataset's validation sequences whole, else the tail of each training sequence (the paper's).
    val_seqs = data.load_sequences(dc.dataset, "validation", data_dir) if not dc.train else []
    val_batch = place.put_batch(data.validation_batch(val_seqs, 0) if val_seqs else data.validation_batch(train_seqs, dc.val_start))

    checkpoints = Checkpoints(run_dir / runs.CHECKPOINTS, keep=2)
    best = Checkpoints(run_dir / runs.BEST, keep=1)
    state = place.put_replicated(init_state(cfg, mean, std))
    metrics_path = run_dir / runs.METRICS
    resumed = resume and checkpoints.latest_step() is not None
    if resumed:
        _check_resumable(cfg, run_dir)
        state = checkpoints.restore(state)
        distributed.barrier("config checked")  # by every process, before process 0 rewrites it
        if primary:
            config_lib.dump(cfg, run_dir / runs.CONFIG)  # the epoch count may have been extended
            _truncate_metrics(metrics_path, int(state.epoch))
    elif primary:
        metrics_path.write_text("")
        _write_run_files(cfg, run_dir, mean, std, imu_identity(dc.dataset, train_seqs))

    progress = Progress(cfg.train.epochs, cfg.train.log_every, quiet or not primary)
    log = metrics_path.open("a") if primary else open(os.devnull, "w")
    start_epoch = int(state.epoch)
    step_times: list[float] = []
    wall_start = time.perf_counter()
    loss = float("nan")  # no training loss yet: the untrained model's validation line shows "-"

    step_cfg = _step_config(cfg)

    def validate(state: TrainState) -> TrainState:
        weights = Weights(state.ema_params, state.model_state)  # ema_params is params when EMA is off
        val = {k: float(v) for k, v in _validation_jit(step_cfg, *weights, val_batch).items()}
        chosen = val[cfg.train.select_on]
        epoch = int(state.epoch)
        if chosen < float(state.best_val_loss):  # strictly lower (SPEC.md section 4)
            # Placed like the rest of the state: a differently placed scalar would recompile the step.
            state = place.put_replicated(state._replace(best_val_loss=jnp.float32(chosen), best_epoch=jnp.int32(epoch)))
            best.save(epoch, weights)
        record = {"epoch": epoch, "val_loss": val["loss"], "val_aoe": val["aoe"], "val_aoe_debiased": val["aoe_debiased"]}
        log.write(json.dumps(record | {"best_val": float(state.best_val_loss), "select_on": cfg.train.select_on}) + "\n")
        progress.show(epoch, loss, float(lr_schedule(cfg.optim)(epoch)), np.median(step_times or [0.0]), chosen)
        return state

    if not resumed:  # a run killed before its first epoch's end resumes from this checkpoint 0
        state = validate(state)  # the untrained model's validation loss, for reference
        checkpoints.save(0, state)
    for epoch in range(start_epoch + 1, cfg.train.epochs + 1):
        k_window, k_step = epoch_keys(state.rng, epoch)
        t0 = time.perf_counter()
        batch = _sample_jit(source, k_window, window=dc.window, max_offset=dc.max_offset, per_sequence=dc.windows_per_sequence)
        state, m = _train_step_jit(step_cfg, state, batch, k_step)
        loss, lr = float(m["loss"]), float(m["lr"])  # waits for the step
        step_times.append(time.perf_counter() - t0)
        log.write(json.dumps({"epoch": epoch, "loss": loss, "lr": lr, "step_s": step_times[-1]}) + "\n")
        progress.show(epoch, loss, lr, float(np.median(step_times[-50:])))
        if epoch % cfg.train.val_every == 0 or epoch == cfg.train.epochs:
            state = validate(state)
        if epoch % cfg.train.checkpoint_every == 0 or epoch % cfg.train.val_every == 0 or epoch == cfg.train.epochs:
            log.flush()
            checkpoints.save(epoch, state)
        if on_epoch_end is not None:
            on_epoch_end(epoch)
    log.close()
    checkpoints.close()
    best.close()
    return RunResult(
        run_dir=run_dir,
        epochs=int(state.epoch),
        final_loss=loss,
        best_val_loss=float(state.best_val_loss),
        best_epoch=int(state.best_epoch),
        wall_s=time.perf_counter() - wall_start,
        median_step_s=float(np.median(step_times[1:] or step_times or [float("nan")])),
    )

