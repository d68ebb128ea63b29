"""Cross-fitting (lgc_jax.research.crossfit): the folds, their configs, and the out-of-fold output of fold runs."""

import dataclasses
import itertools
import json

import numpy as np
import pytest

from lgc_jax import config as config_lib
from lgc_jax import data, distributed, evaluate, runs
from lgc_jax.config import ExperimentConfig
from lgc_jax.research import crossfit
from tests.fixtures_runs import random_weights, write_run

EUROC_TRAIN = data.split_names("euroc", "train")
SAMPLES = 640


def test_folds_partition_the_training_sequences_one_hall_and_one_room_each():
    folds = crossfit.fold_split(EUROC_TRAIN, 3)
    assert sorted(n for fold in folds for n in fold) == sorted(EUROC_TRAIN)
    assert [sorted(n[:2] for n in fold) for fold in folds] == [["MH", "V1"], ["MH", "V2"], ["MH", "V2"]]
    for k in (1, 7):
        with pytest.raises(ValueError, match="2 <= k <= 6"):
            crossfit.fold_split(EUROC_TRAIN, k)


def test_fold_config_trains_on_the_others_only():
    cfg = crossfit.fold_config(ExperimentConfig(), ("MH_01_easy", "V1_02_medium"))
    assert cfg.data.train == ("MH_03_medium", "MH_05_difficult", "V2_01_easy", "V2_03_difficult")
    assert dataclasses.replace(cfg, data=ExperimentConfig().data) == ExperimentConfig()


@pytest.fixture(scope="module")
def fold_runs(data_dir, tmp_path_factory):
    """Two fold runs of random weights (seeds 0 and 1) for k = 2, and a short window of one sequence per fold."""
    windows = [evaluate.evaluation_window(data.load_npz(data_dir / "euroc" / f"{name}.npz", dataset="euroc").slice(0, SAMPLES))
               for name in ("MH_01_easy", "MH_03_medium")]
    root = tmp_path_factory.mktemp("folds")
    dirs = []
    for fold, held in enumerate(crossfit.fold_split(EUROC_TRAIN, 2)):
        cfg = crossfit.fold_config(ExperimentConfig(), held)
        imu = windows[fold].imu
        dirs.append(write_run(root / f"fold{fold}", cfg, random_weights(cfg.model, imu, seed=fold), imu))
    return dirs, windows


def test_out_of_fold_output_is_the_network_that_held_the_sequence_out(fold_runs):
    dirs, windows = fold_runs  # fold 0 holds MH_01 out, fold 1 MH_03
    assert crossfit.trained_on(dirs[0]) == ("MH_03_medium", "V1_02_medium", "V2_03_difficult")
    rates_of = crossfit.out_of_fold(dirs)
    for fold, window in enumerate(windows):
        cfg, weights = runs.load_best_weights(dirs[fold])
        other_cfg, other_weights = runs.load_best_weights(dirs[1 - fold])
        own = evaluate.network(cfg.model, weights)(window)
        np.testing.assert_array_equal(rates_of(window), own)
        assert np.abs(own - evaluate.network(other_cfg.model, other_weights)(window)).max() > 1e-4  # tells them apart


def test_networks_compute_each_output_once_and_share_it(fold_runs):
    """``networks``: a window's output is kept (the same array again), a slice of it (same name) is computed
    anew, and ``mean_output`` / ``out_of_fold`` built on the shared networks give the plain ones' outputs."""
    dirs, windows = fold_runs
    nets = crossfit.networks(dirs + dirs)
    assert list(nets) == dirs
    first = nets[dirs[0]](windows[0])
    assert nets[dirs[0]](windows[0]) is first
    head = evaluate.evaluation_window(windows[0].slice(0, SAMPLES // 2))
    part = nets[dirs[0]](head)
    assert len(part) < len(first)
    np.testing.assert_allclose(part[:-16], first[: len(part) - 16], atol=1e-4)  # the same network, 11 samples' look-ahead
    for window in windows:
        np.testing.assert_array_equal(crossfit.mean_output(dirs, nets)(window), crossfit.mean_output(dirs)(window))
        np.testing.assert_array_equal(crossfit.out_of_fold(dirs, nets)(window), crossfit.out_of_fold(dirs)(window))


def test_out_of_fold_refuses_a_sequence_every_run_saw(fold_runs):
    dirs, windows = fold_runs
    with pytest.raises(ValueError, match="MH_01_easy: every run"):
        crossfit.out_of_fold(dirs[1:])(windows[0])


def test_train_folds_launches_each_missing_fold_and_seed_with_its_fold_config(monkeypatch, tmp_path):
    cfg = ExperimentConfig()
    finished = crossfit.run_dir(tmp_path, "euroc", "beyond", 1, 3, 0)
    finished.mkdir(parents=True)
    (finished / runs.METRICS).write_text(json.dumps({"epoch": cfg.train.epochs, "val_loss": 0.1}) + "\n")
    launched = []

    def run_side_by_side(commands, jobs, quiet=False):  # reads each config while the temporary folder exists
        for log, command in commands.items():
            arg = dict(itertools.pairwise(command))
            launched.append((log.name, config_lib.load(ExperimentConfig, arg["--config"]).data.train, arg["--seed"], arg["--out"]))

    monkeypatch.setattr(distributed, "run_side_by_side", run_side_by_side)
    dirs = crossfit.train_folds(cfg, 3, [0, 1], tmp_path, jobs=2, full_data=True)
    assert len(dirs) == 6 and dirs[1, 0] == finished
    assert [name for name, *_ in launched] == [f"euroc-beyond-fold{f}of3-seed{s}.log" if f is not None else
                                               f"euroc-beyond-seed{s}.log" for s, f in
                                               [(0, 0), (0, 2), (0, None), (1, 0), (1, 1), (1, 2), (1, None)]]
    # seed by seed, its full-data network last, the finished run skipped
    folds = crossfit.fold_split(EUROC_TRAIN, 3)
    full = crossfit.full_data_dirs(tmp_path, "euroc", "beyond", [0, 1])
    for name, train, seed, out in launched:
        if "fold" in name:
            fold = int(name.split("fold")[1][0])
            assert set(train) == set(EUROC_TRAIN) - set(folds[fold]) and out == str(dirs[fold, int(seed)])
        else:
            assert train == cfg.data.train and out == str(full[int(seed)])


def test_full_data_models_group_seeds_in_order_with_their_own_fold_networks(tmp_path):
    dirs = {(f, s): crossfit.run_dir(tmp_path, "euroc", "beyond", f, 3, s) for f in range(3) for s in range(6)}
    full = crossfit.full_data_dirs(tmp_path, "euroc", "beyond", range(6))
    models = crossfit.full_data_models(full, dirs, group=3)
    assert list(models) == ["seeds0-2", "seeds3-5"]
    assert models["seeds3-5"].runs == (full[3], full[4], full[5])
    assert set(models["seeds3-5"].folds) == {dirs[f, s] for f in range(3) for s in (3, 4, 5)}
    single = crossfit.full_data_models(full, dirs)
    assert list(single) == [f"seed{s}" for s in range(6)] and single["seed2"].folds == tuple(dirs[f, 2] for f in range(3))
    with pytest.raises(ValueError, match="group=4"):
        crossfit.full_data_models(full, dirs, group=4)
    with pytest.raises(ValueError, match=r"seeds \[5\] have no fold networks"):
        crossfit.full_data_models(full, {key: d for key, d in dirs.items() if key[1] != 5}, group=3)


def test_fold_ensembles_are_each_seeds_fold_networks(tmp_path):
    dirs = {(f, s): crossfit.run_dir(tmp_path, "euroc", "beyond", f, 3, s) for f in range(3) for s in (0, 4)}
    models = crossfit.fold_ensembles(dirs)
    assert list(models) == ["seed0", "seed4"]
    assert models["seed4"].runs == models["seed4"].folds == tuple(dirs[f, 4] for f in range(3))
