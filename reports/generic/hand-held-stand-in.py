"""Issue #27's third IMU, as far as the project can stand in for it (session 36; no setting changed): a hand-held
MEMS IMU whose trials start at rest, at a rate that is neither 100 nor 200 Hz. TUM-VI's six rooms (a hand-held
camera's BMI160, which never rests) with a synthetic rest before their first sample (``research.generic.
with_rest_before``: 2 s or 10 s, the gyro the room's best constant bias plus white noise at the datasheet density,
the accelerometer gravity at the first attitude), at 120, 200 and 300 Hz (``research.rate_study.at_rate``), each
started from its ground-truth attitude. Rows: the generic estimator online (the attitude form, ``lgc-jax correct
LOG --bias attitude``) and offline (the default), VQF online and offline with its defaults, the gyro less its mean
over the first rest and over the first 2 s (the trivial fix), the raw gyro. AOE (deg), each room and the mean, and
the generic rows over VQF's (issue #27's goal: <= 0.8).

The rest is cleaner than a real one (white noise at the datasheet's floor, the bias exactly the room's best
constant): the first-rest rows are near their best, which is the comparison the issue's 10 % rule makes.

    python reports/generic/hand-held-stand-in.py > reports/generic/hand-held-stand-in.txt      (~6 min on two cores)
"""

import jax
import numpy as np

from lgc_jax import baselines, bias, data, evaluate
from lgc_jax.research import generic, rate_study

jax.config.update("jax_enable_x64", True)
RATES = {"120 Hz": 0.6, "200 Hz": 1.0, "300 Hz": 1.5}
REST_S = (2.0, 10.0)
settings = bias.generic_settings()
METHODS = {"generic online": generic.generic_method(settings, "attitude"), "generic offline": generic.generic_method(settings, "offline"),
           "vqf online": baselines.method("vqf"), "vqf offline": baselines.method("vqf_offline"), "first rest": evaluate.first_rest,
           "first 2 s": evaluate.static_bias, "raw": evaluate.raw_gyro}  # fmt: skip

rooms = [evaluate.evaluation_window(s) for split in ("train", "test") for s in data.load_sequences("tumvi", split)]
rng = np.random.default_rng(0)
for seconds in REST_S:
    rested = [generic.with_rest_before(w, seconds, rng) for w in rooms]
    for rate, factor in RATES.items():
        windows = [evaluate.evaluation_window(rate_study.at_rate(w, factor)) for w in rested]
        scores = {row: generic._aoe(windows, method) for row, method in METHODS.items()}
        means = {row: np.mean(list(s.values())) for row, s in scores.items()}
        print(f"## rest {seconds:g} s before each room, {rate}")
        print(f"{'row':16s} " + " ".join(f"{w.name.split('+')[0]:>7s}" for w in windows) + "    mean")
        for row, s in scores.items():
            print(f"{row:16s} " + " ".join(f"{s[w.name]:7.3f}" for w in windows) + f" {means[row]:7.3f}")
        print(f"generic online / vqf online {means['generic online'] / means['vqf online']:.2f}, generic offline / vqf offline "
              f"{means['generic offline'] / means['vqf offline']:.2f}; generic online / first rest: worst room "
              f"{max(scores['generic online'][n] / scores['first rest'][n] for n in scores['raw']):.2f}\n", flush=True)
