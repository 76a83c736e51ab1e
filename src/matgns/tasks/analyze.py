"""``python analyze.py analysis=...``: the paper's analyses of trained runs (sensitivity, sweep tables, materials,
FiLM PCA, timing), each writing its tables and plots into the run folder."""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from matgns.atomic import write_json
from matgns.lit.checkpoints import find_checkpoint, load_state, parent_record, read_hparams
from matgns.models.film import FiLMGNS
from matgns.runtime import apply_runtime
from matgns.tasks.builders import build_datamodule, plain
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import validate_config
from matgns.tasks.tracking import track_task
from matgns.workflows import analyses
from matgns.workflows.collect import collect, newest_sweep, write_table
from matgns.workflows.sensitivity import analyse, write_report

log = logging.getLogger("matgns")


def run_analyze(cfg: DictConfig) -> dict:
    """Dispatch ``cfg.analysis.name``; each analysis writes its tables and plots into the run folder. The last log
    line gives its wall time (benchmarks/findings.py reads it)."""
    validate_config(cfg, "analyze")
    apply_runtime(str(cfg.runtime.allocator))
    start = time.perf_counter()
    result = _run(cfg)
    log.info("analysis=%s done in %.1f s", cfg.analysis.name, time.perf_counter() - start)
    track_task(cfg, "analyze", result)
    return result


def _run(cfg: DictConfig) -> dict:
    name = cfg.analysis.name
    if name == "sensitivity":
        pre = resolve_ckpt(cfg.analysis.pretrained, cfg, "pretrain", shipped_fallback=True)
        tuned = resolve_ckpt(cfg.analysis.finetuned, cfg, "finetune")
        check_parent(tuned, pre)
        result = analyse(load_state(pre), load_state(tuned), float(cfg.analysis.share))
        result["checkpoints"] = {"pretrained": parent_record(pre), "finetuned": parent_record(tuned)}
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
    if name == "materials":
        return run_materials(cfg)
    if name == "film_pca":
        return run_film_pca(cfg)
    if name == "timing":
        return run_timing(cfg)
    raise ValueError(f"analysis.name={name!r}; allowed: sensitivity, collect, materials, film_pca, timing")


def check_parent(tuned: str, pretrained: str) -> None:
    """The update is measured against the weights the fine-tuning started from: the fine-tuned checkpoint's
    recorded parent (sha256 of its pretrained weights) must be ``pretrained``; a mismatch is refused, naming both."""
    parent = read_hparams(tuned).get("parent")
    if not parent:
        log.warning("analysis.finetuned=%s records no parent (trained before provenance was recorded): cannot check "
                    "that it started from analysis.pretrained=%s", tuned, pretrained)  # fmt: skip
        return
    ours = parent_record(pretrained)
    if parent["sha256"] != ours["sha256"]:
        raise ValueError(f"analysis.finetuned={tuned} started from {parent['path']} (sha256 {parent['sha256'][:12]}), "
                         f"not from analysis.pretrained={pretrained} (sha256 {ours['sha256'][:12]}): the update "
                         f"would be measured against weights it never started from; set analysis.pretrained="
                         f"{parent['path']}")  # fmt: skip


# ----------------------------------------------------------------------- materials, film_pca, timing
def resolve_checkpoint(spec: str, cfg: DictConfig) -> str:
    """``task:best`` / ``task:last`` (newest run of that method), a run folder or a checkpoint file."""
    spec = str(spec)
    task, sep, which = spec.partition(":")
    if sep and which in ("best", "last") and "/" not in task:
        return str(find_checkpoint(which, cfg.paths.log_dir, task))
    return str(find_checkpoint(spec, cfg.paths.log_dir))


def method_specs(cfg: DictConfig) -> dict[str, Any]:
    """label -> checkpoint spec, a list of them (one per seed), or {material value: either}; from
    ``analysis.methods`` and ``analysis.study_dir`` (each ``analysis.study_methods`` pattern whose folders exist
    there; a pattern with ``{seed}`` gives the list of its folders over ``analysis.seeds``); ``analysis.only``
    (a list of labels) keeps just those, so that a long analysis can run in parts."""
    specs: dict[str, Any] = OmegaConf.to_container(cfg.analysis.methods, resolve=True) if cfg.analysis.methods else {}
    study = cfg.analysis.get("study_dir")
    if study:
        study = Path(study)
        if not study.is_dir():
            raise FileNotFoundError(f"analysis.study_dir={study} is not a folder (a paper study's output folder)")
        prefix = str(cfg.data.get("point_prefix", ""))
        seeds = list(cfg.analysis.get("seeds") or [])

        def folders(pattern: str, **names: str) -> str | list[str] | None:
            if "{seed}" not in pattern:
                folder = study / pattern.format(**names)
                return str(folder) if folder.is_dir() else None
            if not seeds:
                raise ValueError(f"analysis.study_methods: {pattern!r} has {{seed}} but analysis.seeds is empty")
            found = [str(f) for f in (study / pattern.format(seed=k, **names) for k in seeds) if f.is_dir()]
            return found or None

        for label, pattern in OmegaConf.to_container(cfg.analysis.study_methods, resolve=True).items():
            if "{m}" not in pattern:
                found = folders(pattern, prefix=prefix)
                if found:
                    specs.setdefault(label, found)
                continue
            per: dict = {}
            for value in cfg.data.source:
                found = folders(pattern, prefix=prefix, m=f"{float(value):g}")
                if found:
                    per[float(value)] = found
            if per:
                specs.setdefault(label, per)
    if not specs:
        raise ValueError("analysis=materials needs analysis.methods (label: checkpoint) or analysis.study_dir")
    only = cfg.analysis.get("only")
    if only is not None:  # a part of a finding's analysis, run on its own (benchmarks/findings.py PARTS)
        wanted = [str(label) for label in only]
        unknown = [label for label in wanted if label not in specs]
        if unknown or not wanted:
            raise ValueError(f"analysis.only={wanted}: {unknown or 'empty'}; allowed: labels of this analysis' "
                             f"methods, {sorted(specs)}")  # fmt: skip
        specs = {label: spec for label, spec in specs.items() if label in wanted}
    return specs


def _checkpoints(cfg: DictConfig, **overrides) -> analyses.Checkpoints:
    """Each checkpoint loaded once, with the analysed dataset (``dataset_dir``) in its material features."""
    def make(norm, keys):
        return build_datamodule(cfg, Path(cfg.dataset_dir), norm, material_keys=keys, **overrides)

    return analyses.Checkpoints(make)


def run_materials(cfg: DictConfig) -> dict:
    """analysis=materials: every method of ``method_specs`` on the split's trajectories of its material."""
    resolved: dict[str, Any] = {}
    def resolve(spec: Any) -> str | list[str]:  # a checkpoint, or a list of them (one per training seed)
        return [resolve_checkpoint(v, cfg) for v in spec] if isinstance(spec, (list, tuple)) else \
            resolve_checkpoint(spec, cfg)  # fmt: skip

    for label, spec in method_specs(cfg).items():
        if isinstance(spec, Mapping):
            resolved[label] = {analyses.value_key(k): resolve(v) for k, v in spec.items()}
        else:
            resolved[label] = resolve(spec)
    a = cfg.analysis
    result = analyses.run_materials(
        resolved, _checkpoints(cfg, rollout_max_frames=a.get("max_frames")), plain(cfg.data),
        Path(cfg.paths.output_dir), split=str(a.split), per_material=a.get("per_material"),
        one_step_frames=None if a.one_step_frames is None else int(a.one_step_frames), horizon=int(a.horizon),
        wall_projection=bool(a.get("wall_projection", False)), times=list(a.times),
        qualitative_material=plain(a.get("qualitative_material")),
        naive_baselines=bool(a.get("naive_baselines", True)), progress=bool(cfg.get("progress", True)))  # fmt: skip
    record_checkpoints(Path(cfg.paths.output_dir), resolved)
    return result


def record_checkpoints(out: Path, resolved: Any) -> Path:
    """``checkpoints.json``: each compared method's checkpoint path(s) and sha256, so that a table or finding
    names exactly the weights it came from (provenance)."""
    def entry(spec: Any) -> Any:
        if isinstance(spec, dict):
            return {str(k): entry(v) for k, v in spec.items()}
        if isinstance(spec, (list, tuple)):  # one per training seed
            return [parent_record(v) for v in spec]
        return parent_record(spec)

    record = {str(label): entry(spec) for label, spec in dict(resolved).items()}
    path = Path(out) / "checkpoints.json"
    write_json(path, record)
    return path


def run_film_pca(cfg: DictConfig) -> dict:
    """analysis=film_pca: PCA of a FiLM checkpoint's (gamma, beta) over a sweep of its material key."""
    a = cfg.analysis
    loader = _checkpoints(cfg, rollout_max_frames=a.get("max_frames"))
    path = resolve_checkpoint(a.checkpoint, cfg)
    module = loader.module(path)
    if not isinstance(module.gns, FiLMGNS):
        raise ValueError(f"analysis.checkpoint={path} is not a FiLM model (model=film); it is {module.hparams}")
    dataset = loader.dataset(module, str(a.split), None)
    result = analyses.run_film_pca(module, dataset, plain(cfg.data), Path(cfg.paths.output_dir),
                                   sweep_values=plain(a.sweep_values), extend=float(a.extend), count=int(a.count),
                                   trajectories=int(a.trajectories), frames=int(a.frames),
                                   rows_per_state=int(a.rows_per_state), seed=int(cfg.get("seed", 0)))  # fmt: skip
    record_checkpoints(Path(cfg.paths.output_dir), {"film": path})
    return result


def run_timing(cfg: DictConfig) -> dict:
    """analysis=timing: the runs' wall times, and one MPM trajectory against one GNS rollout of it."""
    a = cfg.analysis
    path = resolve_checkpoint(a.checkpoint, cfg)
    loader = _checkpoints(cfg)
    module = loader.module(path)
    item = loader.dataset(module, "test", None)[0]
    timing = analyses.simulation_times(plain(cfg.data), plain(cfg.mpm), Path(cfg.paths.cache_dir) / "warp", module,
                                       item, path)  # fmt: skip
    root = Path(a.study_dir) if a.get("study_dir") else Path(cfg.paths.log_dir)
    return analyses.run_timing(root, timing, Path(cfg.paths.output_dir))
