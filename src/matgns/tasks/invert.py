"""``python invert.py``: infer a target trajectory's material parameter with a conditioned checkpoint."""

from __future__ import annotations

import logging
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf

from matgns.lit.checkpoints import load_module
from matgns.tasks.common import resolve_ckpt
from matgns.tasks.config_checks import validate_config
from matgns.tasks.preflight import preflight
from matgns.workflows.inverse import (
    METHODS,
    InverseProblem,
    bayesian_optimize,
    check_model,
    check_prior,
    check_settings,
    gradient_optimize,
    landscape,
    load_target,
    make_parameter,
    report_markdown,
    report_notes,
    with_errors,
    write_outputs,
)

log = logging.getLogger("matgns")


def run_invert(cfg: DictConfig) -> dict[str, Any]:
    """Infer the material parameter of a target trajectory with a conditioned checkpoint (Bayesian optimisation
    and / or gradient descent); writes ``inverse.json``, ``inverse.md`` and plots into the run folder."""
    validate_config(cfg, "invert")
    preflight(cfg, "invert")  # the run folder writable, room on its disk
    check_settings(cfg)
    ckpt = resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task))
    if ckpt is None:
        raise ValueError("ckpt_path is required (a path, `last` or `best`)")
    module = load_module(ckpt)
    kind = check_model(module.gns)
    material = dict(module.hparams.get("material") or {})
    feature = cfg.get("parameter")
    target = load_target(cfg, material, feature)
    parameter = make_parameter(material, feature, target["material"])
    prior = cfg.prior if cfg.prior is not None else (cfg.priors or {}).get(parameter.material_key)
    if prior is None:
        raise ValueError(f"no prior for {parameter.material_key}: set prior=[low,high] ({parameter.unit})")
    low, high = check_prior(OmegaConf.to_container(prior) if OmegaConf.is_config(prior) else prior, parameter)
    true_value = target["material"].get(parameter.material_key)
    true_value = None if true_value is None else float(true_value)
    if true_value is not None and not low <= true_value <= high:
        log.warning("the target's true %s %g %s lies outside the prior [%g, %g]", parameter.material_key, true_value,
                    parameter.unit, low, high)  # fmt: skip
    device = "cuda" if cfg.device == "auto" and torch.cuda.is_available() else ("cpu" if cfg.device == "auto" else
                                                                                 str(cfg.device))  # fmt: skip
    model = module.gns.to(device)
    horizon = None if cfg.horizon is None else int(cfg.horizon)
    problem = InverseProblem(model, target["positions"], target["particle_type"], parameter, str(cfg.objective),
                             horizon, bool(cfg.gradient.checkpoint))  # fmt: skip
    progress = bool(cfg.progress)
    report: dict[str, Any] = {
        "checkpoint": str(ckpt), "model": kind, "objective": str(cfg.objective), "device": device,
        "parameter": {"feature": parameter.feature, "material_key": parameter.material_key, "unit": parameter.unit,
                      "normalization": [parameter.mean, parameter.std], "prior": [low, high]},
        "target": {"name": target["name"], "source": target["source"], "true_value": true_value,
                   "true_kappa": None if true_value is None else float(parameter.kappa(true_value)[0, parameter.index]),
                   "frames": int(problem.positions.shape[0]), "particles": int(problem.positions.shape[1]),
                   "horizon": problem.steps, "final_frame": problem.final_frame},
    }  # fmt: skip
    log.info("inverting %s (%s) of %s in [%g, %g] with objective %s over %d steps", parameter.material_key,
             parameter.unit, target["name"], low, high, cfg.objective, problem.steps)  # fmt: skip
    if "bo" in cfg.methods:
        bo = bayesian_optimize(problem.evaluate, low, high, n_trials=int(cfg.bo.n_trials), seed=int(cfg.seed),
                               startup_trials=int(cfg.bo.startup_trials), progress=progress)  # fmt: skip
        report["bo"] = with_errors(bo | {"seconds_per_evaluation": bo["wall_time_s"] / bo["rollouts"]}, true_value)
    if "gradient" in cfg.methods:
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
    report["notes"] = report_notes(report)
    out = Path(cfg.paths.output_dir)
    paths = write_outputs(report, problem.positions[problem.final_frame].cpu().numpy(), finals, out)
    print(report_markdown(report) + f"\nwrote {', '.join(str(p) for p in paths.values())}")
    return report
