"""Scoring attitude estimates on whole test sequences (SPEC.md section 5), and the evaluation report.

A *method* is a function ``Sequence -> [N, 3]`` corrected angular rates (rad/s) for the sample periods of a
sequence of ``N + 1`` samples. The raw gyro, the static-start bias, the ground truth and trained networks are
all methods, so every one goes through the same path:

    window = evaluation_window(seq)           # trimmed as data.test_batch does: N multiple of 32
    rates = method(window)                    # [N, 3]
    rots = attitude(window, rates)            # [N + 1, 3, 3], float64, R_0 = ground truth at sample 0
    metrics = score(...)                      # AOE, yaw RMS, relative error over 7..35 m

``evaluate(methods, seqs)`` runs that for every pair, ``write_report`` writes results.json, results.md, TUM
trajectories and one figure per sequence.
"""

from __future__ import annotations

import dataclasses
import json
import math
import sys
import typing
from collections.abc import Callable, Mapping
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax import bias, data, identity, integrate, metrics, model, so3, trajectory
from lgc_jax.data import Sequence
from lgc_jax.data.windows import MULTIPLE
from lgc_jax.runs import Weights

Method = Callable[[Sequence], np.ndarray]

STATIC_SECONDS = 2.0  # the static-start calibration averages the gyro over the first 2 s
GROUND_TRUTH = "ground_truth"  # the folder of the reference trajectories, beside the methods'
RESERVED = ("average", "paper", GROUND_TRUTH)  # keys of results.json / folders that are not method names

# SPEC.md section 6: AOE (deg) the paper reports, per column and sequence. "LGC-Net w/o LKA" is the ablation;
# None where the paper gives no number (OriNet on TUM-VI, averages of the ablation).
PAPER_COLUMNS = ("VINS-Mono", "Open-VINS", "raw IMU", "OriNet", "DIG", "LGC-Net", "LGC-Net w/o LKA")
_PAPER_ROWS = {
    "euroc": {
        "MH_02_easy": (1.34, 1.11, 146, 5.75, 1.39, 1.14, 3.87),
        "MH_04_difficult": (1.44, 1.60, 130, 8.85, 1.40, 1.32, 4.52),
        "V1_01_easy": (0.97, 0.80, 71.3, 6.36, 1.13, 2.81, 7.54),
        "V2_02_medium": (4.72, 2.32, 119, 14.7, 2.70, 1.98, 4.83),
        "V1_03_difficult": (2.58, 1.85, 117, 11.7, 3.85, 3.99, 11.63),
        "average": (2.21, 1.55, 125, 9.46, 2.10, 2.25, None),
    },
    "tumvi": {
        "room2": (0.60, 2.47, 118, None, 1.31, 1.60, 4.05),
        "room4": (0.76, 0.97, 74.1, None, 1.48, 1.81, 5.16),
        "room6": (0.58, 0.63, 94.0, None, 1.04, 1.08, 4.23),
        "average": (0.66, 1.33, 95.7, None, 1.28, 1.50, None),
    },
}
PAPER_AOE_DEG = {
    dataset: {col: {seq: row[c] for seq, row in rows.items()} for c, col in enumerate(PAPER_COLUMNS)}
    for dataset, rows in _PAPER_ROWS.items()
}
# Our methods that the paper also reports.
PAPER_COLUMN_OF = {"raw": "raw IMU", "lgc_net": "LGC-Net", "no_lka": "LGC-Net w/o LKA"}
# What a reader of results.md must know to compare with the paper (SPEC.md section 5).
PAPER_NOTES = {
    "tumvi": "This TUM-VI export is already calibrated: the paper's raw IMU column does not describe it.",
}


# --- methods -----------------------------------------------------------------------------------------------------

_matrices = jax.jit(so3.quat_to_matrix_wxyz)  # [N, 4] -> [N, 3, 3]; module-level so it compiles once per length


def evaluation_window(seq: Sequence, multiple: int = MULTIPLE) -> Sequence:
    """The first ``N + 1`` samples, ``N = ((n - 1) // multiple) * multiple``: the rates and attitudes of
    ``data.test_batch`` (SPEC.md section 4, "Test")."""
    return seq.slice(0, (seq.n - 1) // multiple * multiple + 1)


def raw_gyro(seq: Sequence) -> np.ndarray:
    """``[N, 3]`` the gyro as measured."""
    return seq.gyro[:-1].astype(np.float64)


def static_bias(seq: Sequence) -> np.ndarray:
    """``[N, 3]`` the gyro minus its mean over the first ``STATIC_SECONDS``: the classic static-start calibration.

    It assumes the sequence starts at rest. Of the test sequences here only V1_01, V2_02 and V1_03 do; MH_02,
    MH_04 and the TUM-VI rooms move from their first sample (the files start where the ground truth does).
    """
    still = seq.t - seq.t[0] < STATIC_SECONDS
    gyro = seq.gyro.astype(np.float64)
    return gyro[:-1] - gyro[still].mean(axis=0)


def first_rest(seq: Sequence) -> np.ndarray:
    """``[N, 3]`` the gyro minus its mean over its first rest (``identity.measure(first=True)``: a second or more,
    relative to its own noise floor); the raw gyro when it never rests. Needs no training data: the sanity row."""
    measured = identity.measure(seq.t, seq.gyro, seq.acc, first=True)
    gyro = seq.gyro[:-1].astype(np.float64)
    return gyro if measured.bias_at_rest is None else gyro - np.asarray(measured.bias_at_rest)


def ground_truth_rates(seq: Sequence) -> np.ndarray:
    """``[N, 3]`` ``w_n = log(R_n^T R_{n+1}) / dt_n`` from the ground truth (``integrate.rates_between``): what a
    perfect gyro would give."""
    with jax.enable_x64(True):
        rots = _matrices(jnp.asarray(seq.q_gt_wxyz, jnp.float64))
        return np.asarray(integrate.rates_between(rots, jnp.asarray(np.diff(seq.t), jnp.float64)))


# One jit for every model: configs are hashable and static, so each (config, sequence length) compiles once.
_apply = jax.jit(model.apply, static_argnums=0, static_argnames="train")


def network(model_config: model.ModelConfig, weights: Weights) -> Method:
    """The method of a trained model: ``w_tilde`` of the whole window in one call, eval mode (SPEC.md section 2)."""

    def rates(seq: Sequence) -> np.ndarray:
        imu = jnp.asarray(seq.imu[None, :-1], jnp.float32)  # [1, N, 6] raw [gyro, acc]
        w_tilde, _ = _apply(model_config, weights.params, weights.model_state, imu, train=False)
        return np.asarray(w_tilde[0], np.float64)

    return rates


def with_bias(method: Method, estimator: bias.BiasEstimator, form: str) -> Method:
    """``method`` followed by one of the estimator's forms (``bias.FORMS``: ``BiasEstimator.rates``): the causal
    filter (an online method when ``method`` is), the constant fitted on the whole sequence, the filter's bias
    smoothed over it (both offline), or the steered filter (online) started at the attitude that ``attitude``
    integrates from."""

    def rates(seq: Sequence) -> np.ndarray:
        return estimator.rates(form, method(seq), seq.acc.astype(np.float64), np.diff(seq.t), start_attitude(seq))

    return rates


BIAS_SOURCES = {
    "online": "followed by the causal bias filter (lgc_jax.bias.OnlineFilter)",
    "offline": "less one constant bias fitted on the whole sequence (offline)",
    "smoother": "less the filter's bias smoothed over the whole sequence (offline)",
    "attitude": "followed by the causal filter steered to its own attitude or tilt (gravity holds the tilt; OnlineFilter(steer=...))",
    "composite": "turned to the smoother's heading with the attitude filter's tilt (offline; bias.with_tilt_of)",
}


def ensemble(methods: typing.Sequence[Method]) -> Method:
    """The mean corrected rate of several methods (a seed ensemble of networks)."""

    def rates(seq: Sequence) -> np.ndarray:
        return np.mean([m(seq) for m in methods], axis=0)

    return rates


def fitted_bias(seq: Sequence, rates_Nx3) -> np.ndarray:
    """``[3]`` the constant that, removed from ``rates_Nx3``, best fits ``seq``'s own ground truth
    (``bias.best_constant_bias``): the prior from training sequences, the bound on test ones."""
    ref = reference(seq)
    with jax.enable_x64(True):
        args = jnp.asarray(rates_Nx3, jnp.float64), jnp.asarray(np.diff(seq.t)), jnp.asarray(ref.rots), ref.valid
        return np.asarray(_best_bias(*args))


_best_bias = jax.jit(bias.best_constant_bias)


def oracle_constant_bias(seq: Sequence) -> np.ndarray:
    """``[N, 3]`` the raw gyro less the best constant bias *fitted to this sequence's own ground truth*.

    Not a method (it uses the test ground truth): the bound any constant-bias estimator can reach.
    """
    gyro = raw_gyro(seq)
    return gyro - fitted_bias(seq, gyro)


def bias_rows(inputs: Mapping[str, tuple[Method, bias.BiasEstimator]]) -> tuple[dict[str, Method], dict[str, str]]:
    """``(methods, sources)``: ``<name>+online``, ``<name>+offline``, ``<name>+smoother`` (and ``<name>+attitude``
    where the estimator has that form) of every input (its method followed by its estimator's forms), and the
    ``oracle_bias`` bound."""
    methods, sources = {}, {}
    for name, (method, estimator) in inputs.items():
        for form in estimator.forms:
            methods[f"{name}+{form}"] = with_bias(method, estimator, form)
            sources[f"{name}+{form}"] = f"`{name}` {BIAS_SOURCES[form]}"
    methods["oracle_bias"] = oracle_constant_bias
    sources["oracle_bias"] = "not a method: the raw gyro less the best constant fitted to the test ground truth"
    return methods, sources


BASELINES: dict[str, Method] = {"raw": raw_gyro, "first_rest": first_rest, "static_bias": static_bias}
BASELINE_SOURCES = {
    "raw": "the raw gyro",
    "first_rest": "the gyro minus its mean over its first rest (the raw gyro where it never rests; no training data)",
    "static_bias": f"the gyro minus its mean over the first {STATIC_SECONDS:g} s (assumes a start at rest)",
}


# --- scoring -----------------------------------------------------------------------------------------------------


def start_attitude(seq: Sequence) -> np.ndarray:
    """``[3, 3]`` float64 the ground truth at sample 0: where every method's attitude starts (SPEC.md section 5)."""
    with jax.enable_x64(True):
        return np.asarray(so3.quat_to_matrix_wxyz(jnp.asarray(seq.q_gt_wxyz[0], jnp.float64)))


def tilt_errors_deg(rots_Nx3x3, rots_gt_Nx3x3) -> np.ndarray:
    """``[N]`` degrees: the angle between the two attitudes' world vertical seen in the body frame (the tilt
    part of their difference; the heading is left out). Rotations are world-from-body."""
    return _angle_deg(np.asarray(rots_Nx3x3)[:, 2, :], np.asarray(rots_gt_Nx3x3)[:, 2, :])


def _angle_deg(a_Nx3, b_Nx3) -> np.ndarray:
    """Degrees between vectors, as atan2(|a x b|, a . b): accurate near 0 and 180, where arccos is not."""
    return np.degrees(np.arctan2(np.linalg.norm(np.cross(a_Nx3, b_Nx3), axis=-1), np.sum(a_Nx3 * b_Nx3, axis=-1)))


def gravity_disagreement_deg(seq: Sequence, seconds: float = 1.0) -> float:
    """Degrees between the accelerometer's vertical (the mean specific force over the first ``seconds``) and
    the ground truth's body-frame vertical over the same samples (the first with ground truth). At a start at rest both are the IMU's up, so
    this is how far the ground truth's tilt sits from what gravity shows (an accelerometer bias of 0.1 m/s^2
    gives ~0.6 deg): an attitude that gravity holds cannot come closer to that ground truth's tilt."""
    first = _first_with_ground_truth(seq, seconds)
    with jax.enable_x64(True):
        up_gt = np.asarray(_matrices(jnp.asarray(seq.q_gt_wxyz[first], jnp.float64)))[:, 2, :].mean(axis=0)
    up_acc = np.asarray(seq.acc[first], np.float64).mean(axis=0)
    return float(_angle_deg(up_acc, up_gt))


def _first_with_ground_truth(seq: Sequence, seconds: float) -> np.ndarray:
    """The indices of the first ``seconds`` of samples that have ground truth (TUM-VI's has gaps)."""
    return np.flatnonzero(seq.gt_valid)[: max(1, round(seconds / float(np.median(np.diff(seq.t)))))]


def gravity_markdown(dataset: str, estimator: bias.BiasEstimator, data_dir=None, label: str = "the shipped estimator") -> str:
    """Per training and test sequence: ``gravity_disagreement_deg`` at its start, and the tilt RMS and AOE of
    the raw gyro with ``estimator``'s attitude form (whose tilt gravity holds). A diagnosis: it chooses nothing."""
    lines = [f"# Gravity against the ground truth's vertical, {dataset}", "",
             ("Degrees. `start`: the angle between the accelerometer's vertical and the ground truth's over the first "
              "second with ground truth (`evaluate.gravity_disagreement_deg`; both the IMU's up at a start at rest; "
              "`gyro spread`, rad/s, the norm of the gyro's standard deviation over that second, says whether it rests). "
              f"`tilt RMS`, `AOE`: the raw gyro with the attitude form of {label}, over the valid samples. Made by "
              f"`python -m experiments.diagnose gravity --dataset {dataset}`."), "",
             "| split | sequence | start | gyro spread | tilt RMS | AOE |", "| --- | --- | --- | --- | --- | --- |"]
    for split in ("train", "test"):
        for seq in data.load_sequences(dataset, split, data_dir):
            w = evaluation_window(seq)
            parts = error_parts(reference(w), attitude(w, with_bias(raw_gyro, estimator, "attitude")(w)))
            spread = np.linalg.norm(np.asarray(w.gyro[_first_with_ground_truth(w, 1.0)], np.float64).std(axis=0))
            lines.append(f"| {split} | {seq.name} | {gravity_disagreement_deg(w):.2f} | {spread:.3f} | {parts['tilt_rms_deg']:.2f} | "
                         f"{parts['aoe_deg']:.2f} |")
    return "\n".join(lines + [""])


def error_parts(ref: Reference, rots_Np1x3x3) -> dict:
    """``{"aoe_deg", "yaw_rms_deg", "tilt_rms_deg"}`` of one estimate over the valid samples: the AOE, and its
    heading and tilt parts (``metrics.yaw_errors``, ``tilt_errors_deg``): gravity sees the tilt, not the heading."""
    tilt = tilt_errors_deg(rots_Np1x3x3, ref.rots)[np.asarray(ref.valid)]
    scores = score(ref, rots_Np1x3x3)
    return {"aoe_deg": scores["aoe_deg"], "yaw_rms_deg": scores["yaw_rms_deg"], "tilt_rms_deg": float(np.sqrt(np.mean(tilt**2)))}


def rest_seconds(seq: Sequence, config: bias.RestConfig, expected_3) -> float:
    """Seconds of ``seq`` in blocks at rest (``bias.rest_blocks``, ``expected_3`` the bias in motion): the only
    time the heading's bias can be measured from the IMU alone."""
    m = config.block
    k = (len(seq.t) - 1) // m * m
    with jax.enable_x64(True):
        gyro, acc = (jnp.asarray(np.asarray(x[:k], np.float64).reshape(-1, m, 3)) for x in (seq.gyro, seq.acc))
        at_rest = np.asarray(bias.rest_blocks(config, gyro, acc, jnp.asarray(expected_3, jnp.float64)))
    return float(np.diff(seq.t)[:k].reshape(-1, m).sum(axis=1)[at_rest].sum())


def error_budget_markdown(dataset: str, estimator: bias.BiasEstimator, data_dir=None, label: str = "the shipped estimator") -> str:
    """Per training and test sequence: the AOE of the raw gyro, of the oracle constant bias (a bound) and of
    the raw gyro with each of ``estimator``'s forms, split into its heading and tilt parts (``error_parts``),
    and the seconds at rest (``rest_seconds``, the attitude form's detector, or the online form's). A
    diagnosis: it chooses nothing."""
    forms = estimator.forms
    detector = estimator.attitude or estimator.online  # whose rest detector, and prior, the rest seconds use
    expected = bias.shrunk_prior(estimator.prior, estimator.prior_cov, detector.prior_weight)[0]
    lines = [f"# Where the error is: heading against tilt, {dataset}", "",
             ("Degrees over the valid samples: AOE / yaw RMS / tilt RMS (`evaluate.error_parts`; the yaw is the heading "
              "error about the world vertical, which gravity does not see, the tilt the angle between the two verticals). "
              f"Rows: the raw gyro, the best constant bias fitted to the sequence's own ground truth (`oracle`, not a "
              f"method), and the raw gyro with each form of {label} (on the training sequences in-sample: they chose its "
              f"prior and settings). `rest`: seconds the estimator's rest detector accepts (`evaluate.rest_seconds`). Made by `python -m experiments.diagnose error-budget --dataset {dataset}`."), "",
             "| split | sequence | seconds | rest | raw | oracle | " + " | ".join(forms) + " |", "|" + " --- |" * (6 + len(forms))]
    methods = {"raw": raw_gyro, "oracle": oracle_constant_bias, **{f: with_bias(raw_gyro, estimator, f) for f in forms}}
    for split in ("train", "test"):
        for seq in data.load_sequences(dataset, split, data_dir):
            w = evaluation_window(seq)
            ref = reference(w)
            cells = []
            for method in methods.values():
                parts = error_parts(ref, attitude(w, method(w)))
                cells.append(f"{parts['aoe_deg']:.2f} / {parts['yaw_rms_deg']:.2f} / {parts['tilt_rms_deg']:.2f}")
            lines.append(f"| {split} | {seq.name} | {w.t[-1] - w.t[0]:.0f} | {rest_seconds(w, detector.rest, expected):.1f} | " + " | ".join(cells) + " |")
    return "\n".join(lines + [""])


def attitude(seq: Sequence, rates_Nx3) -> np.ndarray:
    """``[N + 1, 3, 3]`` float64 ``R_{n+1} = R_n exp(w_n dt_n)`` from the ground truth at sample 0, with the
    real periods ``dt_n = t_{n+1} - t_n`` (SPEC.md section 1)."""
    with jax.enable_x64(True):
        rates = jnp.asarray(rates_Nx3, jnp.float64)
        return np.asarray(integrate.integrate(rates, jnp.asarray(np.diff(seq.t)), jnp.asarray(start_attitude(seq))))


class Reference(typing.NamedTuple):
    """What scoring needs from the ground truth of one window, computed once for all methods (a pytree)."""

    rots: np.ndarray  # [N + 1, 3, 3] float64
    valid: np.ndarray  # [N + 1] bool, gt_valid
    ends: np.ndarray  # [D, N + 1] int, metrics.distance_ends for metrics.ROE_DISTANCES_M
    keep: np.ndarray  # [D, N + 1] bool



def reference(seq: Sequence) -> Reference:
    with jax.enable_x64(True):
        rots = np.asarray(_matrices(jnp.asarray(seq.q_gt_wxyz, jnp.float64)))
    ends, keep = metrics.distance_ends(seq.p_gt, metrics.ROE_DISTANCES_M, seq.gt_valid)
    return Reference(rots, seq.gt_valid, ends, keep)


@jax.jit
def _score(rots_Np1x3x3, ref: Reference):
    """(AOE, yaw RMS, [D] ROE) in degrees: one compile per sequence length, shared by the methods."""
    return (
        metrics.aoe_deg(rots_Np1x3x3, ref.rots, ref.valid),
        metrics.yaw_error_deg(rots_Np1x3x3, ref.rots, ref.valid),
        metrics.roe_deg(rots_Np1x3x3, ref.rots, ref.ends, ref.keep),
    )


def score(ref: Reference, rots_Np1x3x3) -> dict:
    """``{"aoe_deg", "yaw_rms_deg", "roe_deg": {"7": ..., ..., "35": ...}}`` of one estimate, over
    ``gt_valid`` samples (SPEC.md section 5; relative pairs as in ``metrics.distance_ends``)."""
    with jax.enable_x64(True):
        aoe, yaw, roe = _score(jnp.asarray(rots_Np1x3x3, jnp.float64), ref)
    return {
        "aoe_deg": float(aoe),
        "yaw_rms_deg": float(yaw),
        "roe_deg": {f"{d:g}": float(e) for d, e in zip(metrics.ROE_DISTANCES_M, roe)},
    }


@dataclasses.dataclass(frozen=True, eq=False)
class Estimate:
    """One method on one window."""

    rates: np.ndarray  # [N, 3] rad/s, the corrected rates
    rots: np.ndarray  # [N + 1, 3, 3] float64, the integrated attitude
    metrics: dict  # score()


@dataclasses.dataclass(frozen=True, eq=False)
class SequenceResult:
    window: Sequence  # the trimmed sequence, N + 1 samples
    reference: Reference
    estimates: dict[str, Estimate]  # method name -> estimate, in the order of the methods


def evaluate_sequence(methods: Mapping[str, Method], seq: Sequence) -> SequenceResult:
    window = evaluation_window(seq)
    ref = reference(window)
    estimates = {}
    for name, method in methods.items():
        rates = method(window)
        rots = attitude(window, rates)
        estimates[name] = Estimate(rates, rots, score(ref, rots))
    return SequenceResult(window, ref, estimates)


def aoe_of(methods: Mapping[str, Method], seq: Sequence) -> dict[str, float]:
    """Method name -> AOE (deg) of that method on ``seq`` (``evaluate_sequence``)."""
    return {name: float(e.metrics["aoe_deg"]) for name, e in evaluate_sequence(methods, seq).estimates.items()}


def evaluate(methods: Mapping[str, Method], seqs: typing.Sequence[Sequence]) -> list[SequenceResult]:
    """Every method on every sequence, in order."""
    bad = [name for name in methods if name in RESERVED]
    if bad:
        raise ValueError(f"method names {bad} are reserved ({', '.join(RESERVED)})")
    return [evaluate_sequence(methods, seq) for seq in seqs]


# --- report ------------------------------------------------------------------------------------------------------


def _mean(values: list):
    """Mean of numbers, or of nested dicts of numbers key by key; NaNs (no pair at a distance) are skipped."""
    if isinstance(values[0], dict):
        return {k: _mean([v[k] for v in values]) for k in values[0]}
    finite = [v for v in values if not math.isnan(v)]
    return sum(finite) / len(finite) if finite else float("nan")


def summary(results: typing.Sequence[SequenceResult], dataset: str) -> dict:
    """results.json: ``method -> sequence -> metrics`` (plus ``"average"`` over the sequences), and under
    ``"paper"`` the paper's AOE ``column -> sequence -> deg`` (SPEC.md section 6)."""
    out: dict = {}
    for name in results[0].estimates:
        per_seq = {r.window.name: r.estimates[name].metrics for r in results}
        out[name] = per_seq | {"average": _mean(list(per_seq.values()))}
    out["paper"] = PAPER_AOE_DEG.get(dataset, {})
    return out


def _fmt(value) -> str:
    return "-" if value is None or math.isnan(value) else f"{value:.2f}"


def markdown(table: dict, dataset: str, sources: Mapping[str, str]) -> str:
    """results.md: the AOE of every method per sequence and on average beside the paper's, then the other
    metrics on average."""
    methods = [m for m in table if m != "paper"]
    paper = table["paper"]
    rows = list(table[methods[0]])  # the sequences, then "average"
    lines = [f"# Evaluation on {dataset}", ""]
    lines += [f"- `{name}`: {source}" for name, source in sources.items()]
    lines += ["", "## AOE (deg), SPEC.md section 5; paper: SPEC.md section 6", ""]
    header = ["sequence"] + [f"`{m}`" for m in methods] + [f"{c} (paper)" for c in paper]
    lines += ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for row in rows:
        ours = [_fmt(table[m][row]["aoe_deg"]) for m in methods]
        theirs = [_fmt(paper[c].get(row)) for c in paper]
        lines.append("| " + " | ".join([row] + ours + theirs) + " |")
    matching = ", ".join(f"`{m}` ~ {c}" for m, c in PAPER_COLUMN_OF.items() if m in methods)
    lines += ["", f"Paper columns matching ours: {matching}. {PAPER_NOTES.get(dataset, '')}".rstrip()]
    paper_rows = set(next(iter(paper.values()), {}))
    if paper_rows and set(rows) != paper_rows:
        lines += ["", "Our averages are over the sequences above only; the paper's are over its whole test split."]
    distances = list(table[methods[0]]["average"]["roe_deg"])
    lines += ["", "## Average over the sequences (deg)", ""]
    header = ["method", "mode", "AOE", "yaw RMS"] + [f"ROE {d} m" for d in distances]
    lines += ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
    for m in sorted(methods, key=lambda m: ("online", "offline", "bound").index(mode(m))):
        avg = table[m]["average"]
        cells = [mode(m), _fmt(avg["aoe_deg"]), _fmt(avg["yaw_rms_deg"])] + [_fmt(avg["roe_deg"][d]) for d in distances]
        lines.append("| " + " | ".join([f"`{m}`"] + cells) + " |")
    lines += [
        "",
        "Mode: online = causal (at most the faithful model's 11 samples of delay), offline = uses the whole log, "
        "bound = uses the test ground truth (not a method). "
        "AOE: RMS over gt_valid samples of the angle of R_gt^T R_hat, integrating from the ground-truth first "
        "attitude. Yaw RMS: RMS of the heading error, the yaw about world z of R_hat R_gt^T. ROE d m: mean angle of "
        "(R_gt,i^T R_gt,j)^T (R_hat,i^T R_hat,j) over pairs starting at every sample i, j the first sample "
        "d metres of ground-truth path further.",
        "",
    ]
    return "\n".join(lines)


def _json_safe(tree):
    """NaN -> None: JSON has no NaN."""
    if isinstance(tree, dict):
        return {k: _json_safe(v) for k, v in tree.items()}
    return None if isinstance(tree, float) and math.isnan(tree) else tree


@jax.jit
def _curves(rots_Np1x3x3, rots_gt_Np1x3x3):
    """``[N + 1, 3]`` roll, pitch, yaw and ``[N + 1]`` orientation error of one estimate (rad), for the figures."""
    return metrics.euler_zyx(rots_Np1x3x3), metrics.orientation_errors(rots_Np1x3x3, rots_gt_Np1x3x3)


def _unwrapped_deg(angles_Nx3) -> np.ndarray:
    return np.degrees(np.unwrap(angles_Nx3, axis=0))  # continuous curves: no jumps at +-180


def _figure(plots, path: Path, result: SequenceResult, correction_of: str) -> None:
    w, ref, estimates = result.window, result.reference, result.estimates.items()
    with jax.enable_x64(True):
        rots_gt = jnp.asarray(ref.rots)
        rpy_gt = np.asarray(_curves(rots_gt, rots_gt)[0])
        curves = {name: [np.asarray(c) for c in _curves(jnp.asarray(e.rots), rots_gt)] for name, e in estimates}
    plots.sequence_figure(
        path,
        f"{w.dataset} {w.name}",
        w.t - w.t[0],
        _unwrapped_deg(rpy_gt),
        {name: _unwrapped_deg(rpy) for name, (rpy, _) in curves.items()},
        {name: np.where(ref.valid, np.degrees(err), np.nan) for name, (_, err) in curves.items()},
        (correction_of, np.degrees(result.estimates[correction_of].rates - w.gyro[:-1])),
    )


_quaternions = jax.jit(so3.quat_wxyz_from_matrix)


def write_report(
    results: typing.Sequence[SequenceResult], out_dir: str | Path, dataset: str, sources: Mapping[str, str]
) -> dict:
    """Writes under ``out_dir``::

        results.json                              summary()
        results.md                                markdown()
        trajectories/<method>/<sequence>.txt      TUM format, every sample, positions zero
        trajectories/ground_truth/<sequence>.txt  the reference, same format
        figures/<sequence>.png                    plots.sequence_figure(), with the `plots` extra (matplotlib)

    The figures draw the correction ``w_tilde - w_hat`` of ``lgc_net`` (of the last method when there is
    none). ``sources`` says what each method is, for results.md. Returns the summary.
    """
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    names = list(results[0].estimates)
    correction_of = "lgc_net" if "lgc_net" in names else names[-1]
    try:  # matplotlib is an extra: imported here, so that training and scoring run without it
        from lgc_jax import plots
    except ImportError:
        plots = None
        print("figures skipped: matplotlib is not installed (pip install 'lgc_jax[plots]')", file=sys.stderr)
    for r in results:
        w = r.window
        trajectory.write_tum(out / "trajectories" / GROUND_TRUTH / f"{w.name}.txt", w.t, w.q_gt_wxyz)
        with jax.enable_x64(True):
            for name, e in r.estimates.items():
                q = np.asarray(_quaternions(jnp.asarray(e.rots)))
                trajectory.write_tum(out / "trajectories" / name / f"{w.name}.txt", w.t, q)
        if plots is not None:
            _figure(plots, out / "figures" / f"{w.name}.png", r, correction_of)
    table = summary(results, dataset)
    (out / "results.json").write_text(json.dumps(_json_safe(table), indent=1))
    (out / "results.md").write_text(markdown(table, dataset, sources))
    return table


def evaluate_to_dir(
    out_dir: str | Path,
    dataset: str,
    models: Mapping[str, tuple[model.ModelConfig, Weights]],
    sources: Mapping[str, str],
    sequences: typing.Sequence[str] | None = None,
    data_dir: str | Path | None = None,
    priors: Mapping[str, dict] | None = None,
    with_bias: bool = True,
    extra: Mapping[str, tuple[Method, str]] | None = None,
) -> dict:
    """The baselines, ``extra`` (name -> (method, source), e.g. ``lgc_jax.baselines.methods``) and every
    ``models`` entry (name -> (config, weights)) on the test split of ``dataset`` (or ``sequences``), written
    by ``write_report``. ``sources`` says where each model came from.

    With ``with_bias``, every input (the raw gyro and each model) is also followed by the dataset's bias
    estimator (``lgc_jax/configs/bias_<dataset>.yaml``) in its forms, rows ``<input>+online``,
    ``<input>+offline``, ``<input>+smoother`` and ``<input>+attitude`` where it has one; a model's estimator is
    the dataset's with the fields ``priors[name]`` (its prior, measured on its output: e.g.
    ``lgc_jax.research.tuning.model_priors``), and the ``oracle_bias`` row bounds them all.
    """
    priors = dict(priors or {})
    if with_bias and set(models) - set(priors):
        raise ValueError(f"with_bias: no estimator fields (priors) given for {sorted(set(models) - set(priors))}")
    seqs = data.load_sequences(dataset, list(sequences) if sequences else "test", data_dir)
    inputs = {name: network(cfg, weights) for name, (cfg, weights) in models.items()}
    extra = dict(extra or {})
    methods = dict(BASELINES) | {name: m for name, (m, _) in extra.items()} | inputs
    sources = BASELINE_SOURCES | {n: s for n, (_, s) in extra.items()} | dict(sources)
    if with_bias:
        base = bias.dataset_estimator(dataset)
        inputs_with = {"raw": (raw_gyro, base)}
        inputs_with |= {name: (inputs[name], dataclasses.replace(base, **prior)) for name, prior in priors.items()}
        rows, row_sources = bias_rows(inputs_with)
        methods, sources = methods | rows, sources | row_sources
    results = evaluate(methods, seqs)
    return write_report(results, out_dir, dataset, sources)


def mode(method: str) -> str:
    """How a method's row may be used: "online" (causal, at most the faithful model's 11-sample delay),
    "offline" (the whole log) or "bound" (uses the test ground truth)."""
    if method == "oracle_bias":
        return "bound"
    if method.endswith(tuple(f"+{form}" for form in bias.OFFLINE_FORMS)) or method in ("static_bias", "first_rest"):
        return "offline"
    return "online"
