"""forward=mpm: the Bayesian-optimisation inversion with the MPM itself as the forward model, on a tiny cohesion
dataset (20 frames of 0.01 s; 7 trajectories, the target 1125 Pa sharing its generation batch of 4 with a valid
and another test trajectory, so the batch rebuild crosses a split boundary)."""

from __future__ import annotations

import json
import logging
from pathlib import Path

import numpy as np
import pytest
import torch
from omegaconf import OmegaConf
from test_inverse import compose_invert

from matgns.data.store import TrajectoryStore
from matgns.objectives import mped
from matgns.tasks.invert import load_target
from matgns.workflows.generation import generate_dataset
from matgns.workflows.inverse import MPMInverseProblem, mpm_forward, mpm_parameter

TRUE_C = 1125.0
# The cpu scale's frame interval (smoke uses 0.0025 s): 20 frames of 0.01 s are long enough for the solver to
# adapt its time step (42 steps per frame at the end instead of 31), which is what makes the batch matter.
DATA = ["data=cohesion", "scale.frame_dt=0.01", "data.splits.train.values=[500.0,1250.0]",
        "data.splits.valid.values=[500.0]", f"data.splits.test.values=[{TRUE_C},375.0]", "material=1125"]  # fmt: skip


@pytest.fixture(scope="module")
def tiny_data(tmp_path_factory) -> Path:
    """The tiny dataset, generated as generate.py / train.py do (batches of 4): the plan's batches are
    [train x 4], [valid/traj_00000, test/traj_00000 (1125 Pa), test/traj_00001 (375 Pa)]."""
    root = tmp_path_factory.mktemp("mpm_invert") / "data"
    cfg = compose_invert(root, root.parent / "gen", *DATA)
    generate_dataset(OmegaConf.to_container(cfg.data, resolve=True), OmegaConf.to_container(cfg.mpm, resolve=True),
                     Path(cfg.dataset_dir), workers=1, batch_size=4, cache_dir=Path(cfg.paths.cache_dir) / "warp",
                     progress=False)  # fmt: skip
    return root


def problem_of(data_dir: Path, tmp: Path, *overrides: str, objective: str = "mean_distance") -> MPMInverseProblem:
    """The MPM inverse problem the task builds for ``overrides`` (composed like invert.py)."""
    cfg = compose_invert(data_dir, tmp, *DATA, "forward=mpm", *overrides)
    parameter = mpm_parameter(list(cfg.data.material_keys))
    target = load_target(cfg, {}, None)
    forward = mpm_forward(OmegaConf.to_container(cfg.data, resolve=True), OmegaConf.to_container(cfg.mpm, resolve=True),
                          Path(cfg.dataset_dir), str(cfg.split), target["name"], parameter.material_key,
                          batch=str(cfg.mpm_forward.batch), batch_size=int(cfg.mpm_forward.batch_size),
                          cache_dir=Path(cfg.paths.cache_dir) / "warp")  # fmt: skip
    return MPMInverseProblem(forward, target["positions"], target["particle_type"], parameter, objective)


def test_the_mpm_at_the_true_cohesion_reproduces_the_stored_target_and_scores_zero(tiny_data, tmp_path):
    problem = problem_of(tiny_data, tmp_path)
    forward = problem.forward
    assert [f"{s.split}/{s.name}" for s in forward.specs] == ["test/traj_00000"]  # solo: its own time step
    assert forward.spec.material.cohesion == TRUE_C and problem.final_frame == 20 and problem.steps == 15
    frames, record = forward.simulate(TRUE_C, 20)
    with TrajectoryStore(Path(tiny_data) / "smoke_cpu" / "test.h5") as store:
        stored = store.read("traj_00000")
    assert record["steps_per_frame"] == stored.scene["steps_per_frame"] > 31  # the time step adapted
    np.testing.assert_array_equal(frames, stored.positions)  # every frame, bit for bit (deterministic on the CPU)
    # Tolerance 0: the simulated frame is the stored one, so the well-posed objectives are exactly 0 ...
    assert problem.evaluate(TRUE_C) == 0.0 and problem.deviation(TRUE_C) == 0.0
    losses = problem.evaluate_all(TRUE_C)["losses"]
    assert losses["mean_distance"] == losses["chamfer"] == losses["runout_height"] == 0.0
    # ... and MPED scores the target against itself (its diameter: MPED is never 0 for identical clouds).
    target = torch.from_numpy(stored.positions[20])
    assert losses["mped"] == float(mped(target, target)) > 0.1
    assert len(problem.simulations) == 1  # one simulation for three evaluations: a value is simulated once


def test_another_cohesion_scores_above_zero_and_the_scene_alone_misses_the_target(tiny_data, tmp_path):
    problem = problem_of(tiny_data, tmp_path)
    losses = problem.evaluate_all(700.0)["losses"]
    assert losses["mean_distance"] > 1e-3 and losses["chamfer"] > 0.0 and losses["runout_height"] > 0.0
    assert problem.evaluate(1375.0) > 0.0
    # Among its generation batch the scene keeps its own time step (mpm.scene_time_step=per_scene), so the batch
    # reproduces the target exactly as the scene alone does (before, with one dt per launch, alone missed it by
    # 4e-5 m after 0.2 s here and 3.7 cm after 1 s on data/cohesion_cpu).
    batched = problem_of(tiny_data, tmp_path, "mpm_forward.batch=dataset")
    assert len(batched.forward.specs) == 3 and batched.deviation(TRUE_C) == 0.0 and batched.evaluate(TRUE_C) == 0.0


def test_forward_mpm_refuses_gradient_target_files_and_a_dataset_of_another_plan(tiny_data, tmp_path):
    from matgns.tasks.invert import run_invert

    def run(*overrides: str) -> None:
        run_invert(compose_invert(tiny_data, tmp_path, *DATA, "forward=mpm", *overrides))

    with pytest.raises(ValueError, match=r"methods=\['bo', 'gradient'\] with forward=mpm: .*allowed with "
                                         r"forward=mpm: methods=\[bo\]"):  # fmt: skip
        run("methods=[bo,gradient]")
    with pytest.raises(ValueError, match=r"target_file=.*test.h5 with forward=mpm: a file holds no scene to rebuild"):
        run("methods=[bo]", f"target_file={tiny_data / 'smoke_cpu' / 'test.h5'}")
    with pytest.raises(ValueError, match="forward='fem'; allowed: gns, mpm"):
        run_invert(compose_invert(tiny_data, tmp_path, *DATA, "forward=fem", "methods=[bo]"))
    with pytest.raises(ValueError, match="was generated from another plan than data='smoke'"):
        run("methods=[bo]", "mpm.damping=0.1")  # the scenes it would rebuild are not this dataset's


def test_invert_with_the_mpm_forward_writes_the_report(tiny_data, tmp_path, caplog):
    from matgns.tasks.invert import run_invert

    cfg = compose_invert(tiny_data, tmp_path, *DATA, "forward=mpm", "methods=[bo]", "objective=mean_distance",
                         "ckpt_path=/nonexistent.ckpt", "bo.n_trials=3", "bo.startup_trials=2",
                         "landscape_points=2")  # fmt: skip
    with caplog.at_level(logging.INFO, logger="matgns"):
        report = run_invert(cfg)
    saved = json.loads((tmp_path / "inverse.json").read_text())
    assert saved["forward"] == report["forward"] == "mpm" and saved["checkpoint"] is None
    bo = saved["bo"]
    assert bo["evaluations"] == 3 == len(bo["trace"]) and bo["seeds"] == [0]  # one seed (compose_invert)
    # the estimate is the best point the GP chose (trial 3), not the initial design's best (trials 1-2)
    assert bo["estimate"] == bo["trace"][2]["value"] and bo["per_seed"][0]["chosen_by"] == "gp"
    assert bo["per_seed"][0]["initial_best"]["value"] in (bo["trace"][0]["value"], bo["trace"][1]["value"])
    assert all(t["wall_time_s"] > 0 for t in bo["trace"] if not t["cached"])
    assert saved["at_truth"]["mean_distance"] == 0.0 and saved["mpm"]["max_deviation_at_truth_m"] == 0.0
    runs = saved["mpm"]["simulations"]
    values = {t["value"] for t in bo["trace"]} | set(saved["landscape"]["values"]) | {TRUE_C}
    assert sorted(r["value"] for r in runs) == sorted(values)  # each distinct value simulated once
    assert all(r["wall_time_s"] > 0 for r in runs) and saved["wall_time_s"] >= sum(r["wall_time_s"] for r in runs)
    assert saved["mpm"]["batch_members"] == ["test/traj_00000"] and saved["parameter"]["normalization"] is None
    # One log line per evaluation: 3 trials, 2 landscape points, the estimate's overlay, the true value.
    assert sum("MPM evaluation" in r.getMessage() for r in caplog.records) == 3 + 2 + 1 + 1
    md = (tmp_path / "inverse.md").read_text()
    assert "forward model: the MPM itself" in md and "simulated alone on" in md and "Total wall time" in md
    assert "reproduces the stored target frame exactly" in md
