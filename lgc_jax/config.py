"""Frozen, typed configuration loaded from YAML; unknown or mistyped keys are errors naming the field.

``from_dict(cls, mapping)`` builds any (nested) frozen dataclass from plain data: nested dataclasses from
mappings, tuples from lists, and numbers checked against the field's type. ``load(cls, path)`` reads YAML.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from pathlib import Path

import yaml

from lgc_jax.losses import LossConfig
from lgc_jax.model import ModelConfig


class ConfigError(ValueError):
    """A configuration value or key that does not fit the schema; the message names file and field."""


def from_dict(cls, mapping, where: str = "config"):
    """``cls(**mapping)`` recursively, rejecting keys that ``cls`` does not declare."""
    if not isinstance(mapping, dict):
        raise ConfigError(f"{where}: expected a mapping, got {type(mapping).__name__}")
    fields = {f.name: f for f in dataclasses.fields(cls)}
    unknown = sorted(set(mapping) - set(fields))
    if unknown:
        raise ConfigError(f"{where}: unknown key(s) {unknown}; allowed: {sorted(fields)}")
    hints = typing.get_type_hints(cls)
    values = {name: _coerce(hints[name], value, f"{where}.{name}") for name, value in mapping.items()}
    try:
        return cls(**values)
    except ValueError as e:  # a dataclass's own check (__post_init__): say where
        raise ConfigError(f"{where}: {e}") from None


def _coerce(hint, value, where: str):
    origin = typing.get_origin(hint)
    if dataclasses.is_dataclass(hint):
        return from_dict(hint, value, where)
    if origin in (typing.Union, types.UnionType):
        options = typing.get_args(hint)
        if value is None and type(None) in options:
            return None
        errors = []
        for option in (o for o in options if o is not type(None)):
            try:
                return _coerce(option, value, where)
            except ConfigError as e:
                errors.append(str(e))
        raise ConfigError("; ".join(errors))
    if origin is tuple:
        if not isinstance(value, (list, tuple)):
            raise ConfigError(f"{where}: expected a list, got {value!r}")
        args = typing.get_args(hint)
        if len(args) == 2 and args[1] is Ellipsis:
            return tuple(_coerce(args[0], v, f"{where}[{i}]") for i, v in enumerate(value))
        if len(args) != len(value):
            raise ConfigError(f"{where}: expected {len(args)} values, got {len(value)}")
        return tuple(_coerce(a, v, f"{where}[{i}]") for i, (a, v) in enumerate(zip(args, value)))
    if hint is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ConfigError(f"{where}: expected a number, got {value!r}")
        return float(value)
    if hint is int:
        if isinstance(value, bool) or not isinstance(value, int):
            raise ConfigError(f"{where}: expected an integer, got {value!r}")
        return value
    if hint is bool:
        if not isinstance(value, bool):
            raise ConfigError(f"{where}: expected true or false, got {value!r}")
        return value
    if hint is str:
        if not isinstance(value, str):
            raise ConfigError(f"{where}: expected a string, got {value!r}")
        return value
    raise ConfigError(f"{where}: unsupported field type {hint!r}")


def _check_choice(field: str, value: str, choices: tuple[str, ...]) -> None:
    if value not in choices:
        raise ValueError(f"{field} must be one of {choices}, got {value!r}")


def load(cls, path: str | Path, overrides: dict | None = None):
    """Reads YAML at ``path`` into ``cls``; ``overrides`` (nested dicts) replace values before checking."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except FileNotFoundError:
        raise FileNotFoundError(f"config file not found: {path}") from None
    except yaml.YAMLError as e:
        raise ConfigError(f"{path}: not valid YAML: {e}") from None
    data = merge(data, overrides or {})
    return from_dict(cls, data, where=str(path))


def parse_setting(text: str) -> dict:
    """``"section.key=value"`` (value in YAML syntax) -> ``{"section": {"key": value}}``; ConfigError otherwise."""
    path, sep, value = text.partition("=")
    keys = path.strip().split(".")
    if not sep or not all(keys):
        raise ConfigError(f"--set {text!r}: expected SECTION.KEY=VALUE")
    try:
        parsed = yaml.safe_load(value)
    except yaml.YAMLError as e:
        raise ConfigError(f"--set {text!r}: the value is not YAML: {e}") from None
    for key in reversed(keys):
        parsed = {key: parsed}
    return parsed


def merge(base: dict, overrides: dict) -> dict:
    merged = dict(base)
    for key, value in overrides.items():
        if isinstance(value, dict) and isinstance(merged.get(key), dict):
            merged[key] = merge(merged[key], value)
        else:
            merged[key] = value
    return merged


def to_dict(config) -> dict:
    """Plain data (lists for tuples) ready for ``yaml.safe_dump``; ``from_dict`` reads it back."""

    def plain(v):
        if isinstance(v, tuple):
            return [plain(x) for x in v]
        if isinstance(v, dict):
            return {k: plain(x) for k, x in v.items()}
        return v

    return plain(dataclasses.asdict(config))


def dump(config, path: str | Path, header: str = "") -> None:
    """``config`` as YAML at ``path`` (its folder made), ``header`` (its provenance) as comment lines above it."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    comments = "".join(f"# {line}\n" for line in header.splitlines())
    Path(path).write_text(comments + yaml.safe_dump(to_dict(config), sort_keys=False))


# --- The experiment schema (one YAML file per dataset: experiments/configs/*.yaml) -------------------------


@dataclasses.dataclass(frozen=True)
class DataConfig:
    """Which sequences, and how they are cut (SPEC.md section 4)."""

    dataset: str = "euroc"  # "euroc" | "tumvi": the registry in lgc_jax/data/datasets.yaml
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
        _check_choice("decay_mask", self.decay_mask, ("all", "no_bn_inputs"))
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
        _check_choice("select_on", self.select_on, ("loss", "aoe", "aoe_debiased"))


@dataclasses.dataclass(frozen=True)
class ExperimentConfig:
    """Everything a training run needs; ``experiments/configs/{euroc,tumvi}.yaml`` give the paper's values."""

    data: DataConfig = DataConfig()
    model: ModelConfig = ModelConfig()
    loss: LossConfig = LossConfig()
    augment: AugmentConfig = AugmentConfig()
    optim: OptimConfig = OptimConfig()
    train: TrainConfig = TrainConfig()
