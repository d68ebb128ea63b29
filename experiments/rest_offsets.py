"""Print each training sequence's rest offset: the mean gyro over the blocks a form takes for rest, less the
sequence's best constant bias (``tuning.rest_offsets``), in mrad/s, and their mean (what ``--rest-offset`` applies).

    python -m experiments.rest_offsets --dataset euroc|tumvi [--form online|offline|smoother|attitude] [--data-dir D]
"""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.rest_offsets", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--form", choices=("online", "offline", "smoother", "attitude"), default="online",
                   help="whose rest detection (and blocks) to use, from lgc_jax/configs/bias_<dataset>.yaml")
    p.add_argument("--data-dir", type=Path, default=None)
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax import bias, data, evaluate
    from lgc_jax.research import tuning

    windows = [evaluate.evaluation_window(s) for s in data.load_sequences(args.dataset, "train", args.data_dir)]
    inputs = [evaluate.raw_gyro(w) for w in windows]
    fits = tuning.training_fits(evaluate.raw_gyro, windows)
    config = tuning.form_config(bias.load_estimator(args.dataset), args.form)
    offsets = tuning.rest_offsets(config, inputs, windows, fits)
    print("| sequence | x | y | z |  (mrad/s; empty: no rest)\n| --- | --- | --- | --- |")
    for w, row in zip(windows, offsets):
        print(f"| {w.name} | " + " | ".join("" if math.isnan(x) else f"{1e3 * x:+.2f}" for x in row) + " |")
    mean = tuning.with_rest_offset(config, offsets).rest.offset
    print("| mean | " + " | ".join(f"{1e3 * x:+.2f}" for x in mean) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
