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


@pytest.mark.parametrize(("early", "verdict"), [(1.2e-3, "reproduced"), (2.0e-3, "partly"), (5e-3, "not reproduced")])
def test_the_early_window_verdict_follows_its_rule(findings, early, verdict):
    """within 1.25x of the full window: reproduced; worse, but better than the pretrained model: partly."""
    _write(findings, "C3", [_row("pretrained", 40, 3e-3), _row("early window", 40, early),
                            _row("full window", 40, 1e-3)])  # fmt: skip
    ours, got, table = findings.finding_c3()
    assert got == verdict and f"{early / 1e-3:.3g}x" in ours and "| early window |" in table


def test_the_layer_verdict_needs_the_first_block_close_to_all_blocks_at_every_angle(findings):
    rows = [_row(m, a, v) for a in (20, 40) for m, v in (("pretrained", 4e-3), ("first 1", 1.1e-3),
                                                          ("first 10", 1e-3))]  # fmt: skip
    _write(findings, "C1", rows)
    assert findings.finding_c1()[1] == "reproduced"
    rows[-2] = _row("first 1", 40, 2e-3)  # 2x at 40 deg, still better than the pretrained model everywhere
    _write(findings, "C1", rows)
    assert findings.finding_c1()[1] == "partly"
    rows[-2], rows[1] = _row("first 1", 40, 5e-3), _row("first 1", 20, 5e-3)
    _write(findings, "C1", rows)
    assert findings.finding_c1()[1] == "not reproduced"


def test_the_cohesion_verdict_is_the_pretrained_to_film_ratio_on_the_extrapolated_values(findings):
    rows = [_row("pretrained", v, 1e-2, "extrapolated") for v in (375, 1375)]
    _write(findings, "C5", rows + [_row("FiLM", 375, 1e-3, "extrapolated"), _row("FiLM", 1375, 4e-3, "extrapolated")])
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
    ours, verdict, table = findings.finding_c4()
    assert verdict == "reproduced" and "1.2x (median)" in ours and "at 2 of 2 unseen angles" in ours
    assert "| 22.5 deg | interpolated |" in table
    rows[-1] = _row("FiLM", 42.5, 5e-3, "extrapolated")  # worse than the pretrained model where it extrapolates
    _write(findings, "C4", rows)
    assert findings.finding_c4()[1] == "partly"


def test_the_inversion_verdict_is_the_surrogate_bo_error_with_the_papers_objective(findings):
    def report(estimate):
        return {"target": {"true_value": 1125.0}, "bo": {"estimate": estimate, "rel_error": abs(estimate - 1125) / 1125,
                                                         "evaluations": 9, "wall_time_s": 30.0}}  # fmt: skip

    for sub, estimate in (("gns", 1375.0), ("mpm_mean_distance", 1130.0)):
        (findings.RESULTS / "C6" / sub).mkdir(parents=True)
        (findings.RESULTS / "C6" / sub / "inverse.json").write_text(json.dumps(report(estimate)))
    ours, verdict, table = findings.finding_c6()
    assert verdict == "not reproduced" and "1375 Pa for a true 1125 Pa (22.2 %)" in ours
    assert "through our MPM, mean distance: 1130 Pa (0.4 %)" in ours and "| our MPM | mean_distance | bo |" in table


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
