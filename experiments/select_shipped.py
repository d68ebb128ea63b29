"""Choose the model to ship as `euroc` / `tumvi` on validation alone: the AOE of each candidate network followed
by its bias estimator, online and offline, on the validation tails of the training sequences (samples from
``data.val_start`` on, which no training window reached).

    python -m experiments.select_shipped --dataset euroc RUN_OR_NAME ... [--out reports/<dataset>-selection.md]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.select_shipped", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("candidates", nargs="+", help="training run directories or shipped weights names")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax.research import reproduce

    out = args.out or Path("reports") / f"{args.dataset}-selection.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(reproduce.selection_markdown(args.dataset, args.candidates, args.data_dir))
    print(out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
