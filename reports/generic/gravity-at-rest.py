"""A screen (session 35, docs/accuracy.md): the generic offline fit trusting gravity more where the log rests, since a
rest holds the bias's vertical part, which gravity cannot see: the fit refitted, where the log rests, with a tighter
gravity (``GenericSettings.offline_gravity_std_rest``, ``OfflineConfig.gravity_std_rest``). Session 19 found a
tight gravity good for EuRoC's offline fit (its logs rest) and bad for TUM-VI (its rooms never rest: the prior and
gravity alone hold the vertical bias). A hand-held IMU that starts at rest (issue #27's third IMU) is both: TUM-VI's
rooms with a synthetic rest put before their first sample stand in for it (the gyro its best constant bias plus
white noise at TUM-VI's datasheet density, the accelerometer gravity at the first attitude plus noise, the ground
truth still: ``research.generic.with_rest_before``).

Run from the repository root: python reports/generic/gravity-at-rest.py euroc|tumvi > OUT.txt
(gravity-at-rest-offline.txt holds both datasets, EuRoC first). The same screen of the online attitude form's gravity
after its first rest (``OnlineConfig.gravity_std_rest``, not adopted) was this script at commit 180ea5d, which had
that setting: ``python reports/generic/gravity-at-rest.py online euroc|tumvi`` there (gravity-at-rest-online.txt).
"""

import dataclasses
import sys

import numpy as np

from lgc_jax import bias, data, evaluate
from lgc_jax.research import generic

VALUES = (0.0, 0.01, 0.02, 0.03, 0.05)  # rad: offline_gravity_std_rest; 0: one pass
REST_S = (2.0, 10.0)


def main():
    dataset = sys.argv[1]
    settings = bias.generic_settings()
    rng = np.random.default_rng(0)
    groups = {split: [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, split)] for split in ("train", "test")}
    if dataset == "tumvi":
        groups |= {f"{split}+rest{s:g}s": [evaluate.evaluation_window(generic.with_rest_before(w, s, rng)) for w in groups[split]]
                   for s in REST_S for split in ("train", "test")}  # fmt: skip
    print(f"generic offline AOE (deg), gravity_std_rest in {VALUES} (0: one pass, as shipped before this screen)")
    for group, windows in groups.items():
        rows = {v: generic._aoe(windows, generic.generic_method(dataclasses.replace(settings, offline_gravity_std_rest=v), "offline"))
                for v in VALUES}  # fmt: skip
        for w in windows:
            print(f"{dataset} {group} {w.name:22s} " + " ".join(f"{rows[v][w.name]:7.3f}" for v in VALUES), flush=True)
        print(f"{dataset} {group} {'mean':22s} " + " ".join(f"{np.mean(list(rows[v].values())):7.3f}" for v in VALUES), flush=True)


if __name__ == "__main__":
    main()
