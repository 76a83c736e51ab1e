"""Start-up checks of the folders a job writes: fail at start-up, not after hours of simulation or training.

Every folder the job will write (run folder, checkpoints, dataset, sweep storage) must be creatable and writable:
a probe file is really created, written, fsync'ed and deleted (permission bits prove nothing when running as root;
a read-only or full file system, a path below a regular file or a stale network mount only show on a real
write). Then each file system must have at least an estimate of what the job writes there free. The errors name
the folder, the config key that sets it, the free space and the estimate.

Estimates (upper bounds, not exact): a dataset writes frames x particles x dim x 4 bytes per planned trajectory
twice (parts, then the split files); training writes ~3 x parameters x 4 bytes (weights and Adam's two moments)
per checkpoint, save_top_k + 1 checkpoints (the best ones and last.ckpt), plus a margin for logs and media.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf

from matgns.diskcheck import SMALL, MiB, PreflightError, Target, _size, check_targets, probe_writable  # noqa: F401
from matgns.lit import build_network, method_class
from matgns.models.gns import GNSConfig
from matgns.tasks.builders import adaptation, material_keys, method_of
from matgns.workflows.generation import check_sharding, dataset_is_current, plan_dataset

log = logging.getLogger("matgns")

LOG_MARGIN = 64 * MiB  # metrics.csv, wandb offline files, the composed config, rollout media of a run
CKPT_OVERHEAD = 256 * 2**10  # hyperparameters, dataset metadata, loop state (measured: 160 KiB per tiny checkpoint)
TASKS = ("generate", "train", "evaluate", "invert")


# ------------------------------------------------------------------------------------------- estimates


def dataset_bytes(data: Mapping[str, Any], mpm: Mapping[str, Any], copies: float = 2.0) -> int:
    """frames x particles x dim x 4 bytes (float32 positions) per planned trajectory, ``copies`` times (2: the
    parts and the split files assembled from them)."""
    frames = int(mpm["num_frames"]) + 1
    dim = len(mpm.get("domain", (1.0, 1.0)))
    particles = sum(len(spec.scene.positions()) for spec in plan_dataset(data, mpm))
    return int(copies * frames * particles * dim * 4)


def _method(cfg: DictConfig):

    return method_class(str(cfg.model.method))


def parameter_count(cfg: DictConfig) -> int:
    """The parameters of the network ``cfg.model`` builds (metadata stand-ins: sizes do not depend on them)."""
    keys = material_keys(cfg)
    net = OmegaConf.to_container(cfg.model.net, resolve=True) | {"material_dim": method_of(cfg).material_dim(keys)}
    dim = int(net.get("dim", 2))
    stats = {k: [1.0] * dim for k in ("vel_mean", "vel_std", "acc_mean", "acc_std")}
    meta = {"dim": dim, "bounds": [[0.0, 1.0]] * dim, **stats}
    return sum(p.numel() for p in build_network(GNSConfig.from_dict(net), meta, adaptation(cfg)).parameters())


def checkpoint_bytes(cfg: DictConfig) -> int:
    """~3 x parameters x 4 bytes per checkpoint (weights, Adam's two moments; measured 5.05 MB for the 402,770
    parameters of the cpu-scale GNS, estimate 5.1 MB) x (save_top_k + 1: last.ckpt);
    save_top_k=-1 keeps one per validation. The baseline trains two stages."""
    ckpt = (cfg.get("callbacks") or {}).get("model_checkpoint") or {}
    top_k = int(ckpt.get("save_top_k", 1))
    if top_k < 0:
        interval = cfg.trainer.get("val_check_interval") or 1
        top_k = int(cfg.trainer.max_steps) // max(1, int(interval)) + 1 if isinstance(interval, int) else 100
    stages = _method(cfg).stages
    return int((3 * 4 * parameter_count(cfg) + CKPT_OVERHEAD) * (top_k + 1) * stages)


def _split_file(dataset_dir: Path, split: str) -> Path | None:
    for name in (f"{split}.h5", f"{split}.npz", f"npz/{split}.npz"):
        if (dataset_dir / name).is_file():
            return dataset_dir / name
    return None


# ----------------------------------------------------------------------------------------------- tasks


def run_dir_key() -> str:
    """The key that sets this job's output folder: hydra.run.dir, hydra.sweep.dir (multirun) or, outside a Hydra
    app (compose API), paths.output_dir."""
    try:
        from hydra.core.hydra_config import HydraConfig
        from hydra.types import RunMode

        if HydraConfig.initialized():
            return "hydra.sweep.dir" if HydraConfig.get().mode == RunMode.MULTIRUN else "hydra.run.dir"
    except Exception:  # noqa: BLE001 - the key only labels a message
        pass
    return "paths.output_dir"


def _run_dir(cfg: DictConfig) -> Path | None:
    """``paths.output_dir``; None where it cannot be resolved (a config composed without Hydra's runtime, as
    tests and notebooks do: generate, evaluate and invert then check their other folders only)."""
    try:
        return Path(cfg.paths.output_dir)
    except Exception:  # noqa: BLE001 - omegaconf raises several kinds for ${hydra:...} outside a Hydra run
        return None


def targets_for(cfg: DictConfig, task: str) -> list[Target]:
    """The folders job ``task`` writes and its estimates there, the run folder first."""
    if task not in TASKS:
        raise ValueError(f"preflight task={task!r}; allowed: {', '.join(TASKS)}")
    if task == "generate":  # bad sharding values fail first, with their own message

        shard, num_shards, merge = check_sharding(cfg.get("shard"), cfg.get("num_shards", 1), cfg.get("merge", False))
    run_dir, run_key = _run_dir(cfg), run_dir_key()
    if task == "invert":
        return [Target(run_dir, run_key, SMALL, "run folder")] if run_dir else []
    dataset_dir = Path(cfg.dataset_dir)
    if task == "evaluate":
        split = _split_file(dataset_dir, str(cfg.split))
        need = 2 * split.stat().st_size if split else 0  # rollouts.h5 (+ pickles) of the split, GIFs in the margin
        return [Target(run_dir, run_key, need + LOG_MARGIN, "run folder")] if run_dir else []
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    data_key = "dataset_dir (paths.data_dir)"
    if task == "generate":
        data = OmegaConf.to_container(cfg.data, resolve=True)
        copies = 1.0 if merge else (1.0 / num_shards if shard is not None else 2.0)
        need = dataset_bytes(data, mpm, copies) * (1.5 if cfg.get("export_npz") else 1.0)
        return [Target(run_dir, run_key, SMALL, "run folder")] * bool(run_dir) + [
            Target(dataset_dir, data_key, int(need), "dataset")]  # fmt: skip
    if run_dir is None:
        raise ValueError("paths.output_dir is not set: train writes its checkpoints there (set paths.output_dir, "
                         "or run train.py, where Hydra sets it to hydra.run.dir)")  # fmt: skip
    # train: checkpoints and logs in the run folder, and the dataset(s) it generates first when missing

    staged = _method(cfg).stages > 1
    ckpt_dir = run_dir if staged else run_dir / "checkpoints"  # the baseline: stage*/checkpoints
    out = [Target(run_dir, run_key, LOG_MARGIN, "run folder"),
           Target(ckpt_dir, f"{run_key} (checkpoints go to its checkpoints/)", checkpoint_bytes(cfg), "checkpoints")]
    datasets = [(cfg.data, dataset_dir)]
    if staged and "stage1" in cfg.model and cfg.model.stage1.get("pretrained") in (None, "", "null"):
        source = cfg.model.stage1.data
        datasets.append((source, Path(cfg.paths.data_dir) / f"{source.name}_{cfg.scale.name}"))
    if cfg.get("generate_if_missing", True):
        for data_cfg, folder in datasets:
            data = OmegaConf.to_container(data_cfg, resolve=True)
            if not dataset_is_current(data, mpm, folder):
                out.append(Target(folder, data_key, dataset_bytes(data, mpm), "dataset (generated first)"))
    return out


def preflight(cfg: DictConfig, task: str) -> list[dict[str, Any]]:
    """Check, before any work, that every folder job ``task`` (generate | train | evaluate | invert) writes is
    writable and has room for what it writes; raises PreflightError naming the folder, its key and the sizes."""
    rows = check_targets(targets_for(cfg, task))
    log.info("preflight: %s", "; ".join(f"{r['what']} {r['path']}: ~{_size(r['need'])} of {_size(r['free'])} free"
                                        for r in rows))  # fmt: skip
    return rows
