"""HDF5 store: exact round trips, atomic/kill-safe part writing, and loud failures on damaged files."""

from __future__ import annotations

import json
import os
import pickle
import signal
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from matgns.data.store import (
    DatasetError,
    TrajectoryStore,
    assemble_split,
    atomic_write,
    clean_temp_files,
    part_exists,
    part_path,
    write_metadata_json,
    write_part,
)
from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE, Trajectory

SRC = Path(__file__).resolve().parents[2] / "src"


def make_traj(name: str, t: int = 12, n: int = 40, dim: int = 2, seed: int = 0) -> Trajectory:
    rng = np.random.default_rng(seed)
    types = np.full(n, SAND_TYPE)
    types[:3] = KINEMATIC_TYPE
    return Trajectory(
        name=name,
        positions=rng.normal(size=(t, n, dim)).astype(np.float32),
        particle_type=types,
        material={
            "friction_angle": 30.0 + seed,
            "cohesion": 0.0,
            "density": 1800.0,
            "youngs_modulus": 2.0e6,
            "poisson_ratio": 0.3,
            "tension_cutoff": 0.0,
            "dilatancy_angle": 0.0,
        },
        scene={"H0": 0.5, "L0": 0.2, "g": 9.81, "frame_dt": 0.0025, "seed": seed, "solver": "mls-mpm"},
    )


def assert_same(a: Trajectory, b: Trajectory) -> None:
    assert a.name == b.name
    assert a.positions.dtype == b.positions.dtype == np.float32
    assert a.positions.tobytes() == b.positions.tobytes()
    assert a.particle_type.dtype == b.particle_type.dtype == np.int64
    assert np.array_equal(a.particle_type, b.particle_type)
    assert a.material == b.material
    assert a.scene == b.scene
    for key, value in a.scene.items():
        assert type(b.scene[key]) is type(value), key


def make_split(tmp_path: Path, names: list[str], metadata: dict | None = None) -> Path:
    parts = tmp_path / "parts"
    for i, name in enumerate(names):
        write_part(parts, make_traj(name, seed=i))
    return assemble_split(parts, names, tmp_path / "train.h5", metadata or {"dim": 2})


def test_part_round_trip_is_exact(tmp_path: Path) -> None:
    traj = make_traj("traj_0", seed=3)
    path = write_part(tmp_path, traj, compression="gzip")
    assert path == tmp_path / "traj_0.h5" and part_exists(tmp_path, "traj_0")
    with TrajectoryStore(path) as store:
        assert store.names == ["traj_0"] and store.metadata == {}
        assert_same(traj, store.read(0))
    with h5py.File(path) as f:
        assert f["traj_0/positions"].chunks == (1, 40, 2)
    assert list(tmp_path.iterdir()) == [path]  # no temporaries left behind


def test_assemble_keeps_order_metadata_and_reads_lazily(tmp_path: Path) -> None:
    names = ["c", "a", "b"]
    meta = {"dim": 2, "vel_mean": [0.0, 1.5], "note": "x"}
    split = make_split(tmp_path, names, meta)
    with TrajectoryStore(split, verify=True) as store:
        assert store.names == names and len(store) == 3
        assert store.metadata == meta
        for i, name in enumerate(names):
            expected = make_traj(name, seed=i)
            assert_same(expected, store.read(name))
            assert_same(expected, store.read(i))
            part = store.read_positions(i, slice(2, 5))
            assert part.tobytes() == expected.positions[2:5].tobytes()
            assert store.num_frames(i) == 12
            store.verify(i)
        assert [t.name for t in store] == names
        with pytest.raises(KeyError):
            store.read("zzz")
        with pytest.raises(IndexError):
            store.read(3)


def test_assemble_missing_part_names_it(tmp_path: Path) -> None:
    parts = tmp_path / "parts"
    write_part(parts, make_traj("a"))
    out = tmp_path / "train.h5"
    with pytest.raises(DatasetError, match=r"b\.h5"):
        assemble_split(parts, ["a", "b"], out, {})
    assert not out.exists()


def test_assemble_damaged_part_names_it(tmp_path: Path) -> None:
    parts = tmp_path / "parts"
    write_part(parts, make_traj("a"))
    write_part(parts, make_traj("b", seed=1))
    with h5py.File(part_path(parts, "b"), "r+") as f:
        f["b/positions"][0, 0, 0] += 1.0
    out = tmp_path / "train.h5"
    with pytest.raises(DatasetError, match="'b'.*checksum"):
        assemble_split(parts, ["a", "b"], out, {})
    assert not out.exists() and list(tmp_path.glob(".*.tmp")) == []
    assert not part_exists(parts, "b") and part_exists(parts, "a")


def test_truncated_file_raises_naming_file(tmp_path: Path) -> None:
    split = make_split(tmp_path, ["a", "b"])
    data = split.read_bytes()
    split.write_bytes(data[: len(data) // 2])
    with pytest.raises(DatasetError, match=r"train\.h5"):
        TrajectoryStore(split)


def test_not_hdf5_raises(tmp_path: Path) -> None:
    bogus = tmp_path / "train.h5"
    bogus.write_bytes(b"this is not an HDF5 file" * 100)
    with pytest.raises(DatasetError, match=r"train\.h5.*HDF5"):
        TrajectoryStore(bogus)
    with pytest.raises(DatasetError, match="no such"):
        TrajectoryStore(tmp_path / "missing.h5")


def test_checksum_tamper_names_trajectory(tmp_path: Path) -> None:
    split = make_split(tmp_path, ["a", "b"])
    with h5py.File(split, "r+") as f:
        f["b/positions"][3, 7, 1] = 42.0
    with TrajectoryStore(split) as store:  # opening checks flags only
        assert_same(make_traj("a"), store.read("a"))
        with pytest.raises(DatasetError, match=r"train\.h5.*'b'.*checksum"):
            store.read("b")
        with pytest.raises(DatasetError, match="'b'"):
            store.verify(1)
        assert store.read_positions("b", slice(3, 4))[0, 7, 1] == 42.0  # partial reads stay possible
    with pytest.raises(DatasetError, match="'b'.*checksum"):
        TrajectoryStore(split, verify=True)


def test_missing_complete_flag_fails_open(tmp_path: Path) -> None:
    split = make_split(tmp_path, ["a", "b"])
    with h5py.File(split, "r+") as f:
        del f["a"].attrs["complete"]
    with pytest.raises(DatasetError, match=r"train\.h5.*'a'.*complete"):
        TrajectoryStore(split)


def test_part_exists_rejects_incomplete_or_garbage(tmp_path: Path) -> None:
    assert not part_exists(tmp_path, "x")
    (tmp_path / "x.h5").write_bytes(b"\x89HDF\r\n\x1a\n" + b"\0" * 50)
    assert not part_exists(tmp_path, "x")
    with h5py.File(tmp_path / "y.h5", "w") as f:  # a group without the complete flag
        f.create_dataset("y/positions", data=np.zeros((3, 2, 2), np.float32))
        f.create_dataset("y/particle_type", data=np.zeros(2, np.int64))
    assert not part_exists(tmp_path, "y")


def test_bad_names_rejected(tmp_path: Path) -> None:
    for bad in ["../evil", "a/b", ".hidden", ""]:
        with pytest.raises(ValueError):
            part_path(tmp_path, bad)


_KILL_SCRIPT = r"""
import os, sys, time
from pathlib import Path
import h5py, numpy as np
from matgns.data import store
from matgns.data.trajectory import Trajectory

mode, parts = sys.argv[1], Path(sys.argv[2])

def stall():
    print("STALLING", flush=True)
    time.sleep(120)

if mode == "before_complete":
    orig = h5py.AttributeManager.__setitem__
    def setitem(self, key, value):
        if key == "complete":
            stall()
        orig(self, key, value)
    h5py.AttributeManager.__setitem__ = setitem
elif mode == "mid_datasets":
    orig_cd = h5py.Group.create_dataset
    def create_dataset(self, name, *a, **k):
        if name == "particle_type":
            stall()
        return orig_cd(self, name, *a, **k)
    h5py.Group.create_dataset = create_dataset
else:
    os.replace = lambda *a: stall()

pos = np.random.default_rng(0).random((100, 3000, 2), dtype=np.float32)
store.write_part(parts, Trajectory("big", pos, np.full(3000, 6)))
print("FINISHED", flush=True)
"""


@pytest.mark.skipif(not hasattr(signal, "SIGKILL"), reason="needs POSIX SIGKILL")
@pytest.mark.parametrize("mode", ["mid_datasets", "before_complete", "before_rename"])
def test_killed_writer_leaves_no_valid_part(tmp_path: Path, mode: str) -> None:
    parts = tmp_path / "parts"
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(SRC), os.environ.get("PYTHONPATH", "")])}
    proc = subprocess.Popen(
        [sys.executable, "-c", _KILL_SCRIPT, mode, str(parts)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        env=env,
    )
    try:
        line = proc.stdout.readline()
        assert line.strip() == "STALLING", proc.stderr.read()
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert not (parts / "big.h5").exists()
    assert not part_exists(parts, "big")
    leftovers = list(parts.glob(".big.h5.*.tmp"))
    assert len(leftovers) == 1  # the kill really happened mid-write
    assert clean_temp_files(parts) == 1 and list(parts.iterdir()) == []
    # rerun (resume) in this process writes a complete part
    traj = Trajectory(
        "big", np.random.default_rng(0).random((100, 3000, 2), dtype=np.float32), np.full(3000, 6)
    )
    write_part(parts, traj)
    assert part_exists(parts, "big")
    with TrajectoryStore(part_path(parts, "big")) as store:
        assert store.read("big").positions.tobytes() == traj.positions.tobytes()


def test_atomic_write_failure_leaves_nothing(tmp_path: Path) -> None:
    target = tmp_path / "out.bin"
    target.write_text("old")

    def failing(tmp: Path) -> None:
        tmp.write_text("half")
        raise RuntimeError("boom")

    with pytest.raises(RuntimeError):
        atomic_write(target, failing)
    assert target.read_text() == "old" and sorted(p.name for p in tmp_path.iterdir()) == ["out.bin"]


def test_write_metadata_json_handles_numpy(tmp_path: Path) -> None:
    meta = {"dim": np.int64(2), "vel_mean": np.array([0.5, -1.0]), "dt": np.float32(0.25), "name": "x"}
    path = write_metadata_json(tmp_path / "sub" / "metadata.json", meta)
    assert json.loads(path.read_text()) == {"dim": 2, "vel_mean": [0.5, -1.0], "dt": 0.25, "name": "x"}
    assert [p.name for p in path.parent.iterdir()] == ["metadata.json"]


def test_store_pickles_without_handle_and_reopens(tmp_path: Path) -> None:
    split = make_split(tmp_path, ["a", "b"], {"dim": 2})
    with TrajectoryStore(split) as store:
        clone = pickle.loads(pickle.dumps(store))  # what a spawned DataLoader worker receives
    assert clone.names == ["a", "b"] and clone.metadata == {"dim": 2}
    assert_same(make_traj("b", seed=1), clone.read("b"))
    clone.close()
    clone.close()
