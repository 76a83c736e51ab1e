"""A training run killed with SIGKILL resumes from last.ckpt and continues the uninterrupted run's loss curve.

Real processes: one run goes to the end, a second is killed mid-epoch after a checkpoint, then rerun in its own
folder (auto-resume) and with ``ckpt_path``; the resumed losses, validation metrics and final weights must equal
the uninterrupted run's (optimizer, scheduler, sample order and training noise all carried over).
"""

from __future__ import annotations

import csv
import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import faults
import pytest
import torch
from hydra import compose, initialize_config_dir
from tiny import tiny

from matgns.tasks.generate import run_generate

ROOT = Path(__file__).resolve().parents[1]
STEPS, EVERY = 30, 5


def train_cmd(tmp: Path, run: str, *extra: str) -> list[str]:
    return [sys.executable, str(ROOT / "train.py"), *tiny(steps=STEPS, val_every=15, rollout=6),
            "trainer.log_every_n_steps=1", f"scale.train.checkpoint_every_n_steps={EVERY}",
            f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}", f"hydra.run.dir={tmp / run}",
            "generate_if_missing=false", *extra]  # fmt: skip


def losses(run_dir: Path) -> dict[int, float]:
    """train/loss per step over every csv version of a run folder (later versions win: the resumed ones)."""
    out: dict[int, float] = {}
    for path in sorted((run_dir / "csv").glob("version_*/metrics.csv"), key=lambda p: int(p.parent.name[8:])):
        for row in csv.DictReader(path.open()):
            if row.get("train/loss"):
                out[int(row["step"])] = float(row["train/loss"])
    return out


def checkpoint_step(path: Path) -> int:
    try:
        return int(torch.load(path, map_location="cpu", weights_only=False)["global_step"])
    except Exception:  # not there yet (the atomic write renames a whole file into place)
        return -1


@pytest.fixture(scope="module")
def dataset(tmp_path_factory) -> Path:
    tmp = tmp_path_factory.mktemp("resume")
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("generate", overrides=["experiment=smoke", "progress=false", f"paths.data_dir={tmp / 'data'}"])
    cfg.dataset_dir = str(tmp / "data" / "smoke_cpu")
    run_generate(cfg)
    return tmp


def test_sigkill_mid_epoch_then_rerun_continues_the_same_loss_curve(dataset):
    tmp = dataset
    env = os.environ | {"OMP_NUM_THREADS": "1"}
    whole = subprocess.Popen(train_cmd(tmp, "whole"), cwd=ROOT, env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)  # fmt: skip
    # The run kills itself (SIGKILL, tests/faults.py) at the start of the step after its step-10 checkpoint is on
    # disk: an event, not a poll from here, which a loaded machine could let the run outpace to its end.
    kill_env = env | {"PYTHONPATH": str(ROOT / "tests"), faults.KILL_IN: str(tmp / "killed")}
    killed = subprocess.Popen(train_cmd(tmp, "killed", "+callbacks.kill._target_=faults.KillAfterCheckpoint",
                                        f"+callbacks.kill.step={2 * EVERY}"),
                              cwd=ROOT, env=kill_env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                              start_new_session=True)  # fmt: skip
    last = tmp / "killed" / "checkpoints" / "last.ckpt"
    killed.wait(timeout=600)
    at_kill = checkpoint_step(last)
    carried = torch.load(last, map_location="cpu", weights_only=False)["callbacks"]["TrainingTime"]["seconds"]
    print(f"killed after the checkpoint of step {at_kill}")
    assert killed.returncode == -signal.SIGKILL and at_kill == 2 * EVERY, (killed.returncode, at_kill)
    out, _ = whole.communicate(timeout=600)
    assert whole.returncode == 0, out[-3000:]

    # Rerun in the same folder: auto-resume from its last.ckpt.
    proc = subprocess.run(train_cmd(tmp, "killed"), cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stdout[-2000:] + proc.stderr[-3000:]
    assert f"resuming from {last}" in proc.stdout + proc.stderr
    assert "not resumable" not in proc.stdout + proc.stderr  # Lightning sees our loader as resumable
    # the training time behind the weights: the killed fit's up to its checkpoint, then the resumed fit's
    summary = json.loads((tmp / "killed" / "train_summary.json").read_text())
    assert summary["training_time_covers_resumes"] and summary["training_time_before_s"] == carried > 0
    assert carried < summary["training_time_s"] <= carried + summary["wall_time_s"]
    whole_summary = json.loads((tmp / "whole" / "train_summary.json").read_text())
    assert summary["validations"] == whole_summary["validations"] == 2  # steps 15 and 30, none counted twice
    assert 0 < summary["validation_time_s"] < summary["training_time_s"]

    reference, resumed = losses(tmp / "whole"), losses(tmp / "killed")
    assert sorted(reference) == list(range(STEPS))
    after = [s for s in reference if s >= at_kill]
    assert after and set(after) <= set(resumed)
    for step in after:  # the same samples, noise, optimizer and schedule on one CPU thread: the same float32 loss
        assert resumed[step] == reference[step], step
    a = torch.load(tmp / "whole" / "checkpoints" / "last.ckpt", map_location="cpu", weights_only=False)
    b = torch.load(last, map_location="cpu", weights_only=False)
    assert a["global_step"] == b["global_step"] == STEPS
    # Bit for bit: the weights, every optimizer state entry (Adam's step, exp_avg and exp_avg_sq of every
    # parameter, and the param groups' lr, betas, eps, ...) and the learning-rate schedule.
    assert_identical(b["state_dict"], a["state_dict"], "state_dict")
    assert_identical(b["optimizer_states"], a["optimizer_states"], "optimizer_states")
    assert len(a["optimizer_states"][0]["state"]) == len(a["state_dict"]) - 5  # every parameter; not the 5 buffers
    assert all(set(v) == {"step", "exp_avg", "exp_avg_sq"} for v in a["optimizer_states"][0]["state"].values())
    assert_identical(b["lr_schedulers"], a["lr_schedulers"], "lr_schedulers")


def assert_identical(got, want, where: str) -> None:
    """``got`` equals ``want`` exactly, recursing through dicts and lists; tensors by dtype, shape and bits."""
    if isinstance(want, torch.Tensor):
        assert isinstance(got, torch.Tensor) and got.dtype == want.dtype and torch.equal(got, want), where
    elif isinstance(want, dict):
        assert isinstance(got, dict) and set(got) == set(want), (where, set(got) ^ set(want))
        for key in want:
            assert_identical(got[key], want[key], f"{where}[{key!r}]")
    elif isinstance(want, (list, tuple)):
        assert type(got) is type(want) and len(got) == len(want), where
        for k, (g, w) in enumerate(zip(got, want)):
            assert_identical(g, w, f"{where}[{k}]")
    else:
        assert got == want, (where, got, want)


def test_a_reused_run_folder_resumes_unless_auto_resume_is_off(tmp_path):
    from matgns.tasks.train import _resume_point

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=[*tiny(), f"paths.log_dir={tmp_path / 'logs'}"])
    assert _resume_point(cfg, tmp_path) is None  # nothing to resume: a fresh run
    last = tmp_path / "checkpoints" / "last.ckpt"
    last.parent.mkdir()
    last.write_bytes(b"")
    assert _resume_point(cfg, tmp_path) == str(last)
    cfg.auto_resume = False
    with pytest.raises(FileExistsError, match="auto_resume=false"):
        _resume_point(cfg, tmp_path)


def test_a_checkpoint_save_that_fails_midway_keeps_the_previous_checkpoint(tmp_path, monkeypatch):
    """Disk full (or a kill) while Lightning saves: our CheckpointIO writes next to the target and renames, so the
    old last.ckpt stays whole and no temp file is left (Lightning's own IO: tests/test_preflight.py)."""
    import errno

    from matgns.lit.checkpoints import AtomicCheckpointIO

    io, path = AtomicCheckpointIO(), tmp_path / "checkpoints" / "last.ckpt"
    io.save_checkpoint({"state_dict": {"w": torch.zeros(1000)}, "global_step": 1}, path)
    real_save = torch.save

    def fills_up(obj, f, *args, **kwargs):
        real_save(obj, f, *args, **kwargs)
        with open(f, "r+b") as fh:  # half of the new file made it to disk
            fh.truncate(Path(f).stat().st_size // 2)
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(torch, "save", fills_up)
    with pytest.raises(OSError, match="No space left"):
        io.save_checkpoint({"state_dict": {"w": torch.ones(1000)}, "global_step": 2}, path)
    monkeypatch.undo()
    assert torch.load(path, weights_only=True)["global_step"] == 1
    assert [p.name for p in path.parent.iterdir()] == ["last.ckpt"]
    io.save_checkpoint({"state_dict": {"w": torch.ones(1000)}, "global_step": 2}, path)
    assert torch.load(path, weights_only=True)["global_step"] == 2


def test_training_uses_the_atomic_checkpoint_io(dataset):
    from matgns.lit.checkpoints import AtomicCheckpointIO
    from matgns.tasks.builders import make_trainer

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=[*tiny(), f"paths.log_dir={dataset / 'logs'}",
                                          f"paths.output_dir={dataset / 'io_run'}"])  # fmt: skip
    trainer, _ = make_trainer(cfg, dataset / "io_run", 2, [])
    assert isinstance(trainer.strategy.checkpoint_io, AtomicCheckpointIO)


def test_parallel_jobs_that_miss_a_dataset_generate_it_once(tmp_path, monkeypatch):
    import threading

    from matgns.tasks import builders
    from matgns.workflows import generation

    generated: list[str] = []
    done = threading.Event()

    def slow_generate(cfg, data, out, workers, batch_size):
        time.sleep(0.5)  # the other job arrives meanwhile and must wait at the lock
        generated.append(threading.current_thread().name)
        done.set()

    monkeypatch.setattr(generation, "dataset_is_current", lambda data, mpm, folder: done.is_set())
    monkeypatch.setattr(builders, "generate_from_config", slow_generate)
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=[*tiny(), f"paths.data_dir={tmp_path}"])
    args = (cfg, cfg.data, tmp_path / "smoke_cpu")
    jobs = [threading.Thread(target=builders.ensure_dataset, args=args, name=f"job{i}") for i in range(2)]
    for job in jobs:
        job.start()
    for job in jobs:
        job.join(timeout=30)
    assert len(generated) == 1
