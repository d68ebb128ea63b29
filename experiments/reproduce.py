"""Train K seeds with the paper's settings (reusing finished runs), score them, and write the AOE table as mean
and spread over seeds beside the paper's numbers.

    python -m experiments.reproduce --dataset euroc|tumvi|DIR --seeds K [--recipe faithful|beyond] [--runs runs]
        [--out reports/<dataset>[-<recipe>]] [--data-dir D] [--epochs E] [--bias | --no-bias] [--jobs J]
        [--change NAME --set SECTION.KEY=VALUE ...] [--protocol paper|loso] [--networks | --no-networks] [--only SEQ ...]
        [--rows-from JSON [--rescore ROW ...]] [--keep DIR] [--no-train]

--protocol loso (any dataset, a folder too): leave-one-sequence-out (lgc_jax.research.loso), every sequence held
out in turn; the rows that fit nothing, the dataset's estimator with its prior refit on the other sequences, and
with --networks a network per fold and seed (runs/loso-<dataset>[-<recipe>-<change>]/<sequence>-seed<k>, resumed
where interrupted; --only trains these folds) scored alone and with the estimator. Writes reports/loso/<dataset>.md
and .json (--out elsewhere); --rows-from takes the estimator rows (and without --networks the network rows) from an
earlier report instead of recomputing, --rescore ROW... scores those of its rows again (an estimator changed);
--keep DIR exports each finished run there (~150 kB: its weights and config; put it in git) and neither trains
again nor needs runs/ for a run kept there, so that the runs of a long table can span sessions; --no-train
scores the runs there are (kept or finished) and trains none: a partial table while they train.

--recipe beyond trains experiments/configs/<dataset>_beyond.yaml into runs/<dataset>-beyond-seed<k> and, by
default, scores every seed and the seed ensemble followed by the bias estimator (online and offline rows).
--change NAME with --set trains the recipe with those values changed (one switch of the ablation) into
runs/<dataset>-<recipe>-NAME-seed<k>, reported in reports/<dataset>-<recipe>-NAME.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

CONFIGS = Path(__file__).resolve().parent / "configs"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.reproduce", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", required=True, metavar="euroc|tumvi|DIR")
    p.add_argument("--protocol", choices=("paper", "loso"), default="paper",
                   help="paper: the paper's split; loso: leave-one-sequence-out (default: %(default)s)")
    p.add_argument("--networks", action=argparse.BooleanOptionalAction, default=False,
                   help="with --protocol loso: train and score a network per fold and seed too")
    p.add_argument("--only", nargs="+", default=(), metavar="SEQUENCE", help="with --networks: train only these folds")
    p.add_argument("--rows-from", type=Path, default=None, metavar="JSON",
                   help="with --protocol loso: the estimator rows from this earlier report (e.g. reports/loso/euroc.json), not recomputed")
    p.add_argument("--rescore", nargs="+", default=(), metavar="ROW",
                   help="with --rows-from: score these rows that fit nothing again (e.g. generic+offline), keep the rest")
    p.add_argument("--train", action=argparse.BooleanOptionalAction, default=True,
                   help="with --networks: train the missing runs (--no-train: score the runs there are)")
    p.add_argument("--keep", type=Path, default=None, metavar="DIR",
                   help="with --networks: export each finished run here, and take the runs kept here as done")
    p.add_argument("--seeds", type=int, default=3, help="seeds 0 .. K-1 (default: %(default)s)")
    p.add_argument("--runs", type=Path, default=Path("runs"), help="where the runs <dataset>-seed<k> live")
    p.add_argument("--out", type=Path, default=None, help="report folder (default: reports/<dataset>)")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs (default: the recipe's)")
    p.add_argument("--recipe", choices=("faithful", "beyond"), default="faithful")
    p.add_argument("--bias", action=argparse.BooleanOptionalAction, default=None,
                   help="also score the bias-estimator rows (default: with --recipe beyond)")
    p.add_argument("--jobs", type=int, default=1, help="seeds trained at once, each in its own process (default: 1)")
    p.add_argument("--change", default=None, help="name of the change that --set makes to the recipe (one ablation row)")
    p.add_argument("--set", action="append", default=[], metavar="SECTION.KEY=VALUE", dest="settings",
                   help="override one config value of the recipe (YAML syntax; repeatable; needs --change)")
    args = p.parse_args(argv)
    if args.rescore and not args.rows_from:
        p.error("--rescore ROW... rescores the rows of an earlier report: give it with --rows-from JSON")
    if bool(args.change) != bool(args.settings):
        p.error("--change NAME and --set go together: name the change that the settings make")
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax import config as config_lib
    from lgc_jax import data
    from lgc_jax.research import reproduce

    overrides = {"train": {"epochs": args.epochs}} if args.epochs else {}
    for setting in args.settings:
        overrides = config_lib.merge(overrides, config_lib.parse_setting(setting))
    if data.is_folder(args.dataset):
        overrides = config_lib.merge(overrides, {"data": {"dataset": args.dataset}})
        name = "dataset"
    else:
        name = args.dataset if args.recipe == "faithful" else f"{args.dataset}_{args.recipe}"
    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / f"{name}.yaml", overrides)
    recipe = f"{args.recipe}-{args.change}" if args.change else args.recipe
    if args.protocol == "loso":
        return _loso(args, cfg, argv, recipe)
    out = args.out or Path("reports") / (f"{args.dataset}-{recipe}" if recipe != "faithful" else args.dataset)
    with_bias = args.recipe != "faithful" if args.bias is None else args.bias
    reproduce.reproduce(cfg, list(range(args.seeds)), args.runs, out, args.data_dir, recipe=recipe, with_bias=with_bias,
                        jobs=args.jobs, settings=args.settings)
    print((out / "reproduce.md").read_text())
    return 0


def _loso(args, cfg, argv, recipe: str) -> int:
    import json

    from lgc_jax import data
    from lgc_jax.research import loso

    label = data.spec_of(args.dataset).name
    out = args.out or Path("reports") / "loso"
    out.mkdir(parents=True, exist_ok=True)
    # The estimator rows do not depend on the networks: --rows-from takes them from an earlier report.
    result = json.loads(args.rows_from.read_text()) if args.rows_from else loso.estimator_scores(args.dataset, args.data_dir)
    if args.rescore:
        loso.rescore(result, args.dataset, args.rescore, args.data_dir)
    if args.networks:
        root = args.runs / (f"loso-{label}" if recipe == "faithful" else f"loso-{label}-{recipe}")
        seeds = list(range(args.seeds))
        if args.train:
            loso.train_folds(cfg, root, seeds, cfg.train.epochs, args.data_dir, args.only, args.keep)
        result = loso.with_networks(result, loso.network_scores(args.dataset, root, seeds, args.data_dir, keep=args.keep), cfg, args.dataset)
    how = "python -m experiments.reproduce " + " ".join(argv if argv is not None else sys.argv[1:])
    (out / f"{label}.json").write_text(json.dumps(result, indent=1))
    (out / f"{label}.md").write_text(loso.markdown(result, how))
    print((out / f"{label}.md").read_text())
    return 0


if __name__ == "__main__":
    from lgc_jax import runtime

    runtime.use_transparent_hugepages()  # 20 % faster training steps: see lgc_jax/runtime.py
    sys.exit(main())
