"""Evaluate a trained run (or the shipped weights) and the baselines on the test sequences (SPEC.md section 5).

    python -m experiments.evaluate (--run RUN_DIR | --weights euroc-faithful|tumvi-faithful|tumvi) [--dataset euroc|tumvi|DIR]
        [--data-dir D] --out DIR [--extra-run NAME=RUN_DIR ...] [--sequences S ...] [--export NAME]
        [--baselines fusion_offset,mahony_bias] [--estimator YAML]

writes DIR/results.json, DIR/results.md, DIR/trajectories/<method>/<sequence>.txt (TUM) and
DIR/figures/<sequence>.png (see lgc_jax.evaluate.write_report).
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path


def parser(prog: str = "python -m experiments.evaluate") -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=prog, description=__doc__.splitlines()[0])
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--run", type=Path, help="a training run directory: its best weights are `lgc_net`")
    src.add_argument("--weights", help="a network shipped in lgc_jax/weights: euroc-faithful, tumvi-faithful, tumvi (euroc is the raw gyro's estimator alone: its rows are raw+<form>)")
    p.add_argument("--dataset", default=None, metavar="euroc|tumvi|DIR",
                   help="a shipped dataset or a dataset folder (its test sequences; default: the model's training set)")
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding <dataset>/<sequence>.npz")
    p.add_argument("--out", type=Path, required=True, help="output folder")
    p.add_argument(
        "--extra-run", action="append", default=[], metavar="NAME=RUN_DIR",
        help="another run to score, e.g. calibration=runs/calib no_lka=runs/nolka (repeatable)",
    )  # fmt: skip
    p.add_argument("--recipe", default="faithful", help="with --export: the recipe the run was trained with, for info.json")
    p.add_argument(
        "--bias", action=argparse.BooleanOptionalAction, default=True,
        help="also score every input followed by the bias estimator, online and offline (fit and smoother), and the oracle bound "
        "(default: on; a model's prior is its shipped one, or measured on the training sequences)",
    )  # fmt: skip
    p.add_argument("--estimator", type=Path, default=None,
                   help="the bias estimator YAML for `lgc_net` (e.g. from tune_bias --run; default: its shipped one, or "
                        "the dataset's with the prior measured on the training sequences)")
    p.add_argument("--sequences", nargs="+", default=None, help="default: the test split of the dataset")
    p.add_argument(
        "--baselines", default="", metavar="NAME,...",
        help="classical rows too (lgc_jax/baselines.py; the baselines extra): fusion_offset (imufusion), "
        "mahony_bias (ahrs)",
    )  # fmt: skip
    p.add_argument(
        "--export", metavar="NAME", default=None,
        help="ship the evaluated weights (--run, or shipped --weights again) as lgc_jax/weights/NAME, with their bias "
        "estimator, recording the AOE of the evaluated sequences",
    )  # fmt: skip
    p.add_argument("--selection", default=None, help="with --export: how the weights were chosen, for info.json")
    p.add_argument("--default-bias", default=None, metavar="none|FORM",
                   help="with --export: the form `correct` applies by default, as the selection chose (none: the network "
                        "alone; default: online where there is an estimator)")
    return p


def main(argv: list[str] | None = None, prog: str = "python -m experiments.evaluate") -> int:
    """The command line (``prog``: the name its help and usage errors give, ``lgc-jax evaluate`` from the CLI)."""
    args = parser(prog).parse_args(argv)
    if args.export and args.weights and not args.bias:
        parser(prog).error("--export of shipped weights needs --bias (it ships them again with their estimator)")
    if args.default_bias is not None and not (args.export and args.run):
        parser(prog).error("--default-bias goes with --export of a --run")
    from lgc_jax import runtime

    runtime.tune_malloc()  # before JAX allocates: see its docstring
    runtime.configure(devices=1, x64=True)
    return reported(lambda: _evaluate(args), args.out)


def reported(write, out: Path) -> int:
    """Runs ``write()`` (which writes ``out/results.md``) and prints that report: exit code 0; a bad input (config,
    data, a missing file, a bad value) is one line on stderr instead, exit code 2."""
    from lgc_jax.config import ConfigError
    from lgc_jax.data import DataError, DataNotFoundError

    try:
        write()
    except (ConfigError, DataError, DataNotFoundError, FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print((out / "results.md").read_text())
    return 0


def _evaluate(args) -> None:
    from lgc_jax import baselines, bias, evaluate, pretrained, runs, train
    from lgc_jax.research import tuning

    priors: dict = {}
    if args.run:
        cfg, weights = runs.load_best_weights(args.run)
        sources = {"lgc_net": f"best weights of the run {args.run}"}
        if (args.run / pretrained.BIAS).is_file():  # tuned to its output: python -m experiments.tune_bias --run RUN
            priors["lgc_net"] = tuning.estimator_fields(bias.load_estimator(args.run / pretrained.BIAS))
            sources["lgc_net"] += f"; its estimator {args.run / pretrained.BIAS}"
        elif cfg.loss.through_filter:  # trained through a filter (issue #29): followed by it as trained
            priors["lgc_net"] = tuning.estimator_fields(train.through_estimator(cfg.loss))
            sources["lgc_net"] += f"; the {cfg.loss.through_filter} estimator it was trained through"
    else:
        cfg, weights, _ = pretrained.load(args.weights)
        sources = {"lgc_net": f"shipped weights {args.weights!r} (lgc_jax/weights/{args.weights})"}
        shipped = pretrained.load_estimator(args.weights)
        if shipped is not None:  # its own estimator, measured at export on the training sequences
            priors["lgc_net"] = tuning.estimator_fields(shipped)
    if args.estimator:
        priors["lgc_net"] = tuning.estimator_fields(bias.load_estimator(args.estimator))
        sources["lgc_net"] += f"; its estimator {args.estimator}"
    models = {"lgc_net": (cfg.model, weights)}
    for spec in args.extra_run:
        name, sep, run_dir = spec.partition("=")
        if not sep or not name or not run_dir:
            raise ValueError(f"--extra-run wants NAME=RUN_DIR, got {spec!r}")
        extra_cfg, extra_weights = runs.load_best_weights(run_dir)
        models[name] = (extra_cfg.model, extra_weights)
        sources[name] = f"best weights of the run {run_dir} (variant {extra_cfg.model.variant})"
    dataset = args.dataset or cfg.data.dataset
    sequences = args.sequences or (cfg.data.test if dataset == cfg.data.dataset else None)
    extra = baselines.methods([name for name in args.baselines.split(",") if name])
    if args.bias:  # measured once here: the export records the prior the rows used
        priors = tuning.model_priors(models, dataset, args.data_dir, priors, cfg.data.val_start)
    table = evaluate.evaluate_to_dir(
        args.out, dataset, models, sources, sequences, args.data_dir, priors=priors, with_bias=args.bias, extra=extra
    )
    if args.export:
        aoe = {m: {seq: v["aoe_deg"] for seq, v in table[m].items() if seq != "average"} for m in table if m != "paper"}
        estimator, with_bias = None, None
        if args.bias:
            estimator = dataclasses.replace(bias.dataset_estimator(dataset), **priors["lgc_net"])
            with_bias = {form: aoe[f"lgc_net+{form}"] for form in estimator.forms}
        forms = ("none", *(estimator.forms if estimator else ()))
        if args.default_bias not in (None, *forms):
            raise ValueError(f"--default-bias {args.default_bias}: not one of {', '.join(forms)}")
        if args.run:
            folder = pretrained.export(args.run, args.export, aoe["lgc_net"], estimator=estimator,
                                       aoe_with_bias=with_bias, recipe=args.recipe, selection=args.selection, default_bias=args.default_bias)
        else:
            note = args.selection or f"the shipped {args.weights!r} with its bias estimator"
            folder = pretrained.reship(args.weights, args.export, estimator, aoe["lgc_net"], with_bias, note)
        print(f"exported to {folder}")


if __name__ == "__main__":
    sys.exit(main())
