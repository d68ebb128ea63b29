"""Session 33 diagnostic (no setting changed), EuRoC: the LOSO prior-started control networks (seed 0 of six folds)
followed by the EuRoC attitude filter (zero prior: the networks start at their fold prior; no bag) with its velocity_std
as shipped, x 3, or off. AOE (deg) of each held-out sequence. Run: python reports/end_to_end/network-filter-trust-euroc.py"""

import dataclasses
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, evaluate, pretrained

KEEP = Path("reports/end_to_end/loso-euroc-attitude-residual-prior-control")
base = bias.load_estimator("euroc")
zero = dataclasses.replace(base, prior=(0.0, 0.0, 0.0))
att = zero.attitude
zero = dataclasses.replace(zero, attitude_bag=())
variants = {"x1": att, "x3": dataclasses.replace(att, velocity_std=att.velocity_std * 3), "off": dataclasses.replace(att, velocity_std=0.0)}
rows = {}
for name in ["MH_01_easy", "V1_02_medium", "V2_03_difficult", "MH_04_difficult", "V2_02_medium", "V1_01_easy"]:
    seq = data.load_sequences("euroc", [name])[0]
    cfg, weights, _ = pretrained.load(f"{name}-seed0", KEEP)
    net = evaluate.network(cfg.model, weights)
    methods = {"net": net, "raw+att": evaluate.with_bias(evaluate.raw_gyro, base, "attitude")}
    for k, a in variants.items():
        methods[f"net+att {k}"] = evaluate.with_bias(net, dataclasses.replace(zero, attitude=a), "attitude")
    for k, v in evaluate.aoe_of(methods, evaluate.evaluation_window(seq)).items():
        rows.setdefault(k, []).append(v)
    print(name, {k: round(v[-1], 2) for k, v in rows.items()}, flush=True)
for k, v in rows.items():
    print(f"{k:15s}", " ".join(f"{x:5.2f}" for x in v), f"mean {np.mean(v):.2f}")
