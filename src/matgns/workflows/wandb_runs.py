"""Evaluate, analyze and invert runs in wandb: one run per task invocation, ``job_type`` = the task, in the same
project as the trainings, with its metrics (summary), per-trajectory tables (``wandb.Table``), figures and rollout
GIFs. Offline unless asked otherwise (``wandb sync`` uploads later), like the training logger."""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

log = logging.getLogger("matgns")


def _plain(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    return value


def log_task_run(out_dir: Path, job_type: str, *, project: str = "matgns", offline: bool = True,
                 name: str | None = None, group: str | None = None, tags: Sequence[str] = (),
                 config: Mapping[str, Any] | None = None, summary: Mapping[str, Any] | None = None,
                 tables: Mapping[str, Sequence[Mapping[str, Any]]] | None = None,
                 series: Mapping[str, Sequence[Mapping[str, float]]] | None = None,
                 images: Mapping[str, Path] | None = None, videos: Mapping[str, Path] | None = None) -> Path:
    """Write one wandb run into ``out_dir/wandb``; returns its run folder. ``series``: per key a list of rows
    logged step by step (an inversion's trace); ``tables``: rows of plain values, one ``wandb.Table`` each."""
    import wandb

    os.environ.setdefault("WANDB_SILENT", "true")
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    run = wandb.init(project=project, dir=str(out_dir), job_type=job_type, name=name, group=group, tags=list(tags),
                     config=dict(config or {}), mode="offline" if offline else "online", reinit="finish_previous")
    try:
        for key, rows in (series or {}).items():
            for step, row in enumerate(rows):
                run.log({f"{key}/{k}": _plain(v) for k, v in row.items()}, step=step)
        media: dict[str, Any] = {}
        for key, rows in (tables or {}).items():
            columns = list(dict.fromkeys(k for r in rows for k in r))
            media[key] = wandb.Table(columns=columns, data=[[_plain(r.get(c)) for c in columns] for r in rows])
        media |= {k: wandb.Image(str(p)) for k, p in (images or {}).items() if Path(p).is_file()}
        media |= {k: wandb.Video(str(p)) for k, p in (videos or {}).items() if Path(p).is_file()}
        if media:
            run.log(media)
        for key, value in (summary or {}).items():
            if isinstance(value, int | float | str | bool) or value is None:
                run.summary[key] = _plain(value)
        folder = Path(run.dir).parent
    finally:
        run.finish()
    log.info("wandb: %s run %s written to %s (%s)", job_type, name or "", folder, "offline" if offline else "online")
    return folder
