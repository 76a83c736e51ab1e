"""Sweeps: the Optuna sweeper's search space, ask-and-tell loop and resume; real multirun / Optuna runs of
train.py and the collected table."""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import optuna
import pytest
from hydra.core.override_parser.overrides_parser import OverridesParser
from omegaconf import OmegaConf
from optuna.distributions import CategoricalDistribution, FloatDistribution
from optuna.trial import TrialState
from tiny import tiny
from wandb_files import read_run, run_folders

from matgns.workflows import sweeps

ROOT = Path(__file__).resolve().parents[1]
TINY = tiny(steps=4, val_every=2, rollout=6)
PARSE = OverridesParser.create().parse_override


class Job:
    """What the launcher returns per job (Hydra's JobReturn): ``return_value`` raises if the job failed."""

    def __init__(self, value):
        self.value = value

    @property
    def return_value(self):
        if isinstance(self.value, Exception):
            raise self.value
        return self.value


def test_search_space_from_hydra_grammar():
    space = sweeps.parse_search_space({"lr": "tag(log, interval(1e-4, 1e-2))", "width": "choice(32, 64)",
                                       "layers": "range(1, 4)", "n": "interval(1, 5)", "model": "film",
                                       "kind": "a,b"}, PARSE)  # fmt: skip
    assert space.distributions["lr"] == FloatDistribution(1e-4, 1e-2, log=True)
    assert space.distributions["width"] == CategoricalDistribution([32, 64])
    assert space.distributions["layers"] == CategoricalDistribution([1, 2, 3])
    assert space.distributions["n"] == FloatDistribution(1.0, 5.0)  # Hydra intervals are floats
    assert space.distributions["kind"] == CategoricalDistribution(["a", "b"])
    assert space.fixed == ["model=film"]
    with pytest.raises(ValueError, match="sampler=grid needs choice"):
        space.grid()
    with pytest.raises(ValueError, match="a log interval needs low > 0"):
        sweeps.parse_search_space({"lr": "tag(log, interval(0, 1))"}, PARSE)
    with pytest.raises(ValueError, match="allowed: tpe, random, grid, gp"):
        sweeps.make_sampler("cmaes", 0, space)


def test_product_points_expand_in_order_with_names_from_their_values():
    points = sweeps.expand_points({
        "pretrain": ["model=gns"],
        "ft_l{ablation.layers}_phi{material}": {"overrides": ["model=finetune"],
                                                "product": {"material": [20, 40], "ablation.layers": [1, 10]}},
        "ft_b{ablation.blocks}_e{ablation.encoder}": {"product": {"ablation.blocks": [[4], [0, 9]],
                                                                  "ablation.encoder": [True]}},
        "film": ["model=film"]})  # fmt: skip
    assert list(points) == ["pretrain", "ft_l1_phi20", "ft_l10_phi20", "ft_l1_phi40", "ft_l10_phi40",
                            "ft_b4_eTrue", "ft_b0-9_eTrue", "film"]  # fmt: skip
    assert points["ft_l10_phi40"] == ["model=finetune", "material=40", "ablation.layers=10"]
    assert points["ft_b0-9_eTrue"] == ["ablation.blocks=[0,9]", "ablation.encoder=true"]
    with pytest.raises(ValueError, match=r"the name must hold \{material\}"):
        sweeps.expand_points({"ft": {"product": {"material": [20, 40]}}})
    with pytest.raises(ValueError, match="two points are named 'ft_20'"):
        sweeps.expand_points({"ft_20": ["material=20"], "ft_{material}": {"product": {"material": [20]}}})
    with pytest.raises(ValueError, match=r"product.material=\[\] must be a non-empty list"):
        sweeps.expand_points({"ft_{material}": {"product": {"material": []}}})
    with pytest.raises(ValueError, match="a product point is"):
        sweeps.expand_points({"ft_{material}": {"product": {"material": [1]}, "fixed": ["a=b"]}})


def test_paper_study_point_names_stay_those_of_stored_studies(tmp_path):
    """The point names are the Optuna grid's categories: a study stored before the grids became products
    resumes only if its names and their order are unchanged."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        base = compose("train", overrides=["experiment=paper_friction", f"paths.log_dir={tmp_path}"],
                       return_hydra_config=True)  # fmt: skip
    names = list(sweeps.expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True)))
    depths = [f"finetune_l{n}_phi{m}" for m in (20, 25, 35, 40) for n in (1, 2, 10)]
    assert names == ["pretrain", *depths, "finetune_b4_phi40", "finetune_b9_phi40", "finetune_all_phi40",
                     "finetune_l1_phi40_early_n3", "film", "film_early", "baseline"]  # fmt: skip


def test_study_finds_a_planted_minimum_and_counts_failures(tmp_path):
    space = sweeps.parse_search_space({"x": "interval(-3.0, 3.0)"}, PARSE)
    study = sweeps.open_study("planted", f"sqlite:///{tmp_path / 'db' / 's.db'}", sweeps.make_sampler("tpe", 0, space),
                              "minimize")  # fmt: skip
    calls = []

    def launch(batch, first):
        calls.append(first)
        out = []
        for overrides in batch:
            x = float(overrides[0].split("=")[1])
            out.append(Job(RuntimeError("diverged") if len(calls) == 3 else (x - 1.25) ** 2))
        return out

    sweeps.run_study(study, space, 30, launch)
    assert len(study.trials) == 30 and calls == list(range(30))
    assert [t.state for t in study.trials].count(TrialState.FAIL) == 1
    assert abs(study.best_params["x"] - 1.25) < 0.3
    paths = sweeps.write_results(study, tmp_path)
    result = json.loads(paths["json"].read_text())
    assert result["n_complete"] == 29 and result["best_value"] == pytest.approx(study.best_value)
    assert len(list(csv.reader(paths["csv"].open()))) == 31


def test_grid_study_resumes_without_redoing_finished_points_and_reruns_an_interrupted_one(tmp_path):
    storage = f"sqlite:///{tmp_path / 'grid.db'}"
    space = sweeps.parse_search_space({"a": "choice(1, 2)", "b": "choice(10, 20, 30)"}, PARSE)
    seen: list[tuple] = []

    def launch(batch, first):
        pairs = [tuple(int(o.split("=")[1]) for o in overrides) for overrides in batch]
        seen.extend(pairs)
        return [Job(float(a * b)) for a, b in pairs]

    def study():
        return sweeps.open_study("grid", storage, sweeps.make_sampler("grid", 0, space), "minimize")

    sweeps.run_study(study(), space, 2, launch)  # a first, partial sweep
    first = list(seen)
    killed = study().ask(space.distributions)  # a trial a killed sweep left RUNNING
    assert killed.params and len(first) == 2
    sweeps.run_study(study(), space, 100, launch)  # resumed: the grid stops at its 6 points
    assert sorted(set(seen)) == [(a, b) for a in (1, 2) for b in (10, 20, 30)]
    assert len(seen) == 6, "every point runs exactly once (the interrupted one again)"
    assert tuple(killed.params.values()) in seen[2:]
    final = study()
    assert sweeps.finished_trials(final) == 6 and final.best_value == 10.0
    assert final.trials[killed.number].user_attrs[sweeps.INTERRUPTED] is True


# ------------------------------------------------------------------------------------------ real runs


def run(script: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    cmd = [sys.executable, str(ROOT / script), *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=900, cwd=cwd,
                          env=os.environ | {"PROJECT_ROOT": str(ROOT)})  # fmt: skip
    assert proc.returncode == 0, proc.stderr[-4000:]
    return proc


@pytest.fixture(scope="module")
def pretrained(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("sweeps")
    paths = [f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}"]
    run("train.py", *TINY, *paths, f"hydra.run.dir={tmp / 'pre'}", cwd=tmp)
    return tmp, paths, str(tmp / "pre" / "checkpoints" / "last.ckpt")


def test_two_point_multirun_is_collected_into_one_table(pretrained):
    tmp, paths, ckpt = pretrained
    sweep = tmp / "multirun"
    run("train.py", "-m", *TINY, *paths, "model=finetune", f"model.pretrained={ckpt}", "ablation.layers=1,2",
        f"hydra.sweep.dir={sweep}", "logger=default", cwd=tmp)  # fmt: skip
    # The multirun is one wandb group named after the sweep; each run is named by its point and tagged.
    runs = [read_run(folder) for job in ("0", "1") for folder in run_folders(sweep / job)]
    assert len(runs) == 2 and len({r["run"]["group"] for r in runs}) == 1
    assert runs[0]["run"]["group"] == f"finetune: ablation.layers=1,2@{sweep.name}"
    for layers, r in zip((1, 2), runs):
        assert r["run"]["name"].endswith(f"ablation.layers={layers}")
        assert {"method:finetune", "scale:cpu", f"layers:{layers}"} <= set(r["run"]["tags"])
        assert r["config"]["ablation"]["layers"] == layers and "val/rollout_mse" in r["history_keys"]
    proc = run("analyze.py", "analysis=collect", f"sweep_dir={sweep}", f"hydra.run.dir={tmp / 'collect'}", cwd=tmp)
    rows = list(csv.DictReader((tmp / "collect" / "sweep.csv").open()))
    assert [r["override.ablation.layers"] for r in rows] == ["1", "2"]
    assert all(r["status"] == "ok" and r["method"] == "finetune" and r["global_step"] == "4" for r in rows)
    assert int(rows[1]["trainable_parameters"]) == 2 * int(rows[0]["trainable_parameters"])
    assert all(math.isfinite(float(r["metric.val/rollout_mse"])) for r in rows)
    assert "| ablation.layers |" in (tmp / "collect" / "sweep.md").read_text() and "2 runs" in proc.stdout


def test_the_layer_ablation_multirun_fine_tunes_each_source_material_and_says_so(pretrained):
    """``python train.py -m ablation.layers=1`` (no model=, no material=): one fine-tuning per source material of
    the friction preset, each job's first log line naming its material (issue 27: it pooled all four)."""
    tmp, paths, ckpt = pretrained
    sweep = tmp / "ablation"
    run("train.py", "-m", *TINY, *paths, f"model.pretrained={ckpt}", "ablation.layers=1", f"hydra.sweep.dir={sweep}",
        cwd=tmp)  # fmt: skip
    jobs = sorted((p for p in sweep.iterdir() if p.is_dir()), key=lambda p: int(p.name))
    materials = [OmegaConf.load(job / ".hydra" / "config.yaml").material for job in jobs]
    assert materials == [20.0, 25.0, 35.0, 40.0]
    for job, material in zip(jobs, materials):
        summary = json.loads((job / "train_summary.json").read_text())
        assert summary["method"] == "finetune" and summary["material"] == material
        first = next(line for line in (job / "train.log").read_text().splitlines() if "finetune:" in line)
        assert "the layer ablation" in first and f"material={material}" in first


def test_optuna_sweep_of_film_runs_two_trials_and_resumes_from_sqlite(pretrained):
    tmp, paths, ckpt = pretrained
    db = tmp / "optuna" / "film.db"
    common = ["-m", "hparams_search=film_optuna", *TINY, *paths, "data=friction", f"model.pretrained={ckpt}",
              f"hydra.sweeper.storage=sqlite:///{db}", "hydra.sweeper.study_name=film_test"]  # fmt: skip
    run("train.py", *common, "hydra.sweeper.n_trials=2", f"hydra.sweep.dir={tmp / 'optuna1'}", cwd=tmp)
    first = json.loads((tmp / "optuna1" / "optimization_results.json").read_text())
    assert first["n_complete"] == 2 and math.isfinite(first["best_value"])
    assert set(first["best_params"]) == {"model.optimizer.lr", "model.film.cond_hidden", "model.film.film_hidden"}
    proc = run("train.py", *common, "hydra.sweeper.n_trials=3", f"hydra.sweep.dir={tmp / 'optuna2'}", cwd=tmp)
    study = optuna.load_study(study_name="film_test", storage=f"sqlite:///{db}")
    assert [t.state for t in study.trials] == [TrialState.COMPLETE] * 3
    assert "2 of 3 trials already finished" in proc.stderr + proc.stdout
    assert sorted(p.name for p in (tmp / "optuna2").iterdir() if p.is_dir()) == ["2"]  # only the new trial ran


@pytest.mark.parametrize("study", ["paper_friction", "paper_cohesion"])
def test_paper_study_points_compose_to_the_paper_grid(study, tmp_path):
    """Every point of experiment=paper_* composes; the grid holds the paper's methods, materials and depths."""
    from hydra import compose, initialize_config_dir
    from omegaconf import OmegaConf

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        base = compose("train", overrides=[f"experiment={study}", f"paths.log_dir={tmp_path}"],
                       return_hydra_config=True)  # fmt: skip
        # as the sweeper does
        points = sweeps.expand_points(OmegaConf.to_container(base.hydra.sweeper.points, resolve=True))
        assert base.hydra.sweeper.sampler.name == "grid" and list(points)[0] == "pretrain"
        methods, materials = {}, set()
        for name, overrides in points.items():
            cfg = compose("train", overrides=[f"experiment={study}", *overrides])
            methods[name] = cfg.model.method
            if cfg.model.method == "finetune":
                materials.add(float(cfg.material))
                assert cfg.model.pretrained == str(tmp_path / "studies" / f"{study}_cpu" / "pretrain")
            if cfg.model.method == "film":
                assert cfg.model.film.blocks == (1 if study == "paper_friction" else 5)
            if name.endswith("_early_n3"):  # the data-efficiency point: 3 short trajectories
                assert cfg.loader.n_per_material == 3 and cfg.window.kind == "early" and cfg.window.bound == 1.0
    sources = {20.0, 25.0, 35.0, 40.0} if study == "paper_friction" else {500.0, 750.0, 1000.0, 1250.0}
    assert materials == sources
    assert set(methods.values()) == {"pretrain", "finetune", "film", "baseline"}
    assert {"film", "film_early", "baseline"} <= set(points)


def test_paper_study_runs_as_a_resumable_grid(pretrained):
    """The first points of experiment=paper_friction at tiny size, in named folders; a rerun adds only new points."""
    tmp, paths, _ = pretrained
    tiny = [a for a in TINY if not a.startswith("experiment=")] + [
        "mpm.num_frames=20", "data.splits.train.per_value=1", "data.splits.valid.per_value=1",
        "data.splits.test.per_value=1"]  # fmt: skip
    common = ["-m", "experiment=paper_friction", *tiny, *paths]
    run("train.py", *common, "hydra.sweeper.n_trials=2", cwd=tmp)
    study_dir = tmp / "logs" / "studies" / "paper_friction_cpu"
    assert sorted(p.name for p in study_dir.iterdir() if p.is_dir()) == ["finetune_l1_phi20", "pretrain"]
    ft = json.loads((study_dir / "finetune_l1_phi20" / "train_summary.json").read_text())
    assert ft["material"] == 20.0 and ft["method"] == "finetune"
    proc = run("train.py", *common, "hydra.sweeper.n_trials=3", cwd=tmp)
    assert "2 of 3 trials already finished" in proc.stderr + proc.stdout
    assert (study_dir / "finetune_l2_phi20" / "train_summary.json").is_file()
    rows = list(csv.DictReader((study_dir / "trials.csv").open()))
    assert [r["study_point"] for r in rows] == ["pretrain", "finetune_l1_phi20", "finetune_l2_phi20"]


def test_the_documented_layer_ablation_command_fine_tunes_and_says_so(pretrained):
    """`python train.py -m ablation.layers=1,2` (no model=): fine-tuning runs in outputs/finetune/multiruns, each
    training its first N blocks from the pretrained model, the first log line naming the layer ablation. (The
    smoke data of the pretraining keeps it short: `data=pretrain`; the option's own data=friction is composed in
    tests/test_ablation.py.)"""
    tmp, paths, ckpt = pretrained
    run("train.py", "-m", *TINY, *paths, "ablation.layers=1,2", f"model.pretrained={ckpt}", "data=pretrain", cwd=tmp)
    jobs = sorted((tmp / "logs" / "finetune" / "multiruns").glob("*/[0-9]"))
    assert [j.name for j in jobs] == ["0", "1"] and not (tmp / "logs" / "pretrain").exists()
    summaries = [json.loads((j / "train_summary.json").read_text()) for j in jobs]
    assert all(s["method"] == "finetune" and s["global_step"] == 4 for s in summaries)
    assert summaries[1]["trainable_parameters"] == 2 * summaries[0]["trainable_parameters"]
    for job, layers in zip(jobs, (1, 2), strict=True):
        first = (job / "train.log").read_text().splitlines()[0]
        what = "the layer ablation (ablation=layers): layer-restricted fine-tuning from the pretrained model"
        assert what in first, first
        assert "on a new material" in first and f"ablation.layers={layers}" in first
        assert "ablation=layers" in (job / ".hydra" / "overrides.yaml").read_text()
