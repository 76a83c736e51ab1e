"""Lightning checkpoints written like every other matgns file: whole or not at all.

Lightning's ``TorchCheckpointIO`` goes through fsspec, which stages the file in the *system* temp folder and moves
it into place: where that folder is on another file system (node-local /tmp on clusters) the move copies into
the final path itself, so a disk that fills or a job killed during the copy destroys the previous ``last.ckpt``
(tests/test_preflight.py shows it). Local paths here go through ``matgns.atomic.atomic_path`` instead: a temp file
next to the target, fsync, ``os.replace``. Remote URLs (``s3://``...) keep Lightning's path.
"""

from __future__ import annotations

from typing import Any

import torch
from lightning.fabric.plugins.io.torch_io import TorchCheckpointIO

from matgns.atomic import atomic_path


class AtomicCheckpointIO(TorchCheckpointIO):
    """``TorchCheckpointIO`` whose local saves replace the old file only once the new one is complete."""

    def save_checkpoint(self, checkpoint: dict[str, Any], path: Any, storage_options: Any | None = None) -> None:
        if "://" in str(path) or storage_options is not None:
            return super().save_checkpoint(checkpoint, path, storage_options)
        with atomic_path(path) as tmp:
            torch.save(checkpoint, tmp)
