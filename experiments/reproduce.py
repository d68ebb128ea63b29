"""Train K seeds with the paper's settings (reusing finished runs), score them, and write the AOE table as mean
and spread over seeds beside the paper's numbers.

    python -m experiments.reproduce --dataset euroc|tumvi --seeds K [--runs runs] [--out reports/<dataset>]
        [--data-dir D] [--epochs E] [--jobs J]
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
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs (default: the paper's)")
    p.add_argument("--jobs", type=int, default=1, help="seeds trained at once, each in its own process (default: 1)")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax import config as config_lib
    from lgc_jax import reproduce

    overrides = {"train": {"epochs": args.epochs}} if args.epochs else None
    cfg = config_lib.load(config_lib.ExperimentConfig, CONFIGS / f"{args.dataset}.yaml", overrides)
    out = args.out or Path("reports") / args.dataset
    reproduce.reproduce(cfg, list(range(args.seeds)), args.runs, out, args.data_dir, jobs=args.jobs)
    print((out / "reproduce.md").read_text())
    return 0


if __name__ == "__main__":
    from lgc_jax import runtime

    runtime.use_transparent_hugepages()  # 20 % faster training steps: see lgc_jax/runtime.py
    sys.exit(main())
