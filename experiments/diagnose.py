"""Write a diagnosis of the shipped estimator on every training and test sequence (it chooses nothing).

    python -m experiments.diagnose gravity|error-budget --dataset euroc|tumvi [--data-dir D] [--out MD]

``gravity`` (``reports/<dataset>-gravity-vs-gt.md``): how far each sequence's ground-truth vertical sits from the
accelerometer's at its start, beside the tilt error of the attitude form. ``error-budget``
(``reports/<dataset>-error-budget.md``): each sequence's AOE split into heading and tilt, for the raw gyro, the oracle
constant bias and every form, with its seconds at rest.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

REPORTS = {"gravity": ("gravity_markdown", "gravity-vs-gt"), "error-budget": ("error_budget_markdown", "error-budget")}


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.diagnose", description=__doc__.splitlines()[0])
    p.add_argument("report", choices=tuple(REPORTS))
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax import bias, evaluate

    writer, suffix = REPORTS[args.report]
    out = args.out or Path("reports") / f"{args.dataset}-{suffix}.md"
    path = bias.default_config_path(args.dataset)
    label = f"`{path.relative_to(path.parents[2])}`"
    out.write_text(getattr(evaluate, writer)(args.dataset, bias.load_estimator(path), args.data_dir, label))
    print(out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
