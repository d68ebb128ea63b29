"""EuRoC V1_01_easy at 100 and 200 Hz (``rate_study.at_rate``), the generic online attitude form with the gyro
noise each log measures at rest (``identity.measure``) and with given densities: its AOE, the rest blocks the
online filter's detector takes in the first 5 s, and its vertical bias at 10 s (the plain online form's).

    python reports/rates/v1_01-first-rest.py > reports/rates/v1_01-first-rest.txt
"""

import numpy as np

from lgc_jax import bias, data, evaluate
from lgc_jax.research import rate_study

seq = data.load_sequences("euroc", ["V1_01_easy"])[0]
settings = bias.generic_settings()
print("| rate | gyro noise (rad/s/sqrt(Hz)) | rest blocks in the first 5 s (start, s) | vertical bias at 10 s (rad/s) | AOE (deg) |")
print("| --- | --- | --- | --- | --- |")
for rate, factor in (("100 Hz", 0.5), ("200 Hz", 1.0)):
    w = evaluate.evaluation_window(rate_study.at_rate(seq, factor))
    ref, dt = evaluate.reference(w), np.diff(w.t)
    for given in (None, 7.8e-4, 1.2e-3, 1.5e-3):
        est, measured = bias.generic_for_log(w.t, w.gyro, w.acc, settings, gyro_noise=given)
        m = est.online.block
        rest = np.asarray(bias.rest_blocks(est.online.rest, bias.blocks(w.gyro[:-1], m), bias.blocks(w.acc[:-1], m), np.zeros(3)))
        starts = [f"{k * m / measured.rate_hz:.1f}" for k in np.flatnonzero(rest) if k * m < 5 * measured.rate_hz]
        vertical = (w.gyro[:-1] - est.online_rates(w.gyro[:-1], w.acc[:-1], dt))[int(10 * measured.rate_hz), 2]
        aoe = evaluate.score(ref, evaluate.attitude(w, evaluate.with_bias(evaluate.raw_gyro, est, "attitude")(w)))["aoe_deg"]
        noise = f"{est.online.gyro_noise:.2e}" + (" (measured)" if given is None else "")
        print(f"| {rate} | {noise} | {' '.join(starts)} | {vertical:.4f} | {aoe:.2f} |", flush=True)
