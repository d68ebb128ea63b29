"""Score bias estimators on the raw gyro of a dataset's test split, beside the dataset's own estimator.

    python -m experiments.score_estimator --dataset euroc|tumvi --estimator NAME=YAML [--estimator ...]
        --out DIR [--data-dir D]

Rows ``NAME+online``, ``NAME+offline`` and ``NAME+smoother`` (the raw gyro followed by each form of the YAML's
estimator, e.g. one written by ``tune_bias --out``), and the rows of ``python -m experiments.evaluate`` that need no
network: the raw gyro, ``raw+<form>`` with ``lgc_jax/configs/bias_<dataset>.yaml``, and the ``oracle_bias`` bound.
Writes DIR/results.{json,md} (``evaluate.write_report``). Run it once per candidate that the training sequences
chose: the test chooses nothing.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.score_estimator", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--estimator", action="append", required=True, metavar="NAME=YAML",
                   help="a bias estimator to score on the raw gyro (repeatable)")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--data-dir", type=Path, default=None)
    args = p.parse_args(argv)
    specs = [spec.partition("=") for spec in args.estimator]
    bad = [f"{n}{sep}{path}" for n, sep, path in specs if not (n and sep and path)]
    if bad:
        p.error(f"--estimator wants NAME=YAML, got {', '.join(map(repr, bad))}")
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from experiments.evaluate import reported
    from lgc_jax import bias, evaluate

    def write() -> None:
        extra = {}
        for name, _, path in specs:
            estimator = bias.load_estimator(path)
            extra |= {f"{name}+{form}": (evaluate.with_bias(evaluate.raw_gyro, estimator, form),
                                         f"the raw gyro {evaluate.BIAS_SOURCES[form]} ({path})") for form in estimator.forms}
        evaluate.evaluate_to_dir(args.out, args.dataset, {}, {}, data_dir=args.data_dir, extra=extra)

    return reported(write, args.out)


if __name__ == "__main__":
    sys.exit(main())
