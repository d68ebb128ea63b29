"""A dataset's ``dataset.yaml``: its IMU, rate, frames, file format and sequences with their roles.

A dataset is a folder: ``dataset.yaml`` beside the sequences. EuRoC and TUM-VI ship theirs
(``lgc_jax/datasets/<name>/dataset.yaml``), which work as they are when copied beside a user's own npz files.

    name: my_robot                  # free text; names the runs and the rows
    imu: Bosch BMI088               # free text
    rate_hz: 400.0                  # nominal; a sequence whose median rate is further off than rate_tolerance is refused
    format: csv                     # npz | asl | csv | bag | hdf5 (a sequence may say otherwise)
    csv: {time: "time [s]", gyro: [gx, gy, gz], acc: [ax, ay, az], gt_time: t, q_wxyz: [qw, qx, qy, qz], p: [x, y, z]}
    frames: {imu_axes: [x, y, z], gt_body: imu}
    sequences:
      run1: {role: train}           # train | validation | test | all (all: for leave-one-sequence-out only)
      run2: {role: test, path: logs/run2_imu.csv, gt_path: logs/run2_mocap.csv}

Unknown keys are refused, naming the file and the key (``lgc_jax.schema``).
"""

from __future__ import annotations

import dataclasses
import functools
import pathlib

from lgc_jax import schema

FILENAME = "dataset.yaml"
ROLES = ("train", "validation", "test", "all")
FORMATS = ("npz", "asl", "csv", "bag", "hdf5")
TIME_UNITS = {"s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9}
AXES = ("x", "y", "z", "-x", "-y", "-z")
SHIPPED = pathlib.Path(__file__).resolve().parents[1] / "datasets"  # lgc_jax/datasets/<name>/dataset.yaml


@dataclasses.dataclass(frozen=True)
class SequenceSpec:
    """One sequence; ``path`` (and ``gt_path`` for csv) relative to the folder, defaults by format:
    ``<name>.npz``, ``<name>/`` (asl, holding ``mav0/``), ``<name>.csv`` + ``<name>_gt.csv``, ``<name>.bag``, ``<name>.h5``."""

    role: str = "all"
    path: str = ""
    gt_path: str = ""
    format: str = ""  # empty: the dataset's
    samples: int = 0  # the expected number of samples once read; 0: not checked

    def __post_init__(self):
        schema.check_choice("role", self.role, ROLES)
        if self.format:
            schema.check_choice("format", self.format, FORMATS)


@dataclasses.dataclass(frozen=True)
class CsvSpec:
    """Column names of a CSV pair: an IMU file and a ground-truth file (any order of columns, others ignored)."""

    time: str = "t"
    time_unit: str = "s"
    gyro: tuple[str, str, str] = ("gx", "gy", "gz")  # rad/s
    acc: tuple[str, str, str] = ("ax", "ay", "az")  # m/s^2
    gt_time: str = "t"
    gt_time_unit: str = "s"
    q_wxyz: tuple[str, str, str, str] = ("qw", "qx", "qy", "qz")  # body -> world
    p: tuple[str, str, str] = ("px", "py", "pz")  # m
    v: tuple[str, ...] = ()  # m/s; empty: the derivative of the position

    def __post_init__(self):
        schema.check_choice("time_unit", self.time_unit, tuple(TIME_UNITS))
        schema.check_choice("gt_time_unit", self.gt_time_unit, tuple(TIME_UNITS))
        if len(self.v) not in (0, 3):
            raise ValueError(f"v names 0 or 3 columns, got {list(self.v)}")


@dataclasses.dataclass(frozen=True)
class Hdf5Spec:
    """Dataset names inside an HDF5 file (the optional ``h5py``): times [N], vectors [N, 3], quaternions [N, 4]."""

    time: str = "imu/t"
    time_unit: str = "s"
    gyro: str = "imu/gyro"
    acc: str = "imu/acc"
    gt_time: str = "gt/t"
    gt_time_unit: str = "s"
    q_wxyz: str = "gt/q_wxyz"
    p: str = "gt/p"
    v: str = ""  # empty: the derivative of the position

    def __post_init__(self):
        schema.check_choice("time_unit", self.time_unit, tuple(TIME_UNITS))
        schema.check_choice("gt_time_unit", self.gt_time_unit, tuple(TIME_UNITS))


@dataclasses.dataclass(frozen=True)
class AslSpec:
    """Files of the ASL layout (EuRoC, TUM-VI) inside each sequence's folder; the ground truth is either
    EuRoC's 17 columns (pose, velocity, biases) or TUM-VI's 8 (pose)."""

    imu_csv: str = "mav0/imu0/data.csv"
    gt_csv: str = "mav0/state_groundtruth_estimate0/data.csv"


@dataclasses.dataclass(frozen=True)
class BagSpec:
    """Topics of a ROS 1 / ROS 2 bag; empty: the bag's only ``sensor_msgs/Imu`` topic / its only pose topic."""

    imu_topic: str = ""
    pose_topic: str = ""


@dataclasses.dataclass(frozen=True)
class FramesSpec:
    """How the stored axes relate to the IMU's and the ground truth's body to the IMU.

    ``imu_axes``: the stored axis (signed) that is the IMU frame's x, y and z, e.g. ``[y, -x, z]``.
    ``gt_body``: ``imu`` (the ground-truth pose is the IMU's) or ``extrinsic`` (of a rigidly attached body:
    the IMU's attitude is ``q_world_body * q_body_imu_wxyz``; positions are left as the body's).
    """

    imu_axes: tuple[str, str, str] = ("x", "y", "z")
    gt_body: str = "imu"
    q_body_imu_wxyz: tuple[float, float, float, float] = (1.0, 0.0, 0.0, 0.0)

    def __post_init__(self):
        for axis in self.imu_axes:
            schema.check_choice("imu_axes", axis, AXES)
        if sorted(a[-1] for a in self.imu_axes) != ["x", "y", "z"]:
            raise ValueError(f"imu_axes must name x, y and z once each, got {list(self.imu_axes)}")
        schema.check_choice("gt_body", self.gt_body, ("imu", "extrinsic"))
        if abs(sum(c * c for c in self.q_body_imu_wxyz) - 1.0) > 1e-6:
            raise ValueError(f"q_body_imu_wxyz must be a unit quaternion, got {list(self.q_body_imu_wxyz)}")


@dataclasses.dataclass(frozen=True)
class DatasetSpec:
    """The content of a ``dataset.yaml`` (see the module docstring)."""

    name: str
    rate_hz: float
    sequences: dict[str, SequenceSpec]
    rate_tolerance: float = 0.02
    imu: str = ""
    format: str = "npz"
    max_gt_gap_s: float = 0.01  # an IMU sample further than this from a ground-truth sample is marked invalid
    frames: FramesSpec = FramesSpec()
    csv: CsvSpec = CsvSpec()
    hdf5: Hdf5Spec = Hdf5Spec()
    asl: AslSpec = AslSpec()
    bag: BagSpec = BagSpec()

    def __post_init__(self):
        if not self.name.strip():
            raise ValueError("name must not be empty")
        if self.rate_hz <= 0 or not 0 < self.rate_tolerance < 1:
            raise ValueError(f"rate_hz must be > 0 and rate_tolerance in (0, 1), got {self.rate_hz}, {self.rate_tolerance}")
        schema.check_choice("format", self.format, FORMATS)
        if not self.sequences:
            raise ValueError("sequences must name at least one sequence")

    def names(self, *roles: str) -> list[str]:
        """The sequences with one of ``roles`` (all of them when none is given), in the file's order."""
        return [n for n, s in self.sequences.items() if not roles or s.role in roles]


def load(path) -> DatasetSpec:
    """The ``DatasetSpec`` of a ``dataset.yaml`` file or of the folder holding one."""
    path = pathlib.Path(path)
    if path.is_dir():
        path = path / FILENAME
    if not path.is_file():
        raise FileNotFoundError(f"{path}: no such file (a dataset folder holds a {FILENAME}: see lgc_jax/data/spec.py)")
    return schema.load(DatasetSpec, path)


@functools.cache
def shipped() -> dict[str, DatasetSpec]:
    """The datasets this package knows by name (EuRoC, TUM-VI): ``lgc_jax/datasets/<name>/dataset.yaml``."""
    specs = {p.parent.name: load(p) for p in sorted(SHIPPED.glob(f"*/{FILENAME}"))}
    for folder, s in specs.items():
        if s.name != folder:
            raise schema.ConfigError(f"{SHIPPED / folder / FILENAME}: name {s.name!r} differs from its folder")
    return specs
