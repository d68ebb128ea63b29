"""The experiment schema: frozen, typed configuration of a training run, loaded from YAML (``lgc_jax.schema``)."""

from __future__ import annotations

import dataclasses

from lgc_jax.losses import LossConfig
from lgc_jax.model import ModelConfig
from lgc_jax.schema import ConfigError, check_choice, dump, from_dict, load, merge, parse_setting, to_dict

__all__ = ["ConfigError", "dump", "from_dict", "load", "merge", "parse_setting", "to_dict"]


# --- The experiment schema (one YAML file per dataset: experiments/configs/*.yaml) -------------------------


@dataclasses.dataclass(frozen=True)
class DataConfig:
    """Which sequences, and how they are cut (SPEC.md section 4)."""

    dataset: str = "euroc"  # a shipped dataset (lgc_jax/datasets/<name>/dataset.yaml) or a dataset folder's path
    train: tuple[str, ...] = ()  # empty: the paper's training split from the registry
    test: tuple[str, ...] = ()  # empty: the paper's test split
    window: int = 16_000  # samples per training window
    max_offset: int = 32  # windows start at a random offset in [0, max_offset)
    val_start: int = 16_032  # validation: from this sample to the end of each training sequence
    windows_per_sequence: int = 1  # windows drawn from each training sequence per batch, each at its own offset


@dataclasses.dataclass(frozen=True)
class AugmentConfig:
    """Noise and bias added to the raw inputs every epoch (SPEC.md section 4)."""

    gyro_noise_std: float = 8e-5
    acc_noise_std: float = 1e-3
    bias_max: float = 1e-3


@dataclasses.dataclass(frozen=True)
class OptimConfig:
    """Adam with L2 weight decay added to the gradient, cosine annealing with warm restarts."""

    lr: float = 8e-4
    weight_decay: float = 1e-3
    # eta_min of the cosine: the reference sets it above the base rate (1e-3 > 8e-4), so the rate only moves
    # between 8e-4 and 1e-3. Kept for faithfulness; set it below `lr` for a real annealing.
    lr_floor: float = 1e-3
    restart_period: int = 600  # epochs of the first cosine period
    period_mult: int = 2  # each period is this many times longer than the previous
    # "all": L2 on every weight (the reference). "no_bn_inputs": not on the kernels that feed a BatchNorm,
    # whose scale the loss cannot see (L2 shrinks them until the running statistics collapse, issue #12).
    decay_mask: str = "all"
    ema_decay: float = 0.0  # > 0: validate and keep an exponential moving average of the weights

    def __post_init__(self):
        check_choice("decay_mask", self.decay_mask, ("all", "no_bn_inputs"))
        if not 0.0 <= self.ema_decay < 1.0:
            raise ValueError(f"ema_decay must be in [0, 1), got {self.ema_decay}")


@dataclasses.dataclass(frozen=True)
class TrainConfig:
    epochs: int = 4000  # one epoch = one batch of one window per training sequence = one step
    seed: int = 0
    val_every: int = 600  # validate (and keep the best weights) every this many epochs, and at the end
    checkpoint_every: int = 200  # periodic checkpoints of the whole state (also at every validation)
    log_every: int = 10  # terminal progress line every this many epochs
    # The validation figure that chooses the kept weights: "loss" (the training loss, the paper's),
    # "aoe" (AOE of the integrated validation segments, deg) or "aoe_debiased" (the same after removing each
    # segment's best constant bias: what the network adds when a bias estimator follows it).
    select_on: str = "loss"

    def __post_init__(self):
        check_choice("select_on", self.select_on, ("loss", "aoe", "aoe_debiased"))


@dataclasses.dataclass(frozen=True)
class ExperimentConfig:
    """Everything a training run needs; ``experiments/configs/{euroc,tumvi}.yaml`` give the paper's values."""

    data: DataConfig = DataConfig()
    model: ModelConfig = ModelConfig()
    loss: LossConfig = LossConfig()
    augment: AugmentConfig = AugmentConfig()
    optim: OptimConfig = OptimConfig()
    train: TrainConfig = TrainConfig()
