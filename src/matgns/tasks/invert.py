"""``python invert.py``: infer a target trajectory's material parameter with a conditioned checkpoint, or
(``forward=mpm``) with the MPM itself as the forward model (the reference without surrogate error)."""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig

from matgns.data.npz_format import load_npz
from matgns.data.store import TrajectoryStore
from matgns.lit.checkpoints import file_sha256, load_module
from matgns.runtime import apply_runtime
from matgns.tasks.builders import build_datamodule, plain
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import check_invert_settings, validate_config
from matgns.tasks.preflight import preflight
from matgns.tasks.tracking import track_task
from matgns.workflows.inverse import (
    METHODS,
    InverseProblem,
    MPMInverseProblem,
    Parameter,
    TargetObjective,
    bayesian_seeds,
    check_model,
    check_prior,
    gradient_optimize,
    landscape,
    make_parameter,
    mpm_forward,
    mpm_parameter,
    observe,
    report_markdown,
    report_notes,
    with_errors,
    write_outputs,
)

log = logging.getLogger("matgns")

MPM_DEVICES = {"cpu": "cpu", "cuda": "cuda:0", "auto": "auto"}  # invert's `device` -> the MPM solver's


def _prior(cfg: DictConfig, parameter: Parameter) -> tuple[float, float]:
    """``prior``, else ``priors[<material key>]``, checked against the parameter's physical range."""
    prior = cfg.prior if cfg.prior is not None else (cfg.priors or {}).get(parameter.material_key)
    if prior is None:
        raise ValueError(f"no prior for {parameter.material_key}: set prior=[low,high] ({parameter.unit})")
    return check_prior(plain(prior), parameter)


def _true_value(target: dict[str, Any], parameter: Parameter, low: float, high: float) -> float | None:
    true_value = target["material"].get(parameter.material_key)
    true_value = None if true_value is None else float(true_value)
    if true_value is not None and not low <= true_value <= high:
        log.warning("the target's true %s %g %s lies outside the prior [%g, %g]", parameter.material_key, true_value,
                    parameter.unit, low, high)  # fmt: skip
    return true_value


def _parameter_record(parameter: Parameter, low: float, high: float, normalization: list[float] | None) -> dict:
    return {"feature": parameter.feature, "material_key": parameter.material_key, "unit": parameter.unit,
            "normalization": normalization, "prior": [low, high]}  # fmt: skip


def _target_record(target: dict[str, Any], problem: TargetObjective, true_value: float | None,
                   true_kappa: float | None) -> dict:  # fmt: skip
    return {"name": target["name"], "source": target["source"], "true_value": true_value, "true_kappa": true_kappa,
            "noise_std": target.get("noise_std", 0.0),
            "frames": int(problem.positions.shape[0]), "particles": int(problem.positions.shape[1]),
            "horizon": problem.steps, "final_frame": problem.final_frame}  # fmt: skip


def _gns_problem(cfg: DictConfig) -> tuple[InverseProblem, dict[str, Any], float, float, float | None]:
    """The surrogate inversion (the paper): the checkpoint's conditioned GNS rolls out each trial value."""
    ckpt = resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task))
    if ckpt is None:
        raise ValueError("ckpt_path is required (a path, `last` or `best`)")
    module = load_module(ckpt)
    kind = check_model(module.gns)
    material = dict(module.hparams.get("material") or {})
    feature = cfg.get("parameter")
    target = load_target(cfg, material, feature)
    parameter = make_parameter(material, feature, target["material"])
    low, high = _prior(cfg, parameter)
    true_value = _true_value(target, parameter, low, high)
    device = "cuda" if cfg.device == "auto" and torch.cuda.is_available() else ("cpu" if cfg.device == "auto" else
                                                                                 str(cfg.device))  # fmt: skip
    model = module.gns.to(device)
    horizon = None if cfg.horizon is None else int(cfg.horizon)
    problem = InverseProblem(model, target["positions"], target["particle_type"], parameter, str(cfg.objective),
                             horizon, bool(cfg.gradient.checkpoint))  # fmt: skip
    true_kappa = None if true_value is None else float(parameter.kappa(true_value)[0, parameter.index])
    report: dict[str, Any] = {
        "forward": "gns", "checkpoint": str(ckpt), "checkpoint_sha256": file_sha256(ckpt), "model": kind,
        "objective": str(cfg.objective), "device": device,
        "parameter": _parameter_record(parameter, low, high, [parameter.mean, parameter.std]),
        "target": _target_record(target, problem, true_value, true_kappa),
    }  # fmt: skip
    return problem, report, low, high, true_value


def _mpm_problem(cfg: DictConfig) -> tuple[MPMInverseProblem, dict[str, Any], float, float, float | None]:
    """The reference inversion: the MPM simulates each trial value from the target's own scene and batch."""
    log.info("forward=mpm: the MPM simulates every trial value from the target's own scene; ckpt_path (%s) is not "
             "used", cfg.ckpt_path)  # fmt: skip
    feature = cfg.get("parameter")
    parameter = mpm_parameter(list(cfg.data.get("material_keys") or []), feature)
    target = load_target(cfg, {}, feature)
    settings = cfg.get("mpm_forward") or {}
    forward = mpm_forward(plain(cfg.data), plain(cfg.mpm), Path(cfg.dataset_dir), str(cfg.split), target["name"],
                          parameter.material_key, batch=str(settings.get("batch", "dataset")),
                          batch_size=int(settings.get("batch_size", 4)), device=MPM_DEVICES[str(cfg.device)],
                          cache_dir=Path(cfg.paths.cache_dir) / "warp")  # fmt: skip
    low, high = _prior(cfg, parameter)
    forward.check_prior(low, high)
    true_value = _true_value(target, parameter, low, high)
    horizon = None if cfg.horizon is None else int(cfg.horizon)
    problem = MPMInverseProblem(forward, target["positions"], target["particle_type"], parameter,
                                str(cfg.objective), horizon)  # fmt: skip
    described = forward.describe()
    report: dict[str, Any] = {
        "forward": "mpm", "checkpoint": None, "model": "mpm", "objective": str(cfg.objective),
        "device": described["device"], "parameter": _parameter_record(parameter, low, high, None),
        "target": _target_record(target, problem, true_value, None),
        "mpm": described | {"batch_size": None if forward.batch == "solo" else int(settings.get("batch_size", 4))},
    }  # fmt: skip
    log.info("forward=mpm: %s simulated %s on %s", target["name"], "alone" if forward.batch == "solo" else
             f"in its generation batch {described['batch_members']}", described["device"])  # fmt: skip
    return problem, report, low, high, true_value


def run_invert(cfg: DictConfig) -> dict[str, Any]:
    """Infer the material parameter of a target trajectory with a conditioned checkpoint, or the MPM itself
    (``forward=mpm``), by Bayesian optimisation and / or gradient descent (GNS only); writes ``inverse.json``,
    ``inverse.md`` and plots into the run folder."""
    begin = time.perf_counter()
    mpm = str(cfg.get("forward", "gns")) == "mpm"
    validate_config(cfg, "invert")  # forward=mpm: without the checkpoint checks (it reads none)
    apply_runtime(str(cfg.runtime.allocator))
    preflight(cfg, "invert")  # the run folder writable, room on its disk
    check_invert_settings(cfg)
    problem, report, low, high, true_value = _mpm_problem(cfg) if mpm else _gns_problem(cfg)
    parameter = problem.parameter
    progress = bool(cfg.progress)
    log.info("inverting %s (%s) of %s in [%g, %g] with objective %s over %d steps (forward=%s)",
             parameter.material_key, parameter.unit, report["target"]["name"], low, high, cfg.objective,
             problem.steps, report["forward"])  # fmt: skip
    if "bo" in cfg.methods:
        seeds = [int(cfg.seed) + k for k in range(int(cfg.bo.get("seeds", 1)))]
        report["bo"] = bayesian_seeds(problem.evaluate, low, high, seeds=seeds, true_value=true_value,
                                      n_trials=int(cfg.bo.n_trials), startup_trials=int(cfg.bo.startup_trials),
                                      progress=progress)  # fmt: skip
    if "gradient" in cfg.methods:  # check_settings refuses it with forward=mpm
        g = cfg.gradient
        grad = gradient_optimize(problem.loss, low, high, init=None if g.init is None else float(g.init),
                                 optimizer=str(g.optimizer), lr=None if g.lr is None else float(g.lr),
                                 steps=int(g.steps), progress=progress)  # fmt: skip
        grad |= {"checkpointed": problem.checkpoint,
                 "seconds_per_evaluation": grad["wall_time_s"] / grad["evaluations"]}  # fmt: skip
        report["gradient"] = with_errors(grad, true_value)
    report["landscape"] = landscape(problem, low, high, int(cfg.landscape_points), progress)
    finals = {m: problem.evaluate_all(report[m]["estimate"])["final"] for m in METHODS if m in report}
    if true_value is not None:
        at_truth = problem.evaluate_all(true_value)
        report["at_truth"] = at_truth["losses"]
        finals["truth"] = at_truth["final"]
    if isinstance(problem, MPMInverseProblem):
        if true_value is not None:
            deviation = problem.deviation(true_value)
            report["mpm"]["max_deviation_at_truth_m"] = deviation
            (log.info if deviation == 0.0 else log.warning)(
                "forward=mpm: at the true value the MPM is %g m (max) from the stored frame %d", deviation,
                problem.final_frame)  # fmt: skip
        runs = problem.simulations
        report["mpm"] |= {"simulations": runs, "seconds_per_simulation": sum(r["wall_time_s"] for r in runs) /
                          max(1, len(runs))}  # fmt: skip
    report["wall_time_s"] = time.perf_counter() - begin
    report["notes"] = report_notes(report)
    out = Path(cfg.paths.output_dir)
    paths = write_outputs(report, problem.positions[problem.final_frame].cpu().numpy(), finals, out)
    print(report_markdown(report) + f"\nwrote {', '.join(str(p) for p in paths.values())}")
    track_task(cfg, "invert", report)
    return report


def load_target(cfg: DictConfig, material: Mapping[str, Any], feature: str | None) -> dict[str, Any]:
    """The target trajectory: ``target_file`` (a matgns .h5 split or a reference / plain .npz) or trajectory
    ``target_index`` of ``split`` of the dataset, restricted to ``material=`` values; with ``target_noise_std``
    > 0 as a noisy measurement (``inverse.observe``)."""
    target = _load_target(cfg, material, feature)
    noise = float(cfg.get("target_noise_std") or 0.0)
    target["positions"] = observe(target["positions"], target["particle_type"], noise, int(cfg.seed))
    target["noise_std"] = noise
    return target


def _load_target(cfg: DictConfig, material: Mapping[str, Any], feature: str | None) -> dict[str, Any]:
    index = int(cfg.target_index)
    if index < 0:
        raise ValueError(f"target_index={index} must be >= 0")
    keys = list(material.get("keys") or [])
    if cfg.get("target_file"):
        path = Path(cfg.target_file)
        if not path.is_file():
            raise FileNotFoundError(f"target_file={path} does not exist")
        if path.suffix == ".h5":
            with TrajectoryStore(path) as store:
                if index >= len(store):
                    raise ValueError(f"target_index={index}: {path} holds {len(store)} trajectories")
                traj = store.read(index)
        elif path.suffix == ".npz":
            trajs = load_npz(path, allow_pickle=bool(cfg.allow_pickle), material_feature=feature or keys[0],
                             min_frames=1)  # fmt: skip
            if index >= len(trajs):
                raise ValueError(f"target_index={index}: {path} holds {len(trajs)} trajectories")
            traj = trajs[index]
        else:
            raise ValueError(f"target_file={path}: allowed suffixes .h5 (matgns split) or .npz (reference format)")
        return {"positions": torch.from_numpy(traj.positions), "particle_type": torch.from_numpy(traj.particle_type),
                "material": dict(traj.material), "name": traj.name, "source": str(path)}  # fmt: skip
    datamodule = build_datamodule(cfg, Path(cfg.dataset_dir), material.get("normalization") or None,
                                  material_keys=keys, allow_pickle=bool(cfg.allow_pickle))  # fmt: skip
    dataset = datamodule.trajectory_dataset(str(cfg.split))
    if index >= len(dataset):
        raise ValueError(f"target_index={index}: split {cfg.split} holds {len(dataset)} trajectories with "
                         f"material={cfg.material}")  # fmt: skip
    item = dataset[index]
    return {"positions": item["positions"], "particle_type": item["particle_type"],
            "material": dataset.source.material(dataset.trajectory_ids[index]), "name": item["name"],
            "source": f"{cfg.dataset_dir} ({cfg.split})"}  # fmt: skip
