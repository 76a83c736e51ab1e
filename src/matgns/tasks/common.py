"""What every task shares: checkpoints named in a config (``best`` / ``last`` / a folder / a file)."""

from __future__ import annotations

from omegaconf import DictConfig

from matgns.lit.checkpoints import find_checkpoint


def resolve_ckpt(ckpt_path: str | None, cfg: DictConfig, task: str = "train",
                 shipped_fallback: bool = False) -> str | None:  # fmt: skip
    """``checkpoints.find_checkpoint`` under this config's ``paths.log_dir`` (``shipped_fallback``: see there)."""
    return find_checkpoint(ckpt_path, cfg.paths.log_dir, task, shipped_fallback)
