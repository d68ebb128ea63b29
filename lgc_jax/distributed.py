"""One training run over several processes (and machines) with ``jax.distributed``, and a local launcher.

Every process runs the same program; ``initialize`` joins them into one JAX runtime whose ``jax.devices()`` are
all processes' CPU devices, so ``Placement``'s one-axis mesh spans them and XLA's all-reduces (gradients,
BatchNorm's batch statistics) go between processes over gloo (TCP). ``put`` places host data on that mesh: each
process transfers only the rows its own devices hold. Process 0 writes the run files; orbax writes checkpoints
the multi-process way (every process its own shards, process 0 the metadata), into a folder all processes see.

    initialize("10.0.0.1:7777", num_processes=2, process_id=1)   # before any JAX computation
    launch_local(command, processes=2)                             # P processes on 127.0.0.1, a free port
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

DEFAULT_TIMEOUT_S = 120  # how long a process waits for the others (and the coordinator) to come up
FAILED = 2  # the launcher's exit code when a process fails


class DistributedError(RuntimeError):
    """The processes could not be joined (coordinator unreachable, port taken, inconsistent arguments)."""


def cluster_size(environ: typing.Mapping[str, str] = os.environ) -> int:
    """The process count a cluster launcher gives each of its tasks (an ``srun`` step, ``mpirun``), or 1.

    SLURM's batch script itself is one task (``SLURM_NTASKS`` there is the allocation's count, not its own)."""
    return int(environ.get("SLURM_STEP_NUM_TASKS") or environ.get("OMPI_COMM_WORLD_SIZE") or 1)


def initialize(
    coordinator: str | None = None,
    num_processes: int | None = None,
    process_id: int | None = None,
    timeout_s: int = DEFAULT_TIMEOUT_S,
) -> bool:
    """Joins this process to a multi-process run; returns False (and does nothing) for a one-process run.

    A run is multi-process when any argument is given, ``$JAX_COORDINATOR_ADDRESS`` is set or a cluster
    launcher started several tasks; what is not given ``jax.distributed`` detects (SLURM, Open MPI). Gloo
    carries the cross-process collectives on CPU. Waits at most ``timeout_s`` for the coordinator and the other
    processes, then raises ``DistributedError`` naming the address. Call after ``runtime.configure`` and before
    any JAX computation.
    """
    given = (coordinator, num_processes, process_id)
    if given == (None, None, None) and "JAX_COORDINATOR_ADDRESS" not in os.environ and cluster_size() == 1:
        return False
    import jax

    jax.config.update("jax_cpu_collectives_implementation", "gloo")
    address = coordinator or os.environ.get("JAX_COORDINATOR_ADDRESS", "the detected coordinator")
    try:
        jax.distributed.initialize(coordinator, num_processes, process_id, initialization_timeout=timeout_s)
    except (RuntimeError, ValueError, TypeError) as e:  # XlaRuntimeError is a RuntimeError
        first = str(e).strip().splitlines()[0] if str(e).strip() else type(e).__name__
        raise DistributedError(
            f"could not join the run at coordinator {address} (process {process_id} of {num_processes}) "
            f"within {timeout_s} s: {first}"
        ) from e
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


def _stop(procs: typing.Sequence[subprocess.Popen], grace_s: float = 10.0) -> None:
    for p in procs:
        if p.poll() is None:
            p.terminate()
    deadline = time.monotonic() + grace_s
    for p in procs:
        try:
            p.wait(max(0.0, deadline - time.monotonic()))
        except subprocess.TimeoutExpired:
            p.kill()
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
        if threading.current_thread() is threading.main_thread():
            signal.signal(signal.SIGTERM, lambda *_: sys.exit(FAILED))  # so that `finally` stops the processes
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
