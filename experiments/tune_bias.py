"""Choose the bias estimator's prior and settings on the training sequences of a dataset, and write them.

    python -m experiments.tune_bias --dataset euroc|tumvi|DIR [--weights NAME | --run RUN] [--out YAML]
        [--report MD] [--data-dir D] [--sweeps 2] [--no-prior-cov] [--start YAML] [--with-tails]
        [--forms online offline smoother attitude] [--rest-offset] [--acc-bias] [--nested] [--cross-fitted RUN ...]
        [--settings NAME ...] [--bag]

Without --weights / --run the input is the raw gyro and the result is lgc_jax/configs/bias_<dataset>.yaml (for a
dataset folder DIR/bias.yaml), what the ``raw+online`` / ``raw+offline`` rows and the networks' estimators start
from. With --run the dataset is the run's and the result is RUN/bias.yaml, which ``lgc-jax correct --weights RUN``
and ``experiments.evaluate --run RUN`` use. With --nested it writes
nothing but reports/bias/<dataset>-nested.md: each training sequence scored with the settings a search on the
others chose (what a sequence that shaped no choice can expect of the search). With --rest-offset every setting
tried has its forms' rest offset (the gyro at rest less the bias in motion) measured on the other training
sequences, and the result carries the offset of all of them. With --bag (--forms attitude) the attitude form is
the mean over the choices made with each training sequence left out in turn; with --nested too, it is scored
leaving one out twice (reports/bias/bagging.md).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m experiments.tune_bias", description=__doc__.splitlines()[0])
    p.add_argument("--dataset", default=None, metavar="euroc|tumvi|DIR",
                   help="a shipped dataset or a dataset folder (default with --run: the run's)")
    source = p.add_mutually_exclusive_group()
    source.add_argument("--weights", default=None, help="a shipped model (its output is the input)")
    source.add_argument("--run", type=Path, default=None, help="a training run directory (its best weights)")
    source.add_argument("--cross-fitted", type=Path, nargs="+", default=(), metavar="RUN",
                        help="fold runs (crossfit.train_folds): each training sequence's input is the output of the "
                             "run(s) not trained on it")
    p.add_argument("--out", type=Path, default=None,
                   help="YAML to write (default: RUN/bias.yaml with --run, else lgc_jax/configs/bias_<dataset>.yaml or DIR/bias.yaml)")
    p.add_argument("--report", type=Path, default=None,
                   help="search trace (default: reports/bias/<dataset>.md; beside --out, bias_search.md, for a run or a folder)")
    p.add_argument("--data-dir", type=Path, default=None)
    p.add_argument("--sweeps", type=int, default=2)
    p.add_argument("--prior-cov", action=argparse.BooleanOptionalAction, default=True,
                   help="a prior with the covariance of the training sequences' biases (default), or per-axis only")
    p.add_argument("--start", type=Path, default=None, help="an estimator YAML whose settings the search starts from")
    p.add_argument("--with-tails", action="store_true",
                   help="score the training sequences' validation tails too (segments that start in motion)")
    p.add_argument("--forms", nargs="+", choices=("online", "offline", "smoother", "attitude"), default=None,
                   help="the forms to search (default: all); the others keep the --start settings")
    p.add_argument("--rest-offset", action="store_true",
                   help="measure each config's rest offset (the gyro at rest less the bias in motion) on the training "
                        "sequences, held out, and apply it (tuning.rest_offsets)")
    p.add_argument("--acc-bias", nargs="?", const="search", choices=("search", "after"), default=None,
                   help="measure the accelerometer's bias on the other training sequences' ground truth, held out, and "
                        "take it from the filters' accelerometer (tuning.accelerometer_biases); `--acc-bias after`: "
                        "search without it, then take the bias of all the training sequences out of the result")
    p.add_argument("--settings", nargs="+", default=None, metavar="NAME",
                   help="search only these settings (names of tuning.SPACES, e.g. prior_std bias_walk); the others "
                        "keep the --start values")
    p.add_argument("--bag", action="store_true",
                   help="with --forms attitude: the attitude form is the mean over the choices made with each training "
                        "sequence left out in turn (with --nested: scored leaving one out twice; reports/bias/bagging.md)")
    p.add_argument("--nested", action="store_true",
                   help="leave one training sequence out around the whole search, for each (writes a report only)")
    args = p.parse_args(argv)
    from lgc_jax import runtime

    runtime.configure(devices=1, x64=True)
    from lgc_jax import bias, data, runs
    from lgc_jax.research import crossfit, tuning

    if args.dataset is None:
        if args.run is None:
            p.error("--dataset is required (or --run, whose dataset is used)")
        args.dataset = runs.read_config(args.run).data.dataset
    own_folder = args.run is not None or data.is_folder(args.dataset)

    try:
        tuning.spaces(args.settings)
    except ValueError as e:
        p.error(str(e))
    try:
        search = tuning.Search(forms=tuple(args.forms or tuning.SPACES), sweeps=args.sweeps,
                               settings=tuple(args.settings) if args.settings else None, rest_offset=args.rest_offset,
                               acc_bias=args.acc_bias == "search", acc_bias_after=args.acc_bias == "after",
                               tails_from=tuning.TAILS_FROM if args.with_tails else None, bag=args.bag)
    except ValueError as e:
        p.error(str(e))
    if args.nested:
        report = args.report or Path("reports") / "bias" / f"{args.dataset}-nested.md"
        tuning.nested_and_write(args.dataset, report, search, args.start, args.data_dir)
        print(report.read_text())
        return 0
    out = args.out or (args.run / "bias.yaml" if args.run else bias.default_config_path(args.dataset))
    report = args.report or (out.with_name("bias_search.md") if own_folder else Path("reports") / "bias" / f"{args.dataset}.md")
    if args.cross_fitted:
        rates_of = crossfit.out_of_fold(args.cross_fitted)
        what = f"the out-of-fold outputs of {', '.join(map(str, args.cross_fitted))}"
    else:
        rates_of, what = tuning.input_to_tune(args.weights, args.run)
    tuning.tune_and_write(args.dataset, out, report, rates_of, what, search, args.data_dir, args.prior_cov, args.start,
                          args.cross_fitted)
    print(f"wrote {out} and {report}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
