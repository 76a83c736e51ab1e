"""Dataset generation: the presets' plans, early validation, the entry point, resume after a kill, export."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from matgns.data.npz_format import load_npz
from matgns.data.store import DatasetError, TrajectoryStore
from matgns.data.trajectory import SAND_TYPE
from matgns.workflows import generation

ROOT = Path(__file__).resolve().parents[1]


def compose_generate(*overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("generate", overrides=list(overrides))


def planned(*overrides: str):
    cfg = compose_generate(*overrides)
    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    return data, mpm, generation.plan_dataset(data, mpm)


def counts(specs, split):
    values = {}
    for s in specs:
        if s.split == split:
            key = (s.material.friction_angle, s.material.cohesion)
            values[key] = values.get(key, 0) + 1
    return values


def test_pretrain_plan_matches_the_paper():
    _, _, specs = planned("data=pretrain", "scale=paper")
    train = [s for s in specs if s.split == "train"]
    assert len(train) == 26  # the paper's pretraining set; scale=cpu trains on 100 (README "A usable cpu-scale GNS")
    assert sum(s.split == "train" for s in planned("data=pretrain")[2]) == 100
    assert {(s.material.friction_angle, s.material.cohesion) for s in specs} == {(30.0, 100.0)}
    widths = {round(s.scene.width, 4) for s in train}
    assert len(widths) > 5, "pretraining geometry must vary"


def test_friction_and_cohesion_plans_match_the_paper():
    _, _, specs = planned("data=friction")
    assert counts(specs, "train") == {(phi, 100.0): 12 for phi in (20.0, 25.0, 35.0, 40.0)}
    test = counts(specs, "test")
    assert sorted(phi for phi, _ in test) == [17.5, 20.0, 22.5, 25.0, 30.0, 35.0, 37.5, 40.0, 42.5]
    assert set(test.values()) == {15}
    # Columns 0.25-0.35 m wide and high around the paper's 0.3 x 0.3 m (issue 24: one size made held-out twins).
    assert all(0.25 - 1e-9 <= s.scene.width <= 0.35 + 1e-9 and 0.25 - 1e-9 <= s.scene.height <= 0.35 + 1e-9
               for s in specs)  # fmt: skip
    assert len({(round(s.scene.width, 4), round(s.scene.height, 4)) for s in specs}) > 20

    _, _, specs = planned("data=cohesion")
    assert counts(specs, "train") == {(0.0, c): 12 for c in (500.0, 750.0, 1000.0, 1250.0)}
    assert sorted(c for _, c in counts(specs, "test")) == [375.0, 500.0, 625.0, 750.0, 1000.0, 1125.0, 1250.0, 1375.0]


def test_friction_cohesion_plan_varies_both_keys_on_a_grid():
    data, mpm, specs = planned("data=friction_cohesion")
    sources = {(20.0, 0.0), (20.0, 1000.0), (40.0, 0.0), (40.0, 1000.0), (30.0, 500.0)}
    assert counts(specs, "train") == {point: 6 for point in sources}
    assert (25.0, 250.0) in counts(specs, "test") and (45.0, 1250.0) in counts(specs, "test")
    bad = data | {"splits": {"train": {"values": [[20.0]], "per_value": 1}}}
    with pytest.raises(ValueError, match=r"needs one value per data.vary key \['friction_angle', 'cohesion'\]"):
        generation.plan_dataset(bad, mpm)
    with pytest.raises(ValueError, match="'angle' is not a material key"):
        generation.plan_dataset(data | {"vary": ["angle", "cohesion"]}, mpm)


def test_plan_is_reproducible_and_scenes_differ():
    _, _, a = planned("data=friction")
    _, _, b = planned("data=friction")
    assert [s.as_dict() for s in a] == [s.as_dict() for s in b]
    x0 = [s.scene.x0 for s in a if s.split == "train"]
    assert len(set(x0)) > 10, "trajectories of one material must not be copies of each other"


def test_paper_scale_has_four_by_four_points_per_cell():
    _, mpm, specs = planned("data=friction", "scale=paper")
    assert mpm["particles_per_cell"] == 4
    scene = specs[0].scene  # 0.025 m / 4 = 0.00625 m between points: width / 0.00625 points per row
    assert len(scene.positions()) == round(scene.width / 0.00625) * round(scene.height / 0.00625)
    assert scene.spacing == pytest.approx(0.00625)


@pytest.mark.parametrize(
    "override, key",
    [
        ("data.vary=friction", "data.vary"),
        ("data.material.friction_angle=95", "friction_angle"),
        ("data.material.cohesion=-1", "cohesion"),
        ("+data.splits.holdout={per_value: 1}", "holdout"),
        ("mpm.courant=1.5", "courant"),
        ("mpm.shape=cubic", "shape"),
        ("data.geometry.width=[0.3,0.1]", "width"),
    ],
)
def test_bad_values_fail_before_any_simulation(override, key):
    with pytest.raises(ValueError, match=key):
        data, mpm, specs = planned("data=pretrain", override)
        generation.solver_config(mpm)


def test_dt_above_cfl_is_rejected_with_the_limit():
    _, mpm, specs = planned("data=pretrain", "mpm.dt=0.001")
    config = generation.solver_config(mpm)
    with pytest.raises(ValueError, match=r"CFL limit dx/c_p = 0.000646"):
        config.time_step([specs[0].material])


def run_generate_script(tmp_path: Path, *overrides: str, **kwargs) -> subprocess.Popen | subprocess.CompletedProcess:
    cmd = [sys.executable, str(ROOT / "generate.py"), f"paths.data_dir={tmp_path}", "progress=false",
           f"hydra.run.dir={tmp_path / 'run'}", *overrides]  # fmt: skip
    env = os.environ | {"PROJECT_ROOT": str(ROOT)}
    if kwargs.get("background"):
        return subprocess.Popen(cmd, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=600)


def test_generate_script_writes_hdf5_exports_reference_npz_and_skips_a_complete_dataset(tmp_path):
    result = run_generate_script(tmp_path, "experiment=smoke", "export_npz=true", "render=true", "render_count=1")
    assert result.returncode == 0, result.stderr[-3000:]
    out = tmp_path / "smoke_cpu"
    meta = json.loads((out / "metadata.json").read_text())
    assert meta["sequence_length"] == 20 and meta["dim"] == 2 and meta["dt"] == pytest.approx(0.0025)
    assert meta["bounds"] == [[0.0, 1.0], [0.0, 1.0]]
    assert meta["default_connectivity_radius"] == pytest.approx(0.0225)
    with TrajectoryStore(out / "train.h5") as store:
        assert len(store) == 2
        traj = store.read(0)
    assert traj.positions.shape[0] == 21 and traj.positions.shape[2] == 2
    assert (traj.particle_type == SAND_TYPE).all()
    assert traj.material["friction_angle"] == 30.0 and traj.scene["H0"] > 0
    # Gravity acts: the column's centre of mass goes down (or stays), never up.
    assert traj.positions[-1, :, 1].mean() <= traj.positions[0, :, 1].mean() + 1e-6

    exported = load_npz(out / "npz" / "train.npz", allow_pickle=True)
    assert np.array_equal(exported[0].positions, traj.positions)
    ref_meta = json.loads((out / "npz" / "metadata.json").read_text())
    assert {"bounds", "sequence_length", "default_connectivity_radius", "dim", "dt", "vel_mean", "vel_std",
            "acc_mean", "acc_std"} <= set(ref_meta)  # fmt: skip
    assert (out / "renders" / "test_snapshots.png").stat().st_size > 0
    assert (out / "renders" / "test_traj_00000.gif").stat().st_size > 0

    before = {p.name: p.stat().st_mtime_ns for p in out.glob("*.h5")}
    again = run_generate_script(tmp_path, "experiment=smoke")
    assert again.returncode == 0, again.stderr[-3000:]
    assert {p.name: p.stat().st_mtime_ns for p in out.glob("*.h5")} == before, "a complete dataset was regenerated"


def test_generation_killed_midway_resumes_without_redoing_finished_trajectories(tmp_path, monkeypatch):
    overrides = [
        "data=pretrain", "data.name=resume", "mpm.num_frames=120", "workers=1", "batch_size=1",
        "data.splits.train.per_value=6", "data.splits.valid.per_value=0", "data.splits.test.per_value=0",
    ]  # fmt: skip
    proc = run_generate_script(tmp_path, *overrides, background=True)
    parts = tmp_path / "resume_cpu" / "parts" / "train"
    deadline = time.time() + 240
    while time.time() < deadline and len(list(parts.glob("traj_*.h5"))) < 2:
        time.sleep(0.05)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    done_before = sorted(p.name for p in parts.glob("traj_*.h5"))
    assert 2 <= len(done_before) < 6, f"kill came too late or too early: {done_before}"
    assert not (tmp_path / "resume_cpu" / "train.h5").exists()

    simulated: list[str] = []
    real = generation._simulate_batch

    def counting(job):
        simulated.extend(s.name for s in job[0])
        return real(job)

    monkeypatch.setattr(generation, "_simulate_batch", counting)
    cfg = compose_generate(*overrides, f"paths.data_dir={tmp_path}")
    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    files = generation.generate_dataset(data, mpm, tmp_path / "resume_cpu", workers=1, progress=False)
    assert sorted(simulated) == sorted(f"traj_{i:05d}" for i in range(6) if f"traj_{i:05d}.h5" not in done_before)
    with TrajectoryStore(files["train"], verify=True) as store:
        assert store.names == [f"traj_{i:05d}" for i in range(6)]


def test_parts_of_another_plan_are_refused(tmp_path):
    overrides = ["data=pretrain", "mpm.num_frames=3", "data.splits.train.per_value=1",
                 "data.splits.valid.per_value=0", "data.splits.test.per_value=0"]  # fmt: skip
    data, mpm, _ = planned(*overrides)
    parts = tmp_path / "parts"
    parts.mkdir()
    (parts / "plan.json").write_text(json.dumps({"plan_sha256": "something else"}))
    with pytest.raises(DatasetError, match="different plan"):
        generation.generate_dataset(data, mpm, tmp_path, workers=1, progress=False)
