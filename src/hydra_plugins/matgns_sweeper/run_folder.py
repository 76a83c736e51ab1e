"""Hydra callback ``RunFolderCheck``: before Hydra writes anything into a run (or sweep) folder, probe it.

Hydra creates the run folder and saves the composed config there (``.hydra/config.yaml``) before the task starts,
so a full or read-only disk used to end in a bare ``OSError: [Errno 28] No space left on device`` from inside
Hydra, naming no folder (found by ``benchmarks/fault_campaign.py``). The probe writes, fsyncs and deletes a small
file (``matgns.diskcheck.probe_writable``) and fails with the folder and the key that sets it.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from hydra.experimental.callback import Callback
from omegaconf import DictConfig

# Room for Hydra's own files (config, overrides, log) and a first checkpoint's metadata: the tasks' preflight
# checks the real need of each job once it runs.
MIN_FREE = 256 * 1024


class RunFolderCheck(Callback):
    def on_run_start(self, config: DictConfig, **kwargs: Any) -> None:
        _check(Path(config.hydra.run.dir), "hydra.run.dir", "run folder")

    def on_multirun_start(self, config: DictConfig, **kwargs: Any) -> None:
        _check(Path(config.hydra.sweep.dir), "hydra.sweep.dir", "sweep folder")


def _check(folder: Path, key: str, what: str) -> None:
    import errno

    from matgns.diskcheck import PreflightError, Target, check_targets

    try:
        check_targets([Target(folder, key, MIN_FREE, what)])
    except PreflightError as err:
        # Hydra turns an exception of a callback into a warning and goes on, so the run stops here: SystemExit
        # prints the message and exits with status 1.
        name = errno.errorcode.get(err.errno or 0, "error")
        raise SystemExit(f"PreflightError [{name}]: {err} (Hydra writes the composed config there before the task "
                         f"starts)") from err
