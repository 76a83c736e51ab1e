"""Training stages: fit, summary, final check, and the multi-task baseline's two stages.

Every method (pretrain | finetune | film | baseline) runs through ``fit_stage``; the multi-task baseline runs it
twice (``train_baseline``). Each stage writes ``train_summary.json`` (metrics, parameter counts, wall time), which
sweeps collect (``analyze.py analysis=collect``) and Optuna optimises. Nothing here reads a Hydra config: the task
(``tasks/builders.py``) hands over ``Stages`` (how to build the trainer, data and module) and plain values.
"""

from __future__ import annotations

import json
import logging
import math
import os
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from matgns.atomic import file_lock, write_json
from matgns.lit.checkpoints import (
    load_pretrained,
    load_pretrained_adding_material_input,
    parent_record,
    stage_checkpoint,
)
from matgns.rollout import rollout
from matgns.runtime import cpu_name
from matgns.workflows import generation

log = logging.getLogger("matgns")

SUMMARY_FILE = "train_summary.json"


@dataclass(frozen=True)
class Stages:
    """What the training stages take from a run's configuration, built by the task (``tasks.builders.stages``):
    the method's name, the hyperparameters its loggers record, and how to build its trainer, data and module."""

    method: str
    hparams: Callable[[], dict]  # read when a stage starts (after the trainer's decisions, e.g. wandb offline)
    make_trainer: Callable[[Path, int | None, list], tuple[Any, list]]  # (output_dir, max_steps, callbacks)
    make_datamodule: Callable[..., Any]  # (dataset_dir, material_normalization=None, **overrides)
    make_module: Callable[[Any, list[str]], Any]  # (datamodule, material keys)
    ensure_dataset: Callable[[Any, Path], None]  # (data preset, dataset_dir): generate it when missing


@dataclass(frozen=True)
class BaselinePlan:
    """The multi-task baseline's settings (``model.stage1`` and the data): stage 1 on ``source`` (or the checkpoint
    ``stand_in`` instead of it), stage 2 on the target's source materials."""

    keys: list[str]
    target_data: Any
    target_dir: Path
    source_data: Any
    source_dir: Path
    stand_in: str | None  # a pretraining checkpoint (resolved) standing in for stage 1, or None: train it
    stand_in_spec: str | None  # model.stage1.pretrained as the user gave it (for the log)
    max_steps: int
    patience: int
    min_delta: float


def dataset_lock(dataset_dir: Path):
    """One generator per dataset: parallel jobs (a joblib sweep, SLURM array tasks) that all find the dataset
    missing wait here for the first one, then find it current, instead of simulating it side by side."""
    return file_lock(generation.lock_path(dataset_dir, "ensure"))


def parameter_counts(module) -> dict[str, int]:
    params = list(module.parameters())
    return {"parameters": sum(p.numel() for p in params),
            "trainable_parameters": sum(p.numel() for p in params if p.requires_grad)}  # fmt: skip


def wandb_credentials() -> str | None:
    """Where wandb would find an API key: ``WANDB_API_KEY``, else a netrc login for the wandb host (``wandb
    login`` writes one; ``$NETRC``, else ``~/.netrc`` or ``~/_netrc``); None without either."""
    import netrc
    from urllib.parse import urlsplit

    if os.environ.get("WANDB_API_KEY"):
        return "WANDB_API_KEY"
    host = urlsplit(os.environ.get("WANDB_BASE_URL") or "https://api.wandb.ai").netloc
    candidates = [Path(os.environ["NETRC"])] if os.environ.get("NETRC") else [Path("~/.netrc"), Path("~/_netrc")]
    for path in (p.expanduser() for p in candidates):
        try:
            login = netrc.netrc(str(path)).authenticators(host)
        except (OSError, netrc.NetrcParseError):
            continue
        if login and login[2]:
            return f"the netrc login for {host} in {path}"
    return None


def wandb_run_id(output_dir: Path) -> str:
    """One wandb run per run folder: a rerun that resumes in the folder appends to the same run."""
    import hashlib

    return "matgns-" + hashlib.sha1(str(Path(output_dir).resolve()).encode()).hexdigest()[:16]


def _scalar(value: Any) -> float | None:
    try:
        number = float(value)
    except (TypeError, ValueError):
        return None
    return number if math.isfinite(number) else None


def machine_name(device: torch.device | str) -> str:
    """The processor a run computes on: the GPU's name, else the CPU's (``runtime.cpu_name``)."""
    device = torch.device(device)
    if device.type == "cuda":
        return torch.cuda.get_device_name(device)
    return cpu_name()


def numerics_of(trainer, module) -> dict[str, Any]:
    """What decides a run's numbers besides its config: precision, compiled blocks, and the machine."""
    compiled = any(getattr(block, "_compiled_call_impl", None) is not None for block in module.gns.processor)
    accelerator = "cuda" if type(trainer.accelerator).__name__.lower().startswith("cuda") else "cpu"
    return {"precision": str(trainer.precision), "compile": bool(compiled), "machine": machine_name(accelerator)}


def finish_wandb(loggers: list) -> None:
    """End this stage's wandb run: a multirun's next job (same process under Hydra's basic launcher) would
    otherwise log into it, since a WandbLogger reuses a run that is still active."""
    for logger in loggers:
        if type(logger).__name__ == "WandbLogger" and getattr(logger, "_experiment", None) is not None:
            logger.experiment.finish()


def fit_stage(stages: Stages, module, datamodule, output_dir: Path, *, resume: str | None = None,
              max_steps: int | None = None, extra_callbacks: list | None = None, stage: str = "",
              info: dict | None = None) -> dict:  # fmt: skip
    """Fit ``module`` with the run's trainer into ``output_dir``; writes and returns its summary."""
    output_dir.mkdir(parents=True, exist_ok=True)
    counts = parameter_counts(module)
    log.info("%sGNS: %d parameters (%d trainable)", f"{stage}: " if stage else "", counts["parameters"],
             counts["trainable_parameters"])  # fmt: skip
    trainer, loggers = stages.make_trainer(output_dir, max_steps, list(extra_callbacks or []))
    # The numerics travel with the run: every checkpoint records them, and a resume with others is refused
    # (tasks/config_checks, unless set explicitly).
    module.hparams["numerics"] = numerics_of(trainer, module)
    for logger in loggers:
        logger.log_hyperparams(stages.hparams() | counts | {"stage": stage})
    start = time.perf_counter()
    trainer.fit(module, datamodule=datamodule, ckpt_path=resume, weights_only=True)  # tensors and containers only
    wall = time.perf_counter() - start
    finish_wandb(loggers)
    ckpt = trainer.checkpoint_callback
    # make_trainer's TrainingTime, found by name: this module stays free of Lightning imports
    clock = next((c for c in trainer.callbacks if type(c).__name__ == "TrainingTime"), None)
    summary = {
        "method": stages.method,
        "stage": stage,
        "data": str(datamodule.dataset_dir),
        "material": datamodule.materials,
        "n_per_material": datamodule.n_per_material,
        "window": {"kind": datamodule.window_kind, "bound": datamodule.window_bound},
        "validation_split": getattr(datamodule, "val_split", None),  # test when the data has no valid split
        **counts,
        "global_step": int(trainer.global_step),
        "epochs": int(trainer.current_epoch),
        # passes over the training samples as a fraction (the compute-time table's epochs, finding C8)
        "train_samples": len(datamodule.train_dataset) if datamodule.train_dataset is not None else None,
        "samples_seen": int(trainer.global_step) * int(datamodule.batch_size) * int(trainer.world_size),
        "wall_time_s": wall,  # this fit only
        # the training behind these weights over every resume (None: a trainer without the TrainingTime callback);
        # it covers the resumes only if the checkpoint resumed from carried the time (checkpoints before it did not)
        "training_time_s": None if clock is None else clock.seconds(),
        "training_time_before_s": None if clock is None else clock.before,
        "training_time_covers_resumes": None if clock is None else (resume is None or clock.restored),
        "validation_time_s": None if clock is None else clock.validation_seconds,  # within training_time_s
        "validations": None if clock is None else clock.validations,
        "resumed_from": resume,
        "best_checkpoint": (getattr(ckpt, "best_model_path", "") or "") if ckpt else "",
        "last_checkpoint": (getattr(ckpt, "last_model_path", "") or "") if ckpt else "",
        "monitor": getattr(ckpt, "monitor", None) if ckpt else None,
        "best_score": _scalar(getattr(ckpt, "best_model_score", None)) if ckpt else None,
        "metrics": {k: v for k, v in ((k, _scalar(v)) for k, v in trainer.callback_metrics.items()) if v is not None},
        "device": str(module.device),
        "precision": str(getattr(trainer, "precision", "")),  # the speed mode it trained in (scale.precision)
        "numerics": dict(module.hparams["numerics"]),
        "parent": module.hparams.get("parent"),  # an adapted run's pretrained weights (path, sha256)
        "fast_dev_run": bool(trainer.fast_dev_run),
        "world_size": int(trainer.world_size),
        "global_rank": int(trainer.global_rank),
        **(info or {}),
    }
    if trainer.is_global_zero:  # under DDP every rank runs this; one writes
        write_json(output_dir / SUMMARY_FILE, summary)
    return summary


class FinalCheckError(RuntimeError):
    """The rollout after training left the box or went non-finite (``final_check_required=true``)."""


def final_check(module, datamodule, steps: int) -> dict:
    """A rollout of the first validation trajectory must stay finite and inside the box."""
    import torch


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


def train_baseline(stages: Stages, plan: BaselinePlan, run_dir: Path) -> dict:
    """The paper's sequential multi-task baseline: stage 1 on the pretraining material, stage 2 on all source
    materials, material appended to the node input in both (normalised on the stage-2 source values).

    ``plan.stand_in`` (a pretraining checkpoint, ``model.stage1.pretrained``) stands in for stage 1 instead of
    training it. Resumable: a rerun in the same ``run_dir`` skips a finished stage 1, resumes an interrupted stage
    from its ``last.ckpt``, and starts stage 2 from stage 1's best weights.
    """
    if not plan.keys:
        raise ValueError("model=baseline needs material_keys (from the data preset, e.g. data=friction)")
    stages.ensure_dataset(plan.target_data, plan.target_dir)
    target = stages.make_datamodule(plan.target_dir, material_keys=plan.keys)
    target.setup("fit")  # fits the material normalisation on the source materials
    stage2_dir = run_dir / "stage2"
    if plan.stand_in is None:
        stage1 = _baseline_stage1(stages, plan, target, run_dir / "stage1")
        start = stage1["best_checkpoint"] or stage1["last_checkpoint"]
        kind = "best" if stage1["best_checkpoint"] else "last"
    else:
        start = plan.stand_in
        stage1 = {"pretrained": start, "global_step": 0, "wall_time_s": 0.0, "training_time_s": 0.0,
                  "training_time_covers_resumes": True, "converged": None, "best_checkpoint": "",
                  "last_checkpoint": ""}  # fmt: skip
        kind = "model.stage1.pretrained"
        log.info("stage 1 not trained: model.stage1.pretrained=%s (%s) stands in for it, with zero weight on the "
                 "material input (model.stage1.max_steps and patience unused)", plan.stand_in_spec, start)  # fmt: skip
    module = stages.make_module(target, plan.keys)
    resume = stage_checkpoint(stage2_dir)
    if resume is None and not start:
        raise RuntimeError(f"stage 1 in {run_dir / 'stage1'} wrote no checkpoint to start stage 2 from (no "
                           f"validation and no last.ckpt: scale.train.checkpoint_every_n_steps > "
                           f"model.stage1.max_steps?)")  # fmt: skip
    if resume is None and kind == "model.stage1.pretrained":
        load_pretrained_adding_material_input(module, start)
    elif resume is None:
        load_pretrained(module, start)
        if kind == "best":
            log.info("stage 2 starts from stage 1's best checkpoint %s", start)
        else:
            log.warning("stage 2 starts from stage 1's LAST checkpoint %s: stage 1 wrote no best one (no validation "
                        "with the %s monitor)", start, stage1.get("monitor"))  # fmt: skip
    if start:  # provenance: stage 2's parent is the checkpoint it starts from (stage 1's, or the stand-in)
        module.hparams["parent"] = parent_record(start)
    stage2 = fit_stage(stages, module, target, stage2_dir, resume=resume, stage="stage2",
                       info={"initialized_from": start, "initialized_from_kind": kind})
    return {"stage1": stage1, "stage2": stage2, "module": module, "datamodule": target}


def _baseline_stage1(stages: Stages, plan: BaselinePlan, target, stage1_dir: Path) -> dict:
    """Stage 1 of the baseline on ``plan.source_data`` until validation stops improving (or read the summary of
    a finished one); the material normalisation is the target's (stage 2's sources)."""
    from lightning.pytorch.callbacks import EarlyStopping

    stages.ensure_dataset(plan.source_data, plan.source_dir)
    source = stages.make_datamodule(plan.source_dir, target.material_normalization, material_keys=plan.keys,
                                    materials=None, n_per_material=None)  # fmt: skip
    source.setup("fit")
    if source.metadata["dim"] != target.metadata["dim"] or source.metadata["bounds"] != target.metadata["bounds"]:
        raise ValueError(f"baseline stages need the same dim and bounds: {plan.source_dir} vs {target.dataset_dir}")
    stage1 = finished(stage1_dir)
    if stage1 is not None:
        log.info("stage 1 already finished (%d steps): %s", stage1["global_step"], stage1_dir)
        return stage1
    module = stages.make_module(target, plan.keys)
    stop = EarlyStopping(monitor="val/rollout_mse", mode="min", patience=plan.patience, min_delta=plan.min_delta,
                         check_on_train_epoch_end=False)  # fmt: skip
    stage1 = fit_stage(stages, module, source, stage1_dir, resume=stage_checkpoint(stage1_dir), stage="stage1",
                       max_steps=plan.max_steps, extra_callbacks=[stop])  # fmt: skip
    stage1["converged"] = stop.wait_count >= stop.patience  # early-stopped, not out of steps
    if stage1["global_rank"] == 0:
        write_json(stage1_dir / SUMMARY_FILE, stage1)
    log.info("stage 1 (%s) ended after %d steps (%s)", plan.source_dir.name, stage1["global_step"],
             "converged" if stage1["converged"] else "step budget")  # fmt: skip
    return stage1
