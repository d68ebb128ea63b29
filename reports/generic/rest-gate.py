"""The generic estimator's rest checks (session 21), chosen on the training sequences of EuRoC and TUM-VI at five
rates (100, 120, 200, 300, 400 Hz, ``research.rate_study.at_rate``) and scored on both test splits there:
- online, ``rest_gate``: after the first rest a block that looks at rest must agree with the filter's bias
  within this many innovation spreads (0: any);
- offline, ``offline_rest_agree``: the rest blocks must agree with their median within this (rad/s; 0: any).
Each row: the mean AOE (deg) over the nine training (eight test) sequences and five rates, the mean per rate,
and the four worst (AOE, sequence, rate factor). The online rows (attitude form) are scored with the shipped
offline setting and the reverse.

    python reports/generic/rest-gate.py > reports/generic/rest-gate.txt      (~10 min on two cores)

rest-gate.txt was made at commit 652d16f, before the same session chose the online form's heading_trust (0.1 since):
run again, the online rows take it.
"""

import dataclasses

import jax
import numpy as np

from lgc_jax import bias, data, evaluate
from lgc_jax.research import generic, rate_study

jax.config.update("jax_enable_x64", True)
SCREENS = {"attitude": ("rest_gate", (0.0, 3.0, 5.0, 8.0)), "offline": ("offline_rest_agree", (0.0, 0.005, 0.01, 0.02))}
shipped = bias.generic_settings()


def logs(split: str) -> dict[float, list]:
    seqs = [s for ds in ("euroc", "tumvi") for s in data.load_sequences(ds, split)]
    return {f: [evaluate.evaluation_window(rate_study.at_rate(s, f)) for s in seqs] for f in rate_study.GENERIC_FACTORS.values()}


def row(windows: dict[float, list], form: str, settings: bias.GenericSettings) -> str:
    scores = {f: generic._aoe(w, generic.generic_method(settings, form)) for f, w in windows.items()}
    per_rate = " ".join(f"{f * 200:.0f} Hz {np.mean(list(s.values())):.3f}" for f, s in scores.items())
    worst = sorted(((aoe, name, f) for f, s in scores.items() for name, aoe in s.items()), reverse=True)[:4]
    mean = np.mean([aoe for s in scores.values() for aoe in s.values()])
    return f"mean {mean:.3f} | {per_rate} | worst " + ", ".join(f"{a:.1f} {n} x{f}" for a, n, f in worst)


for split in ("train", "test"):
    windows = logs(split)
    for form, (key, values) in SCREENS.items():
        for value in values if split == "train" else (0.0, getattr(shipped, key)):
            print(f"{split} {form} {key}={value}: {row(windows, form, dataclasses.replace(shipped, **{key: value}))}", flush=True)
