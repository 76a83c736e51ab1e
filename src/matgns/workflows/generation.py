"""Dataset generation: sample column scenes from a data preset, simulate them in parallel, store them safely.

A preset names splits; each split lists material values (of the ``vary`` key, points of several ``vary`` keys,
or none) and how many trajectories each gets; a ``geometry`` block gives the ranges column sizes and positions
are drawn from.
Every trajectory's scene and material are fixed up front from the seed, so a rerun after a crash rebuilds
the same plan, skips the parts already on disk and only simulates what is missing.

Scenes are simulated in fixed batches (consecutive ``batch_size`` trajectories of the plan): the solver adapts
one time step to the fastest particle of a batch, so batch composition changes the numbers, and a resumed or
sharded run must batch exactly as an uninterrupted one to reproduce it. Sharded generation (``shard`` i of
``num_shards`` n) simulates the batches whose index % n == i into the shared ``parts`` folder and stops; the
merge step (``merge_dataset``) checks every planned part and only then assembles the split files.
"""

from __future__ import annotations

import hashlib
import json
import logging
import multiprocessing as mp
import os
import shutil
import sys
from collections.abc import Mapping, Sequence
from contextlib import ExitStack
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm.auto import tqdm

from matgns.atomic import file_lock
from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import (
    DatasetError,
    TrajectoryStore,
    assemble_split,
    clean_part_temp_files,
    clean_temp_files,
    part_problem,
    write_metadata_json,
    write_part,
)
from matgns.data.trajectory import MATERIAL_KEYS
from matgns.data.twins import TwinIndex
from matgns.diskcheck import Target, check_targets
from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import SolverConfig

SPLIT_NAMES = ("train", "valid", "test")
PLAN_FILE = "plan.json"

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class TrajectorySpec:
    """Everything needed to simulate one trajectory, reproducibly."""

    split: str
    name: str
    scene: ColumnScene
    material: MohrCoulomb

    def as_dict(self) -> dict[str, Any]:
        return {"split": self.split, "name": self.name, "scene": asdict(self.scene), "material": asdict(self.material)}


def _uniform(rng: np.random.Generator, bounds: Sequence[float] | float, key: str) -> float:
    if isinstance(bounds, int | float):
        return float(bounds)
    lo, hi = (float(b) for b in bounds)
    if hi < lo:
        raise ValueError(f"data.geometry.{key}={list(bounds)} must be [low, high] with low <= high")
    return float(rng.uniform(lo, hi))


def sample_scene(geometry: Mapping[str, Any], mpm: Mapping[str, Any], seed: int) -> ColumnScene:
    """Draw one column from the geometry ranges; sizes snap to whole material-point spacings."""
    rng = np.random.default_rng(seed)
    cell = float(mpm["cell_size"])
    ppc = int(mpm["particles_per_cell"])
    spacing = cell / ppc
    width = max(spacing, round(_uniform(rng, geometry["width"], "width") / spacing) * spacing)
    height = max(spacing, round(_uniform(rng, geometry["height"], "height") / spacing) * spacing)
    domain = tuple(float(d) for d in mpm["domain"])
    x0 = _uniform(rng, geometry["x0"], "x0")
    x0 = min(max(0.0, round(x0 / spacing) * spacing), domain[0] - width)
    return ColumnScene(
        width=width,
        height=height,
        x0=x0,
        cell_size=cell,
        particles_per_cell=ppc,
        jitter=float(geometry.get("jitter", 0.0)),
        seed=seed,
        domain=domain,
    )


SHAPE_KEYS = ("width", "height", "x0")


def _split_geometries(geometry: Mapping[str, Any], shapes: Sequence[Any] | None, split: str) -> list[Mapping[str, Any]]:
    """The geometry ranges of a split: the preset's, or one fixed column per entry of the split's ``shapes``
    (each ``{width, height, x0}`` in m; a key left out keeps the preset's range), e.g. columns of aspect ratios
    that no training trajectory had."""
    if shapes is None:
        return [geometry]
    if not isinstance(shapes, Sequence) or isinstance(shapes, str) or not shapes:
        raise ValueError(f"data.splits.{split}.shapes={shapes!r} must be a non-empty list of {{width, height, x0}}")
    out = []
    for k, shape in enumerate(shapes):
        if not isinstance(shape, Mapping) or not set(shape) <= set(SHAPE_KEYS):
            raise ValueError(f"data.splits.{split}.shapes[{k}]={shape!r}: allowed keys {list(SHAPE_KEYS)} (m)")
        out.append(dict(geometry) | {key: float(v) for key, v in shape.items()})
    return out


def _stratify_keys(stratify: Any, split: str) -> tuple[str, ...]:
    if stratify is None:
        return ()
    keys = (stratify,) if isinstance(stratify, str) else tuple(stratify)
    bad = [k for k in keys if k not in SHAPE_KEYS]
    if bad:
        raise ValueError(f"data.splits.{split}.stratify={list(keys)}: {bad} not a geometry key; "
                         f"allowed {list(SHAPE_KEYS)}")  # fmt: skip
    return keys


def _stratum(geometry: Mapping[str, Any], keys: Sequence[str], k: int, n: int, split: str) -> Mapping[str, Any]:
    """The k-th of n columns of a stratified split draws each key in ``keys`` from the k-th of n equal parts of its
    range, so that a small split covers the whole range (8 validation columns drawn at random put only 2 of them
    where flow reaches the left wall: issue 24's diagnosis)."""
    if not keys:
        return geometry
    out = dict(geometry)
    for key in keys:
        bounds = geometry[key]
        if isinstance(bounds, int | float):
            raise ValueError(f"data.splits.{split}.stratify names {key!r}, but data.geometry.{key}={bounds} is fixed")
        lo, hi = (float(b) for b in bounds)
        out[key] = [lo + k * (hi - lo) / n, lo + (k + 1) * (hi - lo) / n]
    return out


def plan_dataset(data: Mapping[str, Any], mpm: Mapping[str, Any]) -> list[TrajectorySpec]:
    """All trajectories of a preset, in split order; every value is validated here, before any simulation."""
    vary = data.get("vary")
    keys = () if vary is None else ((vary,) if isinstance(vary, str) else tuple(vary))
    for key in keys:
        if key not in MATERIAL_KEYS:
            raise ValueError(f"data.vary={vary!r}: {key!r} is not a material key; allowed: {list(MATERIAL_KEYS)}, "
                             f"a list of them, or null")  # fmt: skip
    base = dict(mpm.get("material", {})) | dict(data.get("material", {}))
    unknown = sorted(set(base) - set(MATERIAL_KEYS))
    if unknown:
        raise ValueError(f"unknown material key(s) {unknown}; allowed: {list(MATERIAL_KEYS)}")
    splits = data["splits"]
    bad = sorted(set(splits) - set(SPLIT_NAMES))
    if bad:
        raise ValueError(f"data.splits has unknown split(s) {bad}; allowed: {list(SPLIT_NAMES)}")
    specs: list[TrajectorySpec] = []
    seed = int(data.get("seed", 0))
    training = TwinIndex()
    for split_id, split in enumerate(SPLIT_NAMES):
        if split not in splits:
            continue
        entry = splits[split]
        values = list(entry.get("values") or [None])
        per_value = int(entry["per_value"])
        if per_value < 0:
            raise ValueError(f"data.splits.{split}.per_value={per_value} must be >= 0")
        stratify = _stratify_keys(entry.get("stratify"), split)
        if vary is None and values != [None]:
            raise ValueError(f"data.splits.{split}.values={values} given but data.vary is null")
        index = 0
        for value in values:
            point = () if value is None else (tuple(value) if isinstance(value, (list, tuple)) else (value,))
            if value is not None and len(point) != len(keys):
                raise ValueError(f"data.splits.{split}.values: {value} needs one value per data.vary key {list(keys)}")
            props = base | {k: float(v) for k, v in zip(keys, point)}
            try:
                material = MohrCoulomb(**props)
            except ValueError as err:
                raise ValueError(f"data preset {data.get('name')!r}, split {split}: {err}") from err
            for geometry in _split_geometries(data["geometry"], entry.get("shapes"), split):
                for k in range(per_value):
                    geometry_k = _stratum(geometry, stratify, k, per_value, split)
                    name = f"traj_{index:05d}"
                    if split == "train":
                        scene = sample_scene(geometry_k, mpm, _trajectory_seed(seed, split_id, index, 0))
                        training.add(name, scene, material.as_dict())
                    else:
                        scene = _held_out_scene(geometry_k, mpm, training, material, (seed, split_id, index), split)
                    specs.append(TrajectorySpec(split, name, scene, material))
                    index += 1
    return specs


MAX_REDRAWS = 200


def _trajectory_seed(seed: int, split_id: int, index: int, redraw: int) -> int:
    key = [seed, split_id, index] + ([redraw] if redraw else [])  # redraw 0: the seed plans always had
    return int(np.random.SeedSequence(key).generate_state(1)[0])


def _held_out_scene(geometry: Mapping[str, Any], mpm: Mapping[str, Any], training: TwinIndex, material: MohrCoulomb,
                    where: tuple[int, int, int], split: str) -> ColumnScene:  # fmt: skip
    """A validation or test column that is no twin of a training column (``matgns.data.twins``): drawn again,
    reproducibly, until it is not; a preset whose ranges leave no room is an error naming the twin."""
    for redraw in range(MAX_REDRAWS):
        scene = sample_scene(geometry, mpm, _trajectory_seed(*where, redraw))
        twin = training.twin_of(scene, material.as_dict())
        if twin is None:
            return scene
    raise ValueError(
        f"data.splits.{split}: trajectory {where[2]} ({scene.width:.4g} x {scene.height:.4g} m at x0 = {scene.x0:.4g} "
        f"m, {material.as_dict()}) is a twin of training column {twin} (same material and size, whole cells apart) "
        f"after {MAX_REDRAWS} draws; widen data.geometry or give the split other shapes"
    )


def solver_config(mpm: Mapping[str, Any]) -> SolverConfig:
    """The SolverConfig part of the ``mpm`` config block (scene and material keys are used elsewhere)."""
    fields = set(SolverConfig.__dataclass_fields__)
    kwargs = {k: v for k, v in mpm.items() if k in fields}
    if "domain" in kwargs:
        kwargs["domain"] = tuple(float(d) for d in kwargs["domain"])
    return SolverConfig(**kwargs)


def plan_hash(specs: Sequence[TrajectorySpec], config: SolverConfig, radius: float) -> str:
    """Identifies a dataset: every trajectory's scene and material, the solver and the metadata it records."""
    text = json.dumps({"solver": config.as_dict(), "specs": [s.as_dict() for s in specs], "radius": radius},
                      sort_keys=True)  # fmt: skip
    return hashlib.sha256(text.encode()).hexdigest()


def _die_with_parent() -> None:
    """Pool initializer: a worker must not outlive a killed parent, or it would go on writing parts into a
    folder that the rerun now owns (Linux only; elsewhere the worker ends when its task pipe closes)."""
    if sys.platform.startswith("linux"):
        import ctypes
        import signal

        try:
            ctypes.CDLL(None, use_errno=True).prctl(1, int(signal.SIGKILL))  # 1 = PR_SET_PDEATHSIG
        except (OSError, AttributeError):
            pass


def _simulate_batch(job: tuple[list[TrajectorySpec], SolverConfig, str, str | None, list[str]],
                    ) -> tuple[list[str], int]:  # fmt: skip
    """Worker: simulate a batch of scenes in one solver; write each of the ``missing`` ones as an atomic part
    file (a part already on disk is kept: a rerun never rewrites finished work). Returns the written ones and
    their return-mapping apex fallbacks (point-steps)."""
    from matgns.mpm.solver import MPMSolver
    from matgns.mpm.warp_setup import init_warp

    specs, config, parts_root, cache_dir, missing = job
    init_warp(cache_dir)
    solver = MPMSolver([s.scene for s in specs], [s.material for s in specs], config)
    frames = solver.run()
    written, fallbacks = [], 0
    for spec, traj in zip(specs, solver.trajectories(frames, [s.name for s in specs])):
        key = f"{spec.split}/{spec.name}"
        if key in missing:
            write_part(Path(parts_root) / spec.split, traj)
            written.append(key)
            fallbacks += int(traj.scene["return_mapping_fallbacks"])
    return written, fallbacks


def _existing_complete(path: Path, digest: str) -> bool:
    if not path.exists():
        return False
    try:
        with TrajectoryStore(path) as store:
            return store.metadata.get("plan_sha256") == digest
    except DatasetError:
        return False


def dataset_is_current(data: Mapping[str, Any], mpm: Mapping[str, Any], out_dir: str | os.PathLike[str]) -> bool:
    """True when ``out_dir`` holds this preset's dataset as planned now, or a dataset of foreign origin (an
    imported reference dataset has no plan, and is never overwritten); False when missing or outdated."""
    meta_path = Path(out_dir) / "metadata.json"
    if not meta_path.exists():
        return False
    recorded = json.loads(meta_path.read_text()).get("plan_sha256")
    if recorded is None:
        return True
    radius = float(data.get("connectivity_radius", mpm.get("connectivity_radius", 0.025)))
    return recorded == plan_hash(plan_dataset(data, mpm), solver_config(mpm), radius)


def check_sharding(shard: Any = None, num_shards: Any = 1, merge: Any = False) -> tuple[int | None, int, bool]:
    """Validate the sharding keys before any work; returns ``(shard, num_shards, merge)`` as ints/bool.

    ``shard=null, num_shards=1``: one process does everything (the default). ``shard=i num_shards=n``: simulate
    the i-th of n disjoint subsets and stop. ``merge=true``: simulate nothing, verify all parts and assemble.
    """
    def as_int(key: str, value: Any) -> int:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer, str)):
            raise ValueError(f"{key}={value!r} must be an integer")
        try:
            return int(value)
        except ValueError as err:
            raise ValueError(f"{key}={value!r} must be an integer") from err

    n = as_int("num_shards", 1 if num_shards is None else num_shards)
    if n < 1:
        raise ValueError(f"num_shards={n} is outside the allowed range >= 1")
    if not isinstance(merge, (bool, np.bool_)):
        raise ValueError(f"merge={merge!r} must be true or false")
    if shard is None:
        if n > 1 and not merge:
            raise ValueError(f"num_shards={n} needs shard=0..{n - 1} (which subset this process simulates), "
                             f"or merge=true to assemble the shards' parts")  # fmt: skip
        return None, n, bool(merge)
    if merge:
        raise ValueError(f"shard={shard!r} and merge=true exclude each other: run the shards, then one merge=true")
    i = as_int("shard", shard)
    if not 0 <= i < n:
        raise ValueError(f"shard={i} is outside the allowed range 0..{n - 1} (num_shards={n})")
    return i, n, False


def plan_batches(specs: Sequence[TrajectorySpec], batch_size: int) -> list[list[TrajectorySpec]]:
    """The fixed solver batches of a plan: consecutive ``batch_size`` trajectories (the last may be shorter)."""
    if int(batch_size) < 1:
        raise ValueError(f"batch_size={batch_size} is outside the allowed range >= 1")
    size = int(batch_size)
    return [list(specs[i : i + size]) for i in range(0, len(specs), size)]


def shard_of(batch_index: int, num_shards: int) -> int:
    """Which shard simulates batch ``batch_index``: round robin, so shards get similar amounts of work."""
    return batch_index % num_shards


def _read_record(parts: Path) -> dict[str, Any] | None:
    """The ``parts/plan.json`` record of the plan, batch size and shard count the parts were made for."""
    path = parts / PLAN_FILE
    if not path.is_file():
        return None
    try:
        record = json.loads(path.read_text())
    except (OSError, ValueError) as err:  # written atomically, so this is outside damage
        raise DatasetError(f"{path}: unreadable ({err}); remove it (the parts are checked one by one)") from err
    if not isinstance(record, dict):
        raise DatasetError(f"{path}: expected a JSON object; remove it")
    return record


class _Plan:
    """A preset's plan with its solver settings, hash, fixed batches and folders."""

    def __init__(self, data: Mapping[str, Any], mpm: Mapping[str, Any], out_dir: str | os.PathLike[str],
                 batch_size: int) -> None:  # fmt: skip
        self.data = data
        self.out = Path(out_dir)
        self.parts = self.out / "parts"
        self.specs = plan_dataset(data, mpm)
        self.config = solver_config(mpm)
        self.radius = float(data.get("connectivity_radius", mpm.get("connectivity_radius", 0.025)))
        self.digest = plan_hash(self.specs, self.config, self.radius)
        self.batch_size = int(batch_size)
        self.batches = plan_batches(self.specs, self.batch_size)
        self.splits = [s for s in SPLIT_NAMES if any(spec.split == s for spec in self.specs)]
        self.files = {s: self.out / f"{s}.h5" for s in self.splits}

    def complete(self) -> bool:
        return all(_existing_complete(self.files[s], self.digest) for s in self.splits) and (
            self.out / "metadata.json"
        ).exists()

    def claim(self, num_shards: int | None) -> None:
        """Record (or check) the plan, the batch size and the shard count that the ``parts`` folder is for."""
        record = _read_record(self.parts)
        path = self.parts / PLAN_FILE
        if record is not None:
            if record.get("plan_sha256") != self.digest:
                raise DatasetError(
                    f"{self.parts} holds trajectories of a different plan (preset or mpm settings changed); "
                    f"remove it or choose another data folder"
                )
            recorded_bs = record.get("batch_size")
            if recorded_bs is not None and int(recorded_bs) != self.batch_size:
                raise ValueError(
                    f"batch_size={self.batch_size} but the parts in {self.parts} were simulated in batches of "
                    f"{recorded_bs} (the batch sets the adaptive time step, so mixing them would not reproduce the "
                    f"dataset); rerun with batch_size={recorded_bs}, or remove {self.parts} to start over"
                )
            recorded_n = record.get("num_shards")
            if num_shards is not None and recorded_n is not None and int(recorded_n) != num_shards:
                raise ValueError(
                    f"num_shards={num_shards} but {path} records shards of num_shards={recorded_n}; use the same "
                    f"num_shards for every shard (or remove {self.parts} to start over)"
                )
            if num_shards is None or recorded_n is not None:
                return
        write_metadata_json(path, {"plan_sha256": self.digest, "batch_size": self.batch_size,
                                   "num_shards": num_shards, "specs": [s.as_dict() for s in self.specs]})  # fmt: skip

    def problems(self, specs: Sequence[TrajectorySpec]) -> dict[str, str]:
        """``{"split/name": reason}`` for the parts among ``specs`` that are missing or damaged."""
        found = {}
        for s in specs:
            problem = part_problem(self.parts / s.split, s.name, verify_checksum=True)
            if problem is not None:
                found[f"{s.split}/{s.name}"] = problem
        return found


def lock_path(out_dir: str | os.PathLike[str], what: str = "generate") -> Path:
    """Lock files live beside the dataset folder (``.<name>.<what>.lock``), so they never touch its contents."""
    out = Path(out_dir)
    return out.parent / f".{out.name}.{what}.lock"


def simulate_parts(
    data: Mapping[str, Any],
    mpm: Mapping[str, Any],
    out_dir: str | os.PathLike[str],
    *,
    workers: int = 2,
    batch_size: int = 1,
    cache_dir: str | os.PathLike[str] | None = None,
    progress: bool = True,
    shard: int | None = None,
    num_shards: int = 1,
) -> list[str]:
    """Simulate the missing or damaged parts (``out_dir/parts/<split>/<name>.h5``) of the plan, or with ``shard``
    only those of the shard's batches; finished parts are kept. Returns the ``split/name`` keys written.

    Locks: shards hold the dataset's writer lock shared and their own shard lock exclusively, an unsharded run
    the writer lock exclusively, so the same shard twice, or a whole run beside running shards (whose temporary
    files it would clean away), fails at once instead of racing."""
    shard, num_shards, _ = check_sharding(shard, num_shards, False)
    plan = _Plan(data, mpm, out_dir, batch_size)
    with ExitStack() as locks:
        locks.enter_context(file_lock(lock_path(plan.out), shared=shard is not None, blocking=False,
                                      busy=f"{plan.out} is being generated by another process (a whole run or "
                                           "shards); wait for it, or run only missing shards"))  # fmt: skip
        if shard is not None:
            locks.enter_context(file_lock(lock_path(plan.out, f"shard-{shard}-of-{num_shards}"), blocking=False,
                                          busy=f"shard {shard} of {num_shards} of {plan.out} is already running "
                                               "in another process"))  # fmt: skip
        return _simulate_locked(plan, workers=workers, cache_dir=cache_dir, progress=progress, shard=shard,
                                num_shards=num_shards, data=data)  # fmt: skip


def _simulate_locked(plan: _Plan, *, workers: int, cache_dir: str | os.PathLike[str] | None, progress: bool,
                     shard: int | None, num_shards: int, data: Mapping[str, Any]) -> list[str]:  # fmt: skip
    """``simulate_parts`` once its locks are held."""
    if plan.complete():  # e.g. a requeued shard after the merge: nothing to redo
        log.info("%s already holds the complete dataset of this plan; nothing to simulate", plan.out)
        return []
    mine = [(k, b) for k, b in enumerate(plan.batches) if shard is None or shard_of(k, num_shards) == shard]
    my_specs = [s for _, b in mine for s in b]
    frame_bytes = sum(2 * 4 * len(s.scene.positions()) for s in my_specs) * (plan.config.num_frames + 1)
    # Called directly (not only through generate.py's preflight): fail before simulating if the folder is
    # unwritable or its disk too small for this process's parts and the split files.
    check_targets([Target(plan.out, "dataset_dir", int(2.2 * frame_bytes), "dataset folder")])
    plan.claim(None if shard is None else num_shards)
    # Temporaries of killed writers: a shard removes only its own (other shards may be writing theirs now).
    for split in plan.splits:
        if shard is None:
            clean_temp_files(plan.parts / split)
        else:
            clean_part_temp_files(plan.parts / split, [s.name for s in my_specs if s.split == split])
    if shard is None:
        clean_temp_files(plan.parts)
    problems = plan.problems(my_specs)
    for key, why in problems.items():
        if why != "missing":
            log.warning("part %s is %s: simulating it again", key, why)
    jobs = []
    for _, batch in mine:
        missing = [f"{s.split}/{s.name}" for s in batch if f"{s.split}/{s.name}" in problems]
        if missing:
            jobs.append((batch, plan.config, str(plan.parts), str(cache_dir) if cache_dir else None, missing))
    where = "" if shard is None else f"shard {shard} of {num_shards}: "
    kept = len(my_specs) - len(problems)
    log.info("%s%d of %d planned trajectories already complete (kept), simulating %d in %d batch(es) of <= %d",
             where, kept, len(my_specs), len(problems), len(jobs), plan.batch_size)  # fmt: skip
    bar = tqdm(total=len(my_specs), initial=kept, desc=f"mpm {where}{data.get('name', '')}", unit="traj",
               disable=not progress)  # fmt: skip
    written: list[str] = []
    fallbacks = 0
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            done, count = _simulate_batch(job)
            written += done
            fallbacks += count
            bar.update(len(job[4]))
    else:
        with mp.get_context("spawn").Pool(min(workers, len(jobs)), initializer=_die_with_parent) as pool:
            for done, count in pool.imap_unordered(_simulate_batch, jobs):
                written += done
                fallbacks += count
                bar.update(len(done))
    bar.close()
    if written:
        (log.warning if fallbacks else log.info)(
            "%sreturn mapping: %d apex fallbacks (no admissible active set) in the %d trajectories simulated now; "
            "each trajectory's scene records its return_mapping_fallbacks", where, fallbacks, len(written))
    return written


def _shard_hint(plan: _Plan, keys: Sequence[str], num_shards: int | None) -> dict[str, int | None]:
    index = {f"{s.split}/{s.name}": k for k, b in enumerate(plan.batches) for s in b}
    return {key: (None if num_shards is None else shard_of(index[key], num_shards)) for key in keys}


def merge_dataset(
    data: Mapping[str, Any],
    mpm: Mapping[str, Any],
    out_dir: str | os.PathLike[str],
    *,
    batch_size: int | None = None,
    num_shards: int | None = None,
) -> dict[str, Path]:
    """Verify that every planned trajectory's part exists, is complete and passes its checksum, then assemble
    ``{split}.h5`` + ``metadata.json`` and remove the parts. Nothing is written unless every part is sound: the
    error lists the missing or damaged ones with the shard that owns them (from the shards' record in
    ``parts/plan.json``, or ``num_shards``/``batch_size`` when given). Refused while shards are still running."""
    out = Path(out_dir)
    busy = f"{out}: shards (or a whole run) are still generating; merge when they have finished"
    with file_lock(lock_path(out), blocking=False, busy=busy):
        return _merge_locked(data, mpm, out, batch_size, num_shards)


def _merge_locked(data: Mapping[str, Any], mpm: Mapping[str, Any], out: Path, batch_size: int | None,
                  num_shards: int | None) -> dict[str, Path]:  # fmt: skip
    """``merge_dataset`` once the writer lock is held."""
    record = _read_record(out / "parts")
    recorded_bs = (record or {}).get("batch_size")
    if recorded_bs is not None:  # the batches the shards really ran (only used to name a part's shard)
        if batch_size is not None and int(batch_size) != int(recorded_bs):
            log.warning("merge: batch_size=%s, but the parts were simulated in batches of %s; using %s to name "
                        "shards", batch_size, recorded_bs, recorded_bs)  # fmt: skip
        batch_size = int(recorded_bs)
    plan = _Plan(data, mpm, out, batch_size or 1)
    if plan.complete():
        shutil.rmtree(plan.parts, ignore_errors=True)
        return plan.files
    if record is not None and record.get("plan_sha256") != plan.digest:
        raise DatasetError(f"{plan.parts} holds trajectories of a different plan (preset or mpm settings changed) "
                           f"than the one merged now; merge with the shards' overrides")  # fmt: skip
    if num_shards is None and record is not None and record.get("num_shards") is not None:
        num_shards = int(record["num_shards"])
    problems = plan.problems(plan.specs)
    if problems:
        shards = _shard_hint(plan, list(problems), num_shards)
        lines = [f"  {key} (shard {shards[key] if shards[key] is not None else '?'}): {why}"
                 for key, why in list(problems.items())[:50]]  # fmt: skip
        more = f"\n  ... and {len(problems) - 50} more" if len(problems) > 50 else ""
        todo = sorted({v for v in shards.values() if v is not None})
        hint = (f"rerun shard(s) {todo} (shard=i num_shards={num_shards})" if todo else
                "rerun the generation (the missing parts are simulated, finished ones kept)")  # fmt: skip
        raise DatasetError(f"merge: {len(problems)} of {len(plan.specs)} planned trajectories in {plan.parts} are "
                           f"missing or damaged; nothing was written; {hint}:\n" + "\n".join(lines) + more)  # fmt: skip
    clean_temp_files(out)  # split files / metadata of an interrupted earlier merge
    return _assemble(plan)


def _assemble(plan: _Plan) -> dict[str, Path]:
    """Statistics from the training split, the split files and metadata.json; then the parts go."""
    specs, splits = plan.specs, plan.splits
    train = [s for s in specs if s.split == "train"] or [s for s in specs if s.split == splits[0]]

    def positions():  # streamed one trajectory at a time (the reference GNS convention)
        for s in train:
            with TrajectoryStore(plan.parts / s.split / f"{s.name}.h5") as store:
                yield store.read(s.name).positions

    stats = compute_stats(positions())
    config = plan.config
    metadata = build_metadata(
        stats,
        bounds=[[0.0, float(config.domain[0])], [0.0, float(config.domain[1])]],
        sequence_length=int(config.num_frames),
        connectivity_radius=plan.radius,
        dim=2,
        dt=float(config.frame_dt),
        plan_sha256=plan.digest,
        preset=str(plan.data.get("name", "")),
        vary=plan.data.get("vary"),
        solver=config.as_dict(),
        counts={s: sum(1 for spec in specs if spec.split == s) for s in splits},
    )
    for split in splits:
        names = [s.name for s in specs if s.split == split]
        assemble_split(plan.parts / split, names, plan.files[split], metadata)
    write_metadata_json(plan.out / "metadata.json", metadata)
    shutil.rmtree(plan.parts, ignore_errors=True)
    return plan.files


def generate_dataset(
    data: Mapping[str, Any],
    mpm: Mapping[str, Any],
    out_dir: str | os.PathLike[str],
    *,
    workers: int = 2,
    batch_size: int = 1,
    cache_dir: str | os.PathLike[str] | None = None,
    progress: bool = True,
) -> dict[str, Path]:
    """Simulate every trajectory of a preset into ``out_dir/{split}.h5`` plus ``metadata.json``.

    Resumable: finished trajectories are kept as parts under ``out_dir/parts`` and skipped on rerun; a split
    file whose recorded plan matches is not regenerated. Returns the split files.
    """
    plan = _Plan(data, mpm, out_dir, batch_size)
    if plan.complete():
        shutil.rmtree(plan.parts, ignore_errors=True)  # left over if a run was killed while removing them
        return plan.files
    simulate_parts(data, mpm, out_dir, workers=workers, batch_size=batch_size, cache_dir=cache_dir,
                   progress=progress)  # fmt: skip
    return merge_dataset(data, mpm, out_dir, batch_size=batch_size)
