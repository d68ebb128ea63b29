"""The reproduction report: K seeds trained with the paper's settings, scored on the test split, and the AOE
table as mean and spread over seeds beside the paper's numbers (SPEC.md section 6: one run is not a result).

Seed ``k`` trains into ``<runs_root>/<dataset>-seed<k>``: a finished run is reused, an interrupted one resumed.
With ``jobs > 1`` the seeds train side by side, each in a process of its own (``lgc-jax train``; its output goes
to ``<runs_root>/<dataset>-seed<k>.log``).
"""

from __future__ import annotations

import dataclasses
import json
import math
import re
import tempfile
import typing
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, distributed, evaluate, runs, train
from lgc_jax import config as config_lib
from lgc_jax.config import ExperimentConfig

PAPER_METHOD = "LGC-Net"


def run_dir_of(runs_root: str | Path, dataset: str, seed: int, recipe: str = "faithful") -> Path:
    """``<runs_root>/<dataset>-seed<k>`` (the paper's recipe) or ``<dataset>-<recipe>-seed<k>``."""
    return Path(runs_root) / (f"{dataset}-seed{seed}" if recipe == "faithful" else f"{dataset}-{recipe}-seed{seed}")


def is_finished(run_dir: Path, epochs: int) -> bool:
    """True when ``run_dir`` holds a run whose metrics reach ``epochs`` (its last validation included)."""
    if not (run_dir / runs.METRICS).exists():
        return False
    return any(m.get("epoch") == epochs and "val_loss" in m for m in runs.read_metrics(run_dir))


def train_seeds(
    cfg: ExperimentConfig, seeds: typing.Iterable[int], runs_root, data_dir=None, quiet=False, jobs: int = 1,
    recipe: str = "faithful",
) -> list[Path]:
    """Trains (or reuses, or resumes) one run per seed, ``jobs`` at a time; returns their directories."""
    dirs = {seed: run_dir_of(runs_root, cfg.data.dataset, seed, recipe) for seed in seeds}
    if jobs > 1:
        train_queue([(cfg, seed, run_dir) for seed, run_dir in dirs.items()], jobs, data_dir, quiet)
    else:
        for seed, run_dir in dirs.items():
            if not is_finished(run_dir, cfg.train.epochs):
                seed_cfg = dataclasses.replace(cfg, train=dataclasses.replace(cfg.train, seed=seed))
                train.train(seed_cfg, run_dir, data_dir, resume=run_dir.exists(), quiet=quiet)
    return list(dirs.values())


def train_queue(queue: typing.Sequence[tuple[ExperimentConfig, int, Path]], jobs: int, data_dir=None,
                quiet: bool = False) -> None:
    """Trains each ``(config, seed, run dir)`` of ``queue`` that is not finished, in order, ``jobs`` at a time,
    each in a process of its own (``lgc-jax train --resume``, output in ``<run dir>.log``)."""
    data_args = ["--data-dir", str(data_dir)] if data_dir else []
    with tempfile.TemporaryDirectory(prefix="lgc_jax_queue") as tmp:
        paths: dict[ExperimentConfig, Path] = {}
        for cfg, _, _ in queue:
            if cfg not in paths:
                paths[cfg] = Path(tmp) / f"config{len(paths)}.yaml"
                config_lib.dump(cfg, paths[cfg])
        commands = {
            run_dir.with_name(run_dir.name + ".log"): distributed.train_command(
                cfg.data.dataset, "--config", str(paths[cfg]), "--seed", str(seed), "--out", str(run_dir), "--resume", *data_args
            )
            for cfg, seed, run_dir in queue if not is_finished(run_dir, cfg.train.epochs)
        }  # fmt: skip
        distributed.run_side_by_side(commands, jobs, quiet)


def seed_statistics(aoe_by_seed: typing.Sequence[dict[str, float]]) -> dict[str, dict]:
    """Per sequence (and ``average``): mean, sample standard deviation (ddof = 1; 0 for one seed), min, max."""
    out = {}
    for seq in aoe_by_seed[0]:
        values = np.array([a[seq] for a in aoe_by_seed])
        std = float(values.std(ddof=1)) if len(values) > 1 else 0.0
        out[seq] = {"mean": float(values.mean()), "std": std, "min": float(values.min()), "max": float(values.max()),
                    "per_seed": values.tolist()}
    return out


def reproduce(
    cfg: ExperimentConfig, seeds: typing.Sequence[int], runs_root, out_dir, data_dir=None, quiet=False,
    recipe: str = "faithful", with_bias: bool = False, jobs: int = 1, settings: typing.Sequence[str] = (),
) -> dict:
    """Trains the seeds (``jobs`` at a time), scores each run's best weights and the baselines on the test split, writes
    ``out_dir/reproduce.json`` and ``reproduce.md``; returns the JSON table.

    With ``with_bias`` every seed (and the seed ensemble, the mean of their corrections) is also scored
    followed by the bias estimator, online and offline (fit and smoother), beside the estimator on the raw gyro
    and the oracle.
    """
    dataset = cfg.data.dataset
    run_dirs = train_seeds(cfg, seeds, runs_root, data_dir, quiet, jobs, recipe)
    seqs = data.load_sequences(dataset, list(cfg.data.test) or "test", data_dir)
    nets = {}
    for seed, run_dir in zip(seeds, run_dirs):
        run_cfg, weights = runs.load_best_weights(run_dir)
        nets[f"seed{seed}"] = evaluate.network(run_cfg.model, weights)
    nets["ensemble"] = evaluate.ensemble(list(nets.values()))
    methods = dict(evaluate.BASELINES) | nets
    learned = {"lgc_net": [f"seed{s}" for s in seeds]}
    if with_bias:
        methods |= bias_methods(nets, dataset, data_dir)
        learned |= {f"lgc_net+{form}": [f"seed{s}+{form}" for s in seeds] for form in FORMS}
    table = evaluate.summary(evaluate.evaluate(methods, seqs), dataset)
    aoe = {m: {s: v["aoe_deg"] for s, v in table[m].items()} for m in methods}
    result = {
        "dataset": dataset,
        "recipe": recipe,
        "settings": list(settings),  # what --set changed in the recipe's config (an ablation row)
        "seeds": list(seeds),
        "epochs": cfg.train.epochs,
        "select_on": cfg.train.select_on,
        "runs": [str(d) for d in run_dirs],
        "best_epochs": [_best(d, cfg.train.select_on) for d in run_dirs],
        "epoch_chosen_by": epoch_chosen_by(run_dirs),
        "rows": {row: seed_statistics([aoe[m] for m in members]) for row, members in learned.items()},
        "single": {m: aoe[m] for m in methods if m in evaluate.BASELINES or not m.startswith("seed")},
        "paper": evaluate.PAPER_AOE_DEG[dataset][PAPER_METHOD],
        "full": table,
    }
    result["lgc_net"] = result["rows"]["lgc_net"]
    result["baselines"] = {m: aoe[m] for m in evaluate.BASELINES}
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "reproduce.json").write_text(json.dumps(evaluate._json_safe(result), indent=1))
    (out / "reproduce.md").write_text(markdown(result))
    return result


FORMS = bias.BIAS_FORMS  # what every network's rows report (not the attitude filter)


def bias_methods(nets: dict, dataset: str, data_dir=None) -> dict:
    """``<name>+<form>`` (``FORMS``) for the raw gyro and every network (each with its own training
    prior), and the oracle bound."""
    from lgc_jax.research import tuning

    base = bias.load_estimator(dataset)
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
    inputs = {"raw": (evaluate.raw_gyro, base)}
    for name, rates_of in nets.items():
        inputs[name] = (rates_of, tuning.refit_prior(base, rates_of, windows))
    return evaluate.bias_rows(inputs)[0]


VALIDATION_KEY = {"loss": "val_loss", "aoe": "val_aoe", "aoe_debiased": "val_aoe_debiased"}


def _best(run_dir: Path, select_on: str = "loss") -> dict:
    """The validation record that chose the kept weights (the lowest of the selection figure)."""
    key = VALIDATION_KEY[select_on]
    vals = [m for m in runs.read_metrics(run_dir) if key in m]
    best = min(vals, key=lambda m: m[key])
    return {"epoch": best["epoch"], key: best[key]}


def epoch_chosen_by(run_dirs: typing.Sequence[Path]) -> dict[str, list[int]]:
    """``select_on -> [epoch per run]``: the weights each selection figure logged in the runs would have kept
    (the ``train.select_on`` switch measured without training again)."""
    logged = [key for key in VALIDATION_KEY if all(any(VALIDATION_KEY[key] in m for m in runs.read_metrics(d)) for d in run_dirs)]
    return {key: [_best(d, key)["epoch"] for d in run_dirs] for key in logged}


def ranked_by_validation(run_dirs: typing.Iterable[Path], select_on: str = "aoe_debiased") -> list[tuple[Path, float]]:
    """``(run, figure)`` sorted by each run's best validation ``select_on`` figure (the one that chose its
    weights), lowest first: the ranking a validation-chosen ensemble takes its members from."""
    key = VALIDATION_KEY[select_on]
    return sorted(((Path(d), _best(Path(d), select_on)[key]) for d in run_dirs), key=lambda r: r[1])


def score_validation_ensemble(run_dirs: typing.Sequence[Path], k: int, dataset: str, out_dir, data_dir=None,
                              select_on: str = "aoe_debiased") -> dict:
    """The ensemble of the ``k`` runs of ``run_dirs`` with the lowest validation figure (``ranked_by_validation``),
    chosen without test data, scored on the test split alone and followed by its bias estimator in each form
    (``bias_methods``), beside the raw gyro's rows; written by ``evaluate.write_report`` with the ranking in
    ``ranking.json``. Returns the summary."""
    from lgc_jax import ensemble

    ranking = ranked_by_validation(run_dirs, select_on)
    members = [d for d, _ in ranking[:k]]
    ens = ensemble.load(members)
    nets = {"ensemble": evaluate.ensemble([evaluate.network(ens.config, w) for w in ens.members])}
    methods = dict(evaluate.BASELINES) | nets | bias_methods(nets, dataset, data_dir)
    chosen = ", ".join(d.name for d in members)
    sources = evaluate.BASELINE_SOURCES | {m: f"the mean correction of the {k} runs of lowest {select_on} ({chosen})"
                                             + (f", followed by its estimator ({m.partition('+')[2]})" if "+" in m else "")
                                             for m in methods if m.startswith("ensemble")}
    sources |= {m: f"the raw gyro followed by the dataset's estimator ({m.partition('+')[2]})" for m in methods if m.startswith("raw+")}
    sources["oracle_bias"] = "not a method: the raw gyro less the best constant fitted to the test ground truth"
    seqs = data.load_sequences(dataset, "test", data_dir)
    summary = evaluate.write_report(evaluate.evaluate(methods, seqs), out_dir, dataset, sources)
    table = [{"run": str(d), select_on: float(v), "member": i < k} for i, (d, v) in enumerate(ranking)]
    (Path(out_dir) / "ranking.json").write_text(json.dumps(table, indent=1))
    return summary


def _cell(v) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.2f}"


def markdown(result: dict) -> str:
    seeds = result["seeds"]
    recipe = result.get("recipe", "faithful")
    lines = [
        f"# LGC-Net on {result['dataset']}, recipe {recipe}: {len(seeds)} seeds x {result['epochs']} epochs",
        "",
        "AOE (deg) of the best-validation weights of each seed; mean +- sample std over seeds (SPEC.md section 5).",
        "",
        "| sequence | LGC-Net (ours) | min .. max | " + " | ".join(f"seed {s}" for s in seeds)
        + " | raw | static bias | LGC-Net (paper) |",
        "|" + " --- |" * (6 + len(seeds)),
    ]
    for seq, st in result["lgc_net"].items():
        cells = [f"{st['mean']:.2f} +- {st['std']:.2f}", f"{st['min']:.2f} .. {st['max']:.2f}"]
        cells += [f"{v:.2f}" for v in st["per_seed"]]
        cells += [_cell(result["baselines"]["raw"][seq]), _cell(result["baselines"]["static_bias"][seq])]
        cells.append(_cell(result["paper"].get(seq)))
        lines.append(f"| {seq} | " + " | ".join(cells) + " |")
    key = VALIDATION_KEY[result.get("select_on", "loss")]
    best = ", ".join(f"seed {s}: epoch {b['epoch']} ({key} {b[key]:.4g})" for s, b in zip(seeds, result["best_epochs"]))
    lines += ["", f"Best validation epochs: {best}.", ""]
    lines += ["## Every row", "", *rows_table(result), ""]
    return "\n".join(lines)


def rows_table(result: dict) -> list[str]:
    """Markdown lines: one row per method (learned rows mean +- std over seeds), with its mode."""
    seqs = list(result["lgc_net"])
    lines = ["| method | mode | " + " | ".join(seqs) + " |", "|" + " --- |" * (len(seqs) + 2)]
    entries = [(row, {q: f"{st[q]['mean']:.2f} +- {st[q]['std']:.2f}" for q in seqs}) for row, st in result["rows"].items()]
    entries += [(m, {q: _cell(v.get(q)) for q in seqs}) for m, v in result["single"].items()]
    order = ("online", "offline", "bound")
    for name, cells in sorted(entries, key=lambda e: order.index(evaluate.mode(e[0]))):
        lines.append(f"| `{name}` | {evaluate.mode(name)} | " + " | ".join(cells[q] for q in seqs) + " |")
    return lines


# --- the ablation table across recipes (issue #12) -------------------------------------------------------------


def ablation_sources(root: Path, dataset: str) -> tuple[list[Path], list[tuple[Path, str, list[str]]]]:
    """The reports under ``root`` that ``ablation_markdown`` tabulates: the faithful recipe's and the beyond
    recipe's ``reproduce.json``, then each ``reproduce --change`` of it; and the ``results.json`` of single
    evaluations with the methods to show: the faithful and shipped networks, the validation-chosen ensemble,
    the classical baselines, and the raw gyro with each estimator version scored on the test
    (``experiments.score_estimator``, ``<dataset>-v<version>/``: each form that version changed)."""
    root = Path(root)
    reports = [p for p in (root / dataset / "reproduce.json", root / f"{dataset}-beyond" / "reproduce.json") if p.exists()]
    reports += sorted(root.glob(f"{dataset}-beyond-*/reproduce.json"))
    network_rows = [f"lgc_net+{form}" for form in FORMS]
    singles = [
        (root / f"{dataset}-faithful-bias" / "results.json", "faithful network", network_rows),
        (root / f"{dataset}-shipped" / "results.json", f"shipped {dataset} (its own estimator)", network_rows),
        (root / f"{dataset}-validation-top5" / "results.json", "5 runs of lowest validation figure (ensemble_by_validation)",
         [f"ensemble+{form}" for form in FORMS]),
        (root / "baselines" / dataset / "results.json", "classical", ["fusion_offset", "mahony_bias"]),
    ]
    versions = {p.parent.name.removeprefix(f"{dataset}-"): p for p in root.glob(f"{dataset}-v*/results.json")}
    versions = {v: p for v, p in versions.items() if re.fullmatch(r"v[0-9.]+", v)}  # not <dataset>-validation-top5
    last = {}  # form -> the AOE of the latest version that changed it: a form carried over unchanged is not repeated
    for version in sorted(versions, key=lambda v: [int(n) for n in v[1:].split(".")]):
        table = json.loads(versions[version].read_text())
        methods = []
        for m in (m for m in table if m.startswith(f"{version}+")):
            form, aoe = m.split("+", 1)[1], {q: round(r["aoe_deg"], 6) for q, r in table[m].items()}  # round-off aside
            if last.get(form) != aoe:
                methods.append(m)
                last[form] = aoe
        singles.append((versions[version], f"no network, estimator {version}", methods))
    return reports, [entry for entry in singles if entry[0].exists()]


def ablation_markdown(
    dataset: str, reports: typing.Sequence[Path], results: typing.Sequence[tuple[Path, str, typing.Sequence[str]]] = ()
) -> str:
    """One table of every row of the ``reproduce.json`` files ``reports`` (learned rows: mean +- std over their
    seeds) and of the named methods of ``results.json`` files (``(path, label, methods)``, from
    ``experiments.evaluate``), grouped by mode, with the validation figure that chose each learned model,
    beside the paper's columns."""
    entries = []  # (mode, name, {seq: cell}, note)
    seqs: list[str] = []
    shown = set()  # rows that do not depend on the recipe (raw+online, oracle_bias, ...): once, from the first report
    choices = []  # (recipe, epoch_chosen_by) of the reports that logged it
    for path in reports:
        rep = json.loads(Path(path).read_text())
        seqs = seqs or list(rep["lgc_net"])
        recipe = rep.get("recipe", "faithful")
        if rep.get("epoch_chosen_by"):
            choices.append((recipe, rep["epoch_chosen_by"]))
        key = VALIDATION_KEY[rep.get("select_on", "loss")]
        chose = "; ".join(f"{b[key]:.4g} @ {b['epoch']}" for b in rep["best_epochs"])
        changed = f"; with {', '.join(rep['settings'])}" if rep.get("settings") else ""
        for row, stats in rep.get("rows", {"lgc_net": rep["lgc_net"]}).items():
            cells = {q: f"{stats[q]['mean']:.2f} +- {stats[q]['std']:.2f}" for q in seqs}
            entries.append((evaluate.mode(row), f"{recipe}: {row}", cells,
                            f"{len(rep['seeds'])} seeds x {rep['epochs']} epochs{changed}; {key}: {chose}"))
        for m, aoe in rep.get("single", rep["baselines"]).items():
            learned = m.startswith(("ensemble", "seed"))
            if not learned and m in shown:
                continue
            shown.add(m)
            name = f"{recipe}: {m}" if learned else m
            note = f"mean correction of the {len(rep['seeds'])} seeds" if m.startswith("ensemble") else ""
            entries.append((evaluate.mode(m), name, {q: _cell(aoe.get(q)) for q in seqs}, note))
    for path, label, methods in results:
        table = json.loads(Path(path).read_text())
        for m in methods:
            cells = {q: _cell(table[m][q]["aoe_deg"]) for q in seqs}
            note = ("one model" if "lgc_net" in m else "members chosen on validation" if m.startswith("ensemble")
                    else "settings chosen on the training sequences")
            entries.append((evaluate.mode(m), f"{label}: {m}", cells, note))
    paper = evaluate.PAPER_AOE_DEG[dataset]
    order = ("online", "offline", "bound")
    lines = [f"# Ablation on {dataset}: AOE (deg) on the test sequences", "",
             ("Learned rows: mean +- sample std over seeds, each seed's weights chosen on validation (the tails of the "
             "training sequences) by the figure in the last column. Test sequences chose nothing."), "",
             "| mode | method | " + " | ".join(seqs) + " | how chosen |", "|" + " --- |" * (len(seqs) + 3)]
    for mode_, name, cells, note in sorted(entries, key=lambda e: order.index(e[0])):
        lines.append(f"| {mode_} | `{name}` | " + " | ".join(cells[q] for q in seqs) + f" | {note} |")
    for column in ("LGC-Net", "DIG", "Open-VINS"):
        lines.append(f"| paper | {column} | " + " | ".join(_cell(paper[column].get(q)) for q in seqs) + " | published |")
    lines += ["", ("Modes: online = causal, at most the faithful model's 11 samples of delay; offline = the whole log; "
              "bound = uses the test ground truth (not a method)."), ""]
    if choices:
        lines += [("The `train.select_on` switch, measured on the logged validation figures: the epoch each figure "
                  "would have kept, per seed (where two figures keep the same epochs, they keep the same weights: the same row)."), ""]
        lines += [f"- `{recipe}`: " + "; ".join(f"{key} {by[key]}" for key in by) for recipe, by in choices]
        lines.append("")
    return "\n".join(lines)


def selection_scores(dataset: str, candidates: typing.Sequence[str], data_dir=None) -> dict[str, dict[str, float]]:
    """Validation AOE (deg, mean over the tails of the training sequences) of the raw gyro and of each candidate
    network, alone and followed by its bias estimator (the dataset's, its prior refit on the network's output; a
    network trained through a filter, that estimator as trained: ``train.through_estimator``) in each form the
    dataset's estimator has: ``{input: {"none": deg, form: deg}}`` (``none``: alone, as ``--bias none``). Uses no
    test data."""
    from lgc_jax import ensemble
    from lgc_jax.research import tuning

    train_seqs = data.load_sequences(dataset, "train", data_dir)
    start = ExperimentConfig().data.val_start
    tails = [evaluate.evaluation_window(s.slice(start, s.n)) for s in train_seqs]
    windows = [evaluate.evaluation_window(s) for s in train_seqs]
    base = bias.load_estimator(dataset)
    inputs = {"raw": (evaluate.raw_gyro, base)}
    for spec in candidates:
        cfg, weights = ensemble.load_one(spec)
        rates_of = evaluate.network(cfg.model, weights)
        followed = tuning.fitted_to_network(cfg, tuning.network_estimator(cfg.loss, dataset), rates_of, windows)
        inputs[str(spec)] = (rates_of, followed)
    scores = {}
    for name, (rates_of, est) in inputs.items():
        methods = {"none": rates_of} | {form: evaluate.with_bias(rates_of, est, form) for form in base.forms}
        scores[name] = {row: tuning.mean_aoe(tails, [method(t) for t in tails]) for row, method in methods.items()}
    return scores


def _causal(row: typing.Mapping[str, float]) -> dict[str, float]:
    """The forms of one ``selection_scores`` row that are causal (``evaluate.mode``; ``none``, the input alone, is),
    with their AOE."""
    return {form: aoe for form, aoe in row.items() if evaluate.mode(f"raw+{form}") == "online"}


def online_choice(scores: typing.Mapping[str, typing.Mapping[str, float]]) -> tuple[str, str]:
    """The (input, form) of ``selection_scores`` with the lowest validation AOE among the causal pipelines:
    what ships under the dataset's name."""
    _, name, form = min((aoe, name, form) for name, row in scores.items() for form, aoe in _causal(row).items())
    return name, form


def selection_markdown(dataset: str, scores: typing.Mapping[str, typing.Mapping[str, float]]) -> str:
    """``selection_scores`` as the report ``experiments.select_shipped`` writes, with the online choice."""
    start = ExperimentConfig().data.val_start
    forms = [f for f in next(iter(scores.values())) if f != "none"]
    name, form = online_choice(scores)
    lines = [f"# Choosing the shipped `{dataset}` model on validation", "",
             f"AOE (deg), mean over the validation tails (samples {start} on) of the {dataset} training sequences.", "",
             "| input | alone | " + " | ".join(f"+ {f}" for f in forms) + " |", "| --- " * (len(forms) + 2) + "|"]
    lines += [f"| `{n}` | " + " | ".join(f"{row[f]:.2f}" for f in ("none", *forms)) + " |" for n, row in scores.items()]
    pipeline = f"`{name}` " + ("alone" if form == "none" else f"+ {form}")
    return "\n".join(lines + ["", f"Lowest among the online (causal) pipelines: {pipeline}, {scores[name][form]:.2f}.", ""])


def ship_estimator(dataset: str, form: str, why: str, data_dir=None) -> Path:
    """Ships the raw gyro's estimator of ``dataset`` alone under the dataset's name (``pretrained.ship_estimator``),
    ``form`` by default, after the shipping rule chose it (``why``: its scores); its test AOE per form measured
    here. Returns the folder."""
    from lgc_jax import pretrained

    estimator = bias.load_estimator(dataset)
    methods = {f: evaluate.with_bias(evaluate.raw_gyro, estimator, f) for f in estimator.forms}
    results = evaluate.evaluate(methods, data.load_sequences(dataset, "test", data_dir))
    aoe = {f: {r.window.name: r.estimates[f].metrics["aoe_deg"] for r in results} for f in methods}
    note = (f"no network: the raw gyro followed by the {dataset} estimator ({bias.default_config_path(dataset).name}, {form} "
            f"form by default), the lowest AOE among the online pipelines ({why})")
    return pretrained.ship_estimator(dataset, dataset, form, aoe, note)


def tails_note(form: str, scores: typing.Mapping[str, typing.Mapping[str, float]], report: Path) -> str:
    """Why the tails chose the raw gyro's estimator in ``form``: its score and each network's best."""
    networks = {n: min(_causal(row).values()) for n, row in scores.items() if n != "raw"}
    beaten = "; ".join(f"`{n}` at best {v:.2f}" for n, v in networks.items()) or "no network was a candidate"
    return f"the validation tails, {report}: {scores['raw'][form]:.2f}; {beaten}"
