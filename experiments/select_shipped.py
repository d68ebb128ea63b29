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
winning form by default, its test AOE per form in info.json). When a network recipe wins on held-out sequences, the
candidate run of that recipe (the same configuration but for the sequences, the starting prior and the seed) that
the tails choose ships, with ``experiments.evaluate --export`` (the winning form by default; its estimator refit on
its output, or the filter it was trained through). Without ``--held-out`` a winning network is named, not shipped.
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
    p.add_argument("--ship", action="store_true", help="ship the winner: the raw gyro's estimator alone, or (with --held-out) the network run the tails choose")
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
        why = f"held-out training sequences, {out}: {aoe:.2f}"
        if row.startswith("lgc_net"):
            return _ship_network(args, scores, report, row, f"{why} ({row} of {report})", out)
        form = "none" if row == "raw" else row.removeprefix("tuned+")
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


def _ship_network(args, scores, report: str, row: str, why: str, out: Path) -> int:
    """A network recipe won on held-out training sequences: its run on the whole training split (a candidate) that
    the validation tails choose, exported with ``experiments.evaluate`` (its test AOE measured there)."""
    from lgc_jax import runs
    from lgc_jax.research import loso

    form = row.partition("+")[2] or "none"
    configs = {spec: runs.read_config(spec) for spec in args.candidates if Path(spec).is_dir()}
    run = loso.seed_choice(loso.recipe_of(Path(report)), configs, {spec: scores[spec][form] for spec in configs})
    if run is None:
        print(f"error: the recipe of {report} wins ({row}), but no candidate run directory is one of its runs: train it on "
              f"the whole training split (seeds 0-2) and pass those runs", file=sys.stderr)
        return 2
    from experiments import evaluate

    why += f"; of its runs, the validation tails chose {run} ({scores[run][form]:.2f})"
    return evaluate.main(["--run", run, "--bias", "--export", args.dataset, "--default-bias", form, "--selection", why,
                          "--recipe", row, "--out", str(out.parent / f"{args.dataset}-shipped")]
                         + (["--data-dir", str(args.data_dir)] if args.data_dir else []))


if __name__ == "__main__":
    sys.exit(main())
