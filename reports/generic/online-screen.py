"""A screen of one setting of the generic online estimator (its attitude form) at five rates, as the rest rules of
sessions 21 and 36 were chosen: on the training sequences of EuRoC and TUM-VI at 100, 120, 200, 300 and 400 Hz
(``research.rate_study.at_rate``), each IMU weighed alike, then scored on both test splits. Each row: the mean AOE
(deg) over the nine training (eight test) sequences and five rates, each IMU's mean, the mean per rate, the worst
four (AOE, sequence, rate factor), and every sequence at 100 and 200 Hz.

    python reports/generic/online-screen.py KEY VALUE [VALUE ...] > OUT.txt      (~1.5 min a value on two cores)

KEY a ``GenericSettings`` field, each VALUE read as YAML (``false``, ``2.0``). The outputs (each "not shipped"):
- rest-confirm.txt, ``rest_confirm false true`` (session 36: a rest taken a block late, once the next block rests
  too): made at commit 3a550db, which had ``OnlineConfig.rest_confirm`` (this script was rest-confirm.py there).
  An earlier form that confirmed the first rest too never anchored on V2_01, whose first rests are single blocks
  (200 Hz: 2.23 -> 48.49 deg; training 1.912 -> 4.615).
- rest-spread.txt, ``rest_spread 0.0 1.0 2.0`` (session 36: each rest block trusted as its own spread allows):
  made at commit 2dd48cf, which had ``OnlineConfig.rest_spread``.
So neither runs at a later commit, whose settings have neither field; a new screen names one that exists.
"""

import dataclasses
import sys

import jax
import numpy as np
import yaml

from lgc_jax import bias, data, evaluate
from lgc_jax.research import generic, rate_study

jax.config.update("jax_enable_x64", True)
shipped = bias.generic_settings()


def logs(split: str) -> dict[str, dict[float, list]]:
    return {ds: {f: [evaluate.evaluation_window(rate_study.at_rate(s, f)) for s in data.load_sequences(ds, split)]
                 for f in rate_study.GENERIC_FACTORS.values()} for ds in ("euroc", "tumvi")}


def row(windows: dict[str, dict[float, list]], settings: bias.GenericSettings) -> str:
    method = generic.generic_method(settings, "attitude")
    scores = {ds: {f: generic._aoe(w, method) for f, w in by_rate.items()} for ds, by_rate in windows.items()}
    per_ds = {ds: np.mean([a for s in by_rate.values() for a in s.values()]) for ds, by_rate in scores.items()}
    rates = {f: np.mean([a for by_rate in scores.values() for a in by_rate[f].values()]) for f in rate_study.GENERIC_FACTORS.values()}
    worst = sorted(((a, n, f) for by_rate in scores.values() for f, s in by_rate.items() for n, a in s.items()), reverse=True)[:4]
    each = " ".join(f"{n.split('_')[0] + '_' + n.split('_')[1] if '_' in n else n}@{f * 200:.0f} {a:.2f}"
                    for by_rate in scores.values() for f in (0.5, 1.0) for n, a in by_rate[f].items())
    return (f"each IMU alike {np.mean(list(per_ds.values())):.3f} | " + " ".join(f"{ds} {m:.3f}" for ds, m in per_ds.items())
            + " | " + " ".join(f"{f * 200:.0f} Hz {m:.3f}" for f, m in rates.items())
            + " | worst " + ", ".join(f"{a:.1f} {n} x{f}" for a, n, f in worst) + f"\n    {each}")


key, values = sys.argv[1], [yaml.safe_load(v) for v in sys.argv[2:]]
for split in ("train", "test"):
    windows = logs(split)
    for value in values:
        print(f"{split} {key}={value}: {row(windows, dataclasses.replace(shipped, **{key: value}))}", flush=True)
