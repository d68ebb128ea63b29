"""Write ``reports/<dataset>-gravity-vs-gt.md``: how far each sequence's ground-truth vertical sits from the
accelerometer's at its start, beside the tilt error of the shipped attitude form (a diagnosis; chooses nothing).

    python -m experiments.gravity_vs_ground_truth --dataset euroc|tumvi [--data-dir D] [--out MD]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.gravity_vs_ground_truth", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax import evaluate, tuning

    out = args.out or Path("reports") / f"{args.dataset}-gravity-vs-gt.md"
    path = tuning.default_config_path(args.dataset)
    label = f"`{path.relative_to(path.parents[2])}`"
    out.write_text(evaluate.gravity_markdown(args.dataset, tuning.load_estimator(path), args.data_dir, label))
    print(out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
