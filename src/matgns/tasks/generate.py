"""``python generate.py``: generate a dataset preset with the MPM solver (resumable, shardable), then optionally
export it in the reference format and render examples."""

from __future__ import annotations

import logging
from pathlib import Path

from omegaconf import DictConfig

from matgns.data.convert import hdf5_to_npz
from matgns.data.store import TrajectoryStore
from matgns.tasks.builders import generate_from_config
from matgns.tasks.config_checks import validate_config
from matgns.tasks.preflight import preflight
from matgns.workflows.generation import check_sharding

log = logging.getLogger("matgns")


def run_generate(cfg: DictConfig) -> dict[str, Path]:
    """Generate the dataset of ``cfg.data`` with the solver ``cfg.mpm``; optionally export and render it.

    ``shard=i num_shards=n``: simulate one shard's parts only; ``merge=true``: verify all parts and assemble."""
    validate_config(cfg, "generate")
    preflight(cfg, "generate")  # every output folder writable, room on its disk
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
    target = hdf5_to_npz(dataset_dir)
    log.info("reference-format export: %s", target)
    return target


def render_examples(dataset_dir: Path, files: dict[str, Path], count: int) -> list[Path]:
    """A GIF and a snapshot grid (coloured by speed) for the first ``count`` trajectories of one split."""
    from matgns.viz import animate, snapshot_grid  # matplotlib / imageio only when rendering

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
