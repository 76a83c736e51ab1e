"""Test-wide settings: headless plotting, offline loggers, one Warp kernel cache for the whole session, and one
torch thread: the test models are tiny, and on a shared 2-core machine two threads made them 10-50x slower
(measured); subprocesses inherit it through OMP_NUM_THREADS."""

import os
from pathlib import Path

os.environ.setdefault("OMP_NUM_THREADS", "1")
os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("WANDB_MODE", "offline")
os.environ.setdefault("MATGNS_WARP_CACHE", str(Path(__file__).resolve().parents[1] / ".warp_cache"))

import sys  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))  # `from tiny import tiny` in every test folder

import pytest  # noqa: E402

SLOW_LIST = Path(__file__).resolve().parent / "slow_tests.txt"


def _slow_ids() -> set[str]:
    lines = SLOW_LIST.read_text().splitlines() if SLOW_LIST.is_file() else []
    return {line.strip() for line in lines if line.strip() and not line.startswith("#")}


def pytest_collection_modifyitems(config, items):
    """The quick edit-test loop, ``pytest -m "not slow"``: the tests listed in ``slow_tests.txt`` (end-to-end runs,
    long physics validations) get the ``slow`` mark too; the full suite, as CI runs it, still runs them."""
    slow = _slow_ids()
    marker = pytest.mark.slow
    for item in items:
        module = item.nodeid.split("::")[0]
        if item.nodeid in slow or item.nodeid.split("[")[0] in slow or module in slow:
            item.add_marker(marker)
