"""Classical gyro-bias estimators, the filters a user would pick instead of a network, as evaluation methods.

* ``fusion_offset``: the gyroscope offset (bias) estimator of the Fusion AHRS library (``imufusion.Bias``, the
  former ``FusionOffset``): while the gyro stays under a threshold for a stationary period it low-passes the
  gyro into its offset estimate. Gains: ``stationary_threshold_dps`` (deg/s), ``stationary_period_s``.
* ``mahony_bias``: the bias estimate of a Mahony complementary filter, the ``ahrs`` package's
  ``ahrs.filters.Mahony`` (``updateIMU``, gyro and accelerometer; its integral term ``b`` is the bias, fit to
  use as it is). Gains ``k_P``, ``k_I``; the filter starts from the attitude of the first accelerometer sample.
  Only the bias components the accelerometer sees (roll and pitch) are observable: yaw bias stays.
* ``vqf``, ``vqf_offline``: VQF (Laidig and Seel 2023, the ``vqf`` package), the 6D orientation filter with
  rest detection and bias estimation in rest and motion, online (``VQF.updateBatch``) and offline
  (``offlineVQF``), with the package's defaults as a new user runs it; ``vqf_wide_bias`` raises its bias clip
  (default 2 deg/s) to 6 deg/s for EuRoC's 4.5 deg/s bias. Its attitude, not a bias, is the output: the rates
  integrate from the sequence's start attitude to VQF's attitude with its heading turned to the start's (VQF's
  own heading starts at 0; its tilt is its own), so it is scored as every row is.

Mahony and imufusion are causal: the output ``w_n - b_n`` uses samples ``0..n`` only; online VQF too. ``[N, 3]``
corrected rates go through ``lgc_jax.evaluate`` like every method. The packages are optional (``pip install
'lgc_jax[baselines]'``). The gains of the first two are chosen per dataset on its training sequences only, by
the grid search ``grid_search`` (``python -m experiments.tune_baselines``, written to
``reports/baselines/gains.md``): the lowest mean AOE over the training split; VQF runs with its own defaults.
"""

from __future__ import annotations

import itertools
import typing
from collections.abc import Callable, Mapping

import numpy as np

from lgc_jax import evaluate
from lgc_jax.data import Sequence

_EXTRA = "pip install 'lgc_jax[baselines]'"


class Baseline(typing.NamedTuple):
    package: str  # the optional package it needs
    rates: Callable[..., np.ndarray]  # (t_s_N, gyro_Nx3, acc_Nx3, **gains) -> [N, 3] corrected rates
    defaults: dict  # the library's own gains: for data of no known dataset
    grid: dict  # gain -> the values the search tries
    source: str  # what it is, for results.md
    from_start: bool = False  # an attitude filter: its rates take ``rot0_3x3``, the sequence's start attitude


def _module(package: str, name: str):
    try:
        return __import__(package, fromlist=["_"])
    except ImportError:
        raise ValueError(f"the baseline {name} needs the {package.split('.')[0]} package: {_EXTRA}") from None


def _rate_hz(t_s_N) -> float:
    return 1.0 / float(np.median(np.diff(t_s_N)))


def fusion_offset_rates(t_s_N, gyro_Nx3, acc_Nx3, stationary_threshold_dps: float, stationary_period_s: float):
    """``[N, 3]`` float64 the gyro (rad/s) minus imufusion's running offset estimate; ``acc_Nx3`` is unused."""
    imufusion = _module("imufusion", "fusion_offset")
    settings = imufusion.BiasSettings()
    settings.sample_rate = _rate_hz(t_s_N)
    settings.stationary_threshold = stationary_threshold_dps
    settings.stationary_period = stationary_period_s
    bias = imufusion.Bias()
    bias.set_settings(settings)
    degrees = np.degrees(np.asarray(gyro_Nx3, np.float64))  # the library works in deg/s
    return np.radians(np.array([bias.update(g) for g in degrees], np.float64).reshape(-1, 3))


def vqf_rates(t_s_N, gyro_Nx3, acc_Nx3, rot0_3x3=None, offline: bool = False, **params):
    """``[N, 3]`` float64 rates that integrate from ``rot0_3x3`` (the attitude at sample 0) to VQF's 6D attitude
    at every later sample, its world frame turned about the vertical to ``rot0``'s heading (VQF's tilt is its
    own, its heading starts at 0). VQF's attitude after sample ``n`` is the one at ``t_{n+1}``; period 0 takes
    ``rot0`` to it. Without ``rot0``, the rates start from VQF's first attitude. ``params`` override VQF's
    defaults (e.g. ``biasClip`` in deg/s)."""
    vqf = _module("vqf", "vqf")
    from lgc_jax import integrate, so3  # JAX only for the rates, after the filter ran

    period = 1.0 / _rate_hz(t_s_N)
    dt_N = np.diff(np.asarray(t_s_N, np.float64), append=t_s_N[-1] + period)
    # VQF integrates every sample over its one period: a sample's rate scaled by its own period over that one
    # turns it by what the gyro turned (logs with gaps, as TUM-VI's, would otherwise lose those turns).
    gyro = np.ascontiguousarray(np.asarray(gyro_Nx3, np.float64) * (dt_N / period)[:, None])
    acc = np.ascontiguousarray(acc_Nx3, np.float64)
    if offline:
        out = vqf.offlineVQF(gyro, acc, None, period, params or None)
    else:
        out = vqf.VQF(period, **params).updateBatch(gyro, acc)
    rots = np.asarray(so3.quat_to_matrix_wxyz(np.asarray(out["quat6D"], np.float64)))
    if rot0_3x3 is None:
        start = rots[0]
    else:
        start = np.asarray(rot0_3x3, np.float64)
        heading = np.arctan2(start[1, 0], start[0, 0]) - np.arctan2(rots[0, 1, 0], rots[0, 0, 0])
        c, s = np.cos(heading), np.sin(heading)
        rots = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]]) @ rots
    return np.asarray(integrate.rates_between(np.concatenate([start[None], rots]), dt_N))


def mahony_bias_rates(t_s_N, gyro_Nx3, acc_Nx3, k_P: float, k_I: float):
    """``[N, 3]`` float64 the gyro (rad/s) minus the bias of ``ahrs.filters.Mahony`` after each update, with
    the real periods ``dt_n = t_{n+1} - t_n`` (the last one repeated)."""
    filters = _module("ahrs.filters", "mahony_bias")
    orientation = _module("ahrs.common.orientation", "mahony_bias")
    gyro, acc = np.asarray(gyro_Nx3, np.float64), np.asarray(acc_Nx3, np.float64)
    dt = np.diff(t_s_N, append=2 * t_s_N[-1] - t_s_N[-2])
    mahony = filters.Mahony(frequency=_rate_hz(t_s_N), k_P=k_P, k_I=k_I)
    q_wxyz = orientation.acc2q(acc[0])
    out = np.empty_like(gyro)
    for n in range(len(gyro)):
        q_wxyz = mahony.updateIMU(q_wxyz, gyr=gyro[n], acc=acc[n], dt=dt[n])
        out[n] = gyro[n] - mahony.b
    return out


BASELINES = {
    "fusion_offset": Baseline(
        "imufusion", fusion_offset_rates,
        {"stationary_threshold_dps": 3.0, "stationary_period_s": 3.0},
        {"stationary_threshold_dps": (0.5, 1.0, 2.0, 3.0, 5.0, 8.0), "stationary_period_s": (0.5, 1.0, 2.0, 3.0, 5.0)},
        "the gyro minus the offset estimate of imufusion.Bias (Fusion's FusionOffset)",
    ),
    "mahony_bias": Baseline(
        "ahrs", mahony_bias_rates,
        {"k_P": 1.0, "k_I": 0.3},
        {"k_P": (0.1, 0.3, 1.0, 3.0), "k_I": (0.001, 0.003, 0.01, 0.03, 0.1, 0.3)},
        "the gyro minus the bias estimate of ahrs.filters.Mahony (IMU update)",
    ),
    "vqf": Baseline("vqf", vqf_rates, {}, {}, "VQF 6D (vqf.VQF, its defaults, online), heading turned to the start's", True),
    "vqf_offline": Baseline("vqf", vqf_rates, {"offline": True}, {},
                            "offline VQF 6D (vqf.offlineVQF, its defaults), heading turned to the start's", True),
    "vqf_wide_bias": Baseline("vqf", vqf_rates, {"biasClip": 6.0}, {},
                              "VQF 6D online, biasClip 6 deg/s (default 2), heading turned to the start's", True),
}  # fmt: skip

# The gains chosen by grid_search on each dataset's training split (python -m experiments.tune_baselines,
# reports/baselines/gains.md); a sequence of another dataset gets the library's defaults.
GAINS: dict[str, dict[str, dict]] = {
    "fusion_offset": {
        "euroc": {"stationary_threshold_dps": 8.0, "stationary_period_s": 0.5},
        "tumvi": {"stationary_threshold_dps": 0.5, "stationary_period_s": 0.5},
    },
    "mahony_bias": {
        "euroc": {"k_P": 0.1, "k_I": 0.3},
        "tumvi": {"k_P": 3.0, "k_I": 0.001},
    },
}  # all on an edge of the grid: a wider search may do better (see reports/baselines/gains.md)


def gains(name: str, dataset: str) -> dict:
    return GAINS.get(name, {}).get(dataset, BASELINES[name].defaults)


def method(name: str, gains_of: Callable[[str], dict] | None = None) -> Callable[[Sequence], np.ndarray]:
    """The evaluation method (``Sequence`` of ``N + 1`` samples -> ``[N, 3]``) of the baseline ``name``, with
    the gains of the sequence's dataset (or ``gains_of(dataset)``)."""
    base = BASELINES[name]

    def rates(seq: Sequence) -> np.ndarray:
        g = gains_of(seq.dataset) if gains_of else gains(name, seq.dataset)
        if base.from_start:
            g = g | {"rot0_3x3": evaluate.start_attitude(seq)}
        return base.rates(seq.t[:-1], seq.gyro[:-1], seq.acc[:-1], **g)

    return rates


def methods(names: typing.Iterable[str]) -> dict[str, tuple[Callable[[Sequence], np.ndarray], str]]:
    """name -> (method, source) for ``lgc_jax.evaluate.evaluate_to_dir``; a ValueError naming the extra when a
    package is missing, or listing the baselines for an unknown name."""
    out = {}
    for name in names:
        if name not in BASELINES:
            raise ValueError(f"unknown baseline {name!r}; known: {', '.join(BASELINES)}")
        _module(BASELINES[name].package, name)
        out[name] = (method(name), f"{BASELINES[name].source}; gains chosen on the training split")
    return out


def grid_search(name: str, train_seqs: typing.Sequence[Sequence], log=print) -> dict:
    """Every gain combination of ``BASELINES[name].grid`` scored on ``train_seqs`` with the evaluation
    protocol: ``{"grid": [{"gains", "aoe_deg": {seq: deg}, "mean_aoe_deg"}], "best": gains}``, best = the lowest
    mean AOE."""
    windows = [evaluate.evaluation_window(s) for s in train_seqs]
    refs = [evaluate.reference(w) for w in windows]
    grid = BASELINES[name].grid
    rows = []
    for values in itertools.product(*grid.values()):
        g = dict(zip(grid, values))
        run = method(name, lambda _, g=g: g)
        aoe = {w.name: evaluate.score(r, evaluate.attitude(w, run(w)))["aoe_deg"] for w, r in zip(windows, refs)}
        rows.append({"gains": g, "aoe_deg": aoe, "mean_aoe_deg": float(np.mean(list(aoe.values())))})
        log(f"  {name} {g}: mean AOE {rows[-1]['mean_aoe_deg']:.2f} deg")
    best = min(rows, key=lambda r: r["mean_aoe_deg"])
    return {"grid": rows, "best": best["gains"]}


def tuned(searches: Mapping[str, Mapping[str, dict]]) -> dict:
    """``GAINS`` as ``searches`` (name -> dataset -> grid_search result) found them, to compare with the code."""
    return {name: {dataset: r["best"] for dataset, r in by.items()} for name, by in searches.items()}


def gains_markdown(searches: Mapping[str, Mapping[str, dict]]) -> str:
    """gains.md: per baseline and dataset, the mean training AOE of every grid point, the chosen gains first."""
    lines = ["# Gains of the classical baselines, chosen on the training sequences", ""]
    for name, by in searches.items():
        for dataset, result in by.items():
            rows = sorted(result["grid"], key=lambda r: r["mean_aoe_deg"])
            seqs = list(rows[0]["aoe_deg"])
            lines += [f"## `{name}` on {dataset} (train: {', '.join(seqs)})", "", f"Chosen: `{result['best']}`", ""]
            header = list(rows[0]["gains"]) + ["mean AOE (deg)"] + seqs
            lines += ["| " + " | ".join(header) + " |", "|" + " --- |" * len(header)]
            for r in rows:
                cells = [f"{v:g}" for v in r["gains"].values()] + [f"{r['mean_aoe_deg']:.2f}"]
                lines.append("| " + " | ".join(cells + [f"{r['aoe_deg'][s]:.2f}" for s in seqs]) + " |")
            lines.append("")
    return "\n".join(lines)
