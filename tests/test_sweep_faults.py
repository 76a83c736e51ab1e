"""An Optuna sweep killed (SIGKILL, the whole process group) in the middle of a trial resumes from its sqlite
storage: finished trials are kept and not run again, the killed trial is marked failed and its parameters run
again, and the study ends with ``n_trials`` complete trials."""

from __future__ import annotations

import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import optuna
from optuna.trial import TrialState
from tiny import tiny

from matgns import sweeps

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


def test_optuna_sweep_killed_mid_trial_resumes_without_repeating_finished_trials(tmp_path):
    db, sweep = tmp_path / "study.db", tmp_path / "sweep"
    cmd = [sys.executable, str(ROOT / "train.py"), "-m", "hydra/sweeper=matgns_optuna", "hydra.sweeper.n_trials=3",
           f"hydra.sweeper.storage=sqlite:///{db}", "hydra.sweeper.study_name=killed",
           "model.optimizer.lr=tag(log, interval(1e-4, 1e-2))", *tiny(steps=6, val_every=3, rollout=6),
           f"paths.data_dir={tmp_path / 'data'}", f"paths.log_dir={tmp_path / 'logs'}", f"hydra.sweep.dir={sweep}"]
    env = os.environ | {"PROJECT_ROOT": str(ROOT)}
    with open(tmp_path / "first.log", "w") as out:
        proc = subprocess.Popen(cmd, cwd=tmp_path, env=env, stdout=out, stderr=subprocess.STDOUT,
                                start_new_session=True)  # fmt: skip
        deadline = time.monotonic() + 300
        try:
            while True:  # trial 0 done and trial 1's job running: its Hydra log has begun
                states = trial_states(db)
                if states.get(1) == "RUNNING" and "Seed set" in _read(sweep / "1" / "train.log"):
                    break
                assert states.get(1) != "COMPLETE", "trial 1 finished before it could be killed"
                assert proc.poll() is None and time.monotonic() < deadline, (tmp_path / "first.log").read_text()
                time.sleep(0.05)
            os.killpg(proc.pid, signal.SIGKILL)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
            proc.wait()
    assert proc.returncode == -signal.SIGKILL
    assert trial_states(db) == {0: "COMPLETE", 1: "RUNNING"}  # what the killed sweep left behind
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
    # the retry ran in the killed trial's folder (where train.py resumes from its last.ckpt), the next trial in its own
    assert [sweeps.job_number(t) for t in complete] == [0, 1, 3]
    assert all((sweep / str(sweeps.job_number(t)) / "train_summary.json").is_file() for t in complete)
    assert not (sweep / "2").exists()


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
