"""Choosing a bias estimator's settings on the training sequences only (issue #12: no test data in any choice).

    fits = training_fits(rates_of, train_windows)                    # best constant bias of the input, per window
    estimator, trace = tune(rates_of, train_windows, fits, covariance=True)  # coordinate search of each form (Search)

``rates_of(window) -> [N, 3]`` is the input the estimator will follow: the raw gyro, or a network's output.
The objective is the mean AOE over the training windows (SPEC.md section 5), as the test will score it.
"""

from __future__ import annotations

import dataclasses
import json
import typing
from collections.abc import Mapping
from pathlib import Path

import numpy as np

from lgc_jax import bias, data, evaluate, losses, model, pretrained, runs, train
from lgc_jax import config as config_lib
from lgc_jax.data import Sequence
from lgc_jax.runs import Weights

RatesOf = typing.Callable[[Sequence], np.ndarray]


def window_key(window: Sequence) -> tuple[str, int, float]:
    """What tells windows apart: a slice keeps its sequence's name, so the name, the length and the first stamp."""
    return window.name, window.n, float(window.t[0])


def tails_of(windows: typing.Sequence[Sequence], start: int | None) -> list[Sequence]:
    """Each window from sample ``start`` on, as scored (segments that start in motion, as the validation tails
    do); none for ``start=None``."""
    return [] if start is None else [evaluate.evaluation_window(w.slice(start, w.n)) for w in windows]


def lookup(windows: typing.Sequence[Sequence], inputs: typing.Sequence[np.ndarray]) -> RatesOf:
    """``rates_of(window)``: the one of ``inputs`` computed for that window (``window_key``; computed once, used
    often). A window it was not built from is a KeyError naming it."""
    by_key = {window_key(w): x for w, x in zip(windows, inputs)}

    def rates_of(window: Sequence) -> np.ndarray:
        key = window_key(window)
        if key not in by_key:
            raise KeyError(f"no input computed for {window.name} ({window.n} samples from t = {key[2]:.3f} s)")
        return by_key[key]

    return rates_of


# The values tried per setting; dotted names reach into RestConfig. One sweep changes one setting at a time.
ONLINE_SPACE = {
    "block": (10, 25, 50, 100, 200),
    "gravity_std": (0.01, 0.02, 0.05, 0.1, 0.3, 1.0),  # the largest: almost no gravity update
    "gravity_gate": (0.3, 1.0, 3.0),
    "prior_std": (0.0001, 0.0002, 0.0005, 0.001, 0.002, 0.005),  # the smallest: almost the prior alone
    "prior_weight": (0.0, 0.5, 1.0),
    "bias_walk": (2e-6, 2e-5, 1e-4, 3e-4),
    "gyro_noise": (2e-4, 5e-4, 2e-3, 5e-3),
    "rest_std": (0.001, 0.002, 0.005),
    "rest.gyro_std": (0.01, 0.02, 0.04),
    "rest.bias_range": (0.003, 0.005, 0.01, 0.02),
    "velocity_std": (0.0, 0.5, 1.0, 2.0),  # 0: no velocity update
    "velocity_time": (0.1, 0.3, 1.0, 3.0, 10.0),
    "tilt_std": (0.005, 0.01, 0.02, 0.05, 0.1),  # the first tilt's spread: the attitude form starts at a known one
}
OFFLINE_SPACE = {
    "window": (500, 1000, 2000, 4000),
    "gravity_std": (0.003, 0.01, 0.03, 0.1),
    "rest_std": (0.001, 0.002, 0.005, 0.01),
    "prior_std": (0.001, 0.002, 0.005, 0.01, 0.03),
    "prior_std_no_rest": (0.0, 0.001, 0.002, 0.005, 0.01),  # 0: prior_std; only logs with no rest feel it
    "prior_weight": (0.0, 0.5, 1.0),
    "rest.gyro_std": (0.01, 0.02, 0.04),
    "rest.bias_range": (0.003, 0.005, 0.01, 0.02),
    "rest.acc_std": (0.15, 0.3, 0.6),
    "rest.acc_norm": (0.05, 0.1, 0.2),
}
SPACES = {"online": ONLINE_SPACE, "offline": OFFLINE_SPACE, "smoother": ONLINE_SPACE, "attitude": ONLINE_SPACE}
DEFAULTS = bias.BiasEstimator()  # where a search starts unless told (frozen: safe to share)
TAILS_FROM = config_lib.ExperimentConfig().data.val_start  # the validation tails' first sample (--with-tails)


@dataclasses.dataclass(frozen=True)
class Search:
    """How ``tune`` (and ``nested_scores`` around it) searches: which ``forms``, how many ``sweeps`` of the
    coordinate search, over which ``settings`` (None: all of ``SPACES``; ``spaces``); with ``rest_offset`` /
    ``acc_bias`` every config tried has its rest offset / accelerometer bias measured on the other windows (with
    ``acc_bias_after`` the search runs without the accelerometer bias, and the result's filters take the one
    measured on all the windows); with
    ``tails_from`` each window's tail from that sample (a segment that starts in motion, as the validation
    tails do) is scored too; with ``bag`` (the attitude form alone) the result's attitude form is the mean over
    the choices made with each window left out in turn (``bagged``, ``fold_choices``)."""

    forms: tuple[str, ...] = tuple(SPACES)
    sweeps: int = 2
    settings: tuple[str, ...] | None = None
    rest_offset: bool = False
    acc_bias: bool = False
    tails_from: int | None = None
    bag: bool = False
    acc_bias_after: bool = False

    def __post_init__(self):
        if self.acc_bias and self.acc_bias_after:
            raise ValueError("acc_bias (searched with it) and acc_bias_after (taken out after the search): one or the other")
        if self.bag and tuple(self.forms) != ("attitude",):
            raise ValueError(f"bag: only the attitude form is bagged; search it alone (forms {self.forms})")

    def flags(self, start=None) -> str:
        """The ``tune_bias`` flags that repeat this search from ``start`` (those at their default omitted)."""
        return ((f" --start {start}" if start else "") + (f" --sweeps {self.sweeps}" if self.sweeps != 2 else "")
                + ("" if tuple(self.forms) == tuple(SPACES) else f" --forms {' '.join(self.forms)}")
                + (" --rest-offset" if self.rest_offset else "") + (" --acc-bias" if self.acc_bias else "")
                + (" --acc-bias after" if self.acc_bias_after else "")
                + (f" --settings {' '.join(self.settings)}" if self.settings else "")
                + (" --with-tails" if self.tails_from is not None else "") + (" --bag" if self.bag else ""))


def spaces(settings: typing.Sequence[str] | None = None) -> dict[str, dict]:
    """``SPACES`` with each form's search restricted to ``settings`` (all when None): fewer free settings
    fit a few training sequences less closely (the nested score judges whether that helps)."""
    if settings is None:
        return SPACES
    known = {name for space in SPACES.values() for name in space}
    unknown = sorted(set(settings) - known)
    if unknown:
        raise ValueError(f"settings: unknown {', '.join(unknown)}; known: {', '.join(sorted(known))}")
    return {form: {k: v for k, v in space.items() if k in settings} for form, space in SPACES.items()}


def training_fits(rates_of: RatesOf, windows: typing.Sequence[Sequence]) -> np.ndarray:
    """``[W, 3]`` ``evaluate.fitted_bias`` of the input on each window (fits to its ground truth)."""
    return np.array([evaluate.fitted_bias(w, rates_of(w)) for w in windows])


def prior_from(fits_Wx3: np.ndarray, covariance: bool) -> dict:
    """``BiasEstimator`` fields ``{"prior", "prior_cov"}``: the mean of the fits and, with ``covariance``,
    their sample covariance across windows (needs >= 2; empty otherwise)."""
    fits_Wx3 = np.asarray(fits_Wx3, np.float64)
    cov = np.cov(fits_Wx3, rowvar=False) if covariance and len(fits_Wx3) > 1 else None
    return {"prior": tuple(float(x) for x in fits_Wx3.mean(axis=0)),
            "prior_cov": () if cov is None else tuple(tuple(float(x) for x in row) for row in cov)}


def refit_prior(base: bias.BiasEstimator, rates_of: RatesOf, windows: typing.Sequence[Sequence],
                fits_Wx3: np.ndarray | None = None) -> bias.BiasEstimator:
    """``base``'s settings for the input ``rates_of`` (a network's output): its prior measured on ``windows``
    (with a covariance when ``base`` has one), and each form's ``prior_weight`` chosen again on their held-out
    score. The shrinkage tuned for the raw gyro's prior need not suit a network's. A form with a rest offset
    has it measured again on the input (``rest_offsets``, held out while chosen), or dropped, whichever scores
    better: a network may already take the rest apart from the flight. ``fits_Wx3``: the input's
    ``training_fits`` on ``windows``, when the caller has them."""
    inputs = [np.asarray(rates_of(w), np.float64) for w in windows]
    fits = training_fits(lookup(windows, inputs), windows) if fits_Wx3 is None else fits_Wx3
    covariance = bool(base.prior_cov)
    offsets_of = held_out_rest_offsets(inputs, windows, fits, where_set=True)
    objectives = held_out_objectives(windows, inputs, held_out_priors(fits, covariance), base, offsets_of)
    def candidates(form: str) -> list:
        weighted = [dataclasses.replace(getattr(base, form), prior_weight=w) for w in SPACES[form]["prior_weight"]]
        return weighted + [_replace(cfg, "rest.offset", (0.0, 0.0, 0.0)) for cfg in weighted if any(cfg.rest.offset)]

    chosen = {form: min(candidates(form), key=objectives[form]) for form in objectives if form in base.forms}
    chosen = {form: measured_rest_offset(cfg, inputs, windows, fits) if any(cfg.rest.offset) else cfg
              for form, cfg in chosen.items()}
    return with_forms(dataclasses.replace(base, **prior_from(fits, covariance)), chosen)


def network_estimator(loss: losses.LossConfig, dataset: str) -> bias.BiasEstimator:
    """The estimator that follows a network trained with ``loss``, before ``fitted_to_network``: the one it was
    trained through (``train.through_estimator``), else the dataset's."""
    return train.through_estimator(loss) if loss.through_filter else bias.dataset_estimator(dataset)


def fitted_to_network(cfg: config_lib.ExperimentConfig, estimator: bias.BiasEstimator, rates_of: RatesOf,
                      windows: typing.Sequence[Sequence]) -> bias.BiasEstimator:
    """``network_estimator(cfg.loss, ...)`` as it follows the network ``rates_of`` trained with ``cfg`` on
    ``windows``' sequences: as trained when the network was trained through it; else its prior refit on the
    network's output on ``windows`` (``refit_prior``) and its velocity updates' trust chosen on their validation
    tails, which the network did not train on (``velocity_trust``)."""
    return estimator if cfg.loss.through_filter else refit_to_network(estimator, rates_of, windows, cfg.data.val_start)


def refit_to_network(base: bias.BiasEstimator, rates_of: RatesOf, windows: typing.Sequence[Sequence],
                     val_start: int) -> bias.BiasEstimator:
    """``base`` refit to a network's output ``rates_of``: its prior on ``windows`` (``refit_prior``), its velocity
    updates' trust on their tails from sample ``val_start`` on (``velocity_trust``), which no training window reached."""
    tails = tails_of([w for w in windows if w.n > val_start + evaluate.MULTIPLE], val_start)
    return velocity_trust(refit_prior(base, rates_of, windows), rates_of, tails)


# Factors on a filter's velocity_std (0: no velocity update) tried after a network: the velocity model's heading
# and bias corrections were tuned against the raw gyro's drift, and undo a network that already takes most of it
# out (session 33, reports/end_to_end/network-filter-trust.py: TUM-VI's rooms 1 and 6, 1.96 / 2.07 -> 0.88 / 0.67).
VELOCITY_TRUST = (1.0, 2.0, 4.0, 8.0, 0.0)


def velocity_trust(estimator: bias.BiasEstimator, rates_of: RatesOf, tails: typing.Sequence[Sequence]) -> bias.BiasEstimator:
    """``estimator`` with each form that has a velocity update (``velocity_std > 0``) given the factor of
    ``VELOCITY_TRUST`` on its ``velocity_std`` whose mean AOE over ``tails`` (of ``rates_of``'s output) is lowest;
    unchanged without tails."""
    if not tails:
        return estimator
    inputs = lookup(tails, [np.asarray(rates_of(t), np.float64) for t in tails])
    chosen = {}
    for form in estimator.forms:
        config = getattr(estimator, form, None)
        if not getattr(config, "velocity_std", 0.0):
            continue
        trials = [dataclasses.replace(config, velocity_std=config.velocity_std * factor) for factor in VELOCITY_TRUST]
        scores = [mean_aoe(tails, [evaluate.with_bias(inputs, with_forms(estimator, {form: trial}), form)(t) for t in tails])
                  for trial in trials]
        chosen[form] = trials[int(np.argmin(scores))]
    return with_forms(estimator, chosen) if chosen else estimator


def rest_offsets(config, inputs: typing.Sequence[np.ndarray], windows: typing.Sequence[Sequence],
                 fits_Wx3: np.ndarray) -> np.ndarray:
    """``[W, 3]`` per window, the mean input over the blocks that a form's ``config`` takes for rest (its
    ``rest`` detection, in its blocks: the filter's ``block``, the offline fit's ``rest.block``; expected
    bias the mean fit) less the window's fit; NaN rows for windows with no rest."""
    online = isinstance(config, bias.OnlineConfig)
    m = config.block if online else config.rest.block
    acc_bias = np.asarray(config.acc_bias) if online else np.zeros(3)  # the filter detects rest on acc less its bias
    detect = dataclasses.replace(config.rest, offset=(0.0, 0.0, 0.0))
    expected = np.asarray(fits_Wx3).mean(axis=0)
    rows = []
    for x, w, fit in zip(inputs, windows, fits_Wx3):
        gyro, acc = (bias.blocks(np.asarray(a, np.float64), m) for a in (x, w.acc[: len(x)] - acc_bias))
        at_rest = np.asarray(bias.rest_blocks(detect, gyro, acc, expected))
        rows.append(gyro[at_rest].mean(axis=(0, 1)) - fit if at_rest.any() else np.full(3, np.nan))
    return np.array(rows)


def with_rest_offset(config, offsets_Wx3: np.ndarray):
    """``config`` with ``rest.offset`` the mean of the windows' ``rest_offsets`` that have rest (zero if none)."""
    measured = offsets_Wx3[~np.isnan(offsets_Wx3).any(axis=1)]
    offset = tuple(float(x) for x in measured.mean(axis=0)) if len(measured) else (0.0, 0.0, 0.0)
    return _replace(config, "rest.offset", offset)


def measured_rest_offset(config, inputs: typing.Sequence[np.ndarray], windows: typing.Sequence[Sequence],
                         fits_Wx3: np.ndarray):
    """``config`` with the rest offset measured on all ``windows`` (``rest_offsets``, ``with_rest_offset``)."""
    return with_rest_offset(config, rest_offsets(config, inputs, windows, fits_Wx3))


def held_out_rest_offsets(inputs: typing.Sequence[np.ndarray], windows: typing.Sequence[Sequence], fits_Wx3: np.ndarray,
                          where_set: bool = False):
    """``offsets_of(config) -> [config for each window]``, each with the rest offset of the *other* windows;
    with ``where_set``, only a config that has a rest offset is measured again (on this input), others kept."""
    def offsets_of(config) -> list:
        if where_set and not any(config.rest.offset):
            return [config] * len(windows)
        offsets = rest_offsets(config, inputs, windows, fits_Wx3)
        return [with_rest_offset(config, np.delete(offsets, i, axis=0)) for i in range(len(windows))]

    return offsets_of


def accelerometer_biases(windows: typing.Sequence[Sequence], seconds: float = 1.0) -> np.ndarray:
    """``[W, 3]`` m/s^2 per window: the constant body-frame accelerometer bias ``b`` that best explains (least
    squares) each ``seconds`` block's mean world specific force, ``mean R (a - b)``, by the ground truth's:
    ``(v_end - v_start) / T + g e_z``, the velocities by central differences of ``p_gt``. Blocks where the
    ground truth has a gap are left out. Uses the ground truth: for training windows only."""
    rows = []
    for w in windows:
        ref = evaluate.reference(w)
        t, p = np.asarray(w.t, np.float64), np.asarray(w.p_gt, np.float64)
        m = max(2, round(seconds / np.median(np.diff(t))))
        lhs, rhs = [], []
        for start in range(1, len(t) - m - 1, m):
            end = start + m
            if not w.gt_valid[start - 1 : end + 2].all():
                continue
            v_start, v_end = ((p[i + 1] - p[i - 1]) / (t[i + 1] - t[i - 1]) for i in (start, end))
            truth = (v_end - v_start) / (t[end] - t[start]) + np.array([0.0, 0.0, bias.GRAVITY])
            rots = ref.rots[start:end]
            lhs.append(rots.mean(axis=0))  # mean R b = (mean R) b
            rhs.append(np.einsum("nij,nj->ni", rots, np.asarray(w.acc[start:end], np.float64)).mean(axis=0) - truth)
        if not lhs:
            raise ValueError(f"{w.name}: no {seconds:g} s block of unbroken ground truth to measure the accelerometer bias on")
        rows.append(np.linalg.lstsq(np.concatenate(lhs), np.concatenate(rhs), rcond=None)[0])
    return np.array(rows)


def with_acc_bias(config, biases_Wx3: np.ndarray):
    """An online ``config`` with ``acc_bias`` the mean of the windows' ``accelerometer_biases``."""
    return dataclasses.replace(config, acc_bias=tuple(float(x) for x in np.asarray(biases_Wx3).mean(axis=0)))


def held_out_priors(fits_Wx3: np.ndarray, covariance: bool) -> list[dict]:
    """Window ``i``'s prior from the other windows' fits: tuning scores each training sequence with a prior
    it did not shape, as a test sequence will be. Needs >= 2 windows (one alone has no other to take it from)."""
    if len(fits_Wx3) < 2:
        raise ValueError(f"a held-out prior needs >= 2 windows, got {len(fits_Wx3)}: a search needs >= 2 sequences")
    return [prior_from(np.delete(fits_Wx3, i, axis=0), covariance) for i in range(len(fits_Wx3))]


def with_forms(estimator: bias.BiasEstimator, configs: dict) -> bias.BiasEstimator:
    """``estimator`` with the forms' configs replaced (``{form: config}``); a new ``attitude`` drops the
    ``attitude_bag``, which would otherwise stand in for it."""
    bag = {"attitude_bag": ()} if "attitude" in configs else {}
    return dataclasses.replace(estimator, **configs, **bag)


def bagged(estimator: bias.BiasEstimator, folds: typing.Sequence[bias.BiasEstimator]) -> bias.BiasEstimator:
    """``estimator`` with the attitude forms of ``folds`` (``fold_choices``) as its ``attitude_bag``."""
    return dataclasses.replace(estimator, attitude_bag=tuple(f.attitude for f in folds))


def form_config(estimator: bias.BiasEstimator, form: str):
    """The settings of one of ``estimator``'s forms; one it lacks (``attitude``) starts from its online filter's."""
    return getattr(estimator, form) or estimator.online


def _replace(config, name: str, value):
    head, _, rest = name.partition(".")
    if rest:
        return dataclasses.replace(config, **{head: _replace(getattr(config, head), rest, value)})
    return dataclasses.replace(config, **{head: value})


def _get(config, name: str):
    for part in name.split("."):
        config = getattr(config, part)
    return config


def coordinate_search(objective, config, space: dict, sweeps: int = 2, log=print):
    """Minimises ``objective(config) -> float`` one setting at a time over ``space``; ``(config, trace)`` with
    ``trace`` a list of ``(setting, value, objective)`` for every configuration tried."""
    best = objective(config)
    trace = [("start", None, best)]
    log(f"start: {best:.3f}")
    for _ in range(sweeps):
        improved = False
        for name, values in space.items():
            for value in values:
                if value == _get(config, name):
                    continue
                candidate = _replace(config, name, value)
                score = objective(candidate)
                trace.append((name, value, score))
                log(f"  {name} = {value}: {score:.3f}")
                if score < best - 1e-3:
                    best, config, improved = score, candidate, True
        if not improved:
            break
    return config, trace


def mean_aoe(windows: typing.Sequence[Sequence], rates: typing.Sequence[np.ndarray]) -> float:
    """Mean AOE (deg) of per-window corrected rates, integrated from each window's first ground truth."""
    return float(np.mean([evaluate.score(evaluate.reference(w), evaluate.attitude(w, r))["aoe_deg"] for w, r in zip(windows, rates)]))


def held_out_objectives(windows: typing.Sequence[Sequence], inputs: typing.Sequence[np.ndarray], priors: typing.Sequence[dict],
                        start: bias.BiasEstimator, offsets_of=None) -> dict:
    """``{form: f}``, ``f(config) -> mean AOE`` over ``windows`` of ``start`` with that form's config, each
    window's input (``inputs``) corrected with its own prior (``priors``: ``held_out_priors``) and, given
    ``offsets_of`` (``held_out_rest_offsets``), the rest offset measured for the config on the other windows."""
    held_out = [dataclasses.replace(start, **prior) for prior in priors]
    dts, rot0s = [np.diff(w.t) for w in windows], [evaluate.start_attitude(w) for w in windows]

    def objective(form: str):
        def score(cfg) -> float:
            cfgs = offsets_of(cfg) if offsets_of else [cfg] * len(windows)
            ests = [with_forms(e, {form: c}) for e, c in zip(held_out, cfgs)]
            rates = [e.rates(form, x, w.acc, d, rot0) for e, x, w, d, rot0 in zip(ests, inputs, windows, dts, rot0s)]
            return mean_aoe(windows, rates)

        return score

    return {form: objective(form) for form in SPACES}


def tune(rates_of: RatesOf, windows: typing.Sequence[Sequence], fits_Wx3: np.ndarray, covariance: bool,
         search: Search = Search(), start: bias.BiasEstimator = DEFAULTS, log=print):
    """``(BiasEstimator, {form: trace})``: each of ``search.forms`` searched on ``windows`` from ``start``'s
    settings, every window scored with its held-out prior (``held_out_priors``); the other forms keep ``start``'s.
    The estimator's prior is ``prior_from`` all the fits. A tail (``search.tails_from``) is scored with its
    window's prior. With ``search.rest_offset``, every config tried has its rest offset measured on the other
    windows (``held_out_rest_offsets``), and each searched form of the result on all of them; with
    ``search.acc_bias`` the same for the filters' accelerometer bias (``accelerometer_biases``)."""
    rest_offset, acc_bias = search.rest_offset, search.acc_bias
    scored, priors = list(windows), held_out_priors(fits_Wx3, covariance)
    if search.tails_from is not None:
        scored += tails_of(windows, search.tails_from)
        priors += priors
    inputs = [np.asarray(rates_of(w), np.float64) for w in scored]
    whole = inputs[: len(windows)]
    repeat = len(scored) // len(windows)  # a tail is measured as its window
    rest_of = held_out_rest_offsets(whole, windows, fits_Wx3) if rest_offset else (lambda cfg: [cfg] * len(windows))
    acc_biases = accelerometer_biases(windows) if acc_bias or search.acc_bias_after else None

    def offsets_of(cfg) -> list:
        cfgs = rest_of(cfg)
        if acc_bias and isinstance(cfg, bias.OnlineConfig):
            cfgs = [with_acc_bias(c, np.delete(acc_biases, i, axis=0)) for i, c in enumerate(cfgs)]
        return cfgs * repeat

    objectives = held_out_objectives(scored, inputs, priors, start, offsets_of)
    searched = spaces(search.settings)
    chosen, traces = {}, {}
    for form in search.forms:
        log(f"{form}:")
        chosen[form], traces[form] = coordinate_search(objectives[form], form_config(start, form), searched[form], search.sweeps, log)
    if rest_offset:
        chosen = {form: measured_rest_offset(cfg, whole, windows, fits_Wx3) for form, cfg in chosen.items()}
    if acc_biases is not None:
        chosen = {form: with_acc_bias(cfg, acc_biases) if isinstance(cfg, bias.OnlineConfig) else cfg for form, cfg in chosen.items()}
    return with_forms(dataclasses.replace(start, **prior_from(fits_Wx3, covariance)), chosen), traces


def nested_scores(rates_of: RatesOf, windows: typing.Sequence[Sequence], fits_Wx3: np.ndarray, covariance: bool,
                  search: Search = Search(), start: bias.BiasEstimator = DEFAULTS, log=print) -> dict:
    """Leave-one-sequence-out around the whole search: ``{form: {window: AOE}}``, window ``i`` scored with the
    settings that ``tune`` (``search``) chose on the *other* windows (from ``start``) and the prior of the other
    windows. With ``search.tails_from`` each search scores the other windows' tails too, and window ``i``'s tail
    is scored beside it (key ``"<name> tail"``): twice the segments to judge by.

    ``tune``'s own score is held out only for the prior: every window also chose the settings it is scored
    with, so a search over a dozen settings on a few sequences flatters itself. This score does not, and is
    what a test sequence can expect of the search; it tells the forms apart without test data.
    """
    priors = held_out_priors(fits_Wx3, covariance)
    tails = tails_of(windows, search.tails_from)
    input_of = lookup([*windows, *tails], [np.asarray(rates_of(w), np.float64) for w in [*windows, *tails]])  # once
    scores: dict[str, dict[str, float]] = {form: {} for form in search.forms}
    for i, (window, chosen) in enumerate(zip(windows, fold_choices(input_of, windows, fits_Wx3, covariance, search, start, log))):
        for label, part in [(window.name, window)] + ([(f"{window.name} tail", tails[i])] if tails else []):
            objectives = held_out_objectives([part], [input_of(part)], [priors[i]], chosen)
            for form in search.forms:
                scores[form][label] = objectives[form](getattr(chosen, form))
                log(f"  {form} ({label}): {scores[form][label]:.3f}")
    return scores


def fold_choices(rates_of: RatesOf, windows: typing.Sequence[Sequence], fits_Wx3: np.ndarray, covariance: bool,
                 search: Search = Search(), start: bias.BiasEstimator = DEFAULTS, log=print) -> list[bias.BiasEstimator]:
    """``[W]`` what ``tune`` (``search``, from ``start``) chooses with window ``i`` left out: the folds that
    ``nested_scores`` scores, and the members of a bag (``bagged``). The search itself is not bagged."""
    one = dataclasses.replace(search, bag=False)
    chosen = []
    for i, window in enumerate(windows):
        log(f"without {window.name}")
        others = [w for j, w in enumerate(windows) if j != i]
        chosen.append(tune(rates_of, others, np.delete(fits_Wx3, i, axis=0), covariance, one, start, log=lambda _: None)[0])
    return chosen


def bagged_nested_scores(rates_of: RatesOf, windows: typing.Sequence[Sequence], fits_Wx3: np.ndarray, covariance: bool,
                         search: Search, start: bias.BiasEstimator = DEFAULTS, log=print) -> dict:
    """Leave-one-out twice (reports/bias/bagging.md): ``{row: {window: AOE}}`` of the attitude form, window ``i``
    scored with its prior from the other windows and with ``attitude``, what ``tune`` chose on the other windows
    (as ``nested_scores``); ``attitude bag``, the bag of the ``fold_choices`` of the other windows (each leaves
    one more out); ``attitude median``, one config with each searched setting the median of those choices (an
    integer one rounded; with ``search.rest_offset`` its rest offset their mean). None of them saw window ``i``."""
    if len(windows) < 4:
        raise ValueError(f"bagged nested scores need >= 4 windows (a search on fewer than 2 has no held-out prior), got {len(windows)}")
    one = dataclasses.replace(search, bag=False)
    settings = list(spaces(one.settings)["attitude"])
    priors = held_out_priors(fits_Wx3, covariance)
    inputs = [np.asarray(rates_of(w), np.float64) for w in windows]
    input_of = lookup(windows, inputs)
    scores: dict[str, dict[str, float]] = {"attitude": {}, "attitude bag": {}, "attitude median": {}}
    for i, window in enumerate(windows):
        others, fits = [w for j, w in enumerate(windows) if j != i], np.delete(fits_Wx3, i, axis=0)
        log(f"without {window.name}:")
        single = tune(input_of, others, fits, covariance, one, start, log=lambda _: None)[0]
        folds = fold_choices(input_of, others, fits, covariance, one, start, log=lambda _: None)
        median = single.attitude
        for name in settings:
            value = float(np.median([_get(f.attitude, name) for f in folds]))
            median = _replace(median, name, round(value) if isinstance(_get(median, name), int) else value)
        if one.rest_offset:
            median = _replace(median, "rest.offset", tuple(float(x) for x in np.mean([f.attitude.rest.offset for f in folds], axis=0)))
        rows = {"attitude": single, "attitude bag": bagged(single, folds), "attitude median": with_forms(single, {"attitude": median})}
        dt, rot0 = np.diff(window.t), evaluate.start_attitude(window)
        for row, est in rows.items():
            rates = dataclasses.replace(est, **priors[i]).rates("attitude", inputs[i], window.acc, dt, rot0)
            scores[row][window.name] = mean_aoe([window], [rates])
            log(f"  {row}: {scores[row][window.name]:.3f}")
    return scores


# --- files ---------------------------------------------------------------------------------------------------

def estimator_fields(estimator: bias.BiasEstimator) -> dict:
    """The fields that make an estimator a model's own (``dataclasses.replace(base, **fields)`` rebuilds it): its
    prior and its forms' settings (for a refit, the dataset's with ``prior_weight`` chosen for the model's
    output: ``refit_prior``)."""
    return {f.name: getattr(estimator, f.name) for f in dataclasses.fields(estimator)}


def model_priors(models: Mapping[str, tuple[model.ModelConfig, Weights]], dataset: str, data_dir=None, given=None,
                 val_start: int = config_lib.DataConfig().val_start) -> dict:
    """name -> the estimator fields of each model's output (``estimator_fields``): ``given[name]``, else measured
    on the training sequences of ``dataset`` (``refit_to_network`` of the dataset's estimator; ``val_start``: where
    the models' validation tails begin)."""
    given, out, windows = dict(given or {}), {}, None
    base = bias.dataset_estimator(dataset)
    for name, (cfg, weights) in models.items():
        if name in given:
            out[name] = dict(given[name])
            continue
        windows = windows or [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
        out[name] = estimator_fields(refit_to_network(base, evaluate.network(cfg, weights), windows, val_start))
    return out


def _trace_markdown(title: str, traces: dict, estimator: bias.BiasEstimator) -> str:
    lines = [f"# {title}", "", "Mean AOE (deg) over the training sequences of every setting tried (coordinate search,",
             "one setting changed at a time from the best so far), each sequence scored with the prior measured",
             "on the other training sequences (held out: its own bias shapes none of its score).", ""]
    for form, trace in traces.items():
        lines += [f"## {form}", "", "| setting | value | mean AOE |", "| --- | --- | --- |"]
        lines += [f"| {name} | {'' if value is None else value} | {score:.3f} |" for name, value, score in trace]
        lines += ["", f"Chosen: `{getattr(estimator, form)}`", ""]
    return "\n".join(lines)


def input_to_tune(weights: str | None = None, run: Path | None = None) -> tuple[RatesOf, str]:
    """The input an estimator is tuned to follow, and its description: the shipped ``weights``' output, the
    best weights of ``run``'s, else the raw gyro (cross-fitted outputs: ``crossfit.out_of_fold``)."""
    if weights or run:
        model_cfg, model_weights = (pretrained.load(weights)[:2] if weights else runs.load_best_weights(run))
        return evaluate.network(model_cfg.model, model_weights), f"the output of {weights or run}"
    return evaluate.raw_gyro, "the raw gyro"


def tune_and_write(dataset: str, out: Path, report: Path, rates_of: RatesOf, what: str, search: Search = Search(),
                   data_dir=None, covariance: bool = True, start: Path | None = None,
                   cross_fitted: typing.Sequence[Path] = ()) -> bias.BiasEstimator:
    """Prior and settings for ``rates_of`` (``input_to_tune``, or the out-of-fold outputs of the fold runs
    ``cross_fitted``: ``crossfit.out_of_fold``), described as ``what``, on the training split of ``dataset``,
    chosen by ``search`` (``tune``) started from the settings in ``start`` (YAML; default: the dataclasses'
    defaults)."""
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
    fits = training_fits(rates_of, windows)
    start_estimator = bias.load_estimator(start) if start else DEFAULTS
    estimator, traces = tune(rates_of, windows, fits, covariance, search, start_estimator)
    if search.bag:
        estimator = bagged(estimator, fold_choices(rates_of, windows, fits, covariance, search, start_estimator))
    names = ", ".join(w.name for w in windows)
    how = (f"--dataset {dataset}" + ("" if covariance else " --no-prior-cov") + search.flags(start)
           + (f" --cross-fitted {' '.join(map(str, cross_fitted))}" if cross_fitted else ""))
    header = (f"Bias estimator for {what} on {dataset}, chosen on the training sequences only ({names}),\n"
              f"each scored with the prior of the others, by `python -m experiments.tune_bias {how}`; the search: {report}.")
    bias.write_estimator(estimator, out, header)
    report.parent.mkdir(parents=True, exist_ok=True)
    report.write_text(_trace_markdown(f"Bias estimator search: {what}, {dataset}", traces, estimator))
    return estimator


def nested_and_write(dataset: str, report: Path, search: Search = Search(), start: Path | None = None, data_dir=None,
                     log=print) -> dict:
    """``nested_scores`` of the raw gyro on the training split of ``dataset`` (with ``search.tails_from``, their
    tails too), beside the score that ``tune`` gives the shipped estimator (``lgc_jax/configs/bias_<dataset>.yaml``:
    prior held out, settings not), written to ``report`` (markdown) and ``report`` with ``.json``. Returns the
    scores."""
    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(dataset, "train", data_dir)]
    fits = training_fits(evaluate.raw_gyro, windows)
    scores_of = bagged_nested_scores if search.bag else nested_scores
    nested = scores_of(evaluate.raw_gyro, windows, fits, True, search, bias.load_estimator(start) if start else DEFAULTS, log)
    shipped = bias.load_estimator(dataset)
    tails = tails_of(windows, search.tails_from)
    repeat = 1 + bool(tails)
    inputs = [evaluate.raw_gyro(w) for w in [*windows, *tails]]
    per_window = held_out_rest_offsets(inputs[: len(windows)], windows, fits, where_set=True)
    objectives = held_out_objectives([*windows, *tails], inputs, held_out_priors(fits, True) * repeat, shipped,
                                     lambda cfg: per_window(cfg) * repeat)
    forms = search.forms
    in_sample = {form: objectives[form](getattr(shipped, form)) for form in forms if form in shipped.forms}
    names = list(nested[forms[0]])
    what = ("; with --bag, double: the bag and median rows built from searches on the others less one each, "
            "reports/bias/bagging.md" if search.bag else "")
    lines = [f"# Leave-one-sequence-out around the estimator search: the raw gyro, {dataset}", "",
             "Mean AOE (deg) of each training sequence with the settings a search on the *other* training sequences "
             f"chose (`tuning.nested_scores`, {search.sweeps} sweep(s) from {start or 'the defaults'}"
             + (f", over {', '.join(search.settings)} only" if search.settings else "") + "), and its prior from "
             "them; beside it the figure the search reports for the shipped settings, which every sequence helped "
             f"choose{what}. Made by `python -m experiments.tune_bias --dataset " + dataset + " --nested" + search.flags(start) + "`.", "",
             "| form | " + " | ".join(names) + " | mean | shipped, in-sample |", "|" + " --- |" * (len(names) + 3)]
    for row, by_window in nested.items():
        cells = [f"{by_window[n]:.2f}" for n in names]
        shipped_score = f"{in_sample[row]:.3f}" if row in in_sample else "(none shipped)" if row in forms else ""
        lines.append(f"| {row} | " + " | ".join(cells) + f" | {np.mean(list(by_window.values())):.3f} | {shipped_score} |")
    report.parent.mkdir(parents=True, exist_ok=True)
    report.write_text("\n".join(lines) + "\n")
    report.with_suffix(".json").write_text(json.dumps({"nested": nested, "in_sample": in_sample, "sweeps": search.sweeps,
                                                       "start": str(start) if start else None,
                                                       "settings": list(search.settings) if search.settings else None}, indent=1))
    return nested
