"""Choose what ships as `euroc` / `tumvi` on validation alone: the AOE of the raw gyro and of each candidate network,
alone and followed by the bias estimator in each form, on the validation tails of the training sequences (samples
from ``data.val_start`` on, which no training window reached); the lowest causal (online) pipeline wins.

    python -m experiments.select_shipped --dataset euroc [RUN_OR_NAME ...] [--held-out JSON ...] [--out reports/<dataset>-selection.md] [--ship]

``--held-out``: the rule on held-out training sequences, which chooses the recipe: each JSON a leave-one-training-
sequence-out report (``python -m experiments.end_to_end --protocol loso-train``: a recipe trained on all but one
training sequence in turn, against the raw gyro and the dataset's estimator, its prior refit the same way); the
lowest causal pipeline over them wins. The tails alone flatter a network: they are the later part of the sequences
it learned (on EuRoC a network they chose scored 4.00 on test against the filter's 1.99). When a network recipe
wins, the tails of its runs on the whole training split (the candidates) choose among its seeds.

``--ship``: when the raw gyro's estimator wins, it ships alone as ``lgc_jax/weights/<dataset>`` (no network, the
winning form by default, its test AOE per form in info.json). When a network wins, ship it with
``python -m experiments.evaluate --run RUN --bias --export <dataset> --default-bias FORM`` (FORM what won, ``none``
alone; its estimator refit on its output, or the filter it was trained through).
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.select_shipped", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", choices=("euroc", "tumvi"), required=True)
    p.add_argument("candidates", nargs="*", help="training run directories or shipped network names")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--held-out", nargs="+", type=Path, default=(), metavar="JSON",
                   help="leave-one-training-sequence-out reports (experiments.end_to_end --protocol loso-train): they choose the recipe")
    p.add_argument("--ship", action="store_true", help="ship the winner when it is the raw gyro's estimator alone")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax.research import loso, reproduce

    out = args.out or Path("reports") / f"{args.dataset}-selection.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    held_out = {str(path): json.loads(path.read_text()) for path in args.held_out}
    for path, result in held_out.items():  # a report that held out a test sequence would let the test split choose
        mismatch = loso.fold_mismatch(result, args.dataset, "train")
        if mismatch:
            p.error(f"--held-out {path}: {mismatch}")
    scores = reproduce.selection_scores(args.dataset, args.candidates, args.data_dir)
    out.write_text(reproduce.selection_markdown(args.dataset, scores) + (f"\n{loso.held_out_markdown(args.dataset, held_out)}" if held_out else ""))
    print(out.read_text())
    if not args.ship:
        return 0
    if held_out:  # the rule on held-out sequences chooses the recipe; a network recipe's seed, the tails among its runs
        report, row, aoe = loso.held_out_choice(held_out)
        if row.startswith("lgc_net"):
            print(f"error: the recipe of {report} wins ({row}): ship the seed that the tails choose among its runs", file=sys.stderr)
            return 2
        form = "none" if row == "raw" else row.removeprefix("tuned+")
        why = f"held-out training sequences, {out}: {aoe:.2f}"
    else:
        name, form = reproduce.online_choice(scores)
        if name != "raw":
            print(f"error: {name} ({form}) wins: ship it with python -m experiments.evaluate --run {name} --bias "
                  f"--export {args.dataset} --default-bias {form}", file=sys.stderr)
            return 2
        why = reproduce.tails_note(form, scores, out)
    if form == "none":
        print("error: the raw gyro alone wins: no estimator helps on validation, nothing to ship", file=sys.stderr)
        return 2
    print(f"shipped {reproduce.ship_estimator(args.dataset, form, why, args.data_dir)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
