"""Process settings that change speed but not results: how glibc's malloc hands memory to big tensors; and the
name of the CPU the numbers come from (``cpu_name``, for benchmark tables).

glibc serves every block above its mmap threshold (at most 32 MiB) with a fresh ``mmap`` and unmaps it on free.
A paper-size edge tensor (~138K edges x 128 floats, 71 MB) is above it, so each of the hundreds of such tensors
a training step allocates is faulted in by the kernel page by page (and zeroed) before PyTorch writes it: a
71 MB copy then takes ~45 ms instead of ~7 ms. ``retain`` serves big blocks from the heap (``M_MMAP_MAX=0``)
and gives its free top back to the kernel only beyond 2 GiB (``M_TRIM_THRESHOLD`` at its maximum), so freed
tensors are reused without new page faults; the process keeps its high-water mark of memory.
Measured (README "Training speed", ``benchmarks/gns_speed.py``, 2-core AMD EPYC): a paper-size float32 step
12.3 s -> 7.5 s, peak resident memory 4.6 -> 8.0 GB (heap fragmentation); cpu scale unchanged (its tensors are
below the threshold).
"""

from __future__ import annotations

import ctypes
import logging
import os
import platform
from pathlib import Path

log = logging.getLogger("matgns")

ALLOCATOR_MODES = ("retain", "system")
# mallopt parameters (glibc malloc.h)
M_TRIM_THRESHOLD, M_MMAP_MAX = -1, -4
NEVER_TRIM = 2**31 - 1  # the largest value mallopt takes (an int): up to 2 GiB of free top is kept
# Environment through which a user already configures the allocator: then it is left alone.
MALLOC_ENV = ("MALLOC_MMAP_MAX_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "MALLOC_TOP_PAD_")
OTHER_ALLOCATORS = ("jemalloc", "tcmalloc", "mimalloc")


def _glibc() -> ctypes.CDLL | None:
    """The C library this process already runs on, if it is glibc (it has ``gnu_get_libc_version`` and
    ``mallopt``), else None. ``CDLL(None)`` looks symbols up in the running process: no library search, and the
    ``mallopt`` found is that of the malloc in use."""
    try:
        process = ctypes.CDLL(None)
        return process if hasattr(process, "gnu_get_libc_version") and hasattr(process, "mallopt") else None
    except OSError:
        return None


def user_allocator_settings(environ: dict[str, str] | None = None) -> list[str]:
    """The environment entries through which the allocator is already configured (kept as given)."""
    env = os.environ if environ is None else environ
    found = [f"{key}={env[key]}" for key in MALLOC_ENV if key in env]
    if "glibc.malloc" in env.get("GLIBC_TUNABLES", ""):
        found.append(f"GLIBC_TUNABLES={env['GLIBC_TUNABLES']}")
    if any(name in env.get("LD_PRELOAD", "") for name in OTHER_ALLOCATORS):
        found.append(f"LD_PRELOAD={env['LD_PRELOAD']}")
    return found


def configure_allocator(mode: str, environ: dict[str, str] | None = None) -> str:
    """Apply ``mode`` (``retain`` or ``system``) to this process's malloc; returns what was done, for the log.

    ``system`` leaves glibc's defaults. ``retain`` is skipped, and the reason returned, where the C library is
    not glibc or the user configured the allocator in the environment (``MALLOC_*_``, ``GLIBC_TUNABLES``, a
    preloaded jemalloc / tcmalloc / mimalloc)."""
    if mode not in ALLOCATOR_MODES:
        raise ValueError(f"runtime.allocator={mode!r}; allowed: {', '.join(ALLOCATOR_MODES)}")
    if mode == "system":
        return "allocator: system (glibc's defaults)"
    given = user_allocator_settings(environ)
    if given:
        return f"allocator: left as configured in the environment ({', '.join(given)})"
    libc = _glibc()
    if libc is None:
        return "allocator: not glibc, left as it is (runtime.allocator=retain applies to glibc only)"
    if not (libc.mallopt(M_MMAP_MAX, 0) and libc.mallopt(M_TRIM_THRESHOLD, NEVER_TRIM)):
        return "allocator: glibc refused mallopt, left as it is"
    return ("allocator: retain (glibc serves big tensors from the heap and keeps freed memory: M_MMAP_MAX=0, "
            "M_TRIM_THRESHOLD=2^31-1; runtime.allocator=system for glibc's defaults)")  # fmt: skip


def apply_runtime(allocator: str) -> None:
    """Start-of-task process settings (``runtime`` config group), logged."""
    log.info("%s", configure_allocator(allocator))


def cpu_name(cpuinfo: str | os.PathLike[str] = "/proc/cpuinfo") -> str:
    """The CPU's model name (from ``cpuinfo``), else what ``platform`` knows: ``platform.processor()`` is often
    only the architecture on Linux, and tables must name the machine their timings come from."""
    try:
        for line in Path(cpuinfo).read_text().splitlines():
            if line.lower().startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine() or "unknown CPU"
