"""The data module of a composed train / evaluate / invert / analyze config."""

from __future__ import annotations

from pathlib import Path

from omegaconf import DictConfig, OmegaConf

from matgns.data.datamodule import GNSDataModule


def build_datamodule(cfg: DictConfig, dataset_dir: Path, material_normalization=None, **overrides):
    """The GNSDataModule of a train / evaluate config (``loader``, ``window``, ``material_keys``, ``seed``).

    Training configs always have a ``window`` group (``config_checks`` refuses one without); evaluate, invert and
    analyze only roll out whole trajectories, have none and need none (``full`` is passed, unused)."""
    kwargs = OmegaConf.to_container(cfg.loader, resolve=True) if "loader" in cfg else {}
    kwargs |= {
        "window_kind": cfg.window.kind if "window" in cfg else "full",
        "window_bound": cfg.window.bound if "window" in cfg else None,
        "material_keys": list(cfg.get("material_keys", [])),
        "materials": OmegaConf.to_container(cfg.material) if OmegaConf.is_config(cfg.get("material")) else
        cfg.get("material"),
        "seed": int(cfg.get("seed", 0)),
    }
    pushforward = OmegaConf.select(cfg, "model.pushforward")
    if pushforward is not None and float(pushforward.probability) > 0:  # training samples carry the lead-in frames
        kwargs["lead_in"] = int(pushforward.steps)
    return GNSDataModule(dataset_dir, material_normalization=material_normalization, **(kwargs | overrides))
