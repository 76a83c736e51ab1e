"""benchmarks/findings_gate.py: the gate's trainings are points of the findings studies, with the grid's overrides,
in the folders the full studies use, whole seeds first."""

from __future__ import annotations

from benchmark_scripts import load


def _script():
    return load("findings_gate")


def test_the_gate_trains_full_fine_tuning_at_three_angles_and_the_continued_control_three_seeds_each(tmp_path):
    gate = _script()
    runs = gate.plan([f"paths.log_dir={tmp_path}"])
    names = [folder.name for folder, _ in runs]
    assert len(runs) == 12 and len(set(names)) == 12
    assert names[:4] == ["finetune_l10_phi20_s42", "finetune_l10_phi35_s42", "finetune_l10_phi40_s42",
                         "continued_s42"]  # fmt: skip
    layers_dir, layers = gate.study_points("findings_layers", [f"paths.log_dir={tmp_path}"])
    friction_dir, friction = gate.study_points("findings_friction", [f"paths.log_dir={tmp_path}"])
    for folder, overrides in runs:
        study_dir, points = (layers_dir, layers) if folder.parent == layers_dir else (friction_dir, friction)
        assert folder.parent == study_dir and overrides == [f"experiment={study_dir.name[:-4]}", *points[folder.name]]
    fine = dict((f.name, o) for f, o in runs)["finetune_l10_phi40_s44"]
    assert {"model=finetune", "data=friction", "material=40", "ablation.layers=10", "seed=44"} <= set(fine)
    continued = dict((f.name, o) for f, o in runs)["continued_s43"]
    assert {"data=pretrain", "ablation.encoder=true", "ablation.decoder=true", "seed=43"} <= set(continued)
    assert all(f.parent.parent == tmp_path / "studies" for f, _ in runs)


def test_other_points_of_a_study_can_follow_the_gate(tmp_path):
    """Once the gate is open, C1's first-block points (3 angles x 3 seeds) run the same way."""
    gate = _script()
    runs = gate.plan([f"paths.log_dir={tmp_path}"], (("findings_layers", "finetune_l1_phi*_s{seed}"),))
    assert [f.name for f, _ in runs][:3] == ["finetune_l1_phi20_s42", "finetune_l1_phi35_s42", "finetune_l1_phi40_s42"]
    assert len(runs) == 9 and all("ablation.layers=1" in o for _, o in runs)


def test_a_pattern_without_a_seed_runs_its_points_once(tmp_path):
    """The learning-rate grid at the findings' budgets (findings_lr budget_*): 6 points, each once, with its rate."""
    gate = _script()
    runs = gate.plan([f"paths.log_dir={tmp_path}"], (("findings_lr", "budget_*"),))
    names = [f.name for f, _ in runs]
    assert len(names) == 6 == len(set(names)) and "budget_film_lr0.001" in names
    film = dict((f.name, o) for f, o in runs)["budget_film_lr0.001"]
    assert "model.optimizer.lr=0.001" in film and not any(o.startswith("model.epochs") for o in film)
