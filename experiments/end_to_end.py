"""LGC-Net trained through the shipped steered filter (issue #29; ``lgc_jax.research.end_to_end``).

    python -m experiments.end_to_end --dataset euroc|tumvi|DIR [--seeds 0 1 2] [--epochs E] [--form attitude|online]
        [--variant faithful|calibration] [--residual [--start-at-prior]] [--no-filter-in-loss [--debias]] [--runs runs] [--out reports/end_to_end] [--no-train]
        [--protocol split|loso|loso-train [--only SEQ ...] [--rows-from JSON]]

Trains one run per seed under RUNS/e2e-<name> (<dataset>-<form>[-<variant>][-residual][-prior][-control][-debiased]; resumable: run it again after an
interruption), then scores the test split and the validation tails and writes OUT/<name>.md / .json. Two processes with different --seeds use
both cores; --no-train scores what is there.

--protocol loso: the recipe leave-one-sequence-out (lgc_jax.research.loso) over every sequence; loso-train over the training
sequences alone, the test split never read: the shipping rule on held-out sequences (the validation tails of the sequences a
network trained on flatter it). Runs under RUNS/<protocol>-e2e-<name>/<sequence>-seed<k>, each finished one kept (~150 kB) in
OUT/<protocol>-<name>/, the table and the lowest causal pipeline in OUT/<protocol>-<name>.md. --start-at-prior: each fold's
network starts at the prior fitted on its own training sequences. --rows-from: the estimator rows from an earlier report's JSON
(they do not depend on the networks; ~20 min on EuRoC), the networks scored again (a kept run's scores are read back).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.end_to_end", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", required=True, metavar="euroc|tumvi|DIR",
                   help="a shipped dataset or a dataset folder (through its bias.yaml: tune_bias --dataset DIR first)")
    p.add_argument("--seeds", type=int, nargs="+", default=[0, 1, 2])
    p.add_argument("--epochs", type=int, default=None, help="default: the beyond recipe's")
    p.add_argument("--form", choices=("attitude", "online"), default="attitude")
    p.add_argument("--variant", choices=("faithful", "calibration"), default="faithful", help="the model (ModelConfig.variant)")
    p.add_argument("--residual", action="store_true",
                   help="the network a residual on the shipped filter: it starts as the identity (ModelConfig.zero_output, "
                   "C = 0), the filter from its own prior (LossConfig.through_prior)")
    p.add_argument("--start-at-prior", action="store_true",
                   help="with --residual: it starts as the gyro less the dataset estimator's prior (ModelConfig.start_bias_rad_s)")
    p.add_argument("--filter-in-loss", action=argparse.BooleanOptionalAction, default=True,
                   help="--no-filter-in-loss: the control, all the same but the loss, on the network's own output; scored "
                   "after the dataset's single filter, its prior the shipped one")
    p.add_argument("--debias", action="store_true",
                   help="with --no-filter-in-loss: the loss blind to each window's constant (loss.debias), the weights kept on the "
                   "validation AOE without it: the network cannot learn the bias, the estimator after it estimates it")
    p.add_argument("--runs", type=Path, default=Path("runs"))
    p.add_argument("--out", type=Path, default=Path("reports/end_to_end"))
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--train", action=argparse.BooleanOptionalAction, default=True)
    p.add_argument("--protocol", choices=("split", "loso", "loso-train"), default="split",
                   help="split: the paper's split (default); loso: leave one sequence out; loso-train: of the training sequences")
    p.add_argument("--only", nargs="+", default=(), metavar="SEQUENCE", help="with --protocol loso*: train only these folds")
    p.add_argument("--rows-from", type=Path, default=None, metavar="JSON", help="with --protocol loso*: the estimator rows from this report")
    args = p.parse_args(argv)
    if args.start_at_prior and not args.residual:
        p.error("--start-at-prior goes with --residual")
    if args.debias and args.filter_in_loss:
        p.error("--debias goes with --no-filter-in-loss")
    if (args.only or args.rows_from) and args.protocol == "split":
        p.error("--only and --rows-from go with --protocol loso or loso-train")
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax import data
    from lgc_jax.research import end_to_end

    name = f"{data.spec_of(args.dataset).name}-{args.form}" + (f"-{args.variant}" if args.variant != "faithful" else "") + ("-residual" if args.residual else "") + ("-prior" if args.start_at_prior else "") + ("" if args.filter_in_loss else "-control") + ("-debiased" if args.debias else "")
    cfg = end_to_end.recipe(args.dataset, args.form, args.epochs, args.variant, args.residual, args.filter_in_loss, args.start_at_prior,
                            args.debias)
    how = "python -m experiments.end_to_end " + " ".join(argv if argv is not None else sys.argv[1:])
    if args.protocol != "split":
        return _loso(args, cfg, name, how)
    root = args.runs / f"e2e-{name}"
    if args.train:
        end_to_end.train_seeds(cfg, root, args.seeds, args.data_dir)
    result = end_to_end.scores(args.dataset, root, args.seeds, args.data_dir)
    validation = end_to_end.validation_scores(args.dataset, root, args.seeds, args.data_dir)
    args.out.mkdir(parents=True, exist_ok=True)
    stem = args.out / name
    stem.with_suffix(".json").write_text(json.dumps({"test": result, "validation": validation}, indent=1))
    stem.with_suffix(".md").write_text(end_to_end.markdown(result, validation, how, args.filter_in_loss))
    print(stem.with_suffix(".md").read_text())
    return 0


def _loso(args, cfg, name: str, how: str) -> int:
    from lgc_jax.research import loso

    split = "train" if args.protocol == "loso-train" else "all"
    label = f"{args.protocol}-{name}"
    keep, root = args.out / label, args.runs / f"{args.protocol}-e2e-{name}"
    if args.train:
        loso.train_folds(cfg, root, args.seeds, cfg.train.epochs, args.data_dir, args.only,
                         keep, split)
    result = json.loads(args.rows_from.read_text()) if args.rows_from else loso.estimator_scores(args.dataset, args.data_dir, split=split)
    mismatch = loso.fold_mismatch(result, args.dataset, split) if args.rows_from else None
    if mismatch:
        raise SystemExit(f"error: --rows-from {args.rows_from}: {mismatch}")
    scored = loso.network_scores(args.dataset, root, args.seeds, args.data_dir, keep=keep, split=split, first=args.only)
    result = loso.with_networks(result, scored, cfg, args.dataset)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"{label}.json").write_text(json.dumps(result, indent=1))
    row, aoe = loso.online_choice(result)
    choice = f"Lowest mean among the causal pipelines that could ship (the raw gyro, the dataset's estimator, the network): `{row}`, {aoe:.2f}.\n"
    (args.out / f"{label}.md").write_text(loso.markdown(result, how) + "\n" + choice)
    print((args.out / f"{label}.md").read_text())
    return 0


if __name__ == "__main__":
    from lgc_jax import runtime

    runtime.use_transparent_hugepages()  # 20 % faster training steps: see lgc_jax/runtime.py
    sys.exit(main())
