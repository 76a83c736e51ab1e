"""Generation under faults: SIGKILL during real part and split-file writes, resume, sharded generation + merge,
and a damaged finished dataset refused by the loader (file and trajectory named)."""

from __future__ import annotations

import json
import logging
import os
import random
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from matgns.data.datamodule import GNSDataModule
from matgns.data.store import DatasetError, TrajectoryStore, part_problem
from matgns.tasks.generate import run_generate
from matgns.workflows import generation

pytestmark = pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs POSIX SIGKILL")

ROOT = Path(__file__).resolve().parents[1]
NAME = "faults"
# 8 trajectories (6 train, 1 valid, 1 test) of 60 frames in 4 fixed solver batches of 2: ~1 s of simulation.
OVERRIDES = ["experiment=smoke", f"data.name={NAME}", "data.splits.train.per_value=6", "mpm.num_frames=60",
             "batch_size=2", "workers=1", "progress=false"]  # fmt: skip
N_TRAJ = 8


def compose_generate(*overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("generate", overrides=list(overrides))


def plan_dicts(data_dir: Path) -> tuple[dict, dict]:
    cfg = compose_generate(*OVERRIDES, f"paths.data_dir={data_dir}")
    return OmegaConf.to_container(cfg.data, resolve=True), OmegaConf.to_container(cfg.mpm, resolve=True)


def generate_cmd(data_dir: Path, run: str, *extra: str) -> list[str]:
    return [sys.executable, str(ROOT / "generate.py"), *OVERRIDES, f"paths.data_dir={data_dir}",
            f"hydra.run.dir={data_dir / 'runs' / run}", *extra]  # fmt: skip


def env() -> dict[str, str]:
    return os.environ | {"PROJECT_ROOT": str(ROOT)}


@pytest.fixture(scope="module")
def reference(tmp_path_factory) -> Path:
    """The uninterrupted, unsharded dataset (in this process)."""
    data_dir = tmp_path_factory.mktemp("reference")
    data, mpm = plan_dicts(data_dir)
    out = data_dir / f"{NAME}_cpu"
    generation.generate_dataset(data, mpm, out, workers=1, batch_size=2, progress=False)
    return out


def assert_same_dataset(got: Path, want: Path) -> None:
    assert json.loads((got / "metadata.json").read_text()) == json.loads((want / "metadata.json").read_text())
    for split in ("train", "valid", "test"):
        with TrajectoryStore(got / f"{split}.h5", verify=True) as a, TrajectoryStore(want / f"{split}.h5") as b:
            assert a.names == b.names
            assert a.metadata == b.metadata
            for x, y in zip(a, b, strict=True):
                assert x.positions.tobytes() == y.positions.tobytes(), f"{split}/{x.name} differs"
                assert np.array_equal(x.particle_type, y.particle_type)
                assert x.material == y.material and x.scene == y.scene


WRITES = (".traj_", ".train.h5.", ".valid.h5.", ".test.h5.", ".metadata.json.")  # temporaries of dataset files


def temp_files(out: Path, ours: bool = False) -> list[Path]:
    """Temporaries under ``out``; ``ours``: only those of part / split / metadata writes (not e.g. the
    preflight's write probes, which a kill can leave as well)."""
    found = sorted(out.rglob(".*.tmp")) if out.exists() else []
    return [p for p in found if p.name.startswith(WRITES)] if ours else found


def assert_nothing_half_written(out: Path) -> dict[str, int]:
    """Every file under a final name is whole: parts complete + checksum-valid, split files verify, JSON parses.
    Returns the parts' mtimes (to check later that finished parts are kept untouched)."""
    mtimes = {}
    for path in sorted(out.rglob("*.h5")) if out.exists() else []:
        if path.name.startswith("."):
            continue
        if path.parent.parent.name == "parts":
            assert part_problem(path.parent, path.stem) is None, path
            mtimes[f"{path.parent.name}/{path.stem}"] = path.stat().st_mtime_ns
        else:
            with TrajectoryStore(path, verify=True) as store:
                assert len(store) > 0
    for path in out.rglob("*.json") if out.exists() else []:
        if not path.name.startswith("."):
            json.loads(path.read_text())
    return mtimes


def kill_at_write(cmd: list[str], out: Path, nth: int = 1, prefix: str = ".", then: float = 0.0
                  ) -> tuple[int, str | None]:  # fmt: skip
    """Start ``cmd``; SIGKILL its process group as soon as the ``nth`` new temporary file whose name starts with
    ``prefix`` appears (a write in progress: parts, split files, metadata.json), or ``then`` seconds after that.
    Returns (returncode, the temporary that triggered the kill)."""
    stale = {p.name for p in temp_files(out, ours=True)}
    folders = [out / "parts" / s for s in ("train", "valid", "test")] + [out]
    proc = subprocess.Popen(cmd, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # fmt: skip
    seen: list[str] = []
    try:
        while proc.poll() is None:
            for folder in folders:
                try:
                    with os.scandir(folder) as entries:
                        for e in entries:
                            if e.name.endswith(".tmp") and e.name.startswith(WRITES) and e.name not in stale \
                                    and e.name not in seen:  # fmt: skip
                                seen.append(e.name)
                except FileNotFoundError:
                    continue
            hits = [n for n in seen if n.startswith(prefix)]
            if len(hits) >= nth:
                time.sleep(then)
                os.killpg(proc.pid, signal.SIGKILL)
                break
            time.sleep(0.001)  # a write takes >= 5 ms here (fsync); a busy loop would starve the writer on 1-2 cores
        proc.wait(timeout=120)
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    hits = [n for n in seen if n.startswith(prefix)]
    return proc.returncode, (hits[nth - 1] if len(hits) >= nth else None)


def test_sigkill_during_writes_then_resume_gives_the_uninterrupted_dataset(tmp_path, reference):
    out = tmp_path / f"{NAME}_cpu"
    rng = random.Random(6)
    # Kill at the 1st part write, at the 2nd (between the two parts of a batch), at a random time once writing has
    # begun (mid-simulation or mid-write), then in the split-file assembly that follows the last part.
    attempts = [{"nth": 1, "prefix": ".traj_"}, {"nth": 2, "prefix": ".traj_"},
                {"nth": 1, "prefix": ".traj_", "then": rng.uniform(0.0, 0.1)},
                {"prefix": (".train.h5.", ".valid.h5.", ".test.h5.")}]  # fmt: skip
    kept: dict[str, int] = {}
    mid_write = []
    for attempt, how in enumerate(attempts):
        rc, temp = kill_at_write(generate_cmd(tmp_path, f"attempt{attempt}"), out, **how)
        assert rc in (-signal.SIGKILL, 0), f"attempt {attempt}: generate.py failed with {rc}"
        left = [p.name for p in temp_files(out, ours=True)]
        if rc != 0 and temp is not None and temp in left:
            mid_write.append(temp)  # killed between creating the temporary and renaming it: mid-write
        # at most one temporary is left (the one being written); older ones were cleaned by the rerun
        assert len(left) <= 1, left
        now = assert_nothing_half_written(out)
        for key, mtime in kept.items():
            assert now.get(key) == mtime, f"attempt {attempt}: finished part {key} was rewritten or lost"
        kept = now
        assert rc != 0, f"attempt {attempt} ({how}) finished before its kill; kills so far {mid_write}"
    assert any(name.startswith(".traj_") for name in mid_write), f"no kill landed inside a part write: {mid_write}"
    assert any(name.startswith((".train.h5.", ".valid.h5.", ".test.h5.")) for name in mid_write), \
        f"no kill landed inside the split assembly: {mid_write}"  # fmt: skip
    assert len(kept) == N_TRAJ

    result = subprocess.run(generate_cmd(tmp_path, "final"), env=env(), capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr[-3000:]
    assert f"{N_TRAJ} of {N_TRAJ} planned trajectories already complete (kept), simulating 0" in result.stdout
    assert temp_files(out) == [], "temporaries of killed writers must be cleaned"
    assert not (out / "parts").exists()
    assert_same_dataset(out, reference)


def test_resume_after_a_partial_batch_keeps_its_part_and_matches(tmp_path, reference, monkeypatch, caplog):
    """A batch killed between its two part writes: the rerun simulates that batch (same batch, same numbers)
    but keeps the finished part on disk; parts in the batch-of-1 layout are refused."""
    out = tmp_path / f"{NAME}_cpu"
    data, mpm = plan_dicts(tmp_path)
    caplog.set_level(logging.INFO, logger="matgns")
    written = generation.simulate_parts(data, mpm, out, workers=1, batch_size=2, progress=False, shard=0,
                                        num_shards=4)  # fmt: skip
    assert written == ["train/traj_00000", "train/traj_00001"]
    # The return mapping's apex fallbacks are counted: none here, and the run says so.
    assert "return mapping: 0 apex fallbacks (no admissible active set) in the 2 trajectories" in caplog.text
    (out / "parts" / "train" / "traj_00001.h5").unlink()  # as if killed after the first part of the batch
    kept = out / "parts" / "train" / "traj_00000.h5"
    kept_mtime = kept.stat().st_mtime_ns
    with pytest.raises(ValueError, match=r"batch_size=1 but the parts .* batches of 2"):
        generation.simulate_parts(data, mpm, out, workers=1, batch_size=1, progress=False)
    batches = []
    real = generation._simulate_batch

    def spy(job):
        batches.append(([s.name for s in job[0]], sorted(job[4])))
        return real(job)

    monkeypatch.setattr(generation, "_simulate_batch", spy)
    written = generation.simulate_parts(data, mpm, out, workers=1, batch_size=2, progress=False)
    assert batches[0] == (["traj_00000", "traj_00001"], ["train/traj_00001"]), "the batch is rerun whole"
    assert len(batches) == 4 and "train/traj_00000" not in written
    assert kept.stat().st_mtime_ns == kept_mtime, "the finished part of the batch must not be rewritten"
    generation.merge_dataset(data, mpm, out)
    assert_same_dataset(out, reference)


def test_two_shards_in_parallel_then_merge_equals_the_unsharded_dataset(tmp_path, reference):
    out = tmp_path / f"{NAME}_cpu"
    cmds = [generate_cmd(tmp_path, f"shard{i}", f"shard={i}", "num_shards=2") for i in range(2)]
    procs = [subprocess.Popen(c, env=env(), stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True) for c in cmds]
    logs = [p.communicate(timeout=300)[0] for p in procs]
    for i, (proc, log) in enumerate(zip(procs, logs)):
        assert proc.returncode == 0, log[-3000:]
        assert f"shard {i} of 2: 0 of 4 planned trajectories already complete (kept), simulating 4 in 2 batch" in log
    assert not list(out.glob("*.h5")) and not (out / "metadata.json").exists(), "a shard must not assemble"
    record = json.loads((out / "parts" / "plan.json").read_text())
    assert record["num_shards"] == 2 and record["batch_size"] == 2
    parts = sorted(str(p.relative_to(out / "parts")) for p in (out / "parts").rglob("*.h5"))
    assert len(parts) == N_TRAJ and temp_files(out) == []

    # A copy with shard 1's parts missing and one of shard 0's damaged: the merge refuses and writes nothing.
    broken = tmp_path / "broken" / f"{NAME}_cpu"
    shutil.copytree(out / "parts", broken / "parts")
    data, mpm = plan_dicts(tmp_path / "broken")
    batches = generation.plan_batches(generation.plan_dataset(data, mpm), 2)
    shard1 = [f"{s.split}/{s.name}" for k, b in enumerate(batches) if k % 2 == 1 for s in b]
    for key in shard1:
        (broken / "parts" / f"{key}.h5").unlink()
    flip_positions_byte(broken / "parts" / "train" / "traj_00000.h5", "traj_00000")
    before = sorted(p.name for p in broken.rglob("*"))
    with pytest.raises(DatasetError) as info:
        generation.merge_dataset(data, mpm, broken)
    msg = str(info.value)
    assert f"{len(shard1) + 1} of {N_TRAJ} planned trajectories" in msg and "nothing was written" in msg
    for key in shard1:
        assert f"{key} (shard 1): missing" in msg
    assert "train/traj_00000 (shard 0): damaged" in msg and "sha256" in msg
    assert "rerun shard(s) [0, 1]" in msg
    assert sorted(p.name for p in broken.rglob("*")) == before, "a refused merge must write nothing"

    result = subprocess.run(generate_cmd(tmp_path, "merge", "merge=true"), env=env(), capture_output=True, text=True,
                            timeout=300)  # fmt: skip
    assert result.returncode == 0, result.stderr[-3000:]
    assert not (out / "parts").exists() and temp_files(out) == []
    assert_same_dataset(out, reference)
    # a shard started again after the merge (a requeued job) finds the dataset complete and does nothing
    assert generation.simulate_parts(*plan_dicts(tmp_path), out, workers=1, batch_size=2, progress=False, shard=0,
                                     num_shards=2) == []  # fmt: skip
    assert not (out / "parts").exists()


@pytest.mark.parametrize(
    "overrides, match",
    [
        (["shard=2", "num_shards=2"], r"shard=2 is outside the allowed range 0..1"),
        (["shard=-1", "num_shards=2"], r"shard=-1 is outside the allowed range 0..1"),
        (["shard=0", "num_shards=0"], r"num_shards=0 is outside the allowed range >= 1"),
        (["num_shards=3"], r"num_shards=3 needs shard=0..2"),
        (["shard=0", "num_shards=2", "merge=true"], r"shard=0 and merge=true"),
        (["shard=one", "num_shards=2"], r"shard='one' must be an integer"),
        (["batch_size=0"], r"batch_size=0 is outside the allowed range >= 1"),
    ],
)
def test_bad_sharding_values_fail_before_any_work(tmp_path, overrides, match):
    cfg = compose_generate(*OVERRIDES, f"paths.data_dir={tmp_path}", *overrides)
    with pytest.raises(ValueError, match=match):
        run_generate(cfg)
    assert list(tmp_path.iterdir()) == [], "nothing may be created before the values are checked"


def test_shard_with_another_shard_count_is_refused(tmp_path):
    data, mpm = plan_dicts(tmp_path)
    out = tmp_path / f"{NAME}_cpu"
    generation.simulate_parts(data, mpm, out, workers=1, batch_size=2, progress=False, shard=3, num_shards=4)
    with pytest.raises(ValueError, match=r"num_shards=3 but .*plan.json records shards of num_shards=4"):
        generation.simulate_parts(data, mpm, out, workers=1, batch_size=2, progress=False, shard=0, num_shards=3)


def flip_positions_byte(path: Path, name: str, frame: int = 5) -> None:
    """Flip one byte inside the stored positions of trajectory ``name`` (chunk of ``frame``), as bit rot would."""
    with h5py.File(path, "r") as f:
        info = f[name]["positions"].id.get_chunk_info(frame)
        offset = info.byte_offset + info.size // 2
    with open(path, "r+b") as fh:
        fh.seek(offset)
        byte = fh.read(1)
        fh.seek(offset)
        fh.write(bytes([byte[0] ^ 0x40]))


def test_loader_refuses_a_damaged_train_file_naming_file_and_trajectory(tmp_path, reference):
    folder = tmp_path / "damaged"
    shutil.copytree(reference, folder)
    dm = GNSDataModule(folder, num_workers=0)
    dm.setup("fit")
    assert np.isfinite(next(iter(dm.train_dataloader()))["position_seq"].numpy()).all()

    flip_positions_byte(folder / "train.h5", "traj_00003")
    with pytest.raises(DatasetError) as info:
        GNSDataModule(folder, num_workers=0).setup("fit")
    msg = str(info.value)
    assert str(folder / "train.h5") in msg and "'traj_00003'" in msg and "sha256 checksum mismatch" in msg
    # opting out of the check is explicit, and the store still refuses the whole-trajectory read
    GNSDataModule(folder, num_workers=0, verify_checksums=False).setup("fit")
    with TrajectoryStore(folder / "train.h5") as store, pytest.raises(DatasetError, match="traj_00003"):
        store.read("traj_00003")


def test_pool_workers_die_with_a_killed_parent(tmp_path):
    """SIGKILL to the main process only (not its group): its simulation workers must die with it at once, not
    finish their batch and write parts into a folder that a rerun now owns (PR_SET_PDEATHSIG; Linux)."""
    if not sys.platform.startswith("linux"):
        pytest.skip("PR_SET_PDEATHSIG is Linux-only")
    out = tmp_path / f"{NAME}_cpu"
    # 400 frames: a batch takes about a second, far longer than a worker may survive its parent
    cmd = generate_cmd(tmp_path, "pool", "workers=2", "batch_size=1", "mpm.num_frames=400")
    proc = subprocess.Popen(cmd, env=env(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                            start_new_session=True)  # fmt: skip
    parts = out / "parts" / "train"
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and proc.poll() is None and not list(parts.glob("traj_*.h5")):
        time.sleep(0.005)
    assert proc.poll() is None, "finished before the kill"
    os.kill(proc.pid, signal.SIGKILL)  # the parent only; the workers are its children in the same group
    proc.wait()
    at_kill = sorted(p.name for p in parts.glob("traj_*.h5"))
    time.sleep(0.5)
    alive = live_group_members(proc.pid)
    if alive:
        os.killpg(proc.pid, signal.SIGKILL)
    assert not alive, f"simulation workers {alive} outlived their killed parent by 0.5 s"
    time.sleep(1.5)
    assert sorted(p.name for p in parts.glob("traj_*.h5")) == at_kill, "a part was written after the parent died"


def live_group_members(pgid: int) -> list[int]:
    """Processes of group ``pgid`` that still run (dead ones wait as zombies until init reaps them)."""
    alive = []
    for stat in Path("/proc").glob("[0-9]*/stat"):
        try:
            fields = stat.read_text().rpartition(")")[2].split()
        except OSError:
            continue
        if int(fields[2]) == pgid and fields[0] != "Z":
            alive.append(int(stat.parent.name))
    return alive


def test_the_same_shard_twice_a_whole_run_beside_shards_and_an_early_merge_are_refused(tmp_path):
    """Locks, not races: each case fails at once (the lock holder here stands for another process)."""
    from matgns.atomic import LockedError, file_lock

    data, mpm = plan_dicts(tmp_path)
    out = tmp_path / "out"
    run = {"workers": 1, "batch_size": 2, "progress": False}
    shard_lock = generation.lock_path(out, "shard-1-of-2")
    with file_lock(shard_lock), pytest.raises(LockedError, match="shard 1 of 2 .* already running"):
        generation.simulate_parts(data, mpm, out, shard=1, num_shards=2, **run)
    with file_lock(generation.lock_path(out), shared=True):  # a shard is running
        with pytest.raises(LockedError, match="being generated by another process"):
            generation.simulate_parts(data, mpm, out, **run)
        with pytest.raises(LockedError, match="still generating; merge when they have finished"):
            generation.merge_dataset(data, mpm, out, batch_size=2)
    assert not (out / "parts").exists()  # nothing was simulated or assembled
