"""A user's IMU log: a plain CSV with a header, EuRoC's ASL ``imu0/data.csv`` (or its folder), or an npz.

A plain CSV names its columns in its first line; their order is free and other columns are ignored::

    time [s],gx,gy,gz,ax,ay,az

* time: ``t``, ``time``, ``timestamp`` or ``stamp``; its unit is the one the header gives (``time [ns]``,
  ``t_ns``, ``timestamp (s)``; s, ms, us or ns), else it is read from the median step: >= 1000 means ns,
  <= 10 means s.
* gyro, rad/s: ``gx``, ``wx``, ``gyro_x``, ``omega_x``, ``w_RS_S_x``, ``angular_velocity_x`` (and y, z).
* accelerometer, m/s^2: ``ax``, ``acc_x``, ``accel_x``, ``a_RS_S_x``, ``linear_acceleration_x``.

The ASL layout (``#timestamp [ns],w_RS_S_x [rad s^-1],...``) is read by ``lgc_jax.data.readers.read_csv``
and an npz by ``load_npz`` (the data schema), so they fail with the same messages as the datasets do.
"""

from __future__ import annotations

import pathlib
import re
import typing

import numpy as np

from lgc_jax.data.readers import IMU_HEADER, data_cells, finite_floats, is_number, load_npz, read_csv
from lgc_jax.data.sequence import DataError, DataNotFoundError, registry

TIME_NAMES = ("t", "time", "timestamp", "stamp")
GYRO_NAMES = ("g", "gyr", "gyro", "gyroscope", "w", "omega", "wrss", "angularvelocity")
ACC_NAMES = ("a", "acc", "accel", "acceleration", "accelerometer", "arss", "linearacceleration")
CHANNELS = tuple(f"gyro {a}" for a in "xyz") + tuple(f"acc {a}" for a in "xyz")  # the model's input order
TIME_UNITS = {"s": 1.0, "ms": 1e3, "us": 1e6, "ns": 1e9}  # per second
NS_STEP, S_STEP = 1000.0, 10.0  # median time steps that an unnamed unit is read from (see the docstring)
RATE_FACTOR = 2.0  # beyond this factor from the weights' rate, the log is refused rather than warned about
RESAMPLE_FACTOR = 8.0  # the same, for a log that is resampled (25-1600 Hz for 200 Hz weights)
RATE_HEADER = ("w_RS_S_x [rad s^-1]", "w_RS_S_y [rad s^-1]", "w_RS_S_z [rad s^-1]")


class ImuLog(typing.NamedTuple):
    """N samples of one log.

    t_s: [N] float64 seconds, strictly increasing; imu_Nx6: float32 raw ``[gyro, acc]`` (rad/s, m/s^2);
    time_text: [N] str, the time column as written (copied to the output unchanged); time_header: its name;
    how: one line saying how the file was read, the time unit included.
    """

    source: str
    t_s: np.ndarray
    imu_Nx6: np.ndarray
    time_text: np.ndarray
    time_header: str
    how: str

    @property
    def rate_hz(self) -> float:
        return 1.0 / float(np.median(np.diff(self.t_s)))


def read(path) -> ImuLog:
    """Reads a log (see the module docstring); a folder is an ASL folder holding ``mav0/`` (or ``mav0`` itself)."""
    path = pathlib.Path(path)
    if path.is_dir():
        root = path.parent if path.name == "mav0" else path
        path = root / registry()["euroc"]["imu_csv"]
        if not path.is_file():
            raise DataNotFoundError(f"{root}: no {registry()['euroc']['imu_csv']} in it (ASL layout expected)")
    if not path.is_file():
        raise DataNotFoundError(f"{path}: no such file")
    if path.suffix == ".npz":
        seq = load_npz(path)
        text = np.array([f"{t:.9f}" for t in seq.t])
        return ImuLog(str(path), seq.t, seq.imu, text, "time [s]", "npz of the data schema: 't' in s")
    try:
        lines = path.read_text(encoding="utf-8-sig").splitlines()  # -sig: spreadsheets add a BOM
    except UnicodeDecodeError as e:
        raise DataError(f"{path}: not a text file ({e.reason} at byte {e.start})") from None
    header = [f.strip() for f in lines[0].split(",")] if lines else []
    if [_split(f)[0] for f in header] == [_split(f)[0] for f in IMU_HEADER]:
        ns, values, _ = read_csv(path, IMU_HEADER)
        imu = values.astype(np.float32)
        return ImuLog(str(path), ns / 1e9, imu, ns.astype(str), IMU_HEADER[0], "ASL layout: time in ns")
    return _read_plain(path, lines)


def _split(field: str) -> tuple[str, str | None]:
    """'#Time [ns]' -> ('time', 'ns'), 'gyro_x' -> ('gyrox', None): the name's letters and digits, lower case."""
    m = re.fullmatch(r"(.*?)\s*[\[(]\s*(.*?)\s*[\])]\s*", field)
    name, unit = (m.group(1), m.group(2)) if m else (field, None)
    return re.sub(r"[^a-z0-9]", "", name.lower()), unit


def _role(field: str) -> tuple[str, str | None] | None:
    """(role, unit) of a header field: role "time" or one of CHANNELS; None for a column not used."""
    name, unit = _split(field)
    if name in TIME_NAMES:
        return "time", unit
    for suffix in TIME_UNITS:  # 't_ns', 'time_s': the unit written into the name
        if unit is None and name.endswith(suffix) and name[: -len(suffix)] in TIME_NAMES:
            return "time", suffix
    if name[-1:] in ("x", "y", "z"):
        if name[:-1] in GYRO_NAMES:
            return f"gyro {name[-1]}", unit
        if name[:-1] in ACC_NAMES:
            return f"acc {name[-1]}", unit
    return None


def _columns(header: list[str], label: str) -> tuple[dict[str, int], str | None]:
    """Role -> column index, and the time unit the header gives (None: not given)."""
    found: dict[str, int] = {}
    units: dict[str, str | None] = {}
    for c, field in enumerate(header):
        role = _role(field)
        if role is None:
            continue
        if role[0] in found:
            raise DataError(f"{label}: line 1: columns {found[role[0]] + 1} and {c + 1} are both {role[0]}")
        found[role[0]], units[role[0]] = c, role[1]
    missing = [r for r in ("time",) + CHANNELS if r not in found]
    if missing:
        raise DataError(
            f"{label}: line 1: the header {','.join(header)!r} has no column for {', '.join(missing)}; "
            "expected e.g. 'time [s],gx,gy,gz,ax,ay,az' (see lgc_jax/imu_log.py for the names understood)"
        )
    for ch in CHANNELS[:3]:
        if units[ch] and "deg" in units[ch].lower():
            raise DataError(f"{label}: line 1, column {found[ch] + 1}: the gyro is in {units[ch]}; give rad/s")
    unit = units["time"] and units["time"].lower().replace("µ", "u")
    if unit is not None and unit not in TIME_UNITS:
        raise DataError(
            f"{label}: line 1, column {found['time'] + 1}: time unit {units['time']!r} is not one of {list(TIME_UNITS)}"
        )
    return found, unit


def _read_plain(path: pathlib.Path, lines: list[str]) -> ImuLog:
    label = str(path)
    if not lines:
        raise DataError(f"{label}: empty file, expected a header such as 'time [s],gx,gy,gz,ax,ay,az'")
    header = [f.strip() for f in lines[0].split(",")]
    if is_number(header[0]):
        raise DataError(f"{label}: line 1: missing header, expected one such as 'time [s],gx,gy,gz,ax,ay,az'")
    cols, unit = _columns(header, label)
    order = [cols[r] for r in ("time",) + CHANNELS]
    rows, time_text, values = _numbers(lines, len(header), order) or _numbers_checked(lines, header, order, label)
    t = values[:, 0]
    steps = np.diff(t)
    if (steps <= 0).any():
        r = int(np.argmax(steps <= 0)) + 1
        raise DataError(
            f"{label}: line {rows[r]}: time {time_text[r]} does not increase (previous line {time_text[r - 1]})"
        )
    step = float(np.median(steps))
    if unit is not None:
        how = "named in the header"
    elif step >= NS_STEP:
        unit, how = "ns", f"detected from the median step {step:g}"
    elif step <= S_STEP:
        unit, how = "s", f"detected from the median step {step:g}"
    else:
        raise DataError(
            f"{label}: cannot tell the time unit from the median step {step:g}; name it in the header, e.g. 'time [ns]'"
        )
    how = f"time: column {header[cols['time']]!r} in {unit} ({how}); channels from columns {[o + 1 for o in order[1:]]}"
    return ImuLog(label, t / TIME_UNITS[unit], values[:, 1:].astype(np.float32), time_text, header[cols["time"]], how)


def _numbers(lines: list[str], width: int, order: list[int]):
    """(line numbers [R], the time column as written [R], values [R, len(order)]) by numpy's C reader, 3-4 x
    faster than ``_numbers_checked`` on a long log; None unless every data line is ``width`` finite numbers
    (the checked reader then names the first cell that is not)."""
    rows = [i + 1 for i, ln in enumerate(lines) if i and ln.strip()]
    body = [lines[r - 1] for r in rows]
    try:
        values = np.loadtxt(body, delimiter=",", dtype=np.float64, ndmin=2, comments=None)
    except ValueError:
        return None
    if len(body) < 2 or values.shape[1] != width or not np.isfinite(values).all():
        return None
    return np.array(rows), np.array([ln.split(",")[order[0]].strip() for ln in body]), values[:, order]


def _numbers_checked(lines: list[str], header: list[str], order: list[int], label: str):
    """``_numbers``'s three arrays, cell by cell: a DataError names the line and column of a bad one."""
    rows, cells = data_cells(lines, len(header), label, min_rows=2)
    return rows, cells[:, order[0]], finite_floats(cells[:, order], rows, order, header, label)


def check_rate(log: ImuLog, spec, resample: bool | None = None) -> tuple[bool, str | None]:
    """(whether to resample, a warning or None) for a log meant for weights trained on the dataset ``spec``
    (a ``DatasetSpec``: its name, rate and tolerance).

    ``resample=None`` resamples when the log's rate is off the weights' by more than the dataset's tolerance
    (2 %); without resampling a rate that far off is warned about. A rate beyond ``RATE_FACTOR`` (without
    resampling) or ``RESAMPLE_FACTOR`` (with it) is a DataError: most likely a misread time unit.
    """
    rate, trained, dataset = log.rate_hz, float(spec.rate_hz), spec.name
    off = abs(rate / trained - 1.0) > spec.rate_tolerance
    resample = off if resample is None else resample
    factor = RESAMPLE_FACTOR if resample else RATE_FACTOR
    if not 1.0 / factor <= rate / trained <= factor:
        raise DataError(
            f"{log.source}: sample rate {rate:.2f} Hz is more than a factor {factor:g} from the {trained:g} Hz "
            f"the weights were trained at ({dataset}); "
            + ("is the time unit right? Name it in the header" if resample else "try --resample")
        )
    if off and not resample:
        return resample, (
            f"sample rate {rate:.2f} Hz differs by {rate / trained - 1.0:+.1%} from the {trained:g} Hz the weights "
            f"were trained at ({dataset}); the corrections may be off (--resample resamples it)"
        )
    return resample, None


def write_rates(path, log: ImuLog, rates_Nx3) -> None:
    """CSV of the log's time column (as written) and ``[N, 3]`` rates in rad/s, with a header."""
    rates_Nx3 = np.asarray(rates_Nx3, np.float64)
    if rates_Nx3.shape != (len(log.t_s), 3):
        raise ValueError(f"want [{len(log.t_s)}, 3] rates, got {rates_Nx3.shape}")
    path = pathlib.Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    cells = [cell for row in zip(log.time_text, *rates_Nx3.T.tolist()) for cell in row]
    body = ("%s,%.9g,%.9g,%.9g\n" * len(log.time_text)) % tuple(cells)  # one format call: twice a per-row join's speed
    path.write_text(",".join((log.time_header,) + RATE_HEADER) + "\n" + body)
