"""Choose the gains of the classical baselines (lgc_jax/baselines.py) on each dataset's training sequences.

    python -m experiments.tune_baselines [--datasets euroc tumvi] [--baselines fusion_offset mahony_bias]
        [--data-dir D] [--out reports/baselines]

writes OUT/gains.json (every grid point's AOE per training sequence) and OUT/gains.md; copy the chosen gains
into lgc_jax.baselines.GAINS (a test checks that they agree).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    from lgc_jax import baselines

    p = argparse.ArgumentParser(prog="python -m experiments.tune_baselines", description=__doc__.splitlines()[0])
    p.add_argument("--datasets", nargs="+", default=["euroc", "tumvi"], choices=("euroc", "tumvi"))
    p.add_argument("--baselines", nargs="+", default=list(baselines.BASELINES), choices=list(baselines.BASELINES))
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding <dataset>/<sequence>.npz")
    p.add_argument("--out", type=Path, default=Path("reports/baselines"), help="output folder")
    args = p.parse_args(argv)
    from lgc_jax import data, runtime

    runtime.configure(devices=1, x64=True)
    try:
        searches = {name: {} for name in args.baselines}
        for dataset in args.datasets:
            train = data.load_sequences(dataset, "train", args.data_dir)
            for name in args.baselines:
                print(f"{name} on the {dataset} training split")
                searches[name][dataset] = baselines.grid_search(name, train)
    except (data.DataError, data.DataNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "gains.json").write_text(json.dumps(searches, indent=1))
    (args.out / "gains.md").write_text(baselines.gains_markdown(searches))
    print(json.dumps(baselines.tuned(searches), indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
