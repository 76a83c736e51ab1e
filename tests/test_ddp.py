"""Lightning DDP on 2 CPU processes (gloo, `trainer=ddp_cpu`) trains like one process on the same global batch."""

from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import torch
from tiny import tiny

ROOT = Path(__file__).resolve().parents[1]
STEPS = 8


def train(tmp: Path, run: str, *extra: str) -> subprocess.Popen:
    cmd = [sys.executable, str(ROOT / "train.py"), *tiny(steps=STEPS, val_every=4, rollout=6),
           "trainer.log_every_n_steps=1", f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
           f"hydra.run.dir={tmp / run}", *extra]  # fmt: skip
    return subprocess.Popen(cmd, cwd=ROOT, env=os.environ | {"OMP_NUM_THREADS": "1"}, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)  # fmt: skip


def curve(run_dir: Path, key: str) -> dict[int, float]:
    rows = csv.DictReader((run_dir / "csv" / "version_0" / "metrics.csv").open())
    return {int(r["step"]): float(r[key]) for r in rows if r.get(key)}


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ddp")
    first = train(tmp, "warmup", "scale.train.max_steps=1", "optimized_metric=null")  # generates the dataset once
    out, _ = first.communicate(timeout=600)
    assert first.returncode == 0, out[-3000:]
    procs = {"single": train(tmp, "single", "scale.train.batch_size=4"),
             "ddp": train(tmp, "ddp", "trainer=ddp_cpu", "scale.train.batch_size=2")}
    for name, proc in procs.items():
        out, _ = proc.communicate(timeout=900)
        assert proc.returncode == 0, f"{name}:\n{out[-4000:]}"
    return tmp


def test_two_gloo_processes_match_one_process_on_the_same_global_batch(runs):
    single, ddp = curve(runs / "single", "train/loss"), curve(runs / "ddp", "train/loss")
    assert sorted(single) == sorted(ddp) == list(range(STEPS))
    for step in range(STEPS):  # same samples, same per-sample noise, global-batch mean: float rounding only
        assert ddp[step] == pytest.approx(single[step], rel=1e-4), (step, ddp[step], single[step])
    a = torch.load(runs / "single" / "checkpoints" / "last.ckpt", map_location="cpu", weights_only=True)
    b = torch.load(runs / "ddp" / "checkpoints" / "last.ckpt", map_location="cpu", weights_only=True)
    for key, value in a["state_dict"].items():
        torch.testing.assert_close(b["state_dict"][key], value, rtol=1e-3, atol=1e-6)
    vs, vd = curve(runs / "single", "val/rollout_mse"), curve(runs / "ddp", "val/rollout_mse")
    assert vs.keys() == vd.keys() and all(vd[s] == pytest.approx(vs[s], rel=1e-3) for s in vs)


def test_only_rank_zero_writes_the_summary(runs):
    summary = json.loads((runs / "ddp" / "train_summary.json").read_text())
    assert summary["world_size"] == 2 and summary["global_rank"] == 0 and summary["global_step"] == STEPS
    assert json.loads((runs / "single" / "train_summary.json").read_text())["world_size"] == 1


def test_ddp_inside_a_local_multirun_is_refused_before_any_work(tmp_path):
    cmd = [sys.executable, str(ROOT / "train.py"), "-m", "trainer=ddp_cpu", *tiny(), f"paths.data_dir={tmp_path / 'd'}",
           f"paths.log_dir={tmp_path / 'logs'}", f"hydra.sweep.dir={tmp_path / 'sweep'}"]  # fmt: skip
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert proc.returncode != 0 and "inside a local multirun" in proc.stderr + proc.stdout
    assert not (tmp_path / "d").exists()  # refused before the preflight creates any folder


def test_the_gpu_ddp_preset_uses_every_device_and_our_samplers():
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=["trainer=ddp"])
    assert (cfg.trainer.strategy, cfg.trainer.devices, cfg.trainer.accelerator) == ("ddp", -1, "gpu")
    assert cfg.trainer.use_distributed_sampler is False
