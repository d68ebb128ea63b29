"""Compiled programs kept on disk (``lgc_jax.programs``): the same numbers as the jitted function, one file per
function, static arguments and shapes, loaded by a fresh process (its in-memory table emptied here), and a
damaged file compiled afresh; off, ``call`` is the plain call."""

import functools
import subprocess
import sys

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from lgc_jax import bias, programs


@functools.partial(jax.jit, static_argnames="power")
def scaled(x, scale, power: int = 1):
    return jnp.sin(x) ** power * scale


@pytest.fixture
def folder(tmp_path, monkeypatch):
    monkeypatch.setattr(programs, "_loaded", {})
    programs.enable(tmp_path)
    yield tmp_path
    programs.enable(None)


def test_a_stored_program_gives_the_jitted_numbers_and_a_fresh_process_loads_it(folder, monkeypatch):
    x = np.linspace(0.0, 1.0, 7)
    expected = scaled(x, 2.0, power=3)
    np.testing.assert_array_equal(programs.call(scaled, x, 2.0, power=3), expected)
    (build,) = folder.iterdir()
    (stored,) = build.iterdir()
    monkeypatch.setattr(programs, "_loaded", {})  # a fresh process: from the file
    np.testing.assert_array_equal(programs.call(scaled, x, 2.0, power=3), expected)
    np.testing.assert_array_equal(programs.call(scaled, x, 5.0, power=3), scaled(x, 5.0, power=3))  # a traced scalar
    assert len(list(build.iterdir())) == 1
    programs.call(scaled, x, 2.0, power=2)  # another static argument,
    programs.call(scaled, np.linspace(0.0, 1.0, 8), 2.0, power=3)  # another shape: other programs
    assert len(list(build.iterdir())) == 3
    stored.write_bytes(b"damaged")
    monkeypatch.setattr(programs, "_loaded", {})
    np.testing.assert_array_equal(programs.call(scaled, x, 2.0, power=3), expected)  # compiled afresh, stored again
    assert stored.read_bytes() != b"damaged"


def test_the_filter_through_stored_programs_is_the_filter(folder, x64):
    """The generic attitude form, the offline fit and the integration, as ``lgc-jax correct`` runs them."""
    rng = np.random.default_rng(0)
    n = 3000
    gyro, acc = rng.normal(0, 0.01, (n, 3)) + [0.01, -0.02, 0.03], rng.normal(0, 0.02, (n + 1, 3)) + [0, 0, 9.81]
    dt = np.full(n, 1 / 200)
    estimator = bias.generic_estimator(200.0, 1e-3, bias.generic_settings())
    stored = {form: estimator.rates(form, gyro, acc, dt, np.eye(3)) for form in ("attitude", "offline")}
    assert len(list(next(folder.iterdir()).iterdir())) == 2
    programs.enable(None)
    for form, rates in stored.items():
        np.testing.assert_array_equal(rates, estimator.rates(form, gyro, acc, dt, np.eye(3)))


def test_off_it_is_the_plain_call():
    assert programs._folder is None
    np.testing.assert_array_equal(programs.call(scaled, np.ones(3), 2.0), scaled(np.ones(3), 2.0))


FRESH_PROCESS = """
import sys, numpy as np
from lgc_jax import runtime
runtime.configure(devices=1, x64=True)
from lgc_jax import bias, programs
from pathlib import Path
programs.enable(Path(sys.argv[1]))
rng = np.random.default_rng(0)
gyro, acc = rng.normal(0, 0.01, (3000, 3)) + [0.01, -0.02, 0.03], rng.normal(0, 0.02, (3001, 3)) + [0, 0, 9.81]
estimator = bias.generic_estimator(200.0, 1e-3, bias.generic_settings())
np.save(sys.argv[2], estimator.rates("offline", gyro, acc, np.full(3000, 1 / 200), np.eye(3)))
"""


def test_a_fresh_process_runs_a_stored_program_that_calls_lapack(tmp_path):
    """The offline fit's program solves with LAPACK: stored by one process, loaded and run by the next (which
    lowers nothing else, and crashed before the kernels were registered first)."""
    outputs = []
    for run in range(2):
        out = tmp_path / f"rates{run}.npy"
        done = subprocess.run([sys.executable, "-c", FRESH_PROCESS, str(tmp_path / "programs"), str(out)], capture_output=True, text=True)
        assert done.returncode == 0, done.stderr[-2000:]
        outputs.append(np.load(out))
    assert len(list(next((tmp_path / "programs").iterdir()).iterdir())) == 1
    np.testing.assert_array_equal(outputs[0], outputs[1])


def test_another_build_s_programs_are_removed_when_this_one_stores(folder, monkeypatch):
    stale = folder / "0123456789abcdef"
    stale.mkdir()
    (stale / "old.pkl").write_bytes(b"from another build")
    programs.call(scaled, np.ones(4), 1.0)
    assert not stale.exists() and len(list(folder.iterdir())) == 1


def test_a_cache_that_cannot_be_written_still_runs_the_program(tmp_path, monkeypatch):
    monkeypatch.setattr(programs, "_loaded", {})
    (tmp_path / "file").write_text("not a folder")
    programs.enable(tmp_path / "file")  # no folder can be made under a file
    try:
        np.testing.assert_array_equal(programs.call(scaled, np.ones(5), 3.0), scaled(np.ones(5), 3.0))
    finally:
        programs.enable(None)


def test_a_program_xla_cannot_serialise_runs_unstored(folder, monkeypatch):
    """Some programs do not serialise (session 21's CI: the offline fit with ``jnp.nanmedian`` in it, ``UNIMPLEMENTED:
    `LessThan` is not serializable``, under pytest-xdist; not reproduced alone): such a program runs, unstored.
    Before, the error reached the caller and ``lgc-jax correct`` stopped with it."""
    from jax.experimental import serialize_executable

    def refuse(program):
        raise jax.errors.JaxRuntimeError("UNIMPLEMENTED: `LessThan` is not serializable.")

    monkeypatch.setattr(serialize_executable, "serialize", refuse)
    x = np.linspace(0.0, 1.0, 6)
    np.testing.assert_array_equal(programs.call(scaled, x, 2.0), scaled(x, 2.0))
    assert not list(folder.glob("*/*.pkl"))
