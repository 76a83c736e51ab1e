"""Train a GNS: `python train.py [model=gns|finetune|film|baseline]` (see conf/train.yaml); generates the dataset
first if it is missing. `python train.py -m ablation.layers=1,2,10`: the paper's layer ablation (conf/ablation).
Returns the `optimized_metric` (if set) so Hydra sweepers (Optuna) can optimise it."""

import os
import sys
from pathlib import Path

import hydra
from omegaconf import DictConfig

os.environ.setdefault("PROJECT_ROOT", str(Path(__file__).resolve().parent))


@hydra.main(version_base="1.3", config_path="conf", config_name="train")
def main(cfg: DictConfig) -> float | None:
    from matgns.tasks.train import optimized_metric, run_train, sweeper_needs_value

    return optimized_metric(run_train(cfg), cfg.get("optimized_metric"), required=sweeper_needs_value())


if __name__ == "__main__":
    from matgns.tasks.overrides import implied_overrides

    # ablation.layers=... alone: the layer ablation (fine-tuning, per source material of the data preset)
    sys.argv[1:] = implied_overrides(sys.argv[1:], Path(__file__).resolve().parent / "conf")
    main()
