"""What ``python train.py`` does once Hydra has composed the config: data, module, trainer, fit, summary.

Every method (``model.method``: pretrain | finetune | film | baseline) runs through ``fit_stage``; the
multi-task baseline runs it twice (``train_baseline``). Each stage writes ``train_summary.json`` (metrics,
parameter counts, wall time), which sweeps collect (``analyze.py analysis=collect``) and Optuna optimises.
"""

from __future__ import annotations

import json
import logging
import math
import time
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from matgns.atomic import write_json

log = logging.getLogger("matgns")

SUMMARY_FILE = "train_summary.json"
MATERIAL_METHODS = ("film", "baseline")  # the methods that see the material (kappa, or a node input)


def ensure_dataset(cfg: DictConfig, data: DictConfig, dataset_dir: Path) -> None:
    """Generate ``data`` into ``dataset_dir`` when it is missing or its plan changed (unless forbidden)."""
    from matgns.cli import generate_from_config
    from matgns.generation import dataset_is_current

    data_dict = OmegaConf.to_container(data, resolve=True)
    if dataset_is_current(data_dict, OmegaConf.to_container(cfg.mpm, resolve=True), dataset_dir):
        return
    if not cfg.generate_if_missing:
        raise FileNotFoundError(f"dataset_dir={dataset_dir} is missing or outdated (generate_if_missing=false)")
    log.info("dataset %s is missing or outdated: generating it first", dataset_dir)
    generate_from_config(cfg, data, dataset_dir, int(cfg.generation.workers), int(cfg.generation.batch_size))


def material_keys(cfg: DictConfig) -> list[str]:
    """Only FiLM (kappa) and the baseline (node input) see the material; the others train without it."""
    return list(cfg.material_keys) if cfg.model.method in MATERIAL_METHODS else []


def adaptation(cfg: DictConfig) -> dict:
    """The ``adaptation`` hyperparameters of ``GNSModule`` (what is trained, FiLM's sizes)."""
    method = str(cfg.model.get("method", "pretrain"))
    out: dict = {"method": method}
    if method == "finetune":
        out["ablation"] = OmegaConf.to_container(cfg.ablation, resolve=True)
    if method == "film":
        out["film"] = OmegaConf.to_container(cfg.model.film, resolve=True) | {"kappa_dim": len(cfg.material_keys)}
    return out


def build_module(cfg: DictConfig, datamodule, keys: list[str]):
    """The GNSModule of ``cfg.model`` on the data module's metadata and material normalisation."""
    from matgns.lit import GNSModule

    meta = datamodule.metadata
    net = OmegaConf.to_container(cfg.model.net, resolve=True) | {
        "dim": int(meta["dim"]),
        "connectivity_radius": float(meta["default_connectivity_radius"]),
        "material_dim": len(keys) if cfg.model.method == "baseline" else 0,
    }
    norm = datamodule.material_normalization or {}
    return GNSModule(
        model=net, metadata=meta, optimizer=OmegaConf.to_container(cfg.model.optimizer, resolve=True),
        validation=OmegaConf.to_container(cfg.model.validation, resolve=True),
        material={"keys": keys, "normalization": {k: list(v) for k, v in norm.items()}},
        adaptation=adaptation(cfg),
    )  # fmt: skip


def parameter_counts(module) -> dict[str, int]:
    params = list(module.parameters())
    return {"parameters": sum(p.numel() for p in params),
            "trainable_parameters": sum(p.numel() for p in params if p.requires_grad)}  # fmt: skip


def _trainer(cfg: DictConfig, output_dir: Path, max_steps: int | None, extra_callbacks: list):
    from hydra.utils import instantiate

    from matgns.cli import offline_wandb

    offline_wandb(cfg)
    loggers, callbacks = [], []
    for c in (cfg.get("logger") or {}).values():
        if c:
            key = "save_dir" if "save_dir" in c else None
            loggers.append(instantiate(c, **({key: str(output_dir)} if key else {})))
    for c in (cfg.get("callbacks") or {}).values():
        if not c:
            continue
        where = {k: str(output_dir / Path(c[k]).name) for k in ("dirpath",) if c.get(k)}
        callbacks.append(instantiate(c, **where))
    if not loggers:  # Lightning refuses a learning-rate monitor without a logger
        callbacks = [c for c in callbacks if type(c).__name__ != "LearningRateMonitor"]
    overrides: dict[str, Any] = {"default_root_dir": str(output_dir)}
    if max_steps is not None:
        overrides["max_steps"] = int(max_steps)
    trainer = instantiate(cfg.trainer, logger=loggers or False, callbacks=callbacks + extra_callbacks, **overrides)
    return trainer, loggers


def _scalar(value: Any) -> float | None:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def fit_stage(cfg: DictConfig, module, datamodule, output_dir: Path, *, resume: str | None = None,
              max_steps: int | None = None, extra_callbacks: list | None = None, stage: str = "",
              info: dict | None = None) -> dict:  # fmt: skip
    """Fit ``module`` with the configured trainer into ``output_dir``; writes and returns its summary."""
    output_dir.mkdir(parents=True, exist_ok=True)
    counts = parameter_counts(module)
    log.info("%sGNS: %d parameters (%d trainable)", f"{stage}: " if stage else "", counts["parameters"],
             counts["trainable_parameters"])  # fmt: skip
    trainer, loggers = _trainer(cfg, output_dir, max_steps, list(extra_callbacks or []))
    for logger in loggers:
        logger.log_hyperparams(OmegaConf.to_container(cfg, resolve=True) | counts | {"stage": stage})
    start = time.perf_counter()
    trainer.fit(module, datamodule=datamodule, ckpt_path=resume)
    wall = time.perf_counter() - start
    ckpt = trainer.checkpoint_callback
    summary = {
        "method": str(cfg.model.method),
        "stage": stage,
        "data": str(datamodule.dataset_dir),
        "material": datamodule.materials,
        "n_per_material": datamodule.n_per_material,
        "window": {"kind": datamodule.window_kind, "bound": datamodule.window_bound},
        **counts,
        "global_step": int(trainer.global_step),
        "epochs": int(trainer.current_epoch),
        "wall_time_s": wall,
        "resumed_from": resume,
        "best_checkpoint": (getattr(ckpt, "best_model_path", "") or "") if ckpt else "",
        "last_checkpoint": (getattr(ckpt, "last_model_path", "") or "") if ckpt else "",
        "monitor": getattr(ckpt, "monitor", None) if ckpt else None,
        "best_score": _scalar(getattr(ckpt, "best_model_score", None)) if ckpt else None,
        "metrics": {k: v for k, v in ((k, _scalar(v)) for k, v in trainer.callback_metrics.items()) if v is not None},
        "device": str(module.device),
        "fast_dev_run": bool(trainer.fast_dev_run),
        **(info or {}),
    }
    write_json(output_dir / SUMMARY_FILE, summary)
    return summary


def final_check(module, datamodule, steps: int) -> dict:
    """A rollout of the first validation trajectory must stay finite and inside the box."""
    import torch

    from matgns.rollout import rollout

    traj = datamodule.val_dataset[0]
    model = module.gns.eval()
    n = traj["positions"].shape[1]
    steps = min(int(steps), traj["positions"].shape[0] - model.config.input_sequence_length)
    material = traj["material"][None] if traj["material"].numel() else None
    out = rollout(model, traj["positions"], traj["particle_type"], torch.zeros(n, dtype=torch.long), material,
                  num_steps=steps)  # fmt: skip
    result: dict = {"steps": out.num_frames - model.config.input_sequence_length, "failure": out.failure}
    if out.failure is not None:
        log.warning("final check: the %d-step rollout stopped: %s", steps, out.failure)
    else:
        result["position_mse"] = float(((out.positions - traj["positions"][: out.num_frames]) ** 2).mean())
        log.info("final check: %d-step rollout of %s stays finite and inside the box (MSE %.3g)", steps,
                 traj["name"], result["position_mse"])  # fmt: skip
    return result


def finished(stage_dir: Path) -> dict | None:
    """The summary of a stage that ran to its end (None if it never ran or was interrupted)."""
    path = stage_dir / SUMMARY_FILE
    return json.loads(path.read_text()) if path.is_file() else None


def stage_resume_point(stage_dir: Path) -> str | None:
    last = stage_dir / "checkpoints" / "last.ckpt"
    return str(last) if last.is_file() else None


def train_baseline(cfg: DictConfig, run_dir: Path, build_datamodule) -> dict:
    """The paper's sequential multi-task baseline: stage 1 on the pretraining material, stage 2 on all source
    materials, material appended to the node input in both (normalised on the stage-2 source values).

    Resumable: a rerun in the same ``run_dir`` (``ckpt_path=last`` picks the newest baseline run) skips a finished
    stage 1, resumes an interrupted stage from its ``last.ckpt``, and starts stage 2 from stage 1's best weights.
    """
    from lightning.pytorch.callbacks import EarlyStopping

    from matgns.lit import load_pretrained

    keys = material_keys(cfg)
    if not keys:
        raise ValueError("model=baseline needs material_keys (from the data preset, e.g. data=friction)")
    target_dir = Path(cfg.dataset_dir)
    source_data = cfg.model.stage1.data
    source_dir = Path(cfg.paths.data_dir) / f"{source_data.name}_{cfg.scale.name}"
    ensure_dataset(cfg, cfg.data, target_dir)
    ensure_dataset(cfg, source_data, source_dir)
    target = build_datamodule(cfg, target_dir, material_keys=keys)
    target.setup("fit")  # fits the material normalisation on the source materials
    norm = target.material_normalization
    source = build_datamodule(cfg, source_dir, norm, material_keys=keys, materials=None, n_per_material=None)
    source.setup("fit")
    if source.metadata["dim"] != target.metadata["dim"] or source.metadata["bounds"] != target.metadata["bounds"]:
        raise ValueError(f"baseline stages need the same dim and bounds: {source_dir} vs {target_dir}")

    stage1_dir, stage2_dir = run_dir / "stage1", run_dir / "stage2"
    stage1 = finished(stage1_dir)
    if stage1 is None:
        module = build_module(cfg, target, keys)
        stop = EarlyStopping(monitor="val/rollout_mse", mode="min", patience=int(cfg.model.stage1.patience),
                             min_delta=float(cfg.model.stage1.min_delta), check_on_train_epoch_end=False)  # fmt: skip
        stage1 = fit_stage(cfg, module, source, stage1_dir, resume=stage_resume_point(stage1_dir), stage="stage1",
                           max_steps=int(cfg.model.stage1.max_steps), extra_callbacks=[stop])  # fmt: skip
        stage1["converged"] = stop.wait_count >= stop.patience  # early-stopped, not out of steps
        write_json(stage1_dir / SUMMARY_FILE, stage1)
        log.info("stage 1 (%s) ended after %d steps (%s)", source_dir.name, stage1["global_step"],
                 "converged" if stage1["converged"] else "step budget")  # fmt: skip
    else:
        log.info("stage 1 already finished (%d steps): %s", stage1["global_step"], stage1_dir)
    module = build_module(cfg, target, keys)
    resume = stage_resume_point(stage2_dir)
    start = stage1["best_checkpoint"] or stage1["last_checkpoint"]
    if resume is None:
        load_pretrained(module, start)
        log.info("stage 2 starts from %s", start)
    stage2 = fit_stage(cfg, module, target, stage2_dir, resume=resume, stage="stage2",
                       info={"initialized_from": start})  # fmt: skip
    return {"stage1": stage1, "stage2": stage2, "module": module, "datamodule": target}
