"""Train a GNS: `python train.py [model=gns|finetune|film|baseline]` (see conf/train.yaml); generates the dataset
first if it is missing. Returns the `optimized_metric` (if set) so Hydra sweepers (Optuna) can optimise it."""

import os
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="train")
def main(cfg: DictConfig) -> float | None:
    from matgns.cli import optimized_metric, run_train, sweeper_needs_value

    return optimized_metric(run_train(cfg), cfg.get("optimized_metric"), required=sweeper_needs_value())


if __name__ == "__main__":
    main()
