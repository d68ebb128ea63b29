"""Cross-fitted networks: a network's bias estimator tuned on outputs it was never trained on (issue #12).

A network followed by the bias estimator needs the estimator's prior (the mean and spread of the bias left in its
output) and settings measured on *its* output. Measured on the training sequences, that output is in-sample: the
network fitted those very sequences, and what is left of their bias need not be what a new sequence leaves
(v7's catch, README). Cross-fitting splits the training sequences into ``k`` folds and trains one network per
fold on the others; each training sequence then has an *out-of-fold* output, from the network that never saw it,
which is what a test sequence gets. The model is the ensemble of the ``k`` fold networks (``k <= 5``), and its
estimator is measured on the out-of-fold outputs.

    folds = fold_split(names, k)                       # held-out names of each fold
    dirs = train_folds(cfg, k, seeds, "runs", jobs=2)  # {(fold, seed): run dir}
    rates_of = out_of_fold([dirs[f, 0] for f in range(k)])
"""

from __future__ import annotations

import dataclasses
import json
import tempfile
import typing
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, distributed, ensemble, evaluate, reproduce, runs, tuning
from lgc_jax import config as config_lib
from lgc_jax.config import ExperimentConfig
from lgc_jax.data import Sequence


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
                recipe: str = "beyond", quiet: bool = False) -> dict[tuple[int, int], Path]:
    """Trains (or reuses, or resumes) one run per fold and seed, ``jobs`` at a time, each in its own process
    (output in ``<run dir>.log``); returns ``{(fold, seed): run dir}``."""
    names = training_names(cfg)
    dirs = {(f, s): run_dir(runs_root, cfg.data.dataset, recipe, f, k, s) for s in seeds for f in range(k)}  # seed by seed
    todo = [key for key, d in dirs.items() if not reproduce.is_finished(d, cfg.train.epochs)]
    data_args = ["--data-dir", str(data_dir)] if data_dir else []
    with tempfile.TemporaryDirectory(prefix="lgc_jax_folds") as tmp:
        configs = [Path(tmp) / f"fold{fold}.yaml" for fold in range(k)]
        for config, held in zip(configs, fold_split(names, k)):
            config_lib.dump(fold_config(cfg, held), config)
        commands = {dirs[f, s].with_name(dirs[f, s].name + ".log"): distributed.train_command(
            cfg.data.dataset, "--config", str(configs[f]), "--seed", str(s), "--out", str(dirs[f, s]), "--resume", *data_args)
            for f, s in todo}
        distributed.run_side_by_side(commands, jobs, quiet)
    return dirs


def trained_on(run: str | Path) -> tuple[str, ...]:
    """The training sequences of a run (``training_names`` of its config)."""
    return training_names(runs.read_config(run))


def out_of_fold(run_dirs: typing.Sequence[str | Path]) -> tuning.RatesOf:
    """``rates_of(window)``: the mean output of the runs among ``run_dirs`` that were not trained on the window's
    sequence (one network per fold: the one that held it out). ValueError for a sequence every run saw."""
    nets = []
    for d in run_dirs:
        cfg, weights = runs.load_best_weights(d)
        nets.append((set(trained_on(d)), evaluate.network(cfg.model, weights)))

    def rates_of(window: Sequence) -> np.ndarray:
        unseen = [net for seen, net in nets if window.name not in seen]
        if not unseen:
            raise ValueError(f"{window.name}: every run of {[str(d) for d in run_dirs]} was trained on it; no out-of-fold output")
        return np.mean([net(window) for net in unseen], axis=0)

    return rates_of


def fold_ensemble(run_dirs: typing.Sequence[str | Path]) -> evaluate.Method:
    """The mean output of all ``run_dirs`` (the cross-fitted model: every fold network)."""
    ens = ensemble.load(run_dirs)
    return evaluate.ensemble([evaluate.network(ens.config, w) for w in ens.members])


def score(dirs: typing.Mapping[tuple[int, int], Path], dataset: str, out_dir, data_dir=None,
          estimators: typing.Mapping[int, bias.BiasEstimator] | None = None) -> dict:
    """Per seed, the ensemble of its fold networks on the test split, followed by (a) the estimator measured on the
    training sequences as for any model (``tuning.refit_prior`` of the dataset's estimator on the ensemble's
    output, in-sample) and (b) the same refit on the *out-of-fold* outputs (``out_of_fold``), and (c) with
    ``estimators`` (seed -> estimator, e.g. searched on the out-of-fold outputs by ``tune_bias --cross-fitted``)
    that one; each in every form. Beside each, its validation figure: the mean AOE over the training sequences of
    the out-of-fold outputs followed by it, prior and rest offset held out (``held_out_score``). Writes
    ``out_dir/crossfit.json``, ``crossfit.md`` and each estimator as ``seed<s>-<how>-estimator.yaml`` (for ``experiments.evaluate --estimator``); returns the JSON."""
    base = tuning.load_estimator(dataset)
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
    seeds = sorted({s for _, s in dirs})
    inputs: dict[str, tuple] = {"raw": (evaluate.raw_gyro, base)}
    estimator_of: dict[str, bias.BiasEstimator] = {}
    validation: dict[str, dict[str, float]] = {}
    for seed in seeds:
        members = [d for (_, s), d in sorted(dirs.items()) if s == seed]
        ens, unseen = fold_ensemble(members), out_of_fold(members)
        held_out_inputs = [unseen(w) for w in windows]
        fits = tuning.training_fits(lookup(windows, held_out_inputs), windows)  # once per seed, for every estimator
        chosen = {"in_sample": tuning.refit_prior(base, ens, windows),
                  "out_of_fold": tuning.refit_prior(base, lookup(windows, held_out_inputs), windows)}
        if estimators and seed in estimators:
            chosen["searched"] = estimators[seed]
        for how, estimator in chosen.items():
            inputs[f"seed{seed}-{how}"] = (ens, estimator)
            estimator_of[f"seed{seed}-{how}"] = estimator
            validation[f"seed{seed}-{how}"] = held_out_score(estimator, windows, held_out_inputs, fits)
    methods, _ = evaluate.bias_rows(inputs)
    methods |= {"raw": evaluate.raw_gyro}
    seqs = data.load_sequences(dataset, "test", data_dir)
    table = evaluate.summary(evaluate.evaluate(methods, seqs), dataset)
    aoe = {m: {s: v["aoe_deg"] for s, v in table[m].items()} for m in methods}
    hows = sorted({name.split("-", 1)[1] for name in inputs if name != "raw"})
    rows = {f"{how}+{form}": reproduce.seed_statistics([aoe[f"seed{s}-{how}+{form}"] for s in seeds])
            for how in hows for form in reproduce.FORMS if all(f"seed{s}-{how}+{form}" in aoe for s in seeds)}
    per_seed = {row: [validation[f"seed{s}-{row.split('+')[0]}"][row.split("+")[1]] for s in seeds] for row in rows}
    result = {"dataset": dataset, "seeds": seeds, "validation": per_seed,
              "runs": {f"fold{f}-seed{s}": str(d) for (f, s), d in sorted(dirs.items())},
              "folds": {str(d): list(trained_on(d)) for d in dirs.values()}, "rows": rows,
              "single": {m: aoe[m] for m in ("raw", "raw+online", "raw+offline", "raw+smoother", "oracle_bias")},
              "estimators": {name: config_lib.to_dict(e) for name, e in estimator_of.items()}}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    for name, estimator in estimator_of.items():
        if not name.endswith("-searched"):  # that one is already a file
            tuning.write_estimator(estimator, out / f"{name}-estimator.yaml",
                                   f"{name}: {HOW[name.split('-', 1)[1]]} (crossfit.score)")
    (out / "crossfit.json").write_text(json.dumps(evaluate._json_safe(result), indent=1))
    (out / "crossfit.md").write_text(markdown(result))
    return result


def lookup(windows: typing.Sequence[Sequence], inputs: typing.Sequence[np.ndarray]) -> tuning.RatesOf:
    """``rates_of(window)``: the one of ``inputs`` computed for the window of that name (computed once, used twice)."""
    by_name = {w.name: x for w, x in zip(windows, inputs)}
    return lambda window: by_name[window.name]


def held_out_score(estimator: bias.BiasEstimator, windows: typing.Sequence[Sequence],
                   inputs: typing.Sequence[np.ndarray], fits_Wx3: np.ndarray) -> dict[str, float]:
    """``{form: mean AOE}`` over ``windows`` of ``inputs`` (out-of-fold outputs; ``fits_Wx3`` their
    ``tuning.training_fits``) followed by ``estimator``'s settings, each window with the prior and the rest offset
    measured on the others (``tuning.held_out_objectives``)."""
    offsets_of = tuning.held_out_rest_offsets(inputs, windows, fits_Wx3, where_set=True)
    objectives = tuning.held_out_objectives(windows, inputs, tuning.held_out_priors(fits_Wx3, bool(estimator.prior_cov)),
                                            estimator, offsets_of)
    return {form: objectives[form](getattr(estimator, form)) for form in reproduce.FORMS}


HOW = {"in_sample": "estimator refit on the training sequences (the ensemble's in-sample output)",
       "out_of_fold": "estimator refit on the out-of-fold outputs",
       "searched": "estimator searched on the out-of-fold outputs (tune_bias --cross-fitted)"}


def markdown(result: dict) -> str:
    seqs = [s for s in next(iter(result["rows"].values())) if s != "average"] + ["average"]
    k = len(result["folds"]) // len(result["seeds"])
    lines = [f"# Cross-fitted networks on {result['dataset']}: {k} folds x seeds {result['seeds']}", "",
             ("Each seed's model is the ensemble of its fold networks, each trained on the training sequences less one "
             "fold; AOE (deg) on the test sequences, mean +- sample std over seeds."), "",
             ("Validation: the mean AOE over the training sequences of the out-of-fold outputs (each from the fold "
             "network that never saw it) followed by the row's estimator settings, prior and rest offset held out."), "",
             "| model | mode | validation | " + " | ".join(seqs) + " |",
             "| --- | --- | --- | " + " | ".join("---" for _ in seqs) + " |"]
    for row, stats in result["rows"].items():
        how, form = row.split("+")
        val = np.asarray(result["validation"][row])
        lines.append(f"| fold ensemble, {HOW[how]} + {form} | {evaluate.mode('x+' + form)} | "
                     f"{val.mean():.2f} +- {val.std(ddof=1) if len(val) > 1 else 0.0:.2f} | "
                     + " | ".join(f"{stats[s]['mean']:.2f} +- {stats[s]['std']:.2f}" for s in seqs) + " |")
    for m, aoe in result["single"].items():
        lines.append(f"| {m} | {evaluate.mode(m)} | | " + " | ".join(f"{aoe[s]:.2f}" for s in seqs) + " |")
    lines += ["", "Per seed, test average (validation): " + "; ".join(
        f"{row}: " + " / ".join(f"{v:.2f} ({u:.2f})" for v, u in zip(stats["average"]["per_seed"], result["validation"][row]))
        for row, stats in result["rows"].items()), "",
        "Folds (training sequences of each run):", ""]
    lines += [f"- `{d}`: {', '.join(names)}" for d, names in result["folds"].items()]
    return "\n".join(lines) + "\n"
