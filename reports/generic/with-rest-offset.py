"""What EuRoC's rest offset is worth to the generic estimator: its online (attitude) and offline forms on every
EuRoC sequence, as shipped and with the tuned EuRoC estimator's rest offset (``RestConfig.offset``, the mean gyro
at rest less the flight's best constant, measured on EuRoC's training sequences: ``experiments.rest_offsets``)
taken from every rest measurement. Not a generic setting (the offset is this MAV's, from its ground truth): a
measure of how much of the generic estimator's EuRoC gap it explains.

    python reports/generic/with-rest-offset.py > reports/generic/with-rest-offset.txt
"""

import dataclasses

import numpy as np

from lgc_jax import bias, data, evaluate

OFFSET = bias.load_estimator("euroc").online.rest.offset


def with_offset(estimator: bias.BiasEstimator) -> bias.BiasEstimator:
    shifted = lambda config: dataclasses.replace(config, rest=dataclasses.replace(config.rest, offset=OFFSET))
    return dataclasses.replace(estimator, online=shifted(estimator.online), attitude=shifted(estimator.attitude),
                               offline=shifted(estimator.offline))  # fmt: skip


print(f"rest offset (rad/s): {np.round(OFFSET, 5).tolist()}\n")
print("| split | sequence | online | online, offset | offline | offline, offset |")
print("| --- | --- | --- | --- | --- | --- |")
means = {}
for split in ("train", "test"):
    for seq in data.load_sequences("euroc", split):
        w = evaluate.evaluation_window(seq)
        ref = evaluate.reference(w)
        generic, _ = bias.generic_for_log(w.t, w.gyro, w.acc, bias.generic_settings())
        cells = []
        for form in ("attitude", "offline"):
            for estimator in (generic, with_offset(generic)):
                rates = evaluate.with_bias(evaluate.raw_gyro, estimator, form)(w)
                cells.append(evaluate.score(ref, evaluate.attitude(w, rates))["aoe_deg"])
        means.setdefault(split, []).append(cells)
        print(f"| {split} | {w.name} | " + " | ".join(f"{c:.2f}" for c in cells) + " |", flush=True)
for split, rows in means.items():
    print(f"| {split} | mean | " + " | ".join(f"{c:.2f}" for c in np.mean(rows, axis=0)) + " |")
