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


DDP_SCRIPT = SCRIPT.parent / "ddp_speed.py"


def test_the_ddp_benchmark_runs_valid_train_configs_with_the_same_global_batch(tmp_path):
    """Both set-ups compose (the overrides name existing keys) and train on the same global batch."""
    from hydra import compose, initialize_config_dir

    sys.path.insert(0, str(DDP_SCRIPT.parent))
    import ddp_speed

    configs = {}
    with initialize_config_dir(config_dir=str(SCRIPT.parents[1] / "conf"), version_base="1.3"):
        for setup in ddp_speed.SETUPS:
            overrides = ddp_speed.train_overrides("cohesion", 150, 8, setup, tmp_path / "run")
            configs[setup] = compose("train", overrides=[o for o in overrides if not o.startswith("hydra.")])
    one, ddp = (configs[s] for s in ddp_speed.SETUPS)
    assert (one.trainer.devices, ddp.trainer.devices, ddp.trainer.strategy) == (1, 2, "ddp")
    assert one.scale.train.batch_size == ddp.scale.train.batch_size * ddp.trainer.devices == 8
    assert one.scale.train.max_steps == ddp.scale.train.max_steps == 150 and one.final_check_steps == 0


def test_the_ddp_benchmark_refuses_an_odd_batch_and_short_runs_not_shorter():
    for bad, named in ((["--batch", "7"], "--batch=7"), (["--short", "20", "--steps", "20"], "--short=20")):
        done = subprocess.run([sys.executable, str(DDP_SCRIPT), *bad], capture_output=True, text=True, check=False,
                              timeout=120)  # fmt: skip
        assert done.returncode == 2 and named in done.stderr, done.stderr
