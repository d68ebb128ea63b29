"""Classical gyro-bias estimators, the filters a user would pick instead of a network, as evaluation methods.

* ``fusion_offset``: the gyroscope offset (bias) estimator of the Fusion AHRS library (``imufusion.Bias``, the
  former ``FusionOffset``): while the gyro stays under a threshold for a stationary period it low-passes the
  gyro into its offset estimate. Gains: ``stationary_threshold_dps`` (deg/s), ``stationary_period_s``.
* ``mahony_bias``: the bias estimate of a Mahony complementary filter, the ``ahrs`` package's
  ``ahrs.filters.Mahony`` (``updateIMU``, gyro and accelerometer; its integral term ``b`` is the bias, fit to
  use as it is). Gains ``k_P``, ``k_I``; the filter starts from the attitude of the first accelerometer sample.
  Only the bias components the accelerometer sees (roll and pitch) are observable: yaw bias stays.

Both are causal: the output ``w_n - b_n`` uses samples ``0..n`` only, and ``[N, 3]`` corrected rates go
through ``lgc_jax.evaluate`` like every method. Both packages are optional (``pip install
'lgc_jax[baselines]'``). The gains are chosen per dataset on its training sequences only, by the grid search
``grid_search`` (``python -m experiments.tune_baselines``, written to ``reports/baselines/gains.md``): the
lowest mean AOE over the training split.
"""

from __future__ import annotations

import itertools
import typing
from collections.abc import Callable, Mapping

import numpy as np

from lgc_jax.data import Sequence

_EXTRA = "pip install 'lgc_jax[baselines]'"


class Baseline(typing.NamedTuple):
    package: str  # the optional package it needs
    rates: Callable[..., np.ndarray]  # (t_s_N, gyro_Nx3, acc_Nx3, **gains) -> [N, 3] corrected rates
    defaults: dict  # the library's own gains: for data of no known dataset
    grid: dict  # gain -> the values the search tries
    source: str  # what it is, for results.md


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
    return GAINS[name].get(dataset, BASELINES[name].defaults)


def method(name: str, gains_of: Callable[[str], dict] | None = None) -> Callable[[Sequence], np.ndarray]:
    """The evaluation method (``Sequence`` of ``N + 1`` samples -> ``[N, 3]``) of the baseline ``name``, with
    the gains of the sequence's dataset (or ``gains_of(dataset)``)."""
    base = BASELINES[name]

    def rates(seq: Sequence) -> np.ndarray:
        g = gains_of(seq.dataset) if gains_of else gains(name, seq.dataset)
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
    from lgc_jax import evaluate  # here: the gains above need no JAX

    windows = [evaluate.evaluation_window(s) for s in train_seqs]
    refs = [evaluate.reference(w) for w in windows]
    grid = BASELINES[name].grid
    rows = []
    for values in itertools.product(*grid.values()):
        g = dict(zip(grid, values))
        run = method(name, lambda _: g)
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
