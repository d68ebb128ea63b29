"""Session 34 fairness check: the LOSO comparison gave each network's estimator the velocity trust chosen on the
validation tails (`tuning.refit_to_network`) but the raw gyro's only its prior refit (`loso.estimator_scores`).
Here the raw gyro gets the very same fit, per fold: its prior refit on the other sequences, then the factor on
each form's velocity std chosen on their tails. AOE (deg) of each held-out sequence, before and after.
Run: python reports/end_to_end/raw-velocity-trust.py tumvi|euroc [all|train] (train: the training sequences' folds)"""

import sys

import numpy as np

from lgc_jax import bias, config, data, evaluate
from lgc_jax.research import loso, tuning

dataset, split = sys.argv[1], (sys.argv[2:] or ["all"])[0]
# Where the tails begin: as for the kept LOSO networks this is compared with (a run of each, its config).
KEPT = {"tumvi": "reports/loso-residual-control/room1-seed0",
        "euroc": "reports/end_to_end/loso-euroc-attitude-residual-prior-control/MH_01_easy-seed0"}
recipe = config.load(config.ExperimentConfig, f"{KEPT[dataset]}/config.yaml")
fold_list = loso.folds(dataset, split)
windows = {s.name: evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "all")}
base = bias.dataset_estimator(dataset)
rows: dict[str, list[float]] = {}
for fold in fold_list:
    others = [windows[n] for n in fold.others]
    refit = tuning.refit_prior(base, evaluate.raw_gyro, others)
    trusted = tuning.refit_to_network(base, evaluate.raw_gyro, others, recipe.data.val_start)
    factors = {f: round(getattr(trusted, f).velocity_std / getattr(refit, f).velocity_std, 2)
               for f in base.forms if getattr(getattr(refit, f, None), "velocity_std", 0.0)}
    methods = {}
    for name, est in (("prior refit", refit), ("prior refit + velocity trust", trusted)):
        methods |= {f"raw+{form}, {name}": evaluate.with_bias(evaluate.raw_gyro, est, form) for form in ("attitude", "online")}
    for name, aoe in evaluate.aoe_of(methods, windows[fold.held_out]).items():
        rows.setdefault(name, []).append(aoe)
    print(fold.held_out, "factors", factors, {k: round(v[-1], 2) for k, v in rows.items()}, flush=True)
print()
print("held out: " + " ".join(f.held_out for f in fold_list))
for name, values in rows.items():
    print(f"{name:45s} " + " ".join(f"{v:5.2f}" for v in values) + f"   mean {np.mean(values):.2f} +- {np.std(values, ddof=1):.2f}")
