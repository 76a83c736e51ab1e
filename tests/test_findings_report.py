"""benchmarks/findings.py: the README's findings section is what the committed results give, and each verdict
follows its stated rule."""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SCRIPT = ROOT / "benchmarks" / "findings.py"


@pytest.fixture()
def findings(tmp_path, monkeypatch):
    spec = importlib.util.spec_from_file_location("findings_script", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    monkeypatch.setattr(module, "RESULTS", tmp_path / "findings")
    return module


def test_the_readme_findings_section_is_rebuilt_from_the_committed_results():
    proc = subprocess.run([sys.executable, str(SCRIPT), "readme", "--check"], capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr


def _row(method, material, mse, category="source", runout=0.3):
    return {"method": method, "material": str(material), "category": category, "rollout_mse_median": mse,
            "rollout_mse_q25": 0.8 * mse, "rollout_mse_q75": 1.2 * mse, "final_runout_error_median": runout}


def _write(findings, fid, rows):
    folder = findings.RESULTS / fid
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "materials_summary.json").write_text(json.dumps(rows))


def _materials_csv(findings, fid, cells):
    """materials.csv rows (method, seed, trajectory, material, category, one_step_acc_mse) for the gate."""
    import csv

    folder = findings.RESULTS / fid
    folder.mkdir(parents=True, exist_ok=True)
    with (folder / "materials.csv").open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["method", "seed", "trajectory", "material", "category",
                                               "one_step_acc_mse", "failed_at_step"])  # fmt: skip
        writer.writeheader()
        writer.writerows(cells)


def _gate_cells(method, materials, category, adapted_factor, seeds=3, columns=15):
    """The pretrained model (one seed) and ``method`` (``seeds`` seeds, its error = factor x the pretrained
    one, +-10 % per seed) on the same ``columns`` test columns of each material."""
    import numpy as np

    rng = np.random.default_rng(0)
    out = []
    for v in materials:
        base = rng.lognormal(np.log(0.2), 0.5, size=columns)
        out += [{"method": "pretrained", "seed": 0, "trajectory": f"traj_{v}_{c}", "material": v,
                 "category": category, "one_step_acc_mse": base[c]} for c in range(columns)]  # fmt: skip
        for k in range(seeds):
            noise = rng.uniform(0.9, 1.1, size=columns)
            out += [{"method": method, "seed": k, "trajectory": f"traj_{v}_{c}", "material": v, "category": category,
                     "one_step_acc_mse": adapted_factor * base[c] * noise[c]} for c in range(columns)]  # fmt: skip
    return out


def _open_gate(findings, fid, method, materials, category="source"):
    _materials_csv(findings, fid, _gate_cells(method, materials, category, 0.5))


C3_MODELS = ("pretrained", "early window", "early window, equal epochs", "full window")


@pytest.mark.parametrize(("factor", "seeds", "why"), [(0.5, 3, "gate open"), (1.0, 3, "no help beyond the seed"),
                                                      (0.5, 1, "1 seed(s), >= 3 needed")])  # fmt: skip
def test_the_gate_opens_only_when_adaptation_helps_beyond_the_seed_spread(findings, factor, seeds, why):
    """Issue 25: a comparison of methods means something only once the methods help. Full fine-tuning at 0.5x
    the pretrained one-step error with 3 seeds opens it; equal to it (the 20 deg case), or 1 seed, keeps it shut
    and the verdict reads untestable, with the rule's result beside."""
    rows = [_row(m, 40, v) for m, v in zip(C3_MODELS, (3e-3, 1.1e-3, 1.2e-3, 1e-3), strict=True)]
    _write(findings, "C3", rows)
    _materials_csv(findings, "C3", _gate_cells("full window", [40], "source", factor, seeds))
    ours, verdict, _ = findings.finding_c3()
    assert why in ours
    assert verdict == ("reproduced" if why == "gate open" else findings.UNTESTABLE)
    if verdict == findings.UNTESTABLE:
        assert "by the rule alone: reproduced" in ours


@pytest.mark.parametrize(("steps", "epochs", "verdict"), [(1.2e-3, 1.1e-3, "reproduced"), (1.2e-3, 5e-3, "partly"),
                                                         (2.0e-3, 2.5e-3, "partly"), (5e-3, 1.1e-3, "partly"),
                                                         (5e-3, 4e-3, "not reproduced")])  # fmt: skip
def test_the_early_window_verdict_follows_its_rule_at_both_budgets(findings, steps, epochs, verdict):
    """Within 1.25x of the full window at equal steps and at equal epochs: reproduced; at one of them, or worse at
    both but better than the pretrained model (3e-3) at both: partly."""
    _write(findings, "C3", [_row(m, 40, v) for m, v in zip(C3_MODELS, (3e-3, steps, epochs, 1e-3), strict=True)])
    ours, got, table = findings.finding_c3()
    # no per-trajectory results: the gate cannot open, the rule's result is shown beside
    assert got == findings.UNTESTABLE and f"by the rule alone: {verdict}" in ours
    assert f"equal gradient steps: early / full window test rollout MSE {steps / 1e-3:.3g}x" in ours
    assert f"equal epochs: early / full window test rollout MSE {epochs / 1e-3:.3g}x" in ours
    assert "| early window |" in table and "| early window, equal epochs |" in table


def test_the_early_window_reads_not_run_yet_without_its_equal_epochs_model(findings):
    _write(findings, "C3", [_row(m, 40, v) for m, v in zip(C3_MODELS[:2] + C3_MODELS[3:], (3e-3, 1.1e-3, 1e-3),
                                                           strict=True)])  # fmt: skip
    _open_gate(findings, "C3", "full window", [40])
    ours, verdict, _ = findings.finding_c3()
    assert verdict == findings.NOT_RUN and "not run yet: equal epochs" in ours and "gate open" in ours


def test_the_layer_verdict_needs_the_first_block_close_to_all_blocks_at_every_angle(findings):
    rows = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 4e-3), ("first 1", 1.1e-3),
                                                          ("first 10", 1e-3))]  # fmt: skip
    _write(findings, "C1", rows)
    _open_gate(findings, "C1", "first 10", (20, 40))
    assert findings.finding_c1()[1] == "reproduced"
    rows[-2] = _row("first 1", 40, 2e-3)  # 2x at 40 deg, still better than the pretrained model everywhere
    _write(findings, "C1", rows)
    assert findings.finding_c1()[1] == "partly"
    rows[-2], rows[1] = _row("first 1", 40, 5e-3), _row("first 1", 20, 5e-3)
    _write(findings, "C1", rows)
    assert findings.finding_c1()[1] == "not reproduced"


def test_the_layer_gate_can_be_measured_before_the_first_block_is_trained(findings):
    """benchmarks/findings_gate.py trains full fine-tuning first: with the gate open and no first-block model the
    verdict is "not run yet", never a rule applied to a missing ratio; with the gate shut it is untestable."""
    rows = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 4e-3), ("first 10", 1e-3))]
    _write(findings, "C1", rows)
    _open_gate(findings, "C1", "first 10", (20, 40))
    ours, verdict, _ = findings.finding_c1()
    assert verdict == findings.NOT_RUN and "not run yet: first 1, first 2" in ours and "gate open" in ours
    _materials_csv(findings, "C1", _gate_cells("first 10", (20, 40), "source", 1.0))
    ours, verdict, _ = findings.finding_c1()
    assert verdict == findings.UNTESTABLE and "by the rule alone: not run yet" in ours


def test_the_first_block_analysed_later_in_its_own_subfolder_joins_the_layer_finding(findings):
    """C1/first_block (the first-block models analysed after the gate, same columns): its methods join the main
    analysis's, its pretrained rows do not replace the main ones, and the rule gives a verdict again."""
    rows = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 4e-3), ("first 10", 1e-3))]
    _write(findings, "C1", rows)
    _open_gate(findings, "C1", "first 10", (20, 40))
    later = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 9e-3), ("first 1", 1.1e-3))]
    (findings.RESULTS / "C1" / "first_block").mkdir()
    (findings.RESULTS / "C1" / "first_block" / "materials_summary.json").write_text(json.dumps(later))
    ours, verdict, _ = findings.finding_c1()
    assert verdict == "reproduced" and "20 deg 1.1x, 40 deg 1.1x" in ours
    assert findings._summary("C1").get("pretrained", 20) == 4e-3


def test_materials_analysed_in_a_run_of_their_own_join_their_finding_per_method_and_material(findings):
    """C4/unseen (the unseen angles analysed apart from the sources): its rows join the main analysis's in the
    summary and in the per-trajectory rows, and a (method, material) of both is taken from the main one."""
    _write(findings, "C4", [_row(m, 20, v) for m, v in (("pretrained", 4e-3), ("FiLM", 1e-3))])
    _materials_csv(findings, "C4", _gate_cells("FiLM", [20], "source", 0.5))
    part = findings.RESULTS / "C4" / "unseen"
    part.mkdir()
    (part / "materials_summary.json").write_text(json.dumps([_row(m, a, v) for a in (20, 42.5) for m, v in
                                                             (("pretrained", 9e-3), ("FiLM", 2e-3))]))  # fmt: skip
    s = findings._summary("C4")
    assert s.materials == [20, 42.5] and s.get("pretrained", 20) == 4e-3 and s.get("FiLM", 42.5) == 2e-3
    assert findings._summary("C4", "unseen").get("pretrained", 20) == 9e-3  # a part alone is itself
    import shutil

    shutil.copy(findings.RESULTS / "C4" / "materials.csv", part / "materials.csv")
    rows = findings._rows("C4")
    assert len(rows) == len(findings._rows("C4", "unseen"))  # the part's (method, material) pairs are all the main's


def test_the_gate_reports_the_adapted_model_against_the_continued_training_control(findings):
    """With a continued-training control in the results (3 seeds, as good as fine-tuning here), the row says so
    beside the gate: fine-tuning's gain over the pretrained model is then more training."""
    rows = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 4e-3), ("first 10", 1e-3))]
    _write(findings, "C1", rows)
    cells = _gate_cells("first 10", (20, 40), "source", 0.5)
    control = [c | {"method": "continued training"} for c in cells if c["method"] == "first 10"]
    _materials_csv(findings, "C1", cells + control)
    ours, verdict, _ = findings.finding_c1()
    assert "gate open" in ours and "first 10 / continued training, one_step_acc_mse: 20: 1x" in ours
    _materials_csv(findings, "C1", cells)  # no control run: nothing said of it
    assert "continued training" not in findings.finding_c1()[0]


def test_the_cohesion_verdict_is_the_pretrained_to_film_ratio_on_the_extrapolated_values(findings):
    rows = [_row("pretrained", v, 1e-2, "extrapolated") for v in (375, 1375)]
    _write(findings, "C5", rows + [_row("FiLM", 375, 1e-3, "extrapolated"), _row("FiLM", 1375, 4e-3, "extrapolated")])
    _open_gate(findings, "C5", "FiLM", (375, 1375), "extrapolated")
    ours, verdict, _ = findings.finding_c5()
    assert verdict == "partly" and "0.375 kPa 10x" in ours and "1.375 kPa 2.5x" in ours


def test_collect_copies_results_and_training_summaries_and_reads_the_analysis_wall_time(findings, tmp_path):
    run = tmp_path / "analysis"
    run.mkdir()
    (run / "materials_summary.json").write_text("[]")
    (run / "model.ckpt").write_text("not copied")
    (run / "analyze.log").write_text("[2026-01-01 10:00:00,000][matgns][INFO] - methods\n"
                                     "[2026-01-01 10:03:00,000][matgns][INFO] - analysis=materials done in 175.5 s\n")
    point = tmp_path / "study" / "film"
    point.mkdir(parents=True)
    (point / "train_summary.json").write_text(json.dumps({"method": "film", "wall_time_s": 420.0,
                                                          "trainable_parameters": 9, "best_checkpoint": "/x"}))
    out = findings.collect("C4", [str(run)], [str(tmp_path / "study")])
    assert (out / "materials_summary.json").is_file() and not (out / "model.ckpt").exists()
    assert json.loads((out / "meta.json").read_text())["analysis_wall_s"] == {".": 175.5}
    record = json.loads((out / "train" / "film.json").read_text())
    assert record == {"method": "film", "wall_time_s": 420.0, "trainable_parameters": 9, "stage1_wall_time_s": 0.0}
    assert findings._wall("C4") == "7.0 min training (1 runs), 2.9 min analysis"


def test_the_film_friction_verdict_weighs_the_sources_against_fine_tuning_and_the_unseen_angles(findings):
    rows = [_row("pretrained", v, 4e-3, c) for v, c in ((20, "source"), (22.5, "interpolated"), (42.5, "extrapolated"))]
    rows += [_row("first block", 20, 1e-3), _row("baseline", 20, 2e-3)]
    rows += [_row("FiLM", 20, 1.2e-3), _row("FiLM", 22.5, 2e-3, "interpolated"),
             _row("FiLM", 42.5, 3e-3, "extrapolated")]
    _write(findings, "C4", rows)
    _open_gate(findings, "C4", "first block", (20,))
    ours, verdict, table = findings.finding_c4()
    assert verdict == "reproduced" and "1.2x (median)" in ours and "at 2 of 2 unseen angles" in ours
    assert "| 22.5 deg | interpolated |" in table
    rows[-1] = _row("FiLM", 42.5, 5e-3, "extrapolated")  # worse than the pretrained model where it extrapolates
    _write(findings, "C4", rows)
    assert findings.finding_c4()[1] == "partly"


def _inversion(findings, name, truth, estimate, prior=(250.0, 1500.0)):
    """One run of C6's grid (benchmarks/findings_inversion.py): BO over 5 seeds whose initial designs' best are
    all 10 % off."""
    per_seed = [{"seed": k, "estimate": estimate, "initial_best": {"value": 1.1 * truth}} for k in range(5)]
    report = {"target": {"true_value": truth}, "parameter": {"prior": list(prior)},
              "bo": {"estimate": estimate, "rel_error": abs(estimate - truth) / truth, "evaluations": 9,
                     "seeds": list(range(5)), "per_seed": per_seed, "estimate_range": [estimate, estimate],
                     "wall_time_s": 30.0}}  # fmt: skip
    (findings.RESULTS / "C6" / name).mkdir(parents=True)
    (findings.RESULTS / "C6" / name / "inverse.json").write_text(json.dumps(report))


C6_TRUTH = {"c1125": 1125.0, "c375": 375.0, "c1375": 1375.0, "c1125_noise2mm": 1125.0, "c1125_courant0.25": 1125.0}


@pytest.mark.parametrize(("errors", "verdict"), [((0.01, 0.02, 0.04, 0.03, 0.05), "reproduced"),
                                                 ((0.01, 0.3, 0.3, 0.3, 0.3), "partly"),
                                                 ((0.1, 0.12, 0.14, 0.06, 0.15), "partly"),
                                                 ((0.1, 0.3, 0.3, 0.3, 0.3), "not reproduced")])  # fmt: skip
def test_the_inversion_verdict_needs_every_target_through_film_with_the_per_particle_mped(findings, errors, verdict):
    """C6 (issue 25): several targets, 5 BO seeds; the rule reads the FiLM model's runs with MPED as the paper must
    have computed it; other objectives and our MPM are in the table, not in the rule."""
    for (target, truth), e in zip(C6_TRUTH.items(), errors, strict=True):
        _inversion(findings, f"gns_s42_max_paired_distance_{target}", truth, truth * (1 + e))
    _inversion(findings, "gns_s42_mean_distance_c1125", 1125.0, 1125.0)  # perfect, but not the paper's objective
    _inversion(findings, "mpm_max_paired_distance_c1125", 1125.0, 1130.0)
    ours, got, table = findings.finding_c6()
    assert got == verdict and "through our MPM: 1125 Pa (interpolated) 0.4 %" in ours
    assert "| 1125 Pa (interpolated) | FiLM (s42) | mean_distance | 1125 [1125, 1125] | 0.0 % | 10.0 % |" in table


def test_the_inversion_reads_not_run_yet_until_every_target_is_inverted(findings):
    _inversion(findings, "gns_s42_max_paired_distance_c1125", 1125.0, 1125.0)
    ours, verdict, _ = findings.finding_c6()
    assert verdict == findings.NOT_RUN and "not run yet: 375 Pa (extrapolated)" in ours


def test_a_uniform_guess_hits_as_the_issue_measured_on_the_papers_prior(findings):
    """Issue 25: on the paper's prior [500, 1375] Pa a uniform guess lands within 15 % of 1,125 Pa with
    probability 0.39; at a bound of the prior only the inner half of the band counts."""
    assert findings.uniform_hit(1125.0, (500.0, 1375.0), 0.15) == pytest.approx(2 * 0.15 * 1125 / 875, abs=1e-9)
    assert round(findings.uniform_hit(1125.0, (500.0, 1375.0), 0.15), 2) == 0.39
    assert findings.uniform_hit(1375.0, (500.0, 1375.0), 0.1) == pytest.approx(137.5 / 875)


def test_a_changed_per_trajectory_value_or_summary_fails_the_rebuild_check(findings, tmp_path):
    """The check recomputes every materials_summary.json from the materials.csv beside it (issue 25: it used to
    trust the summaries)."""
    import shutil

    committed = ROOT / "docs" / "results" / "findings" / "C4"
    folder = tmp_path / "findings" / "C4"
    shutil.copytree(committed, folder)
    assert findings.stale_summaries(tmp_path / "findings") == []
    table = folder / "materials.csv"
    lines = table.read_text().splitlines()
    cells = lines[1].split(",")
    header = lines[0].split(",")
    column = header.index("rollout_mse")
    cells[column] = str(float(cells[column]) * 10)  # one trajectory's rollout MSE, 10x
    table.write_text("\n".join([lines[0], ",".join(cells), *lines[2:]]) + "\n")
    stale = findings.stale_summaries(tmp_path / "findings")
    assert stale and any("rollout_mse" in line for line in stale)
    shutil.copy(committed / "materials.csv", table)
    summary = json.loads((folder / "materials_summary.json").read_text())
    summary[0]["one_step_acc_mse_median"] += 1e-6
    (folder / "materials_summary.json").write_text(json.dumps(summary))
    assert any("one_step_acc_mse_median" in line for line in findings.stale_summaries(tmp_path / "findings"))


def _energy_row(method, material, potential, kinetic, category="source", seeds=3):
    return _row(method, material, 1e-3, category) | {"potential_energy_error_median": potential,
                                                     "kinetic_energy_error_median": kinetic, "seeds": seeds}


def test_the_energy_verdict_counts_the_materials_where_film_is_closer_to_energy_conservation(findings):
    """Issue 25: the energy curves get a rule, and what goes against the paper (FiLM worse than the pretrained
    model at most cohesions) is said in the row."""
    _write(findings, "C4", [_energy_row("pretrained", 20, 0.1, 0.01), _energy_row("FiLM", 20, 0.05, 0.005)])
    _write(findings, "C5", [_energy_row("pretrained", v, 0.05, 0.005) for v in (500, 750)] +
           [_energy_row("FiLM", 500, 0.02, 0.001), _energy_row("FiLM", 750, 0.02, 0.001)])  # fmt: skip
    assert findings.finding_energy()[1] == "reproduced"
    _write(findings, "C5", [_energy_row("pretrained", v, 0.05, 0.005) for v in (500, 750)] +
           [_energy_row("FiLM", 500, 0.09, 0.001), _energy_row("FiLM", 750, 0.09, 0.009)])  # fmt: skip
    ours, verdict, table = findings.finding_energy()
    assert verdict == "not reproduced" and "C5: FiLM below the pretrained model at 0 of 2 materials (potential)" in ours
    assert "| C5 | 750 Pa | source |" in table
    _write(findings, "C4", [_energy_row("pretrained", 20, 0.1, 0.01, seeds=1), _energy_row("FiLM", 20, 0.05, 0.005,
                                                                                          seeds=1)])  # fmt: skip
    ours, verdict, _ = findings.finding_energy()
    assert verdict == findings.UNTESTABLE and "by the rule alone: not reproduced" in ours


def test_the_pca_verdict_asks_that_pc1_orders_the_material_in_every_modulated_part_for_every_seed(findings):
    """Each FiLM seed's PCA (pca, pca_s43, pca_s44); a part is ordered when its weakest seed is; fewer than 3
    seeds: untestable, the rule's result beside."""
    def pca(*rhos):
        return {f"block0.{k}": {"explained_variance": [0.6, 0.2], "pc1_material_rank_correlation": r}
                for k, r in zip(("edge", "node"), rhos)}  # fmt: skip

    def write(fid, sub, rhos):
        (findings.RESULTS / fid / sub).mkdir(parents=True, exist_ok=True)
        (findings.RESULTS / fid / sub / "film_pca.json").write_text(json.dumps(pca(*rhos)))

    for fid, rhos in (("C4", (0.95, -0.93)), ("C5", (0.91, 0.99))):
        write(fid, "pca", rhos)
    ours, verdict, _ = findings.finding_pca()
    assert verdict == findings.UNTESTABLE and "1 FiLM seed(s), >= 3 needed; by the rule alone: reproduced" in ours
    for fid, rhos in (("C4", (0.95, -0.93)), ("C5", (0.91, 0.99))):
        write(fid, "pca_s43", rhos)
        write(fid, "pca_s44", rhos)
    assert findings.finding_pca()[1] == "reproduced"
    write("C5", "pca_s44", (0.91, 0.2))  # one seed's node part does not order the material
    ours, verdict, table = findings.finding_pca()
    assert verdict == "partly" and "in 3 of 4" in ours and "| C5 block 1 node | s44 | 60 % | 20 % | 0.20 |" in table


def test_a_note_written_for_other_results_or_without_a_stamp_fails_the_check(findings):
    """Issue 25: the hand-written notes were never checked, and one was stale. Each carries the fingerprint of its
    finding's numbers; changing a number makes the note stale until it is reread and restamped."""
    _write(findings, "C3", [_row("pretrained", 40, 3e-3)])
    stamp = findings.fingerprint("C3")
    text = f"{findings.END}\n\nNotes:\n- C3 [results {stamp}]: the early window ...\n"
    assert findings.stale_notes(text) == []
    _write(findings, "C3", [_row("pretrained", 40, 4e-3)])  # a rerun changed a number
    assert findings.fingerprint("C3") != stamp
    (stale,) = findings.stale_notes(text)
    assert "note on C3 was written for other results" in stale and "notes --stamp C3" in stale
    (unstamped,) = findings.stale_notes(f"{findings.END}\n- C3: no stamp\n")
    assert "has no [results <fingerprint>] stamp" in unstamped


def _cells(methods: dict[str, float], materials: dict[float, str], seeds: int = 3, columns: int = 15) -> list[dict]:
    """The pretrained model (one seed) and each method at ``factor`` x its error (+-10 % per seed and column) on
    the same test columns of each material."""
    import numpy as np

    rng = np.random.default_rng(1)
    out = []
    for v, category in materials.items():
        base = rng.lognormal(np.log(0.2), 0.5, size=columns)
        cell = {"material": v, "category": category, "failed_at_step": ""}
        out += [cell | {"method": "pretrained", "seed": 0, "trajectory": f"t{v}_{c}", "one_step_acc_mse": base[c]}
                for c in range(columns)]  # fmt: skip
        for method, factor in methods.items():
            for k in range(seeds):
                noise = rng.uniform(0.9, 1.1, size=columns)
                out += [cell | {"method": method, "seed": k, "trajectory": f"t{v}_{c}",
                                "one_step_acc_mse": factor * base[c] * noise[c]} for c in range(columns)]  # fmt: skip
    return out


@pytest.mark.parametrize(("baseline_12", "verdict"), [(0.5, "reproduced"), ([0.5, 0.5, 0.2], "partly"),
                                                      (0.2, "not reproduced")])  # fmt: skip
def test_the_data_efficiency_verdict_pairs_film_from_a_third_of_the_columns_with_the_baseline(findings, baseline_12,
                                                                                            verdict):
    """C7: FiLM from 4 columns per material within 1.25x of the baseline from 12 (the interval's upper end) at every
    cohesion: reproduced; at more than half: partly. The gate: FiLM from 4 beats the pretrained model."""
    materials = {500.0: "source", 1000.0: "source", 1375.0: "extrapolated"}
    factors = baseline_12 if isinstance(baseline_12, list) else [baseline_12] * 3
    cells, rows = [], []
    for (v, category), factor in zip(materials.items(), factors):
        cells += [c for c in _cells({"FiLM 4 per material": 0.5, "baseline 12 per material": factor,
                                     "baseline 4 per material": 0.8}, {v: category}) ]  # fmt: skip
        rows += [_row(m, v, 1e-3, category) for m in ("pretrained", "FiLM 4 per material",
                                                      "baseline 12 per material", "baseline 4 per material")]
    _write(findings, "C7", rows)
    _materials_csv(findings, "C7", cells)
    ours, got, table = findings.finding_c7()
    assert got == verdict and "gate open" in ours
    assert "| 1375 Pa | extrapolated |" in table and "3 of 3 seeds below 1" in table  # FiLM 4 / baseline 4
    _materials_csv(findings, "C7", [c for c in cells if c["seed"] == 0])  # one seed: untestable
    assert findings.finding_c7()[1] == findings.UNTESTABLE


def _sensitivity(findings, folder, fraction, parameters=1000):
    path = findings.RESULTS / "C2" / folder
    path.mkdir(parents=True, exist_ok=True)
    components = {"block0.edge": {"parameters": 600, "update_share": 0.7, "fraction_for_share": fraction},
                  "block9.node": {"parameters": 400, "update_share": 0.3, "fraction_for_share": 0.5}}  # fmt: skip
    (path / "sensitivity.json").write_text(json.dumps({"share": 0.85, "parameters": parameters,
                                                       "fraction_for_share": fraction, "components": components}))


@pytest.mark.parametrize(("fractions", "verdict"), [((0.05, 0.08, 0.12), "reproduced"),
                                                    ((0.05, 0.08, 0.2), "partly"),
                                                    ((0.05, 0.08, 0.3), "not reproduced")])  # fmt: skip
def test_the_sensitivity_verdict_takes_the_least_concentrated_of_three_seeds_behind_the_gate(findings, fractions,
                                                                                           verdict):
    """C2: every seed's update within 2 x 6.28 % (12.56 %): reproduced; within half a Gaussian update's 56.9 %
    (28.45 %): partly. The continued-training control's update is reported beside; fewer than 3 seeds, or no test
    errors for the gate, read untestable."""
    for seed, fraction in zip((42, 43), fractions):
        _sensitivity(findings, f"s{seed}", fraction)
    _sensitivity(findings, "control_s42", 0.4)
    assert findings.finding_c2()[1] == findings.UNTESTABLE and "2 seed(s), >= 3 needed" in findings.finding_c2()[0]
    _sensitivity(findings, "s44", fractions[2])
    ours, got, table = findings.finding_c2()
    assert got == findings.UNTESTABLE and "not analysed" in ours
    _write(findings, "C2", [_row(m, 40, 1e-3) for m in ("pretrained", "all weights")])
    _open_gate(findings, "C2", "all weights", (40,))
    ours, got, table = findings.finding_c2()
    assert got == verdict and "gate open" in ours and "the control's update: 40.0 %" in ours
    assert "block 1 edge 70.0 %" in ours and "| block 1 edge | 600 | 70.0 % [70.0, 70.0] |" in table
    assert "blocks 1-3 carry 70.0 % of the update on 60.0 % of the parameters (the control: 70.0 %)" in ours
    _write(findings, "C1", [_row(m, a, 2e-3) for a in (20, 40) for m in ("pretrained", "continued training")])
    s = findings._summary("C2")  # C1's control at C2's angle only, C2's own pretrained rows kept
    assert s.materials == [40.0] and s.get("continued training", 40) == 2e-3 and s.get("pretrained", 40) == 1e-3
    _open_gate(findings, "C2", "pretrained-like", (40,))  # the fine-tuning not in the per-trajectory rows
    assert findings.finding_c2()[1] == findings.UNTESTABLE


def test_the_data_efficiency_finding_reads_the_models_it_shares_with_the_cohesion_finding_from_there(findings):
    """C7's pretrained model, FiLM and baseline from 12 columns are C5's models: analysed once, in C5 (its parts
    merged), and read into C7 under C7's labels; a (method, material) C7 analysed itself is kept."""
    materials = {500.0: "source", 1375.0: "extrapolated"}
    shared = _cells({"FiLM": 0.5, "baseline": 0.5}, materials)
    own = [c | {"method": {"FiLM": "FiLM 4 per material", "baseline": "baseline 4 per material"}[c["method"]]}
           for c in shared if c["method"] != "pretrained"]  # the same numbers: C7's models as good as C5's
    _materials_csv(findings, "C5", [c for c in shared if c["material"] == 1375.0])
    (findings.RESULTS / "C5" / "others").mkdir()
    _materials_csv(findings, "C5/others", [c for c in shared if c["material"] == 500.0])
    _write(findings, "C5", [_row(m, 1375, 1e-3, "extrapolated") for m in ("pretrained", "FiLM", "baseline")])
    _write(findings, "C5/others", [_row(m, 500, 2e-3) for m in ("pretrained", "FiLM", "baseline")])
    _materials_csv(findings, "C7", own)
    _write(findings, "C7", [_row(m, v, 1e-3, k) for v, k in materials.items() for m in ("FiLM 4 per material",
                                                                                       "baseline 4 per material")])
    s = findings._summary("C7")
    assert set(s.methods) == {"FiLM 4 per material", "baseline 4 per material", "pretrained",
                              "baseline 12 per material", "FiLM 12 per material"}
    assert s.materials == [500.0, 1375.0] and s.get("baseline 12 per material", 500.0) == 2e-3
    assert {r["method"] for r in findings._rows("C7")} == set(s.methods)
    ours, verdict, table = findings.finding_c7()
    assert verdict == "reproduced" and "gate open" in ours and "within 1.25x at 2 of 2 cohesions" in ours
    assert findings._summary("C7", "others") is None  # a subfolder is itself, nothing borrowed into it


def test_the_compute_time_verdict_is_each_adaptations_share_of_the_pretraining_in_every_round(findings):
    """C8 (benchmarks/findings_compute.py): fine-tuning and FiLM under 10 % of the pretraining's time in every
    round: reproduced; one of them: partly; fewer than 3 rounds: untestable."""

    def stage(seconds, steps=1000, epochs=25.0, pre=6000.0):
        return {"seconds": seconds, "steps": steps, "epochs": epochs, "seconds_per_step": seconds / steps,
                "seconds_per_validation": 2.0, "share_of_pretraining": seconds / pre}  # fmt: skip

    def write(film_seconds, rounds=3):
        report = {"device": "AMD EPYC", "threads": 1, "short": 200, "long": 600,
                  "rounds": [{"pretrain": stage(6000.0, 27500, 23.2), "finetune": stage(200.0),
                              "film": stage(s)} for s in film_seconds[:rounds]]}  # fmt: skip
        (findings.RESULTS / "C8").mkdir(parents=True, exist_ok=True)
        (findings.RESULTS / "C8" / "compute.json").write_text(json.dumps(report))

    write([1200.0, 1100.0, 1300.0])
    ours, verdict, table = findings.finding_c8()
    assert verdict == "partly" and "finetune 3.3 % [3.3, 3.3]" in ours and "film 20.0 % [18.3, 21.7]" in ours
    assert "23.2 epochs here" in ours and "| pretrain | 11578 min | 780 | 1e+02 % | 27500 | 23.2 |" in table
    write([500.0, 500.0, 500.0])
    assert findings.finding_c8()[1] == "reproduced"
    write([500.0, 500.0, 700.0])  # one round over 10 %: the rule asks for every round
    assert findings.finding_c8()[1] == "partly"
    write([500.0, 500.0, 500.0], rounds=2)
    assert findings.finding_c8()[1] == findings.UNTESTABLE and "2 round(s), >= 3 needed" in findings.finding_c8()[0]


def test_the_learning_rate_table_marks_each_methods_best_rate_beside_the_one_the_findings_used(findings):
    """LR (findings_lr budget_* / baseline_*): per method the rate with the lowest validation score; the score
    splits into rollouts out of the box and the rollout MSE (``checkpoint_score``)."""
    assert findings.learning_rates() is None
    folder = findings.RESULTS / "LR" / "train"
    folder.mkdir(parents=True)
    scores = {"budget_film_lr0.0001": 2.001, "budget_film_lr0.001": 0.002, "budget_finetune_l1_phi40_lr0.0001": 0.003,
              "budget_finetune_l1_phi40_lr0.001": 0.001, "baseline_lr0.0001": 0.004}  # fmt: skip
    for name, score in scores.items():
        (folder / f"{name}.json").write_text(json.dumps({"best_score": score, "global_step": 1500}))
    text = findings.learning_rates()
    assert "film 0.001 (the rate used)" in text and "finetune 0.001 (the findings used 0.0001)" in text
    assert "baseline 0.0001 (the rate used)" in text
    assert "| film | 0.0001 | 1500 | 2.001 | 2 | 0.001 |  | 0.001 |" in text
    assert "| film | 0.001 | 1500 | 0.002 | 0 | 0.002 | **yes** | 0.001 |" in text
