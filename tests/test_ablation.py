"""The `ablation` config group: `python train.py -m ablation.layers=1,2,10` is the paper's layer ablation
(fine-tuning of the pretrained model on a new material), never a pretraining that ignores the setting."""

from __future__ import annotations

from pathlib import Path

import pytest
from hydra import compose, initialize_config_dir

from matgns.tasks.config_checks import ConfigError, validate_config
from matgns.tasks.overrides import implied_overrides

CONF = str(Path(__file__).resolve().parents[1] / "conf")


@pytest.mark.parametrize(("args", "expected"), [
    # The paper's ablation is per material: a multirun sweeps the preset's source materials ...
    (["-m", "ablation.layers=1,2,10"],
     ["-m", "ablation=layers", "ablation.layers=1,2,10", "material=20.0,25.0,35.0,40.0"]),
    (["-m", "data=cohesion", "ablation.layers=1"],
     ["-m", "data=cohesion", "ablation=layers", "ablation.layers=1", "material=500.0,750.0,1000.0,1250.0"]),
    # ... a single run takes the first, and a material given is kept.
    (["scale=paper", "ablation.blocks=[4]", "ablation.encoder=true"],
     ["scale=paper", "ablation=layers", "ablation.blocks=[4]", "ablation.encoder=true", "material=20.0"]),
    (["-m", "ablation.layers=1,2", "material=40"], ["-m", "ablation=layers", "ablation.layers=1,2", "material=40"]),
    (["model=finetune", "ablation.layers=1"], ["model=finetune", "ablation.layers=1"]),  # the method is chosen
    (["model=gns", "ablation.layers=1"], ["model=gns", "ablation.layers=1"]),  # refused later, not rewritten
    (["ablation=layers", "ablation.layers=2"], ["ablation=layers", "ablation.layers=2"]),
    (["data=friction", "+ablation.x=1", "hydra.job.name=ablation.layers=1"],
     ["data=friction", "+ablation.x=1", "hydra.job.name=ablation.layers=1"]),
    ([], []),
])  # fmt: skip
def test_an_ablation_value_without_a_method_implies_the_layer_ablation(args, expected):
    assert implied_overrides(args) == expected


def test_the_layer_ablation_composes_to_fine_tuning_on_a_new_material(tmp_path):
    with initialize_config_dir(config_dir=CONF, version_base="1.3"):
        cfg = compose("train", overrides=[*implied_overrides(["ablation.layers=2"]), f"paths.log_dir={tmp_path}"],
                      return_hydra_config=True)  # fmt: skip
        assert cfg.model.method == "finetune" and cfg.model.pretrained == "best"
        assert cfg.data.name == "friction" and cfg.material == 20.0  # one new material for the phi = 30 model
        assert cfg.model.max_steps == cfg.scale.train.adapt_max_steps and cfg.model.optimizer.lr == 1.0e-4
        assert dict(cfg.ablation) == {"layers": 2, "blocks": None, "encoder": False, "decoder": False}
        assert cfg.hydra.runtime.choices.ablation == "layers"
        assert cfg.hydra.sweep.dir.startswith(f"{tmp_path}/finetune/multiruns/")  # not outputs/pretrain/...
        # a command-line group choice still wins over the option's defaults
        cohesion = compose("train", overrides=implied_overrides(["data=cohesion", "ablation.layers=5"]))
        assert cohesion.model.method == "finetune" and cohesion.data.name == "cohesion"
        # the default (ablation=none) is the pretraining, with nothing to restrict
        plain = compose("train")
        assert plain.model.method == "pretrain" and plain.ablation.layers is None and plain.ablation.blocks is None


def test_an_ablation_with_another_method_is_still_refused(tmp_path):
    with initialize_config_dir(config_dir=CONF, version_base="1.3"):
        cfg = compose("train", overrides=implied_overrides(["model=gns", "ablation.layers=1",
                                                            f"paths.log_dir={tmp_path}"]))  # fmt: skip
    with pytest.raises(ConfigError, match="used only by model=finetune.*ablation=layers"):
        validate_config(cfg, "train")


def test_the_layer_ablation_option_with_a_method_that_ignores_it_is_refused(tmp_path):
    """``ablation=layers model=gns`` would pretrain and call it the layer ablation in its first log line."""
    with initialize_config_dir(config_dir=CONF, version_base="1.3"):
        cfg = compose("train", overrides=["ablation=layers", "model=gns", f"paths.log_dir={tmp_path}"],
                      return_hydra_config=True)  # fmt: skip
    with pytest.raises(ConfigError, match=r"ablation=layers \(the layer ablation\) with model=pretrain"):
        validate_config(cfg, "train")
