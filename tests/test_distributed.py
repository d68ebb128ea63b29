"""Multi-process training (jax.distributed on 127.0.0.1): a 2 processes x 1 device run killed and resumed by 1
process x 2 devices ends bitwise as the uninterrupted 1 x 2 run, so 2 x 1 and 1 x 2 run the same partitioned
program and the resume is exact (1 x 2 against 1 x 1: test_train.py's one-step test); process 0 alone writes the
run files; bad input fails fast. Every run is an ``lgc-jax train`` subprocess with a timeout; the launcher stops
its processes."""

import dataclasses
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import jax
import numpy as np
import pytest

from lgc_jax import config as config_lib
from lgc_jax import distributed, runs, train
from lgc_jax.checkpoint import Checkpoints
from lgc_jax.config import TrainConfig
from tests.test_train import TINY

REPO = Path(__file__).resolve().parents[1]
# TINY's data and steps: the 1 x 2 program is the one test_train.py's one-step test compiles for two devices.
THREE = dataclasses.replace(TINY, train=TrainConfig(epochs=3, seed=3, val_every=2, checkpoint_every=1, log_every=1))
LONG = dataclasses.replace(THREE, train=TrainConfig(epochs=24, seed=3, val_every=12, checkpoint_every=6, log_every=5))
TIMEOUT_S = 300


@pytest.fixture(scope="module")
def cli(tmp_path_factory, data_dir):
    """``cli(cfg, out, *args, check=True)``: ``lgc-jax train euroc`` with ``cfg`` into ``out``, as a subprocess.

    The runs share the test run's compilation cache (conftest.py): the same programs are compiled once."""
    tmp = tmp_path_factory.mktemp("distributed")
    env = dict(os.environ, PYTHONPATH=str(REPO))

    def command(cfg, out, *args):
        config = tmp / f"{cfg.train.epochs}.yaml"
        config_lib.dump(cfg, config)
        return distributed.train_command("euroc", "--config", str(config), "--data-dir", str(data_dir), "--out", str(out), *args)

    def run(cfg, out, *args, check=True, popen=False):
        if popen:
            return subprocess.Popen(command(cfg, out, *args), env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        proc = subprocess.run(command(cfg, out, *args), env=env, capture_output=True, text=True, timeout=TIMEOUT_S)
        assert not check or proc.returncode == 0, proc.stderr
        return proc

    return run


def final_state(run_dir: Path) -> train.TrainState:
    cfg = runs.read_config(run_dir)
    checkpoints = Checkpoints(run_dir / runs.CHECKPOINTS)
    try:
        return checkpoints.restore(train.init_state(cfg, *runs.read_normalisation(run_dir)))
    finally:
        checkpoints.close()


@dataclasses.dataclass(frozen=True)
class Killed:
    run_dir: Path
    stderr: str
    stopped_at: int  # the latest checkpoint when it stopped
    files: list  # the run folder's entries, and its metrics, as the killed run left them
    metrics: list


@pytest.fixture(scope="module")
def killed_two_by_one(cli, tmp_path_factory):
    """The 24-epoch run as 2 processes x 1 device, killed (SIGTERM to the launcher) after checkpoint 6."""
    run_dir = tmp_path_factory.mktemp("layouts") / "2x1"
    launcher = cli(LONG, run_dir, "--local-processes", "2", popen=True)
    deadline = time.monotonic() + TIMEOUT_S
    checkpoints = run_dir / runs.CHECKPOINTS
    while not (checkpoints.is_dir() and any(p.name.isdigit() and int(p.name) >= 6 for p in checkpoints.iterdir())):
        assert launcher.poll() is None and time.monotonic() < deadline, launcher.communicate()
        time.sleep(0.05)
    launcher.send_signal(signal.SIGTERM)
    _, stderr = launcher.communicate(timeout=60)
    assert launcher.returncode == distributed.FAILED, stderr
    stopped_at = Checkpoints(checkpoints).latest_step()
    return Killed(run_dir, stderr, stopped_at, sorted(p.name for p in run_dir.iterdir()), runs.read_metrics(run_dir))


def test_process_0_alone_writes_the_run_files(killed_two_by_one):
    killed = killed_two_by_one
    assert 6 <= killed.stopped_at < LONG.train.epochs  # killed in the middle
    info = json.loads((killed.run_dir / runs.RUN_INFO).read_text())
    assert info["processes"] == 2 and info["devices"] == 2
    trained = [m["epoch"] for m in killed.metrics if "loss" in m]
    assert trained == list(range(1, len(trained) + 1)) and len(trained) >= killed.stopped_at  # one writer: each epoch once
    assert [m["epoch"] for m in killed.metrics if "val_loss" in m] == [e for e in (0, 12, 24) if e <= trained[-1]]
    assert runs.read_config(killed.run_dir) == LONG
    # The launcher shows process 0's output alone: one progress line every 5 epochs.
    assert killed.stderr.count("epoch     5/24") == 1 and "process 1 of 2" not in killed.stderr
    assert killed.files == sorted([runs.CONFIG, runs.RUN_INFO, runs.NORMALISATION, runs.IDENTITY, runs.METRICS, runs.CHECKPOINTS, runs.BEST])


def test_killed_two_process_run_resumes_with_one_process_with_two_devices(cli, killed_two_by_one, tmp_path):
    """Resumed by 1 process x 2 devices: the final state, best weights and metrics of the uninterrupted 1 x 2
    run, bitwise (one process with one device reduces in another order:
    ``test_train.py::test_one_step_on_one_and_two_devices_agree`` bounds that)."""
    reference = tmp_path / "1x2"
    cli(LONG, reference, "--devices", "2")
    run_dir = killed_two_by_one.run_dir
    cli(LONG, run_dir, "--devices", "2", "--resume")
    resumed = final_state(run_dir)
    assert int(resumed.epoch) == 24
    jax.tree.map(np.testing.assert_array_equal, resumed, final_state(reference))
    _, weights = runs.load_best_weights(run_dir)
    _, ref_weights = runs.load_best_weights(reference)
    jax.tree.map(np.testing.assert_array_equal, weights, ref_weights)
    losses = [(m["epoch"], m["loss"]) for m in runs.read_metrics(run_dir) if "loss" in m]
    assert losses == [(m["epoch"], m["loss"]) for m in runs.read_metrics(reference) if "loss" in m]


def test_unreachable_coordinator_fails_within_the_bound(cli, tmp_path):
    address = f"127.0.0.1:{distributed.free_port()}"  # nothing listens there
    start = time.monotonic()
    flags = distributed.process_flags(address, 2, 1)
    proc = cli(THREE, tmp_path / "run", *flags, "--coordinator-timeout", "3", check=False)
    assert proc.returncode == 2
    assert time.monotonic() - start < 60
    assert f"coordinator {address} not reachable within 3 s" in proc.stderr
    assert not (tmp_path / "run").exists()


def test_windows_that_do_not_split_over_all_devices_are_refused_before_training(cli, tmp_path):
    proc = cli(THREE, tmp_path / "run", "--local-processes", "2", "--devices", "2", check=False)
    assert proc.returncode == distributed.FAILED
    assert "2 windows a batch cannot be split evenly over 4 devices (2 processes x 2)" in proc.stderr
    assert not (tmp_path / "run" / runs.METRICS).exists()


def test_launcher_keeps_the_command_line_but_its_own_option():
    argv = ["--epochs", "3", "--local-processes", "2", "--devices=2", "--local-processes=4", "--resume"]
    assert distributed.without_option(argv, "--local-processes") == ["--epochs", "3", "--devices=2", "--resume"]


@pytest.mark.parametrize(
    "environ, size",
    [({}, 1), ({"SLURM_STEP_NUM_TASKS": "4", "SLURM_NTASKS": "4"}, 4), ({"SLURM_NTASKS": "4"}, 1),
     ({"OMPI_COMM_WORLD_SIZE": "3"}, 3)],
)  # fmt: skip
def test_cluster_size_from_the_launchers_environment(environ, size):
    """An ``srun`` step's tasks are a multi-process run; the batch script of a 4-task allocation is not."""
    assert distributed.cluster_size(environ) == size


def test_launcher_reports_the_failed_process_and_stops_the_others(capsys):
    code = "import sys, time; i = int(sys.argv[sys.argv.index('--process-id') + 1]); time.sleep(60 * (i == 0)); print('bad input'); sys.exit(i)"
    start = time.monotonic()
    assert distributed.launch_local([sys.executable, "-c", code], 2) == distributed.FAILED
    assert time.monotonic() - start < 30  # process 0 was stopped, not waited for
    err = capsys.readouterr().err
    assert "process 1 of 2 exited with code 1" in err and "bad input" in err
