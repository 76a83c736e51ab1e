"""Test-wide settings: headless plotting, offline loggers, one Warp kernel cache for the whole session."""

import os
from pathlib import Path

os.environ.setdefault("MPLBACKEND", "Agg")
os.environ.setdefault("WANDB_MODE", "offline")
os.environ.setdefault("MATGNS_WARP_CACHE", str(Path(__file__).resolve().parents[1] / ".warp_cache"))
