"""Lightning callbacks: validation rollouts as pictures (PNG snapshots, optional GIF), also sent to wandb."""

from __future__ import annotations

import logging
from pathlib import Path

import lightning as L
import numpy as np

from matgns.data.trajectory import Trajectory

log = logging.getLogger("matgns")


def rollout_trajectories(rollout: dict, frame_dt: float, h0: float, g: float = 9.81) -> list[Trajectory]:
    """Ground truth and prediction of the first graph of a stored validation rollout."""
    graph = rollout["batch"].numpy() == 0
    t = rollout["predicted"].shape[0]
    scene = {"H0": h0, "g": g, "frame_dt": frame_dt}
    types = rollout["particle_type"].numpy()[graph]
    truth = rollout["truth"].numpy()[:t, graph]
    pred = rollout["predicted"].numpy()[:, graph]
    return [Trajectory("ground truth", truth, types, scene=scene), Trajectory("GNS", pred, types, scene=scene)]


class RolloutMedia(L.Callback):
    """Every ``every_n_validations`` validations: a snapshot grid (truth vs GNS) of the first validation
    rollout, written under ``dirpath`` and logged to wandb when a WandbLogger is attached."""

    def __init__(self, every_n_validations: int = 2, dirpath: str | None = None, animation: bool = False):
        super().__init__()
        if every_n_validations < 1:
            raise ValueError(f"callbacks.rollout_media.every_n_validations={every_n_validations} must be >= 1")
        self.every = int(every_n_validations)
        self.dirpath = Path(dirpath) if dirpath else None
        self.animation = animation
        self.count = 0

    def on_validation_epoch_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if trainer.sanity_checking or getattr(pl_module, "last_rollout", None) is None:
            return
        self.count += 1
        if (self.count - 1) % self.every:
            return
        from matgns.viz import animate, snapshot_grid

        folder = self.dirpath or Path(trainer.default_root_dir) / "media"
        meta = pl_module.hparams["metadata"]
        trajs = rollout_trajectories(pl_module.last_rollout, float(meta["dt"]), self._h0(pl_module.last_rollout))
        step = trainer.global_step
        times = np.linspace(0, (trajs[1].num_frames - 1) * float(meta["dt"]), 5).tolist()
        png = snapshot_grid(trajs, folder / f"rollout_step{step:07d}.png", normalised_time=False, times=times)
        paths = {"val/rollout_snapshots": png}
        if self.animation:
            paths["val/rollout_animation"] = animate(trajs, folder / f"rollout_step{step:07d}.gif", stride=2)
        for logger in trainer.loggers:
            if type(logger).__name__ == "WandbLogger":
                import wandb

                logger.experiment.log({k: wandb.Image(str(v)) if v.suffix == ".png" else wandb.Video(str(v))
                                       for k, v in paths.items()} | {"trainer/global_step": step})  # fmt: skip

    @staticmethod
    def _h0(rollout: dict) -> float:
        graph = rollout["batch"].numpy() == 0
        y = rollout["truth"].numpy()[0, graph, 1]
        return float(max(y.max() - y.min(), 1e-3))
