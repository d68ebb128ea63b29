"""What another sample rate costs: EuRoC test sequences decimated to 100 Hz and upsampled to 400 Hz, scored
with and without resampling to the weights' rate (``lgc_jax.resample``), beside the raw gyro at that rate; and
whether the generic estimator, whose settings are in seconds, scores alike at any rate.

    table = study(model_config, weights, trained_hz, seqs)     # rate -> method -> sequence -> AOE (deg)
    table = generic_study(seqs)                                # the same for the generic estimator's rows

Each log is made by ``at_rate``; the AOE is ``lgc_jax.evaluate``'s, at the log's rate.
"""

from __future__ import annotations

import dataclasses
import typing

import numpy as np

from lgc_jax import bias, evaluate, resample, stream
from lgc_jax.data import Sequence
from lgc_jax.data.readers import slerp
from lgc_jax.research import generic
from lgc_jax.runs import Weights

FACTORS = {"100 Hz": 0.5, "200 Hz": 1.0, "400 Hz": 2.0}  # the study's rates, as factors of the data's
METHODS = {
    "raw": "the raw gyro at that rate",
    "lgc_net": "the network on the log as it is (--no-resample)",
    "lgc_net_resampled": "the network at its own rate, the correction brought back (--resample)",
}


def at_rate(seq: Sequence, factor: float) -> Sequence:
    """``seq`` at ``factor`` times its rate, ground truth included.

    The new samples sit at fractional indices ``0, 1 / factor, 2 / factor, ...`` of the old ones: a factor of
    1/k keeps every k-th sample (its ground truth exactly), any other factor interpolates the ground truth
    between its two neighbours (linear position and velocity, slerp attitude; valid where both are). The IMU is
    resampled by ``resample.band_limited``, anti-aliased at ``CUTOFF`` of the slower of the two rates.
    """
    if factor == 1:
        return seq
    pos = np.arange(0.0, seq.n - 1 + 1e-9, 1.0 / factor)
    i = np.minimum(np.floor(pos + 1e-9).astype(int), seq.n - 1)
    j, s = np.minimum(i + 1, seq.n - 1), np.clip(pos - i, 0.0, 1.0)
    exact = s < 1e-9  # on an old sample: its ground truth as it is
    lerp = lambda a: np.where(exact[:, None], a[i], a[i] + s[:, None] * (a[j] - a[i]))
    t = np.where(exact, seq.t[i], seq.t[i] + s * (seq.t[j] - seq.t[i]))
    q = np.where(exact[:, None], seq.q_gt_wxyz[i], slerp(seq.q_gt_wxyz[i].astype(np.float64), seq.q_gt_wxyz[j].astype(np.float64), s))
    valid = seq.gt_valid[i] & (exact | seq.gt_valid[j])
    imu = resample.band_limited(seq.t, seq.imu, t, resample.CUTOFF * seq.rate_hz * min(factor, 1.0)).astype(np.float32)
    f32 = lambda a: np.asarray(a, np.float32)
    return dataclasses.replace(
        seq, t=t, gyro=imu[:, :3], acc=imu[:, 3:], q_gt_wxyz=f32(q), p_gt=f32(lerp(seq.p_gt)), v_gt=f32(lerp(seq.v_gt)),
        gt_valid=valid,
    )


# The generic study's rates, as factors of the data's 200 Hz: 120 and 300 Hz are not integer ratios of it.
GENERIC_FACTORS = {"100 Hz": 0.5, "120 Hz": 0.6, "200 Hz": 1.0, "300 Hz": 1.5, "400 Hz": 2.0}
GENERIC_METHODS = {
    "raw": "the raw gyro at that rate",
    "first_rest": "the gyro less its mean over its first rest (found relative to its own noise at that rate)",
    "generic_online": "the generic estimator's online attitude form (lgc-jax correct --bias attitude)",
    "generic_offline": "the generic estimator's offline fit (lgc-jax correct --bias offline)",
}


def generic_methods() -> dict[str, evaluate.Method]:
    settings = bias.generic_settings()
    return {"raw": evaluate.raw_gyro, "first_rest": evaluate.first_rest,
            "generic_online": generic.generic_method(settings, generic.FORMS["online"]),
            "generic_offline": generic.generic_method(settings, generic.FORMS["offline"])}  # fmt: skip


def methods(model_config, weights: Weights, trained_hz: float) -> dict[str, evaluate.Method]:
    def rates_of(imu_Mx6):
        return np.asarray(stream.batch_rates(model_config, weights.params, weights.model_state, imu_Mx6), np.float64)

    def resampled(seq: Sequence) -> np.ndarray:
        return resample.corrected_at_rate(rates_of, seq.t[:-1], seq.imu[:-1], trained_hz)

    return {"raw": evaluate.raw_gyro, "lgc_net": evaluate.network(model_config, weights), "lgc_net_resampled": resampled}


def study(model_config, weights: Weights, trained_hz: float, seqs: typing.Sequence[Sequence], log=print) -> dict:
    """rate -> method -> sequence (and "average") -> AOE in degrees."""
    return _table(methods(model_config, weights, trained_hz), FACTORS, seqs, log)


def generic_study(seqs: typing.Sequence[Sequence], log=print) -> dict:
    """``GENERIC_METHODS`` at each of ``GENERIC_FACTORS``: rate -> method -> sequence (and "average") -> AOE (deg)."""
    return _table(generic_methods(), GENERIC_FACTORS, seqs, log)


def _table(by_name: dict[str, evaluate.Method], factors: dict[str, float], seqs: typing.Sequence[Sequence], log) -> dict:
    table = {}
    for rate, factor in factors.items():
        log(f"{rate}: {len(seqs)} sequences")
        summary = evaluate.summary(evaluate.evaluate(by_name, [at_rate(s, factor) for s in seqs]), "")
        table[rate] = {m: {seq: v["aoe_deg"] for seq, v in summary[m].items()} for m in by_name}
    return table


def markdown(table: dict, title: str, described: dict[str, str] = METHODS) -> str:
    rates = list(table)
    seqs = list(table[rates[0]]["raw"])
    lines = [f"# AOE (deg) at other sample rates, {title}", ""]
    lines += [f"- `{m}`: {what}" for m, what in described.items()]
    header = ["rate", "method"] + seqs
    lines += ["", "| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for r in rates:
        for m in described:
            lines.append("| " + " | ".join([r, f"`{m}`"] + [f"{table[r][m][seq]:.2f}" for seq in seqs]) + " |")
    lines += ["", at_rate.__doc__.split("\n\n", 1)[1].strip().replace("\n    ", "\n"), ""]
    return "\n".join(lines)
