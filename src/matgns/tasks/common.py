"""What every task shares: checkpoints named in a config (``best`` / ``last`` / a folder / a file)."""

from __future__ import annotations

from omegaconf import DictConfig

from matgns.lit.checkpoints import find_checkpoint


def resolve_ckpt(ckpt_path: str | None, cfg: DictConfig, task: str = "train") -> str | None:
    """``checkpoints.find_checkpoint`` under this config's ``paths.log_dir``."""
    return find_checkpoint(ckpt_path, cfg.paths.log_dir, task)
