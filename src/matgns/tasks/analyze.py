"""``python analyze.py analysis=...``: the paper's analyses of trained runs (sensitivity, sweep tables, materials,
FiLM PCA, timing), each writing its tables and plots into the run folder."""

from __future__ import annotations

import logging
import time
from pathlib import Path

from omegaconf import DictConfig

from matgns.lit.checkpoints import load_state
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import validate_config
from matgns.workflows import analyses
from matgns.workflows.collect import collect, newest_sweep, write_table
from matgns.workflows.sensitivity import analyse, write_report

log = logging.getLogger("matgns")


def run_analyze(cfg: DictConfig) -> dict:
    """Dispatch ``cfg.analysis.name``; each analysis writes its tables and plots into the run folder. The last log
    line gives its wall time (benchmarks/findings.py reads it)."""
    validate_config(cfg, "analyze")
    start = time.perf_counter()
    result = _run(cfg)
    log.info("analysis=%s done in %.1f s", cfg.analysis.name, time.perf_counter() - start)
    return result


def _run(cfg: DictConfig) -> dict:
    name = cfg.analysis.name
    if name == "sensitivity":
        pre = resolve_ckpt(cfg.analysis.pretrained, cfg, "pretrain", shipped_fallback=True)
        tuned = resolve_ckpt(cfg.analysis.finetuned, cfg, "finetune")
        result = analyse(load_state(pre), load_state(tuned), float(cfg.analysis.share))
        paths = write_report(result, Path(cfg.paths.output_dir))
        print(f"{100 * result['fraction_for_share']:.2f} % of {result['parameters']} parameters carry "
              f"{100 * result['share']:.0f} % of the update (the paper: ~6.28 %); wrote {paths['json'].parent}")
        return result
    if name == "collect":
        sweep = newest_sweep(Path(cfg.paths.log_dir)) if cfg.sweep_dir == "last" else Path(cfg.sweep_dir)
        rows = collect(sweep)
        paths = write_table(rows, Path(cfg.paths.output_dir))
        failed = sum(r["status"] != "ok" for r in rows)
        print(f"{len(rows)} runs of {sweep} ({failed} without a summary): wrote {paths['csv']} and {paths['md']}\n"
              + paths["md"].read_text())  # fmt: skip
        return {"rows": rows, "paths": paths}
    if name in ("materials", "film_pca", "timing"):
        return getattr(analyses, f"run_{name}")(cfg)
    raise ValueError(f"analysis.name={name!r}; allowed: sensitivity, collect, materials, film_pca, timing")
