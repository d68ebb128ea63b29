"""The composite's nested score (reports/bias/composite.md): each training sequence scored with the composite of
the attitude form and the smoother that the shipped searches choose on the other training sequences (the folds of
each search, tuning.fold_choices), and its prior from them; the two forms' own nested scores beside it. Run from
the repository root: `python reports/bias/composite-nested.py euroc|tumvi` (writes reports/bias/<dataset>-nested-composite.json)."""
import dataclasses
import json
import sys
from pathlib import Path

import numpy as np

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
from lgc_jax import bias, data, evaluate  # noqa: E402 (after runtime.configure)
from lgc_jax.research import tuning  # noqa: E402 (after runtime.configure)

ds = sys.argv[1]
S3 = ("prior_std", "bias_walk", "gravity_std")
S5 = S3 + ("velocity_std", "velocity_time")
if ds == "euroc":
    att = (tuning.Search(forms=("attitude",), settings=S5, rest_offset=True, acc_bias_after=True), bias.load_estimator("reports/bias/euroc-v9-start-attitude.yaml"))
    smo = (tuning.Search(forms=("smoother",), settings=S5, rest_offset=True), tuning.DEFAULTS)
else:
    att = (tuning.Search(forms=("attitude",), settings=S3), bias.load_estimator("reports/bias/tumvi-v9.1-start-tilt.yaml"))
    smo = (tuning.Search(forms=("smoother",)), tuning.DEFAULTS)
windows = [evaluate.evaluation_window(s) for s in data.load_sequences(ds, "train")]
fits = tuning.training_fits(evaluate.raw_gyro, windows)
priors = tuning.held_out_priors(fits, True)
inputs = [np.asarray(evaluate.raw_gyro(w), np.float64) for w in windows]
input_of = tuning.lookup(windows, inputs)
folds_att = tuning.fold_choices(input_of, windows, fits, True, *att)
print("attitude folds done", flush=True)
folds_smo = tuning.fold_choices(input_of, windows, fits, True, *smo)
print("smoother folds done", flush=True)
scores = {"attitude": {}, "smoother": {}, "composite": {}}
for i, w in enumerate(windows):
    est = dataclasses.replace(folds_att[i], smoother=folds_smo[i].smoother, composite=True, **priors[i])
    d, r0 = np.diff(w.t), evaluate.start_attitude(w)
    for form, by_window in scores.items():
        by_window[w.name] = tuning.mean_aoe([w], [est.rates(form, inputs[i], w.acc, d, r0)])
    print(w.name, {k: round(v[w.name], 3) for k, v in scores.items()}, flush=True)
for k, v in scores.items():
    print(f"{k:10s}", " ".join(f"{a:.2f}" for a in v.values()), f"mean {np.mean(list(v.values())):.3f}")
Path(f"reports/bias/{ds}-nested-composite.json").write_text(json.dumps(scores, indent=1))
