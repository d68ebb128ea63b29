"""Compiled programs kept on disk whole, so that a fresh process skips tracing and lowering them.

JAX's persistent compilation cache skips XLA's compile, but a fresh process still traces and lowers each
function to find its entry: 0.66 s of the generic filter's block scan in every ``lgc-jax correct`` (a 4-s call;
docs/performance.md). ``call(fn, *args)`` runs a jitted ``fn`` through an executable stored under ``enable``'s
folder, keyed by the function, its static arguments and the arguments' tree and shapes, in a subfolder of
JAX's version and this package's source (another build's removed), and loaded once per process (0.19 s from
disk). Off until ``enable`` (``lgc-jax correct`` turns it on): elsewhere ``call`` is ``fn(*args)``. A program calling LAPACK (the offline fit's solves) is
loaded after JAX has registered those kernels, which it does at its first lowering of one (without, the call
crashes the process); one calling any other kernel is not stored.

    programs.enable(Path("~/.cache/lgc_jax/programs").expanduser())
    out = programs.call(jitted_fn, x, y, steer="attitude")   # static arguments by keyword
"""

from __future__ import annotations

import functools
import hashlib
import os
import pickle
import re
import shutil
import tempfile
from pathlib import Path

import jax
import jax.numpy as jnp
import numpy as np

_folder: Path | None = None
_loaded: dict[str, object] = {}  # key -> the executable, this process's


def enable(folder: Path | None) -> None:
    """Keeps compiled programs in ``folder`` (created when needed); None turns it off."""
    global _folder
    _folder = None if folder is None else Path(folder)


@functools.lru_cache(maxsize=1)
def _source_digest() -> str:
    """The package's Python source: a program compiled from other code is never loaded."""
    digest = hashlib.sha256(jax.__version__.encode())
    for path in sorted(Path(__file__).resolve().parent.rglob("*.py")):
        digest.update(path.read_bytes())
    return digest.hexdigest()


def _key(fn, args, static: dict) -> str:
    leaves, tree = jax.tree.flatten(args)
    dtype = lambda x: np.dtype(x.dtype) if hasattr(x, "dtype") else np.result_type(x)
    shapes = [(np.shape(x), dtype(x).str, isinstance(x, (bool, int, float))) for x in leaves]
    text = repr((getattr(fn, "__qualname__", repr(fn)), sorted(static.items()), str(tree), shapes))
    return hashlib.sha256(text.encode()).hexdigest()


def _store(path: Path, payload: bytes) -> None:
    """Writes ``payload`` at ``path`` whole or not at all. The first program of a build (its folder, named by
    ``_source_digest``) removes another build's, so that upgrades do not pile up programs no code can load."""
    if not path.parent.is_dir():
        for stale in _folder.glob("*/"):
            shutil.rmtree(stale, ignore_errors=True)
        path.parent.mkdir(parents=True, exist_ok=True)
    with tempfile.NamedTemporaryFile(dir=path.parent, delete=False) as tmp:
        tmp.write(payload)
    os.replace(tmp.name, path)


@functools.lru_cache(maxsize=1)
def _register_lapack() -> None:
    """A loaded program calls LAPACK's kernels (the offline fit's solves), which JAX registers with XLA when it
    first lowers one: a fresh process that lowers none crashes calling them. Lowering a solve registers all."""
    jax.jit(jnp.linalg.solve).lower(np.eye(2), np.ones(2))


def _compiled(fn, args, static: dict, key: str):
    """The executable of ``key``: this process's, else the stored one, else compiled now and stored."""
    from jax.experimental import serialize_executable

    if key in _loaded:
        return _loaded[key]
    path = _folder / _source_digest()[:16] / f"{key}.pkl"
    try:
        uses_lapack, *stored = pickle.loads(path.read_bytes())
        if uses_lapack:
            _register_lapack()
        program = serialize_executable.deserialize_and_load(*stored)
    except Exception:  # absent, truncated or from another build: compile it afresh
        program = fn.lower(*args, **static).compile()
        calls = set(re.findall(r'custom_call_target="([^"]+)"', program.as_text()))
        if all(c.startswith("lapack_") for c in calls):  # any other kernel might not be registered at load
            try:
                _store(path, pickle.dumps((bool(calls), *serialize_executable.serialize(program))))
            except (OSError, jax.errors.JaxRuntimeError):  # a read-only or full cache, or an op XLA cannot serialise: run unstored
                pass
    _loaded[key] = program
    return program


def call(fn, *args, **static):
    """``fn(*args, **static)`` for a jitted ``fn`` whose keyword arguments are its static ones; through the
    stored executable when ``enable``d."""
    if _folder is None:
        return fn(*args, **static)
    return _compiled(fn, args, static, _key(fn, args, static))(*args)
