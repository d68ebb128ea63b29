"""Cross-fitted networks: train one network per fold of the training sequences, score the fold ensembles.

    python -m experiments.cross_fit --dataset euroc|tumvi [--recipe beyond] [--folds 3] [--seeds 3] [--first-seed 0]
        [--jobs 2] [--runs runs] [--out reports/<dataset>-<recipe>-crossfit] [--data-dir D] [--epochs E]
        [--estimator SEED=YAML ...] [--full-data [--group 3]] [--train-only]

Fold i holds out the training sequences names[i::k] and trains on the others into
runs/<dataset>-<recipe>-fold<i>of<k>-seed<s> (finished runs reused, interrupted ones resumed). Each seed's model is
the ensemble of its k fold networks; it is scored on the test split followed by the estimator refit on the
training sequences (in-sample), refit on the out-of-fold outputs, and (--estimator) one searched on the
out-of-fold outputs by `python -m experiments.tune_bias --cross-fitted RUN ...` (OUT/crossfit.md).

--full-data also trains each seed's network on every training sequence (runs/<dataset>-<recipe>-seed<s>, as
experiments.reproduce does) and scores it with the estimator refit on its own seed's out-of-fold outputs
(OUT/full-data/), and the ensembles of --group such networks, seeds taken in order, with the estimator refit on
the out-of-fold outputs of the same seeds' fold networks (OUT/full-data-ensemble/).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

CONFIGS = Path(__file__).resolve().parent / "configs"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.cross_fit", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--recipe", choices=("faithful", "beyond"), default="beyond")
    p.add_argument("--folds", type=int, default=3)
    p.add_argument("--seeds", type=int, default=3, help="K seeds of every fold (default: %(default)s)")
    p.add_argument("--first-seed", type=int, default=0, help="seeds FIRST .. FIRST+K-1 (default: %(default)s)")
    p.add_argument("--full-data", action="store_true", help="also the networks trained on every training sequence")
    p.add_argument("--group", type=int, default=3, help="networks in each --full-data ensemble (default: %(default)s)")
    p.add_argument("--jobs", type=int, default=2, help="runs trained at once, each in its own process")
    p.add_argument("--runs", type=Path, default=Path("runs"))
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs (default: the recipe's)")
    p.add_argument("--estimator", action="append", default=[], metavar="SEED=YAML",
                   help="a searched estimator for one seed's fold ensemble (repeatable)")
    p.add_argument("--train-only", action="store_true", help="train what is missing, score nothing")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax import bias
    from lgc_jax import config as config_lib
    from lgc_jax.research import crossfit

    name = args.dataset if args.recipe == "faithful" else f"{args.dataset}_{args.recipe}"
    overrides = {"train": {"epochs": args.epochs}} if args.epochs else {}
    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / f"{name}.yaml", overrides)
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    if args.full_data and args.seeds % args.group:  # full_data_models would refuse it, after the training
        p.error(f"--seeds {args.seeds} do not split into ensembles of --group {args.group}")
    dirs = crossfit.train_folds(cfg, args.folds, seeds, args.runs, args.data_dir, args.jobs, args.recipe,
                                full_data=args.full_data)
    if args.train_only:
        return 0
    estimators = {}
    for spec in args.estimator:
        seed, sep, path = spec.partition("=")
        if not sep or not seed.isdigit():
            p.error(f"--estimator wants SEED=YAML, got {spec!r}")
        estimators[f"seed{seed}"] = bias.load_estimator(path)
    out = args.out or Path("reports") / f"{args.dataset}-{args.recipe}-crossfit"
    crossfit.score(crossfit.fold_ensembles(dirs), args.dataset, out, args.data_dir, estimators)
    folders = [out]
    if args.full_data:
        full = crossfit.full_data_dirs(args.runs, args.dataset, args.recipe, seeds)
        for sub, group, description in [("full-data", 1, "network trained on every training sequence"),
                                         ("full-data-ensemble", args.group, f"ensemble of {args.group} such networks")]:
            models = crossfit.full_data_models(full, dirs, group)
            crossfit.score(models, args.dataset, out / sub, args.data_dir, description=description)
            folders.append(out / sub)
    for folder in folders:
        print((folder / "crossfit.md").read_text())
    return 0


if __name__ == "__main__":
    from lgc_jax import runtime

    runtime.use_transparent_hugepages()  # 20 % faster training steps: see lgc_jax/runtime.py
    sys.exit(main())
