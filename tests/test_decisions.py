"""Settings that used to be overridden silently: each is now refused, or decided with a log line that says so."""

from __future__ import annotations

import json
import logging
import os
from pathlib import Path

import pytest
from omegaconf import OmegaConf
from tiny import compose_train, tiny

from matgns.tasks.builders import offline_wandb
from matgns.tasks.train import optimized_metric, run_train, sweeper_needs_value
from matgns.workflows import training


def _wandb_cfg(offline: bool):
    return OmegaConf.create({"logger": {"wandb": {"offline": offline}}})


def test_wandb_goes_online_only_with_credentials_honours_netrc_and_never_sets_wandb_mode(tmp_path, monkeypatch,
                                                                                         caplog):  # fmt: skip
    for key in ("WANDB_API_KEY", "WANDB_MODE", "WANDB_BASE_URL"):
        monkeypatch.delenv(key, raising=False)
    netrc = tmp_path / "netrc"
    monkeypatch.setenv("NETRC", str(netrc))  # absent: no login
    caplog.set_level(logging.INFO, logger="matgns")

    cfg = _wandb_cfg(offline=False)
    offline_wandb(cfg, tmp_path)
    assert cfg.logger.wandb.offline is True  # no key, no login: offline, and said so
    assert "no credentials" in caplog.text and "logs offline" in caplog.text
    assert any(r.levelno == logging.WARNING for r in caplog.records)
    assert "WANDB_MODE" not in os.environ

    caplog.clear()
    netrc.write_text("machine api.wandb.ai\n  login user\n  password " + "k" * 40 + "\n")  # what `wandb login` writes
    cfg = _wandb_cfg(offline=False)
    offline_wandb(cfg, tmp_path)
    assert cfg.logger.wandb.offline is False and "online" in caplog.text and str(netrc) in caplog.text
    assert "WANDB_MODE" not in os.environ

    caplog.clear()
    netrc.write_text("machine other.host\n  login user\n  password x\n")  # a login for another host does not count
    cfg = _wandb_cfg(offline=False)
    offline_wandb(cfg, tmp_path)
    assert cfg.logger.wandb.offline is True
    caplog.clear()
    monkeypatch.setenv("WANDB_API_KEY", "k" * 40)
    cfg = _wandb_cfg(offline=False)
    offline_wandb(cfg, tmp_path)
    assert cfg.logger.wandb.offline is False and "WANDB_API_KEY" in caplog.text

    caplog.clear()
    cfg = _wandb_cfg(offline=True)  # the default stays offline even with a key, and says so
    offline_wandb(cfg, tmp_path)
    assert cfg.logger.wandb.offline is True and "offline (logger.wandb.offline=true)" in caplog.text
    assert "WANDB_MODE" not in os.environ


# ------------------------------------------------------------------------------------- the end of a training run


@pytest.fixture(scope="module")
def shared(tmp_path_factory):
    """One folder for this module's tiny runs: the smoke dataset is generated once, each run has its own folder."""
    return tmp_path_factory.mktemp("decisions")


def test_a_run_shorter_than_one_validation_interval_validates_at_its_end(shared):
    """``model=film data=cohesion scale.train.adapt_max_steps=60`` (interval 1000) used to end with no validation,
    no best checkpoint and a KeyError for optimized_metric: every run now validates after its last step."""
    result = run_train(compose_train(shared, tiny(steps=4, val_every=10, logger="none"), run="train/short"))
    assert result["global_step"] == 4 and result["validation_split"] == "valid"
    assert "val/rollout_mse" in result["metrics"] and result["best_score"] is not None
    assert Path(result["best_checkpoint"]).name == "best-4.ckpt" and Path(result["best_checkpoint"]).is_file()
    assert optimized_metric(result, "val/checkpoint_score", required=True) == pytest.approx(result["best_score"])
    assert result["monitor"] == "val/checkpoint_score"


def test_a_metric_never_logged_is_required_only_by_a_sweeper(caplog):
    summary = {"monitor": "val/rollout_mse", "best_score": None, "metrics": {"train/loss": 0.5}}
    caplog.set_level(logging.WARNING, logger="matgns")
    assert optimized_metric(summary, "val/other") is None and "no sweeper reads it" in caplog.text
    with pytest.raises(KeyError, match="val/other"):
        optimized_metric(summary, "val/other", required=True)
    assert not sweeper_needs_value()  # no Hydra run here: nobody reads the value


def _failed_check(module, datamodule, steps):
    return {"steps": 3, "failure": {"reason": "outside the bounds", "step": 3, "count": 1}}


def test_a_failed_final_check_fails_the_run_after_writing_it_unless_opted_out(shared, monkeypatch, caplog):
    monkeypatch.setattr(training, "final_check", _failed_check)
    cfg = compose_train(shared, tiny(steps=2, val_every=2, final_check=5, logger="none"), run="train/check")
    with pytest.raises(training.FinalCheckError, match="final check failed.*outside the bounds.*final_check_required"):
        run_train(cfg)
    run = shared / "logs" / "train" / "check"
    summary = json.loads((run / training.SUMMARY_FILE).read_text())
    assert summary["final_rollout"]["failure"]["reason"] == "outside the bounds"
    assert (run / "checkpoints" / "last.ckpt").is_file() and summary["best_checkpoint"]

    caplog.set_level(logging.WARNING, logger="matgns")
    cfg = compose_train(shared, tiny(steps=2, val_every=2, final_check=5, logger="none"), "final_check_required=false",
                        run="train/check_optional")  # fmt: skip
    result = run_train(cfg)
    assert result["final_rollout"]["failure"] is not None and "the run still succeeds" in caplog.text


def test_baseline_stage_2_says_when_it_starts_from_stage_1s_last_checkpoint(tmp_path, caplog):
    """Without a validation (hence no best checkpoint) stage 2 starts from stage 1's last one, and says so."""
    caplog.set_level(logging.INFO, logger="matgns")
    small = ["model.stage1.data.splits.train.per_value=2", "model.stage1.data.splits.valid.per_value=1",
             "model.stage1.data.splits.test.per_value=1"]  # fmt: skip
    cfg = compose_train(tmp_path, tiny(steps=2, logger="none"), "model=baseline", "data=friction",
                        "model.stage1.max_steps=2", "+trainer.limit_val_batches=0",
                        "scale.train.checkpoint_every_n_steps=1", *small)  # fmt: skip
    result = run_train(cfg)
    stage1 = json.loads((Path(result["output_dir"]) / "stage1" / training.SUMMARY_FILE).read_text())
    assert not stage1["best_checkpoint"] and result["initialized_from"] == stage1["last_checkpoint"]
    assert result["initialized_from_kind"] == "last"
    assert any(r.levelno == logging.WARNING and "LAST checkpoint" in r.getMessage() for r in caplog.records)


def test_the_run_description_names_the_training_options_beyond_the_reference():
    from matgns.tasks.train import training_options

    assert training_options({"pushforward": {"probability": 0.0}, "mirror": 0.0, "net": {"wall_nodes": False}}) == ""
    text = training_options({"pushforward": {"probability": 0.25, "steps": 2}, "mirror": 0.5,
                             "net": {"wall_nodes": True}})  # fmt: skip
    assert text == ("push-forward on 25% of the steps (2 frame(s), model.pushforward); mirror augmentation of 50% of "
                    "the samples (model.mirror); walls as nodes (model.net.wall_nodes)")  # fmt: skip
