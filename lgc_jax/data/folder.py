"""A dataset as a folder: read the sequences of a ``dataset.yaml`` in any of the
formats it names (npz, ASL, a CSV pair, ROS bag, HDF5), and check the whole folder.

    spec = spec_lib.load("path/to/my_dataset")      # path/to/my_dataset/dataset.yaml
    seqs = read(spec, "path/to/my_dataset", split_names(spec, "train"))

(``lgc_jax.data.locate.resolve`` finds the spec and folder of a shipped dataset's name or of a folder.)

Every reader ends in :func:`lgc_jax.data.readers.synchronised` (or ``make_sequence`` for npz): ground truth at
its own rate is interpolated at the IMU stamps, samples further than ``max_gt_gap_s`` from it marked invalid.
"""

from __future__ import annotations

import dataclasses
import pathlib
import typing

import numpy as np

from lgc_jax.data import bags, readers
from lgc_jax.data import spec as spec_lib
from lgc_jax.data.sequence import DataError, DataNotFoundError, Sequence
from lgc_jax.data.spec import DatasetSpec

_DEFAULT_PATHS = {"npz": "{}.npz", "asl": "{}", "csv": "{}.csv", "bag": "{}.bag", "hdf5": "{}.h5"}
SPLITS = ("train", "validation", "test", "all")


def split_names(spec: DatasetSpec, split) -> list[str]:
    """The sequences of ``split``: a role ("train", "validation", "test"), "all" (every sequence), or a list of names."""
    where = f"{spec.name} ({spec_lib.FILENAME})"
    if isinstance(split, str):
        if split not in SPLITS:
            raise ValueError(f"split must be one of {SPLITS} or a list of names, got {split!r}")
        names = spec.names() if split == "all" else spec.names(split)
        if not names and split != "validation":
            raise ValueError(f"{where}: no sequence has the role {split!r}; roles: {sorted({s.role for s in spec.sequences.values()})}")
        return names
    unknown = [n for n in split if n not in spec.sequences]
    if unknown:
        raise ValueError(f"{where}: no sequence {', '.join(unknown)}; it has {', '.join(spec.sequences)}")
    return list(split)


def source_paths(spec: DatasetSpec, root: pathlib.Path, name: str) -> tuple[str, pathlib.Path, pathlib.Path | None]:
    """(format, the sequence's file or folder, the ground-truth CSV of a CSV pair or None)."""
    entry = spec.sequences[name]
    fmt = entry.format or spec.format
    path = root / (entry.path or _DEFAULT_PATHS[fmt].format(name))
    gt = root / (entry.gt_path or f"{name}_gt.csv") if fmt == "csv" else None
    return fmt, path, gt


def read_one(spec: DatasetSpec, root, name: str) -> Sequence:
    """Sequence ``name`` of the dataset, in its IMU's frame (``frames``); DataError / DataNotFoundError name the file."""
    root = pathlib.Path(root)
    fmt, path, gt_path = source_paths(spec, root, name)
    rate = (spec.rate_hz, spec.rate_tolerance)
    sync = {"rate": rate, "max_gap_ns": int(round(spec.max_gt_gap_s * 1e9))}
    if fmt == "npz":
        seq = readers.load_npz(path, dataset=spec.name, name=name, rate=rate)
    elif fmt == "asl":
        folder = readers.asl_root(path)
        gt = folder / spec.asl.gt_csv
        seq = readers.asl_to_sequence(folder / spec.asl.imu_csv, gt, spec.name, name, layout=readers.gt_layout(gt), **sync)
    elif fmt == "csv":
        seq = _read_csv_pair(spec, name, path, gt_path, sync)
    elif fmt == "bag":
        if not path.exists():
            raise DataNotFoundError(f"{path}: no such bag")
        seq = bags.read_sequence(path, spec.name, name, spec.bag.imu_topic or None, spec.bag.pose_topic or None, **sync)
    else:
        seq = _read_hdf5(spec, name, path, sync)
    return _in_imu_frame(seq, spec.frames)


def read(spec: DatasetSpec, root, names: typing.Iterable[str]) -> list[Sequence]:
    return [read_one(spec, root, n) for n in names]


# --- frames ------------------------------------------------------------------------------------------------


def _axes_matrix(axes) -> np.ndarray:
    """[3, 3] signed permutation whose row i picks the stored axis that is the IMU's axis i."""
    m = np.zeros((3, 3))
    for i, a in enumerate(axes):
        m[i, "xyz".index(a[-1])] = -1.0 if a.startswith("-") else 1.0
    return m


def quat_mul_wxyz(a_Nx4: np.ndarray, b_4: np.ndarray) -> np.ndarray:
    """Hamilton products ``a * b`` of (w, x, y, z) quaternions (numpy; reading needs no JAX)."""
    w1, x1, y1, z1 = np.moveaxis(a_Nx4, -1, 0)
    w2, x2, y2, z2 = b_4
    return np.stack(
        [w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
         w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2], axis=-1,
    )  # fmt: skip


def _in_imu_frame(seq: Sequence, frames: spec_lib.FramesSpec) -> Sequence:
    """``seq`` with its gyro and accelerometer in the IMU's axes and its attitude the IMU's (the identity frames
    leave the arrays untouched, bit for bit)."""
    changes = {}
    if tuple(frames.imu_axes) != ("x", "y", "z"):
        m = _axes_matrix(frames.imu_axes)
        changes |= {"gyro": (seq.gyro.astype(np.float64) @ m.T).astype(np.float32),
                    "acc": (seq.acc.astype(np.float64) @ m.T).astype(np.float32)}  # fmt: skip
    if frames.gt_body == "extrinsic":
        q = quat_mul_wxyz(seq.q_gt_wxyz.astype(np.float64), np.asarray(frames.q_body_imu_wxyz))
        changes["q_gt_wxyz"] = (q / np.linalg.norm(q, axis=1, keepdims=True)).astype(np.float32)
    return dataclasses.replace(seq, **changes) if changes else seq


# --- CSV pair and HDF5 ----------------------------------------------------------------------------------------


def _columns(path: pathlib.Path, wanted: dict[str, tuple[str, ...]], time_col: str, unit: str):
    """(times in ns [R], {role: [R, k] float64}) of the columns ``wanted`` (role -> column names) of a CSV with a
    header; errors name the file, the line and the column."""
    if not path.is_file():
        raise DataNotFoundError(f"{path}: no such file")
    lines = path.read_text(encoding="utf-8-sig").splitlines()
    header = [f.strip() for f in lines[0].split(",")] if lines else []
    missing = [c for cols in [(time_col,), *wanted.values()] for c in cols if c not in header]
    if missing:
        raise DataError(f"{path}: line 1: no column {', '.join(map(repr, missing))}; the header is {header}")
    rows, cells = readers.data_cells(lines, len(header), str(path), min_rows=2)

    def numbers(cols):
        idx = [header.index(c) for c in cols]
        return readers.finite_floats(cells[:, idx], rows, idx, header, str(path))

    t_col = cells[:, header.index(time_col)]
    if unit == "ns" and all(c.lstrip("-").isdigit() for c in t_col):
        ns = t_col.astype(np.int64)  # exact: float64 loses ~100 ns of a Unix time in ns
    else:
        ns = np.round(numbers((time_col,))[:, 0] * (spec_lib.TIME_UNITS[unit] * 1e9)).astype(np.int64)
    bad = np.diff(ns) <= 0
    if bad.any():
        r = int(np.argmax(bad)) + 1
        raise DataError(f"{path}: line {rows[r]}, column {time_col!r}: time {t_col[r]} does not increase (previous {t_col[r - 1]})")
    return ns, {role: numbers(cols) for role, cols in wanted.items()}, rows


def _read_csv_pair(spec: DatasetSpec, name: str, imu_path, gt_path, sync) -> Sequence:
    c = spec.csv
    imu_ns, imu, _ = _columns(imu_path, {"gyro": c.gyro, "acc": c.acc}, c.time, c.time_unit)
    pose = {"p": c.p, "q": c.q_wxyz} | ({"v": c.v} if c.v else {})
    gt_ns, gt, gt_rows = _columns(gt_path, pose, c.gt_time, c.gt_time_unit)
    q = readers.unit_quaternions(gt["q"], lambda r: f"{gt_path}: line {gt_rows[r]}, columns {list(c.q_wxyz)}")
    imu_Nx6 = np.concatenate([imu["gyro"], imu["acc"]], axis=1)
    return readers.synchronised(name, spec.name, (str(imu_path), str(gt_path)), imu_ns, imu_Nx6, gt_ns, gt["p"], q, gt.get("v"), **sync)


def _read_hdf5(spec: DatasetSpec, name: str, path: pathlib.Path, sync) -> Sequence:
    try:
        import h5py
    except ImportError:
        raise DataError(f"{path}: reading HDF5 needs the h5py package: pip install 'lgc_jax[hdf5]'") from None
    if not path.is_file():
        raise DataNotFoundError(f"{path}: no such file")
    h = spec.hdf5
    shapes = {"time": (), "gyro": (3,), "acc": (3,), "gt_time": (), "q_wxyz": (4,), "p": (3,)} | ({"v": (3,)} if h.v else {})
    arrays = {}
    try:
        with h5py.File(path, "r") as f:
            for field, tail in shapes.items():
                key = getattr(h, field)
                if key not in f:
                    raise DataError(f"{path}: no dataset {key!r} (hdf5.{field} in {spec_lib.FILENAME})")
                a = np.asarray(f[key])
                if a.ndim != 1 + len(tail) or a.shape[1:] != tail:
                    raise DataError(f"{path}: {key!r} has shape {a.shape}, expected (N, {', '.join(map(str, tail))})".replace(", )", ")"))
                if not np.isfinite(a).all():
                    raise DataError(f"{path}: {key!r} is not finite at row {int(np.argwhere(~np.isfinite(a))[0][0])}")
                arrays[field] = a
    except OSError as e:
        raise DataError(f"{path}: not a readable HDF5 file ({e})") from None

    def ns(field, unit):
        t = arrays[field]
        out = t.astype(np.int64) if unit == "ns" and np.issubdtype(t.dtype, np.integer) else np.round(t * (spec_lib.TIME_UNITS[unit] * 1e9)).astype(np.int64)
        bad = np.diff(out) <= 0
        if bad.any():
            raise DataError(f"{path}: {getattr(h, field)!r} does not increase at row {int(np.argmax(bad)) + 1}")
        return out

    q = readers.unit_quaternions(arrays["q_wxyz"].astype(np.float64), lambda r: f"{path}: {h.q_wxyz!r} row {r}")
    imu_Nx6 = np.concatenate([arrays["gyro"], arrays["acc"]], axis=1).astype(np.float64)
    v = arrays["v"].astype(np.float64) if h.v else None
    labels = (f"{path} {h.gyro}", f"{path} {h.q_wxyz}")
    return readers.synchronised(name, spec.name, labels, ns("time", h.time_unit), imu_Nx6, ns("gt_time", h.gt_time_unit),
                                arrays["p"].astype(np.float64), q, v, **sync)  # fmt: skip
