"""Readers and writers: the npz schema of shared/data/README.md and the official ASL csv layout.

Both end in :func:`lgc_jax.data.sequence.make_sequence`, so a user's own download of EuRoC or
TUM-VI and the preprocessed files become the same :class:`Sequence`.
"""

from __future__ import annotations

import decimal
import os
import pathlib
import re
import tempfile

import numpy as np

from lgc_jax.data.sequence import (
    DataError,
    DataNotFoundError,
    Sequence,
    make_sequence,
    registry,
)

# Sequence attribute -> npz key (shared/data/README.md, "Schema").
NPZ_KEYS = {
    "t": "t",
    "gyro": "gyro",
    "acc": "acc",
    "q_gt_wxyz": "q_gt",
    "p_gt": "p_gt",
    "v_gt": "v_gt",
    "gt_valid": "gt_valid",
}

IMU_HEADER = (
    "#timestamp [ns]",
    "w_RS_S_x [rad s^-1]",
    "w_RS_S_y [rad s^-1]",
    "w_RS_S_z [rad s^-1]",
    "a_RS_S_x [m s^-2]",
    "a_RS_S_y [m s^-2]",
    "a_RS_S_z [m s^-2]",
)
_POSE_HEADER = (
    "#timestamp [ns]",
    "p_RS_R_x [m]",
    "p_RS_R_y [m]",
    "p_RS_R_z [m]",
    "q_RS_w []",
    "q_RS_x []",
    "q_RS_y []",
    "q_RS_z []",
)
GT_HEADER = {
    "euroc": _POSE_HEADER
    + (
        "v_RS_R_x [m s^-1]",
        "v_RS_R_y [m s^-1]",
        "v_RS_R_z [m s^-1]",
        "b_w_RS_S_x [rad s^-1]",
        "b_w_RS_S_y [rad s^-1]",
        "b_w_RS_S_z [rad s^-1]",
        "b_a_RS_S_x [m s^-2]",
        "b_a_RS_S_y [m s^-2]",
        "b_a_RS_S_z [m s^-2]",
    ),
    "tumvi": _POSE_HEADER,
}

# A ground-truth sample further than this from an IMU sample leaves it flagged invalid (README).
GT_GAP_NS = 10_000_000


# ----------------------------------------------------------------------------------------- npz


def load_npz(path, dataset: str | None = None, name: str | None = None, rate=None) -> Sequence:
    """Read one file of the npz schema. ``dataset`` defaults to the parent folder's name when
    that is "euroc" or "tumvi" (else "custom"); ``name`` to the file's stem; ``rate`` is the expected
    ``(rate_hz, tolerance)`` (default: the registered dataset's)."""
    path = pathlib.Path(path)
    if dataset is None:
        dataset = path.parent.name if path.parent.name in registry() else "custom"
    if not path.is_file():
        raise DataNotFoundError(f"{path}: no such file")
    try:
        with np.load(path, allow_pickle=False) as z:
            missing = [k for k in NPZ_KEYS.values() if k not in z.files]
            if missing:
                raise DataError(f"{path}: missing key(s) {missing}; the file has {sorted(z.files)}")
            arrays = {attr: z[key] for attr, key in NPZ_KEYS.items()}
    except DataError:
        raise
    except (OSError, ValueError) as e:  # not a zip, truncated, pickled objects...
        raise DataError(f"{path}: not a readable npz file ({e})") from e
    return make_sequence(name or path.stem, dataset, str(path), keys=NPZ_KEYS, rate=rate, **arrays)


def save_npz(seq: Sequence, path) -> None:
    """Write ``seq`` in the npz schema, atomically (a reader never sees half a file)."""
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {key: getattr(seq, attr) for attr, key in NPZ_KEYS.items()}
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            np.savez(f, **arrays)
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


# ----------------------------------------------------------------------------------------- csv


def _base(field: str) -> str:
    """Column name without unit, '#' or spaces: '#timestamp [ns]' -> 'timestamp'."""
    return field.split("[")[0].replace(" ", "").lstrip("#")


def is_number(s: str) -> bool:
    try:
        float(s)
        return True
    except ValueError:
        return False


def _bad_cell(cells: np.ndarray, rows: np.ndarray, label: str, header) -> DataError:
    """The error naming the first cell of ``cells`` [R, C] (csv columns 2..) that is not a
    finite number; only called once a vectorised parse has failed."""
    for r, row in enumerate(cells):
        for c, cell in enumerate(row):
            try:
                ok = np.isfinite(float(cell))
            except ValueError:
                ok = False
            if not ok:
                return DataError(
                    f"{label}: line {rows[r]}, column {c + 2} ({_base(header[c + 1])}): "
                    f"{cell.strip()!r} is not a finite number"
                )
    return DataError(f"{label}: unreadable numbers")


def _parse_timestamps(col: np.ndarray, rows: np.ndarray, label: str, header) -> np.ndarray:
    """[R] str -> [R] int64 ns. Integers are exact; spreadsheet floats such as
    '1.40363657975856E+018' are read exactly as written (the precision they still have)."""
    try:
        return col.astype(np.int64)
    except (ValueError, OverflowError):
        pass
    out = np.empty(col.shape, np.int64)
    for r, cell in enumerate(col):
        try:
            out[r] = int(decimal.Decimal(cell.strip()))
        except (decimal.InvalidOperation, ValueError, OverflowError):
            raise DataError(
                f"{label}: line {rows[r]}, column 1 ({_base(header[0])}): "
                f"{cell.strip()!r} is not a timestamp in ns"
            ) from None
    return out



def data_cells(lines: list[str], width: int, label: str, min_rows: int) -> tuple[np.ndarray, np.ndarray]:
    """The non-blank lines after the header as ``(line numbers [R], cells [R, width] str)``; an error names the
    first line whose number of fields is not ``width``."""
    numbered = [(i + 1, ln) for i, ln in enumerate(lines) if i and ln.strip()]
    if len(numbered) < min_rows:
        raise DataError(f"{label}: {len(numbered)} data rows after the header, need at least {min_rows}")
    rows = np.array([i for i, _ in numbered])
    fields = [ln.split(",") for _, ln in numbered]
    widths = np.fromiter(map(len, fields), int, len(fields))
    if (widths != width).any():
        r = int(np.argmax(widths != width))
        raise DataError(f"{label}: line {rows[r]}: {widths[r]} fields, the header has {width}")
    return rows, np.char.strip(np.array(fields))


def finite_floats(cells: np.ndarray, rows: np.ndarray, cols: list[int], header: list[str], label: str) -> np.ndarray:
    """[R, K] str -> float64, or the error naming the first cell that is not a finite number."""
    try:
        values = cells.astype(np.float64)
        if np.isfinite(values).all():
            return values
    except ValueError:
        pass
    for (r, k), cell in np.ndenumerate(cells):
        try:
            ok = np.isfinite(float(cell))
        except ValueError:
            ok = False
        if not ok:
            where = f"line {rows[r]}, column {cols[k] + 1} ({header[cols[k]]})"
            raise DataError(f"{label}: {where}: {cell.strip()!r} is not a finite number")
    raise AssertionError("unreachable: some cell failed to parse")


def read_csv(path: pathlib.Path, header: tuple[str, ...], label: str | None = None):
    """Parse an ASL csv with the columns ``header``.

    Returns (ns [R] int64, values [R, C-1] float64, lines [R] int: 1-based line numbers, for
    messages). ``label`` names the file in errors (defaults to the path).
    """
    label = label or str(path)
    if not path.is_file():
        raise DataNotFoundError(f"{label}: no such file")
    lines = path.read_text(encoding="utf-8-sig").splitlines()  # -sig: spreadsheets add a BOM
    expected = ",".join(header)
    if not lines:
        raise DataError(f"{label}: empty file, expected the header {expected!r}")
    found = [f.strip() for f in lines[0].split(",")]
    if is_number(found[0]):
        raise DataError(f"{label}: line 1: missing header, expected {expected!r}")
    for c, want in enumerate(header):
        got = found[c] if c < len(found) else "<nothing>"
        if c >= len(found) or _base(got) != _base(want):
            raise DataError(f"{label}: line 1, column {c + 1}: header {got!r}, expected {want!r}")
    if len(found) != len(header):
        raise DataError(f"{label}: line 1: {len(found)} columns in the header, expected {len(header)}")

    rows, cells = data_cells(lines, len(header), label, min_rows=1)
    ns = _parse_timestamps(cells[:, 0], rows, label, header)
    try:
        values = cells[:, 1:].astype(np.float64)
    except ValueError:
        raise _bad_cell(cells[:, 1:], rows, label, header) from None
    if not np.isfinite(values).all():
        raise _bad_cell(cells[:, 1:], rows, label, header)
    steps = np.diff(ns)
    if (steps <= 0).any():
        r = int(np.argmax(steps <= 0)) + 1
        raise DataError(
            f"{label}: line {rows[r]}: timestamp {ns[r]} does not increase (previous line {ns[r - 1]})"
        )
    return ns, values, rows


# ----------------------------------------------------------------------------------------- ASL


def sequence_name(raw: str, dataset: str) -> str:
    """Registry name of a folder or archive name: 'dataset-room1_512_16' -> 'room1',
    'MH_01_easy.zip' -> 'MH_01_easy'; unknown names are kept (a user's own recording)."""
    stem = re.sub(r"\.(zip|tar|tar\.gz|tgz)$", "", pathlib.Path(raw).name)
    for known in registry().get(dataset, {}).get("samples", {}):
        if re.search(rf"(^|[^A-Za-z0-9]){re.escape(known)}($|[^A-Za-z0-9])", stem):
            return known
    return stem


def _sign_continuous(q: np.ndarray) -> np.ndarray:
    """[M, 4] -> [M, 4] with q and -q chosen so consecutive samples have a positive dot."""
    flips = np.sum(q[1:] * q[:-1], axis=1) < 0
    signs = np.concatenate([[1.0], np.cumprod(np.where(flips, -1.0, 1.0))])
    return q * signs[:, None]


def slerp(q0: np.ndarray, q1: np.ndarray, s: np.ndarray) -> np.ndarray:
    """Row-wise slerp of [K, 4] unit quaternions at fractions s [K] (shortest arc)."""
    d = np.sum(q0 * q1, axis=1)
    q1 = np.where(d[:, None] < 0, -q1, q1)
    theta = np.arccos(np.clip(np.abs(d), 0.0, 1.0))
    sin_t = np.sin(theta)
    small = sin_t < 1e-9  # (nearly) equal rotations: the linear weights are exact enough
    safe = np.where(small, 1.0, sin_t)
    w0 = np.where(small, 1.0 - s, np.sin((1.0 - s) * theta) / safe)
    w1 = np.where(small, s, np.sin(s * theta) / safe)
    q = w0[:, None] * q0 + w1[:, None] * q1
    return q / np.linalg.norm(q, axis=1, keepdims=True)


def gt_layout(gt_csv, label: str | None = None) -> str:
    """"euroc" (17 columns: pose, velocity, biases) or "tumvi" (8: pose): the layout of an ASL ground-truth csv."""
    label = label or str(gt_csv)
    path = pathlib.Path(gt_csv)
    if not path.is_file():
        raise DataNotFoundError(f"{label}: no such file")
    with path.open(encoding="utf-8-sig") as f:
        width = len(f.readline().split(","))
    for layout, header in GT_HEADER.items():
        if width == len(header):
            return layout
    raise DataError(f"{label}: line 1: {width} columns; an ASL ground truth has 17 (EuRoC's) or 8 (TUM-VI's)")


def asl_to_sequence(
    imu_csv, gt_csv, dataset: str, name: str, labels=(None, None), layout: str | None = None, rate=None,
    max_gap_ns: int = GT_GAP_NS,
) -> Sequence:  # fmt: skip
    """Read an ASL IMU csv and ground-truth csv into a :class:`Sequence` of ``dataset``.

    IMU samples outside the ground truth's time span are dropped; ground truth is interpolated at
    every IMU timestamp (linear for position/velocity, slerp for attitude); ``gt_valid`` is False
    where no ground-truth sample lies within ``max_gap_ns`` (10 ms); without a velocity (TUM-VI's layout)
    it is the finite-difference derivative of the position; positions are relative to the first sample
    (data README). ``layout`` is the ground truth's columns, "euroc" or "tumvi" (default: ``dataset``);
    ``rate`` the expected ``(rate_hz, tolerance)`` (default: the registered dataset's).
    ``labels`` name the two files in errors (e.g. a path inside an archive).
    """
    layout = layout or dataset
    if layout not in GT_HEADER:
        raise ValueError(f"layout must be one of {sorted(GT_HEADER)}, got {layout!r}")
    imu_label = labels[0] or str(imu_csv)
    gt_label = labels[1] or str(gt_csv)
    imu_ns, imu, _ = read_csv(pathlib.Path(imu_csv), IMU_HEADER, imu_label)
    gt_ns, gt, gt_rows = read_csv(pathlib.Path(gt_csv), GT_HEADER[layout], gt_label)
    q = unit_quaternions(gt[:, 3:7], lambda r: f"{gt_label}: line {gt_rows[r]}, columns 5-8 (q_RS_w..q_RS_z)")
    v = gt[:, 7:10] if layout == "euroc" else None
    return synchronised(
        name, dataset, (imu_label, gt_label), imu_ns, imu, gt_ns, gt[:, 0:3], q, v, rate=rate, max_gap_ns=max_gap_ns
    )


def unit_quaternions(q_Mx4: np.ndarray, where) -> np.ndarray:
    """``q_Mx4`` normalised; a DataError naming ``where(row)`` for the first zero-norm one."""
    norms = np.linalg.norm(q_Mx4, axis=1)
    if (norms < 1e-6).any():
        raise DataError(f"{where(int(np.argmax(norms < 1e-6)))}: zero-norm quaternion")
    return q_Mx4 / norms[:, None]


def synchronised(
    name: str, dataset: str, labels, imu_ns, imu_Nx6, gt_ns, p_Mx3, q_Mx4, v_Mx3=None, rate=None, max_gap_ns: int = GT_GAP_NS
) -> Sequence:  # fmt: skip
    """The :class:`Sequence` of IMU samples at ``imu_ns`` with the ground truth (``gt_ns``, positions, unit
    quaternions (w, x, y, z), velocities or None: the derivative of the position) interpolated at them, as
    ``asl_to_sequence`` describes; ``labels`` name the IMU and ground-truth sources in errors."""
    imu_label, gt_label = labels
    q = _sign_continuous(q_Mx4)
    keep = (imu_ns >= gt_ns[0]) & (imu_ns <= gt_ns[-1])
    if keep.sum() < 2:
        raise DataError(
            f"{imu_label} ({imu_ns[0]}..{imu_ns[-1]} ns) and {gt_label} ({gt_ns[0]}..{gt_ns[-1]} ns) "
            "do not overlap in time"
        )
    imu_ns, imu = imu_ns[keep], imu_Nx6[keep]

    # Interpolate in float64 seconds from the first IMU sample: int64 differences are exact.
    t0 = imu_ns[0]
    ti = (imu_ns - t0) * 1e-9
    tg = (gt_ns - t0) * 1e-9
    k = np.clip(np.searchsorted(gt_ns, imu_ns, side="right") - 1, 0, len(gt_ns) - 2)
    s = (ti - tg[k]) / (tg[k + 1] - tg[k])
    lerp = lambda a: a[k] + s[:, None] * (a[k + 1] - a[k])
    p = lerp(p_Mx3)
    att = slerp(q[k], q[k + 1], s)
    v = lerp(v_Mx3) if v_Mx3 is not None else np.gradient(p, ti, axis=0)
    nearest = np.minimum(np.abs(imu_ns - gt_ns[k]), np.abs(gt_ns[k + 1] - imu_ns))

    return make_sequence(
        name,
        dataset,
        imu_label,
        t=imu_ns / 1e9,
        gyro=imu[:, 0:3],
        acc=imu[:, 3:6],
        q_gt_wxyz=att,
        p_gt=p - p[0],
        v_gt=v,
        gt_valid=nearest <= max_gap_ns,
        rate=rate,
    )


def asl_root(folder: pathlib.Path) -> pathlib.Path:
    """The folder holding mav0/ (``folder`` itself, or its parent when given mav0/)."""
    folder = pathlib.Path(folder)
    if not folder.is_dir():
        raise DataNotFoundError(f"{folder}: no such folder")
    if folder.name == "mav0":
        return folder.parent
    if not (folder / "mav0").is_dir():
        raise DataNotFoundError(f"{folder}: no mav0/ folder in it (ASL layout expected)")
    return folder


def read_asl(folder, dataset: str, name: str | None = None) -> Sequence:
    """Read an official EuRoC / TUM-VI folder (holding ``mav0/``, or ``mav0`` itself).

    ``name`` defaults to the registry name found in the folder's name (see :func:`sequence_name`).
    """
    if dataset not in GT_HEADER:
        raise ValueError(f"dataset must be one of {sorted(GT_HEADER)}, got {dataset!r}")
    root = asl_root(folder)
    reg = registry()[dataset]
    return asl_to_sequence(
        root / reg["imu_csv"], root / reg["gt_csv"], dataset, name or sequence_name(root.name, dataset)
    )


def _write_text(path: pathlib.Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        pathlib.Path(tmp).unlink(missing_ok=True)
        raise


def _csv_text(header: tuple[str, ...], ns: np.ndarray, values: np.ndarray) -> str:
    # %.9g round-trips float32 exactly; ns stays a Python int (float64 would lose ~100 ns).
    fmt = "%d" + ",%.9g" * values.shape[1]
    body = "\n".join(fmt % (n, *row) for n, row in zip(ns.tolist(), values.tolist()))
    return ",".join(header) + "\n" + body + "\n"


def write_asl(seq: Sequence, folder, dataset: str) -> None:
    """Write ``seq`` as an ASL folder ``folder/mav0/...`` of ``dataset`` (inverse of read_asl).

    Ground-truth rows are written at the IMU timestamps where ``gt_valid`` holds (so TUM-VI
    gaps stay gaps); EuRoC biases are written as zeros.
    """
    if dataset not in GT_HEADER:
        raise ValueError(f"dataset must be one of {sorted(GT_HEADER)}, got {dataset!r}")
    root = pathlib.Path(folder)
    reg = registry()[dataset]
    ns = np.round(seq.t * 1e9).astype(np.int64)
    _write_text(root / reg["imu_csv"], _csv_text(IMU_HEADER, ns, np.concatenate([seq.gyro, seq.acc], 1)))
    m = seq.gt_valid
    pose = [seq.p_gt[m], seq.q_gt_wxyz[m]]
    if dataset == "euroc":
        pose += [seq.v_gt[m], np.zeros((int(m.sum()), 6), np.float32)]
    _write_text(root / reg["gt_csv"], _csv_text(GT_HEADER[dataset], ns[m], np.concatenate(pose, 1)))
