"""Long-memory gyro bias estimation from the IMU alone: gravity for the tilt, rest for all three axes.

The error left after any short-window correction (LGC-Net sees 2.55 s) is a per-sequence gyro bias of a few
tenths of a mrad/s (issue #12: a perfect constant bias per test sequence scores 0.88 deg on EuRoC). A bias
``b`` tilts the integrated attitude, and the world-frame specific force ``R(t) a(t)`` averaged over seconds
is gravity ``(0, 0, g)`` (the platform's accelerations average out: their mean is ``Delta v / T``), so the
drift of that average away from the vertical measures the horizontal part of ``b``. The vertical part
(heading drift) is seen by gravity only as far as the body tilts; rest (zero true rate) sees all three.

Pure JAX functions of the IMU; none uses ground truth, and only the steered filter uses the initial
attitude (the others estimate the initial tilt from the accelerometer; the heading does not matter for gravity):

* ``offline_bias``: the whole log at once; one constant bias (and the initial tilt) by Gauss-Newton
  through ``integrate.integrate`` on the gravity residuals of ``window``-sample means, the mean gyro over
  detected rest, and a prior.
* ``OnlineFilter``: causal, recursive, constant memory: an error-state Kalman filter on ``[tilt, bias,
  velocity]`` propagated and updated every ``block`` samples with the block's mean world-frame specific force
  (gravity), the bounded speed of the platform (its dead-reckoned velocity, ``OnlineConfig``) and, when the
  block is at rest, its mean gyro. ``step`` takes chunks of any size and gives the batch output; its memory is
  one block of samples. With ``anchor_std`` (the generic estimator) its first rest replaces the prior and turns
  the heading by what the prior's guess cost until then.
* ``OnlineFilter(config, steer="attitude" | "tilt")``: the same filter whose output also carries its attitude updates, so
  that the rates, integrated from the filter's start attitude, give the filter's own attitude (tilt held by
  gravity) rather than the gyro's less a bias. Still causal and streamable; it starts from a given attitude
  (the evaluation's first ground-truth attitude, which every method gets) or the first sample's tilt.
* ``OnlineFilter.smoothed_rates``: offline, the same filter followed by a Rauch-Tung-Striebel pass backwards,
  so that every block's bias is estimated from the whole log (the first seconds get what the filter learns
  later); unlike ``offline_bias`` the bias may drift.
* ``with_tilt_of`` (and ``integrate.rates_between``): the ``composite`` form, offline: the attitude of the smoother's rates
  (its heading from the whole log's bias) turned, at every sample, to the steered filter's vertical (its tilt
  held by gravity), given back as rates.

All take a Gaussian prior on the bias: its mean ``prior_3`` (rad/s, per axis: the mean bias of the training
sequences, or about zero when a network already learned that mean) and a covariance ``prior_cov_3x3`` (the
spread of the training sequences' biases; default zero), to which each form adds its isotropic
``prior_std ** 2``. The biases of one IMU move together from day to day (temperature), so with a measured
covariance the axes gravity sees also inform the vertical one it cannot see.

Rest is not always the state the bias is wanted in: on EuRoC's MAV the gyro at rest (before take-off, or
on the ground with the rotors turning) reads about (0.3, -0.8, 1.3) mrad/s more than the bias that best fits
the flight that follows, the same sign on every training sequence (measured by ``tuning.rest_offsets``). Each
form's ``RestConfig.offset`` takes that offset from the rest measurement; zero, rest is taken as it comes.
"""

from __future__ import annotations

import dataclasses
import functools
import typing
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax import data, identity, integrate, programs, schema, so3

GRAVITY = 9.80665  # m/s^2, only the scale of the acceleration gates
CONFIGS = Path(__file__).resolve().parent / "configs"  # the shipped estimators, IMU identities, generic settings
# d(horizontal world specific force / g) / d(world tilt error): f_hat = (I - [dtheta]x) g e_z gives
# f_x / g = -dtheta_y, f_y / g = dtheta_x.
_TILT_JACOBIAN_2x3 = np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0]])


def _pytree(cls):
    """Registers a frozen config dataclass as a pytree: its numbers are traced (a jit compiles once for all
    their values, which the tuning search needs), its integers (sizes) are static."""
    fields = dataclasses.fields(cls)
    meta = [f.name for f in fields if f.type in ("int", int)]
    return jax.tree_util.register_dataclass(cls, data_fields=[f.name for f in fields if f.name not in meta], meta_fields=meta)


@jax.jit
def tilt_wxyz(acc_3: jax.Array) -> jax.Array:
    """``[4]`` (w, x, y, z) of ``tilt_from_acc``, one compiled program (op by op, its ~30 small ops cost a fresh
    process a lowering each: ~1 s)."""
    return so3.quat_wxyz_from_matrix(tilt_from_acc(acc_3))


def tilt_from_acc(acc_3: jax.Array) -> jax.Array:
    """``[3, 3]`` the smallest rotation taking the body-frame specific force ``acc_3`` to world ``+z``.

    At rest this is the attitude up to heading (the heading of the result is arbitrary but fixed).
    """
    f = acc_3 / jnp.linalg.norm(acc_3)
    axis = jnp.cross(f, jnp.array([0.0, 0.0, 1.0], f.dtype))
    sin, cos = jnp.linalg.norm(axis), f[2]
    # exp(axis / |axis| * atan2(sin, cos)); so3.exp is safe at zero, and axis * atan2/sin is too (double-where).
    safe = sin > 1e-12
    scale = jnp.where(safe, jnp.arctan2(sin, cos) / jnp.where(safe, sin, 1.0), 1.0)
    return so3.exp(axis * scale)


# --- rest ---------------------------------------------------------------------------------------------------


@_pytree
@dataclasses.dataclass(frozen=True)
class RestConfig:
    """A block of samples is at rest when its gyro hardly varies, its gyro mean is near the expected bias,
    and its specific force is gravity alone (rotor vibration passes: it averages out within a block).

    At rest the mean gyro measures the bias in motion plus ``offset``, measured on the training sequences
    (``tuning.rest_offsets``): on EuRoC's MAV the bias at rest is not the bias in flight.
    """

    block: int = 100  # samples per decision (0.5 s at 200 Hz)
    gyro_std: float = 0.02  # rad/s: largest per-axis standard deviation of the gyro samples in a block
    acc_std: float = 0.3  # m/s^2: largest per-axis standard deviation of the accelerometer samples
    acc_norm: float = 0.1  # m/s^2: largest | |mean acc| - g |
    bias_range: float = 0.005  # rad/s: largest per-axis distance of the mean gyro from the expected bias
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s: the mean gyro at rest less the bias in motion


def rest_blocks(config: RestConfig, gyro_BxMx3: jax.Array, acc_BxMx3: jax.Array, expected_3: jax.Array) -> jax.Array:
    """``[B]`` bool: which blocks of ``M`` samples are at rest (``RestConfig``), ``expected_3`` the bias in
    motion."""
    mean_acc = acc_BxMx3.mean(axis=-2)
    return (
        (gyro_BxMx3.std(axis=-2).max(axis=-1) < config.gyro_std)
        & (acc_BxMx3.std(axis=-2).max(axis=-1) < config.acc_std)
        & (jnp.abs(jnp.linalg.norm(mean_acc, axis=-1) - GRAVITY) < config.acc_norm)
        & (jnp.abs(gyro_BxMx3.mean(axis=-2) - expected_3 - jnp.asarray(config.offset)).max(axis=-1) < config.bias_range)
    )


# --- offline: the whole log ---------------------------------------------------------------------------------


@_pytree
@dataclasses.dataclass(frozen=True)
class OfflineConfig:
    window: int = 2000  # samples per gravity residual (10 s at 200 Hz)
    gravity_std: float = 0.01  # rad: spread of a window's mean specific-force direction (accelerations)
    rest_std: float = 0.002  # rad/s: spread of the mean gyro over one second of rest
    prior_std: float = 0.01  # rad/s: spread of the bias around the prior, per axis, beyond its measured covariance
    # rad/s: prior_std for a log with no rest detected (0: prior_std either way). Without rest nothing but the
    # prior holds the vertical (heading) component: a prior loose enough for logs that rest lets it wander.
    prior_std_no_rest: float = 0.0
    prior_weight: float = 1.0  # the prior's mean is shrunk to prior_weight * prior (shrunk_prior)
    iterations: int = 15  # Levenberg-Marquardt steps
    tilt_samples: int = 200  # the initial tilt's first guess: the mean accelerometer over these samples
    # rad/s; > 0: a block that looks at rest but whose mean gyro is further than this from the median of those
    # blocks' means on an axis is taken for motion (a slow turn; one log's rests share one bias)
    rest_agree: float = 0.0
    # rad; > 0: a log with rest is fitted a second time, from the first fit's solution, with this gravity_std. Its
    # rests hold the bias's vertical part, which gravity cannot see, so gravity may be trusted more for the rest
    # (in a log that never rests, a tight gravity turns the heading: docs/accuracy.md, session 19).
    gravity_std_rest: float = 0.0
    rest: RestConfig = RestConfig()


def blocks(x_Nx_, m: int):
    """``[N, ...] -> [N // m, m, ...]``, the tail that does not fill a block dropped."""
    n = x_Nx_.shape[0] // m * m
    return x_Nx_[:n].reshape(-1, m, *x_Nx_.shape[1:])


def window_forces(rates_Nx3, dt_N, acc_Np1x3, rot0_3x3, m: int) -> jax.Array:
    """``[K, 3]`` the mean world-frame specific force ``R_n a_n`` over each whole window of ``m`` samples, ``R_n``
    integrated from ``rot0_3x3`` (the samples after the last whole window left out).

    The same as integrating the whole log and averaging, but the windows are integrated side by side from the
    identity and then chained (``R_n = S_w P_{w,n}``, ``S_{w+1} = S_w P_{w,m}``): the sequential depth is a
    window, not the log, which makes the offline fit's forward-mode Jacobian 10 times faster on a long log."""
    k = acc_Np1x3.shape[0] // m
    rates, dt = integrate.padded(rates_Nx3, k * m)[: k * m], jnp.where(jnp.arange(k * m) < dt_N.shape[0], integrate.padded(dt_N, k * m)[: k * m], 0.0)
    local = integrate.integrate(rates.reshape(k, m, 3), dt.reshape(k, m), jnp.eye(3, dtype=rates.dtype))  # [K, m + 1, 3, 3]
    force_local = jnp.einsum("kmij,kmj->ki", local[:, :m], acc_Np1x3[: k * m].reshape(k, m, 3)) / m
    step = lambda start, end: (start @ end, start)
    _, starts = jax.lax.scan(step, rot0_3x3, local[:, m])  # S_w, the attitude at each window's first sample
    return jnp.einsum("kij,kj->ki", starts, force_local)


def _offline_residuals(config: OfflineConfig, gyro_Nx3, acc_Np1x3, dt_N, prior_3, prior_chol_3x3, rot_init, rest_mean_3, rest_seconds,
                       window_valid_W):
    """The weighted residual vector of parameters ``p = [b (3), initial tilt (2)]`` (least squares); the gravity
    residuals of the windows not ``window_valid_W`` (padding) are zero."""

    def residuals(p):
        bias, tilt = p[:3], p[3:]
        rot0 = so3.exp(jnp.concatenate([tilt, jnp.zeros(1, p.dtype)])) @ rot_init
        force = window_forces(gyro_Nx3 - bias, dt_N, acc_Np1x3, rot0, config.window)
        direction = force / jnp.linalg.norm(force, axis=-1, keepdims=True)
        return jnp.concatenate(
            [
                jnp.where(window_valid_W[:, None], direction[:, :2], 0.0).ravel() / config.gravity_std,
                (rest_mean_3 - bias) * jnp.sqrt(rest_seconds) / config.rest_std,
                jax.scipy.linalg.solve_triangular(prior_chol_3x3, bias - prior_3, lower=True),  # whitened
            ]
        )

    return residuals


def _median_of(values_KxC, mask_K, steps: int = 60) -> jax.Array:
    """``[C]`` the lower median of the rows of ``values_KxC`` where ``mask_K`` (zero when none), by bisection on the
    count at or below it: no sort (a sort's comparator does not serialise: ``lgc_jax.programs``)."""
    mask = mask_K[:, None]
    lo = jnp.where(mask, values_KxC, jnp.inf).min(axis=0)
    hi = jnp.where(mask, values_KxC, -jnp.inf).max(axis=0)
    half = mask_K.sum()

    def bisect(_, bounds):
        lo, hi = bounds
        mid = (lo + hi) / 2
        enough = 2 * (mask & (values_KxC <= mid)).sum(axis=0) >= half
        return jnp.where(enough, lo, mid), jnp.where(enough, mid, hi)

    return jnp.where(half > 0, jax.lax.fori_loop(0, steps, bisect, (lo, hi))[1], 0.0)


def prior_covariance(prior_std: float, prior_cov_3x3=None, dtype=jnp.float64) -> jax.Array:
    """``[3, 3]`` the bias prior's covariance: the measured ``prior_cov_3x3`` (None: zero) plus ``prior_std^2 I``."""
    cov = jnp.zeros((3, 3), dtype) if prior_cov_3x3 is None else jnp.asarray(prior_cov_3x3, dtype)
    return cov + prior_std**2 * jnp.eye(3, dtype=dtype)


def shrunk_prior(prior_3, prior_cov_3x3, weight: float) -> tuple[np.ndarray, np.ndarray]:
    """``(weight * prior, prior_cov + (1 - weight)^2 prior prior^T)``: the prior's mean pulled towards zero and
    its covariance grown by the offset, since ``b - w m = (b - m) + (1 - w) m``.

    A mean over a few training sequences can be a worse guess than zero for a gyro that its maker already
    calibrated (TUM-VI: the raw gyro beats its training sequences' mean bias); the tuning chooses ``weight``.
    """
    prior = np.asarray(prior_3, np.float64)
    cov = np.zeros((3, 3)) if prior_cov_3x3 is None or not len(prior_cov_3x3) else np.asarray(prior_cov_3x3, np.float64)
    return weight * prior, cov + (1.0 - weight) ** 2 * np.outer(prior, prior)


def offline_bias(config: OfflineConfig, gyro_Nx3, acc_Np1x3, dt_N, prior_3, prior_cov_3x3=None, n_valid=None) -> tuple[jax.Array, dict]:
    """The constant bias ``[3]`` (rad/s) of a whole log, and diagnostics ``{"rest_s", "tilt0", "cost"}``.

    ``gyro_Nx3`` are the rates of the ``N`` sample periods (raw, or already corrected by a network),
    ``acc_Np1x3`` the specific force at the ``N + 1`` samples, ``dt_N`` the periods (s); the prior is
    ``N(prior_3, prior_covariance(config.prior_std, prior_cov_3x3))`` (``prior_std_no_rest`` instead of
    ``prior_std`` when it is set and no block rests; where one does, with ``gravity_std_rest`` set, a second fit with
    that gravity from the first's solution). Jit-able; float64 advised (the residuals are ~1e-4 rad).
    ``n_valid`` (traced): only the first ``n_valid`` periods are the log, the rest padding (``bucket``) that
    changes nothing; None: all ``N``.
    """
    gyro_Nx3, acc_Np1x3, dt_N = jnp.asarray(gyro_Nx3), jnp.asarray(acc_Np1x3), jnp.asarray(dt_N)
    prior_3 = jnp.asarray(prior_3, gyro_Nx3.dtype)
    n = jnp.asarray(gyro_Nx3.shape[0] if n_valid is None else n_valid)
    m = config.rest.block
    gyro_blocks, acc_blocks = blocks(gyro_Nx3, m), blocks(acc_Np1x3[:-1], m)
    rest = rest_blocks(config.rest, gyro_blocks, acc_blocks, prior_3) & (jnp.arange(gyro_blocks.shape[0]) < n // m)
    block_means = gyro_blocks.mean(axis=1)
    consensus = _median_of(block_means, rest)
    rest = rest & ((jnp.abs(block_means - consensus).max(axis=1) <= config.rest_agree) | (config.rest_agree <= 0))
    n_rest = rest.sum()
    prior_std = jnp.where((n_rest == 0) & (config.prior_std_no_rest > 0), config.prior_std_no_rest, config.prior_std)
    prior_chol = jnp.linalg.cholesky(prior_covariance(prior_std, prior_cov_3x3, gyro_Nx3.dtype))
    rest_mean = jnp.where(  # of the bias in motion
        n_rest > 0, (block_means * rest[:, None]).sum(axis=0) / jnp.maximum(n_rest, 1) - jnp.asarray(config.rest.offset), prior_3
    )
    mean_dt = jnp.where(jnp.arange(dt_N.shape[0]) < n, dt_N, 0.0).sum() / n
    rest_seconds = n_rest * m * mean_dt  # 0 when no rest: the term drops out
    first = acc_Np1x3[: config.tilt_samples]
    in_log = (jnp.arange(first.shape[0]) <= n)[:, None]
    rot_init = tilt_from_acc(jnp.where(in_log, first, 0.0).sum(axis=0) / in_log.sum())
    window_valid = jnp.arange(acc_Np1x3.shape[0] // config.window) < (n + 1) // config.window
    passes = 1 + ((n_rest > 0) & (config.gravity_std_rest > 0))  # the second from the first's solution

    def one_pass(carry):  # a loop, not two calls: one copy of the fit in the program (its compile time)
        done, p, _ = carry
        gravity_std = jnp.where(done == 0, config.gravity_std, config.gravity_std_rest)
        residuals = _offline_residuals(dataclasses.replace(config, gravity_std=gravity_std), gyro_Nx3, acc_Np1x3, dt_N, prior_3,
                                       prior_chol, rot_init, rest_mean, rest_seconds, window_valid)
        return done + 1, *_levenberg_marquardt(residuals, p, config.iterations)

    p0 = jnp.concatenate([prior_3, jnp.zeros(2, gyro_Nx3.dtype)])
    _, p, cost = jax.lax.while_loop(lambda carry: carry[0] < passes, one_pass, (0, p0, jnp.zeros((), gyro_Nx3.dtype)))
    return p[:3], {"rest_s": rest_seconds, "tilt0": p[3:], "cost": cost}


def _levenberg_marquardt(residuals, p0, iterations: int):
    """Minimises ``|residuals(p)|^2`` from ``p0`` (few parameters: the Jacobian by forward mode)."""
    jacobian = jax.jacfwd(residuals)

    def step(carry, _):
        p, damping, cost = carry
        r, j = residuals(p), jacobian(p)
        h = j.T @ j
        candidate = p - jnp.linalg.solve(h + damping * jnp.diag(jnp.diag(h)) + 1e-12 * jnp.eye(p.size), j.T @ r)
        new_cost = jnp.sum(residuals(candidate) ** 2)
        better = new_cost < cost
        return (
            jnp.where(better, candidate, p),
            jnp.where(better, damping / 3, damping * 10),
            jnp.where(better, new_cost, cost),
        ), None

    (p, _, cost), _ = jax.lax.scan(step, (p0, jnp.asarray(1e-3, p0.dtype), jnp.sum(residuals(p0) ** 2)), None, iterations)
    return p, cost


# --- online: recursive, constant memory ---------------------------------------------------------------------


@_pytree
@dataclasses.dataclass(frozen=True)
class OnlineConfig:
    """An error-state Kalman filter on ``[world tilt error (3), gyro bias (3), world velocity error (3)]``
    (noise densities per axis).

    The velocity is the IMU's own dead reckoning, ``v += (R a - g) dt``. A tilt error leaks gravity into it,
    ``d(dv)/dt = -[R a]x dtheta``. A platform in a room or on a robot moves at bounded speed: with
    ``velocity_std > 0`` its true horizontal velocity is a Gauss-Markov process (stationary spread
    ``velocity_std``, correlation time ``velocity_time``), so ``v_{k+1} - phi v_k`` (``phi = exp(-T / tau)``)
    is white noise, a measurement of every block. It sees the tilt, and through it the horizontal bias, over
    the seconds a velocity error takes to grow (what the offline fit gets from its 10 s means). Its limits are
    the two simpler updates: ``tau -> inf`` is the block's mean specific force (the gravity update),
    ``tau -> 0`` "velocity 0 +- velocity_std" every block.
    """

    block: int = 100  # samples per measurement update (0.5 s at 200 Hz)
    gyro_noise: float = 2e-3  # rad/s/sqrt(Hz): white rate noise, its variance grows the tilt's by gyro_noise^2 dt
    bias_walk: float = 2e-5  # rad/s / sqrt(s): random walk of the bias
    prior_std: float = 2e-3  # rad/s: initial bias uncertainty per axis, beyond the prior's measured covariance
    prior_weight: float = 1.0  # the prior's mean is shrunk to prior_weight * prior (shrunk_prior)
    tilt_std: float = 0.05  # rad: initial tilt uncertainty (the first sample's accelerometer gives the tilt)
    gravity_std: float = 0.05  # rad: spread of one block's mean specific-force direction in calm motion
    gravity_gate: float = 1.0  # m/s^2: the gravity noise grows with | |mean acc| - g | / gravity_gate
    rest_std: float = 2e-3  # rad/s: spread of one block's mean gyro at rest
    velocity_std: float = 0.0  # m/s: spread of the platform's horizontal velocity about zero (0: no such update)
    velocity_time: float = 2.0  # s: correlation time of the platform's velocity
    acc_noise: float = 0.05  # m/s^2/sqrt(Hz): white specific-force noise, grows the velocity error's variance
    # m/s^2, body frame: the accelerometer's bias, taken from every sample before the filter sees it (measured on
    # the training sequences against their ground truth: tuning.accelerometer_biases; a tilt of about |b| / g)
    acc_bias: tuple[float, float, float] = (0.0, 0.0, 0.0)
    # rad/s; > 0: the prior is a guess until the first rest block, which replaces it: the bias's covariance is
    # reset to anchor_std^2 before that block's rest update, and the attitude's heading is turned by what the
    # guess cost since the start (the heading part of the tilt error the bias error built up, sum R dt times it).
    # A prior tight enough for a gyro that never rests, and any bias for one that does (the generic estimator).
    anchor_std: float = 0.0
    # rad/s; > 0: a twin filter with this wider prior runs beside. Until the first rest, once the twin's gravity and
    # velocity innovations are more likely than this filter's by handover_odds (natural log), this filter takes its
    # state, its output attitude kept (the steering then turns the output): a bias far outside the prior, learned
    # while the IMU moves before any rest, without the wide prior's wander on a gyro that never rests.
    wide_std: float = 0.0
    handover_odds: float = 5.0
    # > 0: each block's gyro noise is at least this times its own high-frequency spread (second differences,
    # in which a smooth motion cancels and vibration does not): a gyro measured quiet at rest, trusted as
    # much on a vibrating platform, turns the platform's accelerations into bias
    motion_noise: float = 0.0
    # > 0: after the first rest, a block that looks at rest but whose mean gyro is further from the bias than this
    # many innovation spreads (the bias's own and rest_std) on an axis is taken for motion: a MAV hovering in a
    # slow turn, which a rest update would take for a bias (a 0.05 rad/s turn for 0.5 s: 35 deg over the log)
    rest_gate: float = 0.0
    # After the first rest (anchor_std > 0), the gravity and velocity updates correct the heading by this fraction
    # of their gain (the covariance updated for that gain). A level platform's heading shows only through the
    # velocity model's accelerations, which a MAV's sustained flight breaks (EuRoC MH_03: 10 deg of heading taken
    # between 25 and 35 s); the first rest gave the vertical bias. 0: the heading is a consider state.
    heading_trust: float = 1.0
    rest: RestConfig = RestConfig()


class FilterCore(typing.NamedTuple):
    """What the filter carries from one block to the next (a pytree of fixed shapes)."""

    rot: jax.Array  # [3, 3] attitude estimate at the start of the next block (heading arbitrary)
    bias: jax.Array  # [3] rad/s, in use until the next block ends
    vel: jax.Array  # [3] m/s, world velocity by dead reckoning (corrected by the velocity updates)
    cov: jax.Array  # [9, 9] covariance of [tilt error (world), bias error, velocity error (world)]
    started: jax.Array  # bool: the attitude has been initialised from the first sample
    out_rot: jax.Array  # [3, 3] steered output: the attitude its rates integrate to, at the next block's start
    steer: jax.Array  # [3] steered output: body-frame rotation from out_rot toward rot, spread over the next block
    anchored: jax.Array  # bool: a rest block has replaced the prior (OnlineConfig.anchor_std)
    drift: jax.Array  # [3, 3] until then, d(world attitude error) / d(bias error): the sum of R dt since the start
    loglik: jax.Array  # log-likelihood of the gravity and velocity innovations since the start
    twin: typing.Any = None  # FilterCore: the wide-prior twin (OnlineConfig.wide_std), else None


class FilterState(typing.NamedTuple):
    """A stream's state: the filter, and the samples of the block not yet complete (host arrays)."""

    core: FilterCore
    pending: tuple[np.ndarray, np.ndarray, np.ndarray]  # gyro [P, 3], acc [P, 3], dt [P], P < block


class OnlineFilter:
    """``init(prior_3) -> state``; ``step(state, gyro_Cx3, acc_Cx3, dt_C) -> (state, rates_Cx3)``.

    Row ``n`` of the output is ``gyro_n - b`` with ``b`` the bias estimated from the blocks completed before
    sample ``n`` (no delay). ``rates(gyro, acc, dt, prior)`` is the whole log in one call; a stream in chunks
    of any sizes gives the same numbers (to float64 round-off). The per-sample work of a block (increments,
    their prefix products, the sums) is vectorised; only the blocks run in sequence (``lax.scan``).

    ``steer="attitude"``: row ``n`` is ``gyro_n - b + s / (M dt_n)`` with ``s`` the body-frame rotation from
    the attitude the output has integrated to, at the start of sample ``n``'s block, to the filter's attitude
    there (``M = block``: ``s / M`` a sample). Integrated from the filter's start attitude (``init``'s
    ``rot0_3x3``, else the first sample's tilt with heading 0), the rates follow the filter's attitude one
    block behind, its gravity and velocity updates of the tilt included; the output keeps its own attitude, so
    what a first order spread leaves is steered away in the blocks after. ``steer="tilt"``: ``s`` the smallest
    rotation that takes the output's vertical to the filter's (no component about it), so the filter's
    heading updates, which gravity does not see (they come through its bias correlations), stay out.
    """

    def __init__(self, config: OnlineConfig = OnlineConfig(), steer: str | None = None):
        if steer not in STEERING:
            raise ValueError(f"steer={steer!r}: expected one of {STEERING}")
        self.config, self.steer = config, steer

    def init(self, prior_3, prior_cov_3x3=None, dtype=jnp.float64, rot0_3x3=None) -> FilterState:
        """The state before the first sample; ``rot0_3x3`` the attitude at sample 0 when it is known (default:
        the first sample's accelerometer tilt), the start of both the filter and its steered output."""
        dtype = jnp.dtype(dtype)
        prior_cov = np.zeros((3, 3)) if prior_cov_3x3 is None else prior_cov_3x3
        rot0 = np.eye(3) if rot0_3x3 is None else rot0_3x3
        core = _initial_core(self.config, prior_3, prior_cov, rot0, known_start=rot0_3x3 is not None, dtype=dtype,
                             twin=self.config.wide_std > 0)
        empty = np.zeros((0, 3), dtype), np.zeros((0, 3), dtype), np.zeros(0, dtype)
        return FilterState(core, empty)

    def step(self, state: FilterState, gyro_Cx3, acc_Cx3, dt_C) -> tuple[FilterState, np.ndarray]:
        m, dtype = self.config.block, state.core.bias.dtype
        gyro, acc, dt = (np.concatenate([p, np.asarray(x, dtype)]) for p, x in zip(state.pending, (gyro_Cx3, acc_Cx3, dt_C)))
        k = len(dt) // m
        core, biases, steers = state.core, np.zeros((0, 3), dtype), np.zeros((0, 3), dtype)
        if k:
            scan = functools.partial(programs.call, _scan_blocks, self.config, steer=self.steer)
            core, (biases, steers) = _in_pieces(scan, state.core, [blocks(x, m) for x in (gyro, acc, dt)])
        # The bias (and steering) in use at every sample: its block's, then the newest for the samples still pending.
        rates = gyro - _per_sample(biases, core.bias, m, len(dt))
        if self.steer:
            rates = rates + _per_sample(steers, core.steer, m, len(dt)) / (m * dt[:, None])
        done = len(state.pending[2])
        return FilterState(core, (gyro[k * m :], acc[k * m :], dt[k * m :])), rates[done:]

    def rates(self, gyro_Nx3, acc_Nx3, dt_N, prior_3, prior_cov_3x3=None, dtype=jnp.float64, rot0_3x3=None) -> np.ndarray:
        """``[N, 3]`` corrected rates of a whole log (``acc_Nx3``: the specific force at each period's start)."""
        return self.step(self.init(prior_3, prior_cov_3x3, dtype, rot0_3x3), gyro_Nx3, acc_Nx3, dt_N)[1]

    def smoothed_rates(self, gyro_Nx3, acc_Nx3, dt_N, prior_3, prior_cov_3x3=None, dtype=jnp.float64) -> np.ndarray:
        """``[N, 3]`` an offline form: ``gyro_n - b_n`` with ``b_n`` the smoothed bias of sample ``n``'s block,
        estimated from the whole log (``_smooth_blocks``); the samples after the last full block get the final
        estimate. Not causal."""
        m, core = self.config.block, self.init(prior_3, prior_cov_3x3, dtype).core
        gyro, acc, dt = (np.asarray(x, dtype) for x in (gyro_Nx3, acc_Nx3, dt_N))
        smoothed = np.zeros((0, 3), dtype)
        if len(dt) >= m:
            core, smoothed = _smooth_blocks(self.config, core, *(blocks(x, m) for x in (gyro, acc, dt)))
        return gyro - _per_sample(smoothed, core.bias, m, len(dt))


@functools.partial(jax.jit, static_argnames=("known_start", "dtype", "twin"))
def _initial_core(c: OnlineConfig, prior_3, prior_cov_3x3, rot0_3x3, known_start: bool, dtype, twin: bool = False) -> FilterCore:
    """``OnlineFilter.init``'s state as one program (built op by op, its dozen small ops cost a fresh process a
    lowering each: ~0.3 s); with ``twin``, the wide-prior twin (``OnlineConfig.wide_std``) inside it."""
    def core(prior_std):
        cov = jax.scipy.linalg.block_diag(c.tilt_std**2 * jnp.eye(3, dtype=dtype), prior_covariance(prior_std, prior_cov_3x3, dtype),
                                          c.velocity_std**2 * jnp.eye(3, dtype=dtype))
        rot = jnp.asarray(rot0_3x3, dtype)
        return FilterCore(rot, jnp.asarray(prior_3, dtype), jnp.zeros(3, dtype), cov, jnp.array(known_start), rot, jnp.zeros(3, dtype),
                          jnp.array(False), jnp.zeros((3, 3), dtype), jnp.zeros((), dtype))

    return core(c.prior_std)._replace(twin=core(c.wide_std) if twin else None)


def filtered_rates(c: OnlineConfig, gyro_Nx3, acc_Nx3, dt_N, prior_3, prior_cov_3x3=None, rot0_3x3=None, steer: str | None = None) -> jax.Array:
    """``[N, 3]`` the causal filter's output (``OnlineFilter(c, steer).rates``: ``gyro_n - b_n``, plus the
    steering with ``steer``) as one pure function of JAX arrays, differentiable with respect to the rates (and
    jit-able; a jit compiles per ``N``): the filter an end-to-end loss is taken after (issue #29). The samples
    after the last whole block get the final bias and steering."""
    gyro_Nx3, acc_Nx3, dt_N = jnp.asarray(gyro_Nx3), jnp.asarray(acc_Nx3), jnp.asarray(dt_N)
    core = OnlineFilter(c).init(prior_3, prior_cov_3x3, gyro_Nx3.dtype, rot0_3x3).core
    m, k = c.block, gyro_Nx3.shape[0] // c.block
    core, (biases_Kx3, steers_Kx3) = _scan_blocks(c, core, blocks(gyro_Nx3, m), blocks(acc_Nx3, m), blocks(dt_N, m), jnp.ones(k, bool),
                                                  steer=steer)
    tail = gyro_Nx3.shape[0] - k * m
    rates = gyro_Nx3 - jnp.concatenate([jnp.repeat(biases_Kx3, m, axis=0), jnp.broadcast_to(core.bias, (tail, 3))])
    if steer:
        per_sample = jnp.concatenate([jnp.repeat(steers_Kx3, m, axis=0), jnp.broadcast_to(core.steer, (tail, 3))])
        rates = rates + per_sample / (m * jnp.where(dt_N > 0, dt_N, 1.0)[:, None])
    return rates


def _per_sample(block_bias_Kx3, last_3, m: int, n: int) -> np.ndarray:
    """``[n, 3]``: each of the ``K`` blocks' bias for its ``m`` samples, then ``last_3`` for the rest."""
    return np.concatenate([np.repeat(np.asarray(block_bias_Kx3), m, axis=0), np.tile(np.asarray(last_3), (n - len(block_bias_Kx3) * m, 1))])


def _started(core: FilterCore, acc_3) -> FilterCore:
    """The first sample's tilt (unless the start attitude was given), refined by the updates that follow."""
    rot = jnp.where(core.started, core.rot, tilt_from_acc(acc_3))
    twin = None if core.twin is None else _started(core.twin, acc_3)
    return core._replace(rot=rot, out_rot=jnp.where(core.started, core.out_rot, rot), started=jnp.array(True), twin=twin)


STEERING = (None, "attitude", "tilt")  # OnlineFilter's steer: none (gyro - b), to the filter's attitude, to its tilt


PIECE_BLOCKS = 64  # the most blocks one compiled scan takes: a longer log runs in pieces, so any length compiles


def _in_pieces(scan, carry, inputs_K: list, reverse: bool = False):
    """``scan(carry, *inputs, valid) -> (carry, outputs)`` over the ``K`` blocks of ``inputs_K`` in pieces of
    ``PIECE_BLOCKS``, the last padded, with ``valid`` marking the real blocks: a log of any length runs one
    compiled program (fewer blocks than a piece, as a stream's chunks: their ``bucket``, one of a dozen). The
    outputs are the ``K`` blocks' (padding dropped)."""
    k = len(inputs_K[0])
    starts = list(range(0, k, PIECE_BLOCKS))
    pieces = []
    for start in reversed(starts) if reverse else starts:
        n = min(PIECE_BLOCKS, k - start)
        size = PIECE_BLOCKS if k >= PIECE_BLOCKS else integrate.bucket(n)
        # Cut and padded in numpy, so that only the piece's shapes reach JAX (one program, not one per length).
        piece = jax.tree.map(lambda x, start=start, n=n, size=size: integrate.padded(np.asarray(x[start : start + n]), size), inputs_K)
        carry, out = scan(carry, *piece, np.arange(size) < n)
        pieces.append(jax.tree.map(lambda o, n=n: np.asarray(o)[:n], out))
    pieces = pieces[::-1] if reverse else pieces
    return carry, jax.tree.map(lambda *o: np.concatenate(o), *pieces)


def _kept(valid, new, old):
    """``new`` where the block is ``valid``, else ``old`` (a padded block leaves the state as it was)."""
    return jax.tree.map(lambda a, b: jnp.where(valid, a, b), new, old)


@functools.partial(jax.jit, static_argnames="steer")
def _scan_blocks(c: OnlineConfig, core: FilterCore, gyro_KxMx3, acc_KxMx3, dt_KxM, valid_K, steer: str | None = None):
    """``(core after the valid blocks, ([K, 3] the bias in use during each block, [K, 3] its steering))``;
    the blocks not ``valid_K`` are padding (``bucket``) and change nothing."""
    def body(s, block):
        gyro, acc, dt, valid = block
        if s.twin is None:
            new = _filter_block(c, s, gyro, acc, dt)[0]
        else:  # the filter and its twin as one batch: one trace of the block, not two (a fresh process traces it)
            pair = jax.tree.map(lambda a, b: jnp.stack([a, b]), s._replace(twin=None), s.twin)
            stepped = jax.vmap(lambda core: _filter_block(c, core, gyro, acc, dt)[0])(pair)
            new = _handed_over(c, *(jax.tree.map(lambda x, i=i: x[i], stepped) for i in (0, 1)))
        return _kept(valid, _steered(s, new, gyro, dt, steer) if steer else new, s), (s.bias, s.steer)

    acc_KxMx3 = acc_KxMx3 - jnp.asarray(c.acc_bias, acc_KxMx3.dtype)
    return jax.lax.scan(body, _started(core, acc_KxMx3[0, 0]), (gyro_KxMx3, acc_KxMx3, dt_KxM, valid_K))


def _handed_over(c: OnlineConfig, new: FilterCore, twin: FilterCore) -> FilterCore:
    """``new`` beside its twin, both after the same block: until the first rest (``anchored``), the twin's state
    once its innovations are ``handover_odds`` more likely, the output attitude and steering kept. From then on
    the two are the same filter (the prior is only the start), so their odds stay even."""
    hand = (twin.loglik - new.loglik > c.handover_odds) & ~new.anchored
    taken = twin._replace(out_rot=new.out_rot, steer=new.steer)
    return _kept(hand, taken, new._replace(twin=None))._replace(twin=twin)


def _steered(s: FilterCore, new: FilterCore, gyro_Mx3, dt_M, steer: str) -> FilterCore:
    """``new`` with the steered output carried over the block: the attitude its rates integrate to (``s.steer /
    M`` added to every sample's increment), then the rotation from there toward the filter's attitude."""
    increments = so3.quat_exp_wxyz((gyro_Mx3 - s.bias) * dt_M[:, None] + s.steer / len(dt_M))
    out_rot = _matmul(s.out_rot, so3.quat_to_matrix_wxyz(jax.lax.associative_scan(so3.quat_multiply_wxyz, increments)[-1]))
    if steer == "tilt":
        return new._replace(out_rot=out_rot, steer=_tilt_rotation(out_rot[2], new.rot[2]))
    return new._replace(out_rot=out_rot, steer=so3.log(_matmul(out_rot.T, new.rot)))


def _tilt_rotation(up_from_3, up_to_3):
    """The body-frame rotation vector ``c`` of the smallest rotation with ``exp(-c) up_from = up_to`` (unit
    vectors: the world vertical in the body frame, ``R^T e_z``, row 2 of ``R``): ``R exp(c)`` has the vertical
    ``up_to``. Its axis is normal to both, so it turns no heading."""
    axis = jnp.cross(up_to_3, up_from_3)
    sin, cos = so3.safe_norm(axis), jnp.dot(up_to_3, up_from_3)
    tiny = sin < float(jnp.finfo(sin.dtype).eps) ** 0.5  # atan2(sin, cos) / sin = 1 + O(sin^2) there
    safe_sin = jnp.where(tiny, 1.0, sin)  # double where: a finite gradient at zero too
    return axis * jnp.where(tiny, 1.0, jnp.arctan2(safe_sin, cos) / safe_sin)


@jax.jit
def with_tilt_of(rots_Nx3x3, rots_tilt_Nx3x3) -> jax.Array:
    """``[N, 3, 3]`` each of ``rots`` turned by the smallest body-frame rotation that puts its vertical on
    ``rots_tilt``'s (``_tilt_rotation``): the heading of the one, the tilt of the other (world-from-body)."""
    turn_Nx3 = jax.vmap(_tilt_rotation)(rots_Nx3x3[:, 2], rots_tilt_Nx3x3[:, 2])
    return rots_Nx3x3 @ so3.exp(turn_Nx3)


def _smooth_blocks(c: OnlineConfig, core: FilterCore, gyro_KxMx3, acc_KxMx3, dt_KxM):
    """``(core after the K blocks, [K, 3] the smoothed bias of each block)``: the filter forwards, then a
    Rauch-Tung-Striebel pass backwards on its error state, each block's estimate informed by the whole log
    (both in pieces: ``_in_pieces``).

    The error at a block's start relative to the filter's state there, ``e_k``, follows from the one after
    it: ``e_k = C_k (e_{k+1} + u_k)`` with ``C_k = P_k F_k^T (F_k P_k F_k^T + Q_k)^-1`` and ``u_k`` the
    update the filter applied at the block's end (``e_{k+1} + u_k`` is the error relative to the prediction);
    the last block's end is the filter's own estimate (``e = 0``).
    """
    core, history = _in_pieces(functools.partial(_smooth_forward, c), core, [gyro_KxMx3, acc_KxMx3, dt_KxM])
    _, smoothed_Kx3 = _in_pieces(_smooth_backward, jnp.zeros(9, core.bias.dtype), list(history), reverse=True)
    return core, smoothed_Kx3


@jax.jit
def _smooth_forward(c: OnlineConfig, core: FilterCore, gyro_KxMx3, acc_KxMx3, dt_KxM, valid_K):
    """The filter over the blocks, keeping what the backward pass needs: each block's starting bias and
    covariance and its ``BlockStep``; the blocks not ``valid_K`` are padding and change nothing."""

    def forward(s, block):
        new, step = _filter_block(c, s, *block[:3])
        return _kept(block[3], new, s), (s.bias, s.cov, step)

    acc_KxMx3 = acc_KxMx3 - jnp.asarray(c.acc_bias, acc_KxMx3.dtype)
    return jax.lax.scan(forward, _started(core, acc_KxMx3[0, 0]), (gyro_KxMx3, acc_KxMx3, dt_KxM, valid_K))


@jax.jit
def _smooth_backward(error_next_9, bias_Kx3, cov_Kx9x9, steps: BlockStep, valid_K):
    """The Rauch-Tung-Striebel pass over the blocks, last first: ``(the error at the first block's start,
    [K, 3] the smoothed biases)``; a padded block passes the error through."""

    def backward(error_next, block):
        bias_3, cov, step, valid = block
        gain = jnp.linalg.solve(step.predicted_cov, _matmul(step.transition, cov)).T  # P F^T (F P F^T + Q)^-1
        error = jnp.where(valid, gain @ (error_next + step.update), error_next)
        return error, bias_3 + error[3:6]

    return jax.lax.scan(backward, error_next_9, (bias_Kx3, cov_Kx9x9, steps, valid_K), reverse=True)


def _matmul(a_IxJ, b_JxK):
    """A small matrix product as a broadcast sum: XLA on CPU fuses it with its neighbours, where a ``dot`` is
    a kernel call of its own (the filter's loop body is ~100 such small products; measured in bench_inference)."""
    return (a_IxJ[:, :, None] * b_JxK[None, :, :]).sum(axis=1)


def _cross_matrix(v_3):
    """``[v]x``, the matrix of ``v x .``."""
    zero = jnp.zeros((), v_3.dtype)
    return jnp.stack([jnp.stack([zero, -v_3[2], v_3[1]]), jnp.stack([v_3[2], zero, -v_3[0]]), jnp.stack([-v_3[1], v_3[0], zero])])


class BlockStep(typing.NamedTuple):
    """What a smoother needs of one block: the error state's transition over it, and the filter's update."""

    transition: jax.Array  # [9, 9] F: error at the block's end (before its update) = F @ error at its start
    predicted_cov: jax.Array  # [9, 9] F P F^T + Q
    update: jax.Array  # [9] the correction the block's updates applied to the state (tilt, bias, velocity)


def _filter_block(c: OnlineConfig, s: FilterCore, gyro_Mx3, acc_Mx3, dt_M) -> tuple[FilterCore, BlockStep]:
    """One block: integrate it, propagate the covariance over it, then the gravity, velocity and rest updates.

    Elementwise work only (quaternion prefix products, broadcast sums, scalar Kalman updates), so that the
    loop body compiles to a few fused kernels.
    """
    dtype = s.bias.dtype
    steps = so3.quat_exp_wxyz((gyro_Mx3 - s.bias) * dt_M[:, None])  # [M, 4]
    prefix = jax.lax.associative_scan(so3.quat_multiply_wxyz, steps)  # steps 0 .. n
    # Attitude at each sample relative to the block's start (identity, then the prefixes), and its sums.
    relative = so3.quat_to_matrix_wxyz(jnp.concatenate([jnp.array([[1.0, 0, 0, 0]], dtype), prefix[:-1]]))
    relative_dt = relative * dt_M[:, None, None]
    # d(tilt at each sample) / d(bias) (sum of R dt before it), and d(end velocity) / d(bias): the sum of
    # [f]x dt times it (the tilt a bias error builds up leaks gravity into the velocity). [R0 f]x R0 = R0 [f]x,
    # so both are summed in the block-start frame and rotated once.
    tilt_by_bias = jnp.cumsum(relative_dt, axis=0) - relative_dt
    force_rel = (relative * acc_Mx3[:, None, :]).sum(axis=2)  # [M, 3]: specific force, block-start frame
    vel_by_bias = _matmul(s.rot, (jnp.cross(force_rel[:, :, None], tilt_by_bias, axis=1) * dt_M[:, None, None]).sum(axis=0))
    transition = _matmul(s.rot, relative_dt.sum(axis=0))  # d(end tilt) / d(bias): sum R dt
    force_dt = _matmul(s.rot, (force_rel * dt_M[:, None]).sum(axis=0)[:, None])[:, 0]  # world, sum f dt
    vel_by_tilt = -_cross_matrix(force_dt)
    mean_force = _matmul(s.rot, force_rel.mean(axis=0)[:, None])[:, 0]
    rot = _matmul(s.rot, so3.quat_to_matrix_wxyz(prefix[-1]))
    duration = dt_M.sum()
    vel = s.vel + force_dt - jnp.array([0.0, 0.0, GRAVITY], dtype) * duration

    # Covariance over the block, F P F^T, F = [[I, -T, 0], [0, I, 0], [-[sum f dt]x, V, I]].
    eye3, zero3 = jnp.eye(3, dtype=dtype), jnp.zeros((3, 3), dtype)
    f = jnp.block([[eye3, -transition, zero3], [zero3, eye3, zero3], [vel_by_tilt, vel_by_bias, eye3]])
    second_differences = gyro_Mx3[2:] - 2.0 * gyro_Mx3[1:-1] + gyro_Mx3[:-2]  # white noise: variance 6 sigma^2
    in_motion = second_differences.std(axis=0).max() / np.sqrt(6.0) * jnp.sqrt(duration / dt_M.shape[0])  # a density
    gyro_noise = jnp.maximum(c.gyro_noise, c.motion_noise * in_motion)
    cov = _matmul(_matmul(f, s.cov), f.T) + jnp.diag(jnp.concatenate(
        [jnp.full(3, gyro_noise**2 * duration), jnp.full(3, c.bias_walk**2 * duration), jnp.full(3, c.acc_noise**2 * duration)]))
    predicted_cov = cov

    # Gravity: the horizontal direction of the mean world specific force, noisier the further |a| is from g;
    # its rows of H are -e_1 and e_0 of the tilt (_TILT_JACOBIAN_2x3).
    g_norm = jnp.linalg.norm(mean_force)
    sigma_g = c.gravity_std * (1.0 + jnp.abs(g_norm - GRAVITY) / c.gravity_gate + acc_Mx3.std(axis=0).max() / c.gravity_gate)
    dx, loglik = jnp.zeros(9, dtype), s.loglik
    trust = jnp.ones(9, dtype).at[2].set(jnp.where(s.anchored, c.heading_trust, 1.0))  # per state: the gain's share
    for row, z in zip(_TILT_JACOBIAN_2x3, mean_force[:2] / g_norm):
        dx, cov, ll = _kalman_scalar(dx, cov, jnp.asarray(np.concatenate([row, np.zeros(6)]), dtype), z, sigma_g**2, trust)
        loglik = loglik + ll
    # Velocity (OnlineConfig): -(v_hat' - phi v_hat) = dv' - phi dv + w, written in the error state at the
    # block's start (dv' = dv + C x, C = [vel_by_tilt, vel_by_bias]), then mapped to its end by F^-1.
    phi = jnp.exp(-duration / c.velocity_time)
    h_start = jnp.concatenate([vel_by_tilt, vel_by_bias, (1.0 - phi) * eye3], axis=1)
    f_inv = jnp.block([[eye3, transition, zero3], [zero3, eye3, zero3],
                       [-vel_by_tilt, -_matmul(vel_by_tilt, transition) - vel_by_bias, eye3]])
    h_end = _matmul(h_start, f_inv)
    dx_v, cov_v, loglik_v = dx, cov, loglik
    for axis in range(2):
        dx_v, cov_v, ll = _kalman_scalar(dx_v, cov_v, h_end[axis], -(vel[axis] - phi * s.vel[axis]),
                                         c.velocity_std**2 * (1.0 - phi**2), trust)
        loglik_v = loglik_v + ll
    use_velocity = c.velocity_std > 0
    dx, cov, loglik = (jnp.where(use_velocity, v, x) for v, x in ((dx_v, dx), (cov_v, cov), (loglik_v, loglik)))
    bias, vel = s.bias + dx[3:6], vel + dx[6:]
    rot = _matmul(so3.exp(dx[:3]), rot)
    # Rest: the mean gyro less the rest offset measures the bias, one axis at a time. The first rest of a filter
    # with anchor_std replaces the prior: the bias's covariance is reset first (no correlations left).
    looks_at_rest = rest_blocks(c.rest, gyro_Mx3[None], acc_Mx3[None], bias)[0]
    anchoring = looks_at_rest & ~s.anchored & (c.anchor_std > 0)
    innovation = gyro_Mx3.mean(axis=0) - jnp.asarray(c.rest.offset, dtype) - bias
    spread2 = jnp.diagonal(cov)[3:6] + c.rest_std**2
    agrees = (innovation**2 <= c.rest_gate**2 * spread2).all() | (c.rest_gate <= 0)
    rest = looks_at_rest & (anchoring | agrees)
    is_bias = jnp.arange(9) // 3 == 1
    reset = jnp.where(is_bias[:, None] | is_bias[None, :], jnp.diag(jnp.where(is_bias, c.anchor_std**2, 0.0)), cov)
    dx_r, cov_r = jnp.zeros(9, dtype), jnp.where(anchoring, reset, cov)
    for axis, z in enumerate(innovation):
        dx_r, cov_r, _ = _kalman_scalar(dx_r, cov_r, jnp.zeros(9, dtype).at[3 + axis].set(1.0), z, c.rest_std**2)
    drift = s.drift + transition
    # The heading error the replaced guess built up: -drift @ (bias change), its world-vertical part (gravity
    # has been correcting the rest).
    turn = jnp.where(anchoring, jnp.zeros(3, dtype).at[2].set(-_matmul(drift, dx_r[3:6, None])[2, 0]), 0.0)
    core = FilterCore(
        rot=jnp.where(rest, _matmul(so3.exp(dx_r[:3] + turn), rot), rot),
        bias=jnp.where(rest, bias + dx_r[3:6], bias),
        vel=jnp.where(rest, vel + dx_r[6:], vel),
        cov=jnp.where(rest, cov_r, cov),
        started=s.started,
        out_rot=s.out_rot,
        steer=s.steer,
        anchored=s.anchored | anchoring,
        drift=drift,
        loglik=loglik,
        twin=s.twin,
    )
    return core, BlockStep(f, predicted_cov, jnp.where(rest, dx + dx_r, dx))


def _kalman_scalar(dx_S, cov_SxS, h_S, z, noise_var, trust_S=None):
    """One scalar measurement ``z = h . x + noise`` of the error state ``x`` (estimate ``dx_S`` so far):
    ``(dx, cov, log-likelihood of the innovation)``. Measurements with independent noise, taken one after
    another, give the joint update (and their log-likelihoods add). ``trust_S``: each state's share of the
    optimal gain ``K`` (1: the Kalman update; 0: a consider state, not corrected), the covariance then that of
    the gain used, ``P - K h^T P - P h K^T + K (h^T P h + r) K^T``; where every share is 1 the two agree."""
    ph = (cov_SxS * h_S[None, :]).sum(axis=1)  # P h
    variance = (ph * h_S).sum() + noise_var
    gain = ph / variance
    cov = cov_SxS - gain[:, None] * ph[None, :]
    if trust_S is not None:
        shared = gain * trust_S
        suboptimal = cov_SxS - shared[:, None] * ph[None, :] - ph[:, None] * shared[None, :] + variance * shared[:, None] * shared[None, :]
        cov, gain = jnp.where((trust_S == 1).all(), cov, suboptimal), shared
    innovation = z - (h_S * dx_S).sum()
    loglik = -0.5 * (innovation**2 / variance + jnp.log(2 * jnp.pi * variance))
    return dx_S + gain * innovation, (cov + cov.T) / 2, loglik


# --- the oracle: what a perfect constant bias would score (uses ground truth) ----------------------------------


def best_constant_bias(rates_Nx3, dt_N, rots_gt_Np1x3x3, valid_Np1, every: int = 10, iterations: int = 15) -> jax.Array:
    """``[3]`` the constant that, removed from ``rates_Nx3``, best fits the ground-truth attitude (least squares
    on ``log(R_gt^T R_hat)`` at every ``every``-th valid sample, integrating from ``R_gt(0)``).

    Uses the ground truth: it sets priors from *training* sequences, and on a test sequence it is the oracle
    that bounds any constant-bias estimator. Started from the mean of ``rates - w_gt`` over valid periods.
    """
    rates_Nx3, dt_N, rots_gt = jnp.asarray(rates_Nx3), jnp.asarray(dt_N), jnp.asarray(rots_gt_Np1x3x3)
    keep = jnp.asarray(valid_Np1)[::every]
    steps = integrate.rates_between(rots_gt, dt_N)
    both = jnp.asarray(valid_Np1)[:-1] & jnp.asarray(valid_Np1)[1:]
    start = jnp.where(both[:, None], rates_Nx3 - steps, 0.0).sum(axis=0) / jnp.maximum(both.sum(), 1)

    def residuals(b):
        rots = integrate.integrate(rates_Nx3 - b, dt_N, rots_gt[0])[::every]
        return jnp.where(keep[:, None], so3.log(so3.relative(rots_gt[::every], rots)), 0.0).ravel()

    return _levenberg_marquardt(residuals, start, iterations)[0]


# --- a configured estimator: the prior and both forms --------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class BiasEstimator:
    """What the ``online``, ``offline`` and ``smoother`` rows of the evaluation (and ``lgc-jax correct``) apply.

    ``prior`` is the mean best constant bias (``best_constant_bias``) of the input over the training
    sequences: for the raw gyro the IMU's typical bias, for a network's output what it leaves on average;
    ``prior_cov`` (rad^2/s^2, 3 rows, or empty for none) the covariance of those biases across the
    sequences. The other settings are chosen on the training sequences (``lgc_jax.research.tuning``).
    """

    prior: tuple[float, float, float] = (0.0, 0.0, 0.0)
    prior_cov: tuple[tuple[float, float, float], ...] = ()
    online: OnlineConfig = OnlineConfig()
    offline: OfflineConfig = OfflineConfig()
    smoother: OnlineConfig = OnlineConfig()  # the filter the offline smoother runs (its settings tuned for it)
    attitude: OnlineConfig | None = None  # the steered filter (its settings tuned for it); None: no such form
    # When set, the attitude form's output is the mean over these steered filters (each a search's choice with one
    # training sequence left out: a bag; reports/bias/bagging.md); ``attitude`` is then the choice on all of them.
    attitude_bag: tuple[OnlineConfig, ...] = ()
    steer: str = "attitude"  # how the attitude form steers (STEERING): to the filter's attitude, or its tilt only
    # The composite form (offline; reports/bias/composite.md): the smoother's heading with the attitude form's tilt.
    composite: bool = False

    @property
    def forms(self) -> tuple[str, ...]:
        """The forms this estimator has (``FORMS``; ``attitude`` only when configured, ``composite`` when set)."""
        return tuple(f for f in FORMS if (self.composite if f == "composite" else getattr(self, f) is not None))

    def __post_init__(self):
        if self.composite and self.attitude is None:
            raise ValueError("composite: set, but there is no attitude form (no `attitude:` section) to take the tilt from")
        if self.attitude_bag and self.attitude is None:
            raise ValueError("attitude_bag: set, but there is no attitude form (no `attitude:` section)")
        if self.steer not in STEERING[1:]:
            raise ValueError(f"steer: expected one of {STEERING[1:]}, got {self.steer!r}")
        if len(self.prior_cov) not in (0, 3):
            raise ValueError(f"prior_cov: expected 3 rows of 3 (or none), got {len(self.prior_cov)} rows")
        if self.prior_cov and np.linalg.eigvalsh(np.asarray(self.prior_cov)).min() < -1e-15:
            raise ValueError(f"prior_cov: not a covariance (negative eigenvalue): {self.prior_cov}")

    def prior_for(self, config: OnlineConfig | OfflineConfig) -> tuple[np.ndarray, np.ndarray]:
        """The prior mean and covariance that one of this estimator's forms starts from (``shrunk_prior`` by
        its ``prior_weight``)."""
        return shrunk_prior(self.prior, self.prior_cov, config.prior_weight)

    def online_rates(self, rates_Nx3, acc_Nx3, dt_N) -> np.ndarray:
        """``[N, 3]`` float64: ``rates - b_n``, the bias filtered from the past alone."""
        with jax.enable_x64(True):
            return np.asarray(OnlineFilter(self.online).rates(rates_Nx3, acc_Nx3, dt_N, *self.prior_for(self.online)))

    def offline_rates(self, rates_Nx3, acc_Np1x3, dt_N) -> np.ndarray:
        """``[N, 3]`` float64: ``rates - b``, one constant from the whole log."""
        with jax.enable_x64(True):
            n = len(dt_N)
            size = 1 << (n - 1).bit_length()  # a power of two: one program for logs from half its length (~10 s a compile)
            rates, acc, dt = (integrate.padded(np.asarray(x, np.float64), size + extra) for x, extra in ((rates_Nx3, 0), (acc_Np1x3, 1), (dt_N, 0)))
            dt = np.where(np.arange(size) < n, dt, 0.0)  # padded periods turn nothing; numpy: no program per length
            bias_3 = programs.call(_offline_jit, self.offline, rates, acc, dt, *self.prior_for(self.offline), n)[0]
            return np.asarray(rates_Nx3, np.float64) - np.asarray(bias_3)

    def smoother_rates(self, rates_Nx3, acc_Nx3, dt_N) -> np.ndarray:
        """``[N, 3]`` float64: ``rates - b_n``, the bias of the ``smoother`` filter smoothed over the whole log."""
        with jax.enable_x64(True):
            return np.asarray(OnlineFilter(self.smoother).smoothed_rates(rates_Nx3, acc_Nx3, dt_N, *self.prior_for(self.smoother)))

    def attitude_rates(self, rates_Nx3, acc_Nx3, dt_N, rot0_3x3=None) -> np.ndarray:
        """``[N, 3]`` float64: the steered filter's rates (``OnlineFilter(steer=self.steer)``, causal), which integrate
        from ``rot0_3x3`` (the attitude at sample 0; default the first sample's tilt) to its attitude; with an
        ``attitude_bag``, the mean of its filters' rates (each causal, so their mean is)."""
        if self.attitude is None:
            raise ValueError("this bias estimator has no attitude form (its YAML has no `attitude:` section)")
        with jax.enable_x64(True):
            return np.mean([OnlineFilter(c, steer=self.steer).rates(rates_Nx3, acc_Nx3, dt_N, *self.prior_for(c), rot0_3x3=rot0_3x3)
                            for c in self.attitude_bag or (self.attitude,)], axis=0)

    def composite_rates(self, rates_Nx3, acc_Np1x3, dt_N, rot0_3x3=None) -> np.ndarray:
        """``[N, 3]`` float64, offline: rates that integrate from ``rot0_3x3`` (default: the first sample's tilt) to
        the smoother's attitude with the attitude form's tilt (``with_tilt_of``; reports/bias/composite.md)."""
        with jax.enable_x64(True):
            acc = jnp.asarray(acc_Np1x3, jnp.float64)
            rot0 = tilt_from_acc(acc[0]) if rot0_3x3 is None else jnp.asarray(rot0_3x3, jnp.float64)
            dt = jnp.asarray(dt_N, jnp.float64)
            heading, tilt = (integrate.integrate(jnp.asarray(r), dt, rot0) for r in
                             (self.smoother_rates(rates_Nx3, acc[:-1], dt_N), self.attitude_rates(rates_Nx3, acc[:-1], dt_N, rot0)))
            return np.asarray(integrate.rates_between(with_tilt_of(heading, tilt), dt))

    def rates(self, form: str, rates_Nx3, acc_Np1x3, dt_N, rot0_3x3=None) -> np.ndarray:
        """``[N, 3]`` float64: ``rates`` less the bias of one of the forms (``FORMS``); ``acc_Np1x3`` is the
        specific force at the ``N + 1`` samples (the filters and the smoother take the first ``N``);
        ``rot0_3x3``, the attitude at sample 0, only the ``ATTITUDE_FORMS`` use."""
        if form == "composite":
            return self.composite_rates(rates_Nx3, acc_Np1x3, dt_N, rot0_3x3)
        if form == "attitude":
            return self.attitude_rates(rates_Nx3, acc_Np1x3[:-1], dt_N, rot0_3x3)
        if form == "online":
            return self.online_rates(rates_Nx3, acc_Np1x3[:-1], dt_N)
        if form == "offline":
            return self.offline_rates(rates_Nx3, acc_Np1x3, dt_N)
        if form == "smoother":
            return self.smoother_rates(rates_Nx3, acc_Np1x3[:-1], dt_N)
        raise ValueError(f"unknown bias form {form!r}; known: {', '.join(FORMS)}")


BIAS_FORMS = ("online", "offline", "smoother")  # the forms that take a bias alone from their input
FORMS = (*BIAS_FORMS, "attitude", "composite")  # what BiasEstimator.rates applies: the rows <input>+<form>
OFFLINE_FORMS = ("offline", "smoother", "composite")  # the forms that see the whole log (the others are causal)
ATTITUDE_FORMS = ("attitude", "composite")  # the forms whose rates integrate to their attitude from rot0_3x3
# --- generic: an IMU the project knows nothing about ---------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class GenericSettings:
    """The generic estimator's settings, in physical units and seconds (``generic_estimator`` turns them into
    samples at a log's rate): no dataset prior, a bias anywhere in a MEMS gyro's physical range."""

    block_s: float = 0.5  # s: one filter update, one rest decision
    window_s: float = 10.0  # s: one gravity residual of the offline fit
    tilt_s: float = 1.0  # s: the offline fit's first guess of the tilt averages the accelerometer over this
    prior_std: float = 0.05  # rad/s (2.9 deg/s): the bias's spread about zero, per axis
    bias_walk: float = 1e-4  # rad/s/sqrt(s)
    gyro_noise: float = 2e-3  # rad/s/sqrt(Hz), when the log does not measure its own (no rest) nor the user gives it
    rest_factor: float = 4.0  # a rest block's per-sample gyro spread is at most this times the noise's
    rest_gyro_std: float = 0.01  # rad/s: that bound when the noise is not known
    # m/s^2: the accelerometer's bound; in the online forms rest_factor times its measured spread where that is
    # more (the rotors of a MAV waiting to take off shake its IMU well past this)
    rest_acc_std: float = 0.3
    # rad/s: rest needs no prior: any mean gyro within this of zero may be a bias (the filter's first rest replaces
    # its prior with it: OnlineConfig.anchor_std)
    bias_range: float = 0.2
    gravity_std: float = 0.3  # rad
    gravity_gate: float = 0.3  # m/s^2
    velocity_std: float = 1.0  # m/s
    velocity_time: float = 0.3  # s
    offline_gravity_std: float = 0.1  # rad
    offline_prior_std: float = 0.05  # rad/s: the offline fit's prior_std
    offline_rest_agree: float = 0.0  # rad/s: the offline fit's rests must agree with their median (OfflineConfig.rest_agree); 0: any
    offline_gravity_std_rest: float = 0.0  # rad: the offline fit's second pass where the log rests (OfflineConfig.gravity_std_rest); 0: none
    steer: str = "tilt"
    wide_std: float = 0.0  # rad/s: the online forms' wide-prior twin until the first rest (OnlineConfig.wide_std); 0: none
    handover_odds: float = 5.0
    motion_noise: float = 0.0  # the online forms' gyro noise in motion from each block's own (OnlineConfig.motion_noise)
    rest_gate: float = 0.0  # sigmas: the online forms' later rests must agree with the bias (OnlineConfig.rest_gate); 0: any
    heading_trust: float = 1.0  # the online forms' heading corrections after the first rest (OnlineConfig.heading_trust)


# s: a datasheet's bias instability (the Allan deviation's floor, rad/s) read as the spread the bias walks in this
# long, so that the walk's density is instability / sqrt(this). The shipped bias_walk, 1e-4 rad/s/sqrt(s) chosen
# on logs, is 1e-3 rad/s (206 deg/h) by this reading: datasheets, at constant temperature, are tighter.
INSTABILITY_TIME_S = 100.0


def with_datasheet(settings: GenericSettings, bias_instability: float | None) -> GenericSettings:
    """``settings`` with the bias walk of a datasheet's ``bias_instability`` (rad/s; ``INSTABILITY_TIME_S``)."""
    if bias_instability is None:
        return settings
    return dataclasses.replace(settings, bias_walk=bias_instability / np.sqrt(INSTABILITY_TIME_S))


DEFAULT_GENERIC = GenericSettings()  # the dataclass's defaults (the grid searches about them), not the chosen ones
GENERIC_CONFIG = CONFIGS / "generic.yaml"  # the chosen GenericSettings


@functools.lru_cache(maxsize=8)  # frozen: a loop over 1,000 logs reads the file once
def generic_settings(path: str | Path = GENERIC_CONFIG) -> GenericSettings:
    """The shipped ``GenericSettings`` (chosen on EuRoC and TUM-VI together: ``python -m experiments.generic``)."""
    return schema.load(GenericSettings, path)


def generic_estimator(rate_hz: float, gyro_noise: float | None = None, settings: GenericSettings = GenericSettings(),
                      acc_noise: float | None = None) -> BiasEstimator:
    """A ``BiasEstimator`` for an IMU of unknown bias at ``rate_hz``: zero prior mean, ``settings.prior_std``
    about it, every block and window the same seconds at any rate; ``gyro_noise`` (rad/s/sqrt(Hz): measured at
    the log's rest, ``identity.measure``, or from a datasheet) sets the filter's noise and the rest bound,
    ``acc_noise`` (m/s^2/sqrt(Hz), likewise) the accelerometer's rest bound."""
    samples = lambda seconds: max(int(round(seconds * rate_hz)), 2)
    density = settings.gyro_noise if gyro_noise is None else gyro_noise
    spread = lambda noise: settings.rest_factor * noise * np.sqrt(rate_hz)  # per sample, from a noise density
    gyro_std = settings.rest_gyro_std if gyro_noise is None else spread(gyro_noise)
    acc_std = settings.rest_acc_std if acc_noise is None else max(settings.rest_acc_std, spread(acc_noise))
    rest = RestConfig(block=samples(settings.block_s), gyro_std=float(gyro_std), acc_std=settings.rest_acc_std, bias_range=settings.bias_range)
    # The online filter must find its first rest to anchor (V2_02's is on a shaking MAV: missed, 101.6 deg). The
    # offline fit sees the whole log's gravity and weighs every rest second: it keeps the fixed bound, for rotors
    # spinning at rest bias it (their rest is not their flight: RestConfig.offset; training 2.03 -> 2.14 deg).
    online_rest = dataclasses.replace(rest, acc_std=float(acc_std))
    online = OnlineConfig(block=samples(settings.block_s), gyro_noise=density, bias_walk=settings.bias_walk,
                          prior_std=settings.prior_std, gravity_std=settings.gravity_std, gravity_gate=settings.gravity_gate,
                          velocity_std=settings.velocity_std, velocity_time=settings.velocity_time, anchor_std=settings.bias_range,
                          wide_std=settings.wide_std, handover_odds=settings.handover_odds, motion_noise=settings.motion_noise,
                          rest_gate=settings.rest_gate, heading_trust=settings.heading_trust, rest=online_rest)  # fmt: skip
    offline = OfflineConfig(window=samples(settings.window_s), gravity_std=settings.offline_gravity_std,
                            prior_std=settings.offline_prior_std, tilt_samples=samples(settings.tilt_s),
                            rest_agree=settings.offline_rest_agree, gravity_std_rest=settings.offline_gravity_std_rest, rest=rest)
    # The smoother's backward pass assumes no reset of the covariance, nor a handover: it keeps the prior.
    return BiasEstimator(online=online, offline=offline, smoother=dataclasses.replace(online, anchor_std=0.0, wide_std=0.0), attitude=online,
                         steer=settings.steer)


def generic_for_log(t_s_N, gyro_Nx3, acc_Nx3, settings: GenericSettings, gyro_noise: float | None = None
                    ) -> tuple[BiasEstimator, identity.Measured]:
    """The generic estimator of one log (``generic_estimator``): its own rate, and its noise densities measured
    where it rests (``identity.measure``; ``gyro_noise``, e.g. a datasheet's, in place of the gyro's), with
    what was measured."""
    measured = identity.measure(t_s_N, gyro_Nx3, acc_Nx3)
    noise = gyro_noise or measured.gyro_noise
    return generic_estimator(measured.rate_hz, noise, settings, measured.acc_noise), measured


_offline_jit = jax.jit(offline_bias)  # the config's numbers traced: one compile per padded length


# --- files: an estimator is a YAML of its fields (unknown keys rejected) ---------------------------------------


def default_config_path(dataset: str) -> Path:
    """The raw gyro's estimator of a dataset: ``lgc_jax/configs/bias_<dataset>.yaml`` for a shipped one (in the
    package), ``DIR/bias.yaml`` for a dataset folder (``python -m experiments.tune_bias --dataset DIR`` writes it)."""
    return Path(dataset) / "bias.yaml" if data.is_folder(dataset) else CONFIGS / f"bias_{dataset}.yaml"


def dataset_estimator(dataset: str) -> BiasEstimator:
    """The raw gyro's estimator of a dataset (``default_config_path``); for a folder with none tuned yet, the
    generic estimator at its rate."""
    path = default_config_path(dataset)
    if data.is_folder(dataset) and not path.is_file():
        return generic_estimator(data.rate_hz(dataset), None, generic_settings())
    return schema.load(BiasEstimator, path)


def load_estimator(path_or_dataset: str | Path) -> BiasEstimator:
    """A ``BiasEstimator`` from YAML (unknown keys rejected), or a dataset's (``dataset_estimator``: a shipped
    name, or a folder) when the path has no suffix."""
    path = Path(path_or_dataset)
    return dataset_estimator(str(path_or_dataset)) if not path.suffix else schema.load(BiasEstimator, path)


def write_estimator(estimator: BiasEstimator, path: str | Path, header: str) -> None:
    """``estimator`` as YAML at ``path``, ``header`` (its provenance) as comment lines above it."""
    schema.dump(estimator, path, header)
