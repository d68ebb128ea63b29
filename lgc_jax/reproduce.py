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
import tempfile
import typing
from pathlib import Path

import numpy as np

from lgc_jax import config as config_lib
from lgc_jax import data, distributed, evaluate, runs, train
from lgc_jax.config import ExperimentConfig

PAPER_METHOD = "LGC-Net"


def run_dir_of(runs_root: str | Path, dataset: str, seed: int) -> Path:
    return Path(runs_root) / f"{dataset}-seed{seed}"


def is_finished(run_dir: Path, epochs: int) -> bool:
    """True when ``run_dir`` holds a run whose metrics reach ``epochs`` (its last validation included)."""
    if not (run_dir / runs.METRICS).exists():
        return False
    return any(m.get("epoch") == epochs and "val_loss" in m for m in runs.read_metrics(run_dir))


def train_seeds(
    cfg: ExperimentConfig, seeds: typing.Iterable[int], runs_root, data_dir=None, quiet=False, jobs: int = 1
) -> list[Path]:
    """Trains (or reuses, or resumes) one run per seed, ``jobs`` at a time; returns their directories."""
    dirs = {seed: run_dir_of(runs_root, cfg.data.dataset, seed) for seed in seeds}
    todo = [seed for seed, run_dir in dirs.items() if not is_finished(run_dir, cfg.train.epochs)]
    if jobs > 1:
        with tempfile.TemporaryDirectory(prefix="lgc_jax_seeds") as tmp:
            config = Path(tmp) / runs.CONFIG
            config_lib.dump(cfg, config)
            data_args = ["--data-dir", str(data_dir)] if data_dir else []
            commands = {
                dirs[seed].with_name(dirs[seed].name + ".log"): distributed.train_command(
                    cfg.data.dataset, "--config", str(config), "--seed", str(seed), "--out", str(dirs[seed]), "--resume", *data_args
                )
                for seed in todo
            }  # fmt: skip
            distributed.run_side_by_side(commands, jobs, quiet)
    else:
        for seed in todo:
            seed_cfg = dataclasses.replace(cfg, train=dataclasses.replace(cfg.train, seed=seed))
            train.train(seed_cfg, dirs[seed], data_dir, resume=dirs[seed].exists(), quiet=quiet)
    return list(dirs.values())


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
    cfg: ExperimentConfig, seeds: typing.Sequence[int], runs_root, out_dir, data_dir=None, quiet=False, jobs: int = 1
) -> dict:
    """Trains the seeds (``jobs`` at a time), scores each run's best weights and the baselines on the test split,
    writes ``out_dir/reproduce.json`` and ``reproduce.md``; returns the JSON table."""
    dataset = cfg.data.dataset
    run_dirs = train_seeds(cfg, seeds, runs_root, data_dir, quiet, jobs)
    seqs = data.load_sequences(dataset, list(cfg.data.test) or "test", data_dir)
    methods = dict(evaluate.BASELINES)
    for seed, run_dir in zip(seeds, run_dirs):
        run_cfg, weights = runs.load_best_weights(run_dir)
        methods[f"seed{seed}"] = evaluate.network(run_cfg.model, weights)
    table = evaluate.summary(evaluate.evaluate(methods, seqs), dataset)
    aoe = {m: {s: v["aoe_deg"] for s, v in table[m].items()} for m in methods}
    result = {
        "dataset": dataset,
        "seeds": list(seeds),
        "epochs": cfg.train.epochs,
        "runs": [str(d) for d in run_dirs],
        "best_epochs": [_best(d) for d in run_dirs],
        "lgc_net": seed_statistics([aoe[f"seed{s}"] for s in seeds]),
        "baselines": {m: aoe[m] for m in evaluate.BASELINES},
        "paper": evaluate.PAPER_AOE_DEG[dataset][PAPER_METHOD],
        "full": table,
    }
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    (out / "reproduce.json").write_text(json.dumps(evaluate._json_safe(result), indent=1))
    (out / "reproduce.md").write_text(markdown(result))
    return result


def _best(run_dir: Path) -> dict:
    vals = [m for m in runs.read_metrics(run_dir) if "val_loss" in m]
    best = min(vals, key=lambda m: m["val_loss"])
    return {"epoch": best["epoch"], "val_loss": best["val_loss"]}


def _cell(v) -> str:
    return "-" if v is None or (isinstance(v, float) and math.isnan(v)) else f"{v:.2f}"


def markdown(result: dict) -> str:
    seeds = result["seeds"]
    lines = [
        f"# LGC-Net on {result['dataset']}: {len(seeds)} seeds x {result['epochs']} epochs",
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
    best = ", ".join(f"seed {s}: epoch {b['epoch']}" for s, b in zip(seeds, result["best_epochs"]))
    lines += ["", f"Best validation epochs: {best}.", ""]
    return "\n".join(lines)
