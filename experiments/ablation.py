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
    from lgc_jax import reproduce

    root, ds = args.reports, args.dataset
    # The faithful recipe, the beyond recipe, then the beyond recipe with one switch changed (reproduce --change).
    reports = [path for path in (root / ds / "reproduce.json", root / f"{ds}-beyond" / "reproduce.json") if path.exists()]
    reports += sorted(root.glob(f"{ds}-beyond-*/reproduce.json"))
    singles = [
        (root / f"{ds}-faithful-bias" / "results.json", "faithful network", [f"lgc_net+{f}" for f in reproduce.FORMS]),
        (root / f"{ds}-shipped" / "results.json", f"shipped {ds} (its own estimator)", [f"lgc_net+{f}" for f in reproduce.FORMS]),
        (root / f"{ds}-validation-top5" / "results.json", "5 runs of lowest validation figure (ensemble_by_validation)",
         [f"ensemble+{f}" for f in reproduce.FORMS]),
        (root / "baselines" / ds / "results.json", "classical", ["fusion_offset", "mahony_bias"]),
    ]
    results = [entry for entry in singles if entry[0].exists()]
    out = root / f"{ds}-ablation.md"
    out.write_text(reproduce.ablation_markdown(ds, reports, results))
    print(out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
