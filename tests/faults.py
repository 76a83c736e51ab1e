"""A SIGKILL at a known point of a training run in a subprocess (``+callbacks.kill._target_=faults.KillAfterCheckpoint``
with ``tests/`` on its PYTHONPATH): after the run's ``last.ckpt`` of a given step is on disk, before the run ends."""

from __future__ import annotations

import os
import signal
from pathlib import Path

import torch
from lightning.pytorch.callbacks import Callback

KILL_IN = "MATGNS_TEST_KILL_IN"  # the run folder to kill in; unset (a rerun): the callback does nothing


class KillAfterCheckpoint(Callback):
    """SIGKILLs the process group at the start of step ``step + 1`` of the run whose folder is ``$MATGNS_TEST_KILL_IN``,
    once that folder's ``checkpoints/last.ckpt`` holds step ``step``. Only a process that leads its own group (a
    subprocess started with ``start_new_session=True``) kills the group, so a test process is never hit."""

    def __init__(self, step: int):
        self.step = int(step)

    def on_train_batch_start(self, trainer, pl_module, batch, batch_idx) -> None:
        where = os.environ.get(KILL_IN)
        if not where or trainer.global_step != self.step:
            return
        if Path(trainer.default_root_dir).resolve() != Path(where).resolve():
            return
        last = Path(where) / "checkpoints" / "last.ckpt"
        saved = torch.load(last, map_location="cpu", weights_only=False)["global_step"]
        if saved != self.step:
            raise RuntimeError(f"{last} holds step {saved}, not {self.step}: the kill would not follow a checkpoint")
        if os.getpgrp() == os.getpid():
            os.killpg(os.getpgrp(), signal.SIGKILL)
        os.kill(os.getpid(), signal.SIGKILL)


class Rendezvous(Callback):
    """Every job of a parallel launch waits at the start of training until ``parties`` jobs have arrived (a file
    each in ``folder``): run one after the other, the first job would wait for the second forever, so reaching the
    end proves the jobs overlapped, without reading clocks. Gives up with an error after ``timeout`` seconds."""

    def __init__(self, folder: str, parties: int = 2, timeout: float = 600.0):
        self.folder, self.parties, self.timeout = Path(folder), int(parties), float(timeout)

    def on_train_start(self, trainer, pl_module) -> None:
        import time

        self.folder.mkdir(parents=True, exist_ok=True)
        (self.folder / f"{os.getpid()}.arrived").touch()
        deadline = time.monotonic() + self.timeout
        while len(list(self.folder.glob("*.arrived"))) < self.parties:
            if time.monotonic() > deadline:
                raise RuntimeError(f"only {len(list(self.folder.glob('*.arrived')))} of {self.parties} jobs "
                                   f"reached {self.folder} within {self.timeout} s: they did not run in parallel")
            time.sleep(0.05)
