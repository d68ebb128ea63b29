"""How EuRoC's vertical gyro bias moves within a log: the best constant bias (``bias.best_constant_bias``, fitted
to the ground truth) of each 20-s piece of every sequence, its z component, beside the mean gyro over the first
rest (``identity.measure(first=True)``). What a rest-anchored filter cannot know in level flight: the heading a
bias change costs is its integral (1 mrad/s over 150 s: 8.6 deg at the end).

    python reports/generic/vertical-bias-drift.py > reports/generic/vertical-bias-drift.txt
"""

import numpy as np

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
from lgc_jax import bias, data, evaluate, identity  # noqa: E402

PIECE_S = 20.0


def vertical_fit(w, ref, sl: slice) -> float:
    """The z component of the best constant bias of samples ``sl`` of window ``w`` (its ground truth ``ref``)."""
    rots, valid = ref.rots[sl.start : sl.stop + 1], ref.valid[sl.start : sl.stop + 1]
    return float(np.asarray(bias.best_constant_bias(w.gyro[sl].astype(np.float64), np.diff(w.t)[sl], rots, valid))[2])


print(f"| split | sequence | first rest z (mrad/s) | best constant z per {PIECE_S:g} s (mrad/s) | last - first piece | whole log |")
print("| --- | --- | --- | --- | --- | --- |")
for split in ("train", "test"):
    for seq in data.load_sequences("euroc", split):
        w = evaluate.evaluation_window(seq)
        ref, n, step = evaluate.reference(w), len(w.t) - 1, int(round(PIECE_S * w.rate_hz))
        pieces = [vertical_fit(w, ref, slice(i, i + step)) for i in range(0, n - step + 1, step)]
        whole = vertical_fit(w, ref, slice(0, n))
        rest = identity.measure(w.t, w.gyro, w.acc, first=True).bias_at_rest
        rest_z = f"{1e3 * rest[2]:.2f}" if rest else "-"
        print(
            f"| {split} | {w.name} | {rest_z} | {' '.join(f'{1e3 * b:.2f}' for b in pieces)} | "
            f"{1e3 * (pieces[-1] - pieces[0]):+.2f} | {1e3 * whole:.2f} |",
            flush=True,
        )
