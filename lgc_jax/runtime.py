"""Process-wide JAX settings that must be made before JAX starts its backend.

``configure(devices=N)`` splits the host CPU into N XLA devices (``jax_num_cpu_devices``), so the same
sharded code runs on one device or several; ``x64=True`` makes float64 available (the loss uses it);
``compilation_cache=True`` keeps compiled programs on disk, so a second training run (or a resumed one)
with the same config skips the ~6 s compile of its step.

Two process-wide allocator settings, each measured where it helps (2-core VM, glibc 2.36, THP in
``madvise`` mode; ``benchmarks/bench_train_step.py``, ``bench_inference.py``):
* ``use_transparent_hugepages()`` (training): the training step, 0.53-0.55 s with 4 KiB pages, takes
  0.44 s when glibc backs XLA's 735 MiB of temporaries with transparent huge pages.
* ``tune_malloc()`` (inference): correcting 30,000 samples, 36-40 ms by default, takes 20 ms when XLA's
  large buffers stay in glibc's heap instead of being mapped afresh on every call. The two do not
  combine: with both, inference took 90 ms.
"""

from __future__ import annotations

import ctypes
import os
import sys
from pathlib import Path

CACHE_ENV = "LGC_JAX_COMPILATION_CACHE"  # a folder, or "" to turn the cache off


def compilation_cache_dir() -> Path | None:
    """``$LGC_JAX_COMPILATION_CACHE`` if set (None when empty), else ``~/.cache/lgc_jax/xla``."""
    value = os.environ.get(CACHE_ENV)
    if value is None:
        return Path.home() / ".cache" / "lgc_jax" / "xla"
    return Path(value).expanduser() if value else None


def configure(devices: int | None = None, x64: bool = True, compilation_cache: bool = False) -> None:
    """Sets the number of CPU devices, float64 support and the on-disk compilation cache, which keeps every
    program however fast it compiled (the hundreds of small programs a process compiles op by op cost more
    to compile than to load: a warm training run starts in 18 s, not 27.5, and ``lgc-jax correct``
    likewise; a training run's 131 programs take 1.6 MB).

    Call before any JAX computation.
    """
    import jax

    if devices is not None:
        try:
            jax.config.update("jax_num_cpu_devices", int(devices))
        except RuntimeError as e:  # the backend already started with another count
            if jax.device_count() != devices:
                raise RuntimeError(
                    f"asked for {devices} CPU devices but JAX already started with {jax.device_count()}; "
                    "call lgc_jax.runtime.configure() before any JAX computation"
                ) from e
    jax.config.update("jax_enable_x64", x64)
    cache = compilation_cache_dir() if compilation_cache else None
    if cache is not None:
        jax.config.update("jax_compilation_cache_dir", str(cache))
        jax.config.update("jax_persistent_cache_min_compile_time_secs", 0.0)


def tune_malloc(mmap_threshold: int = 1 << 30) -> bool:
    """Makes glibc serve blocks below ``mmap_threshold`` from its heap and keep freed memory.

    By default glibc maps every block over 32 MiB afresh and unmaps it on free, so each of XLA's large
    CPU buffers is page-faulted again on every call: measured on this project's 2-core VM, inference on
    30,000 samples 19.5 ms tuned against 40 ms untuned (``benchmarks/bench_inference.py``). The freed
    memory stays with the process (up to 2 GiB) rather than going back to the system. Call it first
    thing in the process; returns False where the C library is not glibc.
    """
    try:
        libc = ctypes.CDLL("libc.so.6")
    except OSError:
        return False
    m_trim_threshold, m_mmap_threshold = -1, -3  # from glibc's malloc.h
    return bool(libc.mallopt(m_mmap_threshold, mmap_threshold)) and bool(libc.mallopt(m_trim_threshold, 2**31 - 1))


HUGEPAGES_ENV = "LGC_JAX_HUGEPAGES"  # "0": leave the pages alone
HUGETLB_TUNABLE = "glibc.malloc.hugetlb"


def hugepages_on_request() -> bool:
    """True on Linux with glibc >= 2.35 (which has the tunable) and the kernel's THP mode ``madvise``."""
    if not sys.platform.startswith("linux"):
        return False
    try:
        thp_mode = Path("/sys/kernel/mm/transparent_hugepage/enabled").read_text()
        libc, version = os.confstr("CS_GNU_LIBC_VERSION").split()
    except (OSError, ValueError, AttributeError):
        return False
    return "[madvise]" in thp_mode and libc == "glibc" and tuple(map(int, version.split(".")[:2])) >= (2, 35)


def use_transparent_hugepages() -> None:
    """Restarts this process with glibc asking the kernel for transparent huge pages, where that helps.

    glibc reads its tunables only at start-up, so this sets ``GLIBC_TUNABLES=glibc.malloc.hugetlb=1`` and
    re-executes the same command line (nothing has run yet when an entry point calls it first). It does
    nothing when the tunable is already set (as after the restart), when ``$LGC_JAX_HUGEPAGES`` is "0",
    off Linux, with a glibc older than 2.35, or when the kernel's THP mode is not ``madvise`` ("always"
    needs no help, "never" allows none).
    """
    tunables = os.environ.get("GLIBC_TUNABLES", "")
    if os.environ.get(HUGEPAGES_ENV) == "0" or HUGETLB_TUNABLE in tunables or not hugepages_on_request():
        return
    os.environ["GLIBC_TUNABLES"] = ":".join(filter(None, [tunables, f"{HUGETLB_TUNABLE}=1"]))
    sys.stdout.flush()
    sys.stderr.flush()
    os.execv(sys.executable, [sys.executable, *sys.orig_argv[1:]])
