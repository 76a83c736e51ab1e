"""An Optuna sweep killed (SIGKILL, the whole process group) in the middle of a trial resumes from its sqlite
storage: finished trials are kept and not run again, the killed trial is marked failed and its parameters run
again, and the study ends with ``n_trials`` complete trials."""

from __future__ import annotations

import csv
import json
import os
import signal
import sqlite3
import subprocess
import sys
from pathlib import Path

import faults
import optuna
import pytest
import torch
from optuna.trial import TrialState
from tiny import tiny

from matgns.workflows import sweeps

ROOT = Path(__file__).resolve().parents[1]


def trial_states(db: Path) -> dict[int, str]:
    """The storage as another process sees it while the sweep runs (read-only; empty until Optuna made it)."""
    if not db.exists():
        return {}
    try:
        with sqlite3.connect(f"file:{db}?mode=ro", uri=True, timeout=5) as con:
            return dict(con.execute("SELECT number, state FROM trials"))
    except sqlite3.OperationalError:  # the tables are being created
        return {}


KILL_STEP = 4  # trial 1's job dies at the start of step 5, after its step-4 last.ckpt


def test_optuna_sweep_killed_mid_trial_resumes_without_repeating_finished_trials(tmp_path):
    """Trial 1's job SIGKILLs the whole sweep right after its step-4 last.ckpt is written (tests/faults.py): the
    rerun of the same command keeps trial 0, marks trial 1 failed and retries its parameters in its folder, where
    training resumes from that checkpoint (steps 4 and 5 only) instead of starting again."""
    db, sweep = tmp_path / "study.db", tmp_path / "sweep"
    cmd = [sys.executable, str(ROOT / "train.py"), "-m", "hydra/sweeper=matgns_optuna", "hydra.sweeper.n_trials=3",
           f"hydra.sweeper.storage=sqlite:///{db}", "hydra.sweeper.study_name=killed",
           "model.optimizer.lr=tag(log, interval(1e-4, 1e-2))", *tiny(steps=6, val_every=3, rollout=6),
           "scale.train.checkpoint_every_n_steps=2", "trainer.log_every_n_steps=1",
           "+callbacks.kill._target_=faults.KillAfterCheckpoint",
           f"+callbacks.kill.step={KILL_STEP}", f"paths.data_dir={tmp_path / 'data'}",
           f"paths.log_dir={tmp_path / 'logs'}", f"hydra.sweep.dir={sweep}"]  # fmt: skip
    env = os.environ | {"PROJECT_ROOT": str(ROOT), "PYTHONPATH": str(ROOT / "tests")}
    last = sweep / "1" / "checkpoints" / "last.ckpt"
    with open(tmp_path / "first.log", "w") as out:
        proc = subprocess.Popen(cmd, cwd=tmp_path, env=env | {faults.KILL_IN: str(sweep / "1")}, stdout=out,
                                stderr=subprocess.STDOUT, start_new_session=True)  # fmt: skip
        try:
            proc.wait(timeout=300)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
    assert proc.returncode == -signal.SIGKILL, (tmp_path / "first.log").read_text()[-3000:]
    assert trial_states(db) == {0: "COMPLETE", 1: "RUNNING"}  # what the killed sweep left behind
    assert torch.load(last, map_location="cpu", weights_only=False)["global_step"] == KILL_STEP
    first_summary = (sweep / "0" / "train_summary.json").stat().st_mtime_ns
    assert not (sweep / "1" / "train_summary.json").exists()

    rerun = subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=600)
    assert rerun.returncode == 0, rerun.stderr[-4000:]
    log = rerun.stdout + rerun.stderr
    assert "trial 1 was interrupted by a killed sweep" in log and "1 of 3 trials already finished" in log

    trials = optuna.load_study(study_name="killed", storage=f"sqlite:///{db}").trials
    complete = [t for t in trials if t.state == TrialState.COMPLETE]
    assert len(complete) == 3 and len(trials) == 4
    assert trials[0].state == TrialState.COMPLETE and [t.params for t in complete].count(trials[0].params) == 1
    assert trials[1].state == TrialState.FAIL and trials[1].user_attrs[sweeps.INTERRUPTED] is True
    (retry,) = [t for t in complete if t.user_attrs.get("retry_of") == 1]
    assert retry.params == trials[1].params and retry.number == 2
    assert (sweep / "0" / "train_summary.json").stat().st_mtime_ns == first_summary, "trial 0 ran again"
    # the retry ran in the killed trial's folder, the next trial in its own
    assert [sweeps.job_number(t) for t in complete] == [0, 1, 3]
    assert all((sweep / str(sweeps.job_number(t)) / "train_summary.json").is_file() for t in complete)
    assert not (sweep / "2").exists()
    # ... and resumed there from the killed job's checkpoint: the retry trained steps 4 and 5 only (its own csv
    # version beside the killed job's steps 0-3), and its value is the best validation of the whole run, the one
    # before the kill (step 3) included.
    summary = json.loads((sweep / "1" / "train_summary.json").read_text())
    assert summary["resumed_from"] == str(last) and summary["global_step"] == 6
    assert f"resuming from {last}" in (sweep / "1" / "train.log").read_text()
    assert set(logged(sweep / "1", 0, "train/loss")) == set(range(KILL_STEP))
    assert set(logged(sweep / "1", 1, "train/loss")) == {4, 5}
    before, after = logged(sweep / "1", 0, "val/checkpoint_score"), logged(sweep / "1", 1, "val/checkpoint_score")
    assert len(before) == len(after) == 1  # one validation on each side of the kill
    assert retry.value == pytest.approx(min(*before.values(), *after.values()), rel=1e-6)



def logged(run: Path, version: int, key: str) -> dict[int, float]:
    """``key`` per step in one csv version of a run folder."""
    with open(run / "csv" / f"version_{version}" / "metrics.csv") as f:
        return {int(r["step"]): float(r[key]) for r in csv.DictReader(f) if r.get(key)}



def _read(path: Path) -> str:
    try:
        return path.read_text()
    except OSError:
        return ""


def test_a_resumed_study_draws_new_parameters_not_the_first_sessions_again(tmp_path):
    """The sweeper reseeds a resumed study's sampler with ``resumed_seed``: the same seed again replays the first
    session's draws (what the real-kill test above caught: the rerun repeated trial 0's learning rate)."""
    from hydra.core.override_parser.overrides_parser import OverridesParser

    space = sweeps.parse_search_space({"x": "interval(0.0, 1.0)"}, OverridesParser.create().parse_override)
    storage = f"sqlite:///{tmp_path / 's.db'}"

    def session(seed):
        study = sweeps.open_study("s", storage, sweeps.make_sampler("tpe", seed, space), "minimize")
        return sweeps.run_study(study, space, len(study.trials) + 3, lambda batch, first: [
            type("Job", (), {"return_value": float(b[0].split("=")[1])})() for b in batch])  # fmt: skip

    first = [t.params["x"] for t in session(7).trials]
    assert sweeps.resumed_seed(7, 0) == 7 and sweeps.resumed_seed(None, 3) is None
    assert sweeps.resumed_seed(7, 3) == sweeps.resumed_seed(7, 3) != sweeps.resumed_seed(7, 4)
    resumed = [t.params["x"] for t in session(sweeps.resumed_seed(7, 3)).trials[3:]]
    replayed = [t.params["x"] for t in session(7).trials[6:]]
    assert replayed == first, "the plain seed replays the first session"
    assert not set(resumed) & set(first)
