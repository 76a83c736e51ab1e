"""Mirror augmentation (model.mirror): a reflected sample is the same flow seen in a mirror, so its target
acceleration is the original's with the horizontal component negated; the reflected share is a deterministic
draw per (seed, step, trajectory, frame)."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from data.test_samples import SPECS, make_trajs, write_split

from matgns.data.samples import OneStepDataset, collate_graphs
from matgns.lit.module import GNSModule

MODEL = {"latent_dim": 8, "hidden_dim": 8, "num_message_passing": 1, "noise_std": 0.0, "connectivity_radius": 0.05}
META = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 0.8]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
        "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4], "dt": 0.01}  # fmt: skip


def module(mirror: float, seed: int = 0) -> GNSModule:
    return GNSModule(MODEL, META, seed=seed, mirror=mirror)


@pytest.fixture
def batch(tmp_path):
    dataset = OneStepDataset(write_split(tmp_path, make_trajs(SPECS)), lead_in=2)
    return collate_graphs([dataset[k] for k in (0, 10, 20, 30)])


def raw_acceleration(seq: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    return target - 2.0 * seq[:, -1] + seq[:, -2]


def test_a_reflected_sample_mirrors_positions_and_negates_only_the_horizontal_acceleration(batch):
    out = module(1.0).mirrored(batch, step=7)
    for key in ("position_seq", "target_position", "lead_in"):
        torch.testing.assert_close(out[key][..., 0], 1.0 - batch[key][..., 0])  # x -> x_lo + x_hi - x
        assert torch.equal(out[key][..., 1], batch[key][..., 1])  # heights untouched
    before = raw_acceleration(batch["position_seq"], batch["target_position"])
    after = raw_acceleration(out["position_seq"], out["target_position"])
    torch.testing.assert_close(after[:, 0], -before[:, 0], atol=1e-6, rtol=0)
    torch.testing.assert_close(after[:, 1], before[:, 1], atol=1e-6, rtol=0)
    twice = module(1.0).mirrored(out, step=7)
    torch.testing.assert_close(twice["position_seq"], batch["position_seq"], atol=1e-6, rtol=0)


def test_no_mirror_or_no_step_leaves_the_sample_as_it_is(batch):
    assert module(0.0).mirrored(batch, step=3) is batch
    assert module(1.0).mirrored(batch, step=None) is batch  # validation and one-off losses are not augmented


def test_the_reflected_share_is_a_deterministic_per_graph_draw(batch):
    lit = module(0.5, seed=42)

    def flipped(step: int) -> list[bool]:
        out = lit.mirrored(batch, step)
        ptr = batch["ptr"].tolist()
        return [not torch.equal(out["position_seq"][ptr[g]], batch["position_seq"][ptr[g]]) for g in range(4)]

    draws = [flipped(step) for step in range(300)]
    assert draws == [[not torch.equal(module(0.5, seed=42).mirrored(batch, s)["position_seq"][p],
                                      batch["position_seq"][p]) for p in batch["ptr"][:-1].tolist()]
                     for s in range(300)]  # a resumed run (a new module, the same seed) reflects the same graphs
    share = np.mean(draws)
    assert abs(share - 0.5) < 0.05
    assert len({tuple(d) for d in draws}) > 8  # graphs of one batch are drawn apart, not all-or-nothing


def test_a_share_outside_0_1_is_refused():
    with pytest.raises(ValueError, match=r"mirror=1.5.*\[0, 1\]"):
        module(1.5)


def test_the_training_loss_is_taken_on_the_reflected_sample(batch):
    torch.manual_seed(0)
    mirrored, plain = module(1.0, seed=5), module(0.0, seed=5)
    plain.load_state_dict(mirrored.state_dict())
    loss = mirrored.one_step_loss(batch, step=11)
    torch.testing.assert_close(loss, plain.one_step_loss(mirrored.mirrored(batch, 11), step=11))
    assert not torch.isclose(loss, plain.one_step_loss(batch, step=11))  # the reflection changed the inputs
