"""Session 33: the TUM-VI identity control's three split runs (runs/e2e-tumvi-attitude-residual-control/seed0-2,
trained on rooms 1, 3, 5) followed by the TUM-VI estimator fitted to each (`tuning.fitted_to_network`: the prior
refit on the training rooms, the velocity trust chosen on their validation tails), scored on the test rooms.
Run: python reports/end_to_end/tumvi-control-seeds-split.py"""

import numpy as np

from lgc_jax import bias, data, evaluate, runs
from lgc_jax.research import tuning

ROOT = "runs/e2e-tumvi-attitude-residual-control"
train = [evaluate.evaluation_window(s) for s in data.load_sequences("tumvi", "train")]
test = [evaluate.evaluation_window(s) for s in data.load_sequences("tumvi", "test")]
rows: dict[str, list[float]] = {}
for seed in (0, 1, 2):
    cfg, weights = runs.load_best_weights(f"{ROOT}/seed{seed}")
    net = evaluate.network(cfg.model, weights)
    fitted = tuning.fitted_to_network(cfg, bias.dataset_estimator("tumvi"), net, train)
    print(f"seed {seed}: velocity_std", {form: getattr(fitted, form).velocity_std for form in ("online", "smoother", "attitude")})
    methods = {"alone": net} | {f"+ {form}": evaluate.with_bias(net, fitted, form) for form in ("attitude", "online", "offline")}
    per_room = [evaluate.aoe_of(methods, w) for w in test]
    for name in methods:
        rows.setdefault(name, []).append(float(np.mean([r[name] for r in per_room])))
        print(f"  {name:12s}", " ".join(f"{w.name} {r[name]:.2f}" for w, r in zip(test, per_room)), f"mean {rows[name][-1]:.2f}", flush=True)
print()
for name, means in rows.items():
    print(f"{name:12s} test mean over the 3 seeds {np.mean(means):.2f} +- {np.std(means, ddof=1):.2f} (seeds {', '.join(f'{m:.2f}' for m in means)})")
