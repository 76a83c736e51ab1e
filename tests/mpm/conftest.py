"""Shared set-up for the MPM tests: a stable Warp kernel cache, set before anything imports matgns.mpm."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

# Warp reads the cache folder once, at initialisation, and the test modules import matgns.mpm at collection
# time, so the variable is set here (conftest modules are imported first). A caller's own choice wins.
REPO_ROOT = Path(__file__).resolve().parents[2]
os.environ.setdefault("MATGNS_WARP_CACHE", str(REPO_ROOT / ".warp_cache"))


@pytest.fixture(scope="session")
def warp_cache() -> Path:
    """The kernel cache in use (initialises Warp once for the session)."""
    from matgns.mpm.warp_setup import init_warp

    return init_warp()
