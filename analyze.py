"""Analyses of trained checkpoints: `python analyze.py analysis=sensitivity` (see conf/analyze.yaml)."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="analyze")
def main(cfg: DictConfig) -> None:
    from matgns.tasks.analyze import run_analyze

    run_analyze(cfg)


if __name__ == "__main__":
    main()
