"""End to end on a tiny dataset: train (Hydra compose, in process), reload, evaluate (the real entry point)."""

from __future__ import annotations

import errno
import json
import os
import signal
import socket
import subprocess
import sys
from pathlib import Path

import faults
import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir
from tiny import compose_train as tiny_compose
from tiny import tiny
from wandb_files import read_run, run_folders

from matgns.data.store import TrajectoryStore
from matgns.lit import GNSModule
from matgns.tasks.train import run_train

ROOT = Path(__file__).resolve().parents[1]
TINY = [*tiny(final_check=10, logger=None), "trainer.log_every_n_steps=1"]


def compose_train(tmp: Path, *overrides: str):
    return tiny_compose(tmp, TINY, *overrides)


@pytest.fixture(scope="module")
def trained(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("e2e")
    result = run_train(compose_train(tmp, "logger=csv"))
    return tmp, result


def test_train_generates_the_missing_dataset_trains_and_checks_a_rollout(trained):
    tmp, result = trained
    assert (tmp / "data" / "smoke_cpu" / "train.h5").exists()
    assert Path(result["last_checkpoint"]).exists() and Path(result["best_checkpoint"]).exists()
    assert result["final_rollout"]["failure"] is None and result["final_rollout"]["steps"] == 10
    metrics = (tmp / "logs" / "train" / "run" / "csv" / "version_0" / "metrics.csv").read_text()
    for key in ("train/loss", "val/rollout_mse", "val/one_step_acc_mse", "val/one_step_pos_mse", "val/rollout_mse_h5",
                "val/energy_error_kinetic", "val/energy_error_potential"):
        assert key in metrics
    assert list((tmp / "logs" / "train" / "run" / "media").glob("rollout_step*.png"))


def test_reloaded_checkpoint_predicts_identically(trained):
    _, result = trained
    ckpt = result["last_checkpoint"]
    a = GNSModule.load_from_checkpoint(ckpt, map_location="cpu").gns.eval()
    b = GNSModule.load_from_checkpoint(ckpt, map_location="cpu").gns.eval()
    with TrajectoryStore(Path(ckpt).parents[4] / "data" / "smoke_cpu" / "valid.h5") as store:
        traj = store.read(0)
    seq = torch.as_tensor(traj.positions[:6]).transpose(0, 1)
    types = torch.as_tensor(traj.particle_type)
    batch = torch.zeros(len(types), dtype=torch.long)
    with torch.no_grad():
        assert torch.equal(a(seq, types, batch), b(seq, types, batch))
    assert a.config.connectivity_radius == pytest.approx(0.0225)
    torch.testing.assert_close(a.bounds, torch.tensor([[0.0, 1.0], [0.0, 1.0]]))


def test_wandb_logger_runs_offline_without_network(tmp_path, monkeypatch):
    """The default loggers (csv + wandb) train with no key, no login and no network. Nothing here says offline:
    conftest's ``WANDB_MODE=offline`` is removed, no netrc holds a key, wandb's server and every proxy point at a
    closed local port, and this process may not resolve or connect to anything but this machine."""
    for key in ("WANDB_MODE", "WANDB_API_KEY", "WANDB_DISABLED", "WANDB_OFFLINE"):
        monkeypatch.delenv(key, raising=False)
    (tmp_path / "netrc").write_text("")
    monkeypatch.setenv("NETRC", str(tmp_path / "netrc"))
    monkeypatch.setenv("WANDB_CONFIG_DIR", str(tmp_path / "wandb_config"))
    closed = "http://127.0.0.1:9"  # the discard port: nothing listens there
    for key in ("WANDB_BASE_URL", "HTTP_PROXY", "HTTPS_PROXY", "http_proxy", "https_proxy"):
        monkeypatch.setenv(key, closed)
    attempts: list = []
    local = {"localhost", "127.0.0.1", "::1", "", None}
    real_connect, real_getaddrinfo = socket.socket.connect, socket.getaddrinfo

    def connect(sock, address):
        if sock.family != socket.AF_UNIX and address[0] not in local:
            attempts.append(address)
            raise OSError(errno.ENETUNREACH, f"test: no network ({address})")
        return real_connect(sock, address)

    def getaddrinfo(host, *args, **kwargs):
        if host not in local:
            attempts.append(host)
            raise socket.gaierror(socket.EAI_NONAME, f"test: no network ({host})")
        return real_getaddrinfo(host, *args, **kwargs)

    monkeypatch.setattr(socket.socket, "connect", connect)
    monkeypatch.setattr(socket, "getaddrinfo", getaddrinfo)
    cfg = compose_train(tmp_path, "logger=default", "scale.train.max_steps=2", "scale.train.val_check_interval=2")
    result = run_train(cfg)
    assert Path(result["last_checkpoint"]).exists()
    assert list((tmp_path / "logs" / "train" / "run" / "wandb").glob("offline-run-*/run-*.wandb"))
    assert attempts == []


def test_evaluate_script_writes_metrics_rollouts_plots_and_gifs(trained, tmp_path):
    tmp, result = trained
    out = tmp_path / "eval"
    cmd = [sys.executable, str(ROOT / "evaluate.py"), "experiment=smoke", f"paths.data_dir={tmp / 'data'}",
           f"ckpt_path={result['last_checkpoint']}", f"hydra.run.dir={out}", "split=test", "render_count=1",
           "save_pkl=true"]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=os.environ | {"PROJECT_ROOT": str(ROOT)})
    assert run.returncode == 0, run.stderr[-3000:]
    report = json.loads((out / "metrics.json").read_text())
    assert len(report["trajectories"]) == 1
    row = report["trajectories"][0]
    assert row["rollout_steps"] == 15 and np.isfinite(row["rollout_mse"]) and "rollout_mse_h10" in row
    assert (out / "metrics.csv").read_text().startswith("name,") and "exit_walls" in row
    assert "all_full_length_in_box" in report["summary"]
    with TrajectoryStore(out / "rollouts.h5") as store:
        assert store.read(0).positions.shape[0] == 21  # 20 frames plus the initial one
    assert (out / "runout_height.png").stat().st_size > 0
    assert list(out.glob("rollout_*.gif")) and list(out.glob("rollout_*.pkl"))
    assert "rollout MSE" in run.stdout and "deposit-length error" in run.stdout
    # The run in wandb (offline): job_type evaluate, the bar's numbers, the per-trajectory table, figure and GIF.
    [folder] = run_folders(out / "wandb")
    logged = read_run(folder)
    assert logged["run"]["job_type"] == "evaluate"
    assert logged["summary"]["rollout_mse"] == pytest.approx(report["summary"]["rollout_mse"])
    assert "deposit_length_error_median" in logged["summary"]
    assert logged["summary"]["trajectories/_type"] == "table-file" and logged["summary"]["trajectories/nrows"] == 1
    assert {"runout_height/_type", f"rollout_{row['name']}/_type"} <= set(logged["summary"])


def test_debug_fast_dev_run(tmp_path):
    result = run_train(compose_train(tmp_path, "debug=fdr"))
    assert "final_rollout" not in result


def backbone(state: dict) -> dict:
    return {k: v for k, v in state.items() if k.startswith("gns.") and not k.startswith("gns.film.")}


@pytest.mark.parametrize("method", ["finetune", "film"])
def test_adaptation_methods_train_only_their_parameters(trained, tmp_path, method):
    """model=finetune (first block) and model=film (conditioner) from the pretrained checkpoint on friction data."""
    _, pre = trained
    extra = ["ablation.layers=1"] if method == "finetune" else []
    cfg = compose_train(tmp_path, f"model={method}", "data=friction", f"model.pretrained={pre['last_checkpoint']}",
                        "logger=csv", *extra)  # fmt: skip
    result = run_train(cfg)
    pretrained = torch.load(pre["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    adapted = torch.load(result["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    module = GNSModule.load_from_checkpoint(result["last_checkpoint"], map_location="cpu")
    if method == "finetune":
        block = sum(p.numel() for p in module.gns.processor[0].parameters())
        assert result["trainable_parameters"] == block
        changed = {k for k in backbone(adapted) if not torch.equal(adapted[k], pretrained[k])}
        assert changed and all(k.startswith("gns.processor.0.") for k in changed)
    else:
        assert result["trainable_parameters"] == sum(p.numel() for p in module.gns.film.parameters())
        assert all(torch.equal(v, pretrained[k]) for k, v in backbone(adapted).items())
        assert module.hparams["material"]["keys"] == ["tan_phi"]
        assert module.gns.film_config.blocks == 1


def test_a_plain_gns_warm_starts_from_a_checkpoints_weights_with_a_fresh_schedule(trained, tmp_path):
    """model=gns with model.pretrained (issue 24's learning-rate lever): the network starts as the checkpoint's, the
    loop and schedule start at step 0 at the configured rate (a resume would restore the old rates), the parent is
    recorded; a checkpoint with added modules (FiLM) is refused before training."""
    _, pre = trained
    cfg = compose_train(tmp_path, f"model.pretrained={pre['last_checkpoint']}", "model.optimizer.lr=1e-12",
                        "model.optimizer.lr_min=1e-13", "model.max_steps=2", "final_check_steps=0",
                        "logger=csv")  # fmt: skip
    result = run_train(cfg)
    assert result["global_step"] == 2
    parent = torch.load(pre["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    warm = torch.load(result["last_checkpoint"], map_location="cpu", weights_only=False)
    drift = max((warm["state_dict"][k] - v).abs().max().item() for k, v in backbone(parent).items())
    assert drift < 1e-6  # 2 steps at lr 1e-12 from the parent's weights (from scratch: O(0.1))
    assert warm["hyper_parameters"]["parent"]["path"] == str(Path(pre["last_checkpoint"]).resolve())
    assert warm["lr_schedulers"][0]["base_lrs"] == [1e-12]
    scratch = run_train(compose_train(tmp_path / "scratch", "model.max_steps=2", "final_check_steps=0"))
    fresh = torch.load(scratch["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    assert max((fresh[k] - v).abs().max().item() for k, v in backbone(parent).items()) > 1e-3
    film = run_train(compose_train(tmp_path / "film", "model=film", "data=friction", "model.max_steps=2",
                                   f"model.pretrained={pre['last_checkpoint']}", "final_check_steps=0"))  # fmt: skip
    refused = r"model.pretrained=.*does not fit this config: model.method = 'pretrain' here, 'film'"
    with pytest.raises(Exception, match=refused):
        run_train(compose_train(tmp_path / "bad", f"model.pretrained={film['last_checkpoint']}", "model.max_steps=1"))


def test_an_epoch_budget_trains_that_many_passes_over_the_samples(trained, tmp_path, caplog):
    """model.epochs (the paper adapts for 25 epochs; issue 25's equal budgets): ceil(epochs x samples / batch)
    optimiser steps, whatever model.max_steps says, and the decision logged."""
    import logging
    import math

    _, pre = trained
    cfg = compose_train(tmp_path, "model=finetune", "data=friction", f"model.pretrained={pre['last_checkpoint']}",
                        "ablation.layers=1", "model.epochs=0.5", "final_check_steps=0")  # fmt: skip
    with caplog.at_level(logging.INFO, logger="matgns"):
        result = run_train(cfg)
    (line,) = [r.getMessage() for r in caplog.records if r.getMessage().startswith("model.epochs=0.5")]
    import re

    samples, batch = map(int, re.search(r"over (\d+) training samples in steps of (\d+)", line).groups())
    assert result["global_step"] == math.ceil(0.5 * samples / batch) != int(cfg.model.max_steps)
    with pytest.raises(Exception, match=r"model.epochs=2 with model=baseline: .* allowed: model.epochs=null"):
        run_train(compose_train(tmp_path / "b", "model=baseline", "data=friction", "model.epochs=2"))


def test_film_conditions_on_a_vector_kappa(trained, tmp_path):
    """data=friction_cohesion: kappa = (norm tan phi, norm c), one conditioner for both; the backbone is frozen."""
    _, pre = trained
    cfg = compose_train(tmp_path, "model=film", "data=friction_cohesion", f"model.pretrained={pre['last_checkpoint']}",
                        "logger=csv", "model.film.blocks=2")  # fmt: skip
    result = run_train(cfg)
    module = GNSModule.load_from_checkpoint(result["last_checkpoint"], map_location="cpu")
    assert module.hparams["material"]["keys"] == ["tan_phi", "cohesion"]
    assert module.gns.film_config.kappa_dim == 2
    mean_c, _ = module.hparams["material"]["normalization"]["cohesion"]
    assert mean_c == pytest.approx(0.5)  # kPa: distinct source values 0, 1 and 0.5
    pretrained = torch.load(pre["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    adapted = torch.load(result["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    assert all(torch.equal(v, pretrained[k]) for k, v in backbone(adapted).items())
    last = [k for k in adapted if k.startswith("gns.film.film_mlp.linears.") and k.endswith(".weight")][-1]
    assert adapted[last].abs().max() > 0  # the conditioner trained away from its identity (zero) start


def test_sensitivity_analysis_of_a_full_fine_tuning(trained, tmp_path):
    from matgns.tasks.analyze import run_analyze

    _, pre = trained
    full = ["ablation.layers=2", "ablation.encoder=true", "ablation.decoder=true"]
    cfg = compose_train(tmp_path, "model=finetune", *full, f"model.pretrained={pre['last_checkpoint']}", "logger=csv")
    tuned = run_train(cfg)
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        acfg = compose("analyze", overrides=[f"analysis.pretrained={pre['last_checkpoint']}",
                                             f"analysis.finetuned={tuned['last_checkpoint']}",
                                             f"paths.output_dir={tmp_path / 'analysis'}"])  # fmt: skip
    result = run_analyze(acfg)
    # The reported fraction, recomputed here from the two checkpoints over the network's parameters (not its
    # normalisation buffers): the fewest parameters whose |delta theta|, largest first, add up to 85 % of the total
    # update. Exact: the same float64 sums of the same numbers, and k / n is a ratio of two counts.
    net = GNSModule.load_from_checkpoint(pre["last_checkpoint"], map_location="cpu").gns
    names = [f"gns.{name}" for name, _ in net.named_parameters()]
    before = torch.load(pre["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    after = torch.load(tuned["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    delta = torch.cat([(after[k].double() - before[k].double()).abs().flatten() for k in names])
    ordered = delta.sort(descending=True).values.cumsum(0)
    needed = int((ordered < 0.85 * ordered[-1]).sum()) + 1
    assert result["parameters"] == len(delta) == sum(p.numel() for p in net.parameters())
    assert result["total_update"] == pytest.approx(float(ordered[-1]), rel=1e-12)
    assert result["fraction_for_share"] == needed / len(delta)
    # Six Adam steps move most parameters by a similar amount, so 85 % of the update takes well over a few
    # parameters but fewer than 85 % of them (measured: 0.46); a uniform update would need exactly 0.85.
    assert 0.1 < result["fraction_for_share"] < 0.85
    assert set(result["components"]) >= {"encoder.node", "block0.edge", "block1.node", "decoder"}
    # Provenance: the fine-tuning records its parent (path, sha256) in its checkpoint and summary ...
    from matgns.lit.checkpoints import file_sha256, read_hparams

    parent = read_hparams(tuned["last_checkpoint"])["parent"]
    assert parent["sha256"] == file_sha256(pre["last_checkpoint"]) == tuned["parent"]["sha256"]
    assert result["checkpoints"]["pretrained"]["sha256"] == parent["sha256"]
    # ... and the analysis refuses to measure the update against any other checkpoint (here the fine-tuned one).
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        wrong = compose("analyze", overrides=[f"analysis.pretrained={tuned['last_checkpoint']}",
                                              f"analysis.finetuned={tuned['last_checkpoint']}",
                                              f"paths.output_dir={tmp_path / 'analysis2'}"])  # fmt: skip
    with pytest.raises(ValueError, match=r"started from .* not from analysis.pretrained=.*set analysis.pretrained="):
        run_analyze(wrong)
    assert (tmp_path / "analysis" / "sensitivity_cdf.png").exists()


SMALL_STAGE1 = ["model.stage1.data.splits.train.per_value=2", "model.stage1.data.splits.valid.per_value=1",
                "model.stage1.data.splits.test.per_value=1"]  # fmt: skip


def test_baseline_trains_two_stages_and_resumes_without_redoing_them(tmp_path):
    """model=baseline: stage 1 on phi = 30 (pretraining data), stage 2 on the friction sources, material as a node
    input normalised on the sources. A second run, SIGKILLed in stage 2 right after its step-4 checkpoint
    (tests/faults.py), is rerun in its folder: stage 1 is not run again, stage 2 resumes from that checkpoint and
    ends with the uninterrupted run's weights, bit for bit."""
    overrides = ["model=baseline", "data=friction", "logger=csv", "model.stage1.max_steps=3", *SMALL_STAGE1,
                 "scale.train.checkpoint_every_n_steps=2", "+callbacks.kill._target_=faults.KillAfterCheckpoint",
                 "+callbacks.kill.step=4"]  # fmt: skip
    result = run_train(compose_train(tmp_path, *overrides))
    run = Path(result["output_dir"])
    stage1 = json.loads((run / "stage1" / "train_summary.json").read_text())
    assert stage1["global_step"] == 3 and "pretrain_cpu" in stage1["data"] and stage1["converged"] is False
    assert result["stage"] == "stage2" and result["global_step"] == 6 and "smoke_cpu" in result["data"]
    assert result["initialized_from"] == stage1["best_checkpoint"] and Path(result["last_checkpoint"]).exists()
    assert result["resumed_from"] is None
    from matgns.lit.checkpoints import file_sha256

    assert result["parent"]["sha256"] == file_sha256(stage1["best_checkpoint"])  # provenance of stage 2
    module = GNSModule.load_from_checkpoint(result["last_checkpoint"], map_location="cpu")
    assert module.gns.config.material_dim == 1
    mean, std = module.hparams["material"]["normalization"]["tan_phi"]
    tans = np.tan(np.radians([20.0, 25.0, 35.0, 40.0]))
    assert mean == pytest.approx(tans.mean()) and std == pytest.approx(tans.std(), rel=0.2)

    killed = tmp_path / "logs" / "train" / "killed"
    cmd = [sys.executable, str(ROOT / "train.py"), *TINY, *overrides, f"paths.data_dir={tmp_path / 'data'}",
           f"paths.log_dir={tmp_path / 'logs'}", f"hydra.run.dir={killed}", "generate_if_missing=false"]  # fmt: skip
    env = os.environ | {"PROJECT_ROOT": str(ROOT), "PYTHONPATH": str(ROOT / "tests"),
                        faults.KILL_IN: str(killed / "stage2")}  # fmt: skip
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=env, start_new_session=True)
    assert proc.returncode == -signal.SIGKILL, proc.stderr[-3000:]
    last = killed / "stage2" / "checkpoints" / "last.ckpt"
    assert torch.load(last, map_location="cpu", weights_only=False)["global_step"] == 4
    assert not (killed / "stage2" / "train_summary.json").exists()
    stage1_before = (killed / "stage1" / "train_summary.json").read_text()

    again = run_train(tiny_compose(tmp_path, TINY, *overrides, run="train/killed"))
    assert (killed / "stage1" / "train_summary.json").read_text() == stage1_before  # not rerun
    assert again["resumed_from"] == str(last) and again["global_step"] == 6
    whole = torch.load(result["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    resumed = torch.load(again["last_checkpoint"], map_location="cpu", weights_only=True)["state_dict"]
    assert set(resumed) == set(whole) and all(torch.equal(resumed[k], whole[k]) for k in whole)


def test_a_pretrained_model_stands_in_for_the_baselines_stage_1_predicting_what_it_predicts(trained, tmp_path):
    """model.stage1.pretrained: no stage 1 is trained; stage 2 starts from the pretrained network with zero weight on
    the material input, so before any step it predicts exactly what the pretrained model does, at every material."""
    from matgns.lit.checkpoints import load_module, load_pretrained_adding_material_input

    _, pre = trained
    overrides = ["model=baseline", "data=friction", "logger=csv", f"model.stage1.pretrained={pre['last_checkpoint']}",
                 "model.max_steps=2", "scale.train.checkpoint_every_n_steps=2"]  # fmt: skip
    result = run_train(compose_train(tmp_path, *overrides))
    run = Path(result["output_dir"])
    assert not (run / "stage1").exists() and result["stage"] == "stage2" and result["global_step"] == 2
    assert result["initialized_from"] == pre["last_checkpoint"]
    assert result["initialized_from_kind"] == "model.stage1.pretrained"

    baseline = load_module(result["last_checkpoint"]).eval()  # the architecture, re-initialised from the pretraining
    load_pretrained_adding_material_input(baseline, pre["last_checkpoint"])
    pretrained = load_module(pre["last_checkpoint"]).gns.eval()
    assert baseline.gns.config.material_dim == 1 and pretrained.config.material_dim == 0
    torch.manual_seed(0)
    seq = 0.3 + 0.4 * torch.rand(40, 6, 2)
    types, batch = torch.full((40,), 6), torch.zeros(40, dtype=torch.long)
    with torch.no_grad():
        want = pretrained(seq, types, batch)
        for kappa in (-3.0, 0.0, 7.5):
            got = baseline.gns(seq, types, batch, material=torch.tensor([[kappa]]))
            torch.testing.assert_close(got, want, rtol=0, atol=0)
    with pytest.raises(ValueError, match="does not widen by the 1 material input"):
        load_pretrained_adding_material_input(baseline, result["last_checkpoint"])  # it has the material input already


def test_update_magnitude_callback_logs_where_a_fine_tuning_moves(trained, tmp_path):
    """ablation.layers=1: all of the update is in block 0, and it grows from zero."""
    import csv

    _, pre = trained
    cfg = compose_train(tmp_path, "model=finetune", "ablation.layers=1", f"model.pretrained={pre['last_checkpoint']}",
                        "logger=csv", "callbacks.update_magnitude.every_n_steps=2")  # fmt: skip
    run_train(cfg)
    with open(tmp_path / "logs" / "train" / "run" / "csv" / "version_0" / "metrics.csv") as f:
        rows = [r for r in csv.DictReader(f) if r.get("update/total")]
    assert [int(r["step"]) for r in rows] == [2, 4, 6]
    totals = [float(r["update/total"]) for r in rows]
    assert 0 < totals[0] < totals[-1]
    assert all(float(r["update/share/block0"]) == pytest.approx(1.0) for r in rows)
    assert all(float(r["update/share/block1"]) == 0.0 and float(r["update/share/decoder"]) == 0.0 for r in rows)
    assert all(0 < float(r["update/fraction_85"]) < 1 for r in rows)


def test_evaluate_in_bf16_stays_close_to_float32(trained, tmp_path):
    from matgns.tasks.config_checks import ConfigError
    from matgns.tasks.evaluate import run_evaluate

    tmp, result = trained

    def evaluate(precision: str) -> dict:
        overrides = ["experiment=smoke", f"paths.data_dir={tmp / 'data'}", f"ckpt_path={result['last_checkpoint']}",
                     "render_count=0", f"paths.output_dir={tmp_path / precision}", f"precision={precision}"]
        with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
            cfg = compose("evaluate", overrides=overrides)
        return run_evaluate(cfg)["summary"]

    fp32, bf16 = evaluate("32"), evaluate("bf16")
    assert np.isfinite(bf16["rollout_mse"]) and bf16["one_step_acc_mse"] != fp32["one_step_acc_mse"]  # bf16 ran
    assert bf16["one_step_acc_mse"] == pytest.approx(fp32["one_step_acc_mse"], rel=0.1)
    with pytest.raises(ConfigError, match="precision='fp8'; allowed: 32, bf16"):
        evaluate("fp8")
