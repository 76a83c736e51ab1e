"""Every way matgns finds, opens, resumes and writes a checkpoint (the one module that touches checkpoint files).

- find: ``find_checkpoint`` (``best`` / ``last`` of a task's newest run, a run folder, a file), ``find_spec``
  (``task:best``), ``newest_run`` (the baseline's run folder), ``resume_point`` (what a training run resumes);
- load, always with ``weights_only=True`` (tensors and plain containers: a foreign file cannot run code):
  ``load_checkpoint`` (the raw dict), ``read_hparams``, ``load_state``, ``load_module`` (the LightningModule of the
  method the checkpoint records), ``load_pretrained`` (a pretraining's network into another method's module);
- write: ``AtomicCheckpointIO``, whole or not at all.

Lightning's ``TorchCheckpointIO`` goes through fsspec, which stages the file in the *system* temp folder and moves
it into place: where that folder is on another file system (node-local /tmp on clusters) the move copies into
the final path itself, so a disk that fills or a job killed during the copy destroys the previous ``last.ckpt``
(tests/test_preflight.py shows it). Local paths here go through ``matgns.atomic.atomic_path`` instead: a temp file
next to the target, fsync, ``os.replace``. Remote URLs (``s3://``...) keep Lightning's path.
"""

from __future__ import annotations

import hashlib
import logging
import os
import pickle
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import torch
from lightning.fabric.plugins.io.torch_io import TorchCheckpointIO

from matgns.atomic import atomic_path
from matgns.lit.module import GNSModule, method_class

log = logging.getLogger("matgns")

LAST = "last.ckpt"
BEST = "best-*.ckpt"
# The pretrained cpu-scale GNS that ships with matgns (phi = 30 deg, c = 0.1 kPa; its card is the .md beside it):
# `model.pretrained=shipped`, and what `best` / `last` of the pretraining fall back to when there is no run.
SHIPPED = Path(__file__).resolve().parents[1] / "pretrained" / "gns_cpu_phi30.ckpt"
SHIPPED_KEYS = ("state_dict", "hyper_parameters", GNSModule.METHOD_KEY, "pytorch-lightning_version")


class UnsafeCheckpointError(ValueError):
    """A checkpoint that holds pickled Python objects beyond tensors and plain containers (refused unopened)."""


# ------------------------------------------------------------------------------------------------------ find
def _unset(spec: Any) -> bool:
    return spec in (None, "", "null")


def shipped_checkpoint() -> str:
    """The shipped pretrained model's file (``SHIPPED``); FileNotFoundError if this installation lacks it."""
    if not SHIPPED.is_file():
        raise FileNotFoundError(f"the shipped pretrained model {SHIPPED} is missing from this installation")
    return str(SHIPPED)


def find_checkpoint(spec: str | None, log_dir: str | Path, task: str = "train",
                    shipped_fallback: bool = False) -> str | None:  # fmt: skip
    """``last`` / ``best``: the newest ``checkpoints/last.ckpt`` / ``best-*.ckpt`` among the runs of ``task`` under
    ``log_dir``; a run folder: its best checkpoint (else its last); a file: itself; ``shipped``: the pretrained
    model that ships with matgns; None / ``null``: None. ``shipped_fallback`` (where a pretrained model is wanted:
    ``model.pretrained``, ``analysis.pretrained``): ``last`` / ``best`` without a run gives the shipped model, with
    a log line saying so."""
    if _unset(spec):
        return None
    spec = str(spec)
    if spec == "shipped":
        return shipped_checkpoint()
    if spec in ("last", "best"):
        root = Path(log_dir, task)
        pattern = LAST if spec == "last" else BEST
        runs = sorted(root.glob(f"**/checkpoints/{pattern}"), key=os.path.getmtime)
        if not runs and shipped_fallback and SHIPPED.is_file():
            log.info("no %s under %s (no %s run of your own): using the shipped pretrained model %s "
                     "(model.pretrained=shipped; its card: %s)", pattern, root, task, SHIPPED,
                     SHIPPED.with_suffix(".md"))  # fmt: skip
            return str(SHIPPED)
        if not runs:
            raise FileNotFoundError(f"ckpt_path={spec}: no {pattern} under {root}; train first or give a path")
        return str(runs[-1])
    path = Path(spec)
    if path.is_dir():  # a run folder: its best checkpoint, else its last
        found = sorted(path.glob(f"**/{BEST}"), key=os.path.getmtime) or sorted(path.glob(f"**/{LAST}"),
                                                                               key=os.path.getmtime)  # fmt: skip
        if not found:
            raise FileNotFoundError(f"{spec} is a folder without best-*.ckpt or last.ckpt")
        return str(found[-1])
    if not path.exists():
        raise FileNotFoundError(f"ckpt_path={spec} does not exist")
    return spec


def find_spec(spec: str, log_dir: str | Path) -> str:
    """``task:best`` / ``task:last`` (the newest run of that method), a run folder or a checkpoint file."""
    if ":" in spec and not Path(spec).exists():
        task, which = spec.split(":", 1)
        return str(find_checkpoint(which, log_dir, task))
    return str(find_checkpoint(spec, log_dir))


def newest_run(root: str | Path, pattern: str) -> Path | None:
    """The newest file matching ``pattern`` under ``root`` (None without one)."""
    found = sorted(Path(root).glob(pattern), key=lambda p: p.stat().st_mtime)
    return found[-1] if found else None


def stage_checkpoint(stage_dir: str | Path) -> str | None:
    """A run (or stage) folder's own ``checkpoints/last.ckpt``, if it has one."""
    last = Path(stage_dir) / "checkpoints" / LAST
    return str(last) if last.is_file() else None


def resume_point(ckpt_path: str | None, run_dir: Path | None, log_dir: str | Path, task: str,
                 auto_resume: bool = True) -> tuple[str, str] | None:  # fmt: skip
    """(what chose it, checkpoint) a training run resumes: ``ckpt_path`` if given; else, with ``auto_resume``,
    ``run_dir``'s own ``checkpoints/last.ckpt`` (a rerun in the same ``hydra.run.dir``, or a sweep job retried in
    its folder, continues where it was killed). Its own last checkpoint with ``auto_resume=false`` is an error."""
    given = find_checkpoint(ckpt_path, log_dir, task)
    if given is not None:
        return "ckpt_path", given
    own = stage_checkpoint(run_dir) if run_dir is not None else None
    if own is None:
        return None
    if not auto_resume:
        raise FileExistsError(f"{run_dir} already holds {own} and auto_resume=false: resume it with "
                              "ckpt_path=last (or auto_resume=true), or choose another hydra.run.dir")  # fmt: skip
    return "auto_resume (this run folder's checkpoints/last.ckpt)", own


# ------------------------------------------------------------------------------------------------------ load
def file_sha256(path: str | Path) -> str:
    """The sha256 of a checkpoint file: what a run records of the weights it started from or used (provenance)."""
    digest = hashlib.sha256()
    with open(path, "rb") as f:
        for chunk in iter(lambda: f.read(1 << 20), b""):
            digest.update(chunk)
    return digest.hexdigest()


def parent_record(path: str | Path) -> dict[str, str]:
    """What an adapted run records of its pretrained weights: their path and sha256."""
    return {"path": str(Path(path).resolve()), "sha256": file_sha256(path)}


def load_checkpoint(path: str | Path) -> dict[str, Any]:
    """A checkpoint's contents, unpickled with ``weights_only=True``: tensors and plain containers only, so a
    foreign file cannot run code while it loads (our checkpoints hold nothing else)."""
    try:
        checkpoint = torch.load(path, map_location="cpu", weights_only=True)
    except pickle.UnpicklingError as err:
        detail = next((line.strip() for line in str(err).splitlines() if "GLOBAL" in line), str(err).splitlines()[0])
        raise UnsafeCheckpointError(
            f"checkpoint {path} holds pickled Python objects that are not tensors or plain containers ({detail}); "
            f"refused: unpickling them could run arbitrary code. Only if you trust its origin, load it yourself with "
            f"torch.load(path, weights_only=False) and re-save the state_dict and hyper_parameters"
        ) from err
    except RuntimeError as err:  # not a torch zip file (truncated, or something else)
        raise ValueError(f"checkpoint {path} is not a readable torch checkpoint (truncated or another format): "
                         f"{err}") from err  # fmt: skip
    if not isinstance(checkpoint, dict) or "state_dict" not in checkpoint:
        raise ValueError(f"checkpoint {path} is not a Lightning checkpoint (no state_dict)")
    return checkpoint


def read_hparams(path: str | Path) -> dict[str, Any]:
    """A matgns checkpoint's hyperparameters (``model`` and ``metadata`` at least); ValueError otherwise."""
    hparams = load_checkpoint(path).get("hyper_parameters") or {}
    if not isinstance(hparams.get("model"), Mapping) or not isinstance(hparams.get("metadata"), Mapping):
        raise ValueError(f"checkpoint {path} holds no GNS hyperparameters (hyper_parameters.model / metadata): "
                         f"not a matgns checkpoint")  # fmt: skip
    return hparams


def load_state(path: str | Path) -> dict[str, torch.Tensor]:
    """The network parameters of a Lightning checkpoint (weights only: nothing executable is unpickled)."""
    return load_checkpoint(path)["state_dict"]


def load_module(path: str | Path, map_location: str = "cpu"):
    """The LightningModule of a checkpoint, with ``weights_only=True`` (the one way matgns opens a checkpoint to
    use it: evaluate, analyze, invert); a checkpoint with other pickled objects is refused with its path."""
    checkpoint = load_checkpoint(path)  # the clear refusal, before Lightning's own load
    return method_class(recorded_method(checkpoint)).load_from_checkpoint(str(path), map_location=map_location,
                                                                          weights_only=True)  # fmt: skip


def recorded_method(checkpoint: Mapping[str, Any]) -> str:
    """The method a checkpoint was trained with: its own record (``GNSModule.METHOD_KEY``), else (older files)
    its ``adaptation`` hyperparameters, else ``pretrain``."""
    if checkpoint.get(GNSModule.METHOD_KEY):
        return str(checkpoint[GNSModule.METHOD_KEY])
    adaptation = (checkpoint.get("hyper_parameters") or {}).get("adaptation") or {}
    return str(adaptation.get("method", "pretrain"))


def _network_weights(checkpoint: str | Path) -> dict[str, torch.Tensor]:
    """The GNS network's weights of a checkpoint (the LightningModule's ``gns.`` entries, prefix removed)."""
    return {k.removeprefix("gns."): v for k, v in load_state(checkpoint).items() if k.startswith("gns.")}


def load_pretrained(module, checkpoint: str | Path) -> None:
    """Copy a pretraining checkpoint's network into ``module`` (FiLM's conditioner keeps its identity init)."""
    weights = _network_weights(checkpoint)
    try:
        missing, unexpected = module.gns.load_state_dict(weights, strict=False)
    except RuntimeError as err:  # shape mismatches
        raise ValueError(f"pretrained={checkpoint} does not match this architecture: {err}") from err
    if unexpected or any(not k.startswith("film.") for k in missing):
        raise ValueError(f"pretrained={checkpoint} does not match this architecture: missing {missing[:5]}, "
                         f"unexpected {unexpected[:5]} (same model sizes and dataset dimensions are required)")


def load_pretrained_adding_material_input(module, checkpoint: str | Path) -> None:
    """Copy a pretraining checkpoint (no material input) into a network that appends the material to every
    node's input (``model=baseline``), with zero weight on the material columns of the node encoder's layer 1.

    The result predicts exactly what the pretrained model predicts, whatever the material: what a stage 1 trained
    to convergence on the one pretraining material may be (there the material input is a constant, which a bias
    absorbs), without training it again (``model.stage1.pretrained``; README "Adapting to new materials").
    """
    weights = _network_weights(checkpoint)
    key = "node_encoder.linears.0.weight"
    ours = module.gns.state_dict()[key]
    theirs = weights.get(key)
    added = int(module.gns.config.material_dim)
    if theirs is None or theirs.shape[0] != ours.shape[0] or theirs.shape[1] + added != ours.shape[1]:
        got = None if theirs is None else tuple(theirs.shape)
        raise ValueError(f"pretrained={checkpoint}: node encoder layer 1 of shape {got} does not widen by the "
                         f"{added} material input(s) to this network's {tuple(ours.shape)} (a checkpoint without "
                         f"a material input, of the same model sizes and dataset dimensions, is required)")  # fmt: skip
    weights[key] = torch.cat([theirs, theirs.new_zeros(theirs.shape[0], added)], dim=1)
    try:
        module.gns.load_state_dict(weights, strict=True)
    except RuntimeError as err:  # missing, unexpected or misshapen weights
        raise ValueError(f"pretrained={checkpoint} does not match this architecture: {err}") from err


# ----------------------------------------------------------------------------------------------------- write
def write_shipped(source: str | Path, target: str | Path, card: Mapping[str, Any]) -> Path:
    """A training checkpoint reduced to what a pretrained model is (``SHIPPED_KEYS``: weights, the normalisation
    statistics in the hyperparameters, the method) plus its ``card``: no optimizer or loop state, a few MB,
    loadable with ``torch.load(weights_only=True)`` and by every task like any checkpoint."""
    checkpoint = load_checkpoint(source)
    shipped = {key: checkpoint[key] for key in SHIPPED_KEYS if key in checkpoint}
    shipped["state_dict"] = {k: v.detach().clone().contiguous() for k, v in shipped["state_dict"].items()}
    shipped["matgns_card"] = dict(card)
    with atomic_path(target) as tmp:
        torch.save(shipped, tmp)
    return Path(target)


class AtomicCheckpointIO(TorchCheckpointIO):
    """``TorchCheckpointIO`` whose local saves replace the old file only once the new one is complete."""

    def save_checkpoint(self, checkpoint: dict[str, Any], path: Any, storage_options: Any | None = None) -> None:
        if "://" in str(path) or storage_options is not None:
            return super().save_checkpoint(checkpoint, path, storage_options)
        with atomic_path(path) as tmp:
            torch.save(checkpoint, tmp)
