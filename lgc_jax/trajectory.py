"""TUM-format trajectory files: one pose a line, ``timestamp tx ty tz qx qy qz qw`` (what evo's ``tum`` mode reads).

Timestamps are seconds, written with 9 decimals (Unix times in float64 resolve ~0.2 us); the quaternion is
written scalar-last as the format wants, although this project uses ``(w, x, y, z)`` everywhere else.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

HEADER = "timestamp tx ty tz qx qy qz qw"


def write_tum(path: str | Path, t_N, q_wxyz_Nx4, p_Nx3=None) -> None:
    """Writes ``N`` poses; positions default to zero (attitude-only estimates). Creates the parent folder."""
    t_N = np.asarray(t_N, np.float64)
    q = np.asarray(q_wxyz_Nx4, np.float64)
    p = np.zeros((len(t_N), 3)) if p_Nx3 is None else np.asarray(p_Nx3, np.float64)
    if q.shape != (len(t_N), 4) or p.shape != (len(t_N), 3):
        raise ValueError(f"want [N] times, [N, 4] quaternions, [N, 3] positions; got {t_N.shape}, {q.shape}, {p.shape}")
    table = np.column_stack([t_N, p, q[:, 1:], q[:, :1]])
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    # one %-format of the whole table: what np.savetxt writes, in half its time (it formats row by row)
    path.write_text(f"# {HEADER}\n" + ((" ".join(["%.9f"] * table.shape[1]) + "\n") * len(table)) % tuple(table.ravel().tolist()))


def read_tum(path: str | Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """``(t_N, p_Nx3, q_wxyz_Nx4)`` from a TUM file (``#`` lines are comments)."""
    table = np.loadtxt(path, ndmin=2, comments="#")
    if table.shape[1] != 8:
        raise ValueError(f"{path}: {table.shape[1]} columns, a TUM trajectory has 8 ({HEADER})")
    return table[:, 0], table[:, 1:4], np.column_stack([table[:, 7], table[:, 4:7]])
