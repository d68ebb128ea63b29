"""Figures of one evaluated sequence (matplotlib, Agg backend: no display needed).

Every curve is thinned to at most ``MAX_POINTS`` points: a 30,000-sample sequence drawn in full only costs
rendering time, and the figure is about drift over minutes.
"""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

MAX_POINTS = 4000
LEGEND_COLUMNS = 4  # more methods wrap to further rows: one wide row squeezes the panels to nothing


def sequence_figure(
    path: str | Path,
    title: str,
    t_s_N,
    rpy_gt_deg_Nx3,
    rpy_deg: Mapping[str, np.ndarray],
    error_deg: Mapping[str, np.ndarray],
    correction: tuple[str, np.ndarray],
) -> None:
    """One PNG, five panels sharing the time axis: roll, pitch and yaw of every method against the ground truth,
    the orientation error of every method over time (log scale), and the gyro correction of one method.

    Args:
      t_s_N: ``[N]`` seconds from the start.
      rpy_gt_deg_Nx3, rpy_deg: ``[N, 3]`` (roll, pitch, yaw) in degrees, unwrapped (continuous) for plotting.
      error_deg: ``[N]`` orientation error per method (NaN where there is no ground truth).
      correction: ``(method, [N - 1, 3])``, that method's ``w_tilde - w_hat`` in deg/s.
    """
    t = np.asarray(t_s_N)
    step = max(1, -(-len(t) // MAX_POINTS))
    thin = slice(None, None, step)
    fig, axes = plt.subplots(5, 1, figsize=(10, 12), sharex=True, constrained_layout=True)
    for k, label in enumerate(("roll", "pitch", "yaw")):
        ax = axes[k]
        ax.plot(t[thin], rpy_gt_deg_Nx3[thin, k], "k", lw=2.0, label="ground truth")
        for name, rpy in rpy_deg.items():
            ax.plot(t[thin], rpy[thin, k], lw=1.0, label=name)
        ax.set_ylabel(f"{label} (deg)")
    axes[0].legend(loc="best", fontsize="small", ncol=min(len(rpy_deg) + 1, LEGEND_COLUMNS))
    ax = axes[3]
    for name, err in error_deg.items():
        ax.plot(t[thin], err[thin], lw=1.0, label=name)
    ax.set_yscale("log", nonpositive="mask")  # errors start at exactly 0
    ax.set_ylim(bottom=1e-2)  # not the round-off of the first samples
    ax.set_ylabel("orientation error (deg)")
    ax.legend(loc="best", fontsize="small", ncol=min(len(error_deg), LEGEND_COLUMNS))
    name, corr = correction
    ax = axes[4]
    for k, axis in enumerate("xyz"):
        ax.plot(t[:-1][thin], corr[thin, k], lw=1.0, label=axis)
    ax.set_ylabel("correction (deg/s)")
    ax.set_title(f"{name}: gyro correction w_tilde - w_hat", fontsize="small")
    ax.legend(loc="best", fontsize="small", ncol=3)
    axes[-1].set_xlabel("time (s)")
    fig.suptitle(title)
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
