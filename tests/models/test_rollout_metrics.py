"""Rollout mechanics (shapes, kinematic particles, NaN / escape reports) and the torchmetrics metrics."""

from __future__ import annotations

import pytest
import torch

from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE
from matgns.lit import exponential_decay
from matgns.metrics import MaskedMSE, RolloutMSE
from matgns.models.gns import GNS, GNSConfig
from matgns.rollout import rollout

META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
        "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4]}  # fmt: skip


class ConstantAcceleration(GNS):
    """A GNS whose prediction is a fixed normalised acceleration: rollouts become analytic."""

    def __init__(self, acc: tuple[float, float]):
        super().__init__(GNSConfig(latent_dim=8, hidden_dim=8, num_message_passing=1, noise_std=0.0), META)
        self.acc = torch.tensor(acc)

    def forward(self, position_seq, particle_type, batch, material=None, edge_index=None):
        return self.acc.expand(position_seq.shape[0], 2)


def straight_line(frames: int, n: int, v=(1e-3, 0.0)) -> torch.Tensor:
    x0 = torch.rand(n, 2) * 0.2 + 0.4
    return torch.stack([x0 + k * torch.tensor(v) for k in range(frames)])


def test_rollout_is_analytic_for_a_known_model_and_batches_graphs():
    model = ConstantAcceleration((0.0, -1.0))  # a = -1e-4 per frame^2 in y
    truth = straight_line(30, 10)
    batch = torch.tensor([0] * 4 + [1] * 6)
    out = rollout(model, truth, torch.full((10,), SAND_TYPE), batch)
    assert out.failure is None and out.positions.shape == (30, 10, 2)
    assert torch.equal(out.positions[:6], truth[:6])
    k = torch.arange(1, 25, dtype=torch.float32)
    expected_y = truth[5, :, 1][None] - 1e-4 * (k * (k + 1) / 2)[:, None]  # sum of the velocity decrements
    torch.testing.assert_close(out.positions[6:, :, 1], expected_y, atol=1e-5, rtol=0)  # float32 over 24 steps
    torch.testing.assert_close(out.positions[6:, :, 0], truth[6:, :, 0], atol=1e-5, rtol=0)


def test_kinematic_particles_follow_the_ground_truth():
    model = ConstantAcceleration((5.0, 5.0))
    truth = straight_line(12, 5)
    types = torch.tensor([KINEMATIC_TYPE, SAND_TYPE, SAND_TYPE, KINEMATIC_TYPE, SAND_TYPE])
    out = rollout(model, truth, types, torch.zeros(5, dtype=torch.long))
    assert torch.equal(out.positions[:, 0], truth[:, 0]) and torch.equal(out.positions[:, 3], truth[:, 3])
    assert not torch.allclose(out.positions[-1, 1], truth[-1, 1])


def test_escape_and_nan_are_reported_with_their_step():
    model = ConstantAcceleration((0.0, -300.0))  # -0.03 per frame^2: leaves the floor within a few steps
    truth = straight_line(40, 3)
    truth[:, :, 1] = 0.05
    out = rollout(model, truth, torch.full((3,), SAND_TYPE), torch.zeros(3, dtype=torch.long))
    assert out.failure is not None and out.failure["reason"] == "left the domain"
    # y_k = 0.05 - 0.03 k (k + 1) / 2 drops below -R = -0.025 at k = 2 (0.05 - 0.09).
    assert out.failure["step"] == 2 and out.num_frames == 6 + 1
    nan_model = ConstantAcceleration((float("nan"), 0.0))
    out = rollout(nan_model, straight_line(10, 2), torch.full((2,), SAND_TYPE), torch.zeros(2, dtype=torch.long))
    assert out.failure["reason"] == "non-finite" and out.failure["step"] == 1


def test_rollout_needs_the_input_window():
    with pytest.raises(ValueError, match="at least 6 frames"):
        rollout(ConstantAcceleration((0, 0)), straight_line(4, 2), torch.full((2,), SAND_TYPE),
                torch.zeros(2, dtype=torch.long))  # fmt: skip


def test_masked_mse_and_rollout_mse_by_horizon():
    m = MaskedMSE()
    m.update(torch.tensor([[1.0, 1.0], [3.0, 3.0]]), torch.zeros(2, 2), torch.tensor([True, False]))
    assert m.compute().item() == pytest.approx(1.0)
    r = RolloutMSE(max_steps=20, horizons=(1, 5, 10, 50))
    truth = torch.zeros(16, 4, 2)
    pred = truth.clone()
    pred[6:] += torch.arange(1, 11, dtype=torch.float32)[:, None, None]  # error k at predicted step k
    r.update(pred, truth, 6)
    out = r.compute()
    assert out["h1"].item() == pytest.approx(1.0) and out["h5"].item() == pytest.approx(25.0)
    assert out["h10"].item() == pytest.approx(100.0) and "h50" not in out
    assert out["mean"].item() == pytest.approx(sum(k * k for k in range(1, 11)) / 10)


def test_learning_rate_schedule_decays_tenfold_per_decay_steps_to_a_floor():
    assert exponential_decay(0, 1e-4, 5e6, 1e-6) == 1.0
    assert exponential_decay(5_000_000, 1e-4, 5e6, 1e-6) == pytest.approx(0.1)
    assert exponential_decay(50_000_000, 1e-4, 5e6, 1e-6) == pytest.approx(0.01)  # floor 1e-6 / 1e-4


def test_a_stopped_validation_rollout_counts_over_the_whole_horizon_held_frozen(monkeypatch):
    """val/rollout_mse (the best checkpoint's and sweeps' metric): a rollout that stopped after 2 of 10 steps is
    held at its last good frame for the other 8, so it cannot score below a model that tracks all 10."""
    import matgns.lit.module as lit_module
    from matgns.lit.module import GNSModule
    from matgns.rollout import RolloutResult

    meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
            "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4], "dt": 0.01}  # fmt: skip
    module = GNSModule({"latent_dim": 8, "hidden_dim": 8, "num_message_passing": 1, "connectivity_radius": 0.05},
                       meta, validation={"rollout_steps": 10, "one_step_frames": 2})  # fmt: skip
    t = torch.arange(16, dtype=torch.float32)[:, None, None]
    truth = torch.tensor([[0.3, 0.5], [0.32, 0.5]]) + torch.tensor([0.01, 0.0]) * t  # [16, 2, 2], steady drift
    stopped = RolloutResult(truth[:8].clone(), failure={"step": 3, "graph": 0, "reason": "left the domain"})
    monkeypatch.setattr(lit_module, "rollout", lambda *a, **k: stopped)
    batch = {"positions": truth, "particle_type": torch.tensor([SAND_TYPE] * 2),
             "batch": torch.zeros(2, dtype=torch.long)}  # fmt: skip
    module.validation_step(batch, 0)
    assert module.val_rollout.count[:10].min() > 0 and module.val_rollout.count[10:].sum() == 0
    held = torch.cat([truth[:8], truth[7:8].expand(8, 2, 2)])
    expected = ((held[6:16] - truth[6:16]) ** 2).mean(dim=(1, 2))  # 0 for 2 steps, then the frozen lag
    torch.testing.assert_close(module.val_rollout.compute()["mean"], expected.mean(), rtol=1e-5, atol=0)
    assert float(expected.mean()) > 0 and len(module.rollout_failures) == 1
    assert module.rollouts_out_of_box == 1  # the checkpoint rule's count (val/checkpoint_score)
    assert torch.equal(stopped.held_to(5), truth[:5])  # a rollout longer than asked is cut, not held


def test_a_rollout_leaves_the_box_by_any_margin_or_by_stopping_and_counts_per_graph():
    """The checkpoint rule's count (val/rollout_out_of_box): graph 0 dips 1 mm below the floor (inside the stop
    checks' margin, so the rollout goes on), graph 1 stays inside, graph 2's rollout stopped on one of its
    particles; a kinematic particle outside is not the model's."""
    from matgns.rollout import RolloutResult

    bounds = torch.tensor([[0.0, 1.0], [0.0, 1.0]])
    positions = torch.full((8, 4, 2), 0.5)
    positions[7, 0, 1] = -0.001  # graph 0, a predicted frame
    positions[1, 1, 1] = -0.5  # graph 1, an input frame (ground truth): not the rollout's
    positions[:, 3] = -0.2  # graph 1, a kinematic particle
    types = torch.tensor([SAND_TYPE, SAND_TYPE, SAND_TYPE, KINEMATIC_TYPE])
    batch = torch.tensor([0, 1, 2, 1])
    assert RolloutResult(positions).graphs_out_of_box(bounds, types, batch, 6).tolist() == [True, False, False]
    stopped = RolloutResult(positions, failure={"step": 3, "graph": 2, "reason": "left the domain"})
    assert stopped.graphs_out_of_box(bounds, types, batch, 6).tolist() == [True, False, True]
    positions[7, 0, 1] = 0.0  # on the floor is inside
    assert not RolloutResult(positions).graphs_out_of_box(bounds, types, batch, 6).any()


def test_the_checkpoint_score_ranks_rollouts_kept_inside_before_any_rollout_mse():
    from matgns.lit.module import checkpoint_score

    inside_worse_mse = checkpoint_score(torch.tensor(0.0), torch.tensor(50.0))
    one_out_tiny_mse = checkpoint_score(torch.tensor(1.0), torch.tensor(1e-9))
    assert float(inside_worse_mse) < 1.0 < float(one_out_tiny_mse)
    lower = checkpoint_score(torch.tensor(2.0), torch.tensor(1e-4))
    assert float(lower) < float(checkpoint_score(torch.tensor(2.0), torch.tensor(2e-4))) < 3.0
