"""Cross-fitted networks: a network's bias estimator tuned on outputs it was never trained on (issue #12).

A network followed by the bias estimator needs the estimator's prior (the mean and spread of the bias left in its
output) and settings measured on *its* output. Measured on the training sequences, that output is in-sample: the
network fitted those very sequences, and what is left of their bias need not be what a new sequence leaves
(v7's catch, README). Cross-fitting splits the training sequences into ``k`` folds and trains one network per
fold on the others; each training sequence then has an *out-of-fold* output, from the network that never saw it,
which is what a test sequence gets. The model is the ensemble of the ``k`` fold networks (``k <= 5``), or the
network(s) trained on every training sequence, and its estimator is measured on the out-of-fold outputs.

    folds = fold_split(names, k)                       # held-out names of each fold
    dirs = train_folds(cfg, k, seeds, "runs", jobs=2)  # {(fold, seed): run dir}
    rates_of = out_of_fold([dirs[f, 0] for f in range(k)])
    score(fold_ensembles(dirs), "euroc", "reports/x")  # or full_data_models(full_data_dirs(...), dirs, group)
"""

from __future__ import annotations

import dataclasses
import json
import typing
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, evaluate, runs
from lgc_jax import config as config_lib
from lgc_jax.config import ExperimentConfig
from lgc_jax.data import Sequence
from lgc_jax.research import reproduce, tuning


def fold_split(names: typing.Sequence[str], k: int) -> list[tuple[str, ...]]:
    """The held-out names of each of ``k`` folds, ``names[i::k]``: with the registry's order (EuRoC: three MH,
    then three V) each fold holds one machine-hall and one Vicon-room sequence."""
    if not 2 <= k <= len(names):
        raise ValueError(f"cross-fitting needs 2 <= k <= {len(names)} training sequences, got k={k}")
    return [tuple(names[i::k]) for i in range(k)]


def training_names(cfg: ExperimentConfig) -> tuple[str, ...]:
    """The training sequences of ``cfg``: its ``data.train``, or its dataset's training split when empty."""
    return tuple(data.split_names(cfg.data.dataset, list(cfg.data.train) or "train"))


def fold_config(cfg: ExperimentConfig, held_out: typing.Sequence[str]) -> ExperimentConfig:
    """``cfg`` trained on its training split less ``held_out`` (their validation tails go with them)."""
    names = training_names(cfg)
    return dataclasses.replace(cfg, data=dataclasses.replace(cfg.data, train=tuple(n for n in names if n not in held_out)))


def run_dir(runs_root: str | Path, dataset: str, recipe: str, fold: int, k: int, seed: int) -> Path:
    """``<runs_root>/<dataset>-<recipe>-fold<i>of<k>-seed<s>``."""
    return Path(runs_root) / f"{dataset}-{recipe}-fold{fold}of{k}-seed{seed}"


def train_folds(cfg: ExperimentConfig, k: int, seeds: typing.Sequence[int], runs_root, data_dir=None, jobs: int = 1,
                recipe: str = "beyond", quiet: bool = False, full_data: bool = False) -> dict[tuple[int, int], Path]:
    """Trains (or reuses, or resumes) one run per fold and seed, ``jobs`` at a time, each in its own process
    (output in ``<run dir>.log``); returns ``{(fold, seed): run dir}``. With ``full_data``, each seed's network
    trained on every training sequence joins the queue too (``full_data_dirs``)."""
    names = training_names(cfg)
    dirs = {(f, s): run_dir(runs_root, cfg.data.dataset, recipe, f, k, s) for s in seeds for f in range(k)}
    full = full_data_dirs(runs_root, cfg.data.dataset, recipe, seeds) if full_data else {}
    configs = [fold_config(cfg, held) for held in fold_split(names, k)]
    queue = []  # seed by seed: its folds, then its full-data network
    for s in seeds:
        queue += [(configs[f], s, dirs[f, s]) for f in range(k)] + ([(cfg, s, full[s])] if full_data else [])
    reproduce.train_queue(queue, jobs, data_dir, quiet)
    return dirs


def full_data_dirs(runs_root, dataset: str, recipe: str, seeds: typing.Iterable[int]) -> dict[int, Path]:
    """``{seed: run dir}`` of the networks trained on every training sequence (``experiments.reproduce``'s runs)."""
    return {s: reproduce.run_dir_of(runs_root, dataset, s, recipe) for s in seeds}


def trained_on(run: str | Path) -> tuple[str, ...]:
    """The training sequences of a run (``training_names`` of its config)."""
    return training_names(runs.read_config(run))


def networks(run_dirs: typing.Iterable[str | Path]) -> dict[Path, evaluate.Method]:
    """``{run dir: method}``: each run's network (its best weights), whose output on a window is computed once
    and kept (windows told apart by name, length and first time stamp, since a slice keeps its sequence's name)."""
    out = {}
    for d in map(Path, run_dirs):
        if d not in out:
            cfg, weights = runs.load_best_weights(d)
            out[d] = _computed_once(evaluate.network(cfg.model, weights))
    return out


def _computed_once(method: evaluate.Method) -> evaluate.Method:
    outputs: dict[tuple, np.ndarray] = {}

    def rates(seq: Sequence) -> np.ndarray:
        key = tuning.window_key(seq)
        if key not in outputs:
            outputs[key] = method(seq)
        return outputs[key]

    return rates


def out_of_fold(run_dirs: typing.Sequence[str | Path], nets: typing.Mapping[Path, evaluate.Method] | None = None) -> tuning.RatesOf:
    """``rates_of(window)``: the mean output of the runs among ``run_dirs`` that were not trained on the window's
    sequence (one network per fold: the one that held it out). ValueError for a sequence every run saw. ``nets``
    (``networks``) shares the networks' outputs with other callers."""
    nets = nets or networks(run_dirs)
    seen_by = [(set(trained_on(d)), nets[Path(d)]) for d in run_dirs]

    def rates_of(window: Sequence) -> np.ndarray:
        unseen = [net for seen, net in seen_by if window.name not in seen]
        if not unseen:
            raise ValueError(f"{window.name}: every run of {[str(d) for d in run_dirs]} was trained on it; no out-of-fold output")
        return np.mean([net(window) for net in unseen], axis=0)

    return rates_of


def mean_output(run_dirs: typing.Sequence[str | Path], nets: typing.Mapping[Path, evaluate.Method] | None = None) -> evaluate.Method:
    """The mean output of all ``run_dirs`` (a model of ``CrossFitted``: its fold networks, or full-data ones);
    ``nets`` as for ``out_of_fold``."""
    nets = nets or networks(run_dirs)
    return evaluate.ensemble([nets[Path(d)] for d in run_dirs])


@dataclasses.dataclass(frozen=True)
class CrossFitted:
    """A model, the mean output of ``runs`` (at most 5), and the fold networks whose out-of-fold outputs measure
    its estimator (``out_of_fold(folds)``)."""

    runs: tuple[Path, ...]
    folds: tuple[Path, ...]


def fold_ensembles(dirs: typing.Mapping[tuple[int, int], Path]) -> dict[str, CrossFitted]:
    """``{"seed<s>": model}`` of ``train_folds``' runs: each seed's model is the ensemble of its fold networks."""
    models = {}
    for seed in sorted({s for _, s in dirs}):
        members = tuple(d for (_, s), d in sorted(dirs.items()) if s == seed)
        models[f"seed{seed}"] = CrossFitted(members, members)
    return models


def full_data_models(full: typing.Mapping[int, Path], dirs: typing.Mapping[tuple[int, int], Path],
                     group: int = 1) -> dict[str, CrossFitted]:
    """The networks trained on every training sequence (``full``: seed -> run), seeds taken ``group`` at a time in
    order: each group's model is the ensemble of its networks (``group`` 1: the network), and its estimator is
    measured on the out-of-fold outputs of the same seeds' fold networks (``dirs``; each training sequence gets the
    mean of the group's fold networks that held it out). Labels ``seed<s>``, or ``seeds<first>-<last>``."""
    seeds = sorted(full)
    if not 1 <= group <= 5 or len(seeds) % group:
        raise ValueError(f"seeds {seeds} do not split into ensembles of 1 <= group <= 5 networks (group={group})")
    models = {}
    for at in range(0, len(seeds), group):
        chosen = seeds[at:at + group]
        folds = tuple(d for (_, s), d in sorted(dirs.items()) if s in chosen)
        if {s for _, s in dirs if s in chosen} != set(chosen):
            raise ValueError(f"seeds {sorted(set(chosen) - {s for _, s in dirs})} have no fold networks to cross-fit")
        label = f"seed{chosen[0]}" if group == 1 else f"seeds{chosen[0]}-{chosen[-1]}"
        models[label] = CrossFitted(tuple(full[s] for s in chosen), folds)
    return models


def score(models: typing.Mapping[str, CrossFitted], dataset: str, out_dir, data_dir=None,
          estimators: typing.Mapping[str, bias.BiasEstimator] | None = None, description: str = "fold ensemble") -> dict:
    """Each model (label -> ``CrossFitted``; ``fold_ensembles``, ``full_data_models``) on the test split, followed
    by (a) the estimator measured on the training sequences as for any model (``tuning.refit_prior`` of the
    dataset's estimator on the model's output, in-sample) and (b) the same refit on its *out-of-fold* outputs
    (``out_of_fold``), and (c) with ``estimators`` (label -> estimator, e.g. searched on the out-of-fold outputs by
    ``tune_bias --cross-fitted``) that one; each in every form. Beside each, its validation figure: the mean AOE
    over the training sequences of the out-of-fold outputs followed by it, prior and rest offset held out
    (``held_out_score``). Rows are mean +- std over the models that have them. Writes ``out_dir/crossfit.json``,
    ``crossfit.md`` and each estimator as ``<label>-<how>-estimator.yaml`` (for ``experiments.evaluate
    --estimator``); returns the JSON."""
    base = bias.load_estimator(dataset)
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
    inputs: dict[str, tuple] = {"raw": (evaluate.raw_gyro, base)}
    estimator_of: dict[str, bias.BiasEstimator] = {}
    validation: dict[str, dict[str, float]] = {}
    nets = networks(d for model in models.values() for d in model.runs + model.folds)  # each output computed once
    for label, model in models.items():
        ens, unseen = mean_output(model.runs, nets), out_of_fold(model.folds, nets)
        held_out_inputs = [unseen(w) for w in windows]
        held_out = tuning.lookup(windows, held_out_inputs)
        fits = tuning.training_fits(held_out, windows)  # once per model, for every estimator
        chosen = {"in_sample": tuning.refit_prior(base, ens, windows),
                  "out_of_fold": tuning.refit_prior(base, held_out, windows, fits)}
        if estimators and label in estimators:
            chosen["searched"] = estimators[label]
        for how, estimator in chosen.items():
            inputs[f"{label}-{how}"] = (ens, estimator)
            estimator_of[f"{label}-{how}"] = estimator
            validation[f"{label}-{how}"] = held_out_score(estimator, windows, held_out_inputs, fits)
    methods, _ = evaluate.bias_rows(inputs)
    methods |= {"raw": evaluate.raw_gyro}
    seqs = data.load_sequences(dataset, "test", data_dir)
    table = evaluate.summary(evaluate.evaluate(methods, seqs), dataset)
    aoe = {m: {s: v["aoe_deg"] for s, v in table[m].items()} for m in methods}
    rows, per_model, validation_of = {}, {}, {}
    for how in HOW:
        for form in reproduce.FORMS:
            labels = [label for label in models if f"{label}-{how}+{form}" in aoe]
            if labels:
                row = f"{how}+{form}"
                rows[row] = reproduce.seed_statistics([aoe[f"{label}-{row}"] for label in labels])
                per_model[row], validation_of[row] = labels, [validation[f"{label}-{how}"][form] for label in labels]
    fold_runs = sorted({d for model in models.values() for d in model.folds})
    result = {"dataset": dataset, "description": description, "validation": validation_of, "models_of_row": per_model,
              "models": {label: {"runs": [str(d) for d in m.runs], "folds": [str(d) for d in m.folds]}
                         for label, m in models.items()},
              "folds": {str(d): list(trained_on(d)) for d in fold_runs}, "rows": rows,
              "single": {m: aoe[m] for m in ("raw", "raw+online", "raw+offline", "raw+smoother", "oracle_bias")},
              "estimators": {name: config_lib.to_dict(e) for name, e in estimator_of.items()}}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name, estimator in estimator_of.items():
        label, how = name.rsplit("-", 1)
        if how != "searched":  # that one is already a file
            bias.write_estimator(estimator, out / f"{name}-estimator.yaml", f"{label} ({description}): {HOW[how]} (crossfit.score)")
    (out / "crossfit.json").write_text(json.dumps(evaluate._json_safe(result), indent=1))
    (out / "crossfit.md").write_text(markdown(result))
    return result


def held_out_score(estimator: bias.BiasEstimator, windows: typing.Sequence[Sequence],
                   inputs: typing.Sequence[np.ndarray], fits_Wx3: np.ndarray) -> dict[str, float]:
    """``{form: mean AOE}`` over ``windows`` of ``inputs`` (out-of-fold outputs; ``fits_Wx3`` their
    ``tuning.training_fits``) followed by ``estimator``'s settings, each window with the prior and the rest offset
    measured on the others (``tuning.held_out_objectives``)."""
    offsets_of = tuning.held_out_rest_offsets(inputs, windows, fits_Wx3, where_set=True)
    objectives = tuning.held_out_objectives(windows, inputs, tuning.held_out_priors(fits_Wx3, bool(estimator.prior_cov)),
                                            estimator, offsets_of)
    return {form: objectives[form](getattr(estimator, form)) for form in reproduce.FORMS}


HOW = {"in_sample": "estimator refit on the training sequences (the model's in-sample output)",
       "out_of_fold": "estimator refit on the out-of-fold outputs",
       "searched": "estimator searched on the out-of-fold outputs (tune_bias --cross-fitted)"}


def markdown(result: dict) -> str:
    seqs = [s for s in next(iter(result["rows"].values())) if s != "average"] + ["average"]
    lines = [f"# Cross-fitted models on {result['dataset']}: {result['description']}, models {list(result['models'])}", "",
             "AOE (deg) on the test sequences, mean +- sample std over the models (n: how many).", "",
             ("Validation: the mean AOE over the training sequences of the model's out-of-fold outputs (each from the "
              "fold networks that never saw it) followed by the row's estimator settings, prior and rest offset held out."), "",
             "| model | mode | n | validation | " + " | ".join(seqs) + " |",
             "| --- | --- | --- | --- | " + " | ".join("---" for _ in seqs) + " |"]
    for row, stats in result["rows"].items():
        how, form = row.split("+")
        val = np.asarray(result["validation"][row])
        lines.append(f"| {result['description']}, {HOW[how]} + {form} | {evaluate.mode('x+' + form)} | {len(val)} | "
                     f"{val.mean():.2f} +- {val.std(ddof=1) if len(val) > 1 else 0.0:.2f} | "
                     + " | ".join(f"{stats[s]['mean']:.2f} +- {stats[s]['std']:.2f}" for s in seqs) + " |")
    for m, aoe in result["single"].items():
        lines.append(f"| {m} | {evaluate.mode(m)} | | | " + " | ".join(f"{aoe[s]:.2f}" for s in seqs) + " |")
    lines += ["", "Per model, test average (validation):", ""]
    lines += [f"- {row}: " + "; ".join(f"{label} {v:.2f} ({u:.2f})" for label, v, u in zip(
        result["models_of_row"][row], stats["average"]["per_seed"], result["validation"][row]))
        for row, stats in result["rows"].items()]
    lines += ["", "Models (the runs averaged; the fold networks of their estimator):", ""]
    lines += [f"- {label}: {', '.join(f'`{d}`' for d in m['runs'])}; folds {', '.join(f'`{d}`' for d in m['folds'])}"
              for label, m in result["models"].items()]
    lines += ["", "Fold networks (training sequences of each run):", ""]
    lines += [f"- `{d}`: {', '.join(names)}" for d, names in result["folds"].items()]
    return "\n".join(lines) + "\n"
