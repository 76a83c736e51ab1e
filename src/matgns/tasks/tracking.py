"""What a run is called in wandb: its group (the study or multirun it belongs to), its name (the point's overrides)
and its tags (method, material, scale, layers). Read from the Hydra run, so it lives in ``tasks``.

A training multirun (``python train.py -m ablation.layers=1,2,10``) and every study preset (``experiment=...``) is
one wandb group, named after the study: the experiment preset, or the task and the swept overrides, with the sweep
folder's time stamp so that two sweeps of the same grid stay apart. ``logger.wandb.group`` / ``name`` set by the
user are kept.
"""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

log = logging.getLogger("matgns")
STUDY_PRESETS = ("paper_", "findings_")  # the experiment presets that are studies (conf/experiment/)


def _hydra():
    from hydra.core.hydra_config import HydraConfig

    return HydraConfig.get() if HydraConfig.initialized() else None


def _is_multirun(hydra_cfg) -> bool:
    from hydra.types import RunMode

    return hydra_cfg is not None and hydra_cfg.mode == RunMode.MULTIRUN


def swept_overrides(sweep_dir: Path) -> list[str]:
    """The overrides of a multirun that sweep (``a=1,2``, ``range(...)``, ``choice(...)``), from the
    ``multirun.yaml`` Hydra writes into the sweep folder at its start; [] when it is not there."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    path = Path(sweep_dir) / "multirun.yaml"
    if not path.is_file():
        return []
    task = list(OmegaConf.load(path).hydra.overrides.task)
    parsed = OverridesParser.create().parse_overrides(task)
    return [text for text, o in zip(task, parsed) if o.is_sweep_override()]


def study_group(cfg: DictConfig, hydra_cfg: Any = None) -> str | None:
    """The wandb group of this run: its study preset, or its multirun (task + swept overrides + time stamp); None
    for a single run outside a study."""
    hydra_cfg = hydra_cfg if hydra_cfg is not None else _hydra()
    experiment = hydra_cfg.runtime.choices.get("experiment") if hydra_cfg is not None else None
    if not str(experiment).startswith(STUDY_PRESETS):
        experiment = None  # a size preset (experiment=smoke), not a study
    if not _is_multirun(hydra_cfg):
        return experiment
    sweep_dir = Path(hydra_cfg.sweep.dir)
    stamp = sweep_dir.name
    if experiment:
        return f"{experiment}@{stamp}"
    swept = swept_overrides(sweep_dir)
    return f"{cfg.task_name}: {' '.join(swept) if swept else 'multirun'}@{stamp}"


def point_name(cfg: DictConfig, hydra_cfg: Any = None) -> str:
    """A run's name: the study point, or in a multirun its own overrides (``ablation.layers=2``), else the task,
    data preset and scale."""
    hydra_cfg = hydra_cfg if hydra_cfg is not None else _hydra()
    if cfg.get("study_point"):
        return str(cfg.study_point)
    if _is_multirun(hydra_cfg):
        overrides = [o for o in hydra_cfg.overrides.task if not o.startswith(("hydra.", "hydra/"))]
        if overrides:
            return f"{cfg.task_name} {' '.join(overrides)}"
    return f"{cfg.task_name}-{cfg.data.name}-{cfg.scale.name}"


def run_tags(cfg: DictConfig) -> list[str]:
    """method, material, scale and (for a layer-restricted fine-tuning) layers, as ``key:value`` tags."""
    method = str(cfg.model.method) if "model" in cfg and "method" in cfg.model else str(cfg.task_name)
    material = cfg.get("material")
    if OmegaConf.is_config(material):
        material = OmegaConf.to_container(material)
    tags = [f"method:{method}", f"data:{cfg.data.name}", f"scale:{cfg.scale.name}",
            f"material:{'all' if material is None else material}"]  # fmt: skip
    if method == "finetune" and "ablation" in cfg and cfg.ablation.get("layers") is not None:
        tags.append(f"layers:{cfg.ablation.layers}")
    return tags


def wandb_identity(cfg: DictConfig, wandb_cfg: Any) -> dict[str, Any]:
    """``group`` / ``name`` / ``tags`` for a WandbLogger whose config leaves them null (the user's are kept)."""
    out: dict[str, Any] = {}
    if wandb_cfg.get("group") is None:
        group = study_group(cfg)
        if group is not None:
            out["group"] = group
    if wandb_cfg.get("name") is None:
        out["name"] = point_name(cfg)
    tags = list(wandb_cfg.get("tags") or [])
    out["tags"] = tags + [t for t in run_tags(cfg) if t not in tags]
    if out.get("group"):
        log.info("wandb: group %r, run %r, tags %s", out["group"], out["name"], out["tags"])
    return out


def _scalars(mapping: Any) -> dict[str, Any]:
    return {k: v for k, v in dict(mapping).items() if isinstance(v, int | float | str | bool) or v is None}


def task_media(result: Any) -> tuple[dict, dict, dict]:
    """(summary, tables, series) of a task's result: top-level scalars and its ``summary``; every list of records
    as a table (scalar columns only); every ``trace`` (an inversion's trials) as a series."""
    summary: dict[str, Any] = {}
    tables: dict[str, list[dict]] = {}
    series: dict[str, list[dict]] = {}
    if not isinstance(result, dict):
        return summary, tables, series
    summary |= _scalars(result)
    if isinstance(result.get("summary"), dict):
        summary |= _scalars(result["summary"])
    for key, value in result.items():
        if isinstance(value, list) and value and all(isinstance(r, dict) for r in value):
            tables[key] = [_scalars(r) for r in value]
        elif isinstance(value, dict):
            if isinstance(value.get("trace"), list):
                series[key] = [_scalars(r) for r in value["trace"]]
                summary |= {f"{key}/{k}": v for k, v in _scalars(value).items()}
    return summary, tables, series


def track_task(cfg: DictConfig, job_type: str, result: Any) -> Path | None:
    """Log an evaluate / analyze / invert run to wandb (``cfg.wandb``): its numbers, tables, the figures and GIFs
    in its run folder. Returns the wandb run folder, or None when ``wandb.enabled=false``."""
    settings = cfg.get("wandb") or {}
    if not settings.get("enabled", False):
        return None
    from matgns.workflows.wandb_runs import log_task_run

    out = Path(cfg.paths.output_dir)
    summary, tables, series = task_media(result)
    files = [p for p in out.rglob("*") if p.suffix in (".png", ".gif") and "wandb" not in p.parts]
    images = {str(p.relative_to(out).with_suffix("")).replace("/", "."): p for p in files if p.suffix == ".png"}
    videos = {str(p.relative_to(out).with_suffix("")).replace("/", "."): p for p in files if p.suffix == ".gif"}
    name = point_name(cfg) if cfg.get("study_point") or _is_multirun(_hydra()) else None
    config = {k: OmegaConf.to_container(cfg[k], resolve=True) if OmegaConf.is_config(cfg[k]) else cfg[k]
              for k in cfg if k not in ("paths", "hydra")}  # fmt: skip
    return log_task_run(out, job_type, project=str(settings.get("project", "matgns")),
                        offline=bool(settings.get("offline", True)), name=name or f"{job_type} {out.name}",
                        group=settings.get("group") or study_group(cfg), tags=run_tags(cfg), config=config,
                        summary=summary, tables=tables, series=series, images=images, videos=videos)  # fmt: skip
