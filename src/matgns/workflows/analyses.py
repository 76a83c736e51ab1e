"""What ``python analyze.py analysis=materials | film_pca | timing`` run: load checkpoints and the preset's data,
call the analysis modules (``per_material``, ``film_pca``), write into the run folder."""

from __future__ import annotations

import logging
import platform
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
from omegaconf import DictConfig, OmegaConf

from matgns.atomic import atomic_write, write_json
from matgns.data.datamodule import material_id, vary_keys
from matgns.data.samples import material_features
from matgns.lit import load_module
from matgns.lit.checkpoints import find_checkpoint
from matgns.models.film import FiLMGNS
from matgns.rollout import rollout
from matgns.workflows.datamodules import build_datamodule
from matgns.workflows.film_pca import analyse, collect_modulations
from matgns.workflows.film_pca import write_report as write_pca_report
from matgns.workflows.generation import plan_dataset, solver_config
from matgns.workflows.per_material import categorise, evaluate_trajectory
from matgns.workflows.per_material import write_report as write_materials_report

log = logging.getLogger("matgns")


def resolve_checkpoint(spec: str, cfg: DictConfig) -> str:
    """``task:best`` / ``task:last`` (newest run of that method), a run folder or a checkpoint file."""
    spec = str(spec)
    task, sep, which = spec.partition(":")
    if sep and which in ("best", "last") and "/" not in task:
        return str(find_checkpoint(which, cfg.paths.log_dir, task))
    return str(find_checkpoint(spec, cfg.paths.log_dir))


class Checkpoints:
    """Loads each checkpoint once, with the test split prepared for its material keys and normalisation."""

    def __init__(self, cfg: DictConfig):
        self.cfg = cfg
        self.modules: dict[str, Any] = {}
        self.datasets: dict[tuple, Any] = {}

    def module(self, path: str):

        if path not in self.modules:
            self.modules[path] = load_module(path).eval()
        return self.modules[path]

    def dataset(self, module, split: str, n_per_material: int | None):
        """The split's trajectories with ``module``'s material features (the same trajectories for every key)."""
        material = module.hparams.get("material") or {}
        keys = tuple(material.get("keys", []))
        norm = material.get("normalization") or None
        cache_key = (keys, repr(norm), split, n_per_material)
        if cache_key not in self.datasets:
            dm = build_datamodule(self.cfg, Path(self.cfg.dataset_dir), norm, material_keys=list(keys),
                                  rollout_max_frames=self.cfg.analysis.get("max_frames"))  # fmt: skip
            self.datasets[cache_key] = dm.trajectory_dataset(split, n_per_material)
        return self.datasets[cache_key]


def _value_key(value: Any) -> tuple:
    return tuple(round(float(v), 6) for v in np.atleast_1d(value))


def method_specs(cfg: DictConfig) -> dict[str, Any]:
    """label -> checkpoint spec, or {material value: spec}; from ``analysis.methods`` and ``analysis.study_dir``."""
    specs: dict[str, Any] = OmegaConf.to_container(cfg.analysis.methods, resolve=True) if cfg.analysis.methods else {}
    study = cfg.analysis.get("study_dir")
    if study:
        study = Path(study)
        if not study.is_dir():
            raise FileNotFoundError(f"analysis.study_dir={study} is not a folder (a paper study's output folder)")
        prefix = str(cfg.data.get("point_prefix", ""))
        for label, pattern in OmegaConf.to_container(cfg.analysis.study_methods, resolve=True).items():
            if "{m}" not in pattern:
                if (study / pattern).is_dir():
                    specs.setdefault(label, str(study / pattern))
                continue
            per: dict = {}
            for value in cfg.data.source:
                folder = study / pattern.format(prefix=prefix, m=f"{float(value):g}")
                if folder.is_dir():
                    per[float(value)] = str(folder)
            if per:
                specs.setdefault(label, per)
    if not specs:
        raise ValueError("analysis=materials needs analysis.methods (label: checkpoint) or analysis.study_dir")
    return specs


def run_materials(cfg: DictConfig) -> dict:

    loader = Checkpoints(cfg)
    specs = method_specs(cfg)
    resolved: dict[str, Any] = {}
    for label, spec in specs.items():
        if isinstance(spec, Mapping):
            resolved[label] = {_value_key(k): resolve_checkpoint(v, cfg) for k, v in spec.items()}
        else:
            resolved[label] = resolve_checkpoint(spec, cfg)
    log.info("methods: %s", resolved)
    split, n = str(cfg.analysis.split), cfg.analysis.get("per_material")
    # Reference view of the split (no material features): names, materials, categories, figures.
    reference = None
    for path in (p for v in resolved.values() for p in (v.values() if isinstance(v, dict) else [v])):
        reference = loader.dataset(loader.module(path), split, n)
        break
    vary = reference.source.metadata.get("vary") if hasattr(reference.source, "metadata") else None
    vary = vary or cfg.data.get("vary")
    data = cfg.data
    pretraining = 30.0 if "friction_angle" in vary_keys(vary) and len(vary_keys(vary)) == 1 else None
    trajectories = []
    for k in range(len(reference)):
        material = reference.source.material(reference.trajectory_ids[k])
        value = material_id(material, vary)
        value = value[0] if len(value) == 1 else list(value)
        category = categorise(value, list(data.get("source", [])), list(data.get("interpolated", [])),
                              list(data.get("extrapolated", [])), pretraining)  # fmt: skip
        trajectories.append({"index": k, "name": reference[k]["name"], "value": value, "category": category})
    from tqdm.auto import tqdm

    rows = []
    jobs = [(label, t) for label in resolved for t in trajectories]
    for label, t in tqdm(jobs, desc="rollouts", unit="traj", disable=not cfg.get("progress", True)):
        spec = resolved[label]
        path = spec.get(_value_key(t["value"])) if isinstance(spec, dict) else spec
        if path is None:
            continue
        module = loader.module(path)
        item = loader.dataset(module, split, n)[t["index"]]
        row = {"method": label, "trajectory": t["name"], "material": t["value"], "category": t["category"]}
        rows.append(row | evaluate_trajectory(module.gns, item, int(cfg.analysis.one_step_frames),
                                              int(cfg.analysis.horizon),
                                              bool(cfg.analysis.get("wall_projection", False))))  # fmt: skip
    items = {t["name"]: reference[t["index"]] for t in trajectories}
    qualitative = _qualitative_trajectory(cfg, trajectories)
    out = Path(cfg.paths.output_dir)
    paths = write_materials_report(rows, items, out, qualitative, list(cfg.analysis.times), int(cfg.analysis.horizon))
    print(f"{len(rows)} rollouts ({len(resolved)} methods x {len(trajectories)} trajectories); wrote "
          f"{paths['md']}\n" + paths["md"].read_text().split("\n# One-step")[0])  # fmt: skip
    return {"rows": rows, "paths": paths}


def _qualitative_trajectory(cfg: DictConfig, trajectories: list[dict]) -> str | None:
    wanted = cfg.analysis.get("qualitative_material")
    if wanted is None:
        pool = [t for t in trajectories if t["category"] == "extrapolated"] or trajectories
        return pool[0]["name"] if pool else None
    for t in trajectories:
        if _value_key(t["value"]) == _value_key(wanted):
            return t["name"]
    raise ValueError(f"analysis.qualitative_material={wanted} is not a material of the {cfg.analysis.split} split")


def run_film_pca(cfg: DictConfig) -> dict:

    a = cfg.analysis
    loader = Checkpoints(cfg)
    path = resolve_checkpoint(a.checkpoint, cfg)
    module = loader.module(path)
    if not isinstance(module.gns, FiLMGNS):
        raise ValueError(f"analysis.checkpoint={path} is not a FiLM model (model=film); it is {module.hparams}")
    material = module.hparams["material"]
    keys, norm = list(material["keys"]), material["normalization"]
    vary = vary_keys(cfg.data.get("vary"))
    if len(vary) != 1:
        raise ValueError(f"analysis=film_pca sweeps one material key; data.vary={list(vary)}")
    if a.sweep_values:
        values = np.asarray(list(a.sweep_values), dtype=float)
    else:
        lo, hi = float(min(cfg.data.source)), float(max(cfg.data.source))
        pad = float(a.extend) * (hi - lo)
        values = np.linspace(lo - pad, hi + pad, int(a.count))
    base = dict(cfg.data.get("material") or {})
    kappas = torch.as_tensor(np.stack([material_features(base | {vary[0]: float(v)}, keys, norm) for v in values]))
    dataset = loader.dataset(module, str(a.split), None)
    states = []
    length = module.gns.config.input_sequence_length
    for k in range(min(int(a.trajectories), len(dataset))):
        item = dataset[k]
        positions = item["positions"]
        for t in np.linspace(length, positions.shape[0] - 1, int(a.frames)).astype(int):
            states.append({"position_seq": positions[t - length : t].transpose(0, 1),
                           "particle_type": item["particle_type"]})  # fmt: skip
    modulations = collect_modulations(module.gns, states, kappas, int(a.rows_per_state), int(cfg.get("seed", 0)))
    result = analyse(modulations, values)
    label = {"friction_angle": "friction angle (deg)", "cohesion": "cohesion (Pa)"}.get(vary[0], vary[0])
    paths = write_pca_report(result, Path(cfg.paths.output_dir), label)
    for name, r in result.items():
        ev = r["explained_variance"]
        print(f"{name}: PC1 {100 * ev[0]:.1f} %, PC2 {100 * ev[1]:.1f} %, |rank corr(PC1, material)| "
              f"{r['pc1_material_rank_correlation']:.2f}")  # fmt: skip
    print(f"wrote {paths['png']}")
    return {"result": result, "paths": paths}


def device_name() -> str:
    """The machine the numbers come from, for tables."""
    if torch.cuda.is_available():
        return torch.cuda.get_device_name(0)
    cpu = platform.processor() or platform.machine()
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    import os

    return f"{cpu} ({os.cpu_count()} cores, torch {torch.get_num_threads()} threads)"


def run_timing(cfg: DictConfig) -> dict:
    """Wall time and epochs of the runs (their train_summary.json), and the time of one MPM trajectory against
    one GNS rollout of the same trajectory on this machine."""
    import json


    a = cfg.analysis
    root = Path(a.study_dir) if a.get("study_dir") else Path(cfg.paths.log_dir)
    rows = []
    for summary in sorted(root.glob("**/train_summary.json"), key=lambda p: p.stat().st_mtime):
        if summary.parent.name in ("stage1", "stage2"):
            continue  # the baseline's run folder summarises both stages
        s = json.loads(summary.read_text())
        if s.get("fast_dev_run"):
            continue
        wall = float(s.get("wall_time_s") or 0.0) + float((s.get("stage1") or {}).get("wall_time_s") or 0.0)
        rows.append({"run": str(summary.parent.relative_to(root)), "method": s.get("method"),
                     "steps": s.get("global_step"), "epochs": s.get("epochs"), "wall_time_s": wall,
                     "trainable_parameters": s.get("trainable_parameters"), "device": s.get("device")})  # fmt: skip
    per_method = {}
    for r in rows:
        per_method.setdefault(r["method"], r)  # newest last: keep the newest of each method
        per_method[r["method"]] = r
    timing = _simulation_times(cfg)
    device = device_name()
    lines = [f"Device: {device}", "", "| stage | wall time | steps | epochs | trainable parameters |",
             "|---|---:|---:|---:|---:|"]  # fmt: skip
    for method, r in per_method.items():
        lines.append(f"| {method} (`{r['run']}`) | {r['wall_time_s'] / 60:.1f} min | {r['steps']} | {r['epochs']} | "
                     f"{r['trainable_parameters']:,} |")  # fmt: skip
    lines += ["", "| one trajectory (same scene, same machine) | frames | wall time | per frame |",
              "|---|---:|---:|---:|"]  # fmt: skip
    for name, key in (("MPM (ground truth)", "mpm_s"), (f"GNS rollout ({timing['checkpoint_name']})", "gns_s")):
        lines.append(f"| {name} | {timing['frames']} | {timing[key]:.2f} s | "
                     f"{1e3 * timing[key] / timing['frames']:.2f} ms |")  # fmt: skip
    out = Path(cfg.paths.output_dir)
    text = "\n".join(lines) + "\n"
    report = {"device": device, "runs": rows, "trajectory": timing}
    paths = {"md": atomic_write(out / "timing.md", lambda tmp: tmp.write_text(text)),
             "json": write_json(out / "timing.json", report)}  # fmt: skip
    print(text)
    return {"runs": rows, "trajectory": timing, "paths": paths}


def _simulation_times(cfg: DictConfig) -> dict[str, Any]:
    """Simulate the first test trajectory's scene with the MPM and roll the GNS out over the same frames."""
    from matgns.mpm.solver import simulate
    from matgns.mpm.warp_setup import init_warp

    a = cfg.analysis
    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    spec = next(s for s in plan_dataset(data, mpm) if s.split == "test")
    config = solver_config(mpm)
    init_warp(Path(cfg.paths.cache_dir) / "warp")
    simulate([spec.scene], [spec.material], config)  # warm-up: kernel compilation is not the method's cost
    start = time.perf_counter()
    [traj] = simulate([spec.scene], [spec.material], config)
    mpm_s = time.perf_counter() - start
    path = resolve_checkpoint(a.checkpoint, cfg)
    loader = Checkpoints(cfg)
    module = loader.module(path)
    material = module.hparams.get("material") or {}
    dm = build_datamodule(cfg, Path(cfg.dataset_dir), material.get("normalization") or None,
                          material_keys=list(material.get("keys", [])))  # fmt: skip
    item = dm.trajectory_dataset("test")[0]
    positions = item["positions"]
    kappa = item["material"][None] if item["material"].numel() else None
    batch = torch.zeros(positions.shape[1], dtype=torch.long)
    rollout(module.gns, positions[:10], item["particle_type"], batch, kappa)  # warm-up
    start = time.perf_counter()
    out = rollout(module.gns, positions, item["particle_type"], batch, kappa)
    gns_s = time.perf_counter() - start
    frames = out.num_frames - module.gns.config.input_sequence_length
    return {"frames": int(frames), "mpm_s": mpm_s * frames / max(1, traj.num_frames - 1), "gns_s": gns_s,
            "mpm_particles": int(traj.positions.shape[1]), "gns_particles": int(positions.shape[1]),
            "checkpoint": path, "checkpoint_name": Path(path).parents[1].name, "failure": out.failure}  # fmt: skip
