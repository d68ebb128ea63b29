"""The run directory that training writes and evaluation reads (layout in ``lgc_jax.train``)."""

from __future__ import annotations

import json
import typing
from pathlib import Path

import jax
import numpy as np

from lgc_jax import config as config_lib
from lgc_jax import model
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import ExperimentConfig

CONFIG, RUN_INFO, NORMALISATION, METRICS = "config.yaml", "run.json", "normalisation.json", "metrics.jsonl"
IDENTITY = "imu.yaml"
CHECKPOINTS, BEST = "checkpoints", "best"


class Weights(typing.NamedTuple):
    """What inference needs: trainable parameters and the model state (BatchNorm statistics, normalisation)."""

    params: dict
    model_state: dict


def read_config(run_dir: str | Path) -> ExperimentConfig:
    return config_lib.load(ExperimentConfig, Path(run_dir) / CONFIG)


def read_normalisation(run_dir: str | Path) -> tuple[np.ndarray, np.ndarray]:
    norm = json.loads((Path(run_dir) / NORMALISATION).read_text())
    return np.array(norm["mean"]), np.array(norm["std"])


def write_normalisation(run_dir: str | Path, mean: np.ndarray, std: np.ndarray) -> None:
    (Path(run_dir) / NORMALISATION).write_text(json.dumps({"mean": list(map(float, mean)), "std": list(map(float, std))}))


def read_metrics(run_dir: str | Path) -> list[dict]:
    path = Path(run_dir) / METRICS
    return [json.loads(line) for line in path.read_text().splitlines() if line]


def load_best_weights(run_dir: str | Path) -> tuple[ExperimentConfig, Weights]:
    """The config and the weights with the lowest validation loss of a run."""
    run_dir = Path(run_dir).absolute()
    if not (run_dir / CONFIG).exists():
        raise FileNotFoundError(f"{run_dir} is not a training run directory (no {CONFIG})")
    cfg = read_config(run_dir)
    mean, std = read_normalisation(run_dir)
    like = Weights(*model.init(cfg.model, jax.random.PRNGKey(0), mean, std))
    best = Checkpoints(run_dir / BEST, keep=1)
    try:
        return cfg, best.restore(like)
    finally:
        best.close()
