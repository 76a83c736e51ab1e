"""Pretrain a GNS: `python train.py` (see conf/train.yaml); generates the dataset first if it is missing."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="train")
def main(cfg: DictConfig) -> None:
    from matgns.cli import run_train

    run_train(cfg)


if __name__ == "__main__":
    main()
