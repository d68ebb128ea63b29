"""Train K seeds with the paper's settings (reusing finished runs), score them, and write the AOE table as mean
and spread over seeds beside the paper's numbers.

    python -m experiments.reproduce --dataset euroc|tumvi --seeds K [--recipe faithful|beyond] [--runs runs]
        [--out reports/<dataset>[-<recipe>]] [--data-dir D] [--epochs E] [--bias | --no-bias] [--jobs J]

--recipe beyond trains experiments/configs/<dataset>_beyond.yaml into runs/<dataset>-beyond-seed<k> and, by
default, scores every seed and the seed ensemble followed by the bias estimator (online and offline rows).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

CONFIGS = Path(__file__).resolve().parent / "configs"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.reproduce", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--seeds", type=int, default=3, help="seeds 0 .. K-1 (default: %(default)s)")
    p.add_argument("--runs", type=Path, default=Path("runs"), help="where the runs <dataset>-seed<k> live")
    p.add_argument("--out", type=Path, default=None, help="report folder (default: reports/<dataset>)")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs (default: the recipe's)")
    p.add_argument("--recipe", choices=("faithful", "beyond"), default="faithful")
    p.add_argument("--bias", action=argparse.BooleanOptionalAction, default=None,
                   help="also score the bias-estimator rows (default: with --recipe beyond)")
    p.add_argument("--jobs", type=int, default=1, help="seeds trained at once, each in its own process (default: 1)")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax import config as config_lib
    from lgc_jax import reproduce

    overrides = {"train": {"epochs": args.epochs}} if args.epochs else None
    name = args.dataset if args.recipe == "faithful" else f"{args.dataset}_{args.recipe}"
    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / f"{name}.yaml", overrides)
    out = args.out or Path("reports") / name.replace("_", "-")
    with_bias = args.recipe != "faithful" if args.bias is None else args.bias
    reproduce.reproduce(cfg, list(range(args.seeds)), args.runs, out, args.data_dir, recipe=args.recipe, with_bias=with_bias,
                        jobs=args.jobs)
    print((out / "reproduce.md").read_text())
    return 0


if __name__ == "__main__":
    from lgc_jax import runtime

    runtime.use_transparent_hugepages()  # 20 % faster training steps: see lgc_jax/runtime.py
    sys.exit(main())
