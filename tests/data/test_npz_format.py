"""Reference GNS .npz import/export: round trips, pickle refusal, validation naming file and key."""

from __future__ import annotations

import json
import logging
import math
import zipfile
from pathlib import Path

import numpy as np
import pytest

from matgns.data.npz_format import export_npz, load_metadata_json, load_npz, material_property
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import DatasetError, write_metadata_json
from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE, Trajectory


def make_traj(name: str, seed: int = 0, t: int = 10, n: int = 25, dim: int = 2) -> Trajectory:
    rng = np.random.default_rng(seed)
    pos = rng.uniform(0.0, 1.0, size=(t, n, dim)).astype(np.float32)
    types = np.full(n, SAND_TYPE)
    types[-2:] = KINEMATIC_TYPE
    return Trajectory(
        name=name,
        positions=pos,
        particle_type=types,
        material={"friction_angle": 25.0 + 5 * seed, "cohesion": 1500.0 * seed, "density": 1800.0},
        scene={"H0": 0.3, "L0": 0.15, "g": 9.81, "frame_dt": 0.0025, "seed": seed, "tag": "col"},
    )


def metadata_for(trajs: list[Trajectory], **extra) -> dict:
    return build_metadata(
        compute_stats(trajs),
        bounds=[[0.0, 1.0], [0.0, 1.0]],
        sequence_length=trajs[0].num_frames - 1,
        connectivity_radius=0.05,
        dim=2,
        dt=0.0025,
        **extra,
    )


def test_reference_round_trip_and_reference_loader_semantics(tmp_path: Path) -> None:
    trajs = [make_traj(f"simulation_trajectory_{i}", seed=i) for i in range(3)]
    path = export_npz(trajs, tmp_path / "train.npz", metadata=metadata_for(trajs, material_feature_len=1))
    assert set(load_metadata_json(tmp_path / "metadata.json")) >= {"dt", "vel_std", "material_feature_len"}

    # What the reference GNS data loader does with the file.
    with np.load(path, allow_pickle=True) as f:
        data = [item for _, item in f.items()]
    assert len(data) == 3 and len(data[0]) >= 3
    for (x, ptype, mat), traj in zip(data, trajs, strict=True):
        assert x.dtype == np.float32 and x.tobytes() == traj.positions.tobytes()
        assert np.array_equal(np.full(x.shape[1], ptype, dtype=int), traj.particle_type)
        tan_phi = math.tan(math.radians(traj.material["friction_angle"]))
        assert np.array_equal(np.full(x.shape[1], mat, dtype=float), np.full(x.shape[1], tan_phi))

    loaded = load_npz(path, allow_pickle=True)
    assert [t.name for t in loaded] == [t.name for t in trajs]
    for got, want in zip(loaded, trajs, strict=True):
        assert got.positions.tobytes() == want.positions.tobytes()
        assert got.particle_type.dtype == np.int64 and np.array_equal(got.particle_type, want.particle_type)
        assert got.material.keys() == {"friction_angle"}
        assert got.material["friction_angle"] == pytest.approx(want.material["friction_angle"], rel=1e-12)
        moving = want.positions[0][want.particle_type != KINEMATIC_TYPE]
        assert got.scene["frame_dt"] == 0.0025 and got.scene["g"] == 9.81
        assert got.scene["L0"] == pytest.approx(float(np.ptp(moving[:, 0])))
        assert got.scene["H0"] == pytest.approx(float(np.ptp(moving[:, 1])))


def test_assumed_scene_values_are_logged_and_recorded(tmp_path: Path, caplog) -> None:
    """A reference file has no H0, L0 or g: what is assumed moves t / tau_c (the early window), so it is said once per
    file and kept in each trajectory's scene; values given as scene_defaults are not assumed."""
    trajs = [make_traj(f"simulation_trajectory_{i}", seed=i) for i in range(3)]
    path = export_npz(trajs, tmp_path / "train.npz", metadata=metadata_for(trajs))
    with caplog.at_level(logging.WARNING, logger="matgns.data.npz_format"):
        loaded = load_npz(path, allow_pickle=True)
    assert all(t.scene["inferred"] == "L0,H0,g" for t in loaded)
    (record,) = [r for r in caplog.records if "assumed" in r.getMessage()]
    text = record.getMessage()
    assert str(path) in text and "g = 9.81 m/s^2 for 3 of 3 trajectories" in text and "scene_defaults" in text
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="matgns.data.npz_format"):
        partial = load_npz(path, allow_pickle=True, scene_defaults={"H0": 0.3, "g": 9.8})
    assert all(t.scene["inferred"] == "L0" and t.scene["g"] == 9.8 for t in partial)
    assert "L0 (initial width" in caplog.text and "H0 (" not in caplog.text
    caplog.clear()
    with caplog.at_level(logging.WARNING, logger="matgns.data.npz_format"):
        given = load_npz(path, allow_pickle=True, scene_defaults={"H0": 0.3, "L0": 0.15, "g": 9.81})
    assert all("inferred" not in t.scene for t in given) and "assumed" not in caplog.text
    plain = load_npz(export_npz(trajs, tmp_path / "plain.npz", format="plain"))  # stores its scenes: none assumed
    assert all("inferred" not in t.scene for t in plain)


def test_plain_round_trip_is_exact_and_pickle_free(tmp_path: Path) -> None:
    trajs = [make_traj("a", seed=1), make_traj("b", seed=2, t=8, n=7)]
    path = export_npz(trajs, tmp_path / "valid.npz", format="plain", compress=True)
    with np.load(path, allow_pickle=False) as f:  # every entry loads without pickle
        assert {k: f[k].dtype.hasobject for k in f.files} == dict.fromkeys(f.files, False)
        assert "a/positions" in f.files and "b/material_property" in f.files
    loaded = load_npz(path)  # allow_pickle=False is enough
    for got, want in zip(loaded, trajs, strict=True):
        assert got.name == want.name
        assert got.positions.tobytes() == want.positions.tobytes()
        assert np.array_equal(got.particle_type, want.particle_type)
        assert got.material == want.material and got.scene == want.scene


def test_pickle_refused_with_clear_message(tmp_path: Path) -> None:
    path = export_npz([make_traj("t0")], tmp_path / "test.npz")
    with pytest.raises(DatasetError) as info:
        load_npz(path, metadata={"dt": 0.01})
    msg = str(info.value)
    for needle in ["test.npz", "'t0'", "pickled", "execute", "allow_pickle=True", "loader.allow_pickle=true"]:
        assert needle in msg, needle


@pytest.mark.parametrize(
    ("feature", "key", "expected_prop"),
    [
        ("friction_angle", "friction_angle", 30.0),
        ("cohesion", "cohesion", 1.5),  # Pa -> kPa
        ("tan_phi", "friction_angle", math.tan(math.radians(30.0))),
    ],
)
def test_material_features(tmp_path: Path, feature: str, key: str, expected_prop: float) -> None:
    traj = make_traj("m", seed=1)
    assert material_property(traj, feature) == pytest.approx(expected_prop)
    path = export_npz([traj], tmp_path / "x.npz", material_feature=feature)
    (got,) = load_npz(path, allow_pickle=True, material_feature=feature, metadata={"dt": 0.01})
    assert got.material == {key: pytest.approx(traj.material[key])}


def test_material_none_writes_two_tuples(tmp_path: Path) -> None:
    path = export_npz([make_traj("m")], tmp_path / "x.npz", material_feature="none")
    with np.load(path, allow_pickle=True) as f:
        assert len(f["m"]) == 2
    (got,) = load_npz(path, allow_pickle=True, metadata={"dt": 0.01})
    assert got.material == {} and got.scene["frame_dt"] == 0.01


def test_bad_choices_list_allowed(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="tan_phi, friction_angle, cohesion, none"):
        export_npz([make_traj("m")], tmp_path / "x.npz", material_feature="phi")
    with pytest.raises(ValueError, match="reference, plain"):
        export_npz([make_traj("m")], tmp_path / "x.npz", format="pickle")
    assert list(tmp_path.iterdir()) == []


def test_failed_export_leaves_no_file(tmp_path: Path) -> None:
    bad = make_traj("bad")
    bad.material.pop("friction_angle")
    with pytest.raises(ValueError, match="'bad'.*friction_angle"):
        export_npz([make_traj("ok"), bad], tmp_path / "x.npz")
    assert list(tmp_path.iterdir()) == []


def _obj(*items) -> np.ndarray:
    arr = np.empty(len(items), dtype=object)
    for i, item in enumerate(items):
        arr[i] = item
    return arr


def test_old_two_tuple_and_gns_data_variants(tmp_path: Path) -> None:
    pos = np.random.default_rng(0).random((7, 5, 2)).astype(np.float32)
    np.savez(tmp_path / "old.npz", simulation_trajectory_0=_obj(pos, np.full(5, 6)))
    (got,) = load_npz(tmp_path / "old.npz", allow_pickle=True, metadata={"dt": 0.005})
    assert got.positions.tobytes() == pos.tobytes() and got.material == {}
    assert got.scene["frame_dt"] == 0.005

    table = np.empty((2, 3), dtype=object)
    for i in range(2):
        table[i] = [pos + i, 6, 0.5]  # scalar particle type, as the reference loader allows
    np.savez(tmp_path / "gns.npz", gns_data=table)
    loaded = load_npz(tmp_path / "gns.npz", allow_pickle=True, metadata={"dt": 0.005})
    assert [t.name for t in loaded] == ["gns_data_0", "gns_data_1"]
    assert np.array_equal(loaded[1].particle_type, np.full(5, 6))
    assert loaded[1].material["friction_angle"] == pytest.approx(math.degrees(math.atan(0.5)))


def _good(t: int = 8, n: int = 4) -> np.ndarray:
    return np.random.default_rng(0).random((t, n, 2)).astype(np.float32)


@pytest.mark.parametrize(
    ("entries", "match"),
    [
        ({"tr/particle_type": np.full(4, 6)}, "'tr'.*positions missing"),
        ({"tr": _obj(_good()[0], np.full(4, 6))}, "'tr'.*ndim 3"),
        ({"tr": _obj(_good(), np.full(5, 6))}, "'tr'.*particle_type"),
        ({"tr": _obj(np.where(np.eye(4, 2)[None] > 0, np.nan, _good()), np.full(4, 6))}, "'tr'.*NaN"),
        ({"tr": _obj(_good(t=6), np.full(4, 6))}, "'tr'.*6 frames, need at least 7"),
        ({"tr": _obj(_good(n=0), np.full(0, 6))}, "'tr'.*zero particles"),
        ({"tr": _obj(_good(), np.full(4, 6), np.ones(3))}, "'tr'.*material_property"),
        ({"tr": _obj(_good())}, "'tr'.*1 items"),
        ({"tr": _good()}, "'tr'.*bare numeric"),
    ],
)
def test_validation_names_file_and_key(tmp_path: Path, entries: dict, match: str) -> None:
    path = tmp_path / "broken.npz"
    np.savez(path, **entries)
    with pytest.raises(DatasetError, match=r"broken\.npz.*" + match):
        load_npz(path, allow_pickle=True, metadata={"dt": 0.01})


def test_min_frames_is_a_parameter(tmp_path: Path) -> None:
    path = tmp_path / "short.npz"
    np.savez(path, tr=_obj(_good(t=3), np.full(4, 6)))
    (got,) = load_npz(path, allow_pickle=True, metadata={"dt": 0.01}, min_frames=3)
    assert got.num_frames == 3


def test_metadata_sources_and_errors(tmp_path: Path) -> None:
    traj = make_traj("t")
    path = export_npz([traj], tmp_path / "train.npz", format="plain")
    (tmp_path / "t.npz").write_bytes(path.read_bytes())
    with pytest.raises(DatasetError, match="frame_dt unknown"):
        load_npz(export_npz([traj], tmp_path / "ref.npz"), allow_pickle=True)
    write_metadata_json(tmp_path / "metadata.json", {"dt": 0.02, "dim": 3})
    with pytest.raises(DatasetError, match="dim"):
        load_npz(tmp_path / "ref.npz", allow_pickle=True)
    (got,) = load_npz(
        tmp_path / "ref.npz", allow_pickle=True, metadata={"dt": 0.02}, scene_defaults={"H0": 9.0}
    )
    assert got.scene["H0"] == 9.0 and got.scene["frame_dt"] == 0.02

    meta = metadata_for([traj])
    for key in meta:
        partial = {k: v for k, v in meta.items() if k != key}
        (tmp_path / "m.json").write_text(json.dumps(partial))
        with pytest.raises(DatasetError, match=f"m.json: missing required key '{key}'"):
            load_metadata_json(tmp_path / "m.json")
    (tmp_path / "m.json").write_text("{not json")
    with pytest.raises(DatasetError, match="not valid JSON"):
        load_metadata_json(tmp_path / "m.json")


def test_not_an_npz(tmp_path: Path) -> None:
    (tmp_path / "x.npz").write_bytes(b"nope")
    with pytest.raises(DatasetError, match=r"x\.npz.*zip"):
        load_npz(tmp_path / "x.npz")
    with zipfile.ZipFile(tmp_path / "y.npz", "w") as zf:
        zf.writestr("readme.txt", "hello")
    with pytest.raises(DatasetError, match=r"y\.npz.*no trajectories"):
        load_npz(tmp_path / "y.npz")
