"""benchmarks/ship_long_run.py: the shipped model is the validation rule's pick, never the test's."""

from __future__ import annotations

import json

import pytest
from benchmark_scripts import load


def _script():
    return load("ship_long_run")


def _record(step, split, sha, in_box, mse):
    rollouts = [{"in_box": float(b), "full_length": 1.0, "deposit_length_error": 0.1} for b in in_box]
    return {"step": step, "samples": 8 * step, "split": split, "sha256": sha, "checkpoint": f"/x/step-{step}.ckpt",
            "summary": {"rollout_mse": mse}, "trajectories": rollouts}  # fmt: skip


def _write(folder, label, step, sha, valid, test):
    for split, (in_box, mse) in (("valid", valid), ("test", test), ("shapes", test)):
        (folder / f"{label}_{step:06d}_{split}.json").write_text(json.dumps(_record(step, split, sha, in_box, mse)))


def test_the_pick_keeps_most_validation_rollouts_inside_then_the_lowest_mse_whatever_the_test_says(tmp_path):
    ship = _script()
    _write(tmp_path, "step", 16500, "a", ([1, 1, 0], 1e-4), ([1, 1, 1], 1e-4))  # best on test: not the pick
    (tmp_path / "step_016500_valid.json").write_text(json.dumps(_record(16500, "valid", "kept", [1, 1, 0], 1e-4)))
    _write(tmp_path, "step", 22000, "b", ([1, 1, 1], 4e-4), ([1, 0, 0], 5e-4))
    _write(tmp_path, "best", 20000, "c", ([1, 1, 1], 2e-4), ([0, 0, 0], 5e-4))
    (tmp_path / "step_027500_test.json").write_text(json.dumps(_record(27500, "test", "d", [1], 1e-5)))  # no valid
    rows = ship.candidates(tmp_path)
    assert [(r["step"], r["valid_out_of_box"]) for r in rows] == [(20000, 0), (22000, 0), (16500, 1)]
    table = ship.table(rows)
    assert "| 20,000 (pick) | 160,000 | 0 | 0.0002 | 0 |" in table and "27,500" not in table


def test_another_validation_split_ranks_the_same_candidates_in_its_own_order(tmp_path):
    """choose --validation DIR (e.g. the stratified valid_strat points): its records replace the training's
    validation split, step by step; a step it has no record of drops out."""
    ship = _script()
    _write(tmp_path, "step", 16500, "a", ([1, 1, 0], 1e-4), ([1, 1, 1], 1e-4))
    _write(tmp_path, "step", 22000, "b", ([1, 1, 1], 4e-4), ([1, 0, 0], 5e-4))
    _write(tmp_path, "step", 27500, "c", ([1, 1, 1], 3e-4), ([1, 0, 0], 5e-4))
    other = tmp_path / "strat"
    other.mkdir()
    (other / "step_016500_valid_strat.json").write_text(json.dumps(_record(16500, "valid_strat", "a", [1, 1], 9e-4)))
    (other / "step_022000_valid_strat.json").write_text(json.dumps(_record(22000, "valid_strat", "b", [1, 0], 1e-4)))
    assert [r["step"] for r in ship.candidates(tmp_path)] == [27500, 22000, 16500]
    rows = ship.candidates(tmp_path, validation=other)
    assert [(r["step"], r["valid_out_of_box"]) for r in rows] == [(16500, 0), (22000, 1)]


def test_shipping_a_checkpoint_that_is_not_the_pick_is_refused_without_a_reason(tmp_path, monkeypatch):
    import torch

    import matgns.lit.checkpoints as checkpoints

    ship = _script()

    ckpt = tmp_path / "c.ckpt"
    torch.save({"global_step": 22000}, ckpt)
    monkeypatch.setattr(checkpoints, "file_sha256", lambda path: "b")
    rows = [{"step": 20000}, {"step": 22000}]
    with pytest.raises(SystemExit, match="not the validation rule's pick"):
        ship.ship(ckpt, rows, None)
    with pytest.raises(SystemExit, match="not evaluated"):
        ship.ship(ckpt, [{"step": 1}], None)
