"""``python evaluate.py``: roll out a checkpoint on a split and write metrics, rollouts, GIFs and plots."""

from __future__ import annotations

import logging
from pathlib import Path

import torch
from omegaconf import DictConfig

from matgns.lit.checkpoints import load_module
from matgns.runtime import apply_runtime
from matgns.tasks.builders import build_datamodule
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import validate_config
from matgns.tasks.preflight import preflight
from matgns.tasks.tracking import track_task
from matgns.workflows.evaluation import evaluate_split

log = logging.getLogger("matgns")


def run_evaluate(cfg: DictConfig) -> dict:
    """Roll out a checkpoint on ``cfg.split`` of the dataset and write metrics, rollouts, GIFs and plots."""
    validate_config(cfg, "evaluate")
    apply_runtime(str(cfg.runtime.allocator))
    preflight(cfg, "evaluate")  # every output folder writable, room on its disk
    ckpt = resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task))
    if ckpt is None:
        raise ValueError("ckpt_path is required (a path, `last` or `best`)")
    if not Path(cfg.dataset_dir).is_dir():
        raise FileNotFoundError(f"dataset_dir={cfg.dataset_dir} does not exist: generate it first with `python "
                                f"generate.py data={cfg.data.name} scale={cfg.scale.name}` (~1 min at scale=cpu), or "
                                f"name an existing dataset_dir")  # fmt: skip
    module = load_module(ckpt)
    material = module.hparams.get("material") or {}
    keys = list(material.get("keys", []))
    datamodule = build_datamodule(cfg, Path(cfg.dataset_dir), material.get("normalization") or None,
                                  material_keys=keys, rollout_max_frames=cfg.max_frames,
                                  allow_pickle=bool(cfg.allow_pickle))  # fmt: skip
    dataset = datamodule.trajectory_dataset(str(cfg.split))
    dataset.check_particle_types(module.gns.config.num_particle_types)
    out = Path(cfg.paths.output_dir)
    device = next(module.parameters()).device.type
    with torch.autocast(device, dtype=torch.bfloat16, enabled=str(cfg.get("precision", "32")) == "bf16"):
        report = evaluate_split(module.gns, dataset, out, render_count=int(cfg.render_count),
                                save_pkl=bool(cfg.save_pkl),
                                one_step_frames=None if cfg.one_step_frames is None else int(cfg.one_step_frames),
                                wall_projection=bool(cfg.wall_projection))  # fmt: skip
    s = report["summary"]
    print(f"checkpoint {ckpt}\n{cfg.split}: {len(report['trajectories'])} trajectories, "
          f"rollout MSE {s['rollout_mse']:.3g}, one-step position MSE {s['one_step_pos_mse']:.3g}, "
          f"acceleration MSE {s['one_step_acc_mse']:.3g}\n"
          f"full length and in the box: {s['all_full_length_in_box'] == 1.0} (steps survived, mean "
          f"{s['steps_survived']:.0f}); deposit-length error |L_GNS - L_MPM| / L_MPM median "
          f"{s['deposit_length_error_median']:.3g} / worst {s['deposit_length_error_worst']:.3g}, deposit height "
          f"median {s['deposit_height_error_median']:.3g}; runout error at the end median "
          f"{s['runout_error_end_median']:.3g} / worst "
          f"{s['runout_error_end_worst']:.3g}, height error median {s['height_error_end_median']:.3g}; baselines' "
          f"MSE / GNS: frozen {s['frozen_mse_over_gns']:.3g}, constant velocity "
          f"{s['constant_velocity_mse_over_gns']:.3g}{' (wall projection on)' if s['wall_projection'] else ''}\n"
          f"wrote {out}/metrics.json, metrics.csv, rollouts.h5, runout_height.png and GIFs")  # fmt: skip
    track_task(cfg, "evaluate", report)
    return report
