"""What ``python analyze.py analysis=materials | film_pca | timing`` run, given checkpoints, data and settings as
plain values (``tasks/analyze.py`` reads them from the config): load each checkpoint once, call the analysis
modules (``per_material``, ``film_pca``), write into the run folder."""

from __future__ import annotations

import logging
import os
import time
from collections.abc import Callable, Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from matgns.atomic import atomic_write, write_json
from matgns.data.datamodule import material_id, vary_keys
from matgns.data.samples import material_features
from matgns.lit import load_module
from matgns.models.film import FiLMGNS
from matgns.rollout import rollout
from matgns.runtime import cpu_name
from matgns.workflows.film_pca import analyse, collect_modulations
from matgns.workflows.film_pca import write_report as write_pca_report
from matgns.workflows.generation import plan_dataset, solver_config
from matgns.workflows.per_material import NAIVE, categorise, evaluate_trajectory, naive_rows
from matgns.workflows.per_material import write_report as write_materials_report

log = logging.getLogger("matgns")


class Checkpoints:
    """Loads each checkpoint once, with a split prepared for its material keys and normalisation;
    ``make_datamodule(normalization, keys)`` builds the data module of the analysed dataset."""

    def __init__(self, make_datamodule: Callable[[dict | None, list[str]], Any]):
        self.make_datamodule = make_datamodule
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
            dm = self.make_datamodule(norm, list(keys))
            self.datasets[cache_key] = dm.trajectory_dataset(split, n_per_material)
        return self.datasets[cache_key]


def value_key(value: Any) -> tuple:
    return tuple(round(float(v), 6) for v in np.atleast_1d(value))


def seed_paths(spec: Any, value: Any = None) -> list[str]:
    """The checkpoints of one method for a material ``value``: a method spec is a checkpoint, a list of them (one
    per training seed), or a {material key: either} map (per-material models)."""
    chosen = spec.get(value_key(value)) if isinstance(spec, dict) else spec
    if chosen is None:
        return []
    return [str(p) for p in chosen] if isinstance(chosen, (list, tuple)) else [str(chosen)]


def run_materials(resolved: Mapping[str, Any], loader: Checkpoints, data: Mapping[str, Any], out: Path, *,
                  split: str, per_material: int | None, one_step_frames: int | None, horizon: int,
                  wall_projection: bool, times: Sequence[float], qualitative_material: Any = None,
                  naive_baselines: bool = True, progress: bool = True) -> dict:  # fmt: skip
    """Roll every method (label -> checkpoint, a list of seeds' checkpoints, or {material key: either}) out on
    the split's trajectories of its material, and the naive simulators beside them (``naive_baselines``); write
    the per-material table, box plots and energy curves into ``out``."""
    log.info("methods: %s", dict(resolved))
    if naive_baselines and set(NAIVE) & set(resolved):
        raise ValueError(f"analysis.methods: the labels {sorted(set(NAIVE) & set(resolved))} name the naive "
                         "baselines added by analysis.naive_baselines=true; rename them or set it false")  # fmt: skip
    # Reference view of the split (no material features): names, materials, categories, figures.
    first = next(p for v in resolved.values() for p in (v.values() if isinstance(v, dict) else [v]))
    first_module = loader.module(seed_paths(first)[0])
    reference = loader.dataset(first_module, split, per_material)
    vary = reference.source.metadata.get("vary") if hasattr(reference.source, "metadata") else None
    vary = vary or data.get("vary")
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
    jobs = [(label, seed, path, t) for label in resolved for t in trajectories
            for seed, path in enumerate(seed_paths(resolved[label], t["value"]))]  # fmt: skip
    for label, seed, path, t in tqdm(jobs, desc="rollouts", unit="traj", disable=not progress):
        module = loader.module(path)
        item = loader.dataset(module, split, per_material)[t["index"]]
        row = {"method": label, "seed": seed, "trajectory": t["name"], "material": t["value"],
               "category": t["category"]}  # fmt: skip
        rows.append(row | evaluate_trajectory(module.gns, item, one_step_frames, int(horizon),
                                              bool(wall_projection)))  # fmt: skip
    if naive_baselines:
        length = first_module.gns.config.input_sequence_length
        for t in trajectories:
            for label, numbers in naive_rows(reference[t["index"]], length, int(horizon)).items():
                rows.append({"method": label, "seed": 0, "trajectory": t["name"], "material": t["value"],
                             "category": t["category"]} | numbers)  # fmt: skip
    items = {t["name"]: reference[t["index"]] for t in trajectories}
    qualitative = _qualitative_trajectory(qualitative_material, trajectories, split)
    paths = write_materials_report(rows, items, out, qualitative, list(times), int(horizon))
    print(f"{len(rows)} rollouts ({len(resolved)} methods x {len(trajectories)} trajectories, seeds and naive "
          f"baselines included); wrote {paths['md']}\n" + paths["md"].read_text().split("\n# One-step")[0])  # fmt: skip
    return {"rows": rows, "paths": paths}


def _qualitative_trajectory(wanted: Any, trajectories: list[dict], split: str) -> str | None:
    if wanted is None:
        pool = [t for t in trajectories if t["category"] == "extrapolated"] or trajectories
        return pool[0]["name"] if pool else None
    for t in trajectories:
        if value_key(t["value"]) == value_key(wanted):
            return t["name"]
    raise ValueError(f"analysis.qualitative_material={wanted} is not a material of the {split} split")


def run_film_pca(module, dataset, data: Mapping[str, Any], out: Path, *, sweep_values: Sequence[float] | None,
                 extend: float, count: int, trajectories: int, frames: int, rows_per_state: int,
                 seed: int = 0) -> dict:  # fmt: skip
    """PCA of a FiLM model's (gamma, beta) over a sweep of its material key (``sweep_values``, else ``count``
    values over the sources widened by ``extend`` of their range), on states of ``trajectories`` trajectories."""
    if not isinstance(module.gns, FiLMGNS):
        raise ValueError(f"analysis.checkpoint is not a FiLM model (model=film); it is {module.hparams}")
    material = module.hparams["material"]
    keys, norm = list(material["keys"]), material["normalization"]
    vary = vary_keys(data.get("vary"))
    if len(vary) != 1:
        raise ValueError(f"analysis=film_pca sweeps one material key; data.vary={list(vary)}")
    if sweep_values:
        values = np.asarray(list(sweep_values), dtype=float)
    else:
        lo, hi = float(min(data["source"])), float(max(data["source"]))
        pad = float(extend) * (hi - lo)
        values = np.linspace(lo - pad, hi + pad, int(count))
    base = dict(data.get("material") or {})
    kappas = torch.as_tensor(np.stack([material_features(base | {vary[0]: float(v)}, keys, norm) for v in values]))
    states = []
    length = module.gns.config.input_sequence_length
    for k in range(min(int(trajectories), len(dataset))):
        item = dataset[k]
        positions = item["positions"]
        for t in np.linspace(length, positions.shape[0] - 1, int(frames)).astype(int):
            states.append({"position_seq": positions[t - length : t].transpose(0, 1),
                           "particle_type": item["particle_type"]})  # fmt: skip
    modulations = collect_modulations(module.gns, states, kappas, int(rows_per_state), int(seed))
    result = analyse(modulations, values)
    label = {"friction_angle": "friction angle (deg)", "cohesion": "cohesion (Pa)"}.get(vary[0], vary[0])
    paths = write_pca_report(result, out, label)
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
    return f"{cpu_name()} ({os.cpu_count()} cores, torch {torch.get_num_threads()} threads)"


def run_timing(root: Path, timing: Mapping[str, Any], out: Path) -> dict:
    """Wall time and epochs of the runs under ``root`` (their train_summary.json), beside ``timing``: one MPM
    trajectory against one GNS rollout of the same trajectory on this machine (``simulation_times``)."""
    import json

    rows = []
    for summary in sorted(root.glob("**/train_summary.json"), key=lambda p: p.stat().st_mtime):
        if summary.parent.name in ("stage1", "stage2"):
            continue  # the baseline's run folder summarises both stages
        s = json.loads(summary.read_text())
        if s.get("fast_dev_run"):
            continue
        stages = [s, s.get("stage1") or {}]
        whole = all(st.get("training_time_covers_resumes") for st in stages if st)  # the training time over resumes
        key = "training_time_s" if whole else "wall_time_s"
        wall = sum(float(st.get(key) or 0.0) for st in stages)
        epochs = s.get("epochs")  # completed epochs; newer summaries give the fraction
        if s.get("train_samples") and s.get("samples_seen") is not None:
            epochs = float(s["samples_seen"]) / float(s["train_samples"])
        if s.get("resumed_from") and not whole:
            log.warning("run_timing: %s was resumed (from %s) from a checkpoint without its training time: its "
                        "wall time covers only the last part", summary.parent, s["resumed_from"])  # fmt: skip
        rows.append({"run": str(summary.parent.relative_to(root)), "method": s.get("method"),
                     "steps": s.get("global_step"), "epochs": epochs, "wall_time_s": wall,
                     "trainable_parameters": s.get("trainable_parameters"),
                     "device": (s.get("numerics") or {}).get("machine") or s.get("device"),
                     "resumed": bool(s.get("resumed_from"))})  # fmt: skip
    per_method = {}
    for r in rows:
        per_method.setdefault(r["method"], r)  # newest last: keep the newest of each method
        per_method[r["method"]] = r
    device = device_name()
    lines = [f"Device: {device}", "", "| stage | wall time | steps | epochs | trainable parameters |",
             "|---|---:|---:|---:|---:|"]  # fmt: skip
    for method, r in per_method.items():
        epochs = "-" if r["epochs"] is None else f"{float(r['epochs']):.3g}"
        lines.append(f"| {method} (`{r['run']}`) | {r['wall_time_s'] / 60:.1f} min | {r['steps']} | {epochs} | "
                     f"{r['trainable_parameters']:,} |")  # fmt: skip
    lines += ["", "| one trajectory (same scene, same machine) | frames | wall time | per frame |",
              "|---|---:|---:|---:|"]  # fmt: skip
    for name, key in (("MPM (ground truth)", "mpm_s"), (f"GNS rollout ({timing['checkpoint_name']})", "gns_s")):
        lines.append(f"| {name} | {timing['frames']} | {timing[key]:.2f} s | "
                     f"{1e3 * timing[key] / timing['frames']:.2f} ms |")  # fmt: skip
    text = "\n".join(lines) + "\n"
    report = {"device": device, "runs": rows, "trajectory": dict(timing)}
    paths = {"md": atomic_write(out / "timing.md", lambda tmp: tmp.write_text(text)),
             "json": write_json(out / "timing.json", report)}  # fmt: skip
    print(text)
    return {"runs": rows, "trajectory": dict(timing), "paths": paths}


def simulation_times(data: Mapping[str, Any], mpm: Mapping[str, Any], cache_dir: Path, module, item: dict,
                     checkpoint: str) -> dict[str, Any]:  # fmt: skip
    """Simulate the first test trajectory's scene of preset ``data`` with the MPM and roll the GNS ``module`` out
    over the same frames of ``item`` (that trajectory as the module sees it)."""
    from matgns.mpm.solver import simulate
    from matgns.mpm.warp_setup import init_warp

    spec = next(s for s in plan_dataset(dict(data), dict(mpm)) if s.split == "test")
    config = solver_config(dict(mpm))
    init_warp(cache_dir)
    simulate([spec.scene], [spec.material], config)  # warm-up: kernel compilation is not the method's cost
    start = time.perf_counter()
    [traj] = simulate([spec.scene], [spec.material], config)
    mpm_s = time.perf_counter() - start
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
            "checkpoint": checkpoint, "checkpoint_name": Path(checkpoint).parents[1].name,
            "failure": out.failure}  # fmt: skip
