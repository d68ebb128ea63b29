"""The mean output of the three TUM-VI residual seeds (a seed ensemble, ``evaluate.ensemble``), alone and followed
by the filter they were trained through: validation tails (what would choose) and test split (session 29).

    python reports/end_to_end/residual-ensemble.py > reports/end_to_end/residual-ensemble.txt

Needs the runs of ``python -m experiments.end_to_end --dataset tumvi --residual`` under runs/.
"""

from pathlib import Path

import numpy as np

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
from lgc_jax import data, evaluate, runs, train  # noqa: E402
from lgc_jax.config import ExperimentConfig  # noqa: E402

ROOT = Path("runs/e2e-tumvi-attitude-residual")
loaded = [runs.load_best_weights(ROOT / f"seed{s}") for s in (0, 1, 2)]
members = [evaluate.network(cfg.model, weights) for cfg, weights in loaded]
through = train.through_estimator(loaded[0][0].loss)
pipelines = {"ensemble": evaluate.ensemble(members)}
pipelines["ensemble+attitude"] = evaluate.with_bias(pipelines["ensemble"], through, "attitude")
pipelines["ensemble+offline"] = evaluate.with_bias(pipelines["ensemble"], through, "offline")
start = ExperimentConfig().data.val_start
splits = {"validation tails": [evaluate.evaluation_window(s.slice(start, s.n)) for s in data.load_sequences("tumvi", "train")],
          "test": [evaluate.evaluation_window(s) for s in data.load_sequences("tumvi", "test")]}
for split, windows in splits.items():
    aoe = {w.name: evaluate.aoe_of(pipelines, w) for w in windows}
    for row in pipelines:
        per = {name: a[row] for name, a in aoe.items()}
        print(f"{split:16s} {row:18s} " + "  ".join(f"{n} {v:.2f}" for n, v in per.items()) + f"  mean {np.mean(list(per.values())):.2f}")
