"""The inverse problem: objectives by hand, BO on a planted minimum, gradient recovery of a known kappa on a tiny
FiLM model, the mismatch errors, and `invert.py` end to end on a tiny checkpoint and dataset."""

from __future__ import annotations

import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch
from hydra import compose, initialize_config_dir
from tiny import compose_train as tiny_compose
from tiny import tiny

from matgns.data.samples import MATERIAL_FEATURES
from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE
from matgns.lit import load_module
from matgns.models.film import FiLMConfig, FiLMGNS
from matgns.models.gns import GNS, GNSConfig
from matgns.objectives import chamfer, make_objective, max_paired_distance, mean_distance, mped, runout_height
from matgns.rollout import rollout
from matgns.tasks.invert import load_target
from matgns.workflows.inverse import (
    TORCH_FEATURES,
    InverseProblem,
    Parameter,
    bayesian_optimize,
    check_model,
    check_prior,
    check_target,
    differentiable_rollout,
    gradient_optimize,
    make_parameter,
)

ROOT = Path(__file__).resolve().parents[1]

# ------------------------------------------------------------------------------------------ objectives

X = torch.tensor([[0.0, 0.0], [1.0, 0.0]])
Y = torch.tensor([[0.0, 1.0], [3.0, 0.0]])  # |x0-y0| = 1, |x0-y1| = 3, |x1-y0| = sqrt 2, |x1-y1| = 2


def test_mped_is_the_largest_distance_over_all_pairs_and_not_zero_for_identical_clouds():
    assert float(mped(X, Y)) == pytest.approx(3.0)
    assert float(mped(X, X)) == pytest.approx(1.0)  # the cloud's diameter: MPED measures spread, not agreement
    assert float(mped(Y, Y)) == pytest.approx(math.sqrt(10.0))


def test_max_paired_distance_is_the_worst_particle_against_its_own_target_and_zero_at_agreement():
    """The reading of the paper's MPED that can reach its reported 5.8e-5 at the optimum (issue 25)."""
    assert float(max_paired_distance(X, Y)) == pytest.approx(2.0)  # |x1 - y1| = 2 > |x0 - y0| = 1
    assert float(max_paired_distance(X, X)) == 0.0
    assert float(max_paired_distance(X, X + 5.8e-5)) == pytest.approx(5.8e-5 * math.sqrt(2), rel=1e-3)
    with pytest.raises(ValueError, match="same particle count"):
        max_paired_distance(X, Y[:1])


def test_mean_distance_pairs_particle_i_with_particle_i():
    assert float(mean_distance(X, Y)) == pytest.approx(1.5)
    assert float(mean_distance(X, X)) == 0.0
    x = X.clone().requires_grad_(True)
    mean_distance(x, Y).backward()  # d/dx_i of |x_i - y_i| / 2 = unit(x_i - y_i) / 2
    torch.testing.assert_close(x.grad, torch.tensor([[0.0, -0.5], [-0.5, 0.0]]))


def test_chamfer_is_symmetric_mean_nearest_distance():
    expected = (1.0 + math.sqrt(2.0)) / 2 + (1.0 + 2.0) / 2
    assert float(chamfer(X, Y)) == pytest.approx(expected)
    assert float(chamfer(Y, X)) == pytest.approx(expected)
    assert float(chamfer(X, X)) == 0.0
    assert float(chamfer(X, torch.tensor([[0.0, 1.0]]))) == pytest.approx((1.0 + math.sqrt(2.0)) / 2 + 1.0)


def test_runout_height_error_is_relative_to_the_initial_column():
    target = torch.tensor([[0.0, 0.0], [0.2, 0.3]])  # extent 0.2, height 0.3
    pred = torch.tensor([[0.0, 0.0], [0.3, 0.25]])  # extent 0.3, height 0.25
    assert float(runout_height(pred, target, 0.1, 0.5)) == pytest.approx(0.1 / 0.1 + 0.05 / 0.5)
    initial = torch.tensor([[0.0, 0.0], [0.1, 0.5]])
    assert float(make_objective("runout_height", initial)(pred, target)) == pytest.approx(1.1)


def test_objectives_refuse_clouds_they_cannot_compare():
    with pytest.raises(ValueError, match="same particle count; got 2 predicted and 1 target"):
        mean_distance(X, Y[:1])
    with pytest.raises(ValueError, match="dim 2, target dim 3"):
        chamfer(X, torch.zeros(2, 3))
    with pytest.raises(ValueError, match="particles >= 1"):
        mped(X[:0], Y)
    with pytest.raises(ValueError, match="objective='mse'; allowed: mped, max_paired_distance, mean_distance, "
                                         "chamfer, runout_height"):
        make_objective("mse")


# ------------------------------------------------------------------------------------------- parameter


def test_torch_feature_conversions_match_the_dataset_features():
    for key, (material_key, convert) in MATERIAL_FEATURES.items():
        value = 0.3 if material_key == "poisson_ratio" else 23.0 if "angle" in material_key else 1234.0
        expected = convert(value)
        assert float(TORCH_FEATURES[key](torch.tensor(value, dtype=torch.float64))) == pytest.approx(expected), key


def test_kappa_is_the_checkpoint_normalised_feature_and_other_keys_are_held():
    p = make_parameter({"keys": ["cohesion"], "normalization": {"cohesion": [1.0, 0.5]}})
    assert (p.material_key, p.unit) == ("cohesion", "Pa")
    assert float(p.kappa(1200.0)) == pytest.approx(0.4)  # (1.2 kPa - 1.0) / 0.5
    two = {"keys": ["tan_phi", "cohesion"], "normalization": {"tan_phi": [0.5, 0.1], "cohesion": [0.5, 0.25]}}
    p = make_parameter(two, "tan_phi", {"friction_angle": 30.0, "cohesion": 1000.0})
    kappa = p.kappa(45.0)
    assert kappa.shape == (1, 2) and p.unit == "deg"
    torch.testing.assert_close(kappa, torch.tensor([[(1.0 - 0.5) / 0.1, (1.0 - 0.5) / 0.25]]))
    with pytest.raises(ValueError, match=r"conditions on \['tan_phi', 'cohesion'\]; set parameter="):
        make_parameter(two)
    with pytest.raises(ValueError, match="parameter='density' is not a material key"):
        make_parameter(two, "density")


def test_prior_is_checked_against_the_parameter_range():
    friction = make_parameter({"keys": ["tan_phi"], "normalization": {"tan_phi": [0.6, 0.1]}})
    assert check_prior([17.5, 42.5], friction) == (17.5, 42.5)
    with pytest.raises(ValueError, match=r"prior=\[500.0, 1375.0\] deg is outside the allowed range \[0.0, 90.0\)"):
        check_prior([500.0, 1375.0], friction)
    with pytest.raises(ValueError, match="low < high"):
        check_prior([40.0, 20.0], friction)
    with pytest.raises(ValueError, match="two numbers"):
        check_prior([20.0], friction)


# ------------------------------------------------------------------------------------------ optimisers


def test_bayesian_optimisation_finds_a_planted_minimum_within_its_budget():
    calls = []

    def fn(v: float) -> float:
        calls.append(v)
        return (v - 0.731) ** 2 + 0.1 * math.sin(3 * v)

    grid = np.linspace(0, 2, 200001)
    planted = float(grid[np.argmin((grid - 0.731) ** 2 + 0.1 * np.sin(3 * grid))])
    result = bayesian_optimize(fn, 0.0, 2.0, n_trials=12, seed=0, startup_trials=3)
    assert result["evaluations"] == 12 and len(calls) == result["rollouts"] <= 12 and result["failed_evaluations"] == 0
    assert len(set(calls)) == len(calls)  # a value proposed twice is not rolled out twice
    assert abs(result["estimate"] - planted) < 0.01 and result["chosen_by"] == "gp"
    assert result["trace"][-1]["best_value"] == result["best_overall"]["value"]
    first = min(result["trace"][:3], key=lambda t: t["loss"])  # the 3 random points, reported apart
    assert result["initial_best"] == {"value": first["value"], "loss": first["loss"]}
    again = bayesian_optimize(fn, 0.0, 2.0, n_trials=12, seed=0, startup_trials=3)
    assert [t["value"] for t in again["trace"]] == [t["value"] for t in result["trace"]]  # seeded


def test_the_estimate_is_what_the_gp_chose_not_a_lucky_initial_point():
    """Issue 25: the MPM + mean-distance "0.07 %" was the second random start, not a point the GP chose. A loss
    whose minimum a random start happens to hit stays the initial design's best; the estimate is the GP's."""
    def fn(v: float) -> float:
        return (v - 0.5) ** 2

    probe = bayesian_optimize(fn, 0.0, 2.0, n_trials=3, seed=0, startup_trials=3)  # all random: where they land
    target = probe["trace"][1]["value"]  # plant the minimum on the second random start

    result = bayesian_optimize(lambda v: abs(v - target), 0.0, 2.0, n_trials=5, seed=0, startup_trials=3)
    assert result["initial_best"]["value"] == target and result["initial_best"]["loss"] == 0.0
    assert result["chosen_by"] == "gp" and result["estimate"] in [t["value"] for t in result["trace"][3:]]
    assert result["best_overall"]["value"] == target
    assert probe["chosen_by"] == "initial design" and probe["estimate"] == probe["best_overall"]["value"]


def test_bayesian_seeds_report_the_median_estimate_and_every_seed():
    from matgns.workflows.inverse import bayesian_seeds

    calls = []

    def fn(v: float) -> float:
        calls.append(v)
        return (v - 0.731) ** 2

    result = bayesian_seeds(fn, 0.0, 2.0, seeds=[0, 1, 2, 3, 4], true_value=0.731, n_trials=8, startup_trials=3)
    estimates = sorted(r["estimate"] for r in result["per_seed"])
    assert [r["seed"] for r in result["per_seed"]] == [0, 1, 2, 3, 4]
    assert result["estimate"] == estimates[2] and result["estimate_range"] == [estimates[0], estimates[-1]]
    assert result["rel_error"] == pytest.approx(abs(estimates[2] - 0.731) / 0.731)
    assert len(calls) == result["rollouts"]  # the median is an evaluated point: no extra rollout
    assert len({r["initial_best"]["value"] for r in result["per_seed"]}) == 5  # each seed its own random start
    with pytest.raises(ValueError, match="at least one seed"):
        bayesian_seeds(fn, 0.0, 2.0, seeds=[])


def test_a_noisy_target_keeps_its_input_frames_and_walls_and_is_seeded():
    from matgns.workflows.inverse import INPUT_FRAMES, observe

    positions = torch.rand(20, 10, 2, dtype=torch.float64)
    types = torch.full((10,), 5)
    types[-2:] = KINEMATIC_TYPE
    noisy = observe(positions, types, 1e-3, seed=7)
    torch.testing.assert_close(noisy[:INPUT_FRAMES], positions[:INPUT_FRAMES], rtol=0, atol=0)
    torch.testing.assert_close(noisy[:, -2:], positions[:, -2:], rtol=0, atol=0)  # kinematic particles exact
    diff = (noisy - positions)[INPUT_FRAMES:, :-2]
    assert float(diff.std()) == pytest.approx(1e-3, rel=0.15) and abs(float(diff.mean())) < 3e-4
    torch.testing.assert_close(observe(positions, types, 1e-3, seed=7), noisy, rtol=0, atol=0)
    assert observe(positions, types, 0.0) is positions
    with pytest.raises(ValueError, match="target_noise_std=-1.0: want >= 0 m"):
        observe(positions, types, -1.0)


def test_bayesian_optimisation_counts_non_finite_rollouts_as_failed_trials():
    result = bayesian_optimize(lambda v: float("nan") if v > 1.0 else (v - 0.5) ** 2, 0.0, 2.0, n_trials=8, seed=1,
                               startup_trials=4)  # fmt: skip
    assert result["failed_evaluations"] == sum(t["value"] > 1.0 for t in result["trace"]) > 0
    assert result["estimate"] <= 1.0 and math.isfinite(result["loss"])


@pytest.mark.parametrize("optimizer", ["adam", "lbfgs"])
def test_gradient_descent_stays_in_the_prior(optimizer):
    result = gradient_optimize(lambda v: (v - 3.0) ** 2, 0.0, 2.0, init=0.5, optimizer=optimizer, steps=40)
    assert result["estimate"] == pytest.approx(2.0) and result["at_prior_bound"]
    assert all(0.0 <= t["value"] <= 2.0 for t in result["trace"]) and result["evaluations"] <= 40


# ---------------------------------------------------------------------------------- a tiny FiLM model

META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [3e-4, 3e-4],
        "acc_mean": [0.0, 0.0], "acc_std": [2e-5, 2e-5]}  # fmt: skip
CONFIG = GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=2, connectivity_radius=0.05, noise_std=0.0)
COHESION = Parameter("cohesion", "cohesion", "Pa", mean=1.0, std=0.5)  # kappa = (c / 1000 - 1) / 0.5
TRUE_C = 1200.0  # kappa 0.4
STEPS = 20


def tiny_film() -> FiLMGNS:
    """A random backbone with a random (non-identity) conditioner, so kappa changes the dynamics."""
    torch.manual_seed(0)
    model = FiLMGNS(CONFIG, META, FiLMConfig(blocks=2, kappa_dim=1, cond_hidden=8, film_hidden=8))
    with torch.no_grad():
        for p in model.film.film_mlp.linears[-1].parameters():
            p.normal_(0.0, 0.5)
    return model.eval()


def resting_column(side: int = 6) -> tuple[torch.Tensor, torch.Tensor]:
    """6 frames of a side x side lattice at rest, spacing 0.02 m (about 12 neighbours within R)."""
    xs = 0.2 + 0.02 * torch.arange(side, dtype=torch.float32)
    grid = torch.cartesian_prod(xs, xs)
    return grid[None].repeat(6, 1, 1), torch.full((side * side,), SAND_TYPE)


@pytest.fixture(scope="module")
def known_target():
    model = tiny_film()
    start, types = resting_column()
    batch = torch.zeros(len(types), dtype=torch.long)
    with torch.no_grad():
        positions = differentiable_rollout(model, start, types, batch, COHESION.kappa(TRUE_C), STEPS)
    return model, positions, types


def test_differentiable_rollout_matches_the_inference_rollout(known_target):
    model, positions, types = known_target
    batch = torch.zeros(len(types), dtype=torch.long)
    kappa = COHESION.kappa(900.0)
    reference = rollout(model, positions, types, batch, kappa).positions
    with torch.no_grad():
        ours = differentiable_rollout(model, positions, types, batch, kappa, STEPS)
    torch.testing.assert_close(ours, reference, rtol=0, atol=0)
    assert float((positions[-1] - positions[5]).norm(dim=-1).mean()) > 1e-3  # it moves: kappa has work to do


def test_gradient_through_the_rollout_is_right_with_and_without_checkpointing(known_target):
    model, positions, types = known_target
    grads = []
    for ckpt in (True, False):
        problem = InverseProblem(model, positions, types, COHESION, "mean_distance", checkpoint=ckpt)
        v = torch.tensor(900.0, dtype=torch.float64, requires_grad=True)
        problem.loss(v).backward()
        grads.append(float(v.grad))
    h = 25.0  # float32 positions: a smaller step is rounding noise
    finite_difference = (problem.evaluate(900.0 + h) - problem.evaluate(900.0 - h)) / (2 * h)
    assert grads[0] == pytest.approx(grads[1], rel=1e-5)
    assert grads[0] == pytest.approx(finite_difference, rel=2e-2) and grads[0] < 0  # the loss falls towards 1200


@pytest.mark.parametrize("optimizer", ["adam", "lbfgs"])
def test_gradient_inversion_recovers_a_known_cohesion(known_target, optimizer):
    model, positions, types = known_target
    problem = InverseProblem(model, positions, types, COHESION, "mean_distance")
    assert problem.evaluate(TRUE_C) == 0.0  # the target is this model's own rollout
    result = gradient_optimize(problem.loss, 500.0, 1500.0, init=800.0, optimizer=optimizer, steps=30)
    assert abs(result["estimate"] - TRUE_C) < 5.0, result["trace"][-5:]
    assert result["loss"] < 0.02 * problem.evaluate(800.0)


def test_bayesian_optimisation_recovers_a_known_cohesion(known_target):
    model, positions, types = known_target
    problem = InverseProblem(model, positions, types, COHESION, "chamfer")
    result = bayesian_optimize(problem.evaluate, 500.0, 1500.0, n_trials=10, seed=0, startup_trials=3)
    assert abs(result["estimate"] - TRUE_C) < 20.0


# ------------------------------------------------------------------------------------- mismatch errors


def test_a_checkpoint_without_material_input_is_refused():
    with pytest.raises(ValueError, match="has no material input; the inverse problem needs a material-conditioned"):
        check_model(GNS(CONFIG, META))
    assert check_model(GNS(GNSConfig(latent_dim=16, hidden_dim=16, num_message_passing=1, material_dim=1), META)) \
        == "baseline"  # fmt: skip
    assert check_model(tiny_film()) == "film"


def test_targets_that_do_not_fit_the_model_are_refused(known_target):
    model, positions, types = known_target
    assert check_target(model, positions, types) == STEPS
    assert check_target(model, positions, types, horizon=5) == 5
    with pytest.raises(ValueError, match="target positions have dim 3; the model simulates dim 2"):
        check_target(model, torch.zeros(10, 4, 3), types[:4])
    with pytest.raises(ValueError, match=r"particle_type has shape \(35,\); the target has 36 particles"):
        check_target(model, positions, types[:35])
    with pytest.raises(ValueError, match="the target has 6 frames; an inversion needs the 6 input frames"):
        check_target(model, positions[:6], types)
    shifted = positions.clone()
    shifted[3, 7, 0] = 1.5
    with pytest.raises(ValueError, match="target particle 7 at frame 3 is at .* outside the model's bounds"):
        check_target(model, shifted, types)
    with pytest.raises(ValueError, match="horizon=21 must be 1..20 rollout steps"):
        check_target(model, positions, types, horizon=21)
    with pytest.raises(ValueError, match="no non-kinematic particle"):
        check_target(model, positions, torch.full_like(types, KINEMATIC_TYPE))


# ------------------------------------------------------------------------------------------ end to end

TINY = tiny()


def compose_train(tmp: Path, *overrides: str):
    return tiny_compose(tmp, TINY, *overrides)


def compose_invert(data_dir: Path, out: Path, *overrides: str):
    # one BO seed unless a test asks for more: the end-to-end tests check the plumbing (bayesian_seeds is tested
    # on its own), and forward=mpm counts its simulations
    seeds = [] if any(o.startswith("bo.seeds=") for o in overrides) else ["bo.seeds=1"]
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("invert", overrides=["experiment=smoke", f"paths.data_dir={data_dir}", f"paths.output_dir={out}",
                                            "progress=false", *seeds, *overrides])  # fmt: skip


@pytest.fixture(scope="module")
def checkpoints(tmp_path_factory):
    """A tiny pretraining, then a tiny FiLM on the smoke cohesion data (one test trajectory at 1125 Pa)."""
    from matgns.tasks.train import run_train

    tmp = tmp_path_factory.mktemp("invert")
    pre = run_train(compose_train(tmp / "pre"))
    film = run_train(compose_train(tmp / "film", "model=film", "data=cohesion", "model.film.blocks=2",
                                   "data.splits.test.values=[1125.0]",
                                   f"model.pretrained={pre['last_checkpoint']}"))  # fmt: skip
    return {"pretrain": pre["last_checkpoint"], "film": film["last_checkpoint"], "data": tmp / "film" / "data"}


def test_invert_script_writes_both_methods_table_and_plots(checkpoints, tmp_path):
    out = tmp_path / "inv"
    cmd = [sys.executable, str(ROOT / "invert.py"), "experiment=smoke", "data=cohesion",
           f"paths.data_dir={checkpoints['data']}", f"ckpt_path={checkpoints['film']}", "material=1125",
           f"hydra.run.dir={out}", "bo.n_trials=3", "bo.startup_trials=2", "gradient.steps=2", "landscape_points=3",
           "progress=false"]  # fmt: skip
    run = subprocess.run(cmd, capture_output=True, text=True, timeout=600, env=os.environ | {"PROJECT_ROOT": str(ROOT)})
    assert run.returncode == 0, run.stderr[-3000:]
    report = json.loads((out / "inverse.json").read_text())
    assert report["objective"] == "mped" and report["model"] == "film"
    from matgns.lit.checkpoints import file_sha256

    assert report["checkpoint_sha256"] == file_sha256(checkpoints["film"])  # provenance: the weights inverted through
    assert report["parameter"]["prior"] == [500.0, 1375.0] and report["parameter"]["unit"] == "Pa"
    target = report["target"]
    assert target["true_value"] == 1125.0 and target["horizon"] == 15 and target["final_frame"] == 20
    mean, std = report["parameter"]["normalization"]
    assert target["true_kappa"] == pytest.approx((1.125 - mean) / std)
    grad = report["gradient"]
    assert grad["evaluations"] == 2 == len(grad["trace"])
    best = min(grad["trace"], key=lambda t: t["loss"])  # the estimate is the evaluated value with the lowest loss
    assert grad["estimate"] == best["value"] and grad["loss"] == best["loss"]
    bo = report["bo"]  # 5 seeds by default (conf/invert.yaml): the median of the GP's choices, each seed's beside
    assert bo["evaluations"] == 3 == len(bo["trace"]) and bo["seeds"] == [0, 1, 2, 3, 4]
    chosen = sorted(r["estimate"] for r in bo["per_seed"])
    assert bo["estimate"] == chosen[2] and all(r["chosen_by"] == "gp" for r in bo["per_seed"])
    assert "Bayesian optimisation per seed (3 trials each" in (out / "inverse.md").read_text()
    for r in (grad, bo):
        assert r["abs_error"] == pytest.approx(abs(r["estimate"] - 1125.0))
        assert r["rel_error"] == pytest.approx(r["abs_error"] / 1125.0) and r["wall_time_s"] > 0
    first, second = report["gradient"]["trace"]
    assert first["value"] == pytest.approx(937.5)  # the prior's midpoint
    # Adam's first update, by hand: lr (0.05) prior widths (875 Pa) times g / (|g| + eps), against the gradient g
    # of loss / loss(init) in prior widths; ~43.75 Pa, less where g is as small as eps = 1e-8 (this flat, 6-step
    # model: g ~ 1e-4, a 43.747 Pa step).
    g = first["grad"] * 875.0 / first["loss"]
    assert g != 0.0
    assert second["value"] == pytest.approx(937.5 - 0.05 * 875.0 * g / (abs(g) + 1e-8), rel=1e-9)
    assert report["landscape"]["values"] == [500.0, 937.5, 1375.0]
    # The gradient's loss at the midpoint (a differentiable, checkpointed rollout) equals the landscape's MPED
    # there (the no-grad inference rollout): the same rollout and objective by two paths, to float32 rounding.
    assert first["loss"] == pytest.approx(report["landscape"]["losses"]["mped"][1], rel=1e-5)
    # ... and the reported gradient is d MPED / d c of that target, recomputed here by autograd (un-checkpointed).
    module = load_module(checkpoints["film"])
    cfg = compose_invert(checkpoints["data"], tmp_path / "check", "data=cohesion", "material=1125")
    target = load_target(cfg, module.hparams["material"], None)
    parameter = make_parameter(module.hparams["material"], None, target["material"])
    problem = InverseProblem(module.gns.eval(), target["positions"], target["particle_type"], parameter, "mped",
                             checkpoint=False)  # fmt: skip
    value = torch.tensor(937.5, dtype=torch.float64, requires_grad=True)
    loss = problem.loss(value)
    loss.backward()
    assert float(loss) == pytest.approx(first["loss"], rel=1e-6)
    assert float(value.grad) == pytest.approx(first["grad"], rel=1e-4) and float(value.grad) != 0.0
    assert all(len(v) == 3 for v in report["landscape"]["losses"].values())
    assert set(report["at_truth"]) == {"mped", "max_paired_distance", "mean_distance", "chamfer", "runout_height"}
    assert any("MPED" in note for note in report["notes"])
    md = (out / "inverse.md").read_text()
    assert "| Bayesian optimisation (GP) |" in md and "| gradient (adam, lr 0.05) |" in md and "| true value |" in md
    for name in ("landscape.png", "traces.png", "overlay.png"):
        assert (out / name).stat().st_size > 0
    assert "wrote" in run.stdout


@pytest.mark.parametrize("suffix", ["h5", "npz"])
def test_invert_from_a_target_file_with_a_horizon(checkpoints, tmp_path, suffix):
    from matgns.data.convert import hdf5_to_npz
    from matgns.tasks.invert import run_invert

    folder = checkpoints["data"] / "smoke_cpu"
    if suffix == "npz":  # the reference format (pickled tuples, cohesion stored in kPa)
        folder = hdf5_to_npz(folder, tmp_path / "npz")
    cfg = compose_invert(checkpoints["data"], tmp_path, "data=cohesion", f"ckpt_path={checkpoints['film']}",
                         f"target_file={folder / f'test.{suffix}'}", "allow_pickle=true", "horizon=4",
                         "methods=[gradient]", "objective=mean_distance", "gradient.optimizer=lbfgs",
                         "gradient.steps=3", "landscape_points=0")  # fmt: skip
    report = run_invert(cfg)
    assert "bo" not in report and report["gradient"]["evaluations"] == 3
    assert report["target"]["final_frame"] == 9 and report["target"]["true_value"] == pytest.approx(1125.0)
    assert report["target"]["source"].endswith(f"test.{suffix}")
    assert (tmp_path / "inverse.md").exists() and not (tmp_path / "landscape.png").exists()


def test_invert_refuses_a_checkpoint_without_material_input_and_bad_settings(checkpoints, tmp_path):
    from matgns.tasks.invert import run_invert

    cfg = compose_invert(checkpoints["data"], tmp_path, "data=cohesion", f"ckpt_path={checkpoints['pretrain']}")
    with pytest.raises(ValueError, match="has no material input"):
        run_invert(cfg)
    with pytest.raises(ValueError, match="objective='mse'; allowed"):
        run_invert(compose_invert(checkpoints["data"], tmp_path, "objective=mse"))
    with pytest.raises(ValueError, match=r"methods=\['grid'\]; allowed"):
        run_invert(compose_invert(checkpoints["data"], tmp_path, "methods=[grid]"))
    with pytest.raises(ValueError, match="target_index=5: split test holds 1 trajectories"):
        run_invert(compose_invert(checkpoints["data"], tmp_path, "data=cohesion", f"ckpt_path={checkpoints['film']}",
                                  "material=1125", "target_index=5"))  # fmt: skip
