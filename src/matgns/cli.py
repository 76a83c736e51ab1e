"""What the root entry scripts call once Hydra has composed the config (the scripts themselves stay thin)."""

from __future__ import annotations

import logging
from pathlib import Path

from omegaconf import DictConfig, OmegaConf

log = logging.getLogger("matgns")


def run_generate(cfg: DictConfig) -> dict[str, Path]:
    """Generate the dataset of ``cfg.data`` with the solver ``cfg.mpm``; optionally export and render it."""
    from matgns.generation import generate_dataset
    from matgns.mpm.warp_setup import init_warp

    data = OmegaConf.to_container(cfg.data, resolve=True)
    mpm = OmegaConf.to_container(cfg.mpm, resolve=True)
    out = Path(cfg.dataset_dir)
    cache = Path(cfg.paths.cache_dir) / "warp"
    init_warp(cache)
    files = generate_dataset(
        data, mpm, out, workers=int(cfg.workers), batch_size=int(cfg.batch_size), cache_dir=cache,
        progress=bool(cfg.progress),
    )  # fmt: skip
    log.info("dataset %s: %s", data["name"], {k: str(v) for k, v in files.items()})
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
