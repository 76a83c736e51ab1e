"""What the root entry scripts call once Hydra has composed the config (the scripts themselves stay thin)."""

from __future__ import annotations

import logging
import os
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from matgns.atomic import write_json
from matgns.config_checks import validate_config
from matgns.lit.checkpoints import find_checkpoint, newest_run, resume_point
from matgns.preflight import preflight

log = logging.getLogger("matgns")


def generate_from_config(cfg: DictConfig, data: DictConfig, out: Path, workers: int, batch_size: int, *,
                         shard: int | None = None, num_shards: int = 1, merge: bool = False) -> dict:  # fmt: skip
    """Generate the dataset of preset ``data`` with the solver ``cfg.mpm`` into ``out`` (resumable).

    With ``shard`` only that shard's trajectories are simulated into ``out/parts`` (returns {}); with ``merge``
    nothing is simulated: every part is verified, then the split files are assembled.
    """
    from matgns.generation import generate_dataset, merge_dataset, simulate_parts
    from matgns.mpm.warp_setup import init_warp

    data_dict = OmegaConf.to_container(data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    if merge:
        files = merge_dataset(data_dict, mpm, out, batch_size=batch_size, num_shards=num_shards if num_shards > 1
                              else None)  # fmt: skip
        log.info("merged dataset %s: %s", data_dict["name"], {k: str(v) for k, v in files.items()})
        return files
    cache = Path(cfg.paths.cache_dir) / "warp"
    init_warp(cache)
    if shard is not None:
        written = simulate_parts(data_dict, mpm, out, workers=workers, batch_size=batch_size, cache_dir=cache,
                                 progress=bool(cfg.progress), shard=shard, num_shards=num_shards)  # fmt: skip
        log.info("shard %d of %d of dataset %s done (%d trajectories simulated now) in %s; when every shard is "
                 "done: python generate.py <the same overrides> merge=true", shard, num_shards, data_dict["name"],
                 len(written), out / "parts")  # fmt: skip
        return {}
    files = generate_dataset(data_dict, mpm, out, workers=workers, batch_size=batch_size, cache_dir=cache,
                             progress=bool(cfg.progress))  # fmt: skip
    log.info("dataset %s: %s", data_dict["name"], {k: str(v) for k, v in files.items()})
    return files


def run_generate(cfg: DictConfig) -> dict[str, Path]:
    """Generate the dataset of ``cfg.data`` with the solver ``cfg.mpm``; optionally export and render it.

    ``shard=i num_shards=n``: simulate one shard's parts only; ``merge=true``: verify all parts and assemble."""
    validate_config(cfg, "generate")
    preflight(cfg, "generate")  # every output folder writable, room on its disk
    from matgns.generation import check_sharding

    shard, num_shards, merge = check_sharding(cfg.get("shard"), cfg.get("num_shards", 1), cfg.get("merge", False))
    if int(cfg.batch_size) < 1:
        raise ValueError(f"batch_size={cfg.batch_size} is outside the allowed range >= 1")
    out = Path(cfg.dataset_dir)
    files = generate_from_config(cfg, cfg.data, out, int(cfg.workers), int(cfg.batch_size), shard=shard,
                                 num_shards=num_shards, merge=merge)  # fmt: skip
    if shard is not None:
        return files
    if cfg.export_npz:
        export_reference(out)
    if cfg.render:
        render_examples(out, files, int(cfg.render_count))
    return files


def export_reference(dataset_dir: Path) -> Path:
    """Write ``npz/{split}.npz`` + ``npz/metadata.json`` in the reference GNS format."""
    from matgns.data.convert import hdf5_to_npz

    target = hdf5_to_npz(dataset_dir)
    log.info("reference-format export: %s", target)
    return target


def render_examples(dataset_dir: Path, files: dict[str, Path], count: int) -> list[Path]:
    """A GIF and a snapshot grid (coloured by speed) for the first ``count`` trajectories of one split."""
    from matgns.data.store import TrajectoryStore
    from matgns.viz import animate, snapshot_grid

    split = "test" if "test" in files else next(iter(files))
    target = dataset_dir / "renders"
    target.mkdir(parents=True, exist_ok=True)
    with TrajectoryStore(files[split]) as store:
        trajs = [store.read(i) for i in range(min(count, len(store)))]
    written = [snapshot_grid(trajs, target / f"{split}_snapshots.png")]
    for traj in trajs:
        written.append(animate(traj, target / f"{split}_{traj.name}.gif", stride=4))
    log.info("renders: %s", [str(p) for p in written])
    return written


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


def offline_wandb(cfg: DictConfig, output_dir: Path) -> None:
    """Decide, and log, whether this run's wandb logger is online: only with ``logger.wandb.offline=false`` and
    credentials (``wandb_credentials``); without them it logs offline (never hangs without network). The choice
    is this logger's ``offline`` argument (recorded in the run's config), never ``WANDB_MODE`` for the process."""
    os.environ.setdefault("WANDB_SILENT", "true")
    if not (cfg.get("logger") or {}).get("wandb"):
        return
    where = Path(output_dir) / "wandb"
    mode = os.environ.get("WANDB_MODE")
    decides = f" (WANDB_MODE={mode} in the environment decides over both)" if mode else ""
    if cfg.logger.wandb.get("offline", True):
        log.info("wandb: offline (logger.wandb.offline=true) into %s; `wandb sync` uploads it later%s", where,
                 decides)  # fmt: skip
        return
    source = wandb_credentials()
    if source is not None:
        log.info("wandb: online (logger.wandb.offline=false, credentials from %s)%s", source, decides)
        return
    cfg.logger.wandb.offline = True
    log.warning("wandb: logger.wandb.offline=false but no credentials (no WANDB_API_KEY and no netrc login: run "
                "`wandb login`), so this run logs offline into %s; `wandb sync` uploads it later%s", where,
                decides)  # fmt: skip


def _resolve_ckpt(ckpt_path: str | None, cfg: DictConfig, task: str = "train") -> str | None:
    """``checkpoints.find_checkpoint`` under this config's ``paths.log_dir``."""
    return find_checkpoint(ckpt_path, cfg.paths.log_dir, task)


def build_datamodule(cfg: DictConfig, dataset_dir: Path, material_normalization=None, **overrides):
    """The GNSDataModule of a train / evaluate config (``loader``, ``window``, ``material_keys``, ``seed``).

    Training configs always have a ``window`` group (``config_checks`` refuses one without); evaluate, invert and
    analyze only roll out whole trajectories, have none and need none (``full`` is passed, unused)."""
    from matgns.data.datamodule import GNSDataModule

    kwargs = OmegaConf.to_container(cfg.loader, resolve=True) if "loader" in cfg else {}
    kwargs |= {
        "window_kind": cfg.window.kind if "window" in cfg else "full",
        "window_bound": cfg.window.bound if "window" in cfg else None,
        "material_keys": list(cfg.get("material_keys", [])),
        "materials": OmegaConf.to_container(cfg.material) if OmegaConf.is_config(cfg.get("material")) else
        cfg.get("material"),
        "seed": int(cfg.get("seed", 0)),
    }
    return GNSDataModule(dataset_dir, material_normalization=material_normalization, **(kwargs | overrides))


def run_train(cfg: DictConfig) -> dict:
    """Generate the dataset if missing, train ``cfg.model.method``, check a rollout; returns the run summary
    (checkpoints, metrics, parameter counts), also written as ``train_summary.json`` in the run folder."""
    import lightning as L

    from matgns import training

    validate_config(cfg, "train")
    log.info("%s", describe_run(cfg))  # the first line of the run's log: what it runs
    training.check_ddp_launch(cfg)
    preflight(cfg, "train")  # every output folder writable, room on its disk
    L.seed_everything(int(cfg.seed), workers=True)
    method = str(cfg.model.method)
    cls = training.method_of(cfg)  # what the method trains and which inputs it needs
    if cls.stages > 1:  # the baseline: a staged run, resumed as a whole
        run_dir = _baseline_run_dir(cfg)
        stages = training.train_baseline(cfg, run_dir, build_datamodule)
        module, datamodule, summary = stages["module"], stages["datamodule"], dict(stages["stage2"])
        summary["stage1"] = stages["stage1"]
    else:
        dataset_dir = Path(cfg.dataset_dir)
        training.ensure_dataset(cfg, cfg.data, dataset_dir)
        keys = training.material_keys(cfg)
        datamodule = build_datamodule(cfg, dataset_dir, material_keys=keys)
        datamodule.setup("fit")
        module = training.build_module(cfg, datamodule, keys)
        if cls.from_pretrained:
            from matgns.lit.checkpoints import load_pretrained

            pretrained = _resolve_ckpt(cfg.model.pretrained, cfg, "pretrain")
            if pretrained is None:
                raise ValueError(f"model={method} needs model.pretrained (a checkpoint, `best` or `last`)")
            load_pretrained(module, pretrained)
            log.info("%s from %s", method, pretrained)
        run_dir = Path(cfg.paths.output_dir)
        summary = training.fit_stage(cfg, module, datamodule, run_dir, resume=_resume_point(cfg, run_dir))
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


def describe_run(cfg: DictConfig) -> str:
    """One line of what a training run does: its method, where it starts from, its data and what it trains."""
    method = str(cfg.model.method)
    material = cfg.get("material")
    data = f"data={cfg.data.name} ({'all its materials' if material is None else f'material={material}'})"
    if method == "pretrain":
        return f"pretrain: a GNS from scratch on {data}"
    if method == "baseline":
        return f"baseline: the multi-task GNS from scratch, stage 1 on {cfg.model.stage1.data.name}, stage 2 on {data}"
    start = f"the pretrained model {cfg.model.pretrained} (model.pretrained)"
    if method == "film":
        return f"film: FiLM conditioning of {start} on a new material, {data}, blocks 1..{cfg.model.film.blocks}"
    ablation = {k: v for k, v in OmegaConf.to_container(cfg.ablation).items() if v not in (None, False)}
    trains = ", ".join(f"ablation.{k}={v}" for k, v in ablation.items())
    choice = _group_choice("ablation")
    what = "layer ablation (ablation=layers): fine-tuning" if choice == "layers" else "layer-restricted fine-tuning"
    return f"finetune: {what} from {start} on a new material, {data}, training {trains}"


def _group_choice(group: str) -> str | None:
    """The chosen option of a config group in this Hydra run (None outside one)."""
    from hydra.core.hydra_config import HydraConfig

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
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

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


def run_evaluate(cfg: DictConfig) -> dict:
    """Roll out a checkpoint on ``cfg.split`` of the dataset and write metrics, rollouts, GIFs and plots."""
    import torch

    from matgns.evaluation import evaluate_split
    from matgns.lit.checkpoints import load_module

    validate_config(cfg, "evaluate")
    preflight(cfg, "evaluate")  # every output folder writable, room on its disk
    ckpt = _resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task))
    if ckpt is None:
        raise ValueError("ckpt_path is required (a path, `last` or `best`)")
    module = load_module(ckpt)
    material = module.hparams.get("material") or {}
    keys = list(material.get("keys", []))
    datamodule = build_datamodule(cfg, Path(cfg.dataset_dir), material.get("normalization") or None,
                                  material_keys=keys, rollout_max_frames=cfg.max_frames,
                                  allow_pickle=bool(cfg.allow_pickle))  # fmt: skip
    dataset = datamodule.trajectory_dataset(str(cfg.split))
    dataset.check_particle_types(module.gns.config.num_particle_types)
    out = Path(cfg.paths.output_dir)
    device = next(module.parameters()).device.type
    with torch.autocast(device, dtype=torch.bfloat16, enabled=str(cfg.get("precision", "32")) == "bf16"):
        report = evaluate_split(module.gns, dataset, out, render_count=int(cfg.render_count),
                                save_pkl=bool(cfg.save_pkl), one_step_frames=int(cfg.one_step_frames))  # fmt: skip
    s = report["summary"]
    print(f"checkpoint {ckpt}\n{cfg.split}: {len(report['trajectories'])} trajectories, "
          f"rollout MSE {s['rollout_mse']:.3g}, one-step position MSE {s['one_step_pos_mse']:.3g}, "
          f"acceleration MSE {s['one_step_acc_mse']:.3g}\n"
          f"wrote {out}/metrics.json, metrics.csv, rollouts.h5, runout_height.png and GIFs")  # fmt: skip
    return report


def run_analyze(cfg: DictConfig) -> dict:
    """Dispatch ``cfg.analysis.name``; each analysis writes its tables and plots into the run folder."""
    validate_config(cfg, "analyze")
    name = cfg.analysis.name
    if name == "sensitivity":
        from matgns.lit.checkpoints import load_state
        from matgns.sensitivity import analyse, write_report

        pre = _resolve_ckpt(cfg.analysis.pretrained, cfg, "pretrain")
        tuned = _resolve_ckpt(cfg.analysis.finetuned, cfg, "finetune")
        result = analyse(load_state(pre), load_state(tuned), float(cfg.analysis.share))
        paths = write_report(result, Path(cfg.paths.output_dir))
        print(f"{100 * result['fraction_for_share']:.2f} % of {result['parameters']} parameters carry "
              f"{100 * result['share']:.0f} % of the update (the paper: ~6.28 %); wrote {paths['json'].parent}")
        return result
    if name == "collect":
        from matgns.collect import collect, newest_sweep, write_table

        sweep = newest_sweep(Path(cfg.paths.log_dir)) if cfg.sweep_dir == "last" else Path(cfg.sweep_dir)
        rows = collect(sweep)
        paths = write_table(rows, Path(cfg.paths.output_dir))
        failed = sum(r["status"] != "ok" for r in rows)
        print(f"{len(rows)} runs of {sweep} ({failed} without a summary): wrote {paths['csv']} and {paths['md']}\n"
              + paths["md"].read_text())  # fmt: skip
        return {"rows": rows, "paths": paths}
    if name in ("materials", "film_pca", "timing"):
        from matgns import analyses

        return getattr(analyses, f"run_{name}")(cfg)
    raise ValueError(f"analysis.name={name!r}; allowed: sensitivity, collect, materials, film_pca, timing")
