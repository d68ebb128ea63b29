"""Shared test fixtures.

* ``x64``: runs a test with float64 enabled in JAX (``jax.enable_x64``); other tests run in
  JAX's default float32 mode.
* ``data_dir``: the folder holding the real EuRoC / TUM-VI npz files. It is ``$LGC_JAX_DATA`` when
  set, else ``../shared/data`` beside the repository. A test that needs it is skipped when it is
  absent, except under CI (``$CI`` set), where a missing data folder fails the test.

The tests keep nothing on disk outside their temporary folders: the on-disk compilation cache that
the training command turns on is off here (``$LGC_JAX_COMPILATION_CACHE`` empty).
"""

import os
from pathlib import Path

import jax
import pytest

REPO_ROOT = Path(__file__).resolve().parents[1]
os.environ["LGC_JAX_COMPILATION_CACHE"] = ""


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
