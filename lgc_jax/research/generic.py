"""The generic estimator's settings (``bias.GenericSettings``) chosen on the training sequences of known IMUs,
and scored crossed: chosen on one IMU, scored on the other's test sequences, beside VQF and the trivial fix.

    result = study(data_dir)          # {"choices": ..., "test": {dataset: {row: {sequence: AOE}}}}
    text = markdown(result)

Each log gets the estimator built for it alone (``generic_for``): its rate and, where it rests, its noise
measured from itself (``identity.measure``); nothing of its dataset.
"""

from __future__ import annotations

import dataclasses
import itertools
import typing

import numpy as np

from lgc_jax import baselines, bias, data, evaluate, so3
from lgc_jax.data import Sequence

# The settings searched (all combinations) for each mode's form; the offline fit uses the prior alone. A key
# naming several settings ("a,b") takes tuples of their values together.
GRIDS = {"online": {"prior_std": (0.002, 0.003, 0.005), "bias_walk": (1e-5, 1e-4), "steer": ("tilt", "attitude"),
                    "gravity_std": (0.1, 0.3), "velocity_std,velocity_time": ((1.0, 0.3), (1.0, 1.0), (2.0, 3.0))},
         "offline": {"offline_prior_std": (0.005, 0.01, 0.02, 0.05), "offline_gravity_std": (0.03, 0.1, 0.3),
                     "window_s": (5.0, 10.0, 20.0)}}  # fmt: skip
# Searched second, around each online choice: the wide-prior twin acts only before a log's first rest, so it is
# chosen with the rest fixed (the handover odds fixed at 5: 10 and 20 hand over later, MH_01 6.2 / 6.8 against 6.0).
TWIN_GRID = {"wide_std": (0.0, 0.05, 0.1, 0.2)}
# Searched third, around each online choice with its twin: the gyro noise of a block in motion from its own
# high-frequency spread, a factor of it (0: the noise measured at rest throughout).
MOTION_GRID = {"motion_noise": (0.0, 1.0, 2.0, 4.0)}
# Searched fourth (session 21): how much the gravity and velocity updates correct the heading after the first rest
# (1: fully, as before; 0: not at all), the old behaviour first so that a tie keeps it.
HEADING_GRID = {"heading_trust": (1.0, 0.3, 0.1, 0.0)}
STAGES = {"twin": TWIN_GRID, "motion": MOTION_GRID, "heading": HEADING_GRID}  # the online searches after GRIDS, in order
# Chosen by their own screens, not by these grids, and kept by --ship: the rest checks at five sample rates
# (reports/generic/rest-gate.py; at 200 Hz they change nothing), the offline fit's second pass where a log rests
# (reports/generic/gravity-at-rest.py).
KEPT = ("rest_gate", "offline_rest_agree", "offline_gravity_std_rest")
TIE_DEG = 1e-9  # deg: mean AOEs closer than this are equal (choose)
FORMS = {"online": "attitude", "offline": "offline"}  # the row's mode -> the estimator form it uses
PEERS = ("vqf", "vqf_offline", "vqf_wide_bias", "fusion_offset")  # the classical filters a user would pick (baselines)


def generic_for(seq: Sequence, settings: bias.GenericSettings) -> bias.BiasEstimator:
    """The generic estimator of one log: its own rate, and its own noise where it rests."""
    return bias.generic_for_log(seq.t, seq.gyro, seq.acc, settings)[0]


# TUM-VI's IMU (BMI160) datasheet noise densities, rad/s/sqrt(Hz) and m/s^2/sqrt(Hz): with_rest_before's defaults
BMI160_GYRO_NOISE, BMI160_ACC_NOISE = 1.6e-4, 2.8e-3


def with_rest_before(seq: Sequence, seconds: float, rng, gyro_noise: float = BMI160_GYRO_NOISE,
                     acc_noise: float = BMI160_ACC_NOISE) -> Sequence:
    """``seq`` with ``seconds`` of synthetic rest before its first sample, at its own rate: the gyro its best
    constant bias (against the ground truth) plus white noise of ``gyro_noise``, the accelerometer gravity at the
    first attitude plus white noise of ``acc_noise``, the ground truth still. TUM-VI's rooms, which never rest,
    so made into a hand-held IMU that starts at rest (issue #27's third IMU, which the project does not have)."""
    dt = float(np.median(np.diff(seq.t)))
    k = int(round(seconds / dt))
    rots_gt = so3.quat_to_matrix_wxyz(np.asarray(seq.q_gt_wxyz, np.float64))
    bias_3 = np.asarray(bias.best_constant_bias(seq.gyro[:-1].astype(np.float64), np.diff(seq.t), rots_gt, seq.gt_valid))
    up = np.asarray(rots_gt[0]).T @ np.array([0.0, 0.0, bias.GRAVITY])
    gyro = bias_3 + rng.normal(0.0, gyro_noise / np.sqrt(dt), (k, 3))
    acc = up + rng.normal(0.0, acc_noise / np.sqrt(dt), (k, 3))
    still = lambda x: np.repeat(np.asarray(x)[:1], k, axis=0)
    return Sequence(f"{seq.name}+rest{seconds:g}s", np.concatenate([seq.t[0] - dt * np.arange(k, 0, -1), seq.t]),
                    np.concatenate([gyro, seq.gyro]).astype(np.float32), np.concatenate([acc, seq.acc]).astype(np.float32),
                    np.concatenate([still(seq.q_gt_wxyz), seq.q_gt_wxyz]), np.concatenate([still(seq.p_gt), seq.p_gt]),
                    np.concatenate([np.zeros((k, 3), np.float32), seq.v_gt]), np.concatenate([np.ones(k, bool), seq.gt_valid]),
                    seq.dataset)


def generic_method(settings: bias.GenericSettings, form: str) -> evaluate.Method:
    def rates(seq: Sequence) -> np.ndarray:
        return evaluate.with_bias(evaluate.raw_gyro, generic_for(seq, settings), form)(seq)

    return rates


def _aoe(windows: typing.Sequence[Sequence], method: evaluate.Method) -> dict[str, float]:
    return {w.name: evaluate.score(evaluate.reference(w), evaluate.attitude(w, method(w)))["aoe_deg"] for w in windows}


def grid_scores(windows: typing.Sequence[Sequence], mode: str, log=print, grid=None,
                base: bias.GenericSettings = bias.DEFAULT_GENERIC) -> list[tuple[dict, dict[str, float]]]:
    """Every point of ``grid`` (default ``GRIDS[mode]``) about ``base`` with its AOE on each of ``windows``."""
    grid, out = grid or GRIDS[mode], []
    for values in itertools.product(*grid.values()):
        point = {}
        for key, value in zip(grid, values):
            point |= dict(zip(key.split(","), value if "," in key else (value,)))
        aoe = _aoe(windows, generic_method(dataclasses.replace(base, **point), FORMS[mode]))
        out.append((point, aoe))
        log(f"  {mode} {point}: {np.mean(list(aoe.values())):.3f}")
    return out


def choose(scores: list[tuple[dict, dict[str, float]]], names: typing.Collection[str],
           base: bias.GenericSettings = bias.DEFAULT_GENERIC) -> bias.GenericSettings:
    """The grid point of lowest mean AOE over the windows ``names`` (the first of equals), about ``base``. Equal
    means within ``TIE_DEG``: a setting that changes nothing on those windows (the twin on logs that never rest)
    still changes the program, and its round-off must not decide."""
    means = [np.mean([aoe[n] for n in names]) for _, aoe in scores]
    best = next(point for (point, _), mean in zip(scores, means) if mean <= min(means) + TIE_DEG)
    return dataclasses.replace(base, **best)


def study(data_dir=None, log=print, grid_from: dict | None = None) -> dict:
    """Settings chosen on EuRoC's, TUM-VI's and both training splits (``GRIDS``, then each of ``STAGES`` about
    each online choice); each choice scored on both test splits, beside the defaults, VQF (online, offline), the
    static-start bias and the raw gyro. ``grid_from``: an earlier result whose ``GRIDS`` scores are reused."""
    windows = {(ds, split): [evaluate.evaluation_window(s) for s in data.load_sequences(ds, split, data_dir)]
               for ds in ("euroc", "tumvi") for split in ("train", "test")}  # fmt: skip
    train = windows["euroc", "train"] + windows["tumvi", "train"]
    tuned_on = {"euroc": [w.name for w in windows["euroc", "train"]], "tumvi": [w.name for w in windows["tumvi", "train"]],
                "both": [w.name for w in train]}  # fmt: skip
    reused = grid_from["train"] if grid_from else {}
    scores = {mode: [(p, a) for p, a in reused[mode]] if mode in reused else grid_scores(train, mode, log) for mode in FORMS}
    choices = {(name, mode): choose(scores[mode], names) for name, names in tuned_on.items() for mode in FORMS}
    staged: dict[str, dict] = {stage: {} for stage in STAGES}  # stage -> {the choice it searched about: scores}
    for stage, grid in STAGES.items():
        for name, names in tuned_on.items():
            chosen = choices[name, "online"]
            if chosen not in staged[stage]:
                staged[stage][chosen] = grid_scores(train, "online", log, grid, chosen)
            choices[name, "online"] = choose(staged[stage][chosen], names, chosen)
    peers = {"raw": evaluate.raw_gyro, "static_bias": evaluate.static_bias, **{p: baselines.method(p) for p in PEERS}}
    test = {}
    for ds in ("euroc", "tumvi"):
        rows = {f"generic defaults +{mode}": generic_method(bias.GenericSettings(), form) for mode, form in FORMS.items()}
        rows |= {f"generic tuned on {name} +{mode}": generic_method(choices[name, mode], FORMS[mode]) for name, mode in choices}
        # What lgc_jax/configs/generic.yaml holds when the study runs: the grids' choice on both IMUs and the KEPT.
        rows |= {f"generic as shipped +{mode}": generic_method(bias.generic_settings(), form) for mode, form in FORMS.items()}
        test[ds] = {row: _aoe(windows[ds, "test"], method) for row, method in (rows | peers).items()}
        log(f"{ds}: " + ", ".join(f"{row} {np.mean(list(v.values())):.2f}" for row, v in test[ds].items()))
    return {"choices": {f"{n} {m}": dataclasses.asdict(c) for (n, m), c in choices.items()},
            "shipped": dataclasses.asdict(shipped(choices)),
            "train": {mode: [[point, aoe] for point, aoe in rows] for mode, rows in scores.items()},
            **{stage: [[dataclasses.asdict(base), [[p, a] for p, a in rows]] for base, rows in by_base.items()]
               for stage, by_base in staged.items()}, "test": test}  # fmt: skip


def shipped(choices: dict) -> bias.GenericSettings:
    """The settings to ship: the online form's chosen on both IMUs, the offline fit's own (those its grids search),
    and the shipped ``KEPT``."""
    offline = choices["both", "offline"]
    keys = [k for key in GRIDS["offline"] for k in key.split(",")]
    kept = {k: getattr(bias.generic_settings(), k) for k in KEPT}
    return dataclasses.replace(choices["both", "online"], **{k: getattr(offline, k) for k in keys}, **kept)


def markdown(result: dict) -> str:
    lines = ["# The generic estimator, crossed", "",
             "Test AOE (deg) of the generic estimator (`bias.generic_estimator`, each log's own rate and noise, no",
             "dataset prior), its settings chosen on the training sequences of EuRoC, TUM-VI or both (the grid",
             f"`research.generic.GRIDS`: {GRIDS}; then about each online choice the wide-prior twin, the gyro noise in",
             f"motion and the heading's trust after the first rest, `STAGES`: {STAGES}), beside VQF with its defaults and the static-start bias.",
             "The rows `as shipped` are `lgc_jax/configs/generic.yaml` as the study ran: the choice on both IMUs with the",
             f"settings chosen by their own screens, `KEPT`: {KEPT} (the grids search about their defaults, off).",
             "Made by `python -m experiments.generic`.", ""]  # fmt: skip
    for ds, rows in result["test"].items():
        names = list(next(iter(rows.values())))
        lines += [f"## {ds}", "", "| row | " + " | ".join(names) + " | mean |", "|" + " --- |" * (len(names) + 2)]
        for row, by in rows.items():
            lines.append(f"| {row} | " + " | ".join(f"{by[n]:.2f}" for n in names) + f" | {np.mean(list(by.values())):.2f} |")
        lines.append("")
    lines += ["## Choices", ""] + [f"- {k}: {v}" for k, v in result["choices"].items()]
    return "\n".join(lines) + "\n"
