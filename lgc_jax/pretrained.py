"""Trained weights shipped inside the package, and their export from a training run.

    cfg, weights, info = pretrained.load("euroc-faithful")
    rates, _ = model.apply(cfg.model, weights.params, weights.model_state, imu_BxTx6, train=False)
    estimator = pretrained.load_estimator("euroc")    # what follows the gyro: here the raw gyro, no network

Layout of ``lgc_jax/weights/<name>/``::

    weights.npz   params and model_state (BatchNorm statistics, input normalisation), flattened with '/'
                  joined keys: "params/block1/dw/kernel", "model_state/...".
    config.yaml   the ExperimentConfig the run was trained with
    info.json     how: dataset, recipe, seed, epochs, best epoch and what chose it, git commit,
                  normalisation, and the AOE per test sequence measured at export (what the shipped weights
                  must reproduce): ``aoe_deg`` of the network alone, ``aoe_deg_online`` / ``aoe_deg_offline``
                  followed by its bias estimator
    bias.yaml     (optional) the bias estimator that follows this network (``lgc_jax.bias.BiasEstimator``,
                  its prior the network's own); ``lgc-jax correct --bias FORM`` applies it

An estimator alone (what won on validation when no network beat the raw gyro) is a folder with ``info.json``
only: ``"network": false``, the dataset whose raw-gyro estimator it is (``lgc_jax/configs/bias_<dataset>.yaml``,
not copied: that file is the one ``tune_bias --ship`` writes), the form ``correct`` applies by default
(``"default_bias"``), and its test AOE per form.

Shipped: ``euroc`` / ``tumvi``, what won on held-out training sequences (``reports/<dataset>-selection.md``):
``euroc`` the raw gyro's estimator alone, attitude form; ``tumvi`` the network started as the identity and
trained 100 epochs (issue #29's residual control), followed by the attitude form of its ``bias.yaml``, refit on
its output (session 33); ``tumvi-control``, the same network alone by default; ``euroc-faithful`` /
``tumvi-faithful``, the paper's networks (each with the estimator refit on its output, applied on request:
``--bias online``).
"""

from __future__ import annotations

import json
import time
import typing
from collections.abc import Mapping
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

from lgc_jax import bias, model, runs
from lgc_jax import config as config_lib
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import ExperimentConfig
from lgc_jax.runs import Weights

WEIGHTS_ROOT = Path(__file__).resolve().parent / "weights"
WEIGHTS, CONFIG, INFO, BIAS = "weights.npz", "config.yaml", "info.json", "bias.yaml"
SEP = "/"


class Pretrained(typing.NamedTuple):
    config: ExperimentConfig
    weights: Weights
    info: dict


def _key(path) -> str:
    parts = [str(k.key) for k in path]
    bad = [p for p in parts if SEP in p]
    if bad:
        raise ValueError(f"key {bad[0]!r} contains {SEP!r}")
    return SEP.join(parts)


def flatten(tree: Mapping) -> dict[str, np.ndarray]:
    """Nested dicts of arrays -> ``{"a/b/c": array}``."""
    return {_key(path): np.asarray(leaf) for path, leaf in jax.tree_util.tree_flatten_with_path(tree)[0]}


def unflatten_like(flat: Mapping[str, typing.Any], like: Mapping) -> dict:
    """The inverse of ``flatten`` into the structure of ``like`` (empty dicts, e.g. the calibration variant's
    model state, leave no key behind), each leaf cast to the dtype of ``like``'s."""
    return jax.tree_util.tree_map_with_path(lambda path, leaf: jnp.asarray(flat[_key(path)], leaf.dtype), like)


def _as_tree(weights: Weights) -> dict:
    return {"params": weights.params, "model_state": weights.model_state}


def available(root: str | Path = WEIGHTS_ROOT) -> list[str]:
    """The shipped names: networks and estimators alone."""
    root = Path(root)
    return sorted(p.name for p in root.iterdir() if (p / INFO).is_file()) if root.is_dir() else []


def load_info(name: str, root: str | Path = WEIGHTS_ROOT) -> dict:
    """The ``info.json`` of the shipped ``name``; FileNotFoundError listing what is shipped."""
    path = Path(root) / name / INFO
    if not path.is_file():
        names = ", ".join(available(root)) or "none"
        raise FileNotFoundError(f"no pretrained weights {name!r} in {Path(root)}; available: {names}")
    return json.loads(path.read_text())


def has_network(name: str, root: str | Path = WEIGHTS_ROOT) -> bool:
    """False for a shipped estimator alone (``info.json``'s ``"network": false``)."""
    return load_info(name, root).get("network", True)


def load_estimator(name: str, root: str | Path = WEIGHTS_ROOT):
    """The ``BiasEstimator`` shipped as ``name``: beside its network, or the dataset's raw-gyro one for an
    estimator alone; None when a network has none."""
    info = load_info(name, root)
    if not info.get("network", True):
        return bias.load_estimator(info["dataset"])
    path = Path(root) / name / BIAS
    return bias.load_estimator(path) if path.is_file() else None


def load_config(name: str, root: str | Path = WEIGHTS_ROOT) -> ExperimentConfig:
    """The config of the shipped network ``name`` (``available()``), read without loading the weights."""
    if not has_network(name, root):
        raise ValueError(f"the shipped {name!r} is a bias estimator alone, no network (its info.json: "
                         f"{load_info(name, root)['selection']}); the networks: "
                         + ", ".join(n for n in available(root) if has_network(n, root)))
    return config_lib.load(ExperimentConfig, Path(root) / name / CONFIG)


def load(name: str, root: str | Path = WEIGHTS_ROOT) -> Pretrained:
    """The shipped network ``name`` (``available()``), checked against the structure ``model.init`` builds."""
    folder = Path(root) / name
    cfg = load_config(name, root)
    # The structure, shapes and dtypes come from the model itself; the normalisation given here is overwritten.
    like = _as_tree(Weights(*model.init(cfg.model, jax.random.PRNGKey(0), np.zeros(6), np.ones(6))))
    template = flatten(like)
    with np.load(folder / WEIGHTS) as f:
        stored = {k: f[k] for k in f.files}
    if set(stored) != set(template):
        missing, extra = sorted(set(template) - set(stored)), sorted(set(stored) - set(template))
        raise ValueError(f"{folder / WEIGHTS} does not fit the model of its {CONFIG}: missing {missing}, extra {extra}")
    wrong = [k for k in template if stored[k].shape != template[k].shape]
    if wrong:
        raise ValueError(f"{folder / WEIGHTS}: wrong shapes for {wrong}")
    tree = unflatten_like(stored, like)
    return Pretrained(cfg, Weights(tree["params"], tree["model_state"]), load_info(name, root))


def ship_estimator(name: str, dataset: str, default_form: str, aoe_with_bias: Mapping[str, Mapping[str, float]],
                   note: str, root: str | Path = WEIGHTS_ROOT) -> Path:
    """Ships ``dataset``'s raw-gyro estimator alone as ``root/name`` (no network; ``correct`` applies
    ``default_form``), with its test AOE per form and ``note``, why, in info.json. Returns the folder."""
    folder = Path(root) / name
    folder.mkdir(parents=True, exist_ok=True)
    for stale in (WEIGHTS, CONFIG, BIAS):  # a network shipped under this name before
        (folder / stale).unlink(missing_ok=True)
    info = {"name": name, "dataset": dataset, "network": False,
            "estimator": str(bias.default_config_path(dataset).relative_to(WEIGHTS_ROOT.parents[1])),
            "default_bias": default_form, "selection": note, "exported": time.strftime("%Y-%m-%dT%H:%M:%S%z")}
    for form, aoe in aoe_with_bias.items():
        info[f"aoe_deg_{form}"] = {k: float(v) for k, v in aoe.items()}
    (folder / INFO).write_text(json.dumps(info, indent=1))
    return folder


def reship(source: str, name: str, estimator, aoe_deg: Mapping[str, float],
           aoe_with_bias: Mapping[str, Mapping[str, float]], note: str, root: str | Path = WEIGHTS_ROOT) -> Path:
    """Ships the shipped weights ``source`` again as ``root/name`` with a bias estimator (``bias.yaml``) and
    the AOE measured now, alone and followed by it; ``note`` says why in info.json. Returns the folder."""
    src, folder = Path(root) / source, Path(root) / name
    folder.mkdir(parents=True, exist_ok=True)
    for file in (WEIGHTS, CONFIG):
        (folder / file).write_bytes((src / file).read_bytes())
    info = json.loads((src / INFO).read_text())
    # Shipped again in place (a new estimator beside the same weights), they keep where they came from.
    info |= {"name": name, "shipped_from": info.get("shipped_from", source) if source == name else source, "selection": note}
    info.setdefault("recipe", "faithful")  # weights exported before recipes had names were the paper's
    info["aoe_deg"] = {k: float(v) for k, v in aoe_deg.items()}
    for form, aoe in aoe_with_bias.items():
        info[f"aoe_deg_{form}"] = {k: float(v) for k, v in aoe.items()}
    bias.write_estimator(estimator, folder / BIAS, f"The bias estimator that follows the weights {name!r}.")
    (folder / INFO).write_text(json.dumps(info, indent=1))
    return folder


def export(
    run_dir: str | Path, name: str, aoe_deg: Mapping[str, float], root: str | Path = WEIGHTS_ROOT,
    estimator=None, aoe_with_bias: Mapping[str, Mapping[str, float]] | None = None, recipe: str = "faithful",
    selection: str | None = None, default_bias: str | None = None,
) -> Path:
    """Writes the best weights of ``run_dir`` as ``root/name`` with how they were trained and ``aoe_deg``
    (sequence -> AOE, the evaluation of these weights); with ``estimator`` also ``bias.yaml`` and
    ``aoe_with_bias`` (``{"online": {...}, "offline": {...}}``) in info.json; ``default_bias``, the form
    ``correct`` applies by default (``none``: the network alone; unset: online where there is an estimator).
    Returns the folder."""
    run_dir = Path(run_dir).absolute()
    cfg, weights = runs.load_best_weights(run_dir)
    best = Checkpoints(run_dir / runs.BEST, keep=1)
    try:
        best_epoch = best.latest_step()
    finally:
        best.close()
    run_info_path = run_dir / runs.RUN_INFO
    run_info = json.loads(run_info_path.read_text()) if run_info_path.exists() else {}
    mean, std = runs.read_normalisation(run_dir)
    folder = Path(root) / name
    folder.mkdir(parents=True, exist_ok=True)
    np.savez(folder / WEIGHTS, **flatten(_as_tree(weights)))
    config_lib.dump(cfg, folder / CONFIG)
    info = {
        "name": name,
        "dataset": cfg.data.dataset,
        "variant": cfg.model.variant,
        "seed": cfg.train.seed,
        "epochs": cfg.train.epochs,
        "best_epoch": best_epoch,
        "commit": run_info.get("git_commit", "unknown"),
        "run": str(run_dir),
        "exported": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
        "parameters": int(sum(np.size(v) for v in flatten(weights.params).values())),
        "normalisation": {"mean": [float(x) for x in mean], "std": [float(x) for x in std]},
        "recipe": recipe,
        "select_on": cfg.train.select_on,
        "selection": selection or "the run's best validation weights",
        "aoe_deg": {k: float(v) for k, v in aoe_deg.items()},
    }
    if default_bias is not None:
        info["default_bias"] = default_bias
    for form, aoe in (aoe_with_bias or {}).items():
        info[f"aoe_deg_{form}"] = {k: float(v) for k, v in aoe.items()}
    if estimator is not None:
        bias.write_estimator(estimator, folder / BIAS, f"The bias estimator that follows the weights {name!r}.")
    (folder / INFO).write_text(json.dumps(info, indent=1))
    return folder
