"""The numbers of the usable-simulator bar (README "A usable cpu-scale GNS"): naive baselines, in-box and
full-length accounting, end errors of runout and height, the wall projection, and held-out column shapes."""

from __future__ import annotations

import math

import numpy as np
import pytest
import torch
from test_generation import planned

from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE
from matgns.rollout import LEFT_DOMAIN, rollout
from matgns.workflows.evaluation import bar_metrics, bar_summary, baseline_rollouts

BOUNDS = np.array([[0.0, 1.0], [0.0, 1.0]])


def moving_cloud(frames: int = 20, n: int = 8) -> np.ndarray:
    """Particles in uniform acceleration (a = 1e-4 per frame^2 in x): the constant-velocity baseline is off by
    a (k^2 - k) / 2 ... in closed form, and freezing by the whole displacement."""
    rng = np.random.default_rng(0)
    x0 = rng.uniform(0.3, 0.5, (n, 2))
    t = np.arange(frames, dtype=np.float64)[:, None, None]
    return x0[None] + np.array([2e-3, 0.0]) * t + np.array([1e-4, 0.0]) * t**2 / 2


def test_baselines_are_the_frozen_and_the_constant_velocity_simulators_in_closed_form():
    truth = moving_cloud()
    base = baseline_rollouts(truth, 6)
    assert base["frozen"].shape == truth.shape and np.array_equal(base["frozen"][:6], truth[:6])
    np.testing.assert_allclose(base["frozen"][6:], np.broadcast_to(truth[5], truth[6:].shape))
    # from frame 5 with velocity v5 = x5 - x4: x_{5+k} - (x5 + k v5) = a (k^2 + k) / 2 in x, 0 in y
    k = np.arange(1, 15, dtype=np.float64)
    gap = truth[6:, :, 0] - base["constant_velocity"][6:, :, 0]
    np.testing.assert_allclose(gap, np.broadcast_to((1e-4 * (k**2 + k) / 2)[:, None], gap.shape), atol=1e-12)
    np.testing.assert_allclose(base["constant_velocity"][6:, :, 1], truth[6:, :, 1], atol=1e-12)


def test_a_perfect_rollout_scores_zero_end_errors_and_beats_both_baselines_infinitely():
    truth = moving_cloud()
    types = np.full(truth.shape[1], SAND_TYPE)
    row = bar_metrics(truth, truth, 6, types, BOUNDS) | {"rollout_mse": 0.0}
    assert row["steps_survived"] == 14 and row["full_length"] == 1.0
    assert row["in_box"] == 1.0 and row["in_box_fraction"] == 1.0
    assert row["runout_error_end"] == 0.0 and row["height_error_end"] == 0.0
    assert row["frozen_mse"] > row["constant_velocity_mse"] > 0
    summary = bar_summary([row])
    assert summary["all_full_length_in_box"] == 1.0 and math.isnan(summary["frozen_mse_over_gns"])  # 0 MSE


def test_particles_outside_the_box_and_short_rollouts_are_counted_not_hidden():
    truth = moving_cloud()
    types = np.full(truth.shape[1], SAND_TYPE)
    types[0] = KINEMATIC_TYPE  # kinematic particles do not count
    pred = truth.copy()
    pred[10:, 1, 1] = -0.01  # one material particle under the floor for 10 of the 14 predicted frames
    pred[:, 0] = 5.0  # the kinematic one anywhere
    row = bar_metrics(pred, truth, 6, types, BOUNDS)
    assert row["in_box"] == 0.0
    assert row["in_box_fraction"] == pytest.approx(1 - 10 / (14 * 7))
    assert row["first_exit_step"] == 5.0 and row["exit_walls"] == "y_low"  # frame 10 = predicted step 5, the floor
    left = pred.copy()
    left[8:, 2, 0] = -0.02
    both = bar_metrics(left, truth, 6, types, BOUNDS)
    assert both["first_exit_step"] == 3.0 and both["exit_walls"] == "x_low"
    left[8, 3] = [1.01, -0.01]  # at that same step another particle crosses the right wall and the floor
    assert bar_metrics(left, truth, 6, types, BOUNDS)["exit_walls"] == "x_low+x_high+y_low"
    inside = bar_metrics(truth, truth, 6, types, BOUNDS)
    assert math.isnan(inside["first_exit_step"]) and inside["exit_walls"] == ""
    assert bar_summary([dict(both, rollout_mse=1.0), dict(row, rollout_mse=1.0), dict(inside, rollout_mse=1.0)])[
        "exits_x_low"] == 1.0
    short = bar_metrics(truth[:12], truth, 6, types, BOUNDS)  # the rollout stopped after 6 steps
    assert short["steps_survived"] == 6 and short["full_length"] == 0.0
    assert math.isnan(short["runout_error_end"]) and math.isnan(short["height_error_end"])
    rows = [dict(row, rollout_mse=1e-6), dict(short, rollout_mse=1e-6)]
    summary = bar_summary(rows)
    assert summary["all_full_length_in_box"] == 0.0
    assert math.isnan(summary["runout_error_end_median"]) and math.isnan(summary["frozen_mse_over_gns"])


def test_end_errors_are_relative_to_the_initial_column():
    truth = moving_cloud()
    types = np.full(truth.shape[1], SAND_TYPE)
    pred = truth.copy()
    xs = pred[-1, :, 0]
    pred[-1, xs.argmax(), 0] += 0.01  # runout 1 cm longer at the end
    pred[-1, :, 1] *= 0.9  # height 10 % lower
    row = bar_metrics(pred, truth, 6, types, BOUNDS)
    length0 = truth[0, :, 0].max() - truth[0, :, 0].min()
    assert row["runout_error_end"] == pytest.approx(0.01 / length0)
    assert row["height_error_end"] == pytest.approx(0.1 * truth[-1, :, 1].max() / truth[0, :, 1].max())
    both = bar_summary([dict(row, rollout_mse=1.0), dict(row, runout_error_end=0.5, rollout_mse=1.0)])
    assert both["runout_error_end_worst"] == 0.5


class Falling(torch.nn.Module):
    """A 'model' whose particles fall at 1 cm per frame: it leaves the box unless the wall projection holds it."""

    def __init__(self):
        super().__init__()
        self.config = type("C", (), {"input_sequence_length": 6, "connectivity_radius": 0.02})()
        self.register_buffer("bounds", torch.tensor([[0.0, 1.0], [0.0, 1.0]]))

    def predict_positions(self, window, particle_type, batch, material=None):
        return window[:, -1] - torch.tensor([0.0, 0.01])


def test_wall_projection_keeps_particles_on_the_floor_and_is_off_by_default():
    truth = torch.tensor([[[0.5, 0.05]]]).repeat(60, 1, 1)
    types, batch = torch.full((1,), SAND_TYPE), torch.zeros(1, dtype=torch.long)
    free = rollout(Falling(), truth, types, batch)
    assert free.failure is not None and free.failure["reason"] == LEFT_DOMAIN
    held = rollout(Falling(), truth, types, batch, wall_projection=True)
    assert held.failure is None and held.num_frames == 60
    assert float(held.positions[-1, 0, 1]) == 0.0 and float(held.positions[:, 0, 1].min()) == 0.0


def test_held_out_shapes_are_fixed_columns_away_from_the_wall():
    _, mpm, specs = planned("data=pretrain_shapes")
    assert [s.split for s in specs] == ["test"] * 5
    ratios = [s.scene.height / s.scene.width for s in specs]
    assert min(ratios) == pytest.approx(0.5) and max(ratios) == pytest.approx(2.0)
    assert min(s.scene.x0 for s in specs) >= 0.4
    _, _, pretrain = planned("data=pretrain")
    assert max(s.scene.x0 for s in pretrain) <= 0.3 + 1e-9  # no training column starts that far from the wall


def test_a_bad_shape_is_refused_naming_the_split_and_allowed_keys():
    from matgns.workflows import generation

    data, mpm, _ = planned("data=pretrain_shapes")
    data["splits"]["test"]["shapes"] = [{"width": 0.2, "depth": 0.1}]
    with pytest.raises(ValueError, match=r"splits\.test\.shapes\[0\].*allowed keys"):
        generation.plan_dataset(data, mpm)


def test_deposit_errors_are_relative_to_the_mpm_deposit():
    """The field's figure (gns JOSS: 'within 5 % of the MPM'): |L_GNS - L_MPM| / L_MPM at the last frame."""
    truth = moving_cloud()
    x_end = truth[-1, :, 0]
    truth[-1, :, 0] = x_end.min() + 1.5 * (x_end - x_end.min())  # the deposit spreads to 1.5 L0
    types = np.full(truth.shape[1], SAND_TYPE)
    pred = truth.copy()
    xs = pred[-1, :, 0]
    pred[-1, xs.argmax(), 0] += 0.01  # deposit 1 cm longer at the end
    pred[-1, :, 1] *= 0.9  # height 10 % lower
    row = bar_metrics(pred, truth, 6, types, BOUNDS)
    length_end = truth[-1, :, 0].max() - truth[-1, :, 0].min()
    assert row["runout_error_end"] == pytest.approx(1.5 * row["deposit_length_error"])  # / L0 against / L_MPM
    assert row["deposit_length_error"] == pytest.approx(0.01 / length_end)
    assert row["deposit_height_error"] == pytest.approx(0.1)
    worse = dict(row, deposit_length_error=0.2, rollout_mse=1.0)
    summary = bar_summary([dict(row, rollout_mse=1.0), worse, dict(row, rollout_mse=1.0)])
    assert summary["deposit_length_error_median"] == pytest.approx(0.01 / length_end)
    assert summary["deposit_length_error_worst"] == 0.2
    short = bar_metrics(truth[:12], truth, 6, types, BOUNDS)
    assert math.isnan(short["deposit_length_error"]) and math.isnan(short["deposit_height_error"])


def test_evaluation_mse_of_a_stopped_rollout_covers_the_whole_horizon():
    """A rollout that left the box after a few steps is scored over all 54 steps, held at its last frame: its MSE
    is the frozen tail's, not the small error of the steps it reached."""
    from matgns.workflows.evaluation import full_horizon_metrics, trajectory_metrics

    truth = torch.tensor([[[0.5, 0.05]]]).repeat(60, 1, 1)
    types = torch.full((1,), SAND_TYPE)
    result = rollout(Falling(), truth, types, torch.zeros(1, dtype=torch.long))
    assert result.failure is not None and result.num_frames < 60
    length, n = 6, result.num_frames  # the model's input window; frames kept (the last one still inside)
    row = full_horizon_metrics(result, truth.numpy(), length, types.numpy())
    assert row["rollout_steps"] == n - length
    reached = trajectory_metrics(result.positions.numpy(), truth.numpy(), length, types.numpy())["rollout_mse"]
    steps = np.arange(1, n - length + 1)  # predicted step k is 1 cm x k below the truth (x agrees: / 2 over axes)
    last_gap = (0.01 * steps[-1]) ** 2 / 2
    expected = (np.sum((0.01 * steps) ** 2 / 2) + (60 - n) * last_gap) / (60 - length)
    assert row["rollout_mse"] == pytest.approx(expected, rel=1e-5)
    assert row["rollout_mse"] > 2 * reached


def test_the_one_step_error_over_every_frame_is_the_mean_of_each_frames_error():
    """one_step_frames=None: every frame (the paper's test loss), where 4 sampled frames give their own mean."""
    from matgns.models import GNS, GNSConfig
    from matgns.workflows.evaluation import one_step_errors

    torch.manual_seed(0)
    meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [3e-4, 3e-4],
            "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4]}  # fmt: skip
    model = GNS(GNSConfig(latent_dim=8, hidden_dim=8, num_message_passing=1, connectivity_radius=0.1, noise_std=0.0),
                meta).eval()  # fmt: skip
    positions = 0.3 + 0.4 * torch.rand(1, 12, 2) + torch.cumsum(1e-3 * torch.randn(14, 12, 2), dim=0)
    types = torch.full((12,), 5)
    every = one_step_errors(model, positions, types, None, None)
    # frame t alone: the 6 frames before it and itself
    each = [one_step_errors(model, positions[t - 6 : t + 1], types, None, 1)["one_step_acc_mse"] for t in range(6, 14)]
    assert every["one_step_acc_mse"] == pytest.approx(float(np.mean(each)), rel=1e-6)
    sampled = one_step_errors(model, positions, types, None, 4)["one_step_acc_mse"]
    assert sampled != pytest.approx(every["one_step_acc_mse"], rel=1e-9)
