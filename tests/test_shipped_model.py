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
    """The card records the scene, material and solver its reference test trajectory came from; the MPM
    regenerates it alone (per-scene time steps: bit-identical to its generation batch) and the model must give
    the recorded one-step errors on it. The solver must be today's ground truth: the fixed wall (issue 23) and
    per-scene time steps (issue 27)."""
    from matgns.mpm.material import MohrCoulomb
    from matgns.mpm.scene import ColumnScene
    from matgns.mpm.solver import MPMSolver, SolverConfig

    card = shipped()["matgns_card"]
    reference = card["reference_trajectory"]
    solver_fields = dict(reference["solver"]) | {"domain": tuple(reference["solver"]["domain"])}
    assert solver_fields["wall_normal_transfer"] == "pic" and solver_fields["scene_time_step"] == "per_scene"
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


def test_the_card_names_the_validation_rule_s_pick_and_carries_the_bar_s_numbers():
    """Shipped by benchmarks/ship_long_run.py: the candidates sorted by the rule (fewest validation rollouts out
    of the box, then validation MSE), the shipped one first unless the card says why not; the bar's splits."""
    card = shipped()["matgns_card"]
    candidates = card["selection"]["candidates"]
    keys = [(c["valid_out_of_box"], c["valid_rollout_mse"]) for c in candidates]
    assert keys == sorted(keys) and len(candidates) >= 2
    assert candidates[0]["step"] == card["source"]["step"] or card["selection"]["not_the_pick"]
    assert {"valid", "test", "shapes"} <= set(card["metrics"])
    assert card["source"]["samples"] == 8 * card["source"]["step"]


def test_the_shipped_model_was_trained_on_the_dataset_the_default_config_plans_today():
    """The card's dataset plan is the one `python generate.py` (data=pretrain, scale=cpu) makes now: a change to
    the preset or the solver that would give users other training data than the shipped model's fails here."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    from matgns.workflows.generation import plan_dataset, plan_hash, solver_config

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("generate")
    data, mpm = OmegaConf.to_container(cfg.data, resolve=True), OmegaConf.to_container(cfg.mpm, resolve=True)
    radius = float(data.get("connectivity_radius", mpm.get("connectivity_radius", 0.025)))
    digest = plan_hash(plan_dataset(data, mpm), solver_config(mpm), radius)
    assert digest == shipped()["matgns_card"]["dataset"]["plan_sha256"]
