"""What another sample rate costs: EuRoC test sequences decimated to 100 Hz and upsampled to 400 Hz, scored
with and without resampling to the weights' rate (``lgc_jax.resample``), beside the raw gyro at that rate.

    table = study(model_config, weights, trained_hz, seqs)     # rate -> method -> sequence -> AOE (deg)

The 100 Hz log keeps every other sample (anti-aliased at 45 Hz first), its ground truth is the original at
those samples; the 400 Hz log adds a sample between every two (band-limited interpolation), its ground truth
interpolated there (linear position, slerp attitude). The AOE is ``lgc_jax.evaluate``'s, at the log's rate.
"""

from __future__ import annotations

import dataclasses
import typing

import numpy as np

from lgc_jax import evaluate, resample, stream
from lgc_jax.data import Sequence
from lgc_jax.data.readers import slerp
from lgc_jax.runs import Weights

FACTORS = {"100 Hz": 0.5, "200 Hz": 1.0, "400 Hz": 2.0}  # the study's rates, as factors of the data's
METHODS = {
    "raw": "the raw gyro at that rate",
    "lgc_net": "the network on the log as it is (--no-resample)",
    "lgc_net_resampled": "the network at its own rate, the correction brought back (--resample)",
}


def at_rate(seq: Sequence, factor: float) -> Sequence:
    """``seq`` decimated (``factor`` 1/k) or upsampled (``factor`` k) by an integer, ground truth included."""
    if factor == 1:
        return seq
    if factor < 1:
        step = round(1 / factor)
        keep = np.arange(0, seq.n, step)
        t, q, p, v, valid = seq.t[keep], seq.q_gt_wxyz[keep], seq.p_gt[keep], seq.v_gt[keep], seq.gt_valid[keep]
        cutoff = resample.CUTOFF * seq.rate_hz / step
    else:
        pos = np.arange((seq.n - 1) * round(factor) + 1) / round(factor)  # fractional index of every new sample
        i = np.minimum(pos.astype(int), seq.n - 2)
        s = pos - i
        lerp = lambda a: a[i] + s[:, None] * (a[i + 1] - a[i])
        t = seq.t[i] + s * (seq.t[i + 1] - seq.t[i])
        q = slerp(seq.q_gt_wxyz[i].astype(np.float64), seq.q_gt_wxyz[i + 1].astype(np.float64), s)
        p, v, valid = lerp(seq.p_gt), lerp(seq.v_gt), seq.gt_valid[i] & seq.gt_valid[i + 1]
        cutoff = resample.CUTOFF * seq.rate_hz
    imu = resample.band_limited(seq.t, seq.imu, t, cutoff).astype(np.float32)
    f32 = lambda a: np.asarray(a, np.float32)
    return dataclasses.replace(
        seq, t=t, gyro=imu[:, :3], acc=imu[:, 3:], q_gt_wxyz=f32(q), p_gt=f32(p), v_gt=f32(v), gt_valid=valid
    )


def methods(model_config, weights: Weights, trained_hz: float) -> dict[str, evaluate.Method]:
    def rates_of(imu_Mx6):
        return np.asarray(stream.batch_rates(model_config, weights.params, weights.model_state, imu_Mx6), np.float64)

    def resampled(seq: Sequence) -> np.ndarray:
        return resample.corrected_at_rate(rates_of, seq.t[:-1], seq.imu[:-1], trained_hz)

    return {"raw": evaluate.raw_gyro, "lgc_net": evaluate.network(model_config, weights), "lgc_net_resampled": resampled}


def study(model_config, weights: Weights, trained_hz: float, seqs: typing.Sequence[Sequence], log=print) -> dict:
    """rate -> method -> sequence (and "average") -> AOE in degrees."""
    table = {}
    for rate, factor in FACTORS.items():
        log(f"{rate}: {len(seqs)} sequences")
        results = evaluate.evaluate(methods(model_config, weights, trained_hz), [at_rate(s, factor) for s in seqs])
        summary = evaluate.summary(results, "")
        table[rate] = {m: {seq: v["aoe_deg"] for seq, v in summary[m].items()} for m in METHODS}
    return table


def markdown(table: dict, weights_name: str) -> str:
    rates = list(table)
    seqs = list(table[rates[0]]["raw"])
    lines = [f"# AOE (deg) at other sample rates, shipped weights {weights_name!r} (trained at 200 Hz)", ""]
    lines += [f"- `{m}`: {what}" for m, what in METHODS.items()]
    header = ["rate", "method"] + seqs
    lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for r in rates:
        for m in METHODS:
            lines.append("| " + " | ".join([r, f"`{m}`"] + [f"{table[r][m][seq]:.2f}" for seq in seqs]) + " |")
    lines += ["", __doc__.split("\n\n", 2)[2].strip(), ""]
    return "\n".join(lines)
