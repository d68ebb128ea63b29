"""Frozen dataclasses from plain data (YAML): unknown or mistyped keys are errors naming the file and field.

``from_dict(cls, mapping)`` builds any (nested) frozen dataclass: nested dataclasses from mappings, tuples from
lists, ``dict[str, X]`` from mappings, and numbers checked against the field's type. ``load(cls, path)`` reads
YAML. The experiment schema (``lgc_jax.config``) and the dataset folder (``lgc_jax.data.folder``) use it.
"""

from __future__ import annotations

import dataclasses
import types
import typing
from pathlib import Path

import yaml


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
    if origin is dict:
        if not isinstance(value, dict):
            raise ConfigError(f"{where}: expected a mapping, got {value!r}")
        key_hint, value_hint = typing.get_args(hint)
        return {_coerce(key_hint, k, f"{where}"): _coerce(value_hint, v, f"{where}.{k}") for k, v in value.items()}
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


def check_choice(field: str, value: str, choices: tuple[str, ...]) -> None:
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
    """``config`` as YAML at ``path`` (its folder made), ``header`` (its provenance) as comment lines above it.
    A config that would not load back (a value of the wrong type, e.g. None for a string) is a ConfigError
    naming the field, and nothing is written: a run fails at its start, not when it is read."""
    plain = to_dict(config)
    from_dict(type(config), plain, where=f"{path} (not written)")
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    comments = "".join(f"# {line}\n" for line in header.splitlines())
    Path(path).write_text(comments + yaml.safe_dump(plain, sort_keys=False))
