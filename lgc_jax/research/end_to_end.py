"""The network trained through the estimator (issue #29): the loss taken after the shipped steered filter
(``LossConfig.through_filter``), and its test table beside the same filter on the raw gyro.

    cfg = recipe("euroc")                            # experiments/configs/<dataset>_beyond.yaml, through the filter
    train_seeds(cfg, Path("runs/e2e-euroc"), [0, 1, 2])
    result = scores("euroc", Path("runs/e2e-euroc"), [0, 1, 2])
    text = markdown(result, validation_scores("euroc", Path("runs/e2e-euroc"), [0, 1, 2]), how)

Every choice (the recipe, the kept weights: ``select_on: aoe``, the validation tails' AOE after the filter) is
made on the training sequences; the test split is scored once per seed.
"""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path

import numpy as np

from lgc_jax import bias, config, data, evaluate, runs, train
from lgc_jax.research import reproduce

RECIPES = Path(__file__).resolve().parents[2] / "experiments" / "configs"
# A residual's validation AOE is best within 50-70 epochs (TUM-VI) or untrained (EuRoC), session 27's screens
# (docs/accuracy.md#trained-through-the-filter): a short schedule, validated often.
RESIDUAL_EPOCHS, RESIDUAL_VAL_EVERY = 100, 10


def recipe(dataset: str, form: str = "attitude", epochs: int | None = None, variant: str = "faithful",
           residual: bool = False, filter_in_loss: bool = True, start_at_prior: bool = False,
           debias: bool = False) -> config.ExperimentConfig:
    """The ``beyond`` recipe of ``dataset`` (a folder's: ``experiments/configs/dataset.yaml``, through its
    ``bias.yaml``, else the generic estimator) with the loss after its estimator's ``form`` filter: no ``debias``
    (the filter removes the bias; a loss blind to it would not see the filter's errors), weights kept on the
    validation AOE after the filter; ``variant`` the model's (``calibration``: ``A w + b`` alone, 12 parameters,
    what the filter cannot see of a constant calibration); ``residual``: the network a residual on the estimator
    as shipped, so that the untrained pipeline is that filter: it starts as the identity (``ModelConfig.zero_output``,
    ``C`` zero) and the filter from its own prior (``LossConfig.through_prior``); ``filter_in_loss`` off, the
    control: all the same but the loss, on the network's own output (``scores`` puts the dataset's single filter
    after it, its prior the shipped one); ``start_at_prior``, the residual starts as the gyro less the dataset
    estimator's prior (``ModelConfig.start_bias_rad_s``); ``debias``, with no filter in the loss: a loss blind to
    each window's constant (``LossConfig.debias``) and the weights kept on the validation AOE with that constant
    taken out (``aoe_debiased``), so that the network cannot learn the training sequences' bias and leaves it to
    the estimator after it."""
    if debias and filter_in_loss:
        raise ValueError("debias goes with no filter in the loss (filter_in_loss=False): the filter's errors are a bias's")
    if data.is_folder(dataset):  # a dataset folder: its recipe (the EuRoC one, windows fitted to its sequences)
        cfg = config.load(config.ExperimentConfig, RECIPES / "dataset.yaml", {"data": {"dataset": dataset}})
    else:
        cfg = config.load(config.ExperimentConfig, RECIPES / f"{dataset}_beyond.yaml")
    cfg = dataclasses.replace(cfg, model=dataclasses.replace(cfg.model, variant=variant))
    if residual:
        start = bias.dataset_estimator(dataset).prior if start_at_prior else (0.0, 0.0, 0.0)
        cfg = dataclasses.replace(cfg, model=dataclasses.replace(cfg.model, zero_output=True, c_init_std=0.0, start_bias_rad_s=start))
    loss = dataclasses.replace(cfg.loss, debias=debias, through_filter=dataset if filter_in_loss else "", through_form=form,
                               through_prior=residual and filter_in_loss)
    train_cfg = dataclasses.replace(cfg.train, select_on="aoe_debiased" if debias else "aoe", epochs=epochs or (RESIDUAL_EPOCHS if residual else cfg.train.epochs),
                                    val_every=RESIDUAL_VAL_EVERY if residual else cfg.train.val_every)  # fmt: skip
    optim = dataclasses.replace(cfg.optim, restart_period=train_cfg.epochs)  # one cosine over the run, as the recipe
    return dataclasses.replace(cfg, loss=loss, train=train_cfg, optim=optim)


def run_dir(root: Path, seed: int) -> Path:
    return Path(root) / f"seed{seed}"


def train_seeds(cfg: config.ExperimentConfig, root: Path, seeds: typing.Sequence[int], data_dir=None) -> None:
    """One run per seed under ``root``, resumed where one was interrupted, a finished one kept."""
    for seed in seeds:
        folder = run_dir(root, seed)
        if not reproduce.is_finished(folder, cfg.train.epochs):
            train.train(dataclasses.replace(cfg, train=dataclasses.replace(cfg.train, seed=seed)), folder, data_dir=data_dir,
                        resume=folder.exists())  # fmt: skip


def _trained(dataset: str, root: Path, seeds: typing.Sequence[int]):
    """``(seed, network, the estimator it was trained through, as it follows it)`` of each finished seed; a
    network trained with no filter in its loss (the control), the dataset's single filter, its prior shipped."""
    for seed in seeds:
        folder = run_dir(root, seed)
        if (folder / runs.BEST).is_dir():
            cfg, weights = runs.load_best_weights(folder)
            through = (train.through_estimator(cfg.loss) if cfg.loss.through_filter
                       else dataclasses.replace(bias.dataset_estimator(dataset), attitude_bag=()))
            yield seed, evaluate.network(cfg.model, weights), through


def _add(aoe: dict, scored: dict[str, float], name: str) -> None:
    """Appends each row's AOE on the sequence ``name`` to ``aoe`` (``row -> sequence -> [deg per seed]``)."""
    for row, value in scored.items():
        aoe.setdefault(row, {}).setdefault(name, []).append(value)


def scores(dataset: str, root: Path, seeds: typing.Sequence[int], data_dir=None, log=print) -> dict:
    """Test AOE per sequence: each seed's network alone, through the filter it was trained with (online and
    steered, zero prior) and through the same estimator's offline fit, beside the raw gyro through the same single filter with the shipped prior, the shipped
    estimator (its bag) and the raw gyro."""
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "test", data_dir)]
    shipped = bias.dataset_estimator(dataset)
    fixed = {"raw": evaluate.raw_gyro,
             "raw+attitude (shipped estimator)": evaluate.with_bias(evaluate.raw_gyro, shipped, "attitude"),
             "raw+attitude (its single filter)": evaluate.with_bias(evaluate.raw_gyro, dataclasses.replace(shipped, attitude_bag=()), "attitude"),
             "raw+online (its single filter)": evaluate.with_bias(evaluate.raw_gyro, shipped, "online"),
             "raw+offline (shipped estimator)": evaluate.with_bias(evaluate.raw_gyro, shipped, "offline")}  # fmt: skip
    aoe: dict[str, dict[str, list[float]]] = {}
    for w in windows:
        _add(aoe, evaluate.aoe_of(fixed, w), w.name)
    for seed, net, through in _trained(dataset, root, seeds):
        methods = {"e2e": net, **{f"e2e+{form}": evaluate.with_bias(net, through, form) for form in ("attitude", "online", "offline")}}
        for w in windows:
            _add(aoe, evaluate.aoe_of(methods, w), w.name)
        log(f"{dataset} seed {seed}: " + ", ".join(f"{r} {np.mean([v[-1] for v in aoe[r].values()]):.2f}" for r in methods))
    return {"dataset": dataset, "aoe": aoe}


def validation_scores(dataset: str, root: Path, seeds: typing.Sequence[int], data_dir=None) -> dict:
    """AOE on the validation tails of the training sequences (from ``val_start``; what ``select_on: aoe`` kept
    the weights by), the rule that chooses what ships: each seed's network through its filter against the raw
    gyro through the shipped estimator (``sequence -> [deg per seed]`` per row)."""
    start = recipe(dataset).data.val_start
    tails = [evaluate.evaluation_window(s.slice(start, s.n)) for s in data.load_sequences(dataset, "train", data_dir)]
    raw = {"raw+attitude (shipped estimator)": evaluate.with_bias(evaluate.raw_gyro, bias.dataset_estimator(dataset), "attitude")}
    aoe: dict[str, dict[str, list[float]]] = {}
    for w in tails:
        _add(aoe, evaluate.aoe_of(raw, w), w.name)
    for _, net, through in _trained(dataset, root, seeds):
        for w in tails:
            _add(aoe, evaluate.aoe_of({"e2e+attitude": evaluate.with_bias(net, through, "attitude")}, w), w.name)
    return {"dataset": dataset, "aoe": aoe}


def table(result: dict) -> str:
    """Per sequence AOE (mean over seeds) and the mean over the sequences, with the spread of that mean over seeds."""
    aoe = result["aoe"]
    names = list(next(iter(aoe.values())))
    lines = ["| row | " + " | ".join(names) + " | mean | seeds |", "|" + " --- |" * (len(names) + 3)]
    for row, by in aoe.items():
        k = min(len(v) for v in by.values())
        per_seed = np.array([[by[n][s] for n in names] for s in range(k)]).mean(axis=1)
        spread = f"{per_seed.mean():.2f} +- {per_seed.std(ddof=1):.2f}" if k > 1 else f"{per_seed.mean():.2f}"
        lines.append(f"| {row} | " + " | ".join(f"{np.mean(by[n]):.2f}" for n in names) + f" | {spread} | {k} |")
    return "\n".join(lines) + "\n"


def markdown(test: dict, validation: dict, how: str, filter_in_loss: bool = True) -> str:
    """The report: the test table, then the validation tails' (what chooses)."""
    title = "Trained through the filter" if filter_in_loss else "The control: no filter in the loss (rows e2e: the network)"
    return "\n".join([f"# {title}: {test['dataset']}", "", f"Test AOE (deg). Made by `{how}`.", "", table(test),
                      "## Validation (the training sequences' tails: what chooses)", "", table(validation)])


# --- headroom: what a gravity trust per block could give at most ------------------------------------------------

ORACLE_ACC_NOISE = 0.02  # m/s^2: a still accelerometer's white noise, so that its spread looks like a real one's


def _up_in_body(rots_Nx3x3) -> np.ndarray:
    """``[N, 3]`` the world's vertical in the body frame of each attitude, ``R^T e_z``."""
    return np.einsum("nji,j->ni", rots_Nx3x3, np.array([0.0, 0.0, 1.0]))


def gravity_only(seq: data.Sequence, noise: float = ORACLE_ACC_NOISE, seed: int = 0) -> data.Sequence:
    """``seq`` with its accelerometer replaced by the true gravity in the body frame (the ground-truth attitude)
    plus white noise: no linear acceleration at all, the best a filter's gravity trust could make of it."""
    gravity = bias.GRAVITY * _up_in_body(evaluate.reference(seq).rots)
    return dataclasses.replace(seq, acc=gravity + np.random.default_rng(seed).normal(0.0, noise, gravity.shape))


def _tilt_error_deg(ref: evaluate.Reference, rots_Np1x3x3) -> float:
    """Mean angle between the true and the estimated vertical in the body frame (the heading left out)."""
    cos = (_up_in_body(ref.rots) * _up_in_body(rots_Np1x3x3)).sum(axis=1)
    return float(np.degrees(np.arccos(np.clip(cos, -1.0, 1.0)))[ref.valid].mean())


def gravity_headroom(dataset: str, split, data_dir=None, forms=("attitude", "online")) -> dict:
    """Per sequence of ``split``: the raw gyro through each of the dataset's estimator ``forms`` with its real
    accelerometer and with ``gravity_only``'s (AOE, heading RMS, tilt error, deg). If a perfect gravity does not
    lower the AOE, no gravity trust per block (a network's noise-level output) can."""
    estimator = bias.dataset_estimator(dataset)
    out: dict[str, dict[str, dict[str, float]]] = {}
    for seq in data.load_sequences(dataset, split, data_dir):
        window = evaluate.evaluation_window(seq)
        ref = evaluate.reference(window)
        for form in forms:
            method = evaluate.with_bias(evaluate.raw_gyro, estimator, form)
            for accelerometer, w in (("real", window), ("gravity only", gravity_only(window))):
                rots = evaluate.attitude(w, method(w))
                scored = evaluate.score(ref, rots)
                out.setdefault(f"{form}, {accelerometer}", {})[window.name] = {
                    "aoe_deg": scored["aoe_deg"], "yaw_rms_deg": scored["yaw_rms_deg"], "tilt_deg": _tilt_error_deg(ref, rots)}  # fmt: skip
    return {"dataset": dataset, "split": split if isinstance(split, str) else list(split), "rows": out}


def headroom_markdown(results: typing.Sequence[dict], how: str) -> str:
    lines = ["# Gravity headroom: the shipped filters with a perfect gravity", "",
             "The raw gyro through the dataset's estimator with its real accelerometer, and with the true gravity in the "
             f"body frame plus {ORACLE_ACC_NOISE} m/s^2 of white noise in its place (no linear acceleration). AOE / heading "
             f"RMS / tilt error, deg. Made by `{how}`.", ""]  # fmt: skip
    for result in results:
        rows = result["rows"]
        names = list(next(iter(rows.values())))
        lines += [f"## {result['dataset']}, {result['split']}", "", "| row | " + " | ".join(names) + " | mean AOE |",
                  "|" + " --- |" * (len(names) + 2)]  # fmt: skip
        for row, by in rows.items():
            cells = [f"{by[n]['aoe_deg']:.2f} / {by[n]['yaw_rms_deg']:.2f} / {by[n]['tilt_deg']:.2f}" for n in names]
            lines.append(f"| {row} | " + " | ".join(cells) + f" | {np.mean([by[n]['aoe_deg'] for n in names]):.2f} |")
        lines.append("")
    return "\n".join(lines)
