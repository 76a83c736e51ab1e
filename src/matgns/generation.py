"""Dataset generation: sample column scenes from a data preset, simulate them in parallel, store them safely.

A preset names splits; each split lists material values (of the ``vary`` key, points of several ``vary`` keys,
or none) and how many trajectories each gets; a ``geometry`` block gives the ranges column sizes and positions
are drawn from.
Every trajectory's scene and material are fixed up front from the seed, so a rerun after a crash rebuilds
the same plan, skips the parts already on disk and only simulates what is missing.
"""

from __future__ import annotations

import hashlib
import json
import multiprocessing as mp
import os
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

import numpy as np
from tqdm.auto import tqdm

from matgns.data.stats import build_metadata, compute_stats
from matgns.data.store import (
    DatasetError,
    TrajectoryStore,
    assemble_split,
    part_exists,
    write_metadata_json,
    write_part,
)
from matgns.data.trajectory import MATERIAL_KEYS
from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import SolverConfig

SPLIT_NAMES = ("train", "valid", "test")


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
    for split_id, split in enumerate(SPLIT_NAMES):
        if split not in splits:
            continue
        entry = splits[split]
        values = list(entry.get("values") or [None])
        per_value = int(entry["per_value"])
        if per_value < 0:
            raise ValueError(f"data.splits.{split}.per_value={per_value} must be >= 0")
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
            for _ in range(per_value):
                traj_seed = int(np.random.SeedSequence([seed, split_id, index]).generate_state(1)[0])
                scene = sample_scene(data["geometry"], mpm, traj_seed)
                specs.append(TrajectorySpec(split, f"traj_{index:05d}", scene, material))
                index += 1
    return specs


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


def _simulate_batch(job: tuple[list[TrajectorySpec], SolverConfig, str, str]) -> list[str]:
    """Worker: simulate a batch of scenes in one solver and write each as an atomic part file."""
    from matgns.mpm.solver import MPMSolver
    from matgns.mpm.warp_setup import init_warp

    specs, config, parts_root, cache_dir = job
    init_warp(cache_dir)
    solver = MPMSolver([s.scene for s in specs], [s.material for s in specs], config)
    frames = solver.run()
    for spec, traj in zip(specs, solver.trajectories(frames, [s.name for s in specs])):
        write_part(Path(parts_root) / spec.split, traj)
    return [f"{s.split}/{s.name}" for s in specs]


def _check_writable(folder: Path, need_bytes: int) -> None:
    """Fail before hours of work when the output folder is unwritable or the disk is too full."""
    folder.mkdir(parents=True, exist_ok=True)
    probe = folder / ".write_probe"
    try:
        probe.write_bytes(b"ok")
        probe.unlink()
    except OSError as err:
        raise OSError(f"cannot write to the dataset folder {folder}: {err}") from err
    free = shutil.disk_usage(folder).free
    if free < need_bytes:
        raise OSError(f"dataset needs about {need_bytes / 2**20:.0f} MiB but {folder} has {free / 2**20:.0f} MiB free")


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
    out = Path(out_dir)
    specs = plan_dataset(data, mpm)
    config = solver_config(mpm)
    radius = float(data.get("connectivity_radius", mpm.get("connectivity_radius", 0.025)))
    digest = plan_hash(specs, config, radius)
    splits = [s for s in SPLIT_NAMES if any(spec.split == s for spec in specs)]
    files = {s: out / f"{s}.h5" for s in splits}
    if all(_existing_complete(files[s], digest) for s in splits) and (out / "metadata.json").exists():
        return files

    parts = out / "parts"
    frame_bytes = sum(2 * 4 * len(s.scene.positions()) for s in specs) * (config.num_frames + 1)
    _check_writable(out, int(2.2 * frame_bytes))
    plan_file = parts / "plan.json"
    if plan_file.exists() and json.loads(plan_file.read_text()).get("plan_sha256") != digest:
        raise DatasetError(
            f"{parts} holds trajectories of a different plan (preset or mpm settings changed); "
            f"remove it or choose another data folder"
        )
    write_metadata_json(plan_file, {"plan_sha256": digest, "specs": [s.as_dict() for s in specs]})

    todo = [s for s in specs if not part_exists(parts / s.split, s.name, verify_checksum=False)]
    batches = [todo[i : i + batch_size] for i in range(0, len(todo), max(1, batch_size))]
    jobs = [(batch, config, str(parts), str(cache_dir) if cache_dir else None) for batch in batches]
    bar = tqdm(total=len(specs), initial=len(specs) - len(todo), desc=f"mpm {data.get('name', '')}",
               unit="traj", disable=not progress)  # fmt: skip
    if workers <= 1 or len(jobs) <= 1:
        for job in jobs:
            bar.update(len(_simulate_batch(job)))
    else:
        with mp.get_context("spawn").Pool(min(workers, len(jobs))) as pool:
            for done in pool.imap_unordered(_simulate_batch, jobs):
                bar.update(len(done))
    bar.close()

    train = [s for s in specs if s.split == "train"] or [s for s in specs if s.split == splits[0]]
    # Statistics from the training split, streamed one trajectory at a time (the reference GNS convention).
    stats = compute_stats(TrajectoryStore(parts / s.split / f"{s.name}.h5").read(s.name).positions for s in train)
    metadata = build_metadata(
        stats,
        bounds=[[0.0, float(config.domain[0])], [0.0, float(config.domain[1])]],
        sequence_length=int(config.num_frames),
        connectivity_radius=radius,
        dim=2,
        dt=float(config.frame_dt),
        plan_sha256=digest,
        preset=str(data.get("name", "")),
        vary=data.get("vary"),
        solver=config.as_dict(),
        counts={s: sum(1 for spec in specs if spec.split == s) for s in splits},
    )
    for split in splits:
        names = [s.name for s in specs if s.split == split]
        assemble_split(parts / split, names, files[split], metadata)
    write_metadata_json(out / "metadata.json", metadata)
    shutil.rmtree(parts, ignore_errors=True)
    return files
