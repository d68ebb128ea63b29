"""Measure the identity of a dataset's IMU on its training sequences (``lgc_jax.identity``).

    python -m experiments.imu_identity --dataset euroc|tumvi [--data-dir D] [--out YAML]

Writes ``lgc_jax/configs/imu_<dataset>.yaml`` (default): the median rate and noise densities at rest, the mean and
spread of the gyro's bias at rest over the sequences that rest (for a dataset of fewer, the prior of its
estimator, ``lgc_jax/configs/bias_<dataset>.yaml``: the best constant bias of its training sequences and their
spread). Prints what each sequence showed.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.imu_identity", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    import numpy as np

    from lgc_jax import bias, config, data, identity

    seqs = data.load_sequences(args.dataset, "train", args.data_dir)
    measured = [identity.measure(s.t, s.gyro, s.acc) for s in seqs]
    for s, m in zip(seqs, measured):
        print(f"{s.name}: {m.rate_hz:.2f} Hz, rest {m.rest_s:.1f} s, gyro noise {m.gyro_noise}, bias at rest {m.bias_at_rest}")
    estimator = bias.load_estimator(args.dataset)
    cov = np.asarray(estimator.prior_cov) if estimator.prior_cov else np.zeros((3, 3))
    names = ", ".join(s.name for s in seqs)
    ident = identity.of_logs(args.dataset, measured, estimator.prior, np.sqrt(np.diag(cov)),
                             how=f"the {args.dataset} training sequences ({names})")
    out = args.out or identity.path(args.dataset)
    config.dump(ident, out, f"IMU identity of {args.dataset}: `python -m experiments.imu_identity --dataset {args.dataset}`")
    print(f"wrote {out}: {ident}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
