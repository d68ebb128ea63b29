"""What other sample rates cost (lgc_jax/research/rate_study.py): the test sequences at 100, 200 and 400 Hz,
the EuRoC network's AOE with and without --resample beside the raw gyro; with --generic, the generic estimator
on the EuRoC and TUM-VI test sequences at 100, 120, 200, 300 and 400 Hz, beside the first-rest fix.

    python -m experiments.rates [--weights euroc-faithful] [--data-dir D] [--out reports/rates]
    python -m experiments.rates --generic [--data-dir D] [--out reports/rates]

writes OUT/rates.json and OUT/rates.md (--generic: OUT/generic.json, OUT/generic.md).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.rates", description=__doc__.splitlines()[0])
    p.add_argument("--weights", default="euroc-faithful", choices=("euroc-faithful",), help="shipped network (EuRoC: 200 Hz data)")
    p.add_argument("--generic", action="store_true", help="the generic estimator at five rates, no network")
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding euroc/ and tumvi/<sequence>.npz")
    p.add_argument("--out", type=Path, default=Path("reports/rates"), help="output folder")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.tune_malloc()
    runtime.configure(devices=1, x64=True)
    from lgc_jax import data, pretrained
    from lgc_jax.research import rate_study

    try:
        if args.generic:
            seqs = [s for ds in ("euroc", "tumvi") for s in data.load_sequences(ds, "test", args.data_dir)]
        else:
            cfg, weights, _ = pretrained.load(args.weights)
            seqs = data.load_sequences(cfg.data.dataset, "test", args.data_dir)
    except (data.DataError, data.DataNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if args.generic:
        table, name = rate_study.generic_study(seqs), "generic"
        text = rate_study.markdown(table, "the generic estimator (settings in seconds, noise measured per log)",
                                   rate_study.GENERIC_METHODS)
    else:
        trained_hz = float(data.registry()[cfg.data.dataset]["rate_hz"])
        table, name = rate_study.study(cfg.model, weights, trained_hz, seqs), "rates"
        text = rate_study.markdown(table, f"shipped weights {args.weights!r} (trained at {trained_hz:.0f} Hz)")
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / f"{name}.json").write_text(json.dumps(table, indent=1))
    (args.out / f"{name}.md").write_text(text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
