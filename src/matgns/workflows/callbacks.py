"""Lightning callbacks: validation rollouts as pictures (PNG snapshots, optional GIF), also sent to wandb;
parameter-update magnitudes during training (where a fine-tuning moves the network); a validation at the end of
every fit (``ValidateAtEnd``) and the training time summed over resumes (``TrainingTime``), both always attached
by ``matgns.tasks.builders.make_trainer``."""

from __future__ import annotations

import logging
import time
from pathlib import Path

import lightning as L
import numpy as np

from matgns.data.trajectory import Trajectory
from matgns.workflows.sensitivity import analyse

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


class ValidateAtEnd(L.Callback):
    """Validate after the last training step whatever ``val_check_interval`` is, so every run ends with its
    validation metrics logged and (with a monitor) its best checkpoint written, also a run shorter than one
    interval. Lightning validates when a fit asks to stop (``trainer.should_stop``): the last step asks."""

    def on_train_batch_end(self, trainer: L.Trainer, pl_module: L.LightningModule, outputs, batch,
                           batch_idx: int) -> None:  # fmt: skip
        if 0 < trainer.max_steps <= trainer.global_step and not trainer.should_stop:
            interval = trainer.val_check_interval
            if not isinstance(interval, int) or trainer.global_step % interval:
                log.info("step %d is the last (max_steps): validating now, off the val_check_interval=%s grid",
                         trainer.global_step, interval)  # fmt: skip
            trainer.should_stop = True


class TrainingTime(L.Callback):
    """The training wall time behind a run's weights, summed over resumes (the compute-time table, finding C8):
    every checkpoint carries the seconds spent up to it, and a fit resumed from it counts on from there. The steps
    a killed fit took after its last checkpoint are redone on resume, so they are counted once. The validations'
    share (seconds and count) is kept apart, so that a stage's cost splits into steps and validations."""

    def __init__(self) -> None:
        self.before = 0.0  # seconds carried from the checkpoint this fit resumed from
        self.validation_seconds, self.validations = 0.0, 0  # over every fit, carried like the total
        self.restored = False
        self._start: float | None = None
        self._validation_start: float | None = None

    def on_train_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        self._start = time.perf_counter()

    def on_validation_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if not trainer.sanity_checking and self._start is not None:
            self._validation_start = time.perf_counter()

    def on_validation_end(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if self._validation_start is not None:
            self.validation_seconds += time.perf_counter() - self._validation_start
            self.validations += 1
            self._validation_start = None

    def seconds(self) -> float:
        return self.before + (0.0 if self._start is None else time.perf_counter() - self._start)

    def state_dict(self) -> dict:
        return {"seconds": self.seconds(), "validation_seconds": self.validation_seconds,
                "validations": self.validations}  # fmt: skip

    def load_state_dict(self, state_dict: dict) -> None:
        self.before, self.restored = float(state_dict["seconds"]), True
        self.validation_seconds = float(state_dict.get("validation_seconds", 0.0))
        self.validations = int(state_dict.get("validations", 0))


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


class UpdateMagnitude(L.Callback):
    """Every ``every_n_steps`` training steps (0: off), log how far the network moved from where this fit
    started (the pretrained weights for fine-tuning): ``update/total`` (sum |delta theta|),
    ``update/fraction_{share}`` (fraction of parameters carrying ``share`` of it, the paper's 85 % measure) and
    ``update/share/<part>`` per MP block, encoder and decoder. The reference is kept in checkpoints, so a
    resumed run keeps measuring from the original start."""

    def __init__(self, every_n_steps: int = 0, share: float = 0.85):
        super().__init__()
        if every_n_steps < 0:
            raise ValueError(f"callbacks.update_magnitude.every_n_steps={every_n_steps} must be >= 0 (0: off)")
        if not 0.0 < share <= 1.0:
            raise ValueError(f"callbacks.update_magnitude.share={share} must be in (0, 1]")
        self.every = int(every_n_steps)
        self.share = float(share)
        self.reference: dict | None = None
        self.last: dict[str, float] = {}

    def _state(self, pl_module: L.LightningModule) -> dict:
        return {k: v.detach().cpu().clone() for k, v in pl_module.state_dict().items() if k.startswith("gns.")}

    def on_train_start(self, trainer: L.Trainer, pl_module: L.LightningModule) -> None:
        if self.every and self.reference is None:
            self.reference = self._state(pl_module)

    def on_train_batch_end(self, trainer: L.Trainer, pl_module: L.LightningModule, *args) -> None:
        if not self.every or self.reference is None or trainer.global_step % self.every:
            return

        result = analyse(self.reference, self._state(pl_module), self.share)
        parts: dict[str, float] = {}
        for component, row in result["components"].items():
            part = component.split(".")[0]
            parts[part] = parts.get(part, 0.0) + row["update_share"]
        self.last = {"update/total": result["total_update"],
                     f"update/fraction_{round(100 * self.share)}": result["fraction_for_share"]}  # fmt: skip
        self.last |= {f"update/share/{part}": value for part, value in parts.items()}
        for logger in trainer.loggers:
            logger.log_metrics(self.last, step=trainer.global_step)

    def state_dict(self) -> dict:
        return {"reference": self.reference}

    def load_state_dict(self, state_dict: dict) -> None:
        self.reference = state_dict.get("reference")
