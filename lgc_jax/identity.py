"""An IMU's identity: its sample rate, the noise of its gyro and accelerometer at rest and its gyro bias,
measured from logs, recorded for the IMU a pipeline was fitted to, and compared with a new log before any heavy
work, so that a pipeline fitted to one IMU does not silently correct another's gyro (``lgc-jax correct``).

    identity = load("euroc")                       # lgc_jax/configs/imu_euroc.yaml
    problems = check(identity, measure(t_s_N, gyro_Nx3, acc_Nx3))   # [] when the log looks like that IMU

Rest is found relative to the log's own noise floor: the longest run of blocks of ``REST_SECONDS`` whose gyro
and accelerometer hardly vary, whose specific force is gravity and whose gyro spread is within ``FLOOR_FACTOR``
of the quietest such blocks; and it is rest only when those blocks' mean gyros agree within their noise (a
hand held still wanders by more: TUM-VI's sequences never rest). No JAX computation: it runs before the
network or an estimator starts.
"""

from __future__ import annotations

import dataclasses
import typing
from pathlib import Path

import numpy as np

from lgc_jax import schema

GRAVITY = 9.80665  # m/s^2
REST_SECONDS = 0.5  # one rest decision per block of this length
REST_GYRO = 0.05  # rad/s: the largest per-axis spread of a rest block's gyro samples (any IMU's noise is below)
REST_ACC = 0.5  # m/s^2: likewise for the accelerometer
REST_NORM = 0.3  # m/s^2: the largest | |mean specific force| - g | of a rest block
FLOOR_FACTOR = 2.0  # a rest block's gyro spread is at most this times the quietest calm blocks' (10th percentile)
MIN_REST_SECONDS = 1.0  # less rest than this measures no noise and no bias
STILL_FACTOR = 3.0  # at rest the blocks' mean gyros spread by at most this times their noise (spread / sqrt(samples))
# The same within the rest, over SUB_SECONDS: a hand's tremor held still passes two 0.5-s blocks by chance
# (TUM-VI's room6 at 400 Hz: 2.4) but not a tenth of a second (9.6-21 over TUM-VI's rooms at 100-400 Hz), where a
# true rest's noise does, band-limited or not (0.5-3.0 over EuRoC's eleven sequences at 100-400 Hz)
SUB_SECONDS = 0.1
SUB_STILL_FACTOR = 5.0
NOISE_FACTOR = 2.0  # a noise density more than this factor beyond the range recorded is another sensor
BIAS_SIGMAS = 4.0  # a bias at rest further than this many recorded spreads (or BIAS_FLOOR) is another sensor
BIAS_FLOOR = 0.005  # rad/s: the least tolerance on the bias (a day's change of a MEMS gyro's bias)
RATE_TOLERANCE = 0.02  # a rate further off than this, relatively, is warned about


class Measured(typing.NamedTuple):
    """What one log shows of its IMU; the noise and bias are None when it rests less than ``MIN_REST_SECONDS``."""

    rate_hz: float
    rest_s: float
    gyro_noise: float | None  # rad/s/sqrt(Hz): the gyro's noise density at rest (median over blocks and axes)
    acc_noise: float | None  # m/s^2/sqrt(Hz)
    bias_at_rest: tuple[float, float, float] | None  # rad/s: the mean gyro over the rest blocks


@dataclasses.dataclass(frozen=True)
class ImuIdentity:
    """The IMU a pipeline was fitted to, as recorded in ``lgc_jax/configs/imu_<dataset>.yaml``."""

    name: str = ""
    rate_hz: float = 0.0
    gyro_noise: tuple[float, float] | None = None  # rad/s/sqrt(Hz) at rest, the lowest and highest of its logs; None: they never rest
    acc_noise: tuple[float, float] | None = None  # m/s^2/sqrt(Hz), likewise
    bias: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s: the gyro's bias (at rest where its logs rest)
    bias_std: tuple[float, float, float] = (0.0, 0.0, 0.0)  # rad/s: its spread from log to log
    how: str = ""  # what it was measured on


def measure(t_s_N, gyro_Nx3, acc_Nx3, first: bool = False) -> Measured:
    """The identity one log shows (``Measured``): its rate from the median step, and at rest (when it rests)
    its noise densities and its gyro's mean, over its longest rest (``first``: its first rest of at least
    ``MIN_REST_SECONDS``)."""
    t = np.asarray(t_s_N, np.float64)
    rate = 1.0 / float(np.median(np.diff(t)))
    gyro = _blocks(np.asarray(gyro_Nx3, np.float64), REST_SECONDS * rate)
    acc = _blocks(np.asarray(acc_Nx3, np.float64), REST_SECONDS * rate)
    m = gyro.shape[1]
    if not len(gyro):
        return Measured(rate, 0.0, None, None, None)
    gyro_spread, acc_spread = gyro.std(axis=1), acc.std(axis=1)
    calm = ((gyro_spread.max(axis=1) < REST_GYRO) & (acc_spread.max(axis=1) < REST_ACC)
            & (np.abs(np.linalg.norm(acc.mean(axis=1), axis=1) - GRAVITY) < REST_NORM))  # fmt: skip
    if not calm.any():
        return Measured(rate, 0.0, None, None, None)
    floor = np.percentile(gyro_spread.max(axis=1)[calm], 10)
    least = int(round(MIN_REST_SECONDS / REST_SECONDS))  # blocks: a count, so that 199.99 Hz is not short of a second
    rest = _run(calm & (gyro_spread.max(axis=1) <= FLOOR_FACTOR * floor), least if first else None)
    rest_s = float(rest.sum() * m / rate)
    if rest.sum() < least:
        return Measured(rate, rest_s, None, None, None)
    if not _agree(gyro[rest], STILL_FACTOR) or not _agree(_blocks(gyro[rest].reshape(-1, 3), SUB_SECONDS * rate), SUB_STILL_FACTOR):
        return Measured(rate, 0.0, None, None, None)  # still, not at rest
    density = 1.0 / np.sqrt(rate)  # a white noise's per-sample spread times this is its density
    return Measured(rate, rest_s, float(np.median(gyro_spread[rest]) * density), float(np.median(acc_spread[rest]) * density),
                    tuple(float(b) for b in gyro[rest].mean(axis=(0, 1))))  # fmt: skip


def _blocks(x_Nx3: np.ndarray, samples: float) -> np.ndarray:
    """``[K, m, 3]``: ``x`` in whole blocks of ``m = round(samples)`` (at least 2)."""
    m = max(int(round(samples)), 2)
    return x_Nx3[: len(x_Nx3) // m * m].reshape(-1, m, 3)


def _agree(blocks_KxMx3: np.ndarray, factor: float) -> bool:
    """Whether the blocks' mean gyros spread by at most ``factor`` times their noise (spread / sqrt(samples))."""
    wander = blocks_KxMx3.mean(axis=1).std(axis=0)  # per axis
    noise = np.median(blocks_KxMx3.std(axis=1), axis=0) / np.sqrt(blocks_KxMx3.shape[1])
    return bool((wander <= factor * noise).all())


def _run(mask_K: np.ndarray, first_of: int | None = None) -> np.ndarray:
    """``mask_K`` with only its longest run of consecutive True kept (``first_of``: its first run of at least
    that many, else its longest)."""
    edges = np.flatnonzero(np.diff(np.concatenate([[0], mask_K.astype(int), [0]])))
    if not len(edges):
        return mask_K
    starts, ends = edges[::2], edges[1::2]
    long_enough = np.flatnonzero(ends - starts >= first_of) if first_of else []
    i = int(long_enough[0]) if len(long_enough) else int(np.argmax(ends - starts))
    out = np.zeros_like(mask_K)
    out[starts[i] : ends[i]] = True
    return out


def of_logs(name: str, measured: typing.Sequence[Measured], fallback_bias_3=None, fallback_std_3=None, how: str = "") -> ImuIdentity:
    """The identity of an IMU from its logs: the median rate and noise densities, the mean and spread of the
    biases at rest; where fewer than two logs rest, ``fallback_bias_3`` +- ``fallback_std_3`` (e.g. an
    estimator's prior: the best constant bias of its training logs, and their spread)."""
    resting = [m for m in measured if m.bias_at_rest is not None]
    if len(resting) >= 2:
        biases = np.array([m.bias_at_rest for m in resting])
        bias, std = biases.mean(axis=0), biases.std(axis=0, ddof=1)
    elif fallback_bias_3 is not None:
        bias, std = np.asarray(fallback_bias_3, np.float64), np.asarray(fallback_std_3, np.float64)
    else:
        raise ValueError(f"{name}: fewer than two logs rest, and no fallback bias was given")
    noise = lambda values: (float(min(values)), float(max(values))) if values else None
    return ImuIdentity(
        name=name, rate_hz=float(np.median([m.rate_hz for m in measured])),
        gyro_noise=noise([m.gyro_noise for m in resting]), acc_noise=noise([m.acc_noise for m in resting]),
        bias=tuple(float(b) for b in bias), bias_std=tuple(float(s) for s in std), how=how,
    )  # fmt: skip


def rate_warning(identity: ImuIdentity, measured: Measured) -> str | None:
    """A sentence when the log's rate is more than ``RATE_TOLERANCE`` off the identity's, else None."""
    off = measured.rate_hz / identity.rate_hz - 1.0
    if abs(off) <= RATE_TOLERANCE:
        return None
    return (f"sample rate {measured.rate_hz:.2f} Hz differs by {off:+.1%} from the {identity.rate_hz:.2f} Hz of the "
            f"{identity.name} IMU: its estimator's blocks are samples, so they span {1 / (1 + off):.2f} times the time "
            "they were tuned for, and the network sees another signal unless resampled")  # fmt: skip


def check(identity: ImuIdentity, measured: Measured) -> list[str]:
    """What differs between the log and the identity's IMU, one sentence each ([] when nothing does). A log that
    does not rest shows no noise and no bias: nothing to compare there."""
    problems = []
    if measured.bias_at_rest is not None:
        tolerance = np.maximum(BIAS_SIGMAS * np.asarray(identity.bias_std), BIAS_FLOOR)
        off = np.abs(np.asarray(measured.bias_at_rest) - np.asarray(identity.bias)) > tolerance
        if off.any():
            axes = ", ".join(f"{a} = {measured.bias_at_rest[i]:+.4f}" for i, a in enumerate("xyz") if off[i])
            expected = ", ".join(f"{a} = {identity.bias[i]:+.4f} +- {tolerance[i]:.4f}" for i, a in enumerate("xyz") if off[i])
            problems.append(f"at rest this gyro reads {axes} rad/s; the {identity.name} IMU reads {expected}")
    for what, got, recorded, unit in (("gyro", measured.gyro_noise, identity.gyro_noise, "rad/s/sqrt(Hz)"),
                                      ("accelerometer", measured.acc_noise, identity.acc_noise, "m/s^2/sqrt(Hz)")):  # fmt: skip
        if got is not None and recorded and not recorded[0] / NOISE_FACTOR <= got <= recorded[1] * NOISE_FACTOR:
            problems.append(f"at rest the {what} noise is {got:.2e} {unit}; the {identity.name} IMU's is "
                            f"{recorded[0]:.2e} to {recorded[1]:.2e}")
    return problems


def path(dataset: str) -> Path:
    """``lgc_jax/configs/imu_<dataset>.yaml``: the identity of the IMU a dataset's pipelines were fitted to."""
    return Path(__file__).resolve().parent / "configs" / f"imu_{dataset}.yaml"


def load(dataset_or_path: str | Path) -> ImuIdentity:
    """The identity recorded for a dataset (by name) or in a YAML file (unknown keys rejected)."""
    p = Path(dataset_or_path)
    return schema.load(ImuIdentity, p if p.suffix else path(str(dataset_or_path)))


