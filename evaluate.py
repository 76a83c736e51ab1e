"""Evaluate a trained GNS: `python evaluate.py ckpt_path=last split=test` (see conf/evaluate.yaml)."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="evaluate")
def main(cfg: DictConfig) -> None:
    from matgns.tasks.evaluate import run_evaluate

    run_evaluate(cfg)


if __name__ == "__main__":
    main()
