"""The wandb dashboard as code (matgns.workflows.dashboard), built without the network."""

from __future__ import annotations

import json
import subprocess
import sys

from matgns.workflows.dashboard import SECTIONS, dashboard_spec


def panels(spec: dict, section: str) -> list[dict]:
    [found] = [s for s in spec["spec"]["section"]["panelBankConfig"]["sections"] if s["name"] == section]
    return found["panels"]


def spec_json(entity: str = "someone") -> dict:
    model = dashboard_spec(entity)._to_model().model_dump(by_alias=True, mode="json")
    return json.loads(json.dumps(model))


def test_the_dashboard_holds_the_studies_panels():
    spec = spec_json()
    assert spec["entity"] == "someone" and spec["project"] == "matgns"
    names = [s["name"] for s in spec["spec"]["section"]["panelBankConfig"]["sections"]]
    assert names == list(SECTIONS)
    # The layer ablation: validation rollout MSE against step, grouped by the fine-tuned depth.
    ablation = panels(spec, "Layer ablation")[0]["config"]
    assert ablation["metrics"] == ["val/rollout_mse"] and ablation["groupBy"] == "ablation.value.layers"
    # The inversion trace: the BO loss per trial (what invert.py logs step by step as bo/loss).
    trace = [p["config"] for p in panels(spec, "Inversion") if p.get("viewType") == "Run History Line Plot"]
    assert any(p["metrics"] == ["bo/loss"] for p in trace)
    assert any("materials" in json.dumps(p) for p in panels(spec, "Per-material comparison"))
    assert any("film_pca" in json.dumps(p) for p in panels(spec, "FiLM PCA"))


def test_the_dashboard_command_prints_the_spec_offline():
    proc = subprocess.run([sys.executable, "-m", "matgns.tasks.dashboard", "--entity", "me", "--print"],
                          capture_output=True, text=True, timeout=120)  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert json.loads(proc.stdout)["entity"] == "me"
