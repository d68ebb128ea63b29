"""Train and tune on a synthetic dataset folder with a known gyro calibration, and report what was recovered.

    python -m experiments.synthetic_calibration [--out runs/synthetic] [--report reports/synthetic/calibration.md]
        [--epochs 400] [--sequences 4] [--seconds 120]

Writes the folder (lgc_jax.research.synthetic: scale and misalignment M, bias b, white noise; 120 Hz mocap
with a 1.5 s gap), trains the ``calibration`` variant (w = A gyro + c) on its training sequences with the
dataset-folder recipe, and measures the raw gyro's best constant bias on each training sequence (what the
estimator's prior is made of).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.synthetic_calibration", description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, default=Path("runs/synthetic"))
    p.add_argument("--report", type=Path, default=Path("reports/synthetic/calibration.md"))
    p.add_argument("--epochs", type=int, default=400)
    p.add_argument("--sequences", type=int, default=4)
    p.add_argument("--seconds", type=float, default=120.0)
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax.research import synthetic

    truth = synthetic.Calibration.example()
    result = synthetic.recover(truth, args.out, args.epochs, args.sequences, args.seconds)
    args.report.parent.mkdir(parents=True, exist_ok=True)
    how = "python -m experiments.synthetic_calibration " + " ".join(argv if argv is not None else sys.argv[1:])
    args.report.write_text(synthetic.markdown(truth, result, how))
    print(args.report.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
