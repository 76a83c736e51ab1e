"""Damaged or foreign data, fuzzed: every loader either loads usable (finite) data or raises DatasetError /
ValueError / FileNotFoundError with a message that names the file (and the trajectory or key) — never a bare
KeyError / IndexError / OSError trace and never a silent NaN batch. Also: pickled npz content only when allowed."""

from __future__ import annotations

import json
import shutil
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import pytest
from hypothesis import HealthCheck, event, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

from matgns.data.convert import hdf5_to_npz
from matgns.data.datamodule import GNSDataModule
from matgns.data.npz_format import export_npz
from matgns.data.samples import HDF5Source, MemorySource, OneStepDataset, TrajectoryDataset
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import DatasetError, TrajectoryStore, assemble_split, write_metadata_json, write_part
from matgns.data.trajectory import SAND_TYPE, Trajectory

ALLOWED = (DatasetError, ValueError, FileNotFoundError)
# No example database: nothing is written into the repository (failures print their example anyway).
FUZZ = settings(max_examples=30, deadline=None, database=None,
                suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow])  # fmt: skip
T, N = 10, 5


def make_traj(name: str, seed: int, phi: float = 30.0) -> Trajectory:
    rng = np.random.default_rng(seed)
    x0 = rng.uniform(0.2, 0.4, size=(N, 2))
    t = np.arange(T)[:, None, None]
    return Trajectory(name=name, positions=x0[None] - 1e-4 * t**2 * np.array([0.0, 1.0]),
                      particle_type=np.full(N, SAND_TYPE), material={"friction_angle": phi, "cohesion": 100.0},
                      scene={"H0": 0.2, "L0": 0.2, "g": 9.81, "frame_dt": 0.01})  # fmt: skip


def write_dataset(folder: Path) -> dict[str, list[Trajectory]]:
    splits = {"train": [make_traj("traj_00000", 0, 20.0), make_traj("traj_00001", 1, 40.0)],
              "valid": [make_traj("traj_00000", 2, 20.0)]}  # fmt: skip
    stats = compute_stats(t.positions for t in splits["train"])
    meta = build_metadata(stats, bounds=[[0.0, 1.0], [0.0, 1.0]], sequence_length=T - 1, connectivity_radius=0.05,
                          dim=2, dt=0.01, vary="friction_angle")  # fmt: skip
    for split, trajs in splits.items():
        for traj in trajs:
            write_part(folder / "parts" / split, traj)
        assemble_split(folder / "parts" / split, [t.name for t in trajs], folder / f"{split}.h5", meta)
    shutil.rmtree(folder / "parts")
    write_metadata_json(folder / "metadata.json", meta)
    return splits


@pytest.fixture(scope="module")
def template(tmp_path_factory) -> Path:
    folder = tmp_path_factory.mktemp("template")
    write_dataset(folder)
    return folder


def load_all(folder: Path, **kwargs: Any) -> dict:
    """What training does with a dataset folder: set up, then one train and one validation batch."""
    dm = GNSDataModule(folder, num_workers=0, batch_size=2, material_keys=("tan_phi",), **kwargs)
    dm.setup("fit")
    batch = next(iter(dm.train_dataloader()))
    val = next(iter(dm.val_dataloader()))
    for key in ("position_seq", "target_position", "material"):
        assert np.isfinite(batch[key].numpy()).all(), f"silent non-finite {key} in a training batch"
    assert np.isfinite(val["positions"].numpy()).all(), "silent non-finite validation positions"
    return batch


def outcome(fn: Callable[[], Any]) -> tuple[Any, BaseException | None]:
    try:
        return fn(), None
    except Exception as exc:  # noqa: BLE001 (the property judges every exception)
        return None, exc


def assert_clear(exc: BaseException, *needles: str) -> None:
    """An error a user can act on: one of ours, naming the file (and the trajectory / key)."""
    event(f"refused: {str(exc).rpartition(': ')[2][:40]}")  # --hypothesis-show-statistics lists what was hit
    assert isinstance(exc, ALLOWED), f"unhelpful {type(exc).__name__}: {exc}"
    for needle in needles:
        assert needle in str(exc), f"{needle!r} not in: {exc}"


# ------------------------------------------------------------------------------------------------------ HDF5


@FUZZ
@given(frac=st.floats(0.0, 1.0, exclude_max=True))
def test_truncated_hdf5_is_refused_naming_the_file(template, frac):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "ds"
        shutil.copytree(template, folder)
        path = folder / "train.h5"
        data = path.read_bytes()
        path.write_bytes(data[: int(frac * len(data))])
        for fn in (lambda: TrajectoryStore(path, verify=True), lambda: HDF5Source(path), lambda: load_all(folder)):
            result, exc = outcome(fn)
            assert exc is not None, f"a file cut to {int(frac * len(data))} of {len(data)} bytes loaded"
            assert_clear(exc, str(path))


@FUZZ
@given(k=st.integers(0, 1), frame=st.integers(0, T - 1), where=st.floats(0.0, 1.0, exclude_max=True),
       mask=st.integers(1, 255))  # fmt: skip
def test_flipped_position_bytes_are_refused_naming_file_and_trajectory(template, k, frame, where, mask):
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "ds"
        shutil.copytree(template, folder)
        path, name = folder / "train.h5", f"traj_{k:05d}"
        with h5py.File(path, "r") as f:
            info = f[name]["positions"].id.get_chunk_info(frame)
            offset = info.byte_offset + int(where * info.size)
        with open(path, "r+b") as fh:
            fh.seek(offset)
            byte = fh.read(1)[0]
            fh.seek(offset)
            fh.write(bytes([byte ^ mask]))
        _, exc = outcome(lambda: load_all(folder))
        assert exc is not None, "a damaged trajectory was loaded"
        assert_clear(exc, str(path), f"'{name}'", "sha256 checksum mismatch")


def _rewrite_positions(grp: h5py.Group, positions: np.ndarray, types: np.ndarray | None = None) -> None:
    """Replace a trajectory's arrays *consistently* (valid checksum): foreign data, not damage."""
    from matgns.data.store import trajectory_checksum

    types = grp["particle_type"][()] if types is None else types
    del grp["positions"], grp["particle_type"]
    grp.create_dataset("positions", data=positions)
    grp.create_dataset("particle_type", data=types)
    grp.attrs["sha256"] = trajectory_checksum(positions, types)


def _mutate(f: h5py.File, name: str, how: str) -> None:
    grp = f[name]
    pos = grp["positions"][()]
    if how == "no_positions":
        del grp["positions"]
    elif how == "no_particle_type":
        del grp["particle_type"]
    elif how == "incomplete":
        grp.attrs["complete"] = False
    elif how == "no_sha256":
        del grp.attrs["sha256"]
    elif how == "positions_2d":
        del grp["positions"]
        grp.create_dataset("positions", data=pos[:, :, 0])
    elif how == "positions_text":
        del grp["positions"]
        grp.create_dataset("positions", data=np.full(pos.shape, b"a", dtype="S1"))
    elif how == "types_wrong_length":
        del grp["particle_type"]
        grp.create_dataset("particle_type", data=np.full(N + 2, SAND_TYPE))
    elif how == "nan_positions":
        bad = pos.copy()
        bad[7, 1, 0] = np.nan
        _rewrite_positions(grp, bad)
    elif how == "inf_positions":
        bad = pos.copy()
        bad[3, 0, 1] = np.inf
        _rewrite_positions(grp, bad)
    elif how == "too_short":
        _rewrite_positions(grp, pos[:6])
    elif how == "zero_particles":
        _rewrite_positions(grp, pos[:, :0], np.zeros(0, dtype=np.int64))
    elif how == "dim_4":
        _rewrite_positions(grp, np.concatenate([pos, pos], axis=2))
    elif how == "dim_3":
        _rewrite_positions(grp, np.concatenate([pos, pos[:, :, :1]], axis=2))
    elif how == "names_not_json":
        f.attrs["trajectory_names"] = "traj_00000, traj_00001"
    elif how == "names_not_a_list":
        f.attrs["trajectory_names"] = "5"
    elif how == "names_unknown_group":
        f.attrs["trajectory_names"] = json.dumps(["traj_00000", "ghost"])
    elif how == "names_empty":
        f.attrs["trajectory_names"] = "[]"
    elif how == "no_format":
        del f.attrs["format"]
    elif how == "material_text":  # a foreign writer without the attribute checksum
        grp["material"].attrs["friction_angle"] = "steep"
        del grp.attrs["attrs_sha256"]
    elif how == "no_material":
        del grp["material"]
        del grp.attrs["attrs_sha256"]
    elif how == "no_scene":
        del grp["scene"]
        del grp.attrs["attrs_sha256"]
    elif how == "material_flipped":  # a bit flip in a stored friction angle: a finite number, caught by its sha256
        grp["material"].attrs["friction_angle"] = float(grp["material"].attrs["friction_angle"]) + 2**-10
    else:
        raise AssertionError(how)


# mutation -> what the message must say besides the file ("" = only the file; None = loading may also work)
MUTATIONS = {
    "no_positions": "dataset 'positions' is missing", "no_particle_type": "dataset 'particle_type' is missing",
    "incomplete": "not marked complete", "no_sha256": "no sha256", "positions_2d": "inconsistent shapes",
    "positions_text": "dtype |S1, expected float32", "types_wrong_length": "inconsistent shapes",
    "nan_positions": "NaN/inf",
    "inf_positions": "NaN/inf", "too_short": "6 frames, need at least 7", "zero_particles": "zero particles",
    "dim_4": "dim", "dim_3": "dim 3", "names_not_json": "unreadable root attributes",
    "names_not_a_list": "unreadable root attributes", "names_unknown_group": "'ghost': group is missing",
    "names_empty": "no trajectories", "no_format": "not a complete matgns trajectory file",
    "material_text": "friction_angle", "no_material": "friction_angle", "no_scene": None,
    "material_flipped": "material/scene attributes fail their sha256",
}  # fmt: skip
TRAJECTORY_LEVEL = {"no_positions", "no_particle_type", "incomplete", "no_sha256", "positions_2d", "positions_text",
                    "types_wrong_length", "nan_positions", "inf_positions", "too_short", "zero_particles", "dim_4",
                    "dim_3", "material_text", "no_material", "material_flipped"}  # fmt: skip


@FUZZ
@given(how=st.sampled_from(sorted(MUTATIONS)), k=st.integers(0, 1), split=st.sampled_from(["train", "valid"]))
def test_foreign_or_damaged_hdf5_structure_gives_a_clear_error(template, how, k, split):
    if split == "valid":
        k = 0
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "ds"
        shutil.copytree(template, folder)
        path, name = folder / f"{split}.h5", f"traj_{k:05d}"
        with h5py.File(path, "r+") as f:
            _mutate(f, name, how)
        batch, exc = outcome(lambda: load_all(folder))
        expected = MUTATIONS[how]
        if expected is None:
            assert exc is None or isinstance(exc, ALLOWED), f"unhelpful {type(exc).__name__}: {exc}"
            return
        assert exc is not None, f"{how}: loaded without complaint"
        assert_clear(exc, str(path), expected, *([f"'{name}'"] if how in TRAJECTORY_LEVEL else []))


# ------------------------------------------------------------------------------------------------------- npz

DTYPES = st.sampled_from([np.float32, np.float64, np.int32, np.bool_, np.complex64, np.dtype("U2")])


def any_array(max_dims: int = 4) -> st.SearchStrategy[np.ndarray]:
    return DTYPES.flatmap(lambda dt: hnp.arrays(dt, hnp.array_shapes(min_dims=0, max_dims=max_dims, min_side=0,
                                                                        max_side=8)))  # fmt: skip


def valid_positions() -> st.SearchStrategy[np.ndarray]:
    """Mostly well-formed [T, N, 2] float positions (sometimes with NaN/inf, too few frames or no particles)."""
    shapes = st.tuples(st.integers(0, 12), st.integers(0, 6), st.sampled_from([2, 2, 2, 3, 4]))
    return shapes.flatmap(lambda s: hnp.arrays(np.float32, s, elements=st.floats(-1, 2, width=32) | st.sampled_from(
        [np.nan, np.inf, 0.5])))  # fmt: skip


@st.composite
def npz_entries(draw) -> dict[str, np.ndarray]:
    """A plain-format or reference-format npz's members: a valid trajectory with (usually) one field missing,
    mistyped, misshaped, non-finite, too short or empty."""
    entries: dict[str, Any] = {}
    for j in range(draw(st.integers(1, 2))):
        t, n = draw(st.integers(7, 12)), draw(st.integers(1, 6))
        pos = draw(hnp.arrays(np.float32, (t, n, 2), elements=st.floats(0, 1, width=32)))
        fields: dict[str, Any] = {"positions": pos, "particle_type": np.full(n, SAND_TYPE),
                                  "material_property": np.float64(0.5),
                                  "info": '{"material": {"friction_angle": 30.0}, "scene": {"H0": 0.2, "g": 9.81}}'}
        broken = draw(st.sampled_from([None, "positions", "particle_type", "material_property", "info", "missing"]))
        if broken == "positions":
            fields["positions"] = draw(valid_positions() | any_array())
        elif broken == "particle_type":
            fields["particle_type"] = draw(any_array(2) | st.sampled_from([np.full(n, -1), np.full(n, 1.5),
                                                                            np.full(n + 1, SAND_TYPE)]))
        elif broken == "material_property":
            fields["material_property"] = draw(st.floats(allow_nan=True).map(np.float64) | any_array(2))
        elif broken == "info":
            fields["info"] = draw(st.sampled_from(["not json", "[1, 2]", '{"material": 5}', '{"scene": [1]}']))
        elif broken == "missing":
            del fields[draw(st.sampled_from(sorted(fields)))]
        if draw(st.booleans()):  # plain format
            for field, value in fields.items():
                entries[f"traj_{j}/{field}"] = np.asarray(value)
        else:
            items = [fields.get("positions"), fields.get("particle_type"), fields.get("material_property")]
            if draw(st.integers(0, 5)) == 0:
                items = items[: draw(st.integers(0, 3))] + [draw(st.sampled_from(["x", 1, None]))]
            entry = np.empty(len(items), dtype=object)
            for i, item in enumerate(items):
                entry[i] = item
            entries[f"simulation_trajectory_{j}"] = entry if draw(st.integers(0, 6)) else draw(any_array())
    return entries


def _use_source(source) -> None:
    OneStepDataset(source)[0]
    item = TrajectoryDataset(source)[0]
    assert np.isfinite(item["positions"].numpy()).all()


@FUZZ
@given(entries=npz_entries())
def test_fuzzed_npz_loads_or_fails_naming_file_and_entry(entries):
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "train.npz"
        np.savez(path, **entries)
        source, exc = outcome(lambda: MemorySource.from_npz(path, {"dt": 0.01, "dim": 2}, allow_pickle=True))
        if exc is None:
            _, exc = outcome(lambda: _use_source(source))
            if exc is None:
                event("loaded")
                for i in range(len(source)):
                    assert np.isfinite(source.read_positions(i)).all()
                    assert source.num_frames(i) >= 7 and source.num_particles(i) > 0 and source.dim(i) == 2
                return
        assert_clear(exc, str(path))
        named = [k for k in list(entries) + [k.rpartition("/")[0] for k in entries] if k and f"'{k}'" in str(exc)]
        assert named or "no .npy entries" in str(exc), f"no trajectory/key named in: {exc}"


@pytest.fixture(scope="module")
def npz_bytes(tmp_path_factory) -> dict[str, bytes]:
    folder = tmp_path_factory.mktemp("npz")
    trajs = [make_traj("simulation_trajectory_0", 0), make_traj("simulation_trajectory_1", 1)]
    out = {}
    for fmt in ("reference", "plain"):
        path = export_npz(trajs, folder / f"{fmt}.npz", format=fmt)
        out[fmt] = path.read_bytes()
    return out


@FUZZ
@given(fmt=st.sampled_from(["reference", "plain"]), cut=st.booleans(), where=st.floats(0.0, 1.0, exclude_max=True),
       mask=st.integers(1, 255))  # fmt: skip
def test_truncated_or_corrupted_npz_fails_naming_the_file(npz_bytes, fmt, cut, where, mask):
    data = bytearray(npz_bytes[fmt])
    at = int(where * len(data))
    if cut:
        data = data[:at]
    else:
        data[at] ^= mask
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "train.npz"
        path.write_bytes(bytes(data))
        source, exc = outcome(lambda: MemorySource.from_npz(path, {"dt": 0.01, "dim": 2}, allow_pickle=True))
        if exc is None:  # a flip in a part of the archive nobody reads (e.g. a name field or padding)
            assert not cut or at == len(npz_bytes[fmt])
            for i in range(len(source)):
                assert np.isfinite(source.read_positions(i)).all()
            return
        assert_clear(exc, str(path))


# ----------------------------------------------------------------------------------------------- metadata.json

JSON_VALUES = st.recursive(st.none() | st.booleans() | st.integers(-3, 5) | st.floats(allow_nan=False) |
                           st.sampled_from(["2", "abc", ""]),
                           lambda inner: st.lists(inner, max_size=3), max_leaves=6)  # fmt: skip
META_KEYS = ["bounds", "sequence_length", "default_connectivity_radius", "dim", "dt", "vel_mean", "vel_std",
             "acc_mean", "acc_std", "vary"]  # fmt: skip


GOOD_VALUES = {"bounds": [[0.0, 2.0], [-1.0, 1.0]], "sequence_length": 5, "default_connectivity_radius": 0.1,
               "dim": 2, "dt": 0.02, "vel_mean": [0.0, 1e-3], "vel_std": [1e-3, 0.0], "acc_mean": [0, 0],
               "acc_std": [1e-4, 1e-4], "vary": None}  # fmt: skip


@FUZZ
@given(changes=st.dictionaries(st.sampled_from(META_KEYS), st.none() | JSON_VALUES | st.just("good"), min_size=1,
                               max_size=3),
       drop=st.booleans(), garbage=st.integers(0, 9))  # fmt: skip
def test_fuzzed_metadata_json_loads_or_fails_naming_it(template, changes, drop, garbage):
    changes = {k: GOOD_VALUES[k] if v == "good" else v for k, v in changes.items()}
    garbage = garbage == 7
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp) / "ds"
        shutil.copytree(template, folder)
        meta_path = folder / "metadata.json"
        meta = json.loads(meta_path.read_text())
        for key, value in changes.items():
            if drop:
                meta.pop(key, None)
            else:
                meta[key] = value
        meta_path.write_text("{not json" if garbage else json.dumps(meta))
        batch, exc = outcome(lambda: load_all(folder))
        if exc is None:
            event("loaded")
            dm = GNSDataModule(folder, num_workers=0)
            stats = dm.normalization_stats
            assert all(np.isfinite(v.numpy()).all() and v.shape == (2,) for v in stats.values())
            return
        assert_clear(exc, str(folder))
        assert "metadata.json" in str(exc) or "material" in str(exc), str(exc)


@pytest.mark.parametrize(
    "change, needle",
    [
        ({"dim": 3, "bounds": [[0, 1]] * 3, **{k: [0.0, 0.0, 0.0] for k in ("vel_mean", "vel_std", "acc_mean",
                                                                        "acc_std")}}, "dim 2"),  # fmt: skip
        ({"dim": "2"}, "key 'dim'='2' must be 1, 2 or 3"),
        ({"vel_std": [1.0, -1.0]}, "key 'vel_std'"),
        ({"vel_mean": [0, 3.4028235677973366e38]}, "float32's range"),  # finite in JSON, inf in the model's float32
        ({"bounds": [[1.0, 0.0], [0.0, 1.0]]}, "key 'bounds'"),
        ({"dt": 0}, "key 'dt'=0 must be a finite number > 0"),
        ({"vary": 5}, "key 'vary'=5"),
    ],
)
def test_mismatching_or_wrong_metadata_is_named(template, tmp_path, change, needle):
    folder = tmp_path / "ds"
    shutil.copytree(template, folder)
    meta = json.loads((folder / "metadata.json").read_text()) | change
    (folder / "metadata.json").write_text(json.dumps(meta))
    with pytest.raises(DatasetError) as info:
        load_all(folder)
    assert needle in str(info.value) and str(folder) in str(info.value)


# ------------------------------------------------------------------------------------------------------ pickle


def test_pickled_npz_is_refused_unless_allowed(template, tmp_path):
    """The reference format stores tuples as pickled object arrays: refused by default with a message naming
    the file and how to allow it, loaded (the same data as the HDF5 dataset) when allowed."""
    npz = hdf5_to_npz(template, tmp_path / "npz")
    with pytest.raises(DatasetError) as info:
        MemorySource.from_npz(npz / "train.npz")
    msg = str(info.value)
    for needle in (str(npz / "train.npz"), "pickled", "execute arbitrary code", "allow_pickle=True",
                   "loader.allow_pickle=true", "`allow_pickle=true` for evaluate.py"):  # fmt: skip
        assert needle in msg, needle
    with pytest.raises(DatasetError, match="pickled"):
        GNSDataModule(npz, num_workers=0).setup("fit")
    source = MemorySource.from_npz(npz / "train.npz", allow_pickle=True)
    with TrajectoryStore(template / "train.h5") as store:
        assert [source.read_positions(i).tobytes() for i in range(len(source))] == [
            t.positions.tobytes() for t in store
        ]
    batch_npz = load_all(npz, allow_pickle=True)
    batch_h5 = load_all(template)
    assert np.array_equal(batch_npz["position_seq"].numpy(), batch_h5["position_seq"].numpy())
