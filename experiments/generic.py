"""The generic estimator's settings chosen on known IMUs and scored crossed (``lgc_jax.research.generic``).

    python -m experiments.generic [--data-dir D] [--out reports/generic] [--ship] [--grid-from reports/generic/results.json]

Writes OUT/results.md and OUT/results.json; with --ship, the choice on both IMUs to lgc_jax/configs/generic.yaml.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.generic", description=__doc__.splitlines()[0])
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=Path("reports/generic"))
    p.add_argument("--ship", action="store_true", help="write the choice on both IMUs to lgc_jax/configs/generic.yaml")
    p.add_argument("--grid-from", type=Path, default=None, metavar="JSON",
                   help="the first grid's training scores from an earlier results.json, not recomputed, for each mode "
                        "it holds (the staged grids and the test rows are)")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax.research import generic

    result = generic.study(args.data_dir, grid_from=json.loads(args.grid_from.read_text()) if args.grid_from else None)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "results.json").write_text(json.dumps(result, indent=1))
    (args.out / "results.md").write_text(generic.markdown(result))
    if args.ship:
        from lgc_jax import bias, config

        config.dump(bias.GenericSettings(**result["shipped"]), bias.GENERIC_CONFIG, "Generic estimator settings, chosen on the "
                    "EuRoC and TUM-VI training sequences together: `python -m experiments.generic --ship` "
                    "(reports/generic/results.md); rest_gate and offline_rest_agree chosen at five rates "
                    "(reports/generic/rest-gate.txt), offline_gravity_std_rest on the training sequences "
                    "(reports/generic/gravity-at-rest-offline.txt), and kept")
    print((args.out / "results.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
