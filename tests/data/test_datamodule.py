"""GNSDataModule: split discovery (HDF5 / npz), selection, normalization, loaders and error messages."""

import json
import logging
import math

import numpy as np
import pytest
import torch

from matgns.data.convert import hdf5_to_npz
from matgns.data.datamodule import GNSDataModule
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import DatasetError, assemble_split, write_metadata_json, write_part
from matgns.data.trajectory import SAND_TYPE, Trajectory

FRAME_DT = 0.01


def make_dataset(folder, splits=None, dim=2, frames=None):
    """train: 3 trajectories at 20 deg then 3 at 40 deg, then 1 more at 20 deg; valid/test: one per angle.
    ``frames``: {split: [frames of each trajectory]} (default 16 each)."""
    splits = splits or {"train": [20.0] * 3 + [40.0] * 3 + [20.0], "valid": [20.0, 40.0], "test": [30.0]}
    rng = np.random.default_rng(0)
    all_trajs = {}
    for split, angles in splits.items():
        trajs = []
        for k, phi in enumerate(angles):
            n = 4 + k  # graphs of different sizes
            x0 = rng.uniform(0.1, 0.4, size=(n, 2))
            t = np.arange((frames or {}).get(split, [16] * len(angles))[k])[:, None, None]
            trajs.append(Trajectory(
                name=f"traj_{k:05d}", positions=x0[None] - 1e-4 * t**2 * np.array([0.0, 1.0]),
                particle_type=np.full(n, SAND_TYPE), material={"friction_angle": phi, "cohesion": 100.0},
                scene={"H0": 0.4, "L0": 0.3, "g": 10.0, "frame_dt": FRAME_DT},
            ))  # fmt: skip
        all_trajs[split] = trajs
    stats = compute_stats(t.positions for t in all_trajs["train"])
    meta = build_metadata(stats, bounds=[[0.0, 1.0], [0.0, 1.0]], sequence_length=15, connectivity_radius=0.05,
                          dim=2, dt=FRAME_DT, vary="friction_angle")  # fmt: skip
    for split, trajs in all_trajs.items():
        for traj in trajs:
            write_part(folder / "parts" / split, traj)
        assemble_split(folder / "parts" / split, [t.name for t in trajs], folder / f"{split}.h5", meta)
    if dim != 2:
        meta = dict(meta, dim=dim, **{k: meta[k] + [0.0] for k in ("vel_mean", "vel_std", "acc_mean", "acc_std")},
                    bounds=meta["bounds"] + [[0.0, 1.0]])  # fmt: skip
    write_metadata_json(folder / "metadata.json", meta)
    return all_trajs


@pytest.fixture(scope="module")
def dataset(tmp_path_factory):
    folder = tmp_path_factory.mktemp("ds")
    trajs = make_dataset(folder)
    return folder, trajs


def test_setup_builds_train_val_test(dataset, caplog):
    folder, trajs = dataset
    dm = GNSDataModule(folder, num_workers=0, material_keys=("tan_phi",))
    assert dm.format == "hdf5" and dm.metadata["dim"] == 2
    with caplog.at_level(logging.INFO, logger="matgns.data.datamodule"):
        dm.setup("fit")
    assert "70 samples" in caplog.text and "window full" in caplog.text  # 7 trajectories x (16 - 6) frames
    assert len(dm.train_dataset) == 70 and len(dm.val_dataset) == 2 and dm.test_dataset is None
    dm.setup("test")
    assert len(dm.test_dataset) == 1
    stats = dm.normalization_stats
    assert set(stats) == {"vel_mean", "vel_std", "acc_mean", "acc_std"}
    assert stats["vel_std"].dtype == torch.float32 and stats["vel_std"].shape == (2,)
    assert torch.allclose(stats["acc_mean"], torch.tensor(dm.metadata["acc_mean"], dtype=torch.float32))
    batch = next(iter(dm.train_dataloader()))
    assert batch["position_seq"].shape[1:] == (6, 2) and batch["material"].shape == (2, 1)
    assert batch["ptr"][-1] == batch["position_seq"].shape[0] == batch["n_particles"].sum()
    val = next(iter(dm.val_dataloader()))
    assert val["positions"].shape == (16, 4, 2) and val["name"] == ["traj_00000"]
    test = next(iter(dm.test_dataloader()))
    assert test["material"].shape == (1, 1)
    assert not dm.pin_memory or torch.cuda.is_available()


def test_material_normalization_is_fitted_on_distinct_train_values(dataset):
    folder, _ = dataset
    dm = GNSDataModule(folder, num_workers=0, material_keys=("tan_phi", "cohesion"))
    dm.setup("fit")
    t20, t40 = math.tan(math.radians(20.0)), math.tan(math.radians(40.0))
    mean, std = dm.material_normalization["tan_phi"]
    assert mean == pytest.approx((t20 + t40) / 2) and std == pytest.approx((t40 - t20) / 2)  # not weighted 4:3
    assert dm.material_normalization["cohesion"] == (0.1, 1e-8)
    item = dm.train_dataset[0]  # 20 deg -> -1 after normalization; cohesion -> 0
    assert item["material"].tolist() == pytest.approx([-1.0, 0.0], abs=1e-5)
    # the test split (30 deg) uses the train normalization
    dm.setup("test")
    assert dm.test_dataset[0]["material"][0].item() == pytest.approx((math.tan(math.radians(30.0)) - mean) / std)
    assert dm.state_dict()["material_normalization"] == dm.material_normalization
    # a given normalization (from a checkpoint) is used as is
    given = {"tan_phi": (0.0, 1.0), "cohesion": (0.0, 1.0)}
    dm2 = GNSDataModule(folder, num_workers=0, material_keys=("tan_phi", "cohesion"), material_normalization=given)
    dm2.setup("fit")
    assert dm2.material_normalization == given
    assert dm2.train_dataset[0]["material"].tolist() == pytest.approx([t20, 0.1], rel=1e-6)
    # no material keys: nothing to fit
    dm3 = GNSDataModule(folder, num_workers=0)
    dm3.setup("fit")
    assert dm3.material_normalization is None and dm3.train_dataset[0]["material"].shape == (0,)


def test_resuming_a_checkpoint_of_another_material_normalization_is_refused(dataset):
    """It used to continue with this run's normalization (a warning only): the material input changed mid-run."""
    folder, _ = dataset
    dm = GNSDataModule(folder, num_workers=0, material_keys=("tan_phi",))
    dm.setup("fit")
    dm.load_state_dict(dm.state_dict())  # the same normalization: resumes
    stored = dm.state_dict() | {"material_normalization": {"tan_phi": [0.5, 0.1]}, "materials": [20.0]}
    with pytest.raises(ValueError, match="normalised the material as") as info:
        dm.load_state_dict(stored)
    text = str(info.value)
    assert "(0.5, 0.1)" in text and str(dm.material_normalization) in text and "'materials': [20.0]" in text
    assert "another hydra.run.dir" in text and "material_normalization=" in text  # how to go on
    norm = {"tan_phi": [0.5, 0.1]}
    given = GNSDataModule(folder, num_workers=0, material_keys=("tan_phi",), material_normalization=norm)
    given.setup("fit")
    given.load_state_dict(stored)  # the checkpoint's normalization given: resumes with it


def test_n_per_material_keeps_the_first_n_of_each_material(dataset):
    folder, _ = dataset
    dm = GNSDataModule(folder, num_workers=0, n_per_material=2)
    dm.setup("fit")
    assert dm.train_dataset.names == ["traj_00000", "traj_00001", "traj_00003", "traj_00004"]
    assert len(dm.train_dataset) == 40
    dm = GNSDataModule(folder, num_workers=0, n_per_material=4)  # 20 deg has 4, 40 deg only 3
    dm.setup("fit")
    assert len(dm.train_dataset.names) == 7
    with pytest.raises(ValueError, match="n_per_material"):
        GNSDataModule(folder, n_per_material=0)


def test_material_selects_one_material_in_every_split(dataset):
    """material=40: train and valid keep only the 40 deg trajectories; the normalisation sees only 40 deg."""
    folder, _ = dataset
    dm = GNSDataModule(folder, num_workers=0, materials=40, n_per_material=2, material_keys=("tan_phi",))
    dm.setup("fit")
    assert dm.train_dataset.names == ["traj_00003", "traj_00004"]
    assert [dm.val_dataset[i]["name"] for i in range(len(dm.val_dataset))] == ["traj_00001"]
    assert dm.material_normalization["tan_phi"][0] == pytest.approx(math.tan(math.radians(40.0)))
    both = GNSDataModule(folder, num_workers=0, materials=[20.0, 40.0])
    both.setup("fit")
    assert len(both.train_dataset.names) == 7
    with pytest.raises(ValueError, match=r"material=35: \[\(35.0,\)\] not in the train split; it holds"):
        GNSDataModule(folder, num_workers=0, materials=35).setup("fit")
    with pytest.raises(ValueError, match="not in the test split"):  # test holds only 30 deg
        dm.trajectory_dataset("test")


def test_material_ids_of_several_varied_keys():
    from matgns.data.datamodule import _as_material_ids, material_id

    m = {"friction_angle": 25.0, "cohesion": 500.0, "density": 1800.0}
    assert material_id(m, ["friction_angle", "cohesion"]) == (25.0, 500.0)
    assert material_id(m, "cohesion") == (500.0,)
    assert _as_material_ids([25, 500], ["friction_angle", "cohesion"]) == {(25.0, 500.0)}
    assert _as_material_ids([[25, 500], [30, 0]], ["friction_angle", "cohesion"]) == {(25.0, 500.0), (30.0, 0.0)}
    with pytest.raises(ValueError, match="needs 2 value"):
        _as_material_ids([[25]], ["friction_angle", "cohesion"])
    with pytest.raises(ValueError, match="varies none"):
        _as_material_ids(30, None)


def test_early_window_through_the_data_module(dataset):
    folder, _ = dataset
    # tau_c = sqrt(0.4 / 10) = 0.2 s; bound 0.5 -> t * 0.01 <= 0.1 -> t in 6..10: 5 samples per trajectory
    dm = GNSDataModule(folder, num_workers=0, window_kind="early", window_bound=0.5)
    dm.setup("fit")
    assert set(dm.train_dataset.samples_per_trajectory.values()) == {5}
    assert len(dm.train_dataset) == 35


def batches(dm):
    return list(dm.train_dataloader())


def test_workers_give_the_same_batches_as_the_main_process(dataset):
    folder, _ = dataset
    dm0 = GNSDataModule(folder, num_workers=0, batch_size=3, seed=7, material_keys=("tan_phi",))
    dm2 = GNSDataModule(folder, num_workers=2, batch_size=3, seed=7, material_keys=("tan_phi",))
    for dm in (dm0, dm2):
        dm.setup("fit")
    loader2 = dm2.train_dataloader()
    assert loader2.num_workers == 2 and loader2.persistent_workers
    b0, b2 = batches(dm0), list(loader2)
    assert len(b0) == len(b2) == math.ceil(70 / 3)
    for x, y in zip(b0, b2, strict=True):
        for key in ("position_seq", "target_position", "particle_type", "batch", "ptr", "material", "frame"):
            assert torch.equal(x[key], y[key]), key
    # the shuffle depends on the seed, and is not the identity
    frames = [b["trajectory"].tolist() + b["frame"].tolist() for b in b0]
    dm_other = GNSDataModule(folder, num_workers=0, batch_size=3, seed=8)
    dm_other.setup("fit")
    assert frames != [b["trajectory"].tolist() + b["frame"].tolist() for b in batches(dm_other)]
    assert batches(dm0)[0]["frame"].tolist() == b0[0]["frame"].tolist()  # same seed, same first epoch
    val = list(dm2.val_dataloader())
    assert [b["name"][0] for b in val] == ["traj_00000", "traj_00001"]


def test_npz_folder_is_detected_and_matches_hdf5(dataset, tmp_path):
    folder, _ = dataset
    npz_dir = hdf5_to_npz(folder, tmp_path / "npz", format="plain")
    keys = ("tan_phi",)
    dm_h5 = GNSDataModule(folder, num_workers=0, material_keys=keys, seed=3)
    dm_npz = GNSDataModule(npz_dir, num_workers=0, material_keys=keys, seed=3)
    assert dm_npz.format == "npz"
    dm_h5.setup("fit")
    dm_npz.setup("fit")
    assert dm_npz.material_normalization["tan_phi"] == pytest.approx(dm_h5.material_normalization["tan_phi"])
    for x, y in zip(batches(dm_h5), batches(dm_npz), strict=True):
        assert torch.equal(x["position_seq"], y["position_seq"]) and torch.equal(x["material"], y["material"])


def test_validation_falls_back_to_test(tmp_path, caplog):
    make_dataset(tmp_path, splits={"train": [20.0, 40.0], "test": [30.0]})
    dm = GNSDataModule(tmp_path, num_workers=0)
    with caplog.at_level(logging.WARNING, logger="matgns.data.datamodule"):
        dm.setup("fit")
    assert "no valid split" in caplog.text and "model selection" in caplog.text and "not held out" in caplog.text
    assert dm.val_dataset.names == ["traj_00000"] and len(dm.val_dataset) == 1 and dm.val_split == "test"


def test_a_rollout_batch_of_unequal_trajectories_is_cut_to_the_shortest_and_says_so(tmp_path, caplog):
    make_dataset(tmp_path, splits={"train": [20.0, 40.0], "valid": [20.0, 40.0]}, frames={"valid": [16, 12]})
    dm = GNSDataModule(tmp_path, num_workers=0, rollout_batch_size=2)
    dm.setup("fit")
    with caplog.at_level(logging.WARNING, logger="matgns.data.datamodule"):
        batch = next(iter(dm.val_dataloader()))
    assert batch["positions"].shape[0] == 12 and batch["num_frames"].tolist() == [16, 12]
    assert "12 to 16 frames" in caplog.text and "rollout_batch_size=1 keeps every frame" in caplog.text
    caplog.clear()
    one = GNSDataModule(tmp_path, num_workers=0, rollout_batch_size=1)
    one.setup("fit")
    with caplog.at_level(logging.WARNING, logger="matgns.data.datamodule"):
        assert [b["positions"].shape[0] for b in one.val_dataloader()] == [16, 12]
    assert "cut to its shortest" not in caplog.text


def test_clear_errors(tmp_path, dataset):
    folder, _ = dataset
    with pytest.raises(FileNotFoundError, match="does not exist"):
        GNSDataModule(tmp_path / "nowhere")
    (tmp_path / "empty").mkdir()
    (tmp_path / "empty" / "notes.txt").write_text("x")
    with pytest.raises(FileNotFoundError, match=r"no split file.*found: \['notes.txt'\]"):
        GNSDataModule(tmp_path / "empty")
    make_dataset(tmp_path / "notrain", splits={"train": [20.0], "test": [30.0]})
    (tmp_path / "notrain" / "train.h5").unlink()
    evaluation_only = GNSDataModule(tmp_path / "notrain")  # rollouts need no train split (data=pretrain_shapes)
    assert len(evaluation_only.trajectory_dataset("test")) == 1
    with pytest.raises(FileNotFoundError, match=r"no train split to train on.*test.h5"):
        evaluation_only.setup("fit")
    make_dataset(tmp_path / "nometa", splits={"train": [20.0], "test": [30.0]})
    (tmp_path / "nometa" / "metadata.json").unlink()
    with pytest.raises(FileNotFoundError, match="no metadata.json"):
        GNSDataModule(tmp_path / "nometa")
    make_dataset(tmp_path / "dim3", splits={"train": [20.0], "test": [30.0]}, dim=3)
    assert json.loads((tmp_path / "dim3" / "metadata.json").read_text())["dim"] == 3
    dm = GNSDataModule(tmp_path / "dim3", num_workers=0)
    with pytest.raises(DatasetError, match="dim 2 but .*metadata.json says dim=3"):
        dm.setup("fit")
    with pytest.raises(ValueError, match="allowed: full, early"):
        GNSDataModule(folder, window_kind="middle")
    with pytest.raises(ValueError, match="window.bound"):
        GNSDataModule(folder, window_kind="early", window_bound=-0.5)
    with pytest.raises(ValueError, match="material key 'phi' is not supported; allowed: tan_phi"):
        GNSDataModule(folder, material_keys=("phi",))
    with pytest.raises(RuntimeError, match="setup"):
        GNSDataModule(folder, num_workers=0).train_dataloader()
