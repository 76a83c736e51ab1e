"""``python train.py``: generate the dataset if missing, train ``model.method``, check a rollout, write the summary.
``python train.py -m ablation.layers=1,2,10``: the paper's layer ablation (``tasks.overrides``, conf/ablation)."""

from __future__ import annotations

import logging
import math
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import lightning as L
from hydra.core.hydra_config import HydraConfig
from hydra.types import RunMode
from omegaconf import DictConfig, OmegaConf

from matgns.atomic import write_json
from matgns.lit.checkpoints import find_checkpoint, load_pretrained, newest_run, parent_record, resume_point
from matgns.runtime import apply_runtime
from matgns.tasks import builders
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import validate_config
from matgns.tasks.preflight import preflight
from matgns.workflows import training

log = logging.getLogger("matgns")


def run_train(cfg: DictConfig) -> dict:
    """Generate the dataset if missing, train ``cfg.model.method``, check a rollout; returns the run summary
    (checkpoints, metrics, parameter counts), also written as ``train_summary.json`` in the run folder."""
    validate_config(cfg, "train")
    log.info("%s", describe_run(cfg))  # the first line of the run's log: what it runs
    apply_runtime(str(cfg.runtime.allocator))  # the allocator: logged
    builders.resolve_speed_mode(cfg)  # scale.precision / scale.compile = auto: chosen for this machine, logged
    builders.check_ddp_launch(cfg)
    preflight(cfg, "train")  # every output folder writable, room on its disk
    L.seed_everything(int(cfg.seed), workers=True)
    method = str(cfg.model.method)
    cls = builders.method_of(cfg)  # what the method trains and which inputs it needs
    stages = builders.stages(cfg)
    if cls.stages > 1:  # the baseline: a staged run, resumed as a whole
        run_dir = _baseline_run_dir(cfg)
        done = training.train_baseline(stages, baseline_plan(cfg), run_dir)
        module, datamodule, summary = done["module"], done["datamodule"], dict(done["stage2"])
        summary["stage1"] = done["stage1"]
    else:
        dataset_dir = Path(cfg.dataset_dir)
        builders.ensure_dataset(cfg, cfg.data, dataset_dir)
        keys = builders.material_keys(cfg)
        datamodule = builders.build_datamodule(cfg, dataset_dir, material_keys=keys)
        datamodule.setup("fit")
        module = builders.build_module(cfg, datamodule, keys)
        if builders.starts_from_checkpoint(cfg):
            pretrained = resolve_ckpt(cfg.model.pretrained, cfg, "pretrain", shipped_fallback=True)
            if pretrained is None:
                raise ValueError(f"model={method} needs model.pretrained (a checkpoint, `best` or `last`)")
            load_pretrained(module, pretrained)
            module.hparams["parent"] = parent_record(pretrained)  # provenance: in every checkpoint and the summary
            log.info("%s from %s (sha256 %s)", method, pretrained, module.hparams["parent"]["sha256"][:12])
        run_dir = Path(cfg.paths.output_dir)
        summary = training.fit_stage(stages, module, datamodule, run_dir, resume=_resume_point(cfg, run_dir),
                                     max_steps=epoch_steps(cfg, datamodule))  # fmt: skip
    if summary.get("global_rank", 0) != 0:  # DDP: the other ranks stop here; rank 0 checks and reports
        return summary
    if int(cfg.final_check_steps) > 0 and not summary["fast_dev_run"]:
        summary["final_rollout"] = training.final_check(module, datamodule, int(cfg.final_check_steps))
    summary["output_dir"] = str(run_dir)
    write_json(run_dir / training.SUMMARY_FILE, summary)
    print(f"checkpoints: best {summary['best_checkpoint'] or '-'} | last {summary['last_checkpoint'] or '-'}\n"
          f"logs: {run_dir}")  # fmt: skip
    failure = (summary.get("final_rollout") or {}).get("failure")
    if failure is not None:
        text = (f"final check failed: the {cfg.final_check_steps}-step rollout of the first validation trajectory "
                f"stopped ({failure}); checkpoints and {training.SUMMARY_FILE} are written in {run_dir}")  # fmt: skip
        if cfg.get("final_check_required", True):
            raise training.FinalCheckError(f"{text}. final_check_required=false records it without failing the "
                                           f"run; final_check_steps=0 skips the check")  # fmt: skip
        log.warning("%s; final_check_required=false: the run still succeeds", text)
    return summary


def epoch_steps(cfg: DictConfig, datamodule) -> int | None:
    """``model.epochs`` as optimizer steps: ceil(epochs x training samples / (graphs per step x processes)), or
    None (``model.max_steps`` holds). Why: the paper budgets adaptation in epochs (25), and a claim about data
    (the early window, 12 columns) compares like with like only at equal passes over each set (issue 25)."""
    epochs = cfg.model.get("epochs")
    if epochs is None:
        return None
    samples = len(datamodule.train_dataset)
    devices, nodes = cfg.trainer.get("devices", 1), cfg.trainer.get("num_nodes", 1)
    if not all(isinstance(v, int) and v >= 1 for v in (devices, nodes)):
        raise ValueError(f"model.epochs={epochs} with trainer.devices={devices}, trainer.num_nodes={nodes}: set both "
                         "to numbers so that an epoch's steps are known")  # fmt: skip
    per_step = int(datamodule.batch_size) * devices * nodes
    steps = max(1, math.ceil(float(epochs) * samples / per_step))
    log.info("model.epochs=%g: %g passes over %d training samples in steps of %d = %d steps (model.max_steps=%s "
             "not used)", float(epochs), float(epochs), samples, per_step, steps, cfg.model.max_steps)  # fmt: skip
    return steps


def describe_run(cfg: DictConfig) -> str:
    """One line of what a training run does: its method, where it starts from, its data and what it trains (the
    method class's ``title`` and ``run_summary``)."""
    cls = builders.method_of(cfg)
    material = cfg.get("material")
    data = f"data={cfg.data.name} ({'all its materials' if material is None else f'material={material}'})"
    if cls.from_pretrained:
        start = f"from the pretrained model {cfg.model.pretrained} (model.pretrained) on a new material,"
    elif builders.starts_from_checkpoint(cfg):
        start = (f"warm-started from the weights of {cfg.model.pretrained} (model.pretrained; a fresh optimiser "
                 f"and learning-rate schedule) on")  # fmt: skip
    else:
        start = "from scratch on"
    ablation = OmegaConf.to_container(cfg.ablation, resolve=True) if "ablation" in cfg else {}
    summary = cls.run_summary(OmegaConf.to_container(cfg.model, resolve=True), ablation)
    study = "the layer ablation (ablation=layers): " if _group_choice("ablation") == "layers" else ""
    options = training_options(OmegaConf.to_container(cfg.model, resolve=True))
    return (f"{cls.method}: {study}{cls.title} {start} {data}" + (f", {summary}" if summary else "")
            + (f"; beyond the reference one-step training: {options}" if options else ""))  # fmt: skip


def training_options(model: Mapping[str, Any]) -> str:
    """The training options beyond the reference GNS's one-step training that a run uses ("" for none), so the
    first line of its log says how it differs from the reference."""
    parts = []
    push = model.get("pushforward") or {}
    if float(push.get("probability") or 0.0) > 0.0:
        parts.append(f"push-forward on {float(push['probability']):.0%} of the steps ({int(push.get('steps', 1))} "
                     "frame(s), model.pushforward)")  # fmt: skip
    if float(model.get("mirror") or 0.0) > 0.0:
        parts.append(f"mirror augmentation of {float(model['mirror']):.0%} of the samples (model.mirror)")
    if (model.get("net") or {}).get("wall_nodes"):
        parts.append("walls as nodes (model.net.wall_nodes)")
    return "; ".join(parts)


def baseline_plan(cfg: DictConfig) -> training.BaselinePlan:
    """The baseline's stages from ``model.stage1`` and the data preset (``model.stage1.pretrained`` resolved)."""
    spec = cfg.model.stage1.get("pretrained")
    spec = None if spec in (None, "", "null") else str(spec)
    stand_in = None if spec is None else str(find_checkpoint(spec, cfg.paths.log_dir, "pretrain",
                                                             shipped_fallback=True))  # fmt: skip
    source = cfg.model.stage1.data
    return training.BaselinePlan(
        keys=builders.material_keys(cfg), target_data=cfg.data, target_dir=Path(cfg.dataset_dir),
        source_data=source, source_dir=Path(cfg.paths.data_dir) / f"{source.name}_{cfg.scale.name}",
        stand_in=stand_in, stand_in_spec=spec, max_steps=int(cfg.model.stage1.max_steps),
        patience=int(cfg.model.stage1.patience), min_delta=float(cfg.model.stage1.min_delta))  # fmt: skip


def _group_choice(group: str) -> str | None:
    """The chosen option of a config group in this Hydra run (None outside one)."""
    return HydraConfig.get().runtime.choices.get(group) if HydraConfig.initialized() else None


def _resume_point(cfg: DictConfig, run_dir: Path) -> str | None:
    """What this training run resumes (``checkpoints.resume_point``): ``ckpt_path``, else with ``auto_resume`` this
    run folder's own ``checkpoints/last.ckpt``."""
    found = resume_point(cfg.ckpt_path, run_dir, cfg.paths.log_dir, cfg.task_name, cfg.get("auto_resume", True))
    if found is None:
        return None
    if found[0] != "ckpt_path":
        log.info("resuming from %s (this run folder's last checkpoint; auto_resume=true)", found[1])
    return found[1]


def _baseline_run_dir(cfg: DictConfig) -> Path:
    """This run's folder, or with ``ckpt_path=last`` the newest baseline run's (to resume its stages)."""
    if cfg.ckpt_path in (None, "", "null"):
        return Path(cfg.paths.output_dir)
    if cfg.ckpt_path == "last":
        root = Path(cfg.paths.log_dir, cfg.task_name)
        last = newest_run(root, "**/stage*/checkpoints/last.ckpt")
        if last is None:
            raise FileNotFoundError(f"ckpt_path=last: no baseline run under {root}")
        return last.parents[2]
    raise ValueError(f"model=baseline resumes a whole run: ckpt_path=last (or the same hydra.run.dir), "
                     f"not ckpt_path={cfg.ckpt_path}")


def sweeper_needs_value() -> bool:
    """Whether this job's return value is read: a multirun under a sweeper other than Hydra's basic one (Optuna)."""
    if not HydraConfig.initialized():
        return False
    hydra_cfg = HydraConfig.get()
    basic = str(hydra_cfg.sweeper.get("_target_", "")).endswith("BasicSweeper")  # runs jobs, reads no value
    return hydra_cfg.mode == RunMode.MULTIRUN and not basic


def optimized_metric(summary: dict, name: str | None, required: bool = False) -> float | None:
    """The value a sweeper optimises: the checkpoint monitor's best score, else the last logged value.

    Only a sweeper that reads it (``required``) makes a missing metric an error; otherwise it is logged and
    None returned, so a finished run is not turned into a failed one."""
    if not name:
        return None
    if summary.get("monitor") == name and summary.get("best_score") is not None:
        return float(summary["best_score"])
    if name not in summary.get("metrics", {}):
        text = f"optimized_metric={name!r} was not logged; logged: {sorted(summary.get('metrics', {}))}"
        if required:
            raise KeyError(f"{text}; the sweeper needs it (set optimized_metric to a logged metric)")
        log.warning("%s; no sweeper reads it, so none is returned", text)
        return None
    return float(summary["metrics"][name])
