"""An unwritable output folder or a full disk stops a job at start-up with an error that names the folder, the key
that sets it and the sizes, before any work; a disk that fills during a write leaves the previous file whole."""

from __future__ import annotations

import errno
import json
import os
import shutil
import subprocess
import sys
from collections import namedtuple
from pathlib import Path

import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir
from tiny import tiny

from matgns.atomic import write_json
from matgns.data.store import TrajectoryStore, assemble_split, part_exists, write_part
from matgns.data.trajectory import Trajectory
from matgns.tasks import preflight as pf
from matgns.tasks.generate import run_generate
from matgns.tasks.train import run_train

ROOT = Path(__file__).resolve().parents[1]
Usage = namedtuple("Usage", "total used free")


def compose_cfg(tmp: Path, config: str = "train", out: Path | None = None, data: Path | None = None, *extra: str):
    overrides = [*tiny(logger=None), f"paths.data_dir={data or tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
                 f"paths.output_dir={out or tmp / 'run'}", *extra]  # fmt: skip
    if config != "train":
        overrides = [o for o in overrides if o.startswith(("experiment=", "paths."))] + list(extra)
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose(config, overrides=overrides)


def no_dataset(tmp: Path) -> bool:
    return not list(tmp.glob("**/*.h5")) and not list(tmp.glob("**/metadata.json"))


@pytest.fixture
def a_file(tmp_path) -> Path:
    """A regular file: a folder below it can never be created (a real failure, even for root)."""
    path = tmp_path / "a_file"
    path.write_text("not a folder")
    return path


def test_the_tiny_configs_pass_with_estimates_that_match_what_they_write(tmp_path):
    rows = pf.preflight(compose_cfg(tmp_path), "train")
    assert [(r["what"], r["key"]) for r in rows] == [
        ("run folder", "paths.output_dir"), ("checkpoints", "paths.output_dir (checkpoints go to its checkpoints/)"),
        ("dataset (generated first)", "dataset_dir (paths.data_dir)")]  # fmt: skip
    assert all(r["free"] > r["need"] > 0 for r in rows)
    assert not list(tmp_path.glob("**/.matgns-probe.*")), "the probe files are deleted"
    # the smoke dataset: 4 trajectories of 21 frames, 2 x (parts + split files)
    planned = rows[2]["need"]
    run_generate(compose_cfg(tmp_path, "generate", None, None, "progress=false"))
    written = sum(p.stat().st_size for p in (tmp_path / "data" / "smoke_cpu").glob("*.h5"))
    assert 0.5 * written < planned / 2 < 1.5 * written
    assert [r["what"] for r in pf.preflight(compose_cfg(tmp_path), "train")] == ["run folder", "checkpoints"]
    for task in ("evaluate", "invert"):
        (row,) = pf.preflight(compose_cfg(tmp_path, task, None, None, "data=pretrain"), task)
        assert row["what"] == "run folder" and row["free"] > row["need"]


@pytest.mark.parametrize("which", ["output", "data"])
def test_an_unwritable_folder_stops_train_and_generate_before_any_work(which, tmp_path, a_file):
    out, data = (a_file / "run", None) if which == "output" else (None, a_file / "data")
    key = "paths.output_dir" if which == "output" else "dataset_dir (paths.data_dir)"
    folder = a_file / "run" if which == "output" else a_file / "data" / "smoke_cpu"
    for run, config in ((run_train, "train"), (run_generate, "generate")):
        with pytest.raises(pf.PreflightError) as err:
            run(compose_cfg(tmp_path, config, out, data))
        message = str(err.value)
        assert "cannot write the " in message and str(folder) in message and f"(set by {key})" in message
        assert f"{a_file} is a file, not a folder" in message and err.value.errno == errno.ENOTDIR
    assert no_dataset(tmp_path), "no dataset was written"


def test_a_full_disk_stops_training_before_the_dataset_is_generated(tmp_path, monkeypatch):
    monkeypatch.setattr(shutil, "disk_usage", lambda path: Usage(2**40, 2**40 - 2**20, 2**20))  # 1 MiB free
    with pytest.raises(pf.PreflightError) as err:
        run_train(compose_cfg(tmp_path))
    message = str(err.value)
    assert err.value.errno == errno.ENOSPC and "has 1.0 MiB free" in message
    need = sum(t.need for t in pf.targets_for(compose_cfg(tmp_path), "train"))  # run folder, checkpoints, dataset
    assert f"this job writes about {pf._size(need)}" in message
    for text in (f"run folder {tmp_path / 'run'} (set by paths.output_dir): about 64.0 MiB",
                 f"dataset (generated first) {tmp_path / 'data' / 'smoke_cpu'} (set by dataset_dir (paths.data_dir))",
                 "point paths.output_dir or paths.output_dir (checkpoints"):  # fmt: skip
        assert text in message
    assert no_dataset(tmp_path)


def test_an_unwritable_optuna_storage_stops_the_sweep_before_any_trial(tmp_path, a_file):
    proc = subprocess.run([sys.executable, str(ROOT / "train.py"), "-m", "hydra/sweeper=matgns_optuna",
                           f"hydra.sweeper.storage=sqlite:///{a_file}/study.db", f"hydra.sweep.dir={tmp_path / 'sw'}"],
                          capture_output=True, text=True, timeout=300, cwd=tmp_path,
                          env=os.environ | {"PROJECT_ROOT": str(ROOT)})  # fmt: skip
    assert proc.returncode != 0
    assert (f"PreflightError: [Errno 17] cannot write the Optuna storage folder {a_file} (set by "
            f"hydra.sweeper.storage): {a_file} is a file, not a folder") in proc.stderr  # fmt: skip
    assert not (tmp_path / "sw" / "0").exists()


# ------------------------------------------------------------------------------ the disk fills during a write


def traj(name: str, seed: int) -> Trajectory:
    rng = np.random.default_rng(seed)
    return Trajectory(name, rng.random((30, 200, 2), dtype=np.float32), np.full(200, 6, dtype=np.int64),
                      scene={"H0": 0.2, "L0": 0.2, "g": 9.81, "frame_dt": 0.0025})  # fmt: skip


def no_temp_files(folder: Path) -> bool:
    return not [p for p in folder.iterdir() if p.name.startswith(".")]


def test_a_disk_full_during_a_json_write_keeps_the_previous_file(tmp_path, monkeypatch):
    path = write_json(tmp_path / "train_summary.json", {"step": 1})
    real = Path.write_text

    def fills_up(self, text, *args, **kwargs):
        real(self, text[: len(text) // 2], *args, **kwargs)
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(Path, "write_text", fills_up)
    with pytest.raises(OSError, match="No space left"):
        write_json(path, {"step": 2, "metrics": list(range(1000))})
    monkeypatch.undo()
    assert json.loads(path.read_text()) == {"step": 1} and no_temp_files(tmp_path)


@pytest.mark.parametrize("target", ["part", "split"])
def test_a_disk_full_during_an_hdf5_write_keeps_the_previous_file(target, tmp_path, monkeypatch):
    """The disk fills after the first trajectory's datasets reached the temp file (a split of two: after the
    first trajectory; a part: after its only one, before the names that complete the file)."""
    from matgns.data import store

    parts = tmp_path / "parts"
    old = [write_part(parts, traj(f"traj_{i:05d}", i)) for i in range(2)]
    split = assemble_split(parts, ["traj_00000", "traj_00001"], tmp_path / "train.h5", {"dim": 2})
    before = {p: p.read_bytes() for p in (*old, split)}
    real, written = store._write_group, []

    def fills_up(root, trajectory, compression):
        if written:
            raise OSError(errno.ENOSPC, "No space left on device")
        real(root, trajectory, compression)
        root.file.flush()
        written.append(Path(root.file.filename).stat().st_size)
        if target == "part":
            raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(store, "_write_group", fills_up)
    with pytest.raises(OSError, match="No space left"):
        if target == "part":
            write_part(parts, traj("traj_00000", 7))  # a new version of the same trajectory
        else:
            assemble_split(parts, ["traj_00001", "traj_00000"], tmp_path / "train.h5", {"dim": 2})
    monkeypatch.undo()
    assert written[0] > 30 * 200 * 2 * 4, "the temp file had received the first trajectory when the disk filled"
    assert {p: p.read_bytes() for p in (*old, split)} == before
    assert part_exists(parts, "traj_00000") and no_temp_files(parts) and no_temp_files(tmp_path)
    with TrajectoryStore(split) as st:
        assert st.names == ["traj_00000", "traj_00001"]
        np.testing.assert_array_equal(st.read(0).positions, traj("traj_00000", 0).positions)


@pytest.mark.xfail(strict=True, raises=RuntimeError,
                   reason="Lightning's checkpoint save is not atomic across file systems: see the docstring")
def test_a_disk_full_during_a_lightning_checkpoint_save_keeps_the_previous_checkpoint(tmp_path, monkeypatch):
    """ModelCheckpoint -> TorchCheckpointIO -> fsspec: torch.save into memory, the bytes into a temp file in the
    system temp folder, then shutil.move to the final name. When the temp folder is on another file system (node
    local /tmp on clusters), move copies into the final path itself: a disk that fills during that copy truncates
    the previous last.ckpt."""
    from lightning.fabric.plugins.io.torch_io import TorchCheckpointIO

    io, path = TorchCheckpointIO(), tmp_path / "checkpoints" / "last.ckpt"
    path.parent.mkdir()
    io.save_checkpoint({"state_dict": {"w": torch.zeros(1000)}, "global_step": 1}, path)
    real_rename = os.rename

    def other_file_system(src, dst, *args, **kwargs):
        if Path(dst) == path:
            raise OSError(errno.EXDEV, "Invalid cross-device link")
        return real_rename(src, dst, *args, **kwargs)

    def fills_up(src, dst, *args, **kwargs):
        with open(src, "rb") as fin, open(dst, "wb") as fout:
            fout.write(fin.read(1000))
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(os, "rename", other_file_system)
    monkeypatch.setattr(shutil, "copyfile", fills_up)
    with pytest.raises(OSError):
        io.save_checkpoint({"state_dict": {"w": torch.ones(1000)}, "global_step": 2}, path)
    monkeypatch.undo()
    assert torch.load(path, weights_only=True)["global_step"] == 1


# ------------------------------------------------------------- a real full and a real read-only file system

REAL_FS = r'''
import errno, json, os, subprocess, sys
from pathlib import Path
import numpy as np, torch
from hydra import compose, initialize_config_dir
from matgns.tasks import preflight as pf
from matgns.atomic import write_json
from matgns.data.store import part_exists, write_part
from matgns.data.trajectory import Trajectory

disk, root = Path(sys.argv[1]), sys.argv[2]
out = {}
def traj(seed, frames):
    rng = np.random.default_rng(seed)
    return Trajectory("traj_00000", rng.random((frames, 400, 2), dtype=np.float32), np.full(400, 6),
                      scene={"H0": 0.2, "L0": 0.2, "g": 9.81, "frame_dt": 0.0025})
with initialize_config_dir(config_dir=root + "/conf", version_base="1.3"):
    cfg = compose("train", overrides=["experiment=smoke", f"paths.output_dir={disk}/run", f"paths.data_dir={disk}/d"])
try:
    pf.preflight(cfg, "train")
except pf.PreflightError as err:
    out["preflight_full"] = [err.errno, str(err)]
summary = write_json(disk / "summary.json", {"step": 1})
try:
    write_json(summary, {"step": 2, "big": list(range(400_000))})  # ~3 MB into 1 MiB
except OSError as err:
    out["json_error"] = err.errno
out["json_intact"] = json.loads(summary.read_text()) == {"step": 1}
part = write_part(disk / "parts", traj(0, 20))  # 64 kB
try:
    write_part(disk / "parts", traj(1, 400))  # 1.3 MB
except OSError as err:
    out["part_error"] = str(err)[:200]
out["part_intact"] = part_exists(disk / "parts", "traj_00000")
out["leftovers"] = sorted(p.name for p in disk.rglob(".*"))
from lightning.fabric.plugins.io.torch_io import TorchCheckpointIO  # its temp file: the system temp folder
ckpt = disk / "last.ckpt"
TorchCheckpointIO().save_checkpoint({"w": torch.zeros(10), "step": 1}, ckpt)
for f in disk.rglob("*.json"):
    f.unlink()
try:
    TorchCheckpointIO().save_checkpoint({"w": torch.zeros(400_000), "step": 2}, ckpt)  # 1.6 MB
except Exception as err:
    out["ckpt_error"] = type(err).__name__
try:
    out["ckpt_after"] = torch.load(ckpt, weights_only=True)["step"]
except Exception as err:
    out["ckpt_after"] = f"unreadable: {type(err).__name__}"
subprocess.run(["mount", "-o", "remount,ro", str(disk)], check=True)
try:
    pf.preflight(cfg, "train")
except pf.PreflightError as err:
    out["preflight_ro"] = [err.errno, str(err)]
print("RESULT " + json.dumps(out))
'''


def _unshare_works() -> bool:
    if shutil.which("unshare") is None or shutil.which("mount") is None:
        return False
    return subprocess.run(["unshare", "-r", "-m", "true"], capture_output=True).returncode == 0


@pytest.mark.skipif(not _unshare_works(), reason="needs unprivileged user and mount namespaces (unshare -r -m)")
def test_a_real_1_mib_disk_and_a_real_read_only_one(tmp_path):
    """A 1 MiB tmpfs in a private mount namespace: the preflight sees the real free space, real ENOSPC hits our
    atomic writers mid-write (the previous files survive, no temp file is left), and after a read-only remount
    the probe write fails with EROFS. Also records what Lightning's checkpoint save does there (see the report)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    (tmp_path / "script.py").write_text(REAL_FS)
    proc = subprocess.run(["unshare", "-r", "-m", "sh", "-c", f'mount -t tmpfs -o size=1m tmpfs "{disk}" && '
                           f'exec "{sys.executable}" "{tmp_path / "script.py"}" "{disk}" "{ROOT}"'],
                          capture_output=True, text=True, timeout=300, env=os.environ | {"PROJECT_ROOT": str(ROOT)})
    assert proc.returncode == 0, proc.stderr[-4000:]
    out = json.loads(proc.stdout.split("RESULT ", 1)[1])
    code, message = out["preflight_full"]
    assert code == errno.ENOSPC and f"file system of {disk}/run has 1.0 MiB free" in message, message
    assert f"dataset (generated first) {disk}/d/smoke_cpu (set by dataset_dir (paths.data_dir))" in message
    assert out["json_error"] == errno.ENOSPC and out["json_intact"]
    assert "part_error" in out and out["part_intact"] and out["leftovers"] == []
    code, message = out["preflight_ro"]
    assert code == errno.EROFS and f"cannot write the run folder {disk}/run" in message
    assert "Read-only file system" in message
    print("Lightning checkpoint save on a full disk (temp in the system temp folder):", out["ckpt_error"],
          "-> previous last.ckpt:", out["ckpt_after"])


@pytest.mark.skipif(not _unshare_works(), reason="needs unprivileged user and mount namespaces (unshare -r -m)")
@pytest.mark.parametrize("fault, mount", [
    ("full", 'mount -t tmpfs -o size=1m tmpfs "$0" && dd if=/dev/zero of="$0/filler" bs=64k 2>/dev/null; exec "$@"'),
    ("read-only", 'mount -t tmpfs -o ro tmpfs "$0" && exec "$@"'),
])  # fmt: skip
def test_a_run_folder_hydra_cannot_write_fails_naming_it(tmp_path, fault, mount):
    """Hydra saves the composed config into the run folder before the task starts; on a full or read-only disk that
    was a bare OSError from inside Hydra naming no folder (the fault campaign found it). The run-folder callback
    probes it first: exit 1 and a message naming the folder and hydra.run.dir."""
    disk = tmp_path / "disk"
    disk.mkdir()
    run = disk / "run"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "experiment=smoke", f"hydra.run.dir={run}"]
    proc = subprocess.run(["unshare", "-r", "-m", "sh", "-c", mount, str(disk), *cmd],
                          capture_output=True, text=True, timeout=120, env=os.environ | {"PROJECT_ROOT": str(ROOT)})
    assert proc.returncode == 1, proc.stderr[-3000:]
    expected = "No space left on device" if fault == "full" else "Read-only file system"
    assert f"cannot write the run folder {run} (set by hydra.run.dir): {expected}" in proc.stderr, proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr
