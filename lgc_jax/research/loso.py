"""Leave-one-sequence-out (issue #28), on any dataset: every sequence is held out in turn; whatever is fitted
(an estimator's prior, a network) is fitted on the other sequences only, and the held-out one is scored once.

    for fold in folds("euroc"): ...                       # Fold(held_out, others)
    result = estimator_scores("euroc", data_dir)         # {"aoe": {row: {sequence: deg}}, "rows": {row: what}}
    result |= network_scores("euroc", runs_by_fold, ...)  # the networks trained per fold (train_folds)
    text = markdown(result)

The rows that fit nothing (the raw gyro, its first-rest mean, VQF, the generic estimator) score every sequence
as it is; their LOSO mean is their mean over the dataset's sequences.
"""

from __future__ import annotations

import dataclasses
import json
import typing
from pathlib import Path

import numpy as np

from lgc_jax import baselines, bias, config, data, evaluate, pretrained, runs, schema, train
from lgc_jax.research import generic, reproduce, tuning


class Fold(typing.NamedTuple):
    held_out: str
    others: tuple[str, ...]


def folds(dataset: str, split: str = "all") -> list[Fold]:
    """One fold per sequence of the dataset's ``split`` (its validation sequences, if any, are never held out).
    ``split="train"``: the training sequences alone, the test split never read: what a choice (what ships) may
    be measured on, each training sequence held out from what is fitted as a test sequence will be."""
    names = [n for n in data.split_names(dataset, split) if data.spec_of(dataset).sequences[n].role != "validation"]
    return [Fold(n, tuple(o for o in names if o != n)) for n in names]


def fixed_rows() -> dict[str, tuple[evaluate.Method, str]]:
    """The rows that fit nothing on the dataset: row -> (method, what it is)."""
    settings = bias.generic_settings()
    rows = {
        "raw": (evaluate.raw_gyro, "the raw gyro"),
        "first_rest": (evaluate.first_rest, evaluate.BASELINE_SOURCES["first_rest"]),
        "generic+attitude": (generic.generic_method(settings, "attitude"),
                             "the generic estimator, online (lgc_jax/configs/generic.yaml; settings chosen on the EuRoC "
                             "and TUM-VI training splits)"),
        "generic+offline": (generic.generic_method(settings, "offline"), "the generic estimator, offline fit"),
    }  # fmt: skip
    try:
        rows |= {name: (m, what) for name, (m, what) in baselines.methods(generic.PEERS).items()}
    except ValueError:  # the baselines extra (vqf) is not installed: no VQF rows
        pass
    return rows


def estimator_scores(dataset: str, data_dir=None, log=print, split: str = "all") -> dict:
    """AOE of every held-out sequence (``folds(dataset, split)``): the rows that fit nothing, the dataset's
    estimator with its prior refit on the other sequences (``tuning.refit_prior``: its settings as shipped), and
    the oracle bound."""
    fold_list = folds(dataset, split)
    windows = {s.name: evaluate.evaluation_window(s) for s in data.load_sequences(dataset, [f.held_out for f in fold_list], data_dir)}
    base = bias.dataset_estimator(dataset)
    fixed = fixed_rows()
    aoe: dict[str, dict[str, float]] = {}
    for fold in fold_list:
        tuned = tuning.refit_prior(base, evaluate.raw_gyro, [windows[n] for n in fold.others])
        methods = {name: m for name, (m, _) in fixed.items()}
        rows, _ = evaluate.bias_rows({"tuned": (evaluate.raw_gyro, tuned)})
        scored = evaluate.aoe_of(methods | rows, windows[fold.held_out])
        for row, value in scored.items():
            aoe.setdefault(row, {})[fold.held_out] = value
        log(f"{dataset} {fold.held_out}: " + ", ".join(f"{r} {v:.2f}" for r, v in scored.items()))
    what = {name: w for name, (_, w) in fixed.items()}
    what |= {f"tuned+{form}": f"the {dataset} estimator's {form} form: settings as shipped, prior from the other sequences"
             for form in base.forms}  # fmt: skip
    what["oracle_bias"] = "not a method: the raw gyro less the best constant fitted to the held-out ground truth"
    return {"dataset": dataset, "aoe": aoe, "rows": what}


def rescore(result: dict, dataset: str, names: typing.Collection[str], data_dir=None, log=print) -> dict:
    """``result`` (``estimator_scores``') with the rows ``names`` of ``fixed_rows`` scored again on every sequence
    (their estimator changed), the others kept as they were."""
    fixed = fixed_rows()
    unknown = sorted(set(names) - set(fixed))
    if unknown:
        raise ValueError(f"not a row that fits nothing: {', '.join(unknown)} (those rows: {', '.join(fixed)})")
    for seq in data.load_sequences(dataset, [f.held_out for f in folds(dataset)], data_dir):
        scored = evaluate.aoe_of({name: fixed[name][0] for name in names}, evaluate.evaluation_window(seq))
        for row, value in scored.items():
            result["aoe"].setdefault(row, {})[seq.name] = value
        log(f"{dataset} {seq.name}: " + ", ".join(f"{r} {v:.2f}" for r, v in scored.items()))
    result["rows"] |= {name: fixed[name][1] for name in names}
    return result


# --- networks -------------------------------------------------------------------------------------------------


def fold_config(cfg: config.ExperimentConfig, fold: Fold, seed: int, epochs: int,
                start_bias_rad_s: tuple[float, float, float] | None = None) -> config.ExperimentConfig:
    """``cfg`` trained on the fold's other sequences only (validated on their tails), for ``epochs``;
    ``start_bias_rad_s``, the bias its untrained network takes out (``ModelConfig.start_bias_rad_s``), when given."""
    model = cfg.model if start_bias_rad_s is None else dataclasses.replace(cfg.model, start_bias_rad_s=start_bias_rad_s)
    return dataclasses.replace(cfg, model=model, data=dataclasses.replace(cfg.data, train=fold.others, test=(fold.held_out,)),
                               train=dataclasses.replace(cfg.train, seed=seed, epochs=epochs))  # fmt: skip


def fold_priors(dataset: str, fold_list: typing.Sequence[Fold], data_dir=None) -> dict[str, tuple[float, float, float]]:
    """Per held-out sequence, the raw gyro's bias prior fitted on the fold's other sequences (the mean of their
    ground-truth fits, ``tuning.prior_from``, as the dataset estimator's prior is fitted on its training split)."""
    names = sorted({n for f in fold_list for n in (f.held_out, *f.others)})
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, names, data_dir)]
    fits = dict(zip(names, tuning.training_fits(evaluate.raw_gyro, windows)))
    return {f.held_out: tuning.prior_from(np.array([fits[n] for n in f.others]), False)["prior"] for f in fold_list}


def run_dir(root: Path, fold: Fold, seed: int) -> Path:
    return Path(root) / f"{fold.held_out}-seed{seed}"


def train_folds(cfg: config.ExperimentConfig, root: Path, seeds: typing.Sequence[int], epochs: int, data_dir=None,
                only: typing.Collection[str] = (), keep: Path | None = None, split: str = "all") -> list[Path]:
    """A network per fold (``folds(dataset, split)``) and seed under ``root`` (resumed where a run was
    interrupted; a finished run is kept); ``only``: these held-out sequences. With ``keep``, each finished run is
    also exported there (``keep_run``) and a fold and seed already exported there is not trained again.
    A network started at a bias (``ModelConfig.start_bias_rad_s``, e.g. ``end_to_end.recipe(start_at_prior=True)``:
    the dataset's prior, fitted on sequences that folds hold out) starts at the raw gyro's prior fitted on its
    fold's own training sequences instead (``fold_priors``)."""
    if cfg.loss.through_prior:
        _, _, (prior_3, _) = train.loss_filter(cfg.loss)
        if np.any(prior_3):
            raise ValueError(f"loss.through_prior: the {cfg.loss.through_filter} estimator's {cfg.loss.through_form} form starts "
                             "from a prior fitted on sequences that some folds hold out (a prior refit per fold is not built)")
    fold_list = [f for f in folds(cfg.data.dataset, split) if not only or f.held_out in only]
    priors = fold_priors(cfg.data.dataset, fold_list, data_dir) if any(cfg.model.start_bias_rad_s) else {}
    out = []
    for seed in seeds:  # seed by seed: every fold has one run before any has two
        for fold in fold_list:
            if kept(keep, fold, seed) is not None:
                continue
            folder = run_dir(root, fold, seed)
            if not reproduce.is_finished(folder, epochs):
                fold_cfg = fold_config(cfg, fold, seed, epochs, priors.get(fold.held_out))
                train.train(fold_cfg, folder, data_dir=data_dir, resume=folder.exists())
            if keep is not None:
                keep_run(folder, keep)
            out.append(folder)
    return out


def keep_run(folder: Path, keep: Path) -> Path:
    """The finished run ``folder`` exported as ``keep/<its name>`` (``pretrained.export``: its best weights, its
    config and how it was trained, ~150 kB, loadable by ``lgc-jax correct --weights``): what outlasts ``runs/``
    (checkpoints and all, ~1 MB a run), so that a LOSO table can be assembled over sessions."""
    return pretrained.export(folder, folder.name, {}, root=keep, recipe=f"loso fold {folder.name}",
                             selection="the run's best validation weights (its validation: the training sequences' tails)")


def kept(keep: Path | None, fold: Fold, seed: int) -> Path | None:
    """The fold and seed's export under ``keep`` (``keep_run``), None when it has none, or neither its weights nor
    its scores (``SCORES``): such an export, e.g. from a checkout that did not keep ``weights.npz``, is trained again."""
    folder = run_dir(keep, fold, seed) if keep is not None else None
    if folder is None or not (folder / pretrained.INFO).is_file():
        return None
    return folder if (folder / pretrained.WEIGHTS).is_file() or (folder / SCORES).is_file() else None


def _trained(root: Path, keep: Path | None, fold: Fold, seed: int):
    """(config, a function that loads its weights) of the fold's network: its export under ``keep``, else its
    finished run under ``root``; None when neither has one (a run still training is not scored)."""
    export = kept(keep, fold, seed)
    if export is not None:
        return pretrained.load_config(export.name, keep), lambda: pretrained.load(export.name, keep).weights
    folder = run_dir(root, fold, seed)
    if not (folder / runs.CONFIG).is_file() or not reproduce.is_finished(folder, runs.read_config(folder).train.epochs):
        return None
    return runs.read_config(folder), lambda: runs.load_best_weights(folder)[1]


SCORES = "loso_scores.json"  # beside a kept run: its scores and the estimator they were scored with


def network_scores(dataset: str, root: Path, seeds: typing.Sequence[int], data_dir=None, log=print,
                   keep: Path | None = None, split: str = "all", first: typing.Collection[str] = ()) -> dict:
    """AOE of each held-out sequence by the networks trained without it (``train_folds``; those exported under
    ``keep`` read from there), alone and followed by the dataset's estimator fitted to the network's output on
    the other sequences (``tuning.fitted_to_network``; a network trained through a filter: that filter as trained); seeds apart (``row -> sequence -> [deg per seed]``). Folds with no
    finished run are left out. A kept run's scores are stored beside it (``SCORES``) with the estimator they
    started from and the factors ``tuning.velocity_trust`` chose among, and read back while both are the same
    (each costs minutes: 33 runs, ~1.5 h).
    ``split``: the folds' (``folds``). ``first``: held-out sequences scored before the others (a process that
    trained ``--only`` them scores its own runs first: two processes ending together then score each run once)."""
    fold_list = folds(dataset, split)
    windows = {s.name: evaluate.evaluation_window(s) for s in data.load_sequences(dataset, [f.held_out for f in fold_list], data_dir)}
    aoe: dict[str, dict[str, list[float]]] = {}
    for fold in sorted(fold_list, key=lambda f: f.held_out not in first):
        for seed in seeds:
            trained = _trained(Path(root), keep, fold, seed)
            if trained is None:
                continue
            cfg, load_weights = trained
            start = tuning.network_estimator(cfg.loss, dataset)
            export = kept(keep, fold, seed)
            scored = _stored_scores(export, start)
            if scored is None:
                scored = _score_network(cfg, load_weights(), start, fold, windows)
                if export is not None:
                    (export / SCORES).write_text(json.dumps({"estimator": _as_json(start), "velocity_trust": list(tuning.VELOCITY_TRUST), "aoe": scored}, indent=1))
            for row, value in scored.items():
                aoe.setdefault(row, {}).setdefault(fold.held_out, []).append(value)
            log(f"{dataset} {fold.held_out} seed {seed}: " + ", ".join(f"{r} {v:.2f}" for r, v in scored.items()))
    order = [f.held_out for f in fold_list]
    return {"networks": {row: {n: by_seq[n] for n in order if n in by_seq} for row, by_seq in aoe.items()}}


def _as_json(estimator: bias.BiasEstimator):
    return json.loads(json.dumps(dataclasses.asdict(estimator)))


def _stored_scores(export: Path | None, start: bias.BiasEstimator) -> dict[str, float] | None:
    if export is None or not (export / SCORES).is_file():
        return None
    stored = json.loads((export / SCORES).read_text())
    # Read as an estimator: a setting added since, absent from the file, takes its default, which is the old behaviour.
    same = _as_json(schema.from_dict(bias.BiasEstimator, stored["estimator"])) == _as_json(start)
    return stored["aoe"] if same and stored.get("velocity_trust") == list(tuning.VELOCITY_TRUST) else None


def _score_network(cfg, weights, start: bias.BiasEstimator, fold: Fold, windows) -> dict[str, float]:
    net = evaluate.network(cfg.model, weights)
    tuned = tuning.fitted_to_network(cfg, start, net, [windows[n] for n in fold.others])
    rows, _ = evaluate.bias_rows({"lgc_net": (net, tuned)})
    rows.pop("oracle_bias")
    return evaluate.aoe_of({"lgc_net": net} | rows, windows[fold.held_out])


def network_rows(cfg: config.ExperimentConfig, dataset: str) -> dict[str, str]:
    """The network rows ``network_scores`` writes (the forms of ``tuning.network_estimator``), described."""
    start = " (started as the gyro less the prior fitted on its fold)" if any(cfg.model.start_bias_rad_s) else " (started as the identity)"
    what = f"the {cfg.model.variant} network{start if cfg.model.zero_output else ''}, {cfg.train.epochs} epochs, trained on the other sequences"
    if cfg.loss.debias:
        what += ", its loss blind to each window's constant"
    if cfg.loss.through_filter:
        what += f", its loss after the {cfg.loss.through_filter} estimator's {cfg.loss.through_form} filter"
        then = "that estimator, its own prior" if cfg.loss.through_prior else "that estimator, zero prior"
    else:
        then = "prior refit on its output"
    return {"lgc_net": what} | {f"lgc_net+{form}": f"{what}, followed by the estimator ({form}; {then})" for form in tuning.network_estimator(cfg.loss, dataset).forms}


def with_networks(result: dict, scored: dict, cfg: config.ExperimentConfig, dataset: str) -> dict:
    """``result`` (``estimator_scores``', perhaps an earlier report's) with the network rows ``scored``
    (``network_scores``') of the recipe ``cfg`` and their descriptions in place of any it had (an earlier report's
    network may have had other rows)."""
    rows = {row: what for row, what in result["rows"].items() if not row.startswith("lgc_net")}
    return result | scored | {"rows": rows | network_rows(cfg, dataset)}


# --- report ---------------------------------------------------------------------------------------------------


def shippable_rows(result: dict) -> dict[str, np.ndarray]:
    """The causal rows (``evaluate.mode``) that could ship under the dataset's name, each with its AOE per held-out
    sequence: the raw gyro, alone or followed by the dataset's estimator (``tuned+FORM``), and the networks, alone
    or followed by it (``lgc_net[+FORM]``, mean over seeds). A network row that lacks a fold (its runs still
    training) is not one."""
    held_out = len(result["aoe"]["raw"])
    rows = {r: by for r, by in result["aoe"].items() if r == "raw" or r.startswith("tuned+")}
    rows |= {r: by for r, by in result.get("networks", {}).items() if len(by) == held_out}
    return {r: np.array([np.mean(v) for v in by.values()]) for r, by in rows.items() if evaluate.mode(r) == "online"}


def online_choice(result: dict) -> tuple[str, float]:
    """``(row, mean AOE over the held-out sequences)`` of the ``shippable_rows`` with the lowest mean. With
    ``split="train"`` folds it is the shipping rule on held-out training sequences."""
    means = {row: float(values.mean()) for row, values in shippable_rows(result).items()}
    row = min(means, key=means.get)
    return row, means[row]


def fold_mismatch(result: dict, dataset: str, split: str) -> str | None:
    """Why the LOSO report ``result`` is not one of ``dataset``'s ``split`` folds (another dataset, other
    sequences held out), None when it is."""
    expected = [f.held_out for f in folds(dataset, split)]
    held_out = sorted({n for by in result["aoe"].values() for n in by})
    if result["dataset"] == dataset and held_out == sorted(expected):
        return None
    return (f"not a {dataset} report holding out each of its {split} sequences ({', '.join(expected)}): it is "
            f"{result['dataset']}'s, holding out {', '.join(held_out)}")


def held_out_choice(results: typing.Mapping[str, dict]) -> tuple[str, str, float]:
    """``(report, row, mean AOE)``: the lowest causal pipeline (``online_choice``) over leave-one-training-
    sequence-out reports (``experiments.end_to_end --protocol loso-train``, ``{report: its JSON}``), each a recipe
    against the same raw gyro and estimator rows: the shipping rule on sequences held out from what is fitted."""
    return min(((name, *online_choice(result)) for name, result in results.items()), key=lambda c: c[2])


def held_out_markdown(dataset: str, results: typing.Mapping[str, dict]) -> str:
    """``held_out_choice``'s candidates: each causal row's mean +- std over the held-out training sequences."""
    lines = [f"## Held-out training sequences: {dataset}", "",
             "AOE (deg) of each training sequence held out in turn (everything fitted, an estimator's prior or a network, "
             "fitted on the other training sequences; the test split not read), mean +- std over them; networks: mean over seeds. "
             "**These choose what ships**: the tails above flatter a network (they are the later part of the sequences it "
             "learned) and choose only among the seeds of a network recipe that wins here.", "",
             "| pipeline | report | mean +- std |", "| --- | --- | --- |"]  # fmt: skip
    shown = set()
    for name, result in results.items():
        for row, values in shippable_rows(result).items():
            if row in shown and not row.startswith("lgc_net"):  # the estimator rows, the same in every report
                continue
            shown.add(row)
            lines.append(f"| `{row}` | {name if row.startswith('lgc_net') else '-'} | {values.mean():.2f} +- {values.std(ddof=1):.2f} ({len(values)} sequences) |")
    report, row, aoe = held_out_choice(results)
    return "\n".join(lines + ["", f"Lowest among the online (causal) pipelines: `{row}`" + (f" of {report}" if row.startswith("lgc_net") else "")
                              + f", {aoe:.2f}.", ""])  # fmt: skip


def _recipe(cfg: config.ExperimentConfig) -> config.ExperimentConfig:
    # What a fold or a seed sets (fold_config) taken out; whether the network starts at a prior is the recipe's.
    start = tuple(float(bool(b)) for b in cfg.model.start_bias_rad_s)
    return dataclasses.replace(cfg, model=dataclasses.replace(cfg.model, start_bias_rad_s=start),
                               data=dataclasses.replace(cfg.data, train=(), test=()), train=dataclasses.replace(cfg.train, seed=0))  # fmt: skip


def recipe_of(report: Path) -> config.ExperimentConfig:
    """The configuration the networks of a LOSO report (``report.json``) were trained with: that of a run kept
    beside it (``report/<sequence>-seed<k>``, ``keep_run``)."""
    kept_configs = sorted(Path(report).with_suffix("").glob(f"*-seed*/{pretrained.CONFIG}"))
    if not kept_configs:
        raise FileNotFoundError(f"{report}: no run kept beside it ({Path(report).with_suffix('')}/<sequence>-seed<k>/{pretrained.CONFIG})")
    return config.load(config.ExperimentConfig, kept_configs[0])


def seed_choice(recipe: config.ExperimentConfig, candidates: typing.Mapping[str, config.ExperimentConfig],
                tails_aoe: typing.Mapping[str, float]) -> str | None:
    """The candidate (a run on the whole training split) of ``recipe`` (``recipe_of``: the same configuration but
    for the training sequences, the prior it starts at and the seed) with the lowest AOE on the validation tails
    (``tails_aoe``, in the form that won); None when no candidate is one of its runs."""
    same = [name for name, cfg in candidates.items() if _recipe(cfg) == _recipe(recipe)]
    return min(same, key=tails_aoe.__getitem__) if same else None


def markdown(result: dict, how: str) -> str:
    """Per-sequence AOE and the mean +- std over sequences of every row (networks: mean over seeds per sequence;
    the spread is then over sequences, and the seeds' own spread of the LOSO mean beside it)."""
    dataset, aoe = result["dataset"], result["aoe"]
    names = list(next(iter(aoe.values())))
    lines = [f"# Leave-one-sequence-out: {dataset}", "",
             f"AOE (deg) of each sequence held out in turn: everything fitted (an estimator's prior, a network) was fitted "
             f"on the other {len(names) - 1} sequences. Made by `{how}`.", "",
             "| row | " + " | ".join(names) + " | mean +- std over sequences |", "|" + " --- |" * (len(names) + 2)]  # fmt: skip
    for row, by in aoe.items():
        values = np.array([by[n] for n in names])
        lines.append(f"| {row} | " + " | ".join(f"{v:.2f}" for v in values) + f" | {values.mean():.2f} +- {values.std(ddof=1):.2f} |")
    for row, by in result.get("networks", {}).items():
        # While runs are missing the folds have unequal seeds: the cells and their mean take every seed kept, the
        # seeds' spread of the LOSO mean the seeds that every fold has.
        fewest, most = min(len(v) for v in by.values()), max(len(v) for v in by.values())
        have = [n for n in names if n in by]
        per_seed = np.array([[by[n][s] for n in have] for s in range(fewest)])  # [seed, sequence]
        mean = np.array([np.mean(by[n]) for n in have])
        cells = [f"{np.mean(by[n]):.2f}" if n in by else "-" for n in names]
        spread = f", seed std of the mean {per_seed.mean(axis=1).std(ddof=1):.2f}" if fewest > 1 else ", one seed" if most == 1 else ""
        seeds = f"{fewest} seed{'s' * (fewest > 1)}" if fewest == most else f"{fewest}-{most} seeds"
        if fewest < most:
            spread += f" ({fewest} of every fold, {sum(map(len, by.values()))} runs)"
        lines.append(f"| {row} ({seeds}, {len(have)} folds) | " + " | ".join(cells)
                     + f" | {mean.mean():.2f} +- {mean.std(ddof=1) if len(have) > 1 else 0:.2f}{spread} |")
    lines += ["", "Rows:", ""] + [f"- `{row}`: {what}" for row, what in result["rows"].items()]
    return "\n".join(lines) + "\n"
