"""Whether a folder can take what a job will write there: a real write probe and the free space of its file
system (the generic half of ``tasks.preflight``, also used by dataset generation and the sweeper plugin)."""

from __future__ import annotations

import errno
import logging
import os
import shutil
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

log = logging.getLogger("matgns")

MiB = 2**20
SMALL = 16 * MiB  # folders that receive a few small files (a generation run folder, a sweep's storage)
PROBE = b"matgns write probe\n" * 64


class PreflightError(OSError):
    """A folder of the job is unwritable or its file system too full for the job (raised before any work)."""


@dataclass(frozen=True)
class Target:
    """A folder the job writes, the config key that sets it, and about how many bytes it writes there."""

    path: Path
    key: str
    need: int
    what: str


def _size(n: float) -> str:
    for unit in ("B", "KiB", "MiB", "GiB", "TiB"):
        if abs(n) < 1024 or unit == "TiB":
            return f"{n:.0f} {unit}" if unit == "B" else f"{n:.1f} {unit}"
        n /= 1024
    raise AssertionError("unreachable")


def probe_writable(target: Target) -> None:
    """Create the folder (and its parents) and really write, fsync and delete a probe file in it."""
    folder = Path(target.path)
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=".matgns-probe.", dir=folder)  # unique (parallel jobs); not *.tmp,
        # which generation's clean-up of killed writers' temp files removes
        try:
            os.write(fd, PROBE)
            os.fsync(fd)
        finally:
            os.close(fd)
            os.unlink(name)
    except OSError as err:
        reason = f"{err.strerror or err} ({err.filename or folder})"
        blocker = next((p for p in (folder, *folder.parents) if p.exists()), None)
        if blocker is not None and not blocker.is_dir():
            reason = f"{blocker} is a file, not a folder"
        raise PreflightError(err.errno, f"cannot write the {target.what} {folder} (set by {target.key}): {reason}; "
                                        f"choose a writable folder with {target.key}=...") from err  # fmt: skip


def check_targets(targets: Sequence[Target]) -> list[dict[str, Any]]:
    """Probe every folder, then compare each file system's free space with what the job writes to it in total.
    Returns one row per folder (path, key, need, free)."""
    for target in targets:
        probe_writable(target)
    by_device: dict[int, list[Target]] = {}
    for target in targets:
        by_device.setdefault(os.stat(target.path).st_dev, []).append(target)
    rows = []
    for group in by_device.values():
        free = shutil.disk_usage(group[0].path).free
        need = sum(t.need for t in group)
        if free < need:
            parts = "; ".join(f"{t.what} {t.path} (set by {t.key}): about {_size(t.need)}" for t in group)
            keys = " or ".join(dict.fromkeys(t.key for t in group))
            msg = (f"not enough free space: this job writes about {_size(need)} but the file system of "
                   f"{group[0].path} has {_size(free)} free ({parts}); free some space or point {keys} to a "
                   "larger disk")
            raise PreflightError(errno.ENOSPC, msg)
        rows += [{"path": str(t.path), "key": t.key, "what": t.what, "need": t.need, "free": free} for t in group]
    return rows
