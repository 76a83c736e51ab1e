"""The project's wandb dashboard as code (wandb-workspaces): one workspace with the panels the studies need.

Built without the network (``dashboard_spec``); ``python -m matgns.tasks.dashboard --entity E`` saves it to wandb.
"""

from __future__ import annotations

import wandb_workspaces.reports.v2 as wr
import wandb_workspaces.workspaces as ws

SECTIONS = ("Layer ablation", "Training", "Per-material comparison", "FiLM PCA", "Inversion")


def dashboard_spec(entity: str, project: str = "matgns", name: str = "matgns studies") -> ws.Workspace:
    """The workspace: the layer ablation (validation rollout MSE against step, grouped by ``ablation.layers``),
    training curves, the per-material tables of ``analyze.py analysis=materials``, the FiLM PCA figure and the
    inversion trace (``invert.py``: loss and trial value per BO trial)."""
    ablation = ws.Section(name=SECTIONS[0], is_open=True, panels=[
        wr.LinePlot(title="validation rollout MSE by fine-tuned depth", x="Step", y=["val/rollout_mse"],
                    groupby="ablation.layers", groupby_aggfunc="median", groupby_rangefunc="minmax", log_y=True),
        wr.LinePlot(title="validation one-step acceleration MSE by depth", x="Step", y=["val/one_step_acc_mse"],
                    groupby="ablation.layers", log_y=True),
    ])  # fmt: skip
    training = ws.Section(name=SECTIONS[1], panels=[
        wr.LinePlot(title="training loss", x="Step", y=["train/loss"], log_y=True),
        wr.LinePlot(title="validation rollout MSE", x="Step", y=["val/rollout_mse"], log_y=True),
        wr.LinePlot(title="learning rate", x="Step", y=["lr-Adam"]),
    ])  # fmt: skip
    materials = ws.Section(name=SECTIONS[2], panels=[
        wr.WeavePanelSummaryTable(table_name="materials"),
        wr.BarPlot(title="rollout MSE per run", metrics=["rollout_mse"]),
        wr.MediaBrowser(title="per-material figures", media_keys=["materials_rollout_mse", "materials_energy"]),
    ])  # fmt: skip
    pca = ws.Section(name=SECTIONS[3], panels=[
        wr.MediaBrowser(title="FiLM (gamma, beta) PCA over a material sweep", media_keys=["film_pca"]),
        wr.WeavePanelSummaryTable(table_name="film_pca"),
    ])  # fmt: skip
    inversion = ws.Section(name=SECTIONS[4], panels=[
        wr.LinePlot(title="BO trace: loss per trial", x="Step", y=["bo/loss"], log_y=True),
        wr.LinePlot(title="BO trace: trial value", x="Step", y=["bo/value"]),
        wr.MediaBrowser(title="loss landscape", media_keys=["landscape"]),
    ])  # fmt: skip
    return ws.Workspace(entity=entity, project=project, name=name,
                        sections=[ablation, training, materials, pca, inversion])  # fmt: skip
