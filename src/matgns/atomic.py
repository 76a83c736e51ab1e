"""Crash-safe file writing: a file under its final name is always whole.

Write to a temporary name in the destination folder (a rename across file systems is not atomic), flush it
to disk, give it ordinary permissions, then ``os.replace`` it over the final name. A killed process leaves
only a hidden ``.<name>.*.tmp`` file, never a half-written result.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Any

TMP_SUFFIX = ".tmp"


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def _fsync_dir(folder: Path) -> None:
    """Persist the rename itself (POSIX only; directories cannot be opened on Windows)."""
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


@contextmanager
def atomic_path(path: str | os.PathLike[str], keep_suffix: bool = False) -> Iterator[Path]:
    """Yield a temporary path next to ``path``; it replaces ``path`` only if the block succeeds.

    ``keep_suffix`` ends the temporary name with the final suffix too, for writers that pick the format
    from the file name (imageio, matplotlib).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    suffix = TMP_SUFFIX + (path.suffix if keep_suffix else "")
    fd, tmp_name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=suffix, dir=path.parent)
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes 0600; give the file the usual permissions
        os.replace(tmp, path)
        _fsync_dir(path.parent)
    finally:
        tmp.unlink(missing_ok=True)


def atomic_write(path: str | os.PathLike[str], writer: Callable[[Path], None]) -> Path:
    """Create ``path`` via ``writer(tmp_path)`` so that ``path`` is either absent/old or complete."""
    with atomic_path(path) as tmp:
        writer(tmp)
    return Path(path)


def _json_default(obj: Any) -> Any:
    if hasattr(obj, "tolist"):  # numpy / torch scalars and arrays
        return obj.tolist()
    return str(obj)


def write_json(path: str | os.PathLike[str], obj: Any) -> Path:
    """Write ``obj`` as indented JSON atomically (arrays become lists, anything else unknown its ``str``)."""
    text = json.dumps(obj, indent=2, default=_json_default) + "\n"
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


class LockedError(RuntimeError):
    """Another process holds the lock (non-blocking ``file_lock``)."""


@contextmanager
def file_lock(path: str | os.PathLike[str], *, shared: bool = False, blocking: bool = True,
              busy: str = "") -> Iterator[None]:  # fmt: skip
    """An advisory ``flock`` on ``path`` (created if missing) for the block: exclusive, or ``shared`` with other
    shared holders. Non-blocking, a held lock raises ``LockedError(busy)`` at once. Released when the process dies,
    so a killed job never leaves a stale lock (POSIX; on NFS it maps to fcntl locks on modern Linux)."""
    import fcntl

    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "a") as handle:
        mode = (fcntl.LOCK_SH if shared else fcntl.LOCK_EX) | (0 if blocking else fcntl.LOCK_NB)
        try:
            fcntl.flock(handle, mode)
        except BlockingIOError as err:
            raise LockedError(busy or f"{path} is locked by another process") from err
        try:
            yield
        finally:
            fcntl.flock(handle, fcntl.LOCK_UN)
