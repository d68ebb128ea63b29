"""`lgc-jax correct` as a user runs it: a fresh process on a 3-minute 300 Hz log, the generic estimator (online
attitude form and offline fit) with the attitude integrated, first run (empty compilation cache) and then
warm; beside it VQF (online and offline) on the same log, also a fresh process; and a refused flag.

    python -m benchmarks.bench_cli [--repeats 3] [--json out.json]

The log is EuRoC's V1_01_easy resampled to 300 Hz and cut to 180 s (the data must be found: README "Data").
"""

from __future__ import annotations

import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from benchmarks import common
from lgc_jax import data

VQF = """
import sys, numpy as np, vqf
d = np.loadtxt(sys.argv[1], delimiter=",", skiprows=1)
t, gyr, acc = d[:, 0], np.ascontiguousarray(d[:, 1:4]), np.ascontiguousarray(d[:, 4:7])
out = vqf.offlineVQF(gyr, acc, None, float(np.median(np.diff(t)))) if sys.argv[2] == "offline" else vqf.VQF(float(np.median(np.diff(t)))).updateBatch(gyr, acc)
np.savetxt(sys.argv[3], out["quat6D"], delimiter=",")
"""


def write_log(path: Path, seconds: float = 180.0, rate_hz: float = 300.0) -> int:
    seq = data.load_sequences("euroc", ["V1_01_easy"])[0]
    t = np.arange(0.0, seconds, 1.0 / rate_hz)
    src = seq.t - seq.t[0]
    cols = [np.interp(t, src, x[:, i]) for x in (seq.gyro, seq.acc) for i in range(3)]
    np.savetxt(path, np.column_stack([t, *cols]), delimiter=",", fmt="%.9g", header="time [s],gx,gy,gz,ax,ay,az", comments="")
    return len(t)


def wall(cmd: list[str], env: dict, ok: int = 0) -> float:
    start = time.perf_counter()
    proc = subprocess.run(cmd, env=env, capture_output=True, text=True)
    seconds = time.perf_counter() - start
    if proc.returncode != ok:
        raise RuntimeError(f"{cmd}: exit {proc.returncode}: {proc.stderr}")
    return seconds


def main() -> None:
    p = common.parser(__doc__.splitlines()[0])
    args = common.parse(p)
    repeats = min(args.repeats, 3)
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        log = tmp / "log.csv"
        figures = {"samples": write_log(log)}
        env = dict(os.environ, LGC_JAX_COMPILATION_CACHE=str(tmp / "xla"))
        correct = [sys.executable, "-m", "lgc_jax.cli", "correct", str(log), "--out", str(tmp / "c.csv"), "--integrate", str(tmp / "q.txt")]
        for form in ("attitude", "offline"):
            figures[f"generic_{form}_first_s"] = wall([*correct, "--bias", form], env)
            figures[f"generic_{form}_warm_s"] = statistics.median(wall([*correct, "--bias", form], env) for _ in range(repeats))
        for form in ("online", "offline"):
            figures[f"vqf_{form}_s"] = statistics.median(
                wall([sys.executable, "-c", VQF, str(log), form, str(tmp / "v.csv")], env) for _ in range(repeats))
        figures["refused_flag_s"] = wall([*correct, "--weights", "generic", "--bias", "none"], env, ok=2)
        figures["python_import_jax_s"] = wall([sys.executable, "-c", "import jax, jax.numpy as jnp; jnp.zeros(1).block_until_ready()"], env)
    figures["ratio_warm_attitude_to_vqf"] = figures["generic_attitude_warm_s"] / figures["vqf_online_s"]
    common.report(figures, args.json)


if __name__ == "__main__":
    main()
