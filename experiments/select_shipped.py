"""Choose what ships as `euroc` / `tumvi` on validation alone: the AOE of the raw gyro and of each candidate network,
alone and followed by the bias estimator in each form, on the validation tails of the training sequences (samples
from ``data.val_start`` on, which no training window reached); the lowest causal (online) pipeline wins.

    python -m experiments.select_shipped --dataset euroc [RUN_OR_NAME ...] [--out reports/<dataset>-selection.md] [--ship]

``--ship``: when the raw gyro's estimator wins, it ships alone as ``lgc_jax/weights/<dataset>`` (no network, the
winning form by default, its test AOE per form in info.json). When a network wins, ship it with
``python -m experiments.evaluate --run RUN --bias --export <dataset> --default-bias FORM`` (FORM what won, ``none``
alone; its estimator refit on its output, or the filter it was trained through).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.select_shipped", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("candidates", nargs="*", help="training run directories or shipped network names")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--ship", action="store_true", help="ship the winner when it is the raw gyro's estimator alone")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax.research import reproduce

    out = args.out or Path("reports") / f"{args.dataset}-selection.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    scores = reproduce.selection_scores(args.dataset, args.candidates, args.data_dir)
    out.write_text(reproduce.selection_markdown(args.dataset, scores))
    print(out.read_text())
    if args.ship:
        name, form = reproduce.online_choice(scores)
        if name != "raw":
            print(f"error: {name} ({form}) wins: ship it with python -m experiments.evaluate --run {name} --bias "
                  f"--export {args.dataset} --default-bias {form}", file=sys.stderr)
            return 2
        if form == "none":
            print("error: the raw gyro alone wins: no estimator helps on validation, nothing to ship", file=sys.stderr)
            return 2
        print(f"shipped {reproduce.ship_estimator(args.dataset, form, scores, out, args.data_dir)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
