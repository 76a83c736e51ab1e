"""benchmarks/findings_compute.py (finding C8): each stage of the compute preset timed by its rate, a step from the
difference of a long and a short run without their validations, a validation apart, multiplied out to the stage."""

from __future__ import annotations

import pytest
from benchmark_scripts import load


def _script():
    return load("findings_compute")


def test_the_stages_are_the_compute_presets_points_without_their_epoch_budget():
    compute = _script()
    stages = compute.stage_overrides()
    assert list(stages) == ["pretrain", "finetune", "film"]
    assert stages["pretrain"] == ["model=gns", "data=pretrain"]
    assert {"model=finetune", "material=40", "ablation.layers=1", "model.pretrained=shipped"} <= set(stages["finetune"])
    assert "model=film" in stages["film"] and not any(o.startswith("model.epochs") for v in stages.values() for o in v)


def _summary(steps, training, validation, validations=1, samples=4560, batch=2):
    return {"global_step": steps, "training_time_s": training, "validation_time_s": validation,
            "validations": validations, "train_samples": samples, "samples_seen": steps * batch,
            "numerics": {"machine": "AMD EPYC"}, "precision": "bf16-mixed"}  # fmt: skip


def test_a_step_costs_the_difference_of_the_runs_without_validation_and_a_stage_is_multiplied_out():
    compute = _script()
    # 30 s for 200 steps (5 s of it the closing validation), 70 s for 600 (6 s): (64 - 25) / 400 s a step
    cost = compute.stage_cost(_summary(200, 30.0, 5.0), _summary(600, 70.0, 6.0))
    assert cost["seconds_per_step"] == pytest.approx(39.0 / 400) and cost["seconds_per_validation"] == 5.5
    assert cost["batch"] == 2 and cost["train_samples"] == 4560
    film = compute.stage_time("film", cost, 1000)  # 25 epochs of 4,560 samples in steps of 2
    assert film["steps"] == 57_000 and film["validations"] == 57 and film["epochs"] == pytest.approx(25.0)
    assert film["seconds"] == pytest.approx(57_000 * 39.0 / 400 + 57 * 5.5)
    pre = compute.stage_time("pretrain", cost | {"batch": 8, "train_samples": 9500}, 1000)  # as shipped
    assert pre["steps"] == 27_500 and pre["validations"] == 28 and pre["epochs"] == pytest.approx(27_500 * 8 / 9500)


def test_a_run_whose_time_misses_a_fit_is_refused(tmp_path):
    import json

    compute = _script()
    folder = tmp_path / "run"
    folder.mkdir()
    (folder / "train_summary.json").write_text(json.dumps(_summary(200, 30.0, 5.0) |
                                                          {"training_time_covers_resumes": False}))  # fmt: skip
    with pytest.raises(RuntimeError, match="does not cover its fits"):
        compute.timed_run("film", [], 200, folder, dry_run=False)
