"""One training run over several processes (and machines) with ``jax.distributed``, and a local launcher.

Every process runs the same program; ``initialize`` joins them into one JAX runtime whose ``jax.devices()`` are
all processes' CPU devices, so ``Placement``'s one-axis mesh spans them and XLA's all-reduces (gradients,
BatchNorm's batch statistics) go between processes over gloo (TCP). ``put`` places host data on that mesh: each
process transfers only the rows its own devices hold. Process 0 writes the run files; orbax writes checkpoints
the multi-process way (every process its own shards, process 0 the metadata), into a folder all processes see.

    initialize("10.0.0.1:7777", num_processes=2, process_id=1)   # before any JAX computation
    launch_local(command, processes=2)                             # P processes on 127.0.0.1, a free port
    run_side_by_side({log: command, ...}, jobs=2)                  # independent runs (seeds), J at a time
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import tempfile
import threading
import time
import typing
from concurrent import futures
from pathlib import Path

DEFAULT_TIMEOUT_S = 120  # how long a process waits for the others (and the coordinator) to come up
FAILED = 2  # the launcher's exit code when a process fails


class DistributedError(RuntimeError):
    """The processes could not be joined (coordinator unreachable, port taken, inconsistent arguments)."""


def cluster_size(environ: typing.Mapping[str, str] = os.environ) -> int:
    """The process count a cluster launcher gives each of its tasks (an ``srun`` step, ``mpirun``), or 1.

    SLURM's batch script itself is one task (``SLURM_NTASKS`` there is the allocation's count, not its own)."""
    return int(environ.get("SLURM_STEP_NUM_TASKS") or environ.get("OMPI_COMM_WORLD_SIZE") or 1)


def wait_for_coordinator(address: str, timeout_s: float, poll_s: float = 0.25) -> None:
    """Returns once ``address`` (HOST:PORT) accepts a TCP connection; ``DistributedError`` after ``timeout_s``.

    ``jax.distributed`` aborts the whole process (a C++ check, no Python exception) when it cannot reach the
    coordinator, so the processes that are not the coordinator look for it first.
    """
    host, _, port = address.rpartition(":")
    if not host or not port.isdigit():
        raise DistributedError(f"--coordinator {address!r}: expected HOST:PORT")
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            with socket.create_connection((host.strip("[]"), int(port)), timeout=min(timeout_s, 5.0)):
                return
        except OSError as e:
            if time.monotonic() >= deadline:
                raise DistributedError(
                    f"coordinator {address} not reachable within {timeout_s:g} s ({e.strerror or e}): "
                    "start process 0 there first, and check the host name and that the port is open"
                ) from None
        time.sleep(poll_s)


def initialize(
    coordinator: str | None = None,
    num_processes: int | None = None,
    process_id: int | None = None,
    timeout_s: int = DEFAULT_TIMEOUT_S,
) -> bool:
    """Joins this process to a multi-process run; returns False (and does nothing) for a one-process run.

    A run is multi-process when any argument is given, ``$JAX_COORDINATOR_ADDRESS`` is set or a cluster
    launcher started several tasks; what is not given ``jax.distributed`` detects (SLURM, Open MPI). Gloo
    carries the cross-process collectives on CPU. Waits at most ``timeout_s`` for the coordinator and as long
    again for the other processes. Call after ``runtime.configure`` and before any JAX computation.
    """
    given = (coordinator, num_processes, process_id)
    if given == (None, None, None) and "JAX_COORDINATOR_ADDRESS" not in os.environ and cluster_size() == 1:
        return False
    import jax

    address = coordinator or os.environ.get("JAX_COORDINATOR_ADDRESS")
    if address and process_id:  # process 0 serves the coordinator itself
        wait_for_coordinator(address, timeout_s)
    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    # Named before the wait: if a process never comes, jax.distributed aborts with a bare DEADLINE_EXCEEDED.
    who = "this process" if process_id is None else f"process {process_id} of {num_processes}"
    print(f"{who}: joining the run at {address or 'the coordinator the cluster names'}", file=sys.stderr)
    try:
        jax.distributed.initialize(coordinator, num_processes, process_id, initialization_timeout=timeout_s)
    except (RuntimeError, ValueError, TypeError) as e:  # arguments that do not fit; XlaRuntimeError is a RuntimeError
        raise DistributedError(f"could not join the run at {address}: {str(e).strip() or type(e).__name__}") from e
    return True


def is_primary() -> bool:
    """True in the process that writes the run files and the progress line (process 0)."""
    import jax

    return jax.process_index() == 0


def barrier(name: str) -> None:
    """Waits until every process has got here (nothing in a one-process run); ``name`` must match on all."""
    import jax
    from jax.experimental import multihost_utils

    if jax.process_count() > 1:
        multihost_utils.sync_global_devices(name)


def _local_rows(x, sharding):
    """The rows of host array ``x`` that this process's devices hold under ``sharding`` (which splits at most
    the first axis), in the order ``jax.make_array_from_process_local_data`` expects: by position."""
    import numpy as np

    x = np.asarray(x)
    if x.ndim == 0:
        return x
    spans = {index[0].indices(len(x)) for index in sharding.addressable_devices_indices_map(x.shape).values()}
    return np.concatenate([x[slice(*span)] for span in sorted(spans)])


def put(tree, sharding):
    """``tree`` (the same host values on every process) as global arrays placed by ``sharding``.

    Each process hands over only its own devices' rows (``jax.make_array_from_process_local_data``): a batch
    split over the windows is fed by each process for its windows; a replicated array by each in full.
    """
    import jax

    return jax.tree.map(lambda x: jax.make_array_from_process_local_data(sharding, _local_rows(x, sharding), x.shape), tree)


# --- the local launcher --------------------------------------------------------------------------------------


def free_port() -> int:
    """A TCP port free on the loopback interface now (the OS picks it)."""
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def train_command(*args: str) -> list[str]:
    """The command line of one training process with this Python: ``lgc-jax train ARGS``."""
    return [sys.executable, "-m", "lgc_jax.cli", "train", *args]


def process_flags(coordinator: str, processes: int, process_id: int) -> list[str]:
    return ["--coordinator", coordinator, "--num-processes", str(processes), "--process-id", str(process_id)]


def without_option(argv: typing.Sequence[str], option: str) -> list[str]:
    """``argv`` less ``option VALUE`` / ``option=VALUE`` (how a launcher keeps the rest of its command line)."""
    out, skip = [], False
    for arg in argv:
        if skip:
            skip = False
        elif arg == option:
            skip = True
        elif not arg.startswith(option + "="):
            out.append(arg)
    return out


def _stop(procs: typing.Sequence[subprocess.Popen]) -> None:
    # SIGKILL: jax.distributed takes SIGTERM as a preemption notice and keeps running. A killed run resumes
    # from its last checkpoint (orbax renames a checkpoint into place only once it is complete).
    for p in procs:
        if p.poll() is None:
            p.kill()
    for p in procs:
        p.wait()


def _tail(path: str, lines: int = 20) -> str:
    with open(path, errors="replace") as f:
        return "".join(f.readlines()[-lines:])


def launch_local(command: typing.Sequence[str], processes: int, poll_s: float = 0.2) -> int:
    """Runs ``command`` as ``processes`` processes of one run on 127.0.0.1; returns the exit code.

    Process 0's output goes to this terminal, the others' to temporary files. When a process fails the others
    are stopped and its error is printed (the last lines of its output); the exit code is then 2.
    """
    coordinator = f"127.0.0.1:{free_port()}"
    with tempfile.TemporaryDirectory(prefix="lgc_jax_launch") as tmp:
        logs = [os.path.join(tmp, f"process{i}.log") for i in range(processes)]
        procs = []
        in_main = threading.current_thread() is threading.main_thread()  # where signal handlers can be set
        previous = signal.signal(signal.SIGTERM, lambda *_: sys.exit(FAILED)) if in_main else None  # runs `finally`
        try:
            for i in range(processes):
                command_i = [*command, *process_flags(coordinator, processes, i)]
                if i == 0:
                    procs.append(subprocess.Popen(command_i))
                    continue
                with open(logs[i], "w") as out:
                    procs.append(subprocess.Popen(command_i, stdout=out, stderr=subprocess.STDOUT))
            while True:
                codes = [p.poll() for p in procs]
                failed = next((i for i, c in enumerate(codes) if c not in (None, 0)), None)
                if failed is not None:
                    _stop(procs)
                    detail = "" if failed == 0 else f":\n{_tail(logs[failed])}"
                    print(f"error: process {failed} of {processes} exited with code {codes[failed]}{detail}", file=sys.stderr)
                    return FAILED
                if all(c == 0 for c in codes):
                    return 0
                time.sleep(poll_s)
        finally:
            _stop(procs)  # also on Ctrl-C or SIGTERM of the launcher
            if in_main:
                signal.signal(signal.SIGTERM, previous)


def run_side_by_side(commands: typing.Mapping[Path, typing.Sequence[str]], jobs: int, quiet: bool = False) -> None:
    """Runs each command with its output appended to its log file (the key), ``jobs`` at a time; waits for all.

    RuntimeError naming the logs of the commands that failed (the others still run to their end).
    """

    def run(log: Path) -> int:
        log.parent.mkdir(parents=True, exist_ok=True)
        if not quiet:
            print(f"started: {' '.join(commands[log][1:])} (output in {log})", flush=True)
        with log.open("a") as out:
            return subprocess.run(commands[log], stdout=out, stderr=subprocess.STDOUT).returncode

    with futures.ThreadPoolExecutor(jobs) as pool:
        codes = dict(zip(commands, pool.map(run, commands)))
    failed = [f"{log} (exit code {code})" for log, code in codes.items() if code]
    if failed:
        raise RuntimeError(f"{len(failed)} of {len(codes)} runs failed; see {', '.join(failed)}")
