"""Does anything the IMU shows predict how EuRoC's gyro bias moves within a log? The best constant bias
(``bias.best_constant_bias``, fitted to the ground truth) of each 10-s piece of every sequence, less the whole
log's, regressed on each piece's features, leaving one sequence out: its mean true rate (a scale factor or a
misalignment would move the fitted bias with it: what ``A w + b`` learns), the accelerometer's and the gyro's
high-frequency spread (the rotors' vibration), the mean specific force (g-sensitivity), its norm, and the time
since the start (warm-up). Features and bias are taken less their sequence's mean (the whole log's constant is
what a filter's rests and prior already give). R^2 <= 0: the feature predicts nothing on a sequence it was not
fitted on.

    python reports/generic/in-flight-bias-features.py > reports/generic/in-flight-bias-features.txt
"""

import numpy as np

from lgc_jax import runtime

runtime.configure(devices=1, x64=True)
from lgc_jax import bias, data, evaluate  # noqa: E402

PIECE_S = 10.0


def second_difference_spread(x_Nx3) -> np.ndarray:
    """``[3]`` the per-sample spread of a white noise in ``x`` (a smooth motion cancels, vibration does not)."""
    return (x_Nx3[2:] - 2 * x_Nx3[1:-1] + x_Nx3[:-2]).std(axis=0) / np.sqrt(6.0)


def pieces(seq):
    """``(the pieces' bias less the whole log's [P, 3] mrad/s, their features {name: [P, F]})``."""
    w = evaluate.evaluation_window(seq)
    ref, n, step = evaluate.reference(w), len(w.t) - 1, int(round(PIECE_S * w.rate_hz))
    gyro, acc, dt, rate = w.gyro.astype(np.float64), w.acc.astype(np.float64), np.diff(w.t), evaluate.ground_truth_rates(w)

    def fit(sl):
        return np.asarray(bias.best_constant_bias(gyro[sl], dt[sl], ref.rots[sl.start : sl.stop + 1], ref.valid[sl.start : sl.stop + 1]))

    whole = fit(slice(0, n))
    cuts = [slice(i, i + step) for i in range(0, n - step + 1, step)]
    offsets = np.array([1e3 * (fit(sl) - whole) for sl in cuts])
    features = {
        "mean true rate": [rate[sl].mean(axis=0) for sl in cuts],
        "accelerometer vibration": [second_difference_spread(acc[sl]) for sl in cuts],
        "gyro vibration": [second_difference_spread(gyro[sl]) for sl in cuts],
        "mean specific force": [acc[sl].mean(axis=0) for sl in cuts],
        "specific force norm": [[np.linalg.norm(acc[sl], axis=1).mean()] for sl in cuts],
        "time since the start": [[sl.start * w.rate_hz**-1] for sl in cuts],
    }
    return w.name, offsets, {k: np.asarray(v, np.float64) for k, v in features.items()}


def loso_r2(y_P, x_PxF, names_P) -> float:
    """R^2 of a linear fit of ``y`` on ``x`` (both less their sequence's mean), each sequence predicted by the
    fit on the others."""
    x = x_PxF.copy()
    y = y_P.copy()
    for name in set(names_P):
        m = names_P == name
        x[m] -= x[m].mean(axis=0)
        y[m] -= y[m].mean()
    predicted = np.zeros_like(y)
    for name in set(names_P):
        m = names_P == name
        coef, *_ = np.linalg.lstsq(x[~m], y[~m], rcond=None)
        predicted[m] = x[m] @ coef
    return float(1.0 - ((y - predicted) ** 2).sum() / (y**2).sum())


results = [pieces(seq) for split in ("train", "test") for seq in data.load_sequences("euroc", split)]
names = np.concatenate([[name] * len(offsets) for name, offsets, _ in results])
offsets = np.concatenate([o for _, o, _ in results])
features = {k: np.concatenate([f[k] for _, _, f in results]) for k in results[0][2]}
features["all of them"] = np.concatenate(list(features.values()), axis=1)
print(f"EuRoC, {len(results)} sequences, {len(offsets)} pieces of {PIECE_S:g} s; the pieces' bias less the whole log's, "
      f"std x / y / z: {' / '.join(f'{s:.2f}' for s in offsets.std(axis=0))} mrad/s\n")
print("| feature (less its sequence's mean) | LOSO R^2, x | y | z |")
print("| --- | --- | --- | --- |")
for name, x in features.items():
    print(f"| {name} | " + " | ".join(f"{loso_r2(offsets[:, axis], x, names):+.2f}" for axis in range(3)) + " |", flush=True)
