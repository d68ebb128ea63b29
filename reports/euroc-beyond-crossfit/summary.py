"""The README's cross-fitting table, from the three crossfit.json that `python -m experiments.cross_fit --dataset
euroc --seeds 9 --full-data --group 3 ...` writes (its --out folder, full-data/, full-data-ensemble/): this folder, or
the one named (`python reports/euroc-beyond-crossfit/summary.py reports/euroc-beyond-crossfit-v8`)."""
import json
import sys
from pathlib import Path

import numpy as np

HERE = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).parent
KINDS = [("fold ensemble (3 networks, each on 4 of 6 sequences)", HERE), ("network trained on all six", HERE / "full-data"),
         ("ensemble of 3 networks trained on all six", HERE / "full-data-ensemble")]
HOW = {"in_sample": "refit in-sample", "out_of_fold": "refit out-of-fold", "searched": "searched out-of-fold"}

lines = ["| model + estimator | form | n | validation, mean (min .. max) | test, per model | test, mean +- std (min .. max) |",
         "| --- | --- | --- | --- | --- | --- |"]
for kind, folder in KINDS:
    result = json.loads((folder / "crossfit.json").read_text())
    for row, stats in result["rows"].items():
        how, form = row.split("+")
        val, avg = np.asarray(result["validation"][row]), stats["average"]
        bold = "**" if how == "out_of_fold" and form == "online" else ""
        lines.append(f"| {kind}, {HOW[how]} | {form} | {len(val)} | {val.mean():.2f} ({val.min():.2f} .. {val.max():.2f}) | "
                     + " / ".join(f"{v:.2f}" for v in avg["per_seed"])
                     + f" | {bold}{avg['mean']:.2f} +- {avg['std']:.2f}{bold} ({avg['min']:.2f} .. {avg['max']:.2f}) |")
(HERE / "summary.md").write_text("\n".join(lines) + "\n")
print("\n".join(lines))
