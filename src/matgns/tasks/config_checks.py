"""Start-up validation of a composed config: every bad value fails before any dataset is generated, any file is
written or any step is trained, with the config key, the value and what is allowed.

The checks reuse the objects that own the rules (``MohrCoulomb``, ``SolverConfig``, ``plan_dataset``,
``GNSConfig``, each method class's ``trained_parts``, ``check_window``, ``check_invert_settings``): they are
built here from the config, cheaply (no simulation, no dataset read beyond ``metadata.json``), and their messages
get the config key path. Checkpoints named by the config are opened with ``weights_only=True`` and their
hyperparameters compared with what this run would build, so an architecture or dataset mismatch names the
checkpoint, the keys and both values instead of failing inside ``load_state_dict`` later.
"""

from __future__ import annotations

import json
import logging
import math
import os
import re
import shutil
from collections.abc import Callable, Iterable, Mapping, Sequence
from dataclasses import asdict
from pathlib import Path
from typing import Any

from omegaconf import DictConfig, OmegaConf
from omegaconf.errors import OmegaConfBaseException

from matgns.data.samples import MATERIAL_FEATURES, check_window
from matgns.data.selection import _as_material_ids, material_id, vary_keys
from matgns.data.trajectory import MATERIAL_KEYS
from matgns.lit import METHODS, method_class
from matgns.lit.checkpoints import find_checkpoint, read_hparams, resume_point
from matgns.models.gns import GNSConfig
from matgns.mpm.material import MohrCoulomb
from matgns.objectives import OBJECTIVES
from matgns.runtime import ALLOCATOR_MODES
from matgns.tasks.builders import plain, speed_mode, starts_from_checkpoint, trains_on_gpu
from matgns.workflows import inverse
from matgns.workflows.generation import check_sharding, dataset_is_current, plan_dataset, solver_config
from matgns.workflows.training import machine_name

log = logging.getLogger("matgns")

TASKS = ("generate", "train", "evaluate", "analyze", "invert")
PRECISIONS = ("32", "bf16")  # evaluate.py: float32, or bfloat16 autocast around the rollouts
ANALYSES = ("sensitivity", "collect", "materials", "film_pca", "timing")
SPLITS = ("train", "valid", "test")
# GNSConfig fields that change the network's parameter shapes (a checkpoint must agree on all of them).
SHAPE_KEYS = ("dim", "latent_dim", "hidden_dim", "mlp_hidden_layers", "num_message_passing", "num_particle_types",
              "type_embedding_dim", "material_dim", "input_sequence_length")  # fmt: skip
# What layer-restricted fine-tuning reads from ``ablation`` (models.adaptation); only model=finetune uses them.
ABLATION_KEYS = ("layers", "blocks", "encoder", "decoder")
# Lightning objects the config may instantiate through Hydra's ``_target_`` (the only config strings imported).
TARGET_BASES = {"trainer": "lightning.pytorch.Trainer", "callbacks": "lightning.pytorch.Callback",
                "logger": "lightning.pytorch.loggers.Logger"}  # fmt: skip


class ConfigError(ValueError):
    """A config value that cannot work; the message names the key, the value and what is allowed."""


def validate_config(cfg: DictConfig, task: str) -> None:
    """Check ``cfg`` (a composed ``conf/<task>.yaml``) for ``task`` before any work; raises ``ConfigError``."""
    checks: dict[str, Callable[[DictConfig], None]] = {"generate": _generate, "train": _train,
                                                        "evaluate": _evaluate, "analyze": _analyze,
                                                        "invert": _invert}  # fmt: skip
    if task not in checks:
        raise ValueError(f"task={task!r}; allowed: {', '.join(TASKS)}")
    _runtime(cfg)
    checks[task](cfg)


def _runtime(cfg: DictConfig) -> None:
    allocator = (cfg.get("runtime") or {}).get("allocator", "system")
    if str(allocator) not in ALLOCATOR_MODES:
        raise ConfigError(f"runtime.allocator={allocator!r}; allowed: {', '.join(ALLOCATOR_MODES)} (matgns.runtime)")


# ------------------------------------------------------------------------------------------------ small helpers


def _origin(cfg: DictConfig, key: str) -> str:
    """`` (from other.key)`` when ``key`` interpolates another key (what the user would override), else ''."""
    parent, _, leaf = key.rpartition(".")
    node = OmegaConf.select(cfg, parent) if parent else cfg
    raw = OmegaConf.to_container(node, resolve=False).get(leaf) if OmegaConf.is_dict(node) else None
    ref = re.fullmatch(r"\$\{([\w.]+)\}", str(raw))
    return f" (from {ref.group(1)})" if ref else ""


def check_key(cfg: DictConfig, key: str, ok: Callable[[float], bool], allowed: str, *, integer: bool = False,
              none_ok: bool = False) -> None:  # fmt: skip
    """``check_number`` of the config value at ``key``, naming the key it interpolates if any."""
    check_number(key, OmegaConf.select(cfg, key), ok, allowed, integer=integer, none_ok=none_ok,
                 origin=_origin(cfg, key))  # fmt: skip


def check_number(key: str, value: Any, ok: Callable[[float], bool], allowed: str, *, integer: bool = False,
                 none_ok: bool = False, origin: str = "") -> None:  # fmt: skip
    """``key=value`` must be a finite number (an integer with ``integer``) for which ``ok`` holds."""
    if value is None and none_ok:
        return
    try:
        if isinstance(value, bool) or value is None:
            raise TypeError
        number = float(value)
        if integer and number != int(number):
            raise TypeError
    except (TypeError, ValueError, OverflowError):
        kind = "an integer" if integer else "a number"
        raise ConfigError(f"{key}={value!r}{origin} is not {kind}; allowed: {allowed}") from None
    if not math.isfinite(number) or not ok(number):
        raise ConfigError(f"{key}={value!r}{origin} is outside the allowed range {allowed}")


def _rekey(err: Exception, old: str, new: str) -> ConfigError:
    """``err`` as a ConfigError whose leading key ``old...`` reads ``new...`` (the config path)."""
    text = str(err)
    return ConfigError(new + text[len(old) :] if text.startswith(old) else f"{new.rstrip('.')}: {text}")


def _load_hparams(path: str, key: str) -> dict:
    try:
        return read_hparams(path)
    except ValueError as err:  # refused (pickled objects), unreadable or not ours: the message names the file
        raise ConfigError(f"{key}: {err}") from err


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, (list, tuple)) and isinstance(b, (list, tuple)):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    if isinstance(a, (int, float)) and isinstance(b, (int, float)) and not isinstance(a, bool):
        return math.isclose(float(a), float(b), rel_tol=1e-9, abs_tol=1e-12)
    return a == b


def _require_match(what: str, path: str, pairs: Iterable[tuple[str, Any, Any]], allowed: str) -> None:
    """``pairs``: (config key, this run's value, the checkpoint's value); any difference is one error."""
    bad = [(key, ours, theirs) for key, ours, theirs in pairs if not _same(ours, theirs)]
    if bad:
        diffs = "; ".join(f"{key} = {ours!r} here, {theirs!r} in the checkpoint" for key, ours, theirs in bad)
        raise ConfigError(f"{what}={path} does not fit this config: {diffs}. Allowed: {allowed}")


def _resolve_ckpt(spec: Any, cfg: DictConfig, task: str, key: str, shipped_fallback: bool = False) -> str | None:
    try:
        return find_checkpoint(None if spec is None else str(spec), cfg.paths.log_dir, task, shipped_fallback)
    except FileNotFoundError as err:
        raise FileNotFoundError(f"{key}: {err}") from err


# -------------------------------------------------------------------------------------------- data and solver


def _material_error(err: ValueError) -> str | None:
    found = re.match(r"material\.(\w+)=", str(err))
    return found.group(1) if found else None


def _check_named_materials(data: Mapping, raw: Mapping, mpm: Mapping, prefix: str) -> None:
    """Every material the preset names, built as ``plan_dataset`` builds it, so that ``MohrCoulomb``'s own
    check names the config key the bad value came from (``mpm.material.*``, ``data.material.*``, a split's
    ``values`` or the list they interpolate). Malformed presets are left to ``plan_dataset``."""
    base = dict(mpm.get("material") or {})
    local = dict(data.get("material") or {})
    vary = data.get("vary")
    if not isinstance(vary, (str, list, tuple, type(None))):
        return
    keys = vary_keys(vary)
    if set(base) - set(MATERIAL_KEYS) or set(local) - set(MATERIAL_KEYS) or set(keys) - set(MATERIAL_KEYS):
        return
    try:
        MohrCoulomb(**base)
    except ValueError as err:
        raise ConfigError(f"mpm.{err}") from err
    try:
        MohrCoulomb(**(base | local))
    except ValueError as err:
        raise ConfigError(f"{prefix + '.' if _material_error(err) in local else 'mpm.'}{err}") from err
    candidates: list[tuple[str, Any]] = [(f"{prefix}.{name}", data.get(name))
                                         for name in ("source", "interpolated", "extrapolated")]  # fmt: skip
    for split, entry in (data.get("splits") or {}).items():
        if not isinstance(entry, Mapping):
            continue
        where = f"{prefix}.splits.{split}.values"
        ref = re.fullmatch(r"\$\{([\w.]+)\}", str((raw.get("splits") or {}).get(split, {}).get("values")))
        candidates.append((f"{ref.group(1)} (via {where})" if ref else where, entry.get("values")))
    for where, values in candidates:
        for value in values or []:
            point = tuple(value) if isinstance(value, (list, tuple)) else (value,)
            if len(point) != len(keys):
                continue
            try:
                props = base | local | {k: float(v) for k, v in zip(keys, point)}
            except (TypeError, ValueError):
                raise ConfigError(f"{where}: {value!r} is not a number; allowed: values of {list(keys)}") from None
            try:
                MohrCoulomb(**props)
            except ValueError as err:
                raise ConfigError(f"{where} holds {value!r}: {err} (data preset {data.get('name')!r})") from err


def check_data(data_node: DictConfig, mpm_node: DictConfig, prefix: str = "data") -> list:
    """The preset's plan (``plan_dataset``): materials, scenes, solver settings and the CFL limit of every
    material it would simulate. Returns the trajectory specs."""
    data, raw, mpm = plain(data_node), plain(data_node, resolve=False), plain(mpm_node)
    check_number("mpm.particles_per_cell", mpm.get("particles_per_cell"), lambda v: v >= 1, ">= 1 (points per cell "
                 "side)", integer=True)  # fmt: skip
    check_number(f"{prefix}.connectivity_radius", data.get("connectivity_radius", 0.025), lambda v: v > 0, "> 0 m")
    try:
        config = solver_config(mpm)
    except (TypeError, ValueError) as err:
        raise _rekey(err, "mpm.", "mpm.") from err
    _check_named_materials(data, raw, mpm, prefix)
    try:
        specs = plan_dataset(data, mpm)
    except (TypeError, ValueError, KeyError) as err:
        text = str(err)
        found = re.search(r"scene\.(\w+)=", text)
        if found:  # a drawn column: its size and position come from the preset's geometry, its grid from mpm
            field = found.group(1)
            key = f"mpm.{field}" if field in ("cell_size", "particles_per_cell") else f"{prefix}.geometry.{field}"
            raise ConfigError(f"{key}: {text}") from err
        if text.startswith("data."):
            raise ConfigError(prefix + text[4:]) from err
        raise ConfigError(f"{prefix} (preset {data.get('name')!r}): {text}") from err
    if not specs:
        raise ConfigError(f"{prefix}.splits: every per_value is 0; allowed: at least one trajectory")
    try:
        config.time_step(list({s.material: None for s in specs}))
    except ValueError as err:
        allowed = "" if "allowed:" in str(err) else "; allowed: mpm.dt <= the limit, or mpm.dt=null (courant * limit)"
        raise ConfigError(f"{err}{allowed}") from err
    return specs


def _dataset_metadata(dataset_dir: Path) -> dict | None:
    path = dataset_dir / "metadata.json"
    if not path.is_file():
        return None
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError) as err:
        raise ConfigError(f"dataset_dir={dataset_dir}: {path} is not readable JSON ({err})") from err


def _expected_facts(cfg: DictConfig, data_node: DictConfig, dataset_dir: Path) -> dict:
    """dim, bounds and connectivity radius of the dataset a training run will use: a foreign dataset's
    ``metadata.json`` (never regenerated), else what generation writes for this preset."""
    meta = _dataset_metadata(dataset_dir)
    if meta is not None and meta.get("plan_sha256") is None:
        return {"dim": int(meta["dim"]), "bounds": meta["bounds"], "radius": float(meta["default_connectivity_radius"]),
                "where": f"{dataset_dir}/metadata.json"}  # fmt: skip
    domain = [float(d) for d in cfg.mpm.domain]
    return {"dim": 2, "bounds": [[0.0, domain[0]], [0.0, domain[1]]], "radius": float(data_node.connectivity_radius),
            "where": "data.connectivity_radius / mpm.domain"}  # fmt: skip


def _plan_is_dataset(cfg: DictConfig, dataset_dir: Path, regenerated: bool = False) -> bool:
    """True when the preset's plan tells which materials the dataset holds: the dataset on disk is exactly that
    plan, or (``regenerated``: training) it is missing or ours and will be (re)generated from it; a foreign
    (imported) dataset is never regenerated, so only the data module can tell."""
    meta = _dataset_metadata(dataset_dir)
    if meta is None:
        return regenerated
    if meta.get("plan_sha256") is None:
        return False
    return regenerated or dataset_is_current(plain(cfg.data), plain(cfg.mpm), dataset_dir)


def check_material_selection(selection: Any, specs: Sequence, vary: Any, splits: Sequence[str], name: str) -> None:
    """``material=`` must name values the preset has in each of ``splits`` (the data module filters them all)."""
    if selection is None:
        return
    try:
        wanted = _as_material_ids(plain(selection), vary)
    except (TypeError, ValueError) as err:
        raise ConfigError(f"material={plain(selection)!r}: {err}") from err
    for split in splits:
        held = sorted({material_id(asdict(s.material), vary) for s in specs if s.split == split})
        missing = sorted(wanted - set(held))
        if missing:
            allowed = [v[0] if len(v) == 1 else list(v) for v in held]
            missing = [v[0] if len(v) == 1 else list(v) for v in missing]
            raise ConfigError(f"material={plain(selection)!r}: {missing} not in split {split} of data preset "
                              f"{name!r}; allowed: {allowed}")  # fmt: skip


# ------------------------------------------------------------------------------------------------------ model


def build_net_config(cfg: DictConfig, facts: Mapping, material_dim: int):
    """The GNSConfig ``builders.build_module`` will build (its own checks, with ``model.net.*`` keys)."""
    net = plain(cfg.model.net) | {"dim": facts["dim"], "connectivity_radius": facts["radius"],
                                   "material_dim": material_dim}  # fmt: skip
    try:
        return GNSConfig.from_dict(net)
    except ValueError as err:
        if str(err).startswith("unknown model key"):
            raise ConfigError(f"model.net: {err}") from err
        found = re.match(r"model\.(\w+)=", str(err))
        origin = _origin(cfg, f"model.net.{found.group(1)}") if found and found.group(1) in cfg.model.net else ""
        raise ConfigError(f"{_rekey(err, 'model.', 'model.net.')}{origin}") from err
    except TypeError as err:
        raise ConfigError(f"model.net: {err}") from err


def _trained_parts(cls, adaptation: Mapping, num_blocks: int, renames: Mapping[str, str], hint: str = "") -> dict:
    """``cls.trained_parts`` with its error as a ConfigError naming the config path (``renames``: its prefixes)."""
    try:
        return cls.trained_parts(adaptation, num_blocks)
    except (TypeError, ValueError) as err:
        text = str(err)
        old = next((o for o in renames if text.startswith(o)), None)
        error = _rekey(err, old, renames[old]) if old else ConfigError(text)
        raise ConfigError(f"{error}{hint if 'blocks=' in text and old == 'film' else ''}") from err


def _check_targets(cfg: DictConfig) -> None:
    """``_target_`` strings are the only config values turned into code (Hydra imports and calls them): the
    trainer, callbacks and loggers must name Lightning's classes (or subclasses), never a function."""
    from hydra.utils import get_class

    for group, base_path in TARGET_BASES.items():
        node = cfg.get(group)
        if not node:
            continue
        items = [(group, node)] if "_target_" in node else [(f"{group}.{k}", v) for k, v in node.items()]
        base = get_class(base_path)
        for key, item in items:
            if not OmegaConf.is_config(item) or "_target_" not in item:
                continue
            target = str(item._target_)
            try:
                cls = get_class(target)
            except Exception as err:  # noqa: BLE001 (Hydra raises several kinds for a bad path)
                raise ConfigError(f"{key}._target_={target!r} is not an importable class ({err}); allowed: a "
                                  f"subclass of {base_path}") from err  # fmt: skip
            if not issubclass(cls, base):
                raise ConfigError(f"{key}._target_={target!r} is not a {base_path}; allowed: a subclass of it")
            for inner, value in _nested_targets(item, key):  # e.g. trainer.strategy: Hydra instantiates it too
                try:
                    get_class(value)
                except Exception as err:  # noqa: BLE001
                    raise ConfigError(f"{inner}._target_={value!r} is not an importable class ({err}); allowed: a "
                                      f"class (Lightning's strategies, plugins, profilers ...)") from err  # fmt: skip


def _nested_targets(node: DictConfig, key: str) -> list[tuple[str, str]]:
    """(key, ``_target_``) of every config node below ``node`` that Hydra's recursive instantiation would call."""
    found = []
    for name, value in node.items():
        if OmegaConf.is_dict(value):
            if "_target_" in value:
                found.append((f"{key}.{name}", str(value._target_)))
            found += _nested_targets(value, f"{key}.{name}")
    return found


# ------------------------------------------------------------------------------------------------------ tasks


def _generate(cfg: DictConfig) -> None:

    try:  # generation's own sharding rules, with their messages
        check_sharding(cfg.get("shard"), cfg.get("num_shards", 1), cfg.get("merge", False))
    except ValueError as err:
        raise ConfigError(str(err)) from err
    check_key(cfg, "workers", lambda v: v >= 1, ">= 1 processes", integer=True)
    check_key(cfg, "batch_size", lambda v: v >= 1, ">= 1 scenes per solver launch", integer=True)
    check_key(cfg, "render_count", lambda v: v >= 0, ">= 0", integer=True)
    check_data(cfg.data, cfg.mpm)


CXX_COMPILERS = ("c++", "g++", "clang++")


def check_compile(cfg: DictConfig) -> None:
    """``model.compile`` is a boolean, and when true a C++ compiler exists: Inductor builds its CPU kernels (and
    Triton its launchers) with one, and without it the run would fail at its first step, not at start-up."""
    value = cfg.model.get("compile", False)
    origin = _origin(cfg, "model.compile")
    if not isinstance(value, bool) and value != "auto":
        raise ConfigError(f"model.compile={value!r}{origin}; allowed: true, false or auto (compiled where the CPU "
                          f"has native bfloat16, tasks/builders.speed_mode)")  # fmt: skip
    if value == "auto":
        value = speed_mode(cfg)[1]
    if value and not (os.environ.get("CXX") or any(shutil.which(c) for c in CXX_COMPILERS)):
        raise ConfigError(f"model.compile=true{origin} needs a C++ compiler for torch.compile, and none of "
                          f"{', '.join(CXX_COMPILERS)} is on PATH (nor $CXX): install one, or train eager with "
                          "scale.compile=false (about 1.2x slower at cpu scale; README 'Training speed')")  # fmt: skip


def _train_scalars(cfg: DictConfig, method: str) -> None:

    if method not in METHODS:
        raise ConfigError(f"model.method={method!r}; allowed: {', '.join(METHODS)}")
    positive_int = (lambda v: v >= 1, ">= 1")
    check_key(cfg, "model.max_steps", *positive_int, integer=True)
    check_key(cfg, "trainer.max_steps", *positive_int, integer=True)
    check_key(cfg, "model.epochs", lambda v: v > 0, "> 0 passes over the training samples (or null: model.max_steps)",
              none_ok=True)  # fmt: skip
    check_key(cfg, "trainer.val_check_interval", lambda v: v > 0, "> 0 (steps, or a fraction of an epoch)",
              none_ok=True)  # fmt: skip
    check_key(cfg, "loader.batch_size", *positive_int, integer=True)
    check_key(cfg, "loader.rollout_batch_size", *positive_int, integer=True)
    check_key(cfg, "loader.num_workers", lambda v: v >= 0, ">= 0", integer=True, none_ok=True)
    check_key(cfg, "loader.n_per_material", *positive_int, integer=True, none_ok=True)
    check_key(cfg, "model.optimizer.lr", lambda v: v > 0, "> 0")
    if OmegaConf.select(cfg, "model.pushforward") is not None:
        check_key(cfg, "model.pushforward.probability", lambda v: 0 <= v <= 1, "[0, 1] (share of the steps)")
        check_key(cfg, "model.pushforward.steps", lambda v: v >= 1, ">= 1 frames rolled without gradient",
                  integer=True)  # fmt: skip
    if OmegaConf.select(cfg, "model.mirror") is not None:
        check_key(cfg, "model.mirror", lambda v: 0 <= v <= 1, "[0, 1] (share of the training samples reflected)")
    check_key(cfg, "model.optimizer.decay_steps", lambda v: v > 0, "> 0 steps")
    check_key(cfg, "model.optimizer.lr_min", lambda v: v >= 0, ">= 0")
    lr = float(OmegaConf.select(cfg, "model.optimizer.lr"))
    check_key(cfg, "model.optimizer.lr_min", lambda v: v <= lr,
              f"[0, model.optimizer.lr={lr:g}]: the schedule never goes below lr_min, so a larger floor would "
              f"silently replace the learning rate")  # fmt: skip
    check_key(cfg, "model.validation.rollout_steps", *positive_int, integer=True)
    check_key(cfg, "model.validation.one_step_frames", *positive_int, integer=True)
    check_key(cfg, "final_check_steps", lambda v: v >= 0, ">= 0 (0: no check)", integer=True)
    if not isinstance(cfg.get("final_check_required", True), bool):
        raise ConfigError(f"final_check_required={cfg.final_check_required!r}; allowed: true (a failed final check "
                          f"fails the run) or false (only recorded and warned)")  # fmt: skip
    check_compile(cfg)
    check_key(cfg, "generation.workers", *positive_int, integer=True)
    check_key(cfg, "generation.batch_size", *positive_int, integer=True)
    check_key(cfg, "seed", lambda v: 0 <= v < 2**32, "0..4294967295", integer=True)
    if not OmegaConf.is_dict(cfg.get("window")):
        raise ConfigError(f"window={plain(cfg.get('window'))!r}: training needs a window group (which frames give "
                          f"one-step samples); allowed: window=full or window=early")  # fmt: skip
    try:
        check_window(str(cfg.window.kind), cfg.window.get("bound"))
    except ValueError as err:
        raise ConfigError(str(err)) from err
    _check_ablation(cfg, METHODS[method])
    for key in cfg.material_keys or []:
        if key not in MATERIAL_FEATURES:
            raise ConfigError(f"material_keys: {key!r} is not a material feature; allowed: "
                              f"{', '.join(MATERIAL_FEATURES)}")  # fmt: skip
    cls = METHODS[method]
    if cls.sees_material and not list(cfg.material_keys or []):
        raise ConfigError(f"model={method} needs material_keys=[...] (from the data preset: data=friction, "
                          f"data=cohesion or data=friction_cohesion; data={cfg.data.name} varies none)")  # fmt: skip
    if cls.stages > 1 and cfg.model.get("epochs") is not None:
        raise ConfigError(f"model.epochs={cfg.model.epochs} with model={method}: its stages take step budgets "
                          "(model.max_steps, model.stage1.max_steps); allowed: model.epochs=null")  # fmt: skip
    if cls.stages > 1:  # a staged run (the baseline): its stages' budgets; it resumes only as a whole run
        check_key(cfg, "model.stage1.max_steps", *positive_int, integer=True)
        check_key(cfg, "model.stage1.patience", lambda v: v >= 0, ">= 0", integer=True)
        if cfg.ckpt_path not in (None, "", "null", "last"):
            raise ConfigError(f"ckpt_path={cfg.ckpt_path!r}: model={method} resumes a whole run; allowed: last "
                              f"(or null with the same hydra.run.dir)")  # fmt: skip
    elif cls.from_pretrained and cfg.model.get("pretrained") in (None, "", "null"):
        raise ConfigError(f"model.pretrained=None: model={method} starts from a pretrained checkpoint; allowed: a "
                          f"checkpoint path, a run folder, best or last")  # fmt: skip


def _ablation_choice(cfg: DictConfig) -> str | None:
    """The chosen ``ablation`` option of this run (``cfg.hydra`` when composed with it, else the live Hydra run)."""
    choices = OmegaConf.select(cfg, "hydra.runtime.choices", default=None)
    if choices is None:
        from hydra.core.hydra_config import HydraConfig

        choices = HydraConfig.get().runtime.choices if HydraConfig.initialized() else {}
    return choices.get("ablation")


def _check_ablation(cfg: DictConfig, cls) -> None:
    """``ablation.*`` chooses what layer-restricted fine-tuning trains: any other method would ignore it, and so
    would it ``ablation=layers`` itself (it would run, say, a pretraining and call it the layer ablation)."""
    if cls.reads_ablation:
        return
    if _ablation_choice(cfg) == "layers":
        readers = " or ".join(f"model={m}" for m, c in METHODS.items() if c.reads_ablation)
        raise ConfigError(f"ablation=layers (the layer ablation) with model={cls.method}, which does not read "
                          f"ablation.*; allowed: {readers}, or leave model= out (`python train.py -m "
                          f"ablation.layers=1,2,10` fine-tunes per material)")  # fmt: skip
    ablation = plain(cfg.get("ablation")) or {}
    used = {k: ablation.get(k) for k in ABLATION_KEYS if ablation.get(k) not in (None, False)}
    if used:
        settings = ", ".join(f"ablation.{k}={v!r}" for k, v in used.items())
        readers = [m for m, c in METHODS.items() if c.reads_ablation]
        names = " or ".join(f"model={m}" for m in readers)
        raise ConfigError(f"{settings}: used only by {names} (layer-restricted fine-tuning of a pretrained "
                          f"GNS), but this run is model={cls.method}, which ignores it; allowed: {names} (with "
                          f"model.pretrained), or leave ablation.* unset (`python train.py ablation.layers=N` without "
                          f"model= runs the layer ablation: ablation=layers)")  # fmt: skip


def _adaptation(cfg: DictConfig, cls, num_blocks: int) -> dict:
    """What this run trains, as comparable values (block ids, FiLM sizes)."""
    ablation = plain(cfg.get("ablation")) or {}
    adaptation = cls.adaptation_hparams(ablation, plain(cfg.model), list(cfg.material_keys or []))
    hint = " (model.film.blocks defaults to the data preset's data.film_blocks)"
    return _trained_parts(cls, adaptation, num_blocks, {"film": "model.film", "ablation": "ablation"}, hint)


def _checkpoint_adaptation(hparams: Mapping, num_blocks: int) -> dict:
    adaptation = dict(hparams.get("adaptation") or {"method": "pretrain"})
    try:
        cls = method_class(str(adaptation.get("method", "pretrain")))
    except ValueError as err:
        raise ConfigError(f"checkpoint adaptation: {err}") from err
    return _trained_parts(cls, adaptation, num_blocks, {"film": "checkpoint film", "ablation": "checkpoint ablation"})


def _net_pairs(net, hparams: Mapping, facts: Mapping) -> list[tuple[str, Any, Any]]:

    theirs = asdict(GNSConfig.from_dict(dict(hparams["model"])))
    ours = asdict(net)
    names = {"dim": f"dim ({facts['where']})", "material_dim": "material_dim (len(material_keys) for model=baseline)",
             "connectivity_radius": f"connectivity radius ({facts['where']})"}  # fmt: skip
    keys = (*SHAPE_KEYS, "connectivity_radius", "boundary_range", "wall_nodes")
    return [(names.get(k, f"model.net.{k}"), ours[k], theirs[k]) for k in keys]


def _resume_checkpoint(cfg: DictConfig) -> tuple[str, str] | None:
    """(config key, checkpoint) a training run resumes (``checkpoints.resume_point``, as ``tasks.train._resume_point``
    picks it); with ``auto_resume=false`` only ``ckpt_path`` (the run itself refuses a folder it would overwrite)."""
    run_dir = None
    if cfg.get("auto_resume", False):
        try:
            run_dir = Path(cfg.paths.output_dir)
        except (OmegaConfBaseException, ValueError):  # ${hydra:runtime.output_dir} outside a Hydra run: no folder
            run_dir = None
    try:
        return resume_point(cfg.ckpt_path, run_dir, cfg.paths.log_dir, str(cfg.task_name))
    except FileNotFoundError as err:
        raise FileNotFoundError(f"ckpt_path: {err}") from err


def _train(cfg: DictConfig) -> None:
    method = str(cfg.model.method)
    _train_scalars(cfg, method)
    dataset_dir = Path(cfg.dataset_dir)
    specs = check_data(cfg.data, cfg.mpm)
    counts = {s: sum(1 for spec in specs if spec.split == s) for s in SPLITS}
    if counts["train"] < 1 or counts["valid"] + counts["test"] < 1:
        raise ConfigError(f"data.splits: training needs >= 1 train and >= 1 valid (or test) trajectory; the preset "
                          f"{cfg.data.name!r} plans {counts}")  # fmt: skip
    if "stage1" in cfg.model:  # a staged method's first stage trains on its own data preset
        check_data(cfg.model.stage1.data, cfg.mpm, "model.stage1.data")
    if _plan_is_dataset(cfg, dataset_dir, regenerated=True):  # the dataset is (or will be) this plan
        check_key(cfg, "mpm.num_frames", lambda v: v >= 6, ">= 6 to train (frame 0 + 6 frames: 6 inputs and a "
                  "target)", integer=True)  # fmt: skip
        rollout_split = "valid" if counts["valid"] else "test"
        check_material_selection(cfg.get("material"), specs, plain(cfg.data.vary), ["train", rollout_split],
                                 cfg.data.name)  # fmt: skip
    facts = _expected_facts(cfg, cfg.data, dataset_dir)
    cls = method_class(method)  # what the method trains and which inputs it needs
    net = build_net_config(cfg, facts, cls.material_dim(list(cfg.material_keys or [])))
    ours = _adaptation(cfg, cls, net.num_message_passing)
    _check_targets(cfg)  # before any checkpoint is opened
    if starts_from_checkpoint(cfg):  # the adaptation methods, or a plain GNS's warm start
        path = _resolve_ckpt(cfg.model.pretrained, cfg, "pretrain", "model.pretrained", shipped_fallback=True)
        hparams = _load_hparams(path, "model.pretrained")
        pairs = _net_pairs(net, hparams, facts)
        theirs = _checkpoint_adaptation(hparams, int(hparams["model"].get("num_message_passing", 10)))
        if method_class(theirs["method"]).adds_modules:  # e.g. FiLM's conditioner: loads only into its own kind
            pairs.append(("model.method", method, theirs["method"]))
            if method == theirs["method"]:
                pairs += [(f"model.{k}", ours.get(k), theirs.get(k)) for k in theirs if k != "method"]
        # One GNS step is one frame interval: a model trained on another one has learnt other accelerations.
        meta = _dataset_metadata(dataset_dir) or {}
        where = f"dt of dataset_dir={dataset_dir}" if "dt" in meta else "mpm.frame_dt (the scale's frame_dt)"
        dt = meta.get("dt", cfg.mpm.frame_dt)
        pairs.append((f"frame interval {where}", dt, hparams["metadata"].get("dt", dt)))
        _require_match("model.pretrained", path, pairs, "a checkpoint of the same model sizes, trained on a dataset "
                       "of the same dim, connectivity radius (the scale's connectivity_radius) and frame interval "
                       "(the scale's frame_dt)")  # fmt: skip
    stand_in = cfg.model.stage1.get("pretrained") if "stage1" in cfg.model else None
    if stand_in not in (None, "", "null"):  # the baseline's stage 1 replaced by a pretraining checkpoint
        path = _resolve_ckpt(stand_in, cfg, "pretrain", "model.stage1.pretrained", shipped_fallback=True)
        hparams = _load_hparams(path, "model.stage1.pretrained")
        without_material = build_net_config(cfg, facts, 0)  # the checkpoint has no material input; the baseline adds it
        pairs = _net_pairs(without_material, hparams, facts)
        theirs = _checkpoint_adaptation(hparams, int(hparams["model"].get("num_message_passing", 10)))
        if method_class(theirs["method"]).adds_modules:
            pairs.append(("model.method (one without added modules)", "pretrain", theirs["method"]))
        _require_match("model.stage1.pretrained", path, pairs, "a checkpoint without a material input (e.g. "
                       "model=gns) of the same model sizes, trained on a dataset of the same dim and connectivity "
                       "radius")  # fmt: skip
    resume = _resume_checkpoint(cfg) if cls.stages == 1 else None  # a staged run resumes as a whole
    if resume is not None:
        key, path = resume
        hparams = _load_hparams(path, key)
        pairs = _net_pairs(net, hparams, facts)
        theirs = _checkpoint_adaptation(hparams, int(hparams["model"].get("num_message_passing", 10)))
        pairs += [(f"adaptation {k}" if k != "method" else "model.method", ours.get(k), theirs.get(k))
                  for k in sorted(set(ours) | set(theirs))]  # fmt: skip
        ckpt_keys = list((hparams.get("material") or {}).get("keys") or [])
        keys = cls.training_keys(list(cfg.material_keys or []))
        pairs.append(("material_keys", keys, ckpt_keys))
        _require_match(key, path, pairs, "resume a checkpoint of this run's method, ablation, model sizes and "
                       "dataset (or choose another hydra.run.dir)")  # fmt: skip
        _check_resumed_numerics(cfg, key, path, hparams.get("numerics"))


def _check_resumed_numerics(cfg: DictConfig, key: str, path: str, recorded: Mapping | None) -> None:
    """A resume keeps the numerics the run started with. ``scale.precision`` / ``scale.compile`` = auto choose
    per machine (bf16 + compiled blocks with native bfloat16, float32 eager elsewhere), so a run started on one
    machine and resumed on another would change them mid-run: refused, naming both, unless the differing setting
    is given explicitly (then logged). Checkpoints from before numerics were recorded are resumed as they are."""
    if not recorded:
        log.info("%s=%s records no numerics (a checkpoint from before they were recorded): not compared", key, path)
        return
    precision, compiled, _ = speed_mode(cfg)
    here = {"precision": precision, "compile": compiled}
    settings = {"precision": ("scale.precision", cfg.trainer.get("precision")),
                "compile": ("scale.compile", cfg.model.get("compile"))}  # fmt: skip
    differ = [k for k in here if k in recorded and str(here[k]) != str(recorded[k])]
    if not differ:
        return
    machine = machine_name("cuda" if trains_on_gpu(cfg) else "cpu")
    text = (f"{key}={path} was trained with " + ", ".join(f"{k}={recorded[k]}" for k in differ) +
            f" on {recorded.get('machine', '?')}; this run would continue with " +
            ", ".join(f"{k}={here[k]}" for k in differ) + f" on {machine}")  # fmt: skip
    automatic = [settings[k][0] for k in differ if str(settings[k][1]) == "auto"]
    if automatic:
        keep = " ".join(f"{settings[k][0]}={_setting_value(k, recorded[k])}" for k in differ)
        raise ConfigError(f"{text}, because {', '.join(automatic)}=auto chooses per machine. A resume keeps its "
                          f"numerics: set {keep} to continue as it started, or set the new values explicitly to "
                          f"change them mid-run")  # fmt: skip
    log.warning("%s: set explicitly, so the run changes numerics here", text)


def _setting_value(key: str, value: Any) -> str:
    return str(value).lower() if key == "compile" else str(value)


def _check_dataset_fit(key: str, path: str, hparams: Mapping, dataset_dir: Path) -> None:
    """A checkpoint applied to a dataset: same dim, bounds and connectivity radius (from ``metadata.json``)."""
    meta = _dataset_metadata(dataset_dir)
    if meta is None:
        return  # the data module reports a missing dataset with what the folder holds
    trained = hparams["metadata"]
    pairs = [(f"{name} of dataset_dir={dataset_dir}", meta.get(name), trained.get(name))
             for name in ("dim", "bounds", "default_connectivity_radius", "dt")]  # fmt: skip
    _require_match(key, path, pairs, "a dataset of the checkpoint's dim, bounds, connectivity radius and frame "
                   "interval dt (the same scale and mpm.domain as its training data)")  # fmt: skip


def _rollout_settings(cfg: DictConfig) -> None:
    if str(cfg.split) not in SPLITS:
        raise ConfigError(f"split={cfg.split!r}; allowed: {', '.join(SPLITS)}")


def _evaluate(cfg: DictConfig) -> None:
    _rollout_settings(cfg)
    check_key(cfg, "max_frames", lambda v: v >= 7, ">= 7 (6 input frames + 1), or null", integer=True,
                 none_ok=True)  # fmt: skip
    check_key(cfg, "render_count", lambda v: v >= 0, ">= 0", integer=True)
    check_key(cfg, "one_step_frames", lambda v: v >= 1, ">= 1, or null (every frame)", integer=True, none_ok=True)
    if not isinstance(cfg.get("wall_projection", False), bool):
        raise ConfigError(f"wall_projection={cfg.wall_projection!r}; allowed: true or false")
    if str(cfg.get("precision", "32")) not in PRECISIONS:
        raise ConfigError(f"precision={cfg.precision!r}; allowed: {', '.join(PRECISIONS)}")
    if cfg.ckpt_path in (None, "", "null"):
        raise ConfigError("ckpt_path=None; allowed: a checkpoint path, a run folder, last or best")
    specs = check_data(cfg.data, cfg.mpm)
    dataset_dir = Path(cfg.dataset_dir)
    if _plan_is_dataset(cfg, dataset_dir):
        check_material_selection(cfg.get("material"), specs, plain(cfg.data.vary), [str(cfg.split)], cfg.data.name)
    path = _resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task), "ckpt_path")
    _check_dataset_fit("ckpt_path", path, _load_hparams(path, "ckpt_path"), dataset_dir)


def _invert(cfg: DictConfig) -> None:

    check_invert_settings(cfg)  # the inversion's own settings first (objective, methods, budgets, device)
    _rollout_settings(cfg)
    check_key(cfg, "target_index", lambda v: v >= 0, ">= 0", integer=True)
    specs = check_data(cfg.data, cfg.mpm)
    dataset_dir = Path(cfg.dataset_dir)
    from_dataset = not cfg.get("target_file")
    if from_dataset and _plan_is_dataset(cfg, dataset_dir):
        check_material_selection(cfg.get("material"), specs, plain(cfg.data.vary), [str(cfg.split)], cfg.data.name)
    if str(cfg.get("forward", "gns")) == "mpm":  # the MPM forward reads no checkpoint; its scene is checked later
        return
    if cfg.ckpt_path in (None, "", "null"):
        raise ConfigError("ckpt_path=None; allowed: a checkpoint path, a run folder, last or best")
    path = _resolve_ckpt(cfg.ckpt_path, cfg, str(cfg.ckpt_task), "ckpt_path")
    hparams = _load_hparams(path, "ckpt_path")
    if from_dataset:
        _check_dataset_fit("ckpt_path", path, hparams, dataset_dir)


def _analyze(cfg: DictConfig) -> None:
    name = str(cfg.analysis.name)
    if name not in ANALYSES:
        raise ConfigError(f"analysis.name={name!r}; allowed: {', '.join(ANALYSES)}")
    if name == "collect":
        return
    if name == "sensitivity":
        check_key(cfg, "analysis.share", lambda v: 0 < v <= 1, "(0, 1]")
        pre = _resolve_ckpt(cfg.analysis.pretrained, cfg, "pretrain", "analysis.pretrained",
                            shipped_fallback=True)  # fmt: skip
        tuned = _resolve_ckpt(cfg.analysis.finetuned, cfg, "finetune", "analysis.finetuned")
        if pre is None or tuned is None:
            raise ConfigError("analysis.pretrained and analysis.finetuned are required (a path, best or last)")
        a, b = _load_hparams(pre, "analysis.pretrained")["model"], _load_hparams(tuned, "analysis.finetuned")["model"]
        _require_match("analysis.finetuned", tuned, [(f"model.{k} of analysis.pretrained={pre}", a.get(k), b.get(k))
                                                     for k in SHAPE_KEYS if k in a or k in b],
                       "a fine-tuning of analysis.pretrained (the same architecture)")  # fmt: skip
        return
    specs = check_data(cfg.data, cfg.mpm)
    dataset_dir = Path(cfg.dataset_dir)
    split = str(cfg.analysis.get("split", "test"))
    if split not in SPLITS:
        raise ConfigError(f"analysis.split={split!r}; allowed: {', '.join(SPLITS)}")
    check_key(cfg, "analysis.one_step_frames", lambda v: v >= 1, ">= 1, or null (every frame)", integer=True,
              none_ok=True)  # fmt: skip
    for key in ("wall_projection", "naive_baselines"):
        if not isinstance(cfg.analysis.get(key, False), bool):
            raise ConfigError(f"analysis.{key}={cfg.analysis[key]!r}; allowed: true or false")
    if _plan_is_dataset(cfg, dataset_dir):
        check_material_selection(cfg.get("material"), specs, plain(cfg.data.vary), [split], cfg.data.name)


def check_invert_settings(cfg: DictConfig) -> None:
    """Every inversion setting before any work, with the key, the value and what is allowed."""
    if cfg.objective not in OBJECTIVES:
        raise ValueError(f"objective={cfg.objective!r}; allowed: {', '.join(OBJECTIVES)}")
    methods = list(cfg.methods)
    if not methods or any(m not in inverse.METHODS for m in methods):
        raise ValueError(f"methods={methods}; allowed: a non-empty list of {', '.join(inverse.METHODS)}")
    forward = str(cfg.get("forward", "gns"))
    if forward not in inverse.FORWARDS:
        raise ValueError(f"forward={forward!r}; allowed: {', '.join(inverse.FORWARDS)}")
    if forward == "mpm":
        if any(m not in inverse.MPM_METHODS for m in methods):
            raise ValueError(f"methods={methods} with forward=mpm: gradient descent needs the differentiable GNS "
                             f"rollout and the MPM gives no gradient in the material; allowed with forward=mpm: "
                             f"methods=[{', '.join(inverse.MPM_METHODS)}]")  # fmt: skip
        if cfg.get("target_file"):
            raise ValueError(f"target_file={cfg.target_file} with forward=mpm: a file holds no scene to rebuild; "
                             f"allowed with forward=mpm: target_file=null (a dataset target: split, material, "
                             f"target_index)")  # fmt: skip
        batch = cfg.get("mpm_forward") or {}
        if str(batch.get("batch", "dataset")) not in inverse.MPM_BATCHES:
            raise ValueError(f"mpm_forward.batch={batch.get('batch')!r}; allowed: {', '.join(inverse.MPM_BATCHES)}")
        size = batch.get("batch_size", 4)
        if isinstance(size, bool) or not isinstance(size, int) or size < 1:
            raise ValueError(f"mpm_forward.batch_size={size!r} must be an integer >= 1 (the generation's batch_size)")
    if cfg.horizon is not None and int(cfg.horizon) < 1:
        raise ValueError(f"horizon={cfg.horizon} must be >= 1 rollout steps (or null: the whole target)")
    if int(cfg.bo.n_trials) < 1 or int(cfg.bo.startup_trials) < 0:
        raise ValueError(f"bo.n_trials={cfg.bo.n_trials} must be >= 1, bo.startup_trials={cfg.bo.startup_trials} >= 0")
    noise = cfg.get("target_noise_std") or 0.0
    if isinstance(noise, bool) or not isinstance(noise, (int, float)) or not noise >= 0:
        raise ValueError(f"target_noise_std={noise!r} must be a number >= 0 (m; 0: the stored target exactly)")
    seeds = cfg.bo.get("seeds", 1)
    if isinstance(seeds, bool) or not isinstance(seeds, int) or seeds < 1:
        raise ValueError(f"bo.seeds={seeds!r} must be an integer >= 1 (Bayesian optimisations from seed, seed + 1, "
                         f"...; 5 for a result that does not rest on one random start)")  # fmt: skip
    if int(cfg.bo.startup_trials) >= int(cfg.bo.n_trials):
        log.warning("bo.startup_trials=%s >= bo.n_trials=%s: every trial is random and the Gaussian process "
                    "chooses no point; the estimate is the random design's best", cfg.bo.startup_trials,
                    cfg.bo.n_trials)  # fmt: skip
    if cfg.gradient.optimizer not in inverse.OPTIMIZERS:
        raise ValueError(f"gradient.optimizer={cfg.gradient.optimizer!r}; allowed: {', '.join(inverse.OPTIMIZERS)}")
    if int(cfg.gradient.steps) < 1 or (cfg.gradient.lr is not None and not float(cfg.gradient.lr) > 0):
        raise ValueError(f"gradient.steps={cfg.gradient.steps} must be >= 1 and gradient.lr={cfg.gradient.lr} > 0")
    if int(cfg.landscape_points) < 0:
        raise ValueError(f"landscape_points={cfg.landscape_points} must be >= 0 (0: no landscape)")
    if cfg.device not in ("cpu", "cuda", "auto"):
        raise ValueError(f"device={cfg.device!r}; allowed: cpu, cuda, auto")
