"""What a gravity trust per block could give at most: the shipped filters with a perfect gravity (issue #29;
``lgc_jax.research.end_to_end.gravity_headroom``).

    python -m experiments.gravity_headroom [--datasets euroc tumvi] [--data-dir D] [--out reports/end_to_end/gravity-headroom.md]

Scores the training sequences (what decides) and the test split of each dataset.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.gravity_headroom", description=__doc__.splitlines()[0])
    p.add_argument("--datasets", nargs="+", default=["euroc", "tumvi"])
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=Path("reports/end_to_end/gravity-headroom.md"))
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True, compilation_cache=True)
    from lgc_jax.research import end_to_end

    results = [end_to_end.gravity_headroom(ds, split, args.data_dir) for ds in args.datasets for split in ("train", "test")]
    args.out.parent.mkdir(parents=True, exist_ok=True)
    how = "python -m experiments.gravity_headroom " + " ".join(argv if argv is not None else sys.argv[1:])
    args.out.write_text(end_to_end.headroom_markdown(results, how))
    print(args.out.read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
