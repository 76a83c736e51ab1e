"""``benchmarks/gns_speed.py``: one (scale, mode) measurement in its own process gives a complete, consistent
record (the timings themselves are the benchmark's business, never a test's)."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

SCRIPT = Path(__file__).resolve().parents[1] / "benchmarks" / "gns_speed.py"


def measure(mode: str) -> dict:
    done = subprocess.run([sys.executable, str(SCRIPT), "--worker", f"cpu:{mode}:1:2"], capture_output=True,
                          text=True, check=True, timeout=600)  # fmt: skip
    return json.loads(done.stdout.strip().splitlines()[-1])


def test_a_worker_measures_one_mode_of_the_cpu_scale():
    before, factorised = measure("before"), measure("float32")
    for record in (before, factorised):
        assert record["particles"] == 1122 and record["edges"] > 8 * record["particles"]  # 2 x 561, self included
        assert record["step_ms"] > 0 and record["rollout_ms_per_frame"] > 0 and record["peak_rss_mb"] > 0
    assert before["edges"] == factorised["edges"]  # the same graph
    # The concatenated block multiplies 3 x latent columns on every edge: 1.5x the factorised matrix-product work
    # at cpu scale (edges ~9 x nodes).
    assert 1.3 < before["flops"] / factorised["flops"] < 1.8


def test_bad_scales_and_modes_are_refused_with_the_allowed_ones():
    done = subprocess.run([sys.executable, str(SCRIPT), "--modes", "float64"], capture_output=True, text=True,
                          check=False, timeout=300)  # fmt: skip
    assert done.returncode == 2 and "float64" in done.stderr and "float32-system-allocator" in done.stderr
