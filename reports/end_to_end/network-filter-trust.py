"""Session 33 diagnostic (no setting changed): TUM-VI's LOSO control networks (`reports/loso-residual-control`,
seed 0 of each fold) followed by the TUM-VI attitude filter as it follows the raw gyro (its prior as shipped),
with its gyro noise scaled down (the network's rates trusted more) or its gravity and velocity updates weakened:
does a filter told the network's rates are better stop undoing them? AOE (deg) of each held-out room.
Run: python reports/end_to_end/network-filter-trust.py"""

import dataclasses
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, evaluate, pretrained

KEEP = Path("reports/loso-residual-control")
base = bias.load_estimator("tumvi")
variants = {
    "as shipped": base.attitude,
    "gyro_noise x 0.5": dataclasses.replace(base.attitude, gyro_noise=base.attitude.gyro_noise * 0.5),
    "gyro_noise x 0.25": dataclasses.replace(base.attitude, gyro_noise=base.attitude.gyro_noise * 0.25),
    "gravity_std x 2": dataclasses.replace(base.attitude, gravity_std=base.attitude.gravity_std * 2),
    "velocity_std x 3": dataclasses.replace(base.attitude, velocity_std=base.attitude.velocity_std * 3),
    "velocity off": dataclasses.replace(base.attitude, velocity_std=0.0),
}
rows: dict[str, list[float]] = {}
for seq in data.load_sequences("tumvi", "all"):
    cfg, weights, _ = pretrained.load(f"{seq.name}-seed0", KEEP)
    net = evaluate.network(cfg.model, weights)
    methods = {"network alone": net, "raw + attitude": evaluate.with_bias(evaluate.raw_gyro, base, "attitude")}
    for name, att in variants.items():
        methods[f"network + attitude, {name}"] = evaluate.with_bias(net, dataclasses.replace(base, attitude=att), "attitude")
    window = evaluate.evaluation_window(seq)
    for name, aoe in evaluate.aoe_of(methods, window).items():
        rows.setdefault(name, []).append(aoe)
    print(seq.name, {k: round(v[-1], 2) for k, v in rows.items()}, flush=True)
print()
for name, values in rows.items():
    print(f"{name:45s} " + " ".join(f"{v:5.2f}" for v in values) + f"   mean {np.mean(values):.2f}")
