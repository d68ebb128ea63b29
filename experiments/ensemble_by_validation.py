"""Ensemble the K runs of lowest validation figure among many (seeds and ablation rows alike), and score it.

    python -m experiments.ensemble_by_validation --dataset euroc --runs 'runs/euroc-beyond*-seed*' --k 5
        [--select-on aoe_debiased] [--out reports/<dataset>-validation-top<K>] [--data-dir D]

The members are chosen on the validation figure that chose each run's weights, with no test data; the ensemble
is then scored on the test split, alone and followed by its bias estimator in each form (results.md, and the
ranking in ranking.json).
"""

from __future__ import annotations

import argparse
import glob
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.ensemble_by_validation", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--runs", required=True, help="a glob of training run directories to choose from")
    p.add_argument("--k", type=int, default=5, help="members (the issue allows at most 5)")
    p.add_argument("--select-on", choices=("loss", "aoe", "aoe_debiased"), default="aoe_debiased")
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--data-dir", type=Path, default=None)
    args = p.parse_args(argv)
    run_dirs = sorted(Path(d) for d in glob.glob(args.runs) if Path(d).is_dir())
    if len(run_dirs) < args.k:
        p.error(f"--runs {args.runs!r} matches {len(run_dirs)} run directories, fewer than --k {args.k}")
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax.research import reproduce

    out = args.out or Path("reports") / f"{args.dataset}-validation-top{args.k}"
    reproduce.score_validation_ensemble(run_dirs, args.k, args.dataset, out, args.data_dir, args.select_on)
    print((out / "results.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
