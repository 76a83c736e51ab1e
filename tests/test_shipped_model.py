"""The shipped pretrained model (src/matgns/pretrained/): a weights-only file that every task opens like a
checkpoint, whose recorded one-step metrics it reproduces on a test trajectory the MPM regenerates."""

from __future__ import annotations

import logging
from pathlib import Path

import numpy as np
import pytest
import torch

from matgns.lit.checkpoints import SHIPPED, SHIPPED_KEYS, find_checkpoint, load_module
from matgns.workflows.evaluation import one_step_errors

ROOT = Path(__file__).resolve().parents[1]


def shipped() -> dict:
    return torch.load(SHIPPED, map_location="cpu", weights_only=True)


def test_the_shipped_file_holds_weights_statistics_and_a_card_only():
    checkpoint = shipped()
    assert set(checkpoint) == {*SHIPPED_KEYS, "matgns_card"}
    assert SHIPPED.stat().st_size < 8 * 2**20 and SHIPPED.with_suffix(".md").is_file()
    meta = checkpoint["hyper_parameters"]["metadata"]
    assert {"vel_mean", "vel_std", "acc_mean", "acc_std", "bounds", "dt"} <= set(meta)
    assert checkpoint["hyper_parameters"]["model"]["num_message_passing"] == 10


def test_shipped_is_a_checkpoint_name_and_the_fallback_of_a_missing_pretraining(tmp_path, caplog):
    assert find_checkpoint("shipped", tmp_path) == str(SHIPPED)
    with pytest.raises(FileNotFoundError, match="no best"):
        find_checkpoint("best", tmp_path, "pretrain")  # only where a pretrained model is wanted
    with caplog.at_level(logging.INFO, logger="matgns"):
        assert find_checkpoint("best", tmp_path, "pretrain", shipped_fallback=True) == str(SHIPPED)
    assert "using the shipped pretrained model" in caplog.text


def test_the_shipped_model_reproduces_its_recorded_one_step_metrics_on_a_regenerated_trajectory():
    """The card records the solver batch its reference trajectory came from (scenes, materials and the solver: the
    ground truth before issue 23's wall fix, ``wall_normal_transfer="flip"``); the MPM regenerates it and the model
    must give the recorded one-step errors on it."""
    from matgns.mpm.material import MohrCoulomb
    from matgns.mpm.scene import ColumnScene
    from matgns.mpm.solver import MPMSolver, SolverConfig

    card = shipped()["matgns_card"]
    reference = card["reference_trajectory"]
    solver_fields = dict(reference["solver"]) | {"domain": tuple(reference["solver"]["domain"])}
    # The ground truth it was trained on, stated: the pre-fix wall and one time step per launch.
    assert solver_fields["wall_normal_transfer"] == "flip" and solver_fields["scene_time_step"] == "shared"
    config = SolverConfig(**solver_fields)
    batch = reference["batch"]
    scenes = [ColumnScene(**(s["scene"] | {"domain": tuple(s["scene"]["domain"])})) for s in batch]
    solver = MPMSolver(scenes, [MohrCoulomb(**s["material"]) for s in batch], config)
    trajs = solver.trajectories(solver.run(), [s["name"] for s in batch])
    traj = next(t for t, s in zip(trajs, batch) if s["split"] == reference["split"] and s["name"] == reference["name"])
    model = load_module(SHIPPED).gns.eval()
    positions = torch.from_numpy(np.asarray(traj.positions, dtype=np.float32))
    types = torch.from_numpy(np.asarray(traj.particle_type, dtype=np.int64))
    errors = one_step_errors(model, positions, types, None, int(reference["one_step_frames"]))
    for key in ("one_step_acc_mse", "one_step_pos_mse"):
        assert errors[key] == pytest.approx(reference[key], rel=1e-4), key
