"""One-step samples, trajectory samples, windows, material features and graph batching."""

import math
import pickle

import numpy as np
import pytest
import torch

from matgns.data.convert import hdf5_to_npz
from matgns.data.samples import (
    INPUT_SEQUENCE_LENGTH,
    HDF5Source,
    MemorySource,
    OneStepDataset,
    TrajectoryDataset,
    collate_graphs,
    fit_material_normalization,
    material_features,
    window_frames,
)
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import TrajectoryStore, assemble_split, write_metadata_json, write_part
from matgns.data.trajectory import SAND_TYPE, Trajectory

FRAME_DT = 0.01
G = 10.0


def known_positions(k, num_frames, n):
    """positions[t, p, d] = 10 k + 0.01 p + 1e-4 t + 0.5 d: every entry tells its (traj, frame, particle)."""
    t = np.arange(num_frames)[:, None, None]
    p = np.arange(n)[None, :, None]
    d = np.arange(2)[None, None, :]
    return (10.0 * k + 0.01 * p + 1e-4 * t + 0.5 * d).astype(np.float32)


def make_trajs(specs):
    """specs: (num_frames, n_particles, H0, friction_angle) per trajectory."""
    trajs = []
    for k, (num_frames, n, h0, phi) in enumerate(specs):
        trajs.append(Trajectory(
            name=f"traj_{k:05d}", positions=known_positions(k, num_frames, n),
            particle_type=np.where(np.arange(n) % 3 == 0, 3, SAND_TYPE),
            material={"friction_angle": phi, "cohesion": 100.0 * (k + 1)},
            scene={"H0": h0, "L0": 0.2, "g": G, "frame_dt": FRAME_DT},
        ))  # fmt: skip
    return trajs


# tau_c = sqrt(H0 / g): 0.2 s for H0 = 0.4, 0.3 s for H0 = 0.9
SPECS = [(25, 5, 0.4, 20.0), (25, 8, 0.9, 30.0), (12, 3, 0.4, 30.0)]


def write_split(folder, trajs, split="train"):
    stats = compute_stats(t.positions for t in trajs)
    meta = build_metadata(stats, bounds=[[0.0, 1.0], [0.0, 1.0]], sequence_length=24, connectivity_radius=0.05,
                          dim=2, dt=FRAME_DT, vary="friction_angle")  # fmt: skip
    for traj in trajs:
        write_part(folder / "parts" / split, traj)
    path = assemble_split(folder / "parts" / split, [t.name for t in trajs], folder / f"{split}.h5", meta)
    write_metadata_json(folder / "metadata.json", meta)
    return path


@pytest.fixture
def split(tmp_path):
    trajs = make_trajs(SPECS)
    return write_split(tmp_path, trajs), trajs


# ------------------------------------------------------------------------------------------------ windows


def test_full_window_is_every_frame_after_the_six_inputs():
    scene = {"H0": 0.4, "g": G, "frame_dt": FRAME_DT}
    assert window_frames(scene, 25, FRAME_DT, "full", None) == range(6, 25)
    assert window_frames(scene, 6, FRAME_DT, "full", None) == range(6, 6)
    assert len(window_frames(make_trajs([(25, 2, 0.4, 20.0)])[0], kind="full")) == 19


def test_early_window_selects_exactly_t_dt_over_tau_c_within_bound():
    # tau_c = 0.2 s, frame_dt = 0.01 s: t * 0.01 / 0.2 <= 1 <=> t <= 20 (bound hit exactly at t = 20)
    scene = {"H0": 0.4, "g": G, "frame_dt": FRAME_DT}
    assert window_frames(scene, 25, FRAME_DT, "early", 1.0) == range(6, 21)
    assert window_frames(scene, 25, FRAME_DT, "early", 0.99) == range(6, 20)  # t <= 19.8
    assert window_frames(scene, 25, None, "early", 0.5) == range(6, 11)  # t <= 10, frame_dt from scene
    assert window_frames(scene, 25, FRAME_DT, "early", 0.2) == range(6, 6)  # t <= 4: nothing
    # tau_c = 0.3 s: t <= 30 but only 25 frames
    assert window_frames({"H0": 0.9, "g": G}, 25, FRAME_DT, "early", 1.0) == range(6, 25)
    # against the definition, frame by frame, for an awkward tau_c
    scene = {"H0": 0.37, "g": 9.81}
    tc = math.sqrt(0.37 / 9.81)
    for bound in (0.3, 0.77, 1.5, 2.0):
        expected = [t for t in range(6, 80) if t * 0.0025 / tc <= bound]
        assert list(window_frames(scene, 80, 0.0025, "early", bound)) == expected


@pytest.mark.parametrize("bound", [0.0, -1.0, None, float("nan"), "abc"])
def test_early_window_needs_a_positive_bound(bound):
    with pytest.raises(ValueError, match="window.bound"):
        window_frames({"H0": 0.4, "g": G}, 25, FRAME_DT, "early", bound)


def test_unknown_window_kind_lists_the_allowed_ones():
    with pytest.raises(ValueError, match="allowed: full, early"):
        window_frames({"H0": 0.4, "g": G}, 25, FRAME_DT, "late", 1.0)
    with pytest.raises(ValueError, match="'H0'"):
        window_frames({"g": G}, 25, FRAME_DT, "early", 1.0)


# ---------------------------------------------------------------------------------------------- one step


def test_one_step_samples_are_the_right_slices(split):
    path, trajs = split
    ds = OneStepDataset(path)
    assert ds.samples_per_trajectory == {"traj_00000": 19, "traj_00001": 19, "traj_00002": 6}
    assert len(ds) == 44
    seen = []
    for idx in range(len(ds)):
        item = ds[idx]
        k, t = item["trajectory"], item["frame"]
        seen.append((k, t))
        pos = trajs[k].positions
        n = pos.shape[1]
        assert item["position_seq"].dtype == torch.float32 and item["position_seq"].shape == (n, 6, 2)
        assert torch.equal(item["position_seq"], torch.from_numpy(pos[t - 6 : t].transpose(1, 0, 2).copy()))
        assert torch.equal(item["target_position"], torch.from_numpy(pos[t]))
        assert torch.equal(item["particle_type"], torch.from_numpy(trajs[k].particle_type))
        assert item["particle_type"].dtype == torch.int64
        assert item["material"].shape == (0,) and item["material"].dtype == torch.float32
        assert item["n_particles"] == n
    expected = [(k, t) for k, tr in enumerate(trajs) for t in range(INPUT_SEQUENCE_LENGTH, tr.num_frames)]
    assert seen == expected
    # particle-major: particle 2 of trajectory 1, input slot 3 is frame t - 3
    item = ds[19 + 4]  # trajectory 1, t = 10
    assert item["frame"] == 10
    assert item["position_seq"][2, 3, 0].item() == pytest.approx(10.0 + 0.02 + 1e-4 * 7, abs=1e-6)
    with pytest.raises(IndexError):
        ds[len(ds)]
    assert torch.equal(ds[-1]["target_position"], torch.from_numpy(trajs[2].positions[11]))


def test_early_window_sample_counts_and_summary(split):
    path, _ = split
    ds = OneStepDataset(path, window_kind="early", window_bound=1.0)
    # traj 0: tau_c 0.2 -> t 6..20 (15); traj 1: tau_c 0.3 -> t 6..24 (19); traj 2: 12 frames -> t 6..11 (6)
    assert ds.samples_per_trajectory == {"traj_00000": 15, "traj_00001": 19, "traj_00002": 6}
    assert len(ds) == 40
    assert [ds[i]["frame"] for i in range(15)] == list(range(6, 21))
    text = ds.summary()
    assert "40 samples" in text and "3 trajectories" in text and "full window would give 44" in text
    assert "early" in text
    small = OneStepDataset(path, window_kind="early", window_bound=0.3)  # traj 0: t <= 6, traj 1: t <= 9
    assert small.samples_per_trajectory == {"traj_00000": 1, "traj_00001": 4, "traj_00002": 1}
    with pytest.raises(ValueError, match="selects no sample"):
        OneStepDataset(path, window_kind="early", window_bound=0.1)
    with pytest.raises(ValueError, match="window.bound"):
        OneStepDataset(path, window_kind="early")


def test_trajectory_subset(split):
    path, trajs = split
    ds = OneStepDataset(path, trajectories=[2, 0])
    assert ds.names == ["traj_00002", "traj_00000"]
    assert len(ds) == 6 + 19
    assert torch.equal(ds[0]["target_position"], torch.from_numpy(trajs[2].positions[6]))
    with pytest.raises(IndexError, match="out of range"):
        OneStepDataset(path, trajectories=[5])


def test_reading_is_lazy_seven_frames_per_sample(split, monkeypatch):
    path, _ = split
    calls = []
    original = TrajectoryStore.read_positions

    def spy(self, i_or_name, frames=slice(None)):
        calls.append((i_or_name, frames))
        return original(self, i_or_name, frames)

    def no_full_read(*args, **kwargs):
        raise AssertionError("the dataset must not read whole trajectories")

    monkeypatch.setattr(TrajectoryStore, "read_positions", spy)
    monkeypatch.setattr(TrajectoryStore, "read", no_full_read)
    ds = OneStepDataset(path, window_kind="early", window_bound=1.0)
    assert calls == []  # building the index reads no positions
    ds[20]  # trajectory 1, t = 11
    assert calls == [("traj_00001", slice(5, 12))]


def test_dataset_pickles_and_reopens(split):
    path, _ = split
    ds = OneStepDataset(path, material_keys=("tan_phi",))
    ds[0]  # opens the file in this process
    copy = pickle.loads(pickle.dumps(ds))
    for idx in (0, 17, 43):
        a, b = ds[idx], copy[idx]
        assert torch.equal(a["position_seq"], b["position_seq"]) and torch.equal(a["material"], b["material"])


# ---------------------------------------------------------------------------------------------- material


def test_material_features_units_and_normalization():
    material = {"friction_angle": 30.0, "cohesion": 2500.0}
    f = material_features(material, ("tan_phi", "cohesion"))
    assert f.dtype == np.float32 and f.shape == (2,)
    assert f[0] == pytest.approx(math.tan(math.radians(30.0)))
    assert f[1] == pytest.approx(2.5)
    assert material_features(material, ()).shape == (0,)
    norm = {"tan_phi": (0.5, 0.1), "cohesion": (2.0, 0.25)}
    g = material_features(material, ("tan_phi", "cohesion"), norm)
    assert g[0] == pytest.approx((math.tan(math.radians(30.0)) - 0.5) / 0.1, rel=1e-6)
    assert g[1] == pytest.approx(2.0)
    with pytest.raises(ValueError, match="'porosity' is not supported; allowed: tan_phi"):
        material_features(material, ("porosity",))
    with pytest.raises(ValueError, match="'density'"):
        material_features(material, ("density",))
    with pytest.raises(ValueError, match="no entry for 'cohesion'"):
        material_features(material, ("cohesion",), {"tan_phi": (0.0, 1.0)})


def test_fit_material_normalization_uses_distinct_values():
    norm = fit_material_normalization({"a": [1.0, 1.0, 1.0, 3.0], "b": [2.0, 2.0]})
    assert norm["a"] == pytest.approx((2.0, 1.0))  # distinct {1, 3}: mean 2, population std 1
    assert norm["b"] == (2.0, 1e-8)  # single value: std floored
    with pytest.raises(ValueError, match="no values"):
        fit_material_normalization({"a": []})


def test_material_vector_in_samples(split):
    path, _ = split
    norm = {"tan_phi": (0.0, 2.0), "cohesion": (0.1, 1.0)}
    ds = OneStepDataset(path, material_keys=("tan_phi", "cohesion"), material_normalization=norm)
    item = ds[19]  # trajectory 1: 30 deg, 200 Pa
    expected = [math.tan(math.radians(30.0)) / 2.0, 0.2 - 0.1]
    assert item["material"].tolist() == pytest.approx(expected, rel=1e-6)
    with pytest.raises(ValueError, match="traj_00000.*'poisson_ratio'"):
        OneStepDataset(path, material_keys=("poisson_ratio",))


# -------------------------------------------------------------------------------------------- trajectories


def test_trajectory_dataset_and_truncation(split):
    path, trajs = split
    ds = TrajectoryDataset(path, material_keys=("tan_phi",))
    assert len(ds) == 3
    item = ds[1]
    assert item["name"] == "traj_00001"
    assert torch.equal(item["positions"], torch.from_numpy(trajs[1].positions))
    assert item["tau_c"] == pytest.approx(0.3) and item["frame_dt"] == FRAME_DT
    assert item["material"].tolist() == pytest.approx([math.tan(math.radians(30.0))])
    short = TrajectoryDataset(path, max_frames=10)
    assert short[0]["positions"].shape == (10, 5, 2)
    assert short[2]["positions"].shape == (10, 3, 2)
    with pytest.raises(ValueError, match="max_frames"):
        TrajectoryDataset(path, max_frames=3)


# ------------------------------------------------------------------------------------------------ collate


def test_collate_one_step_graphs_of_different_sizes(split):
    path, trajs = split
    ds = OneStepDataset(path, material_keys=("tan_phi", "cohesion"))
    items = [ds[0], ds[19], ds[40]]  # N = 5, 8, 3
    batch = collate_graphs(items)
    assert batch["ptr"].tolist() == [0, 5, 13, 16]
    assert batch["batch"].tolist() == [0] * 5 + [1] * 8 + [2] * 3
    assert batch["batch"].dtype == torch.int64 and batch["ptr"].dtype == torch.int64
    assert batch["n_particles"].tolist() == [5, 8, 3]
    assert batch["position_seq"].shape == (16, 6, 2)
    assert batch["target_position"].shape == (16, 2)
    assert batch["material"].shape == (3, 2)
    assert batch["frame"].tolist() == [6, 6, 8]
    for g, item in enumerate(items):
        lo, hi = batch["ptr"][g], batch["ptr"][g + 1]
        assert torch.equal(batch["position_seq"][lo:hi], item["position_seq"])
        assert torch.equal(batch["target_position"][lo:hi], item["target_position"])
        assert torch.equal(batch["particle_type"][lo:hi], item["particle_type"])
        assert torch.equal(batch["material"][g], item["material"])


def test_collate_trajectories_truncates_to_the_shortest(split):
    path, trajs = split
    ds = TrajectoryDataset(path)
    batch = collate_graphs([ds[0], ds[2]])  # T = 25 and 12
    assert batch["positions"].shape == (12, 8, 2)
    assert batch["num_frames"].tolist() == [25, 12]
    assert batch["ptr"].tolist() == [0, 5, 8]
    assert torch.equal(batch["positions"][:, :5], torch.from_numpy(trajs[0].positions[:12]))
    assert batch["name"] == ["traj_00000", "traj_00002"]
    assert batch["tau_c"].tolist() == pytest.approx([0.2, 0.2])
    assert batch["material"].shape == (2, 0)
    with pytest.raises(ValueError, match="mixes"):
        collate_graphs([ds[0], OneStepDataset(path)[0]])


# -------------------------------------------------------------------------------------------------- npz


def test_npz_source_gives_the_same_samples_as_hdf5(split, tmp_path):
    path, _ = split
    npz_dir = hdf5_to_npz(path.parent, tmp_path / "npz", format="plain")
    keys = ("tan_phi", "cohesion")
    h5 = OneStepDataset(path, window_kind="early", window_bound=1.0, material_keys=keys)
    npz = OneStepDataset.from_npz(npz_dir / "train.npz", window_kind="early", window_bound=1.0, material_keys=keys)
    assert isinstance(npz.source, MemorySource) and isinstance(h5.source, HDF5Source)
    assert npz.names == h5.names and npz.samples_per_trajectory == h5.samples_per_trajectory
    assert npz.metadata == h5.metadata
    for idx in range(len(h5)):
        a, b = h5[idx], npz[idx]
        assert a.keys() == b.keys()
        for key in a:
            if torch.is_tensor(a[key]):
                assert torch.equal(a[key], b[key]), key
            else:
                assert a[key] == b[key], key
    t_h5 = TrajectoryDataset(path)[1]
    t_npz = TrajectoryDataset.from_npz(npz_dir / "train.npz", npz_dir / "metadata.json")[1]
    assert torch.equal(t_h5["positions"], t_npz["positions"]) and t_h5["tau_c"] == t_npz["tau_c"]
    # a plain path ending in .npz is recognised too
    assert len(OneStepDataset(npz_dir / "train.npz")) == 44


def test_particle_types_the_model_cannot_embed_are_refused_naming_the_trajectory():
    from matgns.data.store import DatasetError

    trajs = make_trajs(SPECS)  # types 3 and SAND_TYPE (6)
    dataset = TrajectoryDataset(MemorySource(trajs, description="foreign.npz"))
    dataset.check_particle_types(9)  # the reference's 9 types: fine
    with pytest.raises(DatasetError, match=r"foreign.npz: trajectory 'traj_00000' has particle types \[3, 6\].*0\.\.4"):
        dataset.check_particle_types(5)
