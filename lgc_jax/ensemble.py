"""A seed ensemble: the mean corrected rate of K networks of one architecture (issue #12), loadable like one.

    ens = ensemble.load(["runs/euroc-beyond-seed0", "runs/euroc-beyond-seed1", "euroc-faithful"])  # runs or shipped names
    rates_Tx3 = ensemble.rates(ens, imu_Tx6)

Averaging the outputs (not the weights: BatchNorm statistics do not average) costs K forward passes.
"""

from __future__ import annotations

import typing
from pathlib import Path

import jax.numpy as jnp
import numpy as np

from lgc_jax import model, pretrained, runs, stream
from lgc_jax.runs import Weights


class Ensemble(typing.NamedTuple):
    config: model.ModelConfig
    members: tuple[Weights, ...]


def load_one(spec: str | Path):
    """(ExperimentConfig, Weights) of a training run directory (its best weights) or of shipped weights."""
    if Path(spec).is_dir():
        return runs.load_best_weights(spec)
    cfg, weights, _ = pretrained.load(str(spec))
    return cfg, weights


def load(specs: typing.Sequence[str | Path]) -> Ensemble:
    """Each spec a training run directory (its best weights) or the name of shipped weights; all members must
    share one model configuration."""
    loaded = [(cfg.model, weights) for cfg, weights in map(load_one, specs)]
    configs = {cfg for cfg, _ in loaded}
    if not loaded or len(configs) > 1:
        raise ValueError(f"an ensemble needs members of one model configuration; got {len(configs)} from {list(specs)}")
    return Ensemble(loaded[0][0], tuple(w for _, w in loaded))


def rates(ens: Ensemble, imu_Tx6) -> np.ndarray:
    """``[T, 3]`` the members' mean corrected rate (rad/s) of one whole log, eval mode."""
    outputs = [stream.batch_rates(ens.config, w.params, w.model_state, imu_Tx6) for w in ens.members]
    return np.asarray(jnp.mean(jnp.stack(outputs), axis=0), np.float64)
