"""Settings that used to be overridden silently: each is now refused, or decided with a log line that says so."""

from __future__ import annotations

import logging
import os

from omegaconf import OmegaConf

from matgns.cli import offline_wandb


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
