"""One place that initialises NVIDIA Warp: kernel cache location, quiet output and device choice."""

from __future__ import annotations

import os
import warnings
from pathlib import Path

import warp as wp

_cache_dir: Path | None = None


def default_cache_dir() -> Path:
    """``$MATGNS_WARP_CACHE`` if set, else ``./.warp_cache`` in the working directory (never the home folder)."""
    return Path(os.environ.get("MATGNS_WARP_CACHE", Path.cwd() / ".warp_cache"))


def init_warp(cache_dir: str | Path | None = None, quiet: bool = True) -> Path:
    """Point Warp's kernel cache at a folder the user controls and initialise Warp, once per process.

    Warp reads the cache location only at initialisation, so the first call decides it; later calls with
    another folder keep the first one (with a warning) and return the folder in use.
    """
    global _cache_dir
    path = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    if _cache_dir is not None:
        if cache_dir is not None and path.resolve() != _cache_dir.resolve():
            warnings.warn(f"Warp is already initialised with kernel cache {_cache_dir}; keeping it", stacklevel=2)
        return _cache_dir
    path.mkdir(parents=True, exist_ok=True)
    if quiet:  # Warp >= 1.10 logs through log_level; older releases use config.quiet
        if hasattr(wp, "LOG_WARNING"):
            wp.config.log_level = wp.LOG_WARNING
        else:
            wp.config.quiet = True
    wp.config.kernel_cache_dir = str(path)
    wp.init()
    _cache_dir = path
    return path


def resolve_device(device: str = "auto") -> str:
    """``auto`` picks the first CUDA device when one exists, else the CPU; anything else is passed to Warp."""
    init_warp()
    if device == "auto":
        return "cuda:0" if wp.get_cuda_device_count() > 0 else "cpu"
    try:
        wp.get_device(device)
    except Exception as err:  # Warp raises a bare RuntimeError for unknown devices
        raise ValueError(f"mpm.device={device!r} is not available; use 'auto', 'cpu' or 'cuda:N'") from err
    return device
