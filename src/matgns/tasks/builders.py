"""What the tasks build from a composed Hydra config for the workflows, which take objects and plain values only:
data modules, the method's LightningModule, trainers (loggers, callbacks), datasets generated when missing."""

from __future__ import annotations

import logging
import os
from pathlib import Path
from typing import Any

import torch
from omegaconf import DictConfig, OmegaConf

from matgns.data.datamodule import GNSDataModule
from matgns.lit import method_class
from matgns.lit.checkpoints import AtomicCheckpointIO
from matgns.tasks.tracking import wandb_identity
from matgns.workflows import generation
from matgns.workflows.callbacks import TrainingTime, ValidateAtEnd
from matgns.workflows.training import Stages, dataset_lock, wandb_credentials, wandb_run_id

log = logging.getLogger("matgns")


def plain(node: Any, resolve: bool = True) -> Any:
    """A config node as plain containers (resolved unless ``resolve=False``), anything else as it is."""
    return OmegaConf.to_container(node, resolve=resolve) if OmegaConf.is_config(node) else node


# ----------------------------------------------------------------------------------------------- data
def build_datamodule(cfg: DictConfig, dataset_dir: Path, material_normalization=None, **overrides) -> GNSDataModule:
    """The GNSDataModule of a train / evaluate config (``loader``, ``window``, ``material_keys``, ``seed``).

    Training configs always have a ``window`` group (``config_checks`` refuses one without); evaluate, invert and
    analyze only roll out whole trajectories, have none and need none (``full`` is passed, unused)."""
    kwargs = OmegaConf.to_container(cfg.loader, resolve=True) if "loader" in cfg else {}
    kwargs |= {
        "window_kind": cfg.window.kind if "window" in cfg else "full",
        "window_bound": cfg.window.bound if "window" in cfg else None,
        "material_keys": list(cfg.get("material_keys", [])),
        "materials": plain(cfg.get("material")),
        "seed": int(cfg.get("seed", 0)),
    }
    pushforward = OmegaConf.select(cfg, "model.pushforward")
    if pushforward is not None and float(pushforward.probability) > 0:  # training samples carry the lead-in frames
        kwargs["lead_in"] = int(pushforward.steps)
    return GNSDataModule(dataset_dir, material_normalization=material_normalization, **(kwargs | overrides))


def generate_from_config(cfg: DictConfig, data: Any, out: Path, workers: int, batch_size: int, *,
                         shard: int | None = None, num_shards: int = 1, merge: bool = False) -> dict:  # fmt: skip
    """Generate the dataset of preset ``data`` with the solver ``cfg.mpm`` into ``out`` (resumable).

    With ``shard`` only that shard's trajectories are simulated into ``out/parts`` (returns {}); with ``merge``
    nothing is simulated: every part is verified, then the split files are assembled.
    """
    from matgns.mpm.warp_setup import init_warp  # Warp starts (and compiles) only when simulating

    data_dict, mpm = plain(data), plain(cfg.mpm)
    if merge:
        files = generation.merge_dataset(data_dict, mpm, out, batch_size=batch_size,
                                         num_shards=num_shards if num_shards > 1 else None)  # fmt: skip
        log.info("merged dataset %s: %s", data_dict["name"], {k: str(v) for k, v in files.items()})
        return files
    cache = Path(cfg.paths.cache_dir) / "warp"
    init_warp(cache)
    if shard is not None:
        written = generation.simulate_parts(data_dict, mpm, out, workers=workers, batch_size=batch_size,
                                            cache_dir=cache, progress=bool(cfg.progress), shard=shard,
                                            num_shards=num_shards)  # fmt: skip
        log.info("shard %d of %d of dataset %s done (%d trajectories simulated now) in %s; when every shard is "
                 "done: python generate.py <the same overrides> merge=true", shard, num_shards, data_dict["name"],
                 len(written), out / "parts")  # fmt: skip
        return {}
    files = generation.generate_dataset(data_dict, mpm, out, workers=workers, batch_size=batch_size,
                                        cache_dir=cache, progress=bool(cfg.progress))  # fmt: skip
    log.info("dataset %s: %s", data_dict["name"], {k: str(v) for k, v in files.items()})
    return files


def ensure_dataset(cfg: DictConfig, data: Any, dataset_dir: Path) -> None:
    """Generate ``data`` into ``dataset_dir`` when it is missing or its plan changed (unless forbidden)."""
    data_dict, mpm = plain(data), plain(cfg.mpm)
    if generation.dataset_is_current(data_dict, mpm, dataset_dir):
        return
    if not cfg.generate_if_missing:
        raise FileNotFoundError(f"dataset_dir={dataset_dir} is missing or outdated (generate_if_missing=false)")
    with dataset_lock(dataset_dir):
        if generation.dataset_is_current(data_dict, mpm, dataset_dir):  # another job generated it while we waited
            log.info("dataset %s was generated by another job meanwhile", dataset_dir)
            return
        log.info("dataset %s is missing or outdated: generating it first", dataset_dir)
        generate_from_config(cfg, data, dataset_dir, int(cfg.generation.workers), int(cfg.generation.batch_size))


# --------------------------------------------------------------------------------------------- method
def method_of(cfg: DictConfig):
    """The LightningModule class of ``cfg.model.method`` (what it trains and which inputs it needs)."""
    return method_class(str(cfg.model.get("method", "pretrain")))


def starts_from_checkpoint(cfg: DictConfig) -> bool:
    """Whether the run's network starts from ``model.pretrained``: always for the adaptation methods, and for a
    plain GNS (``model=gns``) when it is set, a warm start (its weights; a fresh optimiser and schedule, so
    ``scale.train.lr`` and the decay hold from step 0, which a resume by ``ckpt_path`` cannot change)."""
    cls = method_of(cfg)
    if cls.from_pretrained:
        return True
    return cls.stages == 1 and cfg.model.get("pretrained") not in (None, "", "null")


def material_keys(cfg: DictConfig) -> list[str]:
    """The material keys this run trains with (only the methods that see the material have any)."""
    return method_of(cfg).training_keys(list(cfg.material_keys or []))


def adaptation(cfg: DictConfig) -> dict:
    """The ``adaptation`` hyperparameters of the run's module (what is trained, FiLM's sizes)."""
    ablation = OmegaConf.to_container(cfg.ablation, resolve=True) if "ablation" in cfg else {}
    return method_of(cfg).adaptation_hparams(ablation, plain(cfg.model), list(cfg.material_keys or []))


def build_module(cfg: DictConfig, datamodule, keys: list[str]):
    """The LightningModule of ``cfg.model.method`` on the data module's metadata and material normalisation."""
    cls = method_of(cfg)
    meta = datamodule.metadata
    net = OmegaConf.to_container(cfg.model.net, resolve=True) | {
        "dim": int(meta["dim"]),
        "connectivity_radius": float(meta["default_connectivity_radius"]),
        "material_dim": cls.material_dim(keys),
    }
    norm = datamodule.material_normalization or {}
    for dataset in (datamodule.train_dataset, datamodule.val_dataset):
        if dataset is not None:
            dataset.check_particle_types(int(net.get("num_particle_types", 9)))
    module = cls(
        model=net, metadata=meta, optimizer=OmegaConf.to_container(cfg.model.optimizer, resolve=True),
        validation=OmegaConf.to_container(cfg.model.validation, resolve=True),
        material={"keys": keys, "normalization": {k: list(v) for k, v in norm.items()}},
        adaptation=adaptation(cfg), seed=int(cfg.get("seed", 0)),
        pushforward=OmegaConf.to_container(cfg.model.pushforward, resolve=True) if "pushforward" in cfg.model else None,
        mirror=float(cfg.model.get("mirror", 0.0)),
    )  # fmt: skip
    if cfg.model.get("compile", False):
        module.gns.compile_blocks()
        log.info("model.compile=true: every interaction block runs under torch.compile (the first step compiles, "
                 "~10 s)")
    return module


# --------------------------------------------------------------------------------------- speed mode
def native_bf16_cpu() -> bool:
    """Whether this CPU multiplies bfloat16 in hardware (AMX tiles or AVX-512 BF16). Without either, PyTorch
    emulates bfloat16 and autocast makes a cpu-scale training step ~11x slower (README "Training speed")."""
    try:
        return bool(torch.cpu._is_amx_tile_supported() or torch.cpu._is_avx512_bf16_supported())
    except AttributeError:  # an older torch without the probes: assume none
        return False


def trains_on_gpu(cfg: DictConfig) -> bool:
    accelerator = str((cfg.get("trainer") or {}).get("accelerator", "auto"))
    return accelerator in ("gpu", "cuda") or (accelerator == "auto" and torch.cuda.is_available())


def speed_mode(cfg: DictConfig) -> tuple[str, bool, str]:
    """(trainer.precision, model.compile, why) for ``scale.precision=auto`` / ``scale.compile=auto``: bfloat16
    autocast and compiled blocks on a CPU with native bfloat16 (the fastest mode measured there), float32 eager on
    any other CPU (bf16 emulated: 11x slower; compile: 1.15x slower) and on a GPU (not measured there: the reference
    numerics). Settings other than ``auto`` are kept as given."""
    precision, compiled = cfg.trainer.get("precision"), cfg.model.get("compile", False)
    if trains_on_gpu(cfg):
        fast, why = False, "training on a GPU (modes measured on CPUs only): the reference float32, eager"
    elif native_bf16_cpu():
        fast, why = True, "this CPU has native bfloat16 (AMX / AVX-512 BF16): bf16 autocast, compiled blocks"
    else:
        fast, why = False, ("this CPU has no native bfloat16 (no AMX, no AVX-512 BF16): float32, eager (bf16 "
                            "autocast is emulated here, ~11x slower)")  # fmt: skip
    if str(precision) == "auto":
        precision = "bf16-mixed" if fast else "32-true"
    if str(compiled) == "auto":
        compiled = fast
    return str(precision), bool(compiled), why


def resolve_speed_mode(cfg: DictConfig) -> None:
    """Replace ``auto`` in ``trainer.precision`` / ``model.compile`` by ``speed_mode``'s choice, and log it (the
    run's summary records the mode it trained in)."""
    if "auto" not in (str(cfg.trainer.get("precision")), str(cfg.model.get("compile"))):
        return
    precision, compiled, why = speed_mode(cfg)
    given = f"trainer.precision={cfg.trainer.get('precision')}, model.compile={cfg.model.get('compile')}"
    cfg.trainer.precision, cfg.model.compile = precision, compiled
    log.info("speed mode: %s -> trainer.precision=%s, model.compile=%s: %s (set scale.precision / scale.compile "
             "to choose)", given, precision, str(compiled).lower(), why)  # fmt: skip


# -------------------------------------------------------------------------------------------- trainer
def check_ddp_launch(cfg: DictConfig) -> None:
    """Refuse multi-process DDP inside a local Hydra multirun, before any work.

    Lightning starts the extra DDP ranks by rerunning this process's command line, which in a multirun is the
    whole sweep (every rank would start its own sweep). Under SLURM (hydra/launcher=slurm_gpu, one task per
    device) the ranks are the scheduler's tasks and nothing is rerun, so that is allowed.
    """
    trainer = cfg.get("trainer") or {}
    strategy, devices = str(trainer.get("strategy", "auto")), trainer.get("devices", 1)
    if "ddp" not in strategy or str(devices) == "1" or "SLURM_NTASKS" in os.environ:
        return
    from hydra.core.hydra_config import HydraConfig
    from hydra.types import RunMode

    if HydraConfig.initialized() and HydraConfig.get().mode == RunMode.MULTIRUN:
        raise ValueError(f"trainer.strategy={strategy} with trainer.devices={devices} inside a local multirun (-m): "
                         "Lightning would rerun the whole sweep on every rank. Run DDP jobs one at a time, or sweep "
                         "on SLURM with hydra/launcher=slurm_gpu (one task per device)")  # fmt: skip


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


def make_trainer(cfg: DictConfig, output_dir: Path, max_steps: int | None, extra_callbacks: list):
    """The configured Lightning trainer into ``output_dir`` (its loggers, callbacks, atomic checkpoints, a
    validation at the end of every fit); returns (trainer, loggers)."""
    from hydra.utils import instantiate

    resolve_speed_mode(cfg)
    offline_wandb(cfg, output_dir)
    loggers, callbacks = [], []
    for c in (cfg.get("logger") or {}).values():
        if c:
            kwargs = {"save_dir": str(output_dir)} if "save_dir" in c else {}
            if str(c.get("_target_", "")).endswith("WandbLogger"):
                kwargs |= wandb_identity(cfg, c)  # group (the study), name (the point), tags
                if not c.get("id"):
                    kwargs |= {"id": wandb_run_id(output_dir), "resume": "allow"}  # a resumed run continues
            loggers.append(instantiate(c, **kwargs))
    for c in (cfg.get("callbacks") or {}).values():
        if not c:
            continue
        where = {k: str(output_dir / Path(c[k]).name) for k in ("dirpath",) if c.get(k)}
        callbacks.append(instantiate(c, **where))
    if not loggers:  # Lightning refuses a learning-rate monitor without a logger
        callbacks = [c for c in callbacks if type(c).__name__ != "LearningRateMonitor"]
    overrides: dict[str, Any] = {"default_root_dir": str(output_dir)}
    if max_steps is not None:
        overrides["max_steps"] = int(max_steps)
    if not cfg.trainer.get("plugins"):  # checkpoints written atomically (matgns.lit.checkpoints)
        overrides["plugins"] = [AtomicCheckpointIO()]
    callbacks.append(ValidateAtEnd())  # every fit ends validated, so its metrics and best checkpoint exist
    callbacks.append(TrainingTime())  # the training time over resumes, in every checkpoint and summary
    trainer = instantiate(cfg.trainer, logger=loggers or False, callbacks=callbacks + extra_callbacks, **overrides)
    return trainer, loggers


def stages(cfg: DictConfig) -> Stages:
    """What the training workflows take from this config (``workflows.training.Stages``)."""
    return Stages(
        method=str(cfg.model.method),
        hparams=lambda: OmegaConf.to_container(cfg, resolve=True),
        make_trainer=lambda output_dir, max_steps, callbacks: make_trainer(cfg, output_dir, max_steps, callbacks),
        make_datamodule=lambda dataset_dir, norm=None, **overrides: build_datamodule(cfg, dataset_dir, norm,
                                                                                     **overrides),
        make_module=lambda datamodule, keys: build_module(cfg, datamodule, keys),
        ensure_dataset=lambda data, dataset_dir: ensure_dataset(cfg, data, dataset_dir),
    )  # fmt: skip
