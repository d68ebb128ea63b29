"""Shared test fixtures.

* ``x64``: runs a test with float64 enabled in JAX (``jax.enable_x64``); other tests run in
  JAX's default float32 mode.
* ``_jax_config_restored`` (every test): the commands a test runs in-process switch float64 on globally, as
  their processes need (``runtime.configure``); the flags in ``RESTORED_FLAGS`` are given back after each test,
  so that no test's mode leaks into the next (a float64 cotangent in a float32 test, once). Set
  ``LGC_JAX_REPORT_LEAKS=FILE`` to append the names of the tests that changed one.
* ``data_dir``: the folder holding the real EuRoC / TUM-VI npz files. It is ``$LGC_JAX_DATA`` when
  set, else ``../shared/data`` beside the repository. A test that needs it is skipped when it is
  absent, except under CI (``$CI`` set), where a missing data folder fails the test.

Tests that share an expensive module fixture (``SHARED_FIXTURES``: a training run, a command's output) run in
one xdist worker (``--dist loadgroup``), so that the fixture is computed once, not once per worker.

The tests keep nothing on disk outside their temporary folders: the on-disk compilation cache that the
commands turn on is a folder of this run's (``$LGC_JAX_COMPILATION_CACHE``), shared by the processes the tests
start (xdist's workers and the commands they run), and removed at the end.
"""

import os
import shutil
import tempfile
from pathlib import Path

import jax
import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
CACHE_ENV = "LGC_JAX_COMPILATION_CACHE"


def pytest_configure(config):
    if "PYTEST_XDIST_WORKER" not in os.environ:  # the controller, before it starts any worker
        config.lgc_jax_cache = tempfile.mkdtemp(prefix="lgc_jax-test-xla-")
        os.environ[CACHE_ENV] = config.lgc_jax_cache
    # Every process of the run (each worker too) shares its compiled programs, the small ones included: two
    # workers compile many of the same functions.
    jax.config.update("jax_compilation_cache_dir", os.environ[CACHE_ENV])
    jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)


# Module fixtures that train a model, run a command or score many sequences (each 5 to 60 s).
SHARED_FIXTURES = {"tiny_run", "killed_two_by_one", "fake_run", "baselines", "run_dir", "asl_dir", "one_job", "fold_runs", "models"}


def pytest_collection_modifyitems(items):
    for item in items:
        if SHARED_FIXTURES.intersection(item.fixturenames):
            item.add_marker(pytest.mark.xdist_group(item.module.__name__))


def pytest_unconfigure(config):
    if getattr(config, "lgc_jax_cache", None):
        shutil.rmtree(config.lgc_jax_cache, ignore_errors=True)


RESTORED_FLAGS = ("jax_enable_x64", "jax_compilation_cache_dir", "jax_persistent_cache_min_compile_time_secs",
                  "jax_default_matmul_precision")


@pytest.fixture(autouse=True)
def _jax_config_restored(request):
    before = {name: getattr(jax.config, name) for name in RESTORED_FLAGS}
    yield
    changed = {name: value for name, value in before.items() if getattr(jax.config, name) != value}
    for name, value in changed.items():
        jax.config.update(name, value)
    if changed and os.environ.get("LGC_JAX_REPORT_LEAKS"):
        with open(os.environ["LGC_JAX_REPORT_LEAKS"], "a") as f:
            f.write(f"{request.node.nodeid} {sorted(changed)}\n")


@pytest.fixture
def x64():
    with jax.enable_x64(True):
        yield


def real_data_dir() -> Path:
    return Path(os.environ.get("LGC_JAX_DATA") or REPO_ROOT.parent / "shared" / "data").resolve()


@pytest.fixture(scope="session")
def data_dir() -> Path:
    path = real_data_dir()
    if not (path / "euroc").is_dir() or not (path / "tumvi").is_dir():
        reason = (
            f"real EuRoC/TUM-VI data not found at {path} (set LGC_JAX_DATA, or see README 'Data')"
        )
        if os.environ.get("CI"):
            pytest.fail(reason)
        pytest.skip(reason)
    return path
