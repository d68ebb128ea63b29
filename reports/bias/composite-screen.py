"""Screen (reports/bias/composite.md): the heading of one form with the tilt of the attitude filter, on the training
sequences with the shipped settings and held-out priors. Run from the repository root:
`python reports/bias/composite-screen.py euroc|tumvi`."""
import sys, numpy as np
from lgc_jax import runtime
runtime.configure(devices=1, x64=True)
import jax, jax.numpy as jnp, dataclasses
from lgc_jax import bias, tuning, evaluate, data, so3

def combine(rots_head, rots_tilt):
    # body-frame rotation c taking rots_head's vertical to rots_tilt's: R = R_head exp(c)
    c = jax.vmap(bias._tilt_rotation)(jnp.asarray(rots_head[:, 2]), jnp.asarray(rots_tilt[:, 2]))
    return np.asarray(jnp.asarray(rots_head) @ so3.exp(c))

ds, split = sys.argv[1], sys.argv[2] if len(sys.argv) > 2 else "train"
windows = [evaluate.evaluation_window(s) for s in data.load_sequences(ds, "train")]
fits = tuning.training_fits(evaluate.raw_gyro, windows)
priors = tuning.held_out_priors(fits, True)
est0 = tuning.load_estimator(ds)
rows = {}
for w, pr in zip(windows, priors):
    est = dataclasses.replace(est0, **pr)
    x, d, r0 = evaluate.raw_gyro(w), np.diff(w.t), evaluate.start_attitude(w)
    ref = evaluate.reference(w)
    rots = {f: evaluate.attitude(w, est.rates(f, x, w.acc, d, r0)) for f in est.forms}
    for f in bias.BIAS_FORMS:
        rots[f"{f} heading + attitude tilt"] = combine(rots[f], rots["attitude"])
    for k, r in rots.items():
        p = evaluate.error_parts(ref, r)
        rows.setdefault(k, []).append(p["aoe_deg"])
print(ds, [w.name for w in windows])
for k, v in rows.items():
    print(f"{k:32s}", " ".join(f"{a:.3f}" for a in v), f"mean {np.mean(v):.3f}")
