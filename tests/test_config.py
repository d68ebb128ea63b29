"""YAML configuration: the shipped configs load, unknown or mistyped keys are errors naming the field."""

from pathlib import Path

import pytest

from lgc_jax import config

CONFIGS = Path(__file__).resolve().parents[1] / "experiments" / "configs"


def test_shipped_configs_hold_the_papers_settings():
    euroc = config.load(config.ExperimentConfig, CONFIGS / "euroc.yaml")
    tumvi = config.load(config.ExperimentConfig, CONFIGS / "tumvi.yaml")
    assert (euroc.optim.lr, euroc.optim.weight_decay, euroc.train.epochs) == (8e-4, 1e-3, 4000)
    assert (tumvi.optim.lr, tumvi.optim.weight_decay, tumvi.train.epochs) == (1e-3, 1e-2, 2000)
    assert euroc.model.gyro_std_deg == (1.0, 2.0, 5.0) and tumvi.model.gyro_std_deg == (0.2, 0.2, 0.2)
    assert euroc.optim.lr_floor == 1e-3 and euroc.optim.restart_period == 600
    assert euroc.data.window == 16000 and euroc.data.val_start == 16032
    # Frozen and hashable: usable as a jit static argument.
    hash(euroc)
    with pytest.raises(AttributeError):
        euroc.train.epochs = 1


def test_round_trip_through_yaml(tmp_path):
    cfg = config.load(config.ExperimentConfig, CONFIGS / "euroc.yaml", {"train": {"epochs": 7}})
    config.dump(cfg, tmp_path / "c.yaml")
    assert config.load(config.ExperimentConfig, tmp_path / "c.yaml") == cfg


def test_a_config_that_would_not_load_back_is_not_written(tmp_path):
    """None where the field is a string (unset is ""): written, it would fail only when a run is read back."""
    import dataclasses

    cfg = config.ExperimentConfig()
    bad = dataclasses.replace(cfg, loss=dataclasses.replace(cfg.loss, through_filter=None))
    with pytest.raises(config.ConfigError, match=r"c.yaml \(not written\).loss.through_filter: expected a string"):
        config.dump(bad, tmp_path / "c.yaml")
    assert not (tmp_path / "c.yaml").exists()


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("train:\n  epoch: 5\n", r"c.yaml.train: unknown key\(s\) \['epoch'\]"),
        ("optimiser: {}\n", r"unknown key\(s\) \['optimiser'\]"),
        ("train:\n  epochs: many\n", r"c.yaml.train.epochs: expected an integer"),
        ("optim:\n  lr: true\n", r"c.yaml.optim.lr: expected a number"),
        ("model:\n  gyro_std_deg: [1, 2]\n", r"c.yaml.model.gyro_std_deg: expected 3 values"),
        ("train: [1, 2]\n", r"c.yaml.train: expected a mapping"),
        ("train: {epochs: [}\n", r"not valid YAML"),
    ],
)
def test_bad_configs_name_the_field(tmp_path, text, message):
    path = tmp_path / "c.yaml"
    path.write_text(text)
    with pytest.raises(config.ConfigError, match=message):
        config.load(config.ExperimentConfig, path)


def test_missing_file(tmp_path):
    with pytest.raises(FileNotFoundError, match="nope.yaml"):
        config.load(config.ExperimentConfig, tmp_path / "nope.yaml")


def test_set_overrides_one_value_and_names_a_bad_one(tmp_path):
    from lgc_jax import cli

    assert config.parse_setting("loss.long_horizons=[256, 1024]") == {"loss": {"long_horizons": [256, 1024]}}
    merged = config.merge({"loss": {"debias": True, "block": 16}}, config.parse_setting("loss.debias=false"))
    assert merged == {"loss": {"debias": False, "block": 16}}
    with pytest.raises(config.ConfigError, match="SECTION.KEY=VALUE"):
        config.parse_setting("debias")
    # Through the command line: an unknown key is refused before anything is trained.
    assert cli.main(["train", "euroc", "--recipe", "beyond", "--set", "loss.debiass=false", "--out", str(tmp_path / "r")]) == 2
    assert not (tmp_path / "r").exists()
