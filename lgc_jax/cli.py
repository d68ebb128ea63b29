"""Command-line faces of the library (the ``lgc-jax`` console script): argument parsing and printing only.

    lgc-jax correct INPUT [--weights generic|euroc|tumvi|euroc-faithful|tumvi-faithful|RUN_DIR] --out OUT.csv [--integrate TRAJ.txt] [--q0 W,X,Y,Z]
        [--resample | --no-resample] [--topic /imu0] [--as /imu0_corrected]   (INPUT a ROS bag: OUT a bag)
    lgc-jax evaluate ARGS          = python -m experiments.evaluate ARGS
    lgc-jax train euroc|tumvi|DIR ARGS = python -m experiments.train_euroc|tumvi ARGS (one process, or several: --local-processes)
    lgc-jax dataset check DIR      what a dataset folder holds (rates, durations, rest, ground truth), or its problems
    lgc-jax download ARGS          = python -m experiments.download ARGS

JAX settings that must precede JAX's start (the number of CPU devices, float64) are applied right after
parsing, before the modules that compute anything are imported. Progress goes to stdout; a warning or an
error is one line on stderr (``error: <file>: <problem>``, exit code 2).
"""

from __future__ import annotations

import argparse
import importlib
import json
import math
import sys
import time
import typing
from pathlib import Path

from lgc_jax import distributed

REPO = Path(__file__).resolve().parents[1]
GENERIC = "generic"  # --weights generic: the generic estimator (lgc_jax.bias.generic_estimator), no network
CONFIGS = REPO / "experiments" / "configs"
WEIGHTS = Path(__file__).resolve().parent / "weights"  # pretrained.WEIGHTS_ROOT (importing it starts JAX)
RECIPES = ("faithful", "beyond")
FOLDER_RECIPE = CONFIGS / "dataset.yaml"  # a dataset folder's: the EuRoC recipe with windows fitted to its data


def recipe_config(dataset: str, recipe: str) -> Path:
    """``experiments/configs/<dataset>.yaml`` (faithful) or ``<dataset>_<recipe>.yaml`` of a shipped dataset;
    ``dataset.yaml`` for a dataset folder (which has the faithful recipe only)."""
    from lgc_jax import data

    if data.is_folder(dataset):
        if recipe != "faithful":
            raise ValueError(f"--recipe {recipe} is for euroc and tumvi; a dataset folder trains with {FOLDER_RECIPE.name} (or --config)")
        return FOLDER_RECIPE
    return CONFIGS / (f"{dataset}.yaml" if recipe == "faithful" else f"{dataset}_{recipe}.yaml")


def _error(e: BaseException) -> int:
    """Prints ``e`` as one ``error:`` line on stderr; returns the exit code 2."""
    message = f"{e.filename}: {e.strerror}" if isinstance(e, OSError) and e.filename and e.strerror else str(e)
    lines = [line.strip() for line in message.splitlines() if line.strip()]
    print(f"error: {'; '.join(lines)}", file=sys.stderr)
    return 2


# --- train ---------------------------------------------------------------------------------------------------


def train_parser(dataset: str | None) -> argparse.ArgumentParser:
    """The options of a training run; with ``dataset=None`` (``lgc-jax train``) the dataset is the first argument."""
    p = argparse.ArgumentParser(
        prog=f"python -m experiments.train_{dataset}" if dataset else "lgc-jax train",
        description=f"Train LGC-Net on {dataset or 'EuRoC, TUM-VI or a dataset folder'} with the paper's settings (SPEC.md section 4).",
    )
    if dataset is None:
        p.add_argument("dataset", nargs="?", default=None, metavar="euroc|tumvi|DIR",
                       help="the dataset to train on: a shipped one, or a folder holding a dataset.yaml (as --dataset)")
    p.add_argument(
        "--dataset", dest="folder", default=None, metavar="DIR",
        help="train on this dataset instead: a folder holding a dataset.yaml (lgc_jax/data/spec.py; check it first "
        "with lgc-jax dataset check DIR) or a shipped name; without --config, a folder trains with "
        "experiments/configs/dataset.yaml (the EuRoC recipe, windows fitted to its sequences)",
    )  # fmt: skip
    p.add_argument(
        "--config", type=Path, default=None,
        help="experiment YAML (default: the --recipe's, experiments/configs/<dataset>[_<recipe>].yaml)",
    )  # fmt: skip
    p.add_argument("--data-dir", type=Path, default=None, help="folder holding <dataset>/<sequence>.npz (default: $LGC_JAX_DATA, ./data, ~/.cache/lgc_jax/data, ../shared/data)")
    p.add_argument("--out", type=Path, default=None, help=f"run directory (default: runs/{dataset or '<dataset>'}[-<VARIANT>]-seed<SEED>)")
    p.add_argument("--epochs", type=int, default=None, help="override train.epochs")
    p.add_argument("--seed", type=int, default=None, help="override train.seed")
    p.add_argument(
        "--variant", choices=("faithful", "causal", "no_lka", "calibration"), default=None,
        help="override model.variant: causal attention, the paper's ablation without LKA, or the A w + b baseline",
    )  # fmt: skip
    p.add_argument(
        "--recipe", choices=RECIPES, default="faithful",
        help="faithful: the paper's settings (experiments/configs/<dataset>.yaml); beyond: the recipe trained to be "
        "followed by the bias estimator (<dataset>_beyond.yaml, issue #12); ignored with --config",
    )  # fmt: skip
    p.add_argument(
        "--set", action="append", default=[], metavar="SECTION.KEY=VALUE", dest="settings",
        help="override one config value (YAML syntax), e.g. --set loss.debias=false --set loss.long_horizons=[]; "
        "repeatable: how one switch of a recipe is measured",
    )  # fmt: skip
    p.add_argument("--devices", type=int, default=1, help="CPU devices of each process to shard the windows over (default: 1)")
    p.add_argument("--resume", action="store_true", help="continue the run in --out from its latest checkpoint")
    multi = p.add_argument_group(
        "several processes (jax.distributed; SLURM and $JAX_COORDINATOR_ADDRESS are detected)",
        "the same command on every process, each with its --process-id; --out must be a folder all of them see",
    )  # fmt: skip
    multi.add_argument("--coordinator", metavar="HOST:PORT", default=None, help="address of process 0, which serves it")
    multi.add_argument("--num-processes", type=int, default=None, metavar="P", help="processes in the run")
    multi.add_argument("--process-id", type=int, default=None, metavar="I", help="this process, 0 .. P-1")
    multi.add_argument(
        "--coordinator-timeout", type=int, default=distributed.DEFAULT_TIMEOUT_S, metavar="S",
        help="seconds to wait for the coordinator and the other processes (default: %(default)s)",
    )  # fmt: skip
    multi.add_argument(
        "--local-processes", type=int, default=None, metavar="P",
        help="start P processes of this run on this machine (loopback, a free port) and wait for them",
    )  # fmt: skip
    return p


def train_main(dataset: str | None, argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else list(argv)
    args = train_parser(dataset).parse_args(argv)
    if args.local_processes:
        worker = distributed.train_command(*([dataset] if dataset else []), *distributed.without_option(argv, "--local-processes"))
        return distributed.launch_local(worker, args.local_processes)
    from lgc_jax import runtime

    runtime.configure(devices=args.devices, x64=True, compilation_cache=True)
    try:
        distributed.initialize(args.coordinator, args.num_processes, args.process_id, args.coordinator_timeout)
    except distributed.DistributedError as e:
        return _error(e)
    from lgc_jax import config as config_lib
    from lgc_jax import data, train
    from lgc_jax.data import DataError, DataNotFoundError

    overrides: dict = {"train": {}, "model": {}}
    chosen = args.folder or getattr(args, "dataset", None)
    if dataset is None and chosen is None:
        return _error(ValueError("lgc-jax train: name the dataset: euroc, tumvi or a folder holding a dataset.yaml (--dataset DIR)"))
    if args.folder is not None:
        overrides["data"] = {"dataset": args.folder}
    if args.variant is not None:
        overrides["model"]["variant"] = args.variant
    if args.epochs is not None:
        overrides["train"]["epochs"] = args.epochs
    if args.seed is not None:
        overrides["train"]["seed"] = args.seed
    try:
        for setting in args.settings:
            overrides = config_lib.merge(overrides, config_lib.parse_setting(setting))
        if dataset is None and args.folder is None:
            overrides["data"] = {"dataset": chosen}
        config_path = args.config or recipe_config(dataset or chosen, args.recipe)
        cfg = config_lib.load(config_lib.ExperimentConfig, config_path, overrides)
        variant = "" if cfg.model.variant == "faithful" else f"-{cfg.model.variant}"
        recipe = "" if args.config or args.recipe == "faithful" else f"-{args.recipe}"
        name = data.spec_of(cfg.data.dataset).name
        out = args.out or Path("runs") / f"{name}{recipe}{variant}-seed{cfg.train.seed}"
        result = train.train(cfg, out, data_dir=args.data_dir, resume=args.resume)
    except (config_lib.ConfigError, DataError, DataNotFoundError, FileExistsError, FileNotFoundError, ValueError) as e:
        print(f"error: {e}", file=sys.stderr)  # may be several lines: a missing data folder says how to get it
        return 2
    print(
        f"done: {result.epochs} epochs in {result.wall_s:.0f} s ({result.median_step_s * 1e3:.0f} ms/epoch); "
        f"final loss {result.final_loss:.4f}; best val loss {result.best_val_loss:.4f} at epoch {result.best_epoch}; "
        f"run in {result.run_dir}"
    )
    return 0


# --- correct -------------------------------------------------------------------------------------------------


def correct_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="lgc-jax correct",
        description="Correct the gyro of an IMU log with a trained LGC-Net (eval mode, the whole log at once).",
        epilog="INPUT is a CSV whose header names time and the six channels (e.g. 'time [s],gx,gy,gz,ax,ay,az'; "
        "gyro in rad/s, accelerometer in m/s^2; time in s or ns, from the header or detected from the step), "
        "EuRoC's ASL mav0/imu0/data.csv or its folder, an npz of the data schema, or a ROS bag (a ROS 1 .bag, "
        "a ROS 2 bag's folder, sqlite3 or mcap; needs the ros extra: pip install 'lgc_jax[ros]'). A bag's "
        "--out is a copy of it, every other topic unchanged, in which the IMU topic's angular_velocity is the "
        "corrected rate by default, so the bag plays into a VIO pipeline with no remapping; --as keeps the raw "
        "topic and adds the corrected one beside it.",
    )
    p.add_argument("input", type=Path, metavar="INPUT", help="the IMU log")
    p.add_argument(
        "--weights", default=GENERIC, metavar="NAME|RUN_DIR",
        help="generic (the default: no network, the generic estimator for an IMU the project does not know, no "
        "dataset prior, its noise measured from the log; --bias offline by default); shipped, what won on validation: "
        "euroc (no network, the raw gyro and the dataset's bias estimator, --bias attitude by default); tumvi (a "
        "network started as the identity and trained 100 epochs, followed by the attitude filter refit to it); "
        "tumvi-control (the same network, alone by default; --bias adds the estimator refit on its output), "
        "euroc-faithful, tumvi-faithful (the paper's networks, alone by default; --bias online|offline|smoother adds "
        "the estimator refit on their output); or a training run directory (its best weights). All but generic "
        "check first that the log is of the IMU they were fitted to",
    )  # fmt: skip
    p.add_argument(
        "--gyro-noise", type=float, default=None, metavar="RAD_S_SQRT_HZ",
        help="with --weights generic: the gyro's noise density from its datasheet (rad/s/sqrt(Hz); default: "
        "measured where the log rests, else 2e-3)",
    )  # fmt: skip
    p.add_argument(
        "--bias-instability", type=float, default=None, metavar="RAD_S",
        help="with --weights generic: the gyro's bias instability from its datasheet (rad/s, the Allan deviation's "
        "floor), taken as the bias's walk over 100 s (default: the walk chosen on EuRoC and TUM-VI, 1e-3 rad/s "
        "over 100 s: real logs drift more than datasheets say)",
    )  # fmt: skip
    p.add_argument(
        "--out", type=Path, required=True,
        help="CSV to write: the log's time column, the corrected gyro (rad/s); for a bag, the corrected bag (new)",
    )  # fmt: skip
    p.add_argument(
        "--integrate", type=Path, default=None, metavar="TRAJ.txt",
        help="also write the attitude integrated from the corrected gyro, as a TUM trajectory",
    )  # fmt: skip
    p.add_argument(
        "--q0", default=None, metavar="W,X,Y,Z",
        help="initial attitude for --integrate and --bias attitude, a quaternion (normalised; default identity, "
        "with --bias attitude the first sample's accelerometer tilt, heading 0). "
        "Write --q0=-0.7,0,0,0.7 when it starts with a minus",
    )  # fmt: skip
    p.add_argument(
        "--resample", action=argparse.BooleanOptionalAction, default=None,
        help="resample the log to the weights' rate (anti-aliased), correct there, and bring the correction back "
        "to the log's timestamps (default: when the log's rate is more than 2 %% off the weights')",
    )  # fmt: skip
    p.add_argument(
        "--bias", choices=("online", "offline", "smoother", "attitude", "composite", "none"), default=None,
        help="follow the network with its bias estimator (lgc_jax.bias; the weights' bias.yaml): online = causal, "
        "what a robot would run; offline = one constant bias fitted on the whole log; smoother = the online "
        "filter's bias smoothed over the whole log (time-varying, not causal); attitude = causal, the filter "
        "steered to its own attitude: the rates integrated from --q0 give it, gravity holding the tilt (an "
        "estimator with an attitude: section, as the raw gyro's of euroc and tumvi, and the tumvi network's); composite = offline, the "
        "smoother's heading with the attitude form's tilt, from --q0 too (an estimator with composite: true, as the "
        "raw gyro's of tumvi) (default: a shipped name's own, attitude for euroc and tumvi, "
        "none for tumvi-control and the -faithful networks; with --no-network attitude where the dataset's estimator has "
        "that form, else online; online for a run with a bias.yaml; none otherwise)",
    )  # fmt: skip
    p.add_argument(
        "--network", action=argparse.BooleanOptionalAction, default=True,
        help="--no-network: no network, the raw gyro followed by the bias estimator of the weights' dataset for the "
        "raw gyro (lgc_jax/configs/bias_<dataset>.yaml), as --weights euroc is",
    )  # fmt: skip
    p.add_argument(
        "--estimator", type=Path, default=None, metavar="YAML",
        help="the bias estimator to apply instead of the weights' (with --no-network: instead of the dataset's), a "
        "YAML of tune_bias, e.g. reports/bias/tumvi-v6.yaml (the estimator before v8)",
    )  # fmt: skip
    p.add_argument(
        "--force", action="store_true",
        help="correct the log even when it does not look like the IMU the weights and estimator were fitted to "
        "(its rate, noise and bias at rest: lgc_jax/configs/imu_<dataset>.yaml); the differences are printed",
    )  # fmt: skip
    p.add_argument("--topic", default=None, help="a bag's sensor_msgs/Imu topic (default: its only one)")
    p.add_argument(
        "--as", dest="as_topic", default=None, metavar="TOPIC",
        help="write the corrected messages to this new topic of the bag, beside the unchanged IMU topic",
    )  # fmt: skip
    return p


def parse_quaternion(text: str) -> tuple[float, float, float, float]:
    """'w,x,y,z' -> a unit quaternion; ValueError naming the option when it is not 4 finite numbers or is zero."""
    try:
        q = tuple(float(v) for v in text.split(","))
    except ValueError:
        q = ()
    if len(q) != 4 or not all(math.isfinite(v) for v in q):
        raise ValueError(f"--q0 {text!r}: expected 4 finite numbers w,x,y,z")
    norm = math.sqrt(sum(v * v for v in q))
    if norm < 1e-9:
        raise ValueError(f"--q0 {text!r}: zero-norm quaternion")
    return tuple(v / norm for v in q)


def _weights_source(spec: str, network: bool) -> tuple[str, bool, str]:
    """(dataset, with the network, the default --bias) of ``--weights`` (shipped or a run directory), from its
    files alone: a shipped estimator alone has no network; the default form is a shipped name's
    ``default_bias``; without the network, attitude where the dataset's estimator has that form (the raw gyro's
    best causal form on the validation tails of both shipped datasets: reports/*-selection.md), else online; a
    network with a bias.yaml, online; else none."""
    from lgc_jax import bias, pretrained, runs

    if Path(spec).is_dir():
        if not (Path(spec) / runs.CONFIG).is_file():
            raise FileNotFoundError(f"{Path(spec).absolute()} is not a training run directory (no {runs.CONFIG})")
        dataset, default = runs.read_config(spec).data.dataset, "online" if (Path(spec) / pretrained.BIAS).is_file() else "none"
    else:
        info = pretrained.load_info(spec)
        dataset, network = info["dataset"], network and info.get("network", True)
        default = info.get("default_bias") or ("online" if (pretrained.WEIGHTS_ROOT / spec / pretrained.BIAS).is_file() else "none")
    if not network:
        path = bias.default_config_path(dataset)
        default = "attitude" if path.is_file() and "attitude" in bias.load_estimator(path).forms else "online"
    return dataset, network, default


def _load_weights(spec: str):
    """(ExperimentConfig, Weights, description) of ``--weights``: a shipped name or a run directory."""
    from lgc_jax import pretrained, runs
    from lgc_jax.data import DataNotFoundError

    if spec in pretrained.available() and not Path(spec).is_dir():
        cfg, weights, _ = pretrained.load(spec)
        return cfg, weights, f"shipped weights {spec!r}"
    if not Path(spec).is_dir():
        names = ", ".join(pretrained.available())
        raise DataNotFoundError(f"{spec}: no such run directory (--weights takes {names} or a training run directory)")
    cfg, weights = runs.load_best_weights(spec)
    return cfg, weights, f"best weights of the run {spec}"


def _estimator(spec: str, mode: str | None, dataset: str, network: bool = True, given: Path | None = None):
    """The bias estimator that follows the weights ``spec`` (their bias.yaml), None for ``--bias none`` or
    when they carry none (an error when one was asked for); without the network, ``dataset``'s raw-gyro one;
    ``given`` (``--estimator``) instead of either. ``--bias attitude`` wants one with an attitude section."""
    from lgc_jax import bias, pretrained

    if given is not None:
        path = Path(given)
    elif not network:
        path = bias.default_config_path(dataset)
        if not path.is_file():
            raise ValueError(f"--no-network: no raw-gyro estimator ships for {dataset}; tune one on its training sequences "
                             f"(python -m experiments.tune_bias --dataset {dataset} --out EST.yaml) and pass --estimator EST.yaml")
    elif mode == "none":
        return None
    else:
        path = Path(spec) / pretrained.BIAS if Path(spec).is_dir() else pretrained.WEIGHTS_ROOT / spec / pretrained.BIAS
        if not path.is_file():
            if mode is not None:
                raise ValueError(f"--bias {mode}: the weights {spec} carry no bias estimator ({path} is missing)")
            return None
    estimator = bias.load_estimator(path)
    if mode in bias.ATTITUDE_FORMS and mode not in estimator.forms:
        raise ValueError(f"--bias {mode}: the bias estimator {path} has no {mode} form (no `{mode}:` "
                         + ("section); --no-network uses the dataset's, which has one" if mode == "attitude" else "true)"))
    return estimator


def _remove_bias(estimator, mode: str, log, rates_Nx3, q0_wxyz):
    """``rates_Nx3`` (one per sample) less the estimated bias; the last period repeats the one before it.
    ``q0_wxyz``: where the ``attitude`` form starts (the attitude its rates integrate from)."""
    import jax
    import numpy as np

    from lgc_jax import so3

    dt = np.diff(log.t_s)
    dt_N = np.append(dt, dt[-1])
    acc = log.imu_Nx6[:, 3:].astype(np.float64)
    rot0 = np.asarray(jax.jit(so3.quat_to_matrix_wxyz)(np.asarray(q0_wxyz, np.float64)))  # one program, not a dozen ops
    return estimator.rates(mode, rates_Nx3, np.concatenate([acc, acc[-1:]]), dt_N, rot0)


def _tilt_wxyz(acc_3) -> tuple[float, ...]:
    """The attitude (w, x, y, z) of the accelerometer's tilt, heading 0 (``bias.tilt_from_acc``)."""
    import numpy as np

    from lgc_jax import bias

    return tuple(float(v) for v in np.asarray(bias.tilt_wxyz(np.asarray(acc_3, np.float64))))


def check_flags(args) -> None:
    """The flag combinations ``correct`` refuses, before it reads anything or JAX starts (a ValueError naming them)."""
    shipped = sorted(p.name for p in WEIGHTS.iterdir() if (p / "info.json").is_file())  # pretrained.available()
    if args.weights not in (GENERIC, *shipped) and not Path(args.weights).is_dir():
        raise ValueError(f"--weights {args.weights}: neither {GENERIC}, shipped weights ({', '.join(shipped)}) nor a run directory")
    if args.weights == GENERIC:
        if args.estimator is not None:
            raise ValueError(f"--estimator {args.estimator} with --weights generic: the generic estimator is built for the log")
        if args.bias == "none":
            raise ValueError("--weights generic --bias none would leave the log as it is: choose --bias attitude, online, offline or smoother")
        if args.bias == "composite":
            raise ValueError("--weights generic has no composite form: choose --bias attitude, online, offline or smoother")
    else:
        for flag, value in (("--gyro-noise", args.gyro_noise), ("--bias-instability", args.bias_instability)):
            if value is not None:
                raise ValueError(f"{flag} is for --weights generic (the {args.weights} estimator's noise levels were tuned)")
    for flag, value, what in (("--gyro-noise", args.gyro_noise, "noise density (rad/s/sqrt(Hz))"),
                              ("--bias-instability", args.bias_instability, "bias instability (rad/s)")):
        if value is not None and not value > 0:
            raise ValueError(f"{flag} {value}: expected a positive {what}")
    if args.estimator is not None and args.bias == "none":
        raise ValueError(f"--estimator {args.estimator} with --bias none: choose --bias online, offline, smoother or attitude")
    if not args.network and args.bias == "none":
        raise ValueError("--no-network --bias none would leave the log as it is: choose --bias online, offline, smoother or attitude")
    alone = args.weights in shipped and not json.loads((WEIGHTS / args.weights / "info.json").read_text()).get("network", True)
    if alone and args.bias == "none":
        raise ValueError(f"--weights {args.weights} is a bias estimator alone: --bias none would leave the log as it is")


def identity_path(weights: str, dataset: str) -> Path:
    """The identity of the IMU the weights were fitted to: a run's ``imu.yaml``, else the dataset's."""
    from lgc_jax import identity, runs

    own = Path(weights) / runs.IDENTITY
    return own if Path(weights).is_dir() and own.is_file() else identity.path(Path(dataset).name)


def check_identity(log, ident_path: Path, source, force: bool) -> None:
    """Compares the log with the IMU identity at ``ident_path`` (``lgc_jax.identity``; none there: nothing to
    compare): a rate off is a warning; a noise or a bias at rest of another sensor a ValueError, unless ``force``
    (then a warning)."""
    from lgc_jax import identity

    if not ident_path.is_file():
        return
    recorded, measured = identity.load(ident_path), identity.measure(log.t_s, log.imu_Nx6[:, :3], log.imu_Nx6[:, 3:])
    warning = identity.rate_warning(recorded, measured)
    if warning:
        print(f"warning: {source}: {warning}", file=sys.stderr)
    problems = identity.check(recorded, measured)
    if problems:
        text = f"{source}: this is not the IMU the {recorded.name} weights and estimator were fitted to: {'; '.join(problems)}"
        if not force:
            raise ValueError(text + ". Correcting it with them would corrupt its gyro: use --weights generic (the "
                             "default, for any IMU), train and tune on your own IMU, or pass --force to correct it anyway")
        print(f"warning: {text} (--force: corrected anyway)", file=sys.stderr)


class _Plan(typing.NamedTuple):
    """What ``correct`` does to one log: the network's rates of raw ``[M, 6]`` samples (None: the raw gyro), the
    rate the network runs at when the log is resampled to it (None: the log's own), and the bias estimator (None:
    none) with its form."""

    rates_of: typing.Callable | None
    resample_hz: float | None
    estimator: typing.Any
    form: str | None


def _generic_plan(args, log) -> _Plan:
    """``--weights generic``: no network, the generic estimator of this log (its rate and measured noise)."""
    from lgc_jax import bias

    form = args.bias or "offline"  # its online forms trail (docs)
    settings = bias.with_datasheet(bias.generic_settings(), args.bias_instability)
    estimator, measured = bias.generic_for_log(log.t_s, log.imu_Nx6[:, :3], log.imu_Nx6[:, 3:], settings, args.gyro_noise)
    noise = args.gyro_noise or measured.gyro_noise  # what the estimator was given
    print(f"correcting {len(log.t_s)} samples, no network: the generic estimator ({form}; gyro noise "
          + (f"{noise:.2e} rad/s/sqrt(Hz), {'given' if args.gyro_noise else f'measured over {measured.rest_s:.1f} s of rest'})"
             if noise else "not measured: the log never rests; --gyro-noise gives it)"))
    return _Plan(None, None, estimator, form)


def _weights_plan(args, log) -> _Plan:
    """Shipped weights or a run: the log's rate and IMU identity checked against theirs, then their network (unless
    ``--no-network``) and estimator, each loaded after the checks."""
    import numpy as np

    from lgc_jax.data import imu_log, spec_of

    dataset, network, default = _weights_source(args.weights, args.network)  # before any weights load
    form = args.bias or default
    spec = spec_of(dataset)
    resampled, warning = imu_log.check_rate(log, spec, args.resample)  # a rate far off: an error first
    ident_path = identity_path(args.weights, dataset)
    check_identity(log, ident_path, args.input, args.force)
    if warning and not ident_path.is_file():  # else check_identity warned
        print(f"warning: {args.input}: {warning}", file=sys.stderr)
    estimator = _estimator(args.weights, form, dataset, network, args.estimator)  # its errors before the work
    rates_of = None
    if network:
        print(f"loading the weights {args.weights}")
        cfg, weights, what = _load_weights(args.weights)
        print(f"  {what}: variant {cfg.model.variant}, trained on {spec.name} at {spec.rate_hz:g} Hz")

        def rates_of(imu_Mx6):
            from lgc_jax import stream  # the network's: flax is not imported for the generic estimator

            return np.asarray(stream.batch_rates(cfg.model, weights.params, weights.model_state, imu_Mx6), np.float64)

    resample_hz = spec.rate_hz if resampled and network else None
    print(f"correcting {len(log.t_s)} samples" + (f", resampled to {resample_hz:g} Hz and back" if resample_hz else "")
          + ("" if network else f", no network: the raw gyro and the {args.estimator or dataset} estimator"))
    return _Plan(rates_of, resample_hz, estimator, form)


def correct_main(argv: list[str] | None = None) -> int:
    args = correct_parser().parse_args(argv)
    try:
        q0 = parse_quaternion(args.q0) if args.q0 else None
        check_flags(args)
        if not args.input.exists():  # before JAX starts: a typo costs no second
            raise ValueError(f"{args.input}: no such file or folder")
    except ValueError as e:
        return _error(e)
    from lgc_jax import runtime

    runtime.tune_malloc()  # before JAX allocates: see its docstring
    runtime.configure(devices=1, x64=True, compilation_cache=True)  # float64 for the integration
    import numpy as np

    from lgc_jax import bias, integrate, programs, resample, trajectory
    from lgc_jax.data import DataError, bags, imu_log
    from lgc_jax.schema import ConfigError

    cache = runtime.compilation_cache_dir()
    programs.enable(cache / "programs" if cache else None)  # the filter's scan untraced: 0.5 s a call
    try:
        is_bag = bags.is_bag(args.input)
        if not is_bag and (args.topic or args.as_topic):
            raise ValueError(f"{args.input}: --topic and --as are for ROS bags (a .bag file or a ROS 2 bag's folder)")
        if is_bag:
            bags.check_output(args.input, args.out)  # before the work: a bag is not overwritten
        print(f"reading {args.input}")
        log, topic = bags.read_imu(args.input, args.topic) if is_bag else (imu_log.read(args.input), None)
        n = len(log.t_s)
        print(f"  {n} samples, {log.t_s[-1] - log.t_s[0]:.1f} s at {log.rate_hz:.2f} Hz; {log.how}")
        plan = _generic_plan(args, log) if args.weights == GENERIC else _weights_plan(args, log)
        start = time.perf_counter()
        if plan.rates_of is None:
            rates = log.imu_Nx6[:, :3].astype(np.float64)
        elif plan.resample_hz:
            rates = resample.corrected_at_rate(plan.rates_of, log.t_s, log.imu_Nx6, plan.resample_hz)
        else:
            rates = plan.rates_of(log.imu_Nx6)
        if q0 is None:
            q0 = _tilt_wxyz(log.imu_Nx6[0, 3:]) if plan.form in bias.ATTITUDE_FORMS else (1.0, 0.0, 0.0, 0.0)
        if plan.estimator is not None:
            rates = _remove_bias(plan.estimator, plan.form, log, rates, q0)
            print(f"  bias estimator ({plan.form}): mean |correction| {np.abs(log.imu_Nx6[:, :3] - rates).mean(axis=0)} rad/s")
        change = np.abs(rates - log.imu_Nx6[:, :3]).mean()
        print(f"  done in {time.perf_counter() - start:.1f} s; mean change {change:.2e} rad/s")
        if is_bag:
            bags.write_corrected(args.input, args.out, topic, log, rates, args.as_topic)
            print(f"wrote {args.out}: the bag with {args.as_topic or topic} = {topic} corrected, other topics unchanged")
        else:
            imu_log.write_rates(args.out, log, rates)
            print(f"wrote {args.out}: {log.time_header!r} and the corrected gyro (rad/s)")
        if args.integrate:
            q = integrate.attitudes_wxyz(log.t_s, rates, q0)
            trajectory.write_tum(args.integrate, log.t_s, q)
            print(f"wrote {args.integrate}: {n} attitudes (TUM: t tx ty tz qx qy qz qw) from q0 = "
                  + ",".join(f"{v:.6g}" for v in q0))
    except (ConfigError, DataError, OSError, ValueError) as e:  # OSError: missing files, unwritable outputs
        return _error(e)
    finally:
        programs.enable(None)  # a caller in the same process (a test) keeps its own
    return 0


# --- dataset check ---------------------------------------------------------------------------------------------


def dataset_main(argv: list[str]) -> int:
    p = argparse.ArgumentParser(
        prog="lgc-jax dataset",
        description="Check a dataset folder (its dataset.yaml and every sequence) and print what it holds.",
    )
    sub = p.add_subparsers(dest="action", required=True, metavar="check")
    c = sub.add_parser("check", help="read every sequence; print rates, durations, rest and ground-truth coverage, or each problem")
    c.add_argument("dataset", metavar="DIR", help="a folder holding a dataset.yaml, or a shipped name (euroc, tumvi)")
    c.add_argument("--data-dir", type=Path, default=None, help="for a shipped name: the folder holding <dataset>/<sequence>.npz")
    args = p.parse_args(argv)
    import numpy as np

    from lgc_jax import identity
    from lgc_jax.config import ConfigError
    from lgc_jax.data import DataNotFoundError, check

    try:
        spec, root, found = check(args.dataset, args.data_dir)
    except (ConfigError, DataNotFoundError, FileNotFoundError) as e:
        return _error(e)
    print(f"{root}: dataset {spec.name!r}, IMU {spec.imu or '(not named)'}, {spec.rate_hz:g} Hz nominal, {len(found)} sequences")
    print(f"  {'sequence':<18} {'role':<10} {'format':<6} {'samples':>8} {'rate Hz':>8} {'seconds':>8} {'rest s':>7} {'gt valid':>8} {'longest gap s':>13}")
    for f in found:
        if f.sequence is None:
            print(f"  {f.name:<18} {f.role:<10} {f.fmt:<6} unreadable (below)")
            continue
        s = f.sequence
        rest = identity.measure(s.t, s.gyro, s.acc).rest_s
        invalid = np.diff(np.flatnonzero(np.diff(np.r_[False, ~s.gt_valid, False])).reshape(-1, 2), axis=1)
        gap = float(invalid.max()) / s.rate_hz if invalid.size else 0.0
        print(f"  {s.name:<18} {f.role:<10} {f.fmt:<6} {s.n:>8} {s.rate_hz:>8.2f} {s.t[-1] - s.t[0]:>8.1f} {rest:>7.1f} "
              f"{s.gt_valid.mean():>8.1%} {gap:>13.2f}")
    problems = [f.problem for f in found if f.problem]
    for problem in problems:
        print(f"error: {problem}", file=sys.stderr)
    roles = {r: sum(f.role == r for f in found) for r in ("train", "validation", "test", "all")}
    print("roles: " + ", ".join(f"{n} {r}" for r, n in roles.items() if n))
    if problems:
        print(f"{len(problems)} problem(s) in {root}", file=sys.stderr)
        return 2
    return 0


# --- the console script --------------------------------------------------------------------------------------


def _experiment(name: str):
    """``experiments.<name>`` of the source checkout this package is installed from (the console script runs
    from any folder, where ``experiments`` is not on the path)."""
    try:
        return importlib.import_module(f"experiments.{name}")
    except ModuleNotFoundError as e:
        if e.name != "experiments" or not (REPO / "experiments" / f"{name}.py").is_file():
            raise
    sys.path.insert(0, str(REPO))
    return importlib.import_module(f"experiments.{name}")


def _download_main(argv: list[str]) -> int:
    from lgc_jax.data.download import main  # what python -m experiments.download runs

    return main(argv, prog="lgc-jax download")


COMMANDS = {  # name -> (main(argv) -> exit code, summary)
    "correct": (correct_main, "correct the gyro of your own IMU log (CSV, EuRoC ASL, npz)"),
    "evaluate": (
        lambda argv: _experiment("evaluate").main(argv, prog="lgc-jax evaluate"),
        "score a run or shipped weights on the test sequences (python -m experiments.evaluate)",
    ),
    "train": (
        lambda argv: train_main(None, argv),
        "train on euroc or tumvi with the paper's settings (python -m experiments.train_<dataset>)",
    ),
    "dataset": (dataset_main, "check a dataset folder: lgc-jax dataset check DIR (its dataset.yaml and every sequence)"),
    "download": (_download_main, "download EuRoC / TUM-VI and convert them to npz (python -m experiments.download)"),
}


def parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="lgc-jax",
        description="LGC-Net gyroscope calibration. `lgc-jax COMMAND --help` explains each command's options.",
    )
    sub = p.add_subparsers(dest="command", required=True, metavar="COMMAND")
    for name, (_, summary) in COMMANDS.items():
        sub.add_parser(name, help=summary, add_help=False)
    return p


def main(argv: list[str] | None = None) -> int:
    """The ``lgc-jax`` console script; returns the exit code."""
    if argv is None and sys.argv[1:2] == ["train"]:
        from lgc_jax import runtime

        runtime.use_transparent_hugepages()  # 20 % faster steps: see lgc_jax/runtime.py
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv and argv[0] in COMMANDS:
        # Each command parses its own options (and --help), so they are not repeated here.
        return COMMANDS[argv[0]][0](argv[1:])
    parser().parse_args(argv)  # prints the help, or the usage error for an unknown command, and exits
    return 2


if __name__ == "__main__":  # python -m lgc_jax.cli: what --local-processes starts
    sys.exit(main())
