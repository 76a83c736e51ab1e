"""Start-up validation (matgns.tasks.config_checks) and safe checkpoint loading (matgns.lit.checkpoints):
every bad value fails before any work with its key, its value and what is allowed; our own presets pass; a
checkpoint with pickled objects is refused without running them."""

from __future__ import annotations

import json
import logging
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import lightning as L
import pytest
import torch
from hydra import compose, initialize_config_dir
from hydra.errors import MissingConfigException
from omegaconf import OmegaConf
from tiny import tiny

from matgns.lit import GNSModule, UnsafeCheckpointError, load_checkpoint, load_module
from matgns.tasks import builders
from matgns.tasks.config_checks import ConfigError, validate_config
from matgns.workflows.sweeps import expand_points

ROOT = Path(__file__).resolve().parents[1]
TINY = tiny(logger=None)  # 16-wide, 2 message-passing blocks, smoke data (connectivity radius 0.0225)


def compose_cfg(name: str, tmp: Path, *overrides: str, hydra_config: bool = False):
    paths = [f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}"]
    if not hydra_config:
        paths.append(f"paths.output_dir={tmp / 'logs' / 'run'}")
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose(name, overrides=[*paths, *overrides], return_hydra_config=hydra_config)


def fake_checkpoint(path: Path, *, latent: int = 16, blocks: int = 2, radius: float = 0.0225, dim: int = 2,
                    bounds: list | None = None, method: str = "pretrain", extra: dict | None = None,
                    dt: float = 0.0025, **adaptation) -> str:  # fmt: skip
    """A Lightning-format checkpoint of a freshly built GNSModule (no training, no data): what a run of these sizes
    would save. ``extra``: more top-level entries (e.g. a pickled object)."""
    bounds = bounds or [[0.0, 1.0]] * dim
    meta = {"bounds": bounds, "sequence_length": 20, "default_connectivity_radius": radius, "dim": dim,
            "dt": dt, "vel_mean": [0.0] * dim, "vel_std": [1.0] * dim, "acc_mean": [0.0] * dim,
            "acc_std": [1.0] * dim}  # fmt: skip
    model = {"dim": dim, "latent_dim": latent, "hidden_dim": latent, "num_message_passing": blocks,
             "connectivity_radius": radius}  # fmt: skip
    keys = ["tan_phi"] if method == "film" else []
    module = GNSModule(model=model, metadata=meta, material={"keys": keys, "normalization": {"tan_phi": [0.5, 0.1]}},
                       adaptation={"method": method, **adaptation})  # fmt: skip
    path.parent.mkdir(parents=True, exist_ok=True)
    torch.save({"state_dict": module.state_dict(), "hyper_parameters": dict(module.hparams),
                "pytorch-lightning_version": L.__version__, **(extra or {})}, path)  # fmt: skip
    return str(path)


def message(cfg, task: str) -> str:
    with pytest.raises(ValueError) as info:
        validate_config(cfg, task)
    assert isinstance(info.value, ConfigError), repr(info.value)
    return str(info.value)


# ------------------------------------------------------------------------------------------- one bad value each

BAD_TRAIN = [  # (overrides, the key, the value, what is allowed) -- each must appear in the message
    (["data=friction", "data.source=[95.0,25.0]"], "data.source", "95", "[0, 90)"),
    (["data=friction", "data.splits.test.values=[17.5,91.0]"], "data.splits.test.values", "91", "[0, 90)"),
    (["data=cohesion", "data.source=[-500.0,750.0]"], "data.source", "-500", ">= 0 Pa"),
    (["data=cohesion", "data.material.friction_angle=90"], "data.material.friction_angle", "90", "[0, 90)"),
    (["mpm.material.cohesion=-1"], "mpm.material.cohesion", "-1", ">= 0 Pa"),
    (["mpm.material.density=-1800"], "mpm.material.density", "-1800", "> 0 kg/m^3"),
    (["mpm.material.density=0"], "mpm.material.density", "0", "> 0 kg/m^3"),
    (["mpm.material.poisson_ratio=0.5"], "mpm.material.poisson_ratio", "0.5", "(0, 0.5)"),
    (["mpm.material.poisson_ratio=0"], "mpm.material.poisson_ratio", "0", "(0, 0.5)"),
    (["mpm.dt=0.01"], "mpm.dt", "0.01", "CFL limit dx/c_p = 0.0006464 s"),
    (["mpm.dt=6e-4"], "mpm.dt", "0.0006", "nearest 0.0005 s (5 steps per frame)"),  # it was rounded to 5e-4
    (["mpm.courant=1.5"], "mpm.courant", "1.5", "(0, 1]"),
    (["mpm.num_frames=4"], "mpm.num_frames", "4", ">= 6 to train"),
    (["mpm.particles_per_cell=0"], "mpm.particles_per_cell", "0", ">= 1"),
    (["data.geometry.jitter=0.7"], "data.geometry.jitter", "0.7", "[0, 0.5)"),
    (["data.connectivity_radius=0"], "data.connectivity_radius", "0", "> 0"),
    (["data=friction", "material=33"], "material=33", "[33.0]", "[20.0, 25.0, 35.0, 40.0]"),
    (["data=friction_cohesion", "material=[[25,100]]"], "material=[[25, 100]]", "[25.0, 100.0]", "[20.0, 0.0]"),
    (["material=30"], "material=30", "30", "varies none"),
    (["window=early", "window.bound=0"], "window.bound", "0", "> 0"),
    (["window=early", "window.bound=-1.5"], "window.bound", "-1.5", "> 0"),
    (["window.kind=late"], "window.kind", "late", "full, early"),
    (["window.bound=1.0"], "window.bound", "1.0", "used only by window=early"),  # window=full ignored it
    (["~window"], "window", "None", "window=full or window=early"),  # it fell back to full
    (["ablation.layers=1"], "ablation.layers", "1", "used only by model=finetune"),  # a pretraining ignored it
    (["model=film", "data=friction", "ablation.encoder=true"], "ablation.encoder", "True", "model=finetune"),
    (["model=baseline", "data=friction", "ablation.blocks=[0]"], "ablation.blocks", "[0]", "model=finetune"),
    (["model=finetune", "ablation.layers=3"], "ablation.layers", "3", "1..2"),
    (["model=finetune", "ablation.layers=0"], "ablation.layers", "0", "1..2"),
    (["model=finetune", "ablation.blocks=[2]"], "ablation.blocks", "[2]", "0..1"),
    (["model=finetune"], "ablation.layers", "ablation.blocks", "exactly one"),
    (["model=film", "data=friction", "model.film.blocks=3"], "model.film.blocks", "3", "1..2"),
    (["model=film", "data=friction", "model.film.blocks=0"], "model.film.blocks", "0", "1..2"),
    (["model=film", "data=cohesion"], "model.film.blocks", "5", "data.film_blocks"),
    (["model=film"], "material_keys", "model=film", "data=friction"),
    (["model=film", "data=friction", "model.pretrained=null"], "model.pretrained", "None", "checkpoint path"),
    (["model.method=distill"], "model.method", "distill", "pretrain, finetune, film, baseline"),
    (["scale.train.max_steps=0"], "model.max_steps", "0", ">= 1"),
    (["scale.train.max_steps=-1"], "scale.train.max_steps", "-1", ">= 1"),
    (["trainer.max_steps=-1"], "trainer.max_steps", "-1", ">= 1"),
    (["scale.train.batch_size=0"], "loader.batch_size", "0", ">= 1"),
    (["loader.rollout_batch_size=0"], "loader.rollout_batch_size", "0", ">= 1"),
    (["data.n_per_material=0"], "loader.n_per_material", "0", ">= 1"),
    (["scale.train.lr=0"], "model.optimizer.lr", "0", "> 0"),
    (["model.optimizer.lr=-0.001"], "model.optimizer.lr", "-0.001", "> 0"),
    (["model.optimizer.decay_steps=0"], "model.optimizer.decay_steps", "0", "> 0"),
    (["model.optimizer.lr=1e-7"], "model.optimizer.lr_min", "1e-06", "[0, model.optimizer.lr=1e-07]"),  # a floor
    (["scale.train.mirror=2"], "model.mirror", "2", "[0, 1]"),
    (["scale.train.val_check_interval=0"], "trainer.val_check_interval", "0", "> 0"),
    (["scale.model.latent_dim=0"], "model.net.latent_dim", "0", ">= 1"),
    (["scale.model.num_message_passing=0"], "model.net.num_message_passing", "0", ">= 1"),
    (["final_check_steps=-1"], "final_check_steps", "-1", ">= 0"),
    (["material_keys=[phi]", "model=baseline", "data=friction"], "material_keys", "phi", "tan_phi"),
    (["model=baseline", "data=friction", "ckpt_path=some.ckpt"], "ckpt_path", "some.ckpt", "last"),
    (["model=baseline", "data=friction", "model.stage1.data.material.friction_angle=95"],
     "model.stage1.data.material.friction_angle", "95", "[0, 90)"),  # stage 1's own preset
    (["trainer._target_=os.system"], "trainer._target_", "os.system", "lightning.pytorch.Trainer"),
    (["callbacks.lr_monitor._target_=builtins.eval"], "callbacks.lr_monitor._target_", "builtins.eval", "Callback"),
    (["+logger.x._target_=subprocess.Popen"], "logger.x._target_", "subprocess.Popen", "Logger"),
    (["+trainer.strategy._target_=shutil.rmtree"], "trainer.strategy._target_", "shutil.rmtree", "a class"),
    (["runtime.allocator=jemalloc"], "runtime.allocator", "jemalloc", "retain, system"),
]  # fmt: skip


@pytest.mark.parametrize(("overrides", "key", "value", "allowed"), BAD_TRAIN, ids=lambda v: None)
def test_a_bad_train_value_names_key_value_and_allowed_range(tmp_path, overrides, key, value, allowed):
    text = message(compose_cfg("train", tmp_path, *TINY, "model.pretrained=unused.ckpt", *overrides), "train")
    for part in (key, value, allowed):
        assert part in text, f"{part!r} not in {text!r}"
    assert not (tmp_path / "data").exists() and not (tmp_path / "logs").exists()  # nothing written


BAD_OTHER = [  # (primary config, overrides, key, value, allowed)
    ("generate", ["mpm.material.friction_angle=90"], "mpm.material.friction_angle", "90", "[0, 90)"),
    ("generate", ["data=friction", "data.splits.train.per_value=2", "data.source=[20.0,-1.0]"], "data.source", "-1",
     "[0, 90)"),
    ("generate", ["mpm.dt=0.001"], "mpm.dt", "0.001", "CFL limit"),
    ("generate", ["workers=0"], "workers", "0", ">= 1"),
    ("generate", ["batch_size=0"], "batch_size", "0", ">= 1"),
    ("generate", ["mpm.domain=[1.0,0.99]"], "mpm.domain[1]", "0.99", "multiple of cell_size"),
    ("generate", ["data.splits.train.per_value=-1"], "data.splits.train.per_value", "-1", ">= 0"),
    ("generate", ["data.vary=colour"], "data.vary", "colour", "friction_angle"),
    ("evaluate", ["split=training"], "split", "training", "train, valid, test"),
    ("evaluate", ["max_frames=3"], "max_frames", "3", ">= 7"),
    ("evaluate", ["ckpt_path=null"], "ckpt_path", "None", "a checkpoint path"),
    ("evaluate", ["data=friction", "mpm.material.poisson_ratio=0.7"], "mpm.material.poisson_ratio", "0.7", "(0, 0.5)"),
    ("analyze", ["analysis.name=histogram"], "analysis.name", "histogram", "sensitivity, collect"),
    ("analyze", ["analysis.share=1.5"], "analysis.share", "1.5", "(0, 1]"),
    ("analyze", ["analysis=materials", "analysis.split=dev"], "analysis.split", "dev", "train, valid, test"),
    ("invert", ["split=dev", "ckpt_path=x.ckpt"], "split", "dev", "train, valid, test"),
    ("invert", ["data.source=[-1.0,750.0]", "ckpt_path=x.ckpt"], "data.source", "-1", ">= 0 Pa"),
    ("evaluate", ["runtime.allocator=none"], "runtime.allocator", "none", "retain, system"),
    ("analyze", ["runtime.allocator=none"], "runtime.allocator", "none", "retain, system"),
    ("invert", ["runtime.allocator=none", "ckpt_path=x.ckpt"], "runtime.allocator", "none", "retain, system"),
]  # fmt: skip


@pytest.mark.parametrize(("name", "overrides", "key", "value", "allowed"), BAD_OTHER, ids=lambda v: None)
def test_a_bad_value_of_the_other_commands_names_key_value_and_allowed_range(tmp_path, name, overrides, key, value,
                                                                             allowed):  # fmt: skip
    text = message(compose_cfg(name, tmp_path, "experiment=smoke", *overrides), name)
    for part in (key, value, allowed):
        assert part in text, f"{part!r} not in {text!r}"


def test_invert_reports_its_own_settings_first(tmp_path):
    """validate_config(invert) runs config_checks.check_invert_settings before anything that needs a checkpoint."""
    with pytest.raises(ValueError, match="objective='mse'; allowed"):
        validate_config(compose_cfg("invert", tmp_path, "experiment=smoke", "objective=mse"), "invert")


def test_unknown_task_and_unknown_preset(tmp_path):
    with pytest.raises(ValueError, match="task='fit'; allowed: generate, train"):
        validate_config(compose_cfg("train", tmp_path, *TINY), "fit")
    with pytest.raises(MissingConfigException) as info:  # Hydra's own error, at composition
        compose_cfg("train", tmp_path, "data=frictionn")
    text = str(info.value)
    assert "Could not find 'data/frictionn'" in text and "Available options in 'data'" in text
    assert all(name in text for name in ("cohesion", "friction", "friction_cohesion", "pretrain"))


# ---------------------------------------------------------------------------------------- our configs all pass

MODELS = {"gns": [], "finetune": ["ablation.layers=1"], "film": [], "baseline": []}


@pytest.mark.parametrize("scale", ["cpu", "paper"])
def test_every_preset_combination_we_ship_passes(tmp_path, scale):
    """data x model at each scale (film and baseline need a varied material, so not data=pretrain); fine-tuning
    and FiLM from a checkpoint of the scale's sizes."""
    sizes = {"cpu": (64, 0.0225, 0.01), "paper": (128, 0.020, 0.0025)}[scale]
    ckpt = fake_checkpoint(tmp_path / f"pre_{scale}.ckpt", latent=sizes[0], blocks=10, radius=sizes[1], dt=sizes[2])
    for data in ("pretrain", "friction", "cohesion", "friction_cohesion"):
        for model, extra in MODELS.items():
            cfg = compose_cfg("train", tmp_path, f"scale={scale}", f"data={data}", f"model={model}",
                              f"model.pretrained={ckpt}", *extra)  # fmt: skip
            if data == "pretrain" and model in ("film", "baseline"):
                assert "needs material_keys" in message(cfg, "train")
            else:
                validate_config(cfg, "train")
        validate_config(compose_cfg("generate", tmp_path, f"scale={scale}", f"data={data}"), "generate")
    for extra in (["window=early", "debug=fdr"], ["trainer=ddp_cpu", "logger=wandb"], ["trainer=gpu", "logger=none"],
                  ["trainer=ddp", "debug=overfit"], ["debug=limit", "data=friction", "material=[20,40]"],
                  ["hparams_search=film_optuna", "data=cohesion", f"model.pretrained={ckpt}"]):  # fmt: skip
        validate_config(compose_cfg("train", tmp_path, f"scale={scale}", *extra), "train")
    validate_config(compose_cfg("analyze", tmp_path, f"scale={scale}", "analysis=materials"), "analyze")
    assert not (tmp_path / "data").exists()


@pytest.mark.parametrize("study", ["paper_friction", "paper_cohesion"])
def test_every_paper_study_point_passes(tmp_path, study):
    """Each point as the sweeper composes it; the fine-tuning / FiLM points start from the study's pretraining
    folder (here a checkpoint of the cpu scale's sizes)."""
    base = compose_cfg("train", tmp_path, f"experiment={study}", hydra_config=True)
    points = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
    fake_checkpoint(tmp_path / "logs" / "studies" / f"{study}_cpu" / "pretrain" / "checkpoints" / "last.ckpt",
                    latent=64, blocks=10, dt=0.01)  # fmt: skip
    for overrides in points.values():
        validate_config(compose_cfg("train", tmp_path, f"experiment={study}", *overrides), "train")
    assert len(points) >= 18


def test_the_layer_finding_study_fine_tunes_the_shipped_model_at_every_depth(tmp_path):
    """experiment=findings_layers + findings_single_blocks (finding C1): 3 unseen angles x (first 1, 2, 3, 5, 10
    blocks | block 5 or 10 alone), two studies in one folder, each point a valid fine-tuning of the shipped model;
    its analysis preset reads that folder and names every point of both grids."""
    points, folders, studies = {}, set(), set()
    for grid, count in (("findings_layers", 15 * 3), ("findings_single_blocks", 6 * 3)):
        base = compose_cfg("train", tmp_path, f"experiment={grid}", hydra_config=True)
        own = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
        assert len(own) == count and not set(own) & set(points)
        points.update({name: (grid, overrides) for name, overrides in own.items()})
        folders.add(base.hydra.sweep.dir)
        studies.add(base.hydra.sweeper.study_name)
    assert len(folders) == 1 and len(studies) == 2
    blocks = {}
    for name, (grid, overrides) in points.items():
        cfg = compose_cfg("train", tmp_path, f"experiment={grid}", *overrides)
        validate_config(cfg, "train")
        assert cfg.model.method == "finetune" and cfg.model.pretrained == "shipped" and cfg.material in (20, 35, 40)
        blocks[name] = cfg.ablation.layers or tuple(cfg.ablation.blocks)
        assert cfg.seed == int(name.rsplit("_s", 1)[1])  # 3 training seeds per configuration (issue 25)
    assert blocks["finetune_l3_phi40_s42"] == 3 and blocks["finetune_b4_phi20_s44"] == (4,)
    assert "finetune_b9_phi35_s43" in blocks
    analysis = compose_cfg("analyze", tmp_path, "analysis=findings_layers").analysis
    assert Path(analysis.study_dir).name == Path(next(iter(folders))).name
    named = {p.format(prefix="phi", m=40, seed=k) for p in analysis.study_methods.values() for k in analysis.seeds}
    assert named <= set(points) and len(named) == 7 * 3
    assert len(analysis.study_methods) == 7
    # its continued-training control is findings_friction's (issue 25: every table has one)
    friction = compose_cfg("train", tmp_path, "experiment=findings_friction", hydra_config=True).hydra.sweeper.points
    continued = {n for n in expand_points(OmegaConf.to_container(friction, resolve=True)) if n.startswith("continued")}
    assert {Path(p).name for p in analysis.methods["continued training"]} == continued and len(continued) == 3


@pytest.mark.parametrize(("study", "data", "methods"), [
    ("findings_friction", "friction", {"finetune", "film", "baseline"}),
    ("findings_cohesion", "cohesion", {"film", "baseline"}),
    ("findings_data", "cohesion", {"film", "baseline"}),
])  # fmt: skip
def test_the_film_finding_studies_adapt_the_shipped_model_and_their_analyses_name_every_point(tmp_path, study, data,
                                                                                            methods):
    """experiment=findings_friction / findings_cohesion / findings_data (C4, C5, C7): valid runs from the shipped
    model, the baseline's stage 1 the shipped model too; the analysis preset reads each point of its study (and C1's
    fine-tunings, C5's models for C7). C7's own points train on a third of the columns (4 of 12 per material)."""
    base = compose_cfg("train", tmp_path, f"experiment={study}", hydra_config=True)
    points = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
    seen = set()
    for name, overrides in points.items():
        cfg = compose_cfg("train", tmp_path, f"experiment={study}", *overrides)
        validate_config(cfg, "train")
        own = "pretrain" if name.startswith("continued") else data  # the continued-training control
        assert cfg.data.n_per_material == (4 if study == "findings_data" else None)
        assert cfg.data.name == own and "shipped" in (cfg.model.get("pretrained"),
                                                      cfg.model.get("stage1", {}).get("pretrained"))
        seen.add(cfg.model.method)
    assert seen == methods
    analysis = compose_cfg("analyze", tmp_path, f"analysis={study}", f"data={data}").analysis

    def flat(spec):  # a checkpoint, a list of seeds' checkpoints, or {material: either}
        if hasattr(spec, "values"):
            return [p for v in spec.values() for p in flat(v)]
        return list(spec) if not isinstance(spec, str) else [spec]

    folders = [p for spec in analysis.methods.values() for p in flat(spec)]
    ours = {Path(p).name for p in folders if f"/{study}_cpu/" in p}
    assert ours == set(points) and analysis.methods.pretrained == "shipped"
    layers = compose_cfg("train", tmp_path, "experiment=findings_layers", hydra_config=True).hydra.sweeper.points
    c1 = set(expand_points(OmegaConf.to_container(layers, resolve=True)))
    assert {Path(p).name for p in folders if "/findings_layers_cpu/" in p} <= c1
    if study == "findings_data":  # the 12-column models are C5's points
        c5 = compose_cfg("train", tmp_path, "experiment=findings_cohesion", hydra_config=True).hydra.sweeper.points
        named = {Path(p).name for p in folders if "/findings_cohesion_cpu/" in p}
        assert named == set(expand_points(OmegaConf.to_container(c5, resolve=True)))


def test_the_early_window_study_compares_equal_steps_and_equal_epochs_against_c1s_full_window(tmp_path):
    """experiment=findings_window (finding C3, issue 25): the first block at 40 deg on the early window, 3 seeds at
    C1's 1,500 steps and 3 at the full window's 2.63 passes over the data; its analysis reads those, C1's
    first-block fine-tunings at 40 deg (the full window) and the continued-training control."""
    base = compose_cfg("train", tmp_path, "experiment=findings_window", hydra_config=True)
    points = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
    assert sorted(points) == sorted(f"{kind}_s{k}" for kind in ("early", "early_epochs") for k in (42, 43, 44))
    for name, overrides in points.items():
        cfg = compose_cfg("train", tmp_path, "experiment=findings_window", *overrides)
        validate_config(cfg, "train")
        assert (cfg.window.kind, cfg.material, cfg.ablation.layers, cfg.model.pretrained) == ("early", 40, 1, "shipped")
        # equal epochs: the full window's 1,500 steps of 2 over its 1,140 samples
        assert cfg.model.epochs == (pytest.approx(1500 * 2 / 1140, rel=1e-4) if "epochs" in name else None)
    analysis = compose_cfg("analyze", tmp_path, "analysis=findings_window", "data=friction").analysis
    named = {label: {Path(p).name for p in spec} for label, spec in analysis.methods.items() if label != "pretrained"}
    assert named["early window"] | named["early window, equal epochs"] == set(points)
    assert named["full window"] == {f"finetune_l1_phi40_s{k}" for k in (42, 43, 44)}
    assert named["continued training"] == {f"continued_s{k}" for k in (42, 43, 44)}


def test_the_cohesion_analysis_has_the_continued_training_control(tmp_path):
    """Issue 25: every table has the continued-training control; for C5 it is findings_friction's (the same
    shipped model trained as long on its own data: FiLM's budget, whatever the target material)."""
    analysis = compose_cfg("analyze", tmp_path, "analysis=findings_cohesion", "data=cohesion").analysis
    friction = compose_cfg("train", tmp_path, "experiment=findings_friction", hydra_config=True).hydra.sweeper.points
    continued = {n for n in expand_points(OmegaConf.to_container(friction, resolve=True)) if n.startswith("continued")}
    assert {Path(p).name for p in analysis.methods["continued training"]} == continued and len(continued) == 3


# ----------------------------------------------------------------------------------------- checkpoint mismatches


@pytest.mark.parametrize(("sizes", "key", "ours", "theirs"), [
    ({"latent": 32}, "model.net.latent_dim", "16", "32"),
    ({"blocks": 3}, "model.net.num_message_passing", "2", "3"),
    ({"radius": 0.03}, "connectivity radius", "0.0225", "0.03"),
    ({"method": "film", "film": {"blocks": 1, "kappa_dim": 1}}, "model.method", "'finetune'", "'film'"),
])  # fmt: skip
def test_fine_tuning_from_a_checkpoint_of_another_architecture_is_refused_early(tmp_path, sizes, key, ours, theirs):
    ckpt = fake_checkpoint(tmp_path / "other.ckpt", **sizes)
    cfg = compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=1", f"model.pretrained={ckpt}")
    text = message(cfg, "train")
    assert f"model.pretrained={ckpt}" in text and key in text and f"{ours} here, {theirs} in the checkpoint" in text
    validate_config(compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=1",
                                f"model.pretrained={fake_checkpoint(tmp_path / 'same.ckpt')}"), "train")  # fmt: skip


def test_a_warm_start_of_a_plain_gns_from_another_architecture_is_refused_early(tmp_path):
    """model=gns with model.pretrained (a warm start) checks the checkpoint as the adaptation methods do."""
    ckpt = fake_checkpoint(tmp_path / "other.ckpt", latent=32)
    text = message(compose_cfg("train", tmp_path, *TINY, f"model.pretrained={ckpt}"), "train")
    assert f"model.pretrained={ckpt}" in text and "model.net.latent_dim = 16 here, 32 in the checkpoint" in text
    validate_config(compose_cfg("train", tmp_path, *TINY, f"model.pretrained={fake_checkpoint(tmp_path / 's.ckpt')}"),
                    "train")


@pytest.mark.parametrize(("sizes", "key", "ours", "theirs"), [
    ({"latent": 32}, "model.net.latent_dim", "16", "32"),
    ({"method": "film", "film": {"blocks": 1, "kappa_dim": 1}}, "model.method", "'pretrain'", "'film'"),
])  # fmt: skip
def test_a_baseline_stage_1_stand_in_of_another_architecture_is_refused_early(tmp_path, sizes, key, ours, theirs):
    base = [*TINY, "model=baseline", "data=friction"]
    ckpt = fake_checkpoint(tmp_path / "other.ckpt", **sizes)
    text = message(compose_cfg("train", tmp_path, *base, f"model.stage1.pretrained={ckpt}"), "train")
    assert f"model.stage1.pretrained={ckpt}" in text and key in text and f"{ours} here, {theirs} in the" in text
    validate_config(compose_cfg("train", tmp_path, *base,
                                f"model.stage1.pretrained={fake_checkpoint(tmp_path / 'same.ckpt')}"), "train")


def test_film_from_a_film_checkpoint_of_other_conditioner_sizes_is_refused(tmp_path):
    ckpt = fake_checkpoint(tmp_path / "film.ckpt", method="film", film={"blocks": 1, "kappa_dim": 1, "cond_hidden": 8})
    text = message(compose_cfg("train", tmp_path, *TINY, "model=film", "data=friction", "model.film.blocks=1",
                               f"model.pretrained={ckpt}"), "train")  # fmt: skip
    assert "model.film.cond_hidden = 64 here, 8 in the checkpoint" in text


def test_resuming_a_checkpoint_of_another_architecture_or_ablation_is_refused(tmp_path):
    other = fake_checkpoint(tmp_path / "wide.ckpt", latent=32)
    text = message(compose_cfg("train", tmp_path, *TINY, f"ckpt_path={other}"), "train")
    assert f"ckpt_path={other}" in text and "model.net.latent_dim = 16 here, 32 in the checkpoint" in text
    first = fake_checkpoint(tmp_path / "l1.ckpt", method="finetune", ablation={"layers": 1})
    pre = fake_checkpoint(tmp_path / "pre.ckpt")
    cfg = compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=2", f"model.pretrained={pre}",
                      f"ckpt_path={first}")  # fmt: skip
    assert "adaptation blocks = [0, 1] here, [0] in the checkpoint" in message(cfg, "train")
    validate_config(compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.blocks=[0]",
                                f"model.pretrained={pre}", f"ckpt_path={first}"), "train")  # fmt: skip


def test_a_reused_run_folder_with_another_architecture_is_refused_unless_auto_resume_is_off(tmp_path):
    """auto_resume: the run folder's own checkpoints/last.ckpt is what training would resume
    (tasks.train._resume_point)."""
    fake_checkpoint(tmp_path / "logs" / "run" / "checkpoints" / "last.ckpt", latent=32)
    text = message(compose_cfg("train", tmp_path, *TINY), "train")
    assert "auto_resume" in text and "model.net.latent_dim = 16 here, 32 in the checkpoint" in text
    validate_config(compose_cfg("train", tmp_path, *TINY, "auto_resume=false"), "train")


def write_metadata(folder: Path, **changes) -> None:
    folder.mkdir(parents=True, exist_ok=True)
    meta = {"bounds": [[0.0, 1.0], [0.0, 1.0]], "sequence_length": 20, "default_connectivity_radius": 0.0225, "dim": 2,
            "dt": 0.0025} | changes  # fmt: skip
    (folder / "metadata.json").write_text(json.dumps(meta))


@pytest.mark.parametrize(("dataset", "key", "ours", "theirs"), [
    ({"bounds": [[0.0, 2.0], [0.0, 1.0]]}, "bounds", "[[0.0, 2.0], [0.0, 1.0]]", "[[0.0, 1.0], [0.0, 1.0]]"),
    ({"default_connectivity_radius": 0.02}, "default_connectivity_radius", "0.02", "0.0225"),
    ({"dim": 3, "bounds": [[0.0, 1.0]] * 3}, "dim", "3", "2"),
])  # fmt: skip
def test_evaluating_or_inverting_on_a_dataset_of_other_dim_bounds_or_radius_is_refused(tmp_path, dataset, key, ours,
                                                                                        theirs):  # fmt: skip
    ckpt = fake_checkpoint(tmp_path / "model.ckpt")
    write_metadata(tmp_path / "data" / "smoke_cpu", **dataset)  # a foreign dataset (no plan): only its metadata
    for name in ("evaluate", "invert"):
        text = message(compose_cfg(name, tmp_path, "experiment=smoke", f"ckpt_path={ckpt}"), name)
        assert f"ckpt_path={ckpt}" in text and f"{key} of dataset_dir=" in text
        assert f"{ours} here, {theirs} in the checkpoint" in text
    write_metadata(tmp_path / "data" / "smoke_cpu")
    validate_config(compose_cfg("evaluate", tmp_path, "experiment=smoke", f"ckpt_path={ckpt}"), "evaluate")


def test_training_on_a_foreign_dataset_checks_the_pretrained_model_against_its_metadata(tmp_path):
    write_metadata(tmp_path / "data" / "smoke_cpu", default_connectivity_radius=0.03)
    ckpt = fake_checkpoint(tmp_path / "pre.ckpt")
    text = message(compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=1",
                               f"model.pretrained={ckpt}"), "train")  # fmt: skip
    assert "connectivity radius" in text and "0.03 here, 0.0225 in the checkpoint" in text and "metadata.json" in text


def test_sensitivity_of_two_different_architectures_is_refused(tmp_path):
    a, b = fake_checkpoint(tmp_path / "a.ckpt"), fake_checkpoint(tmp_path / "b.ckpt", latent=24)
    cfg = compose_cfg("analyze", tmp_path, f"analysis.pretrained={a}", f"analysis.finetuned={b}")
    assert "model.latent_dim" in message(cfg, "analyze") and "16 here, 24 in the checkpoint" in message(cfg, "analyze")
    validate_config(compose_cfg("analyze", tmp_path, f"analysis.pretrained={a}", f"analysis.finetuned={a}"), "analyze")


def test_a_missing_checkpoint_names_the_key(tmp_path, monkeypatch):
    import matgns.lit.checkpoints as checkpoints

    cfg = compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=1", "model.pretrained=best")
    # without a pretraining run `best` falls back to the shipped model, which does not fit these tiny sizes
    assert "model.pretrained=" + str(checkpoints.SHIPPED) in message(cfg, "train")
    monkeypatch.setattr(checkpoints, "SHIPPED", tmp_path / "no_shipped_model.ckpt")  # an installation without it
    with pytest.raises(FileNotFoundError, match="model.pretrained: ckpt_path=best: no best-"):
        validate_config(cfg, "train")


# ------------------------------------------------------------------------------------------- safe loading


class Payload:
    """Unpickling this runs code (creates ``marker``): what a malicious checkpoint would do."""

    def __init__(self, marker: Path):
        self.marker = marker

    def __reduce__(self):
        return (os.mkdir, (str(self.marker),))


def test_a_checkpoint_with_a_pickled_object_is_refused_without_running_it(tmp_path):
    marker = tmp_path / "code_ran"
    ckpt = fake_checkpoint(tmp_path / "evil.ckpt", extra={"callbacks": {"x": Payload(marker)}})
    for load in (load_checkpoint, load_module):
        with pytest.raises(UnsafeCheckpointError, match="holds pickled Python objects") as info:
            load(ckpt)
        assert ckpt in str(info.value) and "GLOBAL" in str(info.value) and "weights_only=False" in str(info.value)
    for name, overrides in (("train", [*TINY, "model=finetune", "ablation.layers=1", f"model.pretrained={ckpt}"]),
                            ("train", [*TINY, f"ckpt_path={ckpt}"]),  # before Lightning's resume opens it
                            ("evaluate", ["experiment=smoke", f"ckpt_path={ckpt}"])):  # fmt: skip
        text = message(compose_cfg(name, tmp_path, *overrides), name)
        assert "refused" in text and ckpt in text
    assert not marker.exists()  # nothing was executed
    torch.load(ckpt, weights_only=False)  # the object really runs code when unpickled unsafely
    assert marker.exists()


def test_a_truncated_checkpoint_is_a_clear_error(tmp_path):
    ckpt = Path(fake_checkpoint(tmp_path / "m.ckpt"))
    ckpt.write_bytes(ckpt.read_bytes()[:200])
    with pytest.raises(ValueError, match=re.escape(f"checkpoint {ckpt} is not a readable torch checkpoint")):
        load_module(str(ckpt))


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    """A real tiny training run: its Lightning checkpoint holds optimizer, loop and callback states too."""
    from matgns.tasks.train import run_train

    tmp = tmp_path_factory.mktemp("trained")
    result = run_train(compose_cfg("train", tmp, *tiny(steps=2, val_every=2, logger="csv")))
    return tmp, result["last_checkpoint"]


def test_our_real_checkpoints_load_weights_only_and_validate_for_resume_and_evaluation(trained):
    tmp, ckpt = trained
    raw = load_checkpoint(ckpt)
    assert {"state_dict", "optimizer_states", "callbacks", "loops", "hyper_parameters"} <= set(raw)
    module = load_module(ckpt)
    assert module.gns.config.latent_dim == 16 and module.gns.config.num_message_passing == 2
    assert raw["matgns_method"] == "pretrain" and type(module).__name__ == "PretrainModule"  # the recorded method
    validate_config(compose_cfg("train", tmp, *TINY, f"ckpt_path={ckpt}"), "train")
    validate_config(compose_cfg("evaluate", tmp, "experiment=smoke", f"ckpt_path={ckpt}"), "evaluate")
    text = message(compose_cfg("train", tmp, *TINY, "scale.model.latent_dim=32", f"ckpt_path={ckpt}"), "train")
    assert "model.net.latent_dim = 32 here, 16 in the checkpoint" in text
    # The dataset on disk is this preset's plan: material= is checked against it before the checkpoint is loaded.
    text = message(compose_cfg("evaluate", tmp, "experiment=smoke", f"ckpt_path={ckpt}", "material=30"), "evaluate")
    assert "material=30" in text and "varies none" in text
    # Another preset's plan on disk (data=friction here): only the data module can tell what it holds; not refused.
    validate_config(compose_cfg("evaluate", tmp, "experiment=smoke", f"ckpt_path={ckpt}", "data=friction",
                                "material=33"), "evaluate")  # fmt: skip


def test_a_resume_with_other_numerics_is_refused_unless_set_explicitly(trained, tmp_path):
    """The checkpoint records precision, compile and machine; a resume where ``auto`` would choose others (a run
    started on a CPU with native bf16, resumed on one without, or the other way round) is refused naming both;
    explicit settings pass. Both directions depend on this CPU, so the test writes the other one's numerics."""
    _, ckpt = trained
    raw = torch.load(ckpt, map_location="cpu", weights_only=True)
    numerics = raw["hyper_parameters"]["numerics"]
    assert set(numerics) == {"precision", "compile", "machine"} and numerics["precision"] == "32-true"
    fast = builders.native_bf16_cpu()  # what auto picks here: bf16 + compiled blocks, else float32 eager
    here = {"precision": "bf16-mixed", "compile": True} if fast else {"precision": "32-true", "compile": False}
    elsewhere = ({"precision": "32-true", "compile": False, "machine": "an EPYC with AVX2 only"} if fast else
                 {"precision": "bf16-mixed", "compile": True, "machine": "a Xeon with AMX"})  # fmt: skip
    written = {}
    for name, recorded in (("other", elsewhere), ("same", here | {"machine": "this one"})):
        raw["hyper_parameters"]["numerics"] = recorded
        written[name] = tmp_path / f"{name}.ckpt"
        torch.save(raw, written[name])
    tmp = tmp_path / "resume"
    auto = [*TINY, "scale.precision=auto", "scale.compile=auto"]
    text = message(compose_cfg("train", tmp, *auto, f"ckpt_path={written['other']}"), "train")
    compile_flag = str(elsewhere["compile"])
    assert f"trained with precision={elsewhere['precision']}, compile={compile_flag} on {elsewhere['machine']}" in text
    # how to continue as it started
    assert f"scale.precision={elsewhere['precision']} scale.compile={compile_flag.lower()}" in text
    # Set explicitly, the change is the user's: allowed (logged).
    validate_config(compose_cfg("train", tmp, *TINY, f"scale.precision={here['precision']}",
                                f"scale.compile={str(here['compile']).lower()}", f"ckpt_path={written['other']}"),
                    "train")  # fmt: skip
    # A checkpoint trained as auto chooses on this machine resumes under auto.
    validate_config(compose_cfg("train", tmp, *auto, f"ckpt_path={written['same']}"), "train")


# ------------------------------------------------------------------------------------- the real entry point


def run_script(tmp: Path, *overrides: str) -> tuple[subprocess.CompletedProcess, float]:
    cmd = [sys.executable, str(ROOT / "train.py"), f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
           f"hydra.run.dir={tmp / 'run'}", *overrides]  # fmt: skip
    start = time.perf_counter()
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120, cwd=tmp,
                          env=os.environ | {"PROJECT_ROOT": str(ROOT), "HYDRA_FULL_ERROR": "0"})  # fmt: skip
    return proc, time.perf_counter() - start


def test_train_script_with_a_bad_value_fails_fast_and_writes_nothing(tmp_path):
    proc, _ = run_script(tmp_path, *TINY, "data=friction", "data.source=[95.0,25.0]")
    assert proc.returncode != 0  # "fast": before any generation or training began (asserted below), not a timing
    assert "data.source holds 95.0: material.friction_angle=95.0 is outside the allowed range [0, 90)" in proc.stderr
    assert not (tmp_path / "data").exists()
    assert not list(tmp_path.glob("**/*.ckpt")) and not list(tmp_path.glob("**/*.h5"))


def test_train_script_with_an_unknown_preset_fails_with_hydras_list_of_options(tmp_path):
    proc, _ = run_script(tmp_path, "data=frictionn")
    assert proc.returncode != 0
    assert "Could not find 'data/frictionn'" in proc.stderr and "friction_cohesion" in proc.stderr
    assert not (tmp_path / "data").exists()


def test_compile_without_a_cxx_compiler_is_refused_at_start_up(tmp_path, monkeypatch):
    """Compiled blocks with no C++ compiler are refused before any work, naming the way out (scale.compile=false),
    instead of failing inside Inductor at the first step; scale.compile=auto needs one only where it compiles."""
    from matgns.tasks import builders, config_checks

    cfg = compose_cfg("train", tmp_path, "scale.compile=true")
    assert cfg.model.compile is True
    config_checks.check_compile(cfg)  # this machine has one
    monkeypatch.delenv("CXX", raising=False)
    monkeypatch.setattr(config_checks.shutil, "which", lambda name: None)
    with pytest.raises(ConfigError, match=r"model.compile=true \(from scale.compile\) needs a C\+\+ compiler.*"
                                          r"scale.compile=false"):  # fmt: skip
        config_checks.check_compile(cfg)
    config_checks.check_compile(compose_cfg("train", tmp_path, "scale.compile=false"))  # eager needs none
    auto = compose_cfg("train", tmp_path, "trainer.accelerator=cpu")
    assert auto.model.compile == "auto"
    monkeypatch.setattr(builders, "native_bf16_cpu", lambda: False)
    config_checks.check_compile(auto)  # auto on a CPU without native bf16: eager, no compiler needed
    monkeypatch.setattr(builders, "native_bf16_cpu", lambda: True)
    with pytest.raises(ConfigError, match=r"needs a C\+\+ compiler"):
        config_checks.check_compile(auto)
    with pytest.raises(ConfigError, match=r"model.compile='yes'.*allowed: true, false or auto"):
        config_checks.check_compile(compose_cfg("train", tmp_path, "scale.compile=yes"))


@pytest.mark.parametrize(("gpu", "native", "expected"), [
    (False, True, ("bf16-mixed", True)),   # AMX / AVX-512 BF16: the fastest mode measured (README "Training speed")
    (False, False, ("32-true", False)),    # bf16 emulated: 11x slower, compile 1.15x slower (measured, AVX2)
    (True, True, ("32-true", False)),      # a GPU: not measured, the reference numerics
])  # fmt: skip
def test_the_cpu_scale_speed_mode_is_chosen_for_the_machine_and_logged(tmp_path, monkeypatch, caplog, gpu, native,
                                                                      expected):  # fmt: skip
    """scale=cpu's precision / compile are ``auto``: bf16 + compile only on a CPU with native bfloat16; the
    decision is logged; an explicit setting is never changed."""
    from matgns.tasks import builders

    monkeypatch.setattr(builders, "native_bf16_cpu", lambda: native)
    monkeypatch.setattr(builders.torch.cuda, "is_available", lambda: gpu)
    caplog.set_level(logging.INFO, logger="matgns")
    cfg = compose_cfg("train", tmp_path)
    assert (cfg.trainer.precision, cfg.model.compile) == ("auto", "auto")
    builders.resolve_speed_mode(cfg)
    assert (cfg.trainer.precision, cfg.model.compile) == expected
    assert "speed mode: trainer.precision=auto, model.compile=auto -> trainer.precision=" in caplog.text
    caplog.clear()
    cfg = compose_cfg("train", tmp_path, "scale.precision=bf16-mixed", "scale.compile=false")
    builders.resolve_speed_mode(cfg)
    assert (cfg.trainer.precision, cfg.model.compile) == ("bf16-mixed", False) and "speed mode" not in caplog.text


def test_a_seeded_study_pattern_gives_one_checkpoint_per_seed_found(tmp_path):
    """analysis.study_methods with {seed} (the replicated findings studies): the folders of every seed in
    analysis.seeds that exists, as a list, per material; a seed not trained (yet) is left out."""
    from matgns.tasks.analyze import method_specs

    study = tmp_path / "study"
    for name in ("finetune_l1_phi20_s42", "finetune_l1_phi20_s43", "finetune_l10_phi40_s44"):
        (study / name).mkdir(parents=True)
    cfg = compose_cfg("analyze", tmp_path, "analysis=findings_layers", f"analysis.study_dir={study}")
    specs = method_specs(cfg)
    assert specs["first 1"] == {20.0: [str(study / "finetune_l1_phi20_s42"), str(study / "finetune_l1_phi20_s43")]}
    assert specs["first 10"] == {40.0: [str(study / "finetune_l10_phi40_s44")]} and "first 2" not in specs
    with pytest.raises(ValueError, match="has {seed} but analysis.seeds is empty"):
        method_specs(compose_cfg("analyze", tmp_path, "analysis=findings_layers", f"analysis.study_dir={study}",
                                 "analysis.seeds=[]"))  # fmt: skip


def test_analysis_only_keeps_the_named_methods_and_refuses_an_unknown_label(tmp_path):
    """analysis.only (a finding's analysis run in parts, benchmarks/findings.py PARTS): just those labels, in the
    preset's order; a label the analysis does not have is refused, naming the ones it has."""
    from matgns.tasks.analyze import method_specs

    base = ("analysis=findings_friction", "data=friction")
    specs = method_specs(compose_cfg("analyze", tmp_path, *base, "analysis.only=[FiLM,'continued training']"))
    assert list(specs) == ["FiLM", "continued training"] and len(specs["FiLM"]) == 3
    with pytest.raises(ValueError, match=r"analysis.only=\['Film'\]: \['Film'\]; allowed: .*'FiLM'"):
        method_specs(compose_cfg("analyze", tmp_path, *base, "analysis.only=[Film]"))
    with pytest.raises(ValueError, match="empty"):
        method_specs(compose_cfg("analyze", tmp_path, *base, "analysis.only=[]"))


def test_the_learning_rate_search_gives_every_method_the_same_grid(tmp_path):
    """experiment=findings_lr (issue 25's equal budgets): fine-tuning, FiLM and the baseline each over 1e-4, 3e-4
    and 1e-3 from the shipped model, the single-stage methods for 25 epochs and again (budget_*) at the findings'
    budget of 1,500 steps; every point a valid run."""
    base = compose_cfg("train", tmp_path, "experiment=findings_lr", hydra_config=True)
    points = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
    rates: dict[tuple, set] = {}
    for name, overrides in points.items():
        cfg = compose_cfg("train", tmp_path, "experiment=findings_lr", *overrides)
        validate_config(cfg, "train")
        budget = "steps" if name.startswith("budget_") or cfg.model.method == "baseline" else "epochs"
        rates.setdefault((cfg.model.method, budget), set()).add(float(cfg.model.optimizer.lr))
        assert cfg.model.epochs == (25 if budget == "epochs" else None)
        assert budget == "epochs" or cfg.model.max_steps == (1000 if cfg.model.method == "baseline" else 1500)
    assert rates == {(m, b): {1e-4, 3e-4, 1e-3} for m, b in (("finetune", "epochs"), ("film", "epochs"),
                                                             ("finetune", "steps"), ("film", "steps"),
                                                             ("baseline", "steps"))}  # fmt: skip
    assert len(points) == 15


def test_the_compute_time_study_runs_the_three_stages_of_the_papers_table(tmp_path):
    """experiment=findings_compute (finding C8): the shipped pretraining recipe, and fine-tuning and FiLM at the
    paper's 25 epochs, in one study (timings compare only within one machine); every point a valid run."""
    base = compose_cfg("train", tmp_path, "experiment=findings_compute", hydra_config=True)
    points = expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
    seen = {}
    for overrides in points.values():
        cfg = compose_cfg("train", tmp_path, "experiment=findings_compute", *overrides)
        validate_config(cfg, "train")
        seen[cfg.model.method] = cfg
    assert set(seen) == {"pretrain", "finetune", "film"}
    assert seen["pretrain"].model.max_steps == 11000 and seen["pretrain"].model.epochs is None
    assert seen["pretrain"].model.pretrained is None  # from scratch, not a warm start
    assert seen["finetune"].model.epochs == seen["film"].model.epochs == 25


def test_fine_tuning_with_wall_nodes_from_a_model_trained_without_them_is_refused(tmp_path):
    """model.net.wall_nodes changes what the network sees (walls as neighbours), not its parameters: a checkpoint
    trained without them would load and silently see other inputs, so the check names it."""
    ckpt = fake_checkpoint(tmp_path / "plain.ckpt")
    cfg = compose_cfg("train", tmp_path, *TINY, "model=finetune", "ablation.layers=1", f"model.pretrained={ckpt}",
                      "model.net.wall_nodes=true")  # fmt: skip
    assert "model.net.wall_nodes = True here, False in the checkpoint" in message(cfg, "train")


@pytest.mark.parametrize("study", sorted(p.stem for p in (ROOT / "conf" / "experiment").glob("*.yaml")
                                         if p.stem.startswith(("findings_", "paper_"))))  # fmt: skip
def test_a_study_point_whose_check_rollout_leaves_the_box_is_a_result_not_a_failed_trial(tmp_path, study):
    """Every study preset records a failed final check instead of failing the trial (its analysis rolls every model
    out on the test columns), and tells its sweeper the checkpoint monitor's score."""
    cfg = compose_cfg("train", tmp_path, f"experiment={study}")
    assert cfg.final_check_required is False and cfg.optimized_metric == "val/checkpoint_score"
