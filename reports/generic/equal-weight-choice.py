"""The generic offline fit's grid point chosen with each IMU weighed alike (the mean of EuRoC's training mean and
TUM-VI's) against the pooled mean of the nine training sequences that chose it, from the training scores the grid
runs recorded: the shipped fit's (commit f55b22c) and the reverted rest-start fit's (commit aa71d04). No new run.

    python reports/generic/equal-weight-choice.py > reports/generic/equal-weight-choice.txt
"""

import json
import subprocess

import numpy as np

for ref, what in [("f55b22c", "shipped fit"), ("aa71d04", "rest-start fit (reverted)")]:
    recorded = json.loads(subprocess.check_output(["git", "show", f"{ref}:reports/generic/results.json"]))
    rows = []
    for point, scores in recorded["train"]["offline"]:
        euroc = np.mean([v for k, v in scores.items() if not k.startswith("room")])
        tumvi = np.mean([v for k, v in scores.items() if k.startswith("room")])
        rows.append({"equal": (euroc + tumvi) / 2, "pooled": np.mean(list(scores.values())), "euroc": euroc, "tumvi": tumvi, "point": point})
    print(f"{what} ({ref}), {len(rows)} grid points, training AOE (deg):")
    for key in ("equal", "pooled"):
        best = min(rows, key=lambda r: r[key])
        print(f"  chosen by the {key} mean: {best['point']}  equal {best['equal']:.3f}  pooled {best['pooled']:.3f}"
              f"  EuRoC {best['euroc']:.3f}  TUM-VI {best['tumvi']:.3f}")
