"""What the root entry scripts call once Hydra has composed the config (the scripts themselves stay thin)."""

from __future__ import annotations

import logging
import os
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

log = logging.getLogger("matgns")


def _generate(cfg: DictConfig, workers: int, batch_size: int) -> dict[str, Path]:
    from matgns.generation import generate_dataset
    from matgns.mpm.warp_setup import init_warp

    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    cache = Path(cfg.paths.cache_dir) / "warp"
    init_warp(cache)
    files = generate_dataset(data, mpm, Path(cfg.dataset_dir), workers=workers, batch_size=batch_size,
                             cache_dir=cache, progress=bool(cfg.progress))  # fmt: skip
    log.info("dataset %s: %s", data["name"], {k: str(v) for k, v in files.items()})
    return files


def run_generate(cfg: DictConfig) -> dict[str, Path]:
    """Generate the dataset of ``cfg.data`` with the solver ``cfg.mpm``; optionally export and render it."""
    out = Path(cfg.dataset_dir)
    files = _generate(cfg, int(cfg.workers), int(cfg.batch_size))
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


def _offline_wandb(cfg: DictConfig) -> None:
    """wandb must never hang or fail without network: offline unless a key exists and offline=false."""
    os.environ.setdefault("WANDB_SILENT", "true")
    if "wandb" in (cfg.get("logger") or {}):
        if not os.environ.get("WANDB_API_KEY") or cfg.logger.wandb.get("offline", True):
            cfg.logger.wandb.offline = True
            os.environ["WANDB_MODE"] = "offline"


def _resolve_ckpt(ckpt_path: str | None, cfg: DictConfig, task: str = "train") -> str | None:
    """``last`` / ``best``: the newest ``checkpoints/last.ckpt`` / ``best-*.ckpt`` among the runs of ``task``."""
    if ckpt_path in (None, "", "null"):
        return None
    if ckpt_path in ("last", "best"):
        root = Path(cfg.paths.log_dir, task)
        pattern = "last.ckpt" if ckpt_path == "last" else "best-*.ckpt"
        runs = sorted(root.glob(f"**/checkpoints/{pattern}"), key=os.path.getmtime)
        if not runs:
            raise FileNotFoundError(f"ckpt_path={ckpt_path}: no {pattern} under {root}; train first or give a path")
        return str(runs[-1])
    if not Path(ckpt_path).exists():
        raise FileNotFoundError(f"ckpt_path={ckpt_path} does not exist")
    return str(ckpt_path)


def build_datamodule(cfg: DictConfig, dataset_dir: Path, material_normalization=None, **overrides):
    """The GNSDataModule of a train / evaluate config (``loader``, ``window``, ``material_keys``, ``seed``)."""
    from matgns.data.datamodule import GNSDataModule

    kwargs = OmegaConf.to_container(cfg.loader, resolve=True) if "loader" in cfg else {}
    kwargs |= {
        "window_kind": cfg.window.kind if "window" in cfg else "full",
        "window_bound": cfg.window.bound if "window" in cfg else None,
        "material_keys": list(cfg.get("material_keys", [])),
        "seed": int(cfg.get("seed", 0)),
    }
    return GNSDataModule(dataset_dir, material_normalization=material_normalization, **(kwargs | overrides))


def _adaptation(cfg: DictConfig) -> dict:
    method = str(cfg.model.get("method", "pretrain"))
    out: dict = {"method": method}
    if method == "finetune":
        out["ablation"] = OmegaConf.to_container(cfg.ablation, resolve=True)
    if method == "film":
        out["film"] = OmegaConf.to_container(cfg.model.film, resolve=True) | {"kappa_dim": len(cfg.material_keys)}
    return out


def run_train(cfg: DictConfig) -> dict:
    """Generate the dataset if missing, pretrain the GNS, check a rollout; returns checkpoint and log paths."""
    import lightning as L
    import torch
    from hydra.utils import instantiate

    from matgns.lit import GNSModule
    from matgns.rollout import rollout

    L.seed_everything(int(cfg.seed), workers=True)
    from matgns.generation import dataset_is_current

    dataset_dir = Path(cfg.dataset_dir)
    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    if not dataset_is_current(data, mpm, dataset_dir):
        if not cfg.generate_if_missing:
            raise FileNotFoundError(f"dataset_dir={dataset_dir} is missing or outdated (generate_if_missing=false)")
        log.info("dataset %s is missing or outdated: generating it first", dataset_dir)
        _generate(cfg, int(cfg.generation.workers), int(cfg.generation.batch_size))
    datamodule = build_datamodule(cfg, dataset_dir)
    datamodule.setup("fit")
    meta = datamodule.metadata
    net = OmegaConf.to_container(cfg.model.net, resolve=True) | {
        "dim": int(meta["dim"]),
        "connectivity_radius": float(meta["default_connectivity_radius"]),
        # Material as a node input is the multi-task baseline's; FiLM takes kappa through its conditioner instead.
        "material_dim": len(cfg.material_keys) if cfg.model.method == "baseline" else 0,
    }
    norm = datamodule.material_normalization
    module = GNSModule(
        model=net, metadata=meta, optimizer=OmegaConf.to_container(cfg.model.optimizer, resolve=True),
        validation=OmegaConf.to_container(cfg.model.validation, resolve=True),
        material={"keys": list(cfg.material_keys), "normalization": {k: list(v) for k, v in (norm or {}).items()}},
        adaptation=_adaptation(cfg),
    )  # fmt: skip
    if cfg.model.method != "pretrain":
        from matgns.lit import load_pretrained

        pretrained = _resolve_ckpt(cfg.model.pretrained, cfg, "pretrain")
        if pretrained is None:
            raise ValueError(f"model={cfg.model.method} needs model.pretrained (a checkpoint, `best` or `last`)")
        load_pretrained(module, pretrained)
        log.info("%s from %s", cfg.model.method, pretrained)
    n_params = sum(p.numel() for p in module.parameters())
    trainable = sum(p.numel() for p in module.parameters() if p.requires_grad)
    log.info("GNS: %d parameters (%d trainable)", n_params, trainable)
    _offline_wandb(cfg)
    loggers = [instantiate(c) for c in (cfg.get("logger") or {}).values() if c]
    callbacks = [instantiate(c) for c in (cfg.get("callbacks") or {}).values() if c]
    if not loggers:  # Lightning refuses a learning-rate monitor without a logger
        callbacks = [c for c in callbacks if type(c).__name__ != "LearningRateMonitor"]
    trainer = instantiate(cfg.trainer, logger=loggers or False, callbacks=callbacks)
    for logger in loggers:
        logger.log_hyperparams(OmegaConf.to_container(cfg, resolve=True) | {"n_parameters": n_params})
    trainer.fit(module, datamodule=datamodule, ckpt_path=_resolve_ckpt(cfg.ckpt_path, cfg, cfg.task_name))

    ckpt = trainer.checkpoint_callback
    best = getattr(ckpt, "best_model_path", "") or ""
    last = getattr(ckpt, "last_model_path", "") or ""
    result = {"best_checkpoint": best, "last_checkpoint": last, "output_dir": str(cfg.paths.output_dir),
              "trainable_parameters": trainable}  # fmt: skip
    if int(cfg.final_check_steps) > 0 and not trainer.fast_dev_run:
        traj = datamodule.val_dataset[0]
        model = module.gns.eval()
        n = traj["positions"].shape[1]
        steps = min(int(cfg.final_check_steps), traj["positions"].shape[0] - model.config.input_sequence_length)
        material = traj["material"][None] if traj["material"].numel() else None
        out = rollout(model, traj["positions"], traj["particle_type"], torch.zeros(n, dtype=torch.long), material,
                      num_steps=steps)  # fmt: skip
        result["final_rollout"] = {"steps": out.num_frames - model.config.input_sequence_length,
                                   "failure": out.failure}  # fmt: skip
        if out.failure is not None:
            log.warning("final check: the %d-step rollout stopped: %s", steps, out.failure)
        else:
            mse = float(((out.positions - traj["positions"][: out.num_frames]) ** 2).mean())
            result["final_rollout"]["position_mse"] = mse
            log.info("final check: %d-step rollout of %s stays finite and inside the box (MSE %.3g)",
                     steps, traj["name"], mse)  # fmt: skip
    print(f"checkpoints: best {best or '-'} | last {last or '-'}\nlogs: {cfg.paths.output_dir}")
    return result


def run_evaluate(cfg: DictConfig) -> dict:
    """Roll out a checkpoint on ``cfg.split`` of the dataset and write metrics, rollouts, GIFs and plots."""
    from matgns.data.samples import TrajectoryDataset
    from matgns.evaluation import evaluate_split
    from matgns.lit import GNSModule

    ckpt = _resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task))
    if ckpt is None:
        raise ValueError("ckpt_path is required (a path, `last` or `best`)")
    module = GNSModule.load_from_checkpoint(ckpt, map_location="cpu")
    material = module.hparams.get("material") or {}
    keys = list(material.get("keys", []))
    datamodule = build_datamodule(cfg, Path(cfg.dataset_dir), material.get("normalization") or None,
                                  material_keys=keys, rollout_max_frames=cfg.max_frames,
                                  allow_pickle=bool(cfg.allow_pickle))  # fmt: skip
    if cfg.split not in datamodule.split_paths:
        raise ValueError(f"split={cfg.split!r} not in {cfg.dataset_dir}; available: {sorted(datamodule.split_paths)}")
    dataset = TrajectoryDataset(datamodule._source(cfg.split), material_keys=keys,
                                material_normalization=datamodule.material_normalization or None,
                                max_frames=cfg.max_frames)  # fmt: skip
    out = Path(cfg.paths.output_dir)
    report = evaluate_split(module.gns, dataset, out, render_count=int(cfg.render_count), save_pkl=bool(cfg.save_pkl),
                            one_step_frames=int(cfg.one_step_frames))  # fmt: skip
    s = report["summary"]
    print(f"checkpoint {ckpt}\n{cfg.split}: {len(report['trajectories'])} trajectories, "
          f"rollout MSE {s['rollout_mse']:.3g}, one-step position MSE {s['one_step_pos_mse']:.3g}, "
          f"acceleration MSE {s['one_step_acc_mse']:.3g}\n"
          f"wrote {out}/metrics.json, metrics.csv, rollouts.h5, runout_height.png and GIFs")  # fmt: skip
    return report


def run_analyze(cfg: DictConfig) -> dict:
    """Dispatch ``cfg.analysis.name``; each analysis writes its tables and plots into the run folder."""
    name = cfg.analysis.name
    if name == "sensitivity":
        from matgns.sensitivity import analyse, load_state, write_report

        pre = _resolve_ckpt(cfg.analysis.pretrained, cfg, "pretrain")
        tuned = _resolve_ckpt(cfg.analysis.finetuned, cfg, "finetune")
        result = analyse(load_state(pre), load_state(tuned), float(cfg.analysis.share))
        paths = write_report(result, Path(cfg.paths.output_dir))
        print(f"{100 * result['fraction_for_share']:.2f} % of {result['parameters']} parameters carry "
              f"{100 * result['share']:.0f} % of the update (the paper: ~6.28 %); wrote {paths['json'].parent}")
        return result
    raise ValueError(f"analysis.name={name!r}; allowed: sensitivity")
