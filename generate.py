"""Simulate an MPM dataset: `python generate.py data=pretrain` (see conf/generate.yaml)."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="generate")
def main(cfg: DictConfig) -> None:
    from matgns.tasks.generate import run_generate

    run_generate(cfg)


if __name__ == "__main__":
    main()
