"""Write the ablation table of a dataset from the reports that exist (reproduce.json of each recipe, and
results.json of single-model evaluations): ``reports/<dataset>-ablation.md``.

    python -m experiments.ablation --dataset euroc [--reports reports]
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.ablation", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--reports", type=Path, default=Path("reports"))
    args = p.parse_args(argv)
    from lgc_jax.research import reproduce

    root, ds = args.reports, args.dataset
    out = root / f"{ds}-ablation.md"
    out.write_text(reproduce.ablation_markdown(ds, *reproduce.ablation_sources(root, ds)))
    print(out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
