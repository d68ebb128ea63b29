"""Issue #29's rest-probability candidate, bounded before it is built: how well the shipped estimators' rest
detectors (``bias.rest_blocks``, each form's blocks and bounds) already find the blocks that the ground truth
says are still, on the training sequences. A network that outputs a rest probability can only gain where they
miss a still block or take a moving one.

Beside the counts, the vertical gyro of the found and of the missed still blocks less the log's best constant bias
(``bias.best_constant_bias``, fitted to its ground truth): what they would teach a rest update about the flight.

A block is still by its ground truth when its mean rate is under 0.005 rad/s (0.3 deg/s) and its speed under
0.02 m/s throughout; the detectors see the raw gyro and accelerometer (the EuRoC detector's bias the prior's).

    python reports/end_to_end/rest-headroom.py > reports/end_to_end/rest-headroom.txt
"""

import numpy as np

from lgc_jax import bias, data, evaluate

STILL_RATE, STILL_SPEED = 0.005, 0.02  # rad/s, m/s


def vertical(gyro_KxMx3, mask_K, constant_3) -> str:
    """The mean vertical gyro of the blocks ``mask_K`` less the best constant's, in mrad/s."""
    return f"{1e3 * (gyro_KxMx3[mask_K, :, 2].mean() - constant_3[2]):+.2f}" if mask_K.any() else "-"


print(
    "| dataset | sequence | detector | still blocks (ground truth) | found | missed | moving taken for rest (max rate rad/s) "
    "| z of found / missed less the best constant (mrad/s) |"
)
print("| --- | --- | --- | --- | --- | --- | --- | --- |")
for dataset in ("euroc", "tumvi"):
    tuned = bias.load_estimator(dataset)
    for seq in data.load_sequences(dataset, "train"):
        w = evaluate.evaluation_window(seq)
        gt_rates, ref = evaluate.ground_truth_rates(w), evaluate.reference(w)
        constant = np.asarray(bias.best_constant_bias(w.gyro[:-1].astype(np.float64), np.diff(w.t), ref.rots, ref.valid))
        generic, _ = bias.generic_for_log(w.t, w.gyro, w.acc, bias.generic_settings())
        for name, config, expected in (("tuned", tuned.online.rest, np.asarray(tuned.prior)),
                                       ("generic", generic.online.rest, np.zeros(3))):  # fmt: skip
            m, n = config.block, len(gt_rates)
            gyro, acc = bias.blocks(w.gyro[:n].astype(np.float64), m), bias.blocks(w.acc[:n].astype(np.float64), m)
            rate = np.linalg.norm(bias.blocks(gt_rates, m).mean(axis=1), axis=1)
            speed = np.linalg.norm(bias.blocks(w.v_gt[:n].astype(np.float64), m), axis=2).max(axis=1)
            valid = bias.blocks(w.gt_valid[:n, None].astype(float), m).min(axis=(1, 2)) > 0
            still = valid & (rate < STILL_RATE) & (speed < STILL_SPEED)
            found = np.asarray(bias.rest_blocks(config, gyro, acc, expected))
            wrong = found & valid & ~still
            worst = f" ({rate[wrong].max():.3f})" if wrong.any() else ""
            print(
                f"| {dataset} | {w.name} | {name} | {still.sum()} | {(found & still).sum()} | {(still & ~found).sum()} | "
                f"{wrong.sum()}{worst} | {vertical(gyro, found & still, constant)} / {vertical(gyro, still & ~found, constant)} |",
                flush=True,
            )
