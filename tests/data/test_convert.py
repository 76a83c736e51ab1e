"""Whole-dataset conversion both ways: matgns HDF5 -> reference npz -> matgns HDF5 is lossless."""

import json

import numpy as np
import pytest

from matgns.data.convert import hdf5_to_npz, main, npz_to_hdf5
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import DatasetError, TrajectoryStore, assemble_split, write_metadata_json, write_part
from matgns.data.trajectory import SAND_TYPE, Trajectory


def make_dataset(folder, vary="friction_angle"):
    rng = np.random.default_rng(0)
    trajs = {}
    for split, count in (("train", 3), ("test", 2)):
        trajs[split] = []
        for k in range(count):
            x0 = rng.uniform(0.1, 0.5, size=(40, 2))
            t = np.arange(12)[:, None, None] * 0.0025
            positions = x0[None] + np.array([0.05, -0.5 * 9.81 * 0.01])[None, None] * (t / 0.0025) ** 2 * 1e-3
            trajs[split].append(Trajectory(
                name=f"traj_{k:05d}", positions=positions, particle_type=np.full(40, SAND_TYPE),
                material={"friction_angle": 20.0 + 5 * k, "cohesion": 100.0},
                scene={"H0": 0.3, "L0": 0.3, "g": 9.81, "frame_dt": 0.0025},
            ))  # fmt: skip
    stats = compute_stats(t.positions for t in trajs["train"])
    meta = build_metadata(stats, bounds=[[0.0, 1.0], [0.0, 1.0]], sequence_length=11, connectivity_radius=0.025,
                          dim=2, dt=0.0025, vary=vary)  # fmt: skip
    for split, items in trajs.items():
        for traj in items:
            write_part(folder / "parts" / split, traj)
        assemble_split(folder / "parts" / split, [t.name for t in items], folder / f"{split}.h5", meta)
    write_metadata_json(folder / "metadata.json", meta)
    return trajs


def test_hdf5_npz_hdf5_round_trip_keeps_positions_and_friction(tmp_path):
    trajs = make_dataset(tmp_path / "ours")
    npz_dir = hdf5_to_npz(tmp_path / "ours")
    assert sorted(p.name for p in npz_dir.iterdir()) == ["metadata.json", "test.npz", "train.npz"]
    back = npz_to_hdf5(npz_dir, tmp_path / "back", allow_pickle=True)
    assert set(back) == {"train", "test"}
    with TrajectoryStore(back["train"], verify=True) as store:
        assert store.names == [t.name for t in trajs["train"]]
        for original, copy in zip(trajs["train"], store, strict=True):
            assert np.array_equal(copy.positions, original.positions)
            assert copy.material["friction_angle"] == pytest.approx(original.material["friction_angle"], abs=1e-9)
            assert copy.scene["inferred"] == "L0,H0,g"  # the reference format has no scene: what was assumed stays
    assert json.loads((tmp_path / "back" / "metadata.json").read_text())["vel_std"] == pytest.approx(
        json.loads((tmp_path / "ours" / "metadata.json").read_text())["vel_std"]
    )
    assert not (tmp_path / "back" / "parts").exists()


def test_reference_files_need_allow_pickle(tmp_path):
    make_dataset(tmp_path / "ours")
    npz_dir = hdf5_to_npz(tmp_path / "ours")
    with pytest.raises(DatasetError, match="allow_pickle"):
        npz_to_hdf5(npz_dir, tmp_path / "back")


def test_cohesion_sets_export_cohesion_and_the_cli_runs(tmp_path, capsys):
    make_dataset(tmp_path / "ours", vary="cohesion")
    main(["to-npz", str(tmp_path / "ours"), "--format", "plain"])
    assert "wrote" in capsys.readouterr().out
    main(["to-hdf5", str(tmp_path / "ours" / "npz"), str(tmp_path / "back"), "--material-feature", "cohesion"])
    with TrajectoryStore(tmp_path / "back" / "test.h5") as store:
        assert store.read(0).material["cohesion"] == pytest.approx(100.0)


def test_missing_splits_are_a_clear_error(tmp_path):
    with pytest.raises(FileNotFoundError, match="no split file"):
        hdf5_to_npz(tmp_path)
