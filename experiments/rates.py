"""What other sample rates cost the shipped EuRoC weights (lgc_jax/rate_study.py): the test sequences at 100,
200 and 400 Hz, AOE with and without --resample, beside the raw gyro.

    python -m experiments.rates [--weights euroc] [--data-dir D] [--out reports/rates]

writes OUT/rates.json and OUT/rates.md.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.rates", description=__doc__.splitlines()[0])
    p.add_argument("--weights", default="euroc", choices=("euroc",), help="shipped weights (EuRoC: 200 Hz data)")
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding euroc/<sequence>.npz")
    p.add_argument("--out", type=Path, default=Path("reports/rates"), help="output folder")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.tune_malloc()
    runtime.configure(devices=1, x64=True)
    from lgc_jax import data, pretrained
    from lgc_jax.research import rate_study

    try:
        cfg, weights, _ = pretrained.load(args.weights)
        seqs = data.load_sequences(cfg.data.dataset, "test", args.data_dir)
    except (data.DataError, data.DataNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    trained_hz = float(data.registry()[cfg.data.dataset]["rate_hz"])
    table = rate_study.study(cfg.model, weights, trained_hz, seqs)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "rates.json").write_text(json.dumps(table, indent=1))
    (args.out / "rates.md").write_text(rate_study.markdown(table, args.weights))
    print((args.out / "rates.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
