"""Screens on the training sequences: the shipped settings, each sequence's prior held out (tuning.held_out_priors);
they choose nothing shipped. Run from the repository root: `python reports/bias/screens.py two-pass|composite euroc|tumvi`.

* two-pass (reports/bias/attitude-form.md): the attitude form run twice, the second pass started from what the first
  learned. end_cov: the first pass's final bias and covariance, grown by the bias walk over the log; end_same: its
  final bias with the usual prior covariance; smooth0: the smoothed bias of the first block (the RTS pass with the
  attitude form's settings); iter3: end_cov three times. Each bag member alike, their rates averaged.
* composite (reports/bias/composite.md): each form, and the heading of each bias form turned to the attitude form's
  tilt (bias.with_tilt_of).
"""
import dataclasses
import sys

import numpy as np

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
import jax  # noqa: E402 (after runtime.configure)
import jax.numpy as jnp  # noqa: E402 (after runtime.configure)

from lgc_jax import bias, data, evaluate  # noqa: E402 (after runtime.configure)
from lgc_jax.research import tuning  # noqa: E402 (after runtime.configure)


def two_pass(est, x, acc_Np1, d, r0):
    acc, total = acc_Np1[:-1], float(np.sum(d))
    rows = {"one": [est.rates("attitude", x, acc_Np1, d, r0)], "end_cov": [], "end_same": [], "smooth0": [], "iter3": []}
    with jax.enable_x64(True):
        for c in est.attitude_bag or (est.attitude,):
            first, again = bias.OnlineFilter(c, steer=est.steer), bias.OnlineFilter(dataclasses.replace(c, prior_std=0.0), steer=est.steer)
            prior, prior_cov = est._prior(c.prior_weight)
            core = first.step(first.init(prior, prior_cov, rot0_3x3=r0), x, acc, d)[0].core
            b_end, p_end = np.asarray(core.bias), np.asarray(core.cov[3:6, 3:6])
            walk = c.bias_walk**2 * total * np.eye(3)
            rows["end_cov"].append(again.rates(x, acc, d, b_end, p_end + walk, rot0_3x3=r0))
            rows["end_same"].append(first.rates(x, acc, d, b_end, prior_cov, rot0_3x3=r0))
            smoothed = bias._smooth_blocks(c, first.init(prior, prior_cov).core, *(bias.blocks(np.asarray(v), c.block) for v in (x, acc, d)))[1]
            start_walk = c.bias_walk**2 * c.block * d.mean() * np.eye(3) + 1e-8 * np.eye(3)
            rows["smooth0"].append(again.rates(x, acc, d, np.asarray(smoothed[0]), p_end + start_walk, rot0_3x3=r0))
            b, p = b_end, p_end
            for _ in range(3):
                state, rates = again.step(again.init(b, p + walk, rot0_3x3=r0), x, acc, d)
                b, p = np.asarray(state.core.bias), np.asarray(state.core.cov[3:6, 3:6])
            rows["iter3"].append(rates)
    return {k: np.mean(v, axis=0) for k, v in rows.items()}


def composite(est, x, acc_Np1, d, r0):
    return {f: est.rates(f, x, acc_Np1, d, r0) for f in est.forms}


def main(screen: str, dataset: str) -> None:
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train")]
    priors = tuning.held_out_priors(tuning.training_fits(evaluate.raw_gyro, windows), True)
    shipped, scores = bias.load_estimator(dataset), {}
    for w, prior in zip(windows, priors):
        est, x, d, r0 = dataclasses.replace(shipped, **prior), evaluate.raw_gyro(w), np.diff(w.t), evaluate.start_attitude(w)
        rates = {"two-pass": two_pass, "composite": composite}[screen](est, x, w.acc, d, r0)
        rots = {k: evaluate.attitude(w, r) for k, r in rates.items()}
        if screen == "composite":
            for f in bias.BIAS_FORMS:
                turned = bias.with_tilt_of(jnp.asarray(rots[f]), jnp.asarray(rots["attitude"]))
                rots[f"{f} heading + attitude tilt"] = np.asarray(turned)
        ref = evaluate.reference(w)
        for k, r in rots.items():
            scores.setdefault(k, []).append(evaluate.score(ref, r)["aoe_deg"])
    print(dataset, [w.name for w in windows])
    for k, v in scores.items():
        print(f"{k:32s}", " ".join(f"{a:.3f}" for a in v), f"mean {np.mean(v):.3f}")


if __name__ == "__main__":
    main(*sys.argv[1:3])
