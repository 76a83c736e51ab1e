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
