"""Is a rest block still throughout? Session 27's screen for the V1_01 shortfall (``reports/rates/v1_01-first-rest``):
at 100 Hz the generic online detector takes the block at 3.5-4.0 s, where the MAV starts to move, for rest. A block
that is still throughout has tenths of a second whose mean gyros agree within their noise, as the identity check
asks of a rest (``identity.SUB_STILL_FACTOR``); a block in which motion begins should not.

For every block the generic online detector (``bias.generic_for_log``, the shipped settings) takes for rest on the
eleven EuRoC sequences at 100, 200 and 400 Hz (``rate_study.at_rate``): its wander, the spread of its five
sub-blocks' mean gyros over their noise (median sub-block spread / sqrt(samples)), max over axes, beside its mean
ground-truth rate (still: under 0.005 rad/s, as ``reports/end_to_end/rest-headroom.py``).

    python reports/generic/rest-block-stationarity.py > reports/generic/rest-block-stationarity.txt   (~1 min)
"""

import numpy as np

from lgc_jax import bias, data, evaluate
from lgc_jax.research import rate_study

PARTS, STILL_RATE = 5, 0.005


def wander(gyro_KxMx3: np.ndarray) -> np.ndarray:
    """``[K]``: the spread of each block's ``PARTS`` sub-block means over their noise, the largest axis's."""
    k, m, _ = gyro_KxMx3.shape
    sub = gyro_KxMx3[:, : m // PARTS * PARTS].reshape(k, PARTS, m // PARTS, 3)
    noise = np.median(sub.std(axis=2), axis=1) / np.sqrt(m // PARTS)
    return (sub.mean(axis=2).std(axis=1) / noise).max(axis=1)


found = []  # (sequence, rate Hz, start s, wander, mean true rate)
for seq in data.load_sequences("euroc", "train") + data.load_sequences("euroc", "test"):
    for factor in (0.5, 1.0, 2.0):
        w = evaluate.evaluation_window(rate_study.at_rate(seq, factor))
        est, measured = bias.generic_for_log(w.t, w.gyro, w.acc, bias.generic_settings())
        config, true_rates = est.online.rest, evaluate.ground_truth_rates(w)
        m, n = config.block, len(true_rates)
        gyro, acc = bias.blocks(w.gyro[:n].astype(np.float64), m), bias.blocks(w.acc[:n].astype(np.float64), m)
        rate = np.linalg.norm(bias.blocks(true_rates, m).mean(axis=1), axis=1)
        scores = wander(gyro)
        for k in np.flatnonzero(np.asarray(bias.rest_blocks(config, gyro, acc, np.zeros(3)))):
            found.append((w.name, measured.rate_hz, k * m / measured.rate_hz, scores[k], rate[k]))

scores, rates = np.array([f[3] for f in found]), np.array([f[4] for f in found])
still = rates < STILL_RATE
print(f"{len(found)} blocks taken for rest, {still.sum()} still by the ground truth (mean rate < {STILL_RATE} rad/s)")
for name, mask in (("still", still), ("moving", ~still)):
    print(f"wander of the {name} blocks, 50 / 90 / 99 / 100th percentile:", np.percentile(scores[mask], [50, 90, 99, 100]).round(2))
print("the moving blocks under the still blocks' 90th percentile:", int((scores[~still] <= np.percentile(scores[still], 90)).sum()))
print("V1_01_easy's first 5 s:")
for name, rate_hz, start, score, rate in found:
    if name == "V1_01_easy" and start < 5:
        print(f"  {rate_hz:.0f} Hz, block at {start:.1f} s: wander {score:.2f}, mean true rate {rate:.4f} rad/s")
