"""The paper's analyses from checkpoints: FiLM PCA (unit + end to end), per-material comparison, timing table."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir
from tiny import tiny

from matgns.data.trajectory import SAND_TYPE
from matgns.models.film import FiLMConfig, FiLMGNS
from matgns.models.gns import GNSConfig
from matgns.tasks.analyze import run_analyze
from matgns.tasks.train import run_train
from matgns.workflows.film_pca import analyse, collect_modulations, pca

ROOT = Path(__file__).resolve().parents[1]
TINY = tiny(steps=4, val_every=2, rollout=6)
META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [3e-4, 3e-4],
        "acc_mean": [0.0, 0.0], "acc_std": [2e-5, 2e-5]}  # fmt: skip


def scene(n: int, seed: int):
    g = torch.Generator().manual_seed(seed)
    last = torch.rand(n, 2, generator=g) * 0.3 + 0.2
    seq = torch.stack([last - (5 - k) * 1e-3 * torch.randn(n, 2, generator=g) for k in range(6)], dim=1)
    return seq, torch.full((n,), SAND_TYPE)


def test_pca_orders_components_and_finds_the_dominant_direction():
    rng = np.random.default_rng(0)
    t = rng.normal(size=200)
    x = np.outer(t, [3.0, 4.0, 0.0]) + 0.01 * rng.normal(size=(200, 3))  # one direction dominates
    proj, ratio = pca(x)
    assert proj.shape == (200, 2) and ratio.shape == (3,)
    assert np.all(np.diff(ratio) <= 0) and ratio.sum() == pytest.approx(1.0) and ratio[0] > 0.999
    assert abs(np.corrcoef(proj[:, 0], t)[0, 1]) > 0.999
    assert np.allclose(proj.mean(axis=0), 0.0, atol=1e-12)
    with pytest.raises(ValueError, match="rows >= 2"):
        pca(np.ones((1, 3)))


def test_film_modulations_follow_kappa_for_a_trained_conditioner():
    config = GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=3, connectivity_radius=0.05)
    torch.manual_seed(0)
    model = FiLMGNS(config, META, FiLMConfig(blocks=2, kappa_dim=1, cond_hidden=8, film_hidden=8))
    torch.nn.init.normal_(model.film.film_mlp.linears[-1].weight, std=0.3)  # a non-identity conditioner
    seq, types = scene(30, 1)
    states = [{"position_seq": seq, "particle_type": types}]
    kappas = torch.linspace(-2, 2, 9)[:, None]
    mods = collect_modulations(model, states, kappas, rows_per_state=10)
    assert sorted(mods) == ["block0.edge", "block0.node", "block1.edge", "block1.node"]
    for entry in mods.values():
        assert entry["features"].shape == (9 * 10, 4 * 16)  # gamma and beta of layers 2 and 3
        assert sorted(set(entry["kappa_index"])) == list(range(9))
    result = analyse(mods, np.linspace(10, 50, 9))
    node = result["block0.node"]
    assert node["explained_variance"][0] >= node["explained_variance"][1] > 0
    assert node["pc1_material_rank_correlation"] > 0.5  # PC1 orders the sweep
    # The identity (untrained) conditioner: gamma = 1, beta = 0 everywhere -> no variance, no crash.
    model.film.film_mlp.linears[-1].weight.data.zero_()
    flat = analyse(collect_modulations(model, states, kappas, rows_per_state=5), np.linspace(10, 50, 9))
    assert flat["block0.edge"]["explained_variance"] == [0.0, 0.0]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    """Tiny pretraining, one per-material fine-tuning and a FiLM model on the smoke friction data."""
    tmp = tmp_path_factory.mktemp("analyses")
    out = {}
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        def train(name, *overrides):
            cfg = compose("train", overrides=[*TINY, f"paths.data_dir={tmp / 'data'}", f"paths.log_dir={tmp / 'logs'}",
                                              f"paths.output_dir={tmp / 'logs' / name}", *overrides])  # fmt: skip
            out[name] = run_train(cfg)["last_checkpoint"]

        train("pretrain")
        train("finetune40", "model=finetune", "data=friction", "material=40", "ablation.layers=1",
              f"model.pretrained={out['pretrain']}")  # fmt: skip
        train("film", "model=film", "data=friction", f"model.pretrained={out['pretrain']}")
    return tmp, out


def analyze(tmp: Path, *overrides: str):
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("analyze", overrides=["experiment=smoke", "data=friction", f"paths.data_dir={tmp / 'data'}",
                                            f"paths.log_dir={tmp / 'logs'}", "progress=false", *overrides])  # fmt: skip
    return run_analyze(cfg)


def test_materials_analysis_writes_boxes_tables_energy_and_qualitative_figures(runs, tmp_path):
    tmp, ckpt = runs
    methods = (f"analysis.methods={{pretrained: {ckpt['pretrain']}, FiLM: {ckpt['film']}, "
               f"fine-tuned: {{40: {ckpt['finetune40']}}}}}")
    result = analyze(tmp, "analysis=materials", methods, f"paths.output_dir={tmp_path}", "analysis.per_material=1",
                     "analysis.one_step_frames=4", "analysis.horizon=5")  # fmt: skip
    rows = result["rows"]
    values = sorted({r["material"] for r in rows})
    assert values == [17.5, 20.0, 22.5, 25.0, 30.0, 35.0, 37.5, 40.0, 42.5]  # the friction test split
    by = {(r["method"], r["material"]): r for r in rows}
    assert ("fine-tuned", 40.0) in by and ("fine-tuned", 35.0) not in by  # a fine-tuned model only for its own
    assert by[("FiLM", 42.5)]["category"] == "extrapolated" and by[("FiLM", 22.5)]["category"] == "interpolated"
    assert by[("FiLM", 30.0)]["category"] == "pretraining" and by[("FiLM", 20.0)]["category"] == "source"
    assert all(np.isfinite(r["rollout_mse"]) and r["potential_energy_error"] >= 0 for r in rows)
    survived = [r for r in rows if r["survived_steps"] >= 5]
    assert survived and all(np.isfinite(r["rollout_mse_first"]) for r in survived)
    summary = list(csv.DictReader((tmp_path / "materials_summary.csv").open()))
    assert len(summary) == 2 * 9 + 1 + 2 * 9  # pretrained and FiLM at 9 angles, fine-tuned at 1, 2 naive at 9
    # The naive simulators beside the methods: frozen never moves a particle, so its deposit keeps the initial
    # length; constant velocity reaches the end (it never stops).
    frozen, constant = by[("frozen", 42.5)], by[("constant velocity", 42.5)]
    assert frozen["survived_steps"] == constant["survived_steps"] >= by[("FiLM", 42.5)]["survived_steps"]
    assert frozen["rollout_mse_full"] == frozen["rollout_mse"] > 0 and np.isnan(frozen["one_step_acc_mse"])
    assert np.isfinite(constant["deposit_length_error"])
    # Every metric has its bootstrap interval around the median.
    cells = {(r["method"], r["material"]): r for r in summary}
    film = cells[("FiLM", "42.5")]
    assert float(film["rollout_mse_ci_low"]) <= float(film["rollout_mse_median"]) <= float(film["rollout_mse_ci_high"])
    assert film["seeds"] == "1" and film["n"] == "1"
    # Provenance: the table names the exact weights of every method (path and sha256).
    from matgns.lit.checkpoints import file_sha256

    used = json.loads((tmp_path / "checkpoints.json").read_text())
    assert used["FiLM"]["sha256"] == file_sha256(ckpt["film"])
    assert used["fine-tuned"]["(40.0,)"]["sha256"] == file_sha256(ckpt["finetune40"])
    text = (tmp_path / "materials.md").read_text()
    assert "| 42.5 | extrapolated |" in text and "| material | category | pretrained | FiLM | fine-tuned |" in text
    for png in ("materials_rollout_mse.png", "materials_rollout_mse_first.png", "materials_one_step_acc_mse.png",
                "materials_energy.png",
                "materials_qualitative.png"):  # fmt: skip
        assert (tmp_path / png).stat().st_size > 10_000


def test_materials_analysis_takes_one_checkpoint_per_seed(runs, tmp_path):
    """A list of checkpoints is one method trained with several seeds: every seed is rolled out on the same
    columns, summarised together (``seeds``) and recorded in checkpoints.json as a list."""
    tmp, ckpt = runs
    methods = f"analysis.methods={{pretrained: {ckpt['pretrain']}, FiLM: [{ckpt['film']}, {ckpt['pretrain']}]}}"
    result = analyze(tmp, "analysis=materials", methods, f"paths.output_dir={tmp_path}", "analysis.per_material=1",
                     "analysis.one_step_frames=2", "analysis.horizon=5", "analysis.naive_baselines=false",
                     "analysis.max_frames=12")  # fmt: skip
    rows = result["rows"]
    film = [r for r in rows if r["method"] == "FiLM" and r["material"] == 42.5]
    assert sorted(r["seed"] for r in film) == [0, 1] and {r["trajectory"] for r in film} == {film[0]["trajectory"]}
    assert film[0]["rollout_mse"] != film[1]["rollout_mse"]  # two different models
    assert not any(r["method"] in ("frozen", "constant velocity") for r in rows)
    summary = {(s["method"], s["material"]): s for s in json.loads((tmp_path / "materials_summary.json").read_text())}
    cell = summary[("FiLM", "42.5")]
    assert cell["seeds"] == 2 and cell["n"] == 1
    assert cell["rollout_mse_median"] == pytest.approx(np.median([r["rollout_mse"] for r in film]))
    assert cell["rollout_mse_ci_low"] <= min(r["rollout_mse"] for r in film) + 1e-12
    used = json.loads((tmp_path / "checkpoints.json").read_text())
    assert [e["path"] for e in used["FiLM"]] == [ckpt["film"], ckpt["pretrain"]]


def test_film_pca_analysis_end_to_end(runs, tmp_path):
    tmp, ckpt = runs
    result = analyze(tmp, "analysis=film_pca", f"analysis.checkpoint={ckpt['film']}", f"paths.output_dir={tmp_path}",
                     "analysis.count=5", "analysis.trajectories=1", "analysis.frames=2")  # fmt: skip
    assert sorted(result["result"]) == ["block0.edge", "block0.node"]  # data=friction: FiLM on block 1
    report = json.loads((tmp_path / "film_pca.json").read_text())
    assert report["block0.node"]["points"] == 5 * 2 * 32
    assert (tmp_path / "film_pca.png").stat().st_size > 10_000
    with pytest.raises(ValueError, match="is not a FiLM model"):
        analyze(tmp, "analysis=film_pca", f"analysis.checkpoint={ckpt['pretrain']}", f"paths.output_dir={tmp_path}")


def test_timing_table_reads_the_runs_and_times_mpm_against_gns(runs, tmp_path):
    tmp, ckpt = runs
    result = analyze(tmp, "analysis=timing", f"analysis.checkpoint={ckpt['film']}", f"paths.output_dir={tmp_path}",
                     f"analysis.study_dir={tmp / 'logs'}")  # fmt: skip
    methods = {r["method"] for r in result["runs"]}
    assert methods == {"pretrain", "finetune", "film"}
    assert all(r["steps"] == 4 and r["wall_time_s"] > 0 for r in result["runs"])
    from matgns.runtime import cpu_name

    for r in result["runs"]:  # fractional passes (finding C8's epochs) and the processor, not just "cpu"
        summary = json.loads((tmp / "logs" / r["run"] / "train_summary.json").read_text())
        assert summary["samples_seen"] % 4 == 0 and summary["samples_seen"] >= 4  # 4 steps of whole batches
        assert r["epochs"] == pytest.approx(summary["samples_seen"] / summary["train_samples"])
        assert r["device"] == cpu_name() and r["epochs"] != int(r["epochs"])
        assert summary["training_time_covers_resumes"] and r["wall_time_s"] == summary["training_time_s"] > 0
        assert summary["validations"] >= 1 and 0 < summary["validation_time_s"] < summary["training_time_s"]
    t = result["trajectory"]
    assert t["frames"] == 15 and t["mpm_s"] > 0 and t["gns_s"] > 0
    text = (tmp_path / "timing.md").read_text()
    assert "Device:" in text and "| MPM (ground truth) | 15 |" in text


def test_the_timing_table_counts_a_resumed_run_over_its_resumes_only_where_its_checkpoint_carried_the_time(
        tmp_path, caplog):  # fmt: skip
    """A run resumed from a checkpoint that carried its training time (``TrainingTime``) is timed over every
    resume; one resumed from an older checkpoint, or a summary from before, by its last fit alone, with a warning;
    a baseline's stage 1 adds to its stage 2."""
    from matgns.workflows.analyses import run_timing

    def run(name, **summary):
        (tmp_path / name).mkdir()
        record = {"global_step": 10, "trainable_parameters": 1, **summary}
        (tmp_path / name / "train_summary.json").write_text(json.dumps(record))

    run("whole", method="finetune", wall_time_s=5.0, training_time_s=30.0, training_time_covers_resumes=True,
        resumed_from="last.ckpt")  # fmt: skip
    run("partial", method="film", wall_time_s=5.0, training_time_s=6.0, training_time_covers_resumes=False,
        resumed_from="last.ckpt")  # fmt: skip
    run("baseline", method="baseline", wall_time_s=5.0, training_time_s=7.0, training_time_covers_resumes=True,
        stage1={"wall_time_s": 2.0, "training_time_s": 3.0, "training_time_covers_resumes": True})  # fmt: skip
    run("old", method="pretrain", wall_time_s=4.0, resumed_from="last.ckpt")
    timing = {"checkpoint_name": "x", "frames": 10, "mpm_s": 1.0, "gns_s": 0.5}
    with caplog.at_level("WARNING", logger="matgns"):
        rows = {r["method"]: r for r in run_timing(tmp_path, timing, tmp_path / "out")["runs"]}
    assert {m: r["wall_time_s"] for m, r in rows.items()} == {"finetune": 30.0, "film": 5.0, "baseline": 10.0,
                                                              "pretrain": 4.0}  # fmt: skip
    warned = [r.getMessage() for r in caplog.records if "covers only the last part" in r.getMessage()]
    assert len(warned) == 2 and not any("whole" in w for w in warned)


def test_materials_analysis_passes_the_wall_projection_to_every_rollout(runs, tmp_path, monkeypatch):
    """analysis.wall_projection=true (the findings' presets): each rollout clamps into the box; default off."""
    import matgns.workflows.per_material as per_material

    tmp, ckpt = runs
    seen = []
    real = per_material.rollout

    def spy(*args, **kwargs):
        seen.append(kwargs.get("wall_projection"))
        return real(*args, **kwargs)

    monkeypatch.setattr(per_material, "rollout", spy)
    common = [f"analysis.methods={{pretrained: {ckpt['pretrain']}}}", "analysis=materials", "material=[20,40]",
              "analysis.per_material=1", "analysis.one_step_frames=2", "analysis.horizon=5"]  # fmt: skip
    analyze(tmp, *common, f"paths.output_dir={tmp_path / 'plain'}")
    assert seen == [False, False]
    rows = analyze(tmp, *common, "analysis.wall_projection=true", f"paths.output_dir={tmp_path / 'walls'}")["rows"]
    assert seen[2:] == [True, True] and all(r["failed_at_step"] is None for r in rows)
