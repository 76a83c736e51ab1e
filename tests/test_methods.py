"""One LightningModule class per method over the shared backbone: what each trains and needs, the method recorded
in the checkpoint, and loading that picks the class (older checkpoints without the record included)."""

from __future__ import annotations

from pathlib import Path

import lightning as L
import pytest
import torch

from matgns.lit import METHODS, GNSModule, load_module, method_class
from matgns.lit.checkpoints import recorded_method
from matgns.models.film import FiLMGNS

META = {"bounds": [[0.0, 1.0]] * 2, "sequence_length": 20, "default_connectivity_radius": 0.0225, "dim": 2,
        "dt": 0.0025, "vel_mean": [0.0] * 2, "vel_std": [1.0] * 2, "acc_mean": [0.0] * 2, "acc_std": [1.0] * 2}
ADAPT = {"pretrain": {}, "finetune": {"ablation": {"layers": 1, "blocks": None, "encoder": False, "decoder": False}},
         "film": {"film": {"blocks": 1, "kappa_dim": 1, "cond_hidden": 8, "film_hidden": 8}}, "baseline": {}}


def build(cls, method: str) -> GNSModule:
    model = {"dim": 2, "latent_dim": 16, "hidden_dim": 16, "num_message_passing": 2, "connectivity_radius": 0.0225,
             "material_dim": 1 if method == "baseline" else 0}  # fmt: skip
    keys = ["tan_phi"] if METHODS[method].sees_material else []
    return cls(model=model, metadata=META, material={"keys": keys, "normalization": {"tan_phi": [0.5, 0.1]}},
               adaptation={"method": method, **ADAPT[method]})  # fmt: skip


def save(module: GNSModule, path: Path, record: bool = True) -> Path:
    checkpoint = {"state_dict": module.state_dict(), "hyper_parameters": dict(module.hparams),
                  "pytorch-lightning_version": L.__version__}  # fmt: skip
    if record:
        module.on_save_checkpoint(checkpoint)
    torch.save(checkpoint, path)
    return path


def test_every_method_is_one_class_that_says_what_it_needs():
    assert list(METHODS) == ["pretrain", "finetune", "film", "baseline"]
    assert {m: (c.sees_material, c.material_input, c.from_pretrained, c.stages) for m, c in METHODS.items()} == {
        "pretrain": (False, False, False, 1), "finetune": (False, False, True, 1), "film": (True, False, True, 1),
        "baseline": (True, True, False, 2)}  # fmt: skip
    assert [c.material_dim(["tan_phi", "cohesion"]) for c in METHODS.values()] == [0, 0, 0, 2]
    assert [c.training_keys(["tan_phi"]) for c in METHODS.values()] == [[], [], ["tan_phi"], ["tan_phi"]]
    assert all(issubclass(c, GNSModule) and c is not GNSModule for c in METHODS.values())
    with pytest.raises(ValueError, match="allowed: pretrain, finetune, film, baseline"):
        method_class("distill")


@pytest.mark.parametrize("method", list(ADAPT))
def test_a_checkpoint_records_its_method_and_loads_into_its_class(method, tmp_path):
    module = build(method_class(method), method)
    trainable = sum(p.numel() for p in module.parameters() if p.requires_grad)
    path = save(module, tmp_path / "m.ckpt")
    checkpoint = torch.load(path, weights_only=True)
    assert checkpoint[GNSModule.METHOD_KEY] == method and recorded_method(checkpoint) == method
    loaded = load_module(path)
    assert type(loaded) is method_class(method)
    assert isinstance(loaded.gns, FiLMGNS) == (method == "film")
    assert sum(p.numel() for p in loaded.parameters() if p.requires_grad) == trainable  # the same parameters train
    for key, value in module.state_dict().items():
        assert torch.equal(loaded.state_dict()[key], value), key


@pytest.mark.parametrize("method", list(ADAPT))
def test_an_older_checkpoint_without_the_record_still_loads_by_its_hyperparameters(method, tmp_path):
    """Checkpoints written before the record (by GNSModule with a method flag) load into the method's class."""
    path = save(build(GNSModule, method), tmp_path / "old.ckpt", record=False)
    assert GNSModule.METHOD_KEY not in torch.load(path, weights_only=True)
    assert type(load_module(path)) is method_class(method)


def test_the_oldest_pretraining_checkpoint_without_adaptation_loads_as_a_pretraining(tmp_path):
    module = build(GNSModule, "pretrain")
    hparams = dict(module.hparams) | {"adaptation": None}
    torch.save({"state_dict": module.state_dict(), "hyper_parameters": hparams,
                "pytorch-lightning_version": L.__version__}, tmp_path / "oldest.ckpt")  # fmt: skip
    assert type(load_module(tmp_path / "oldest.ckpt")).__name__ == "PretrainModule"


def test_a_method_class_refuses_another_methods_adaptation():
    with pytest.raises(ValueError, match="FinetuneModule trains model.method=finetune, not 'film'"):
        method_class("finetune")(model={"dim": 2, "latent_dim": 16, "hidden_dim": 16, "num_message_passing": 2,
                                        "connectivity_radius": 0.0225},
                                 metadata=META, adaptation={"method": "film", **ADAPT["film"]})  # fmt: skip


def test_a_fifth_method_is_one_class_nothing_else(tmp_path, monkeypatch):
    """A subclass with a new ``method`` registers itself; building, checkpointing and loading need nothing more."""
    monkeypatch.setattr("matgns.lit.module.METHODS", dict(METHODS))  # the registry as it was, after the test

    from matgns.lit import module as lit_module

    class DecoderOnlyModule(GNSModule):
        method = "decoder_only"
        from_pretrained = True

        @classmethod
        def build_net(cls, config, metadata, adaptation):
            net = super().build_net(config, metadata, adaptation)
            for name, p in net.named_parameters():
                p.requires_grad = name.startswith("decoder.")
            return net

    assert lit_module.METHODS["decoder_only"] is DecoderOnlyModule and method_class("decoder_only").from_pretrained
    module = DecoderOnlyModule(
        model={"dim": 2, "latent_dim": 16, "hidden_dim": 16, "num_message_passing": 2, "connectivity_radius": 0.0225},
        metadata=META)  # fmt: skip
    assert module.hparams["adaptation"] == {"method": "decoder_only"}
    trainable = {n.split(".")[0] for n, p in module.gns.named_parameters() if p.requires_grad}
    assert trainable == {"decoder"}
    loaded = load_module(save(module, tmp_path / "d.ckpt"))
    assert type(loaded) is DecoderOnlyModule
