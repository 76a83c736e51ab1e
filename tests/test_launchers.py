"""Hydra launchers for multiruns: joblib runs jobs in parallel here, submitit runs each job as its own process
(locally; on SLURM the same code submits job arrays), and our SLURM presets resolve to the settings they promise."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import optuna
import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf
from optuna.trial import TrialState
from tiny import tiny

ROOT = Path(__file__).resolve().parents[1]
TINY = tiny(steps=4, val_every=2, rollout=6)


def run(*args: str, cwd: Path) -> subprocess.Popen:
    path = os.pathsep.join(p for p in (str(ROOT / "tests"), os.environ.get("PYTHONPATH", "")) if p)
    proc = subprocess.Popen([sys.executable, str(ROOT / "train.py"), *args], cwd=cwd, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=os.environ | {"PROJECT_ROOT": str(ROOT), "PYTHONPATH": path})  # fmt: skip
    out, _ = proc.communicate(timeout=600)
    assert proc.returncode == 0, out[-4000:]
    proc.output = out  # type: ignore[attr-defined]
    return proc


@pytest.fixture(scope="module")
def common(tmp_path_factory):
    """The tiny overrides and one pre-generated dataset (parallel jobs must not generate the same one at once)."""
    tmp = tmp_path_factory.mktemp("launchers")
    paths = [f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}"]
    subprocess.run([sys.executable, str(ROOT / "generate.py"), "experiment=smoke", "progress=false", *paths,
                    f"hydra.run.dir={tmp / 'gen'}"], cwd=tmp, check=True, capture_output=True,
                   env=os.environ | {"PROJECT_ROOT": str(ROOT)})  # fmt: skip
    return tmp, [*TINY, *paths]


def test_joblib_launcher_runs_a_batch_of_two_optuna_trials_at_the_same_time(common):
    """Our sweeper hands the launcher ``n_jobs`` trials per launch; joblib runs them in two processes at once.
    The search space comes from the command line (Hydra's sweep grammar)."""
    tmp, args = common
    sweep = tmp / "joblib"
    db = tmp / "joblib.db"
    meeting = tmp / "joblib-rendezvous"
    run("-m", "hydra/sweeper=matgns_optuna", "hydra/launcher=parallel", "hydra.sweeper.n_jobs=2",
        "hydra.sweeper.n_trials=2", f"hydra.sweeper.storage=sqlite:///{db}", "hydra.sweeper.study_name=jl",
        "model.optimizer.lr=tag(log, interval(1e-4, 1e-2))", "seed=1,2", *args, f"hydra.sweep.dir={sweep}",
        "+callbacks.rendezvous._target_=faults.Rendezvous", f"+callbacks.rendezvous.folder={meeting}",
        "+callbacks.rendezvous.parties=2", cwd=tmp)  # fmt: skip
    summaries = [json.loads((sweep / str(i) / "train_summary.json").read_text()) for i in (0, 1)]
    assert [s["global_step"] for s in summaries] == [4, 4]
    study = optuna.load_study(study_name="jl", storage=f"sqlite:///{db}")
    assert [t.state for t in study.trials] == [TrialState.COMPLETE] * 2
    for i, trial in enumerate(study.trials):  # each job ran its trial's parameters
        cfg = OmegaConf.load(sweep / str(i) / ".hydra" / "config.yaml")
        assert cfg.model.optimizer.lr == trial.params["model.optimizer.lr"] and cfg.seed == trial.params["seed"]
        assert summaries[i]["best_score"] == pytest.approx(trial.value)
    launcher = OmegaConf.load(sweep / "multirun.yaml").hydra.launcher
    assert launcher._target_.endswith("JoblibLauncher") and launcher.n_jobs == 2
    # Parallel, shown by an event rather than by clocks: each job waited at a rendezvous until both had arrived
    # (one after the other, the first would have waited for the second and failed after the timeout).
    assert len(list(meeting.glob("*.arrived"))) == 2


def test_submitit_local_launcher_runs_the_job_as_its_own_process(common):
    tmp, args = common
    sweep = tmp / "submitit"
    proc = run("-m", "hydra/launcher=submitit_local", *args, f"hydra.sweep.dir={sweep}", cwd=tmp)
    summary = json.loads((sweep / "0" / "train_summary.json").read_text())
    assert summary["global_step"] == 4 and summary["output_dir"] == str(sweep / "0")
    (job_dir,) = [p for p in (sweep / ".submitit").iterdir() if p.name != "%j"]
    job_id = job_dir.name  # submitit's local job id is the pid of the process that ran the job
    assert int(job_id) != proc.pid
    assert (job_dir / f"{job_id}_0_result.pkl").is_file() and (job_dir / f"{job_id}_submitted.pkl").is_file()
    assert "Job completed successfully" in (job_dir / f"{job_id}_0_log.out").read_text()


def compose_launcher(tmp: Path, preset: str, *overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("train", overrides=[f"hydra/launcher={preset}", f"hydra.sweep.dir={tmp / 'sweep'}",
                                           "hydra.job.name=train", *overrides], return_hydra_config=True)  # fmt: skip


def test_slurm_gpu_preset_composes_and_submits_one_gpu_per_task(tmp_path, monkeypatch):
    """No SLURM here: the real launcher builds the real sbatch script of a 2-job array; we stop it at `sbatch`."""
    import submitit.slurm.slurm as slurm
    from hydra.utils import instantiate

    cfg = compose_launcher(tmp_path, "slurm_gpu", "hydra.launcher.partition=gpu")
    launcher_cfg = OmegaConf.to_container(cfg.hydra.launcher, resolve=True)
    assert launcher_cfg["_target_"].endswith("SlurmLauncher")
    assert {k: launcher_cfg[k] for k in ("partition", "nodes", "tasks_per_node", "gpus_per_node")} == {
        "partition": "gpu", "nodes": 1, "tasks_per_node": 1, "gpus_per_node": 1}  # fmt: skip
    assert launcher_cfg["timeout_min"] == 240 and launcher_cfg["cpus_per_task"] == 8 and launcher_cfg["mem_gb"] == 32
    node4 = compose_launcher(tmp_path, "slurm_gpu", "hydra.launcher.tasks_per_node=4").hydra.launcher
    assert node4.gpus_per_node == 4, "a DDP node: one GPU per task"

    class Submitted(Exception):
        pass

    scripts = []

    def fake_sbatch(self, path):  # where submitit would run `sbatch path`
        scripts.append(Path(path).read_text())
        raise Submitted

    monkeypatch.setattr(slurm.SlurmExecutor, "affinity", classmethod(lambda cls: 2))  # "srun exists"
    monkeypatch.setattr(slurm.SlurmExecutor, "_make_submission_command", fake_sbatch)
    launcher = instantiate(cfg.hydra.launcher)
    launcher.setup(hydra_context=None, task_function=lambda c: None, config=cfg)
    with pytest.raises(Submitted):
        launcher.launch([["seed=1"], ["seed=2"]], initial_job_idx=0)
    (script,) = scripts
    for line in ("--partition=gpu", "--gpus-per-node=1", "--ntasks-per-node=1", "--nodes=1", "--cpus-per-task=8",
                 "--mem=32GB", "--time=240", "--array=0-1%2", "--job-name=train"):  # fmt: skip
        assert f"#SBATCH {line}\n" in script, (line, script)
    assert f"--output={tmp_path / 'sweep' / '.submitit'}" in script


def test_slurm_cpu_preset_asks_for_no_gpu(tmp_path):
    launcher = OmegaConf.to_container(compose_launcher(tmp_path, "slurm_cpu").hydra.launcher, resolve=True)
    assert launcher["_target_"].endswith("SlurmLauncher") and launcher["gpus_per_node"] is None
    assert launcher["cpus_per_task"] == 8 and launcher["partition"] is None


def test_sweeper_knows_how_many_jobs_each_launcher_runs_at_once(tmp_path):
    from hydra_plugins.matgns_sweeper import launcher_parallelism

    expect = {"parallel": 2, "joblib": os.cpu_count(), "slurm_gpu": 16, "submitit_local": None, "basic": 1}
    for preset, n in expect.items():
        overrides = ["hydra.launcher.partition=gpu"] if preset == "slurm_gpu" else []
        assert launcher_parallelism(compose_launcher(tmp_path, preset, *overrides).hydra.launcher) == n, preset
