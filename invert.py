"""Infer a material parameter from a trajectory: `python invert.py ckpt_path=... data=cohesion material=1125`
(see conf/invert.yaml)."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="invert")
def main(cfg: DictConfig) -> None:
    from matgns.tasks.invert import run_invert

    run_invert(cfg)


if __name__ == "__main__":
    main()
