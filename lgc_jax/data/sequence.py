"""The in-memory IMU sequence every reader produces, and the errors readers raise.

Whatever the source (the preprocessed npz files or the official ASL csv layout), a reader ends
in :func:`make_sequence`, so both go through the same checks and the same dtypes.
"""

from __future__ import annotations

import dataclasses
import functools

import numpy as np

from lgc_jax.data import spec

# A stored unit quaternion in float32 is unit to ~1e-7; anything further off is not one.
QUAT_NORM_TOL = 1e-3


class DataError(ValueError):
    """The content of a data file is wrong. The message names the file (and line/column/key)."""


class DataNotFoundError(FileNotFoundError):
    """A data file or folder is missing. The message says what was looked for and what to do."""


@dataclasses.dataclass(frozen=True, eq=False)  # eq=False: element-wise array == has no truth value
class Sequence:
    """One recording: IMU samples with ground truth interpolated at every IMU timestamp.

    Attributes (N samples):
        t: [N] float64 seconds (Unix time), strictly increasing.
        gyro: [N, 3] float32 raw angular rate, rad/s, body frame.
        acc: [N, 3] float32 raw specific force, m/s^2, body frame.
        q_gt_wxyz: [N, 4] float32 unit quaternions (w, x, y, z), body -> world.
        p_gt: [N, 3] float32 position, m, world frame.
        v_gt: [N, 3] float32 velocity, m/s, world frame.
        gt_valid: [N] bool, True where ground truth was really measured within 10 ms.
        dataset: the dataset's name ("euroc", "tumvi", a dataset folder's ``name``, or "custom").
    """

    name: str
    t: np.ndarray
    gyro: np.ndarray
    acc: np.ndarray
    q_gt_wxyz: np.ndarray
    p_gt: np.ndarray
    v_gt: np.ndarray
    gt_valid: np.ndarray
    dataset: str = "custom"

    @property
    def n(self) -> int:
        return int(self.t.shape[0])

    def __len__(self) -> int:
        return self.n

    @property
    def dt_s(self) -> float:
        """Median sample period in seconds (robust to the odd dropped sample)."""
        return float(np.median(np.diff(self.t)))

    @property
    def rate_hz(self) -> float:
        return 1.0 / self.dt_s

    @property
    def imu(self) -> np.ndarray:
        """[N, 6] float32 ``[gyro, acc]``, the network's input channels (SPEC.md section 2)."""
        return np.concatenate([self.gyro, self.acc], axis=1)

    def slice(self, start: int, stop: int) -> Sequence:
        """Samples ``start:stop`` (same name and world frame; positions are not re-zeroed)."""
        s = np.s_[start:stop]
        return dataclasses.replace(
            self,
            t=self.t[s],
            gyro=self.gyro[s],
            acc=self.acc[s],
            q_gt_wxyz=self.q_gt_wxyz[s],
            p_gt=self.p_gt[s],
            v_gt=self.v_gt[s],
            gt_valid=self.gt_valid[s],
        )


_FIELDS = (  # attribute, trailing shape, dtype
    ("t", (), np.float64),
    ("gyro", (3,), np.float32),
    ("acc", (3,), np.float32),
    ("q_gt_wxyz", (4,), np.float32),
    ("p_gt", (3,), np.float32),
    ("v_gt", (3,), np.float32),
    ("gt_valid", (), np.bool_),
)


def make_sequence(name: str, dataset: str, where: str, keys: dict[str, str] | None = None, rate=None, **arrays):
    """Check raw arrays and build a :class:`Sequence` with the schema's dtypes.

    ``where`` names the source in error messages (a file); ``keys`` maps attribute names to the
    names the source uses (e.g. ``q_gt_wxyz`` -> ``q_gt`` in npz files); ``rate`` is the expected
    ``(rate_hz, relative tolerance)`` (default: the registered dataset's, else not checked).
    """
    keys = keys or {}
    if not dataset:
        raise ValueError("dataset must be a non-empty name")
    out = {}
    n = None
    for attr, tail, dtype in _FIELDS:
        label = f"{where}: {keys.get(attr, attr)!r}"
        a = np.asarray(arrays[attr])
        if n is None:
            n = a.shape[0] if a.ndim else 0
        if a.shape != (n, *tail):
            raise DataError(f"{label} has shape {a.shape}, expected {(n, *tail)}")
        if dtype is np.bool_:
            if a.dtype != np.bool_:
                raise DataError(f"{label} has dtype {a.dtype}, expected bool")
        else:
            if not np.issubdtype(a.dtype, np.floating):
                raise DataError(f"{label} has dtype {a.dtype}, expected floating point")
            bad = ~np.isfinite(a)
            if bad.any():
                row = int(np.argwhere(bad)[0][0])
                raise DataError(f"{label} is not finite (NaN or inf) at sample {row}")
        out[attr] = a.astype(dtype, copy=False)
    if n < 2:
        raise DataError(f"{where}: {n} samples, need at least 2")
    steps = np.diff(out["t"])
    if (steps <= 0).any():
        i = int(np.argmax(steps <= 0)) + 1
        raise DataError(f"{where}: {keys.get('t', 't')!r} does not increase at sample {i}")
    reg = registry().get(dataset)
    if rate is None and reg is not None:
        rate = (reg["rate_hz"], reg["rate_tolerance"])
    if rate is not None:
        measured = 1.0 / float(np.median(steps))
        if abs(measured / rate[0] - 1.0) > rate[1]:
            raise DataError(
                f"{where}: sample rate {measured:.2f} Hz is far from the {rate[0]} Hz expected for "
                f"{dataset} (tolerance {rate[1]:.0%})"
            )
    norms = np.linalg.norm(out["q_gt_wxyz"].astype(np.float64), axis=1)
    if (np.abs(norms - 1.0) > QUAT_NORM_TOL).any():
        i = int(np.argmax(np.abs(norms - 1.0) > QUAT_NORM_TOL))
        raise DataError(
            f"{where}: {keys.get('q_gt_wxyz', 'q_gt_wxyz')!r} at sample {i} has norm {norms[i]:.6g}, "
            "expected a unit quaternion"
        )
    return Sequence(name=name, dataset=dataset, **out)


@functools.cache
def registry() -> dict:
    """The shipped datasets (``lgc_jax/datasets/*/dataset.yaml``) by name: rates, ASL file names, the paper's
    splits and each sequence's number of samples, as plain data."""
    return {
        name: {
            "rate_hz": s.rate_hz,
            "rate_tolerance": s.rate_tolerance,
            "imu_csv": s.asl.imu_csv,
            "gt_csv": s.asl.gt_csv,
            "train": s.names("train"),
            "test": s.names("test"),
            "samples": {n: q.samples for n, q in s.sequences.items()},
        }
        for name, s in spec.shipped().items()
    }
