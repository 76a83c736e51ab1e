"""Push-forward training (model.pushforward): the lead-in frames of a sample, the window the model rolls itself,
the target that corrects its error, and the deterministic choice of push-forward steps."""

from __future__ import annotations

import numpy as np
import pytest
import torch
from data.test_samples import SPECS, make_trajs, write_split

from matgns.data.samples import OneStepDataset, collate_graphs
from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.lit.module import GNSModule

MODEL = {"latent_dim": 8, "hidden_dim": 8, "num_message_passing": 1, "noise_std": 0.0, "connectivity_radius": 0.05}


@pytest.fixture
def split(tmp_path):
    trajs = make_trajs(SPECS)
    return write_split(tmp_path, trajs), trajs


def test_lead_in_frames_precede_the_window_and_repeat_frame_0_before_it(split):
    path, trajs = split
    plain, lead = OneStepDataset(path), OneStepDataset(path, lead_in=3)
    assert len(lead) == len(plain)  # every target frame keeps its sample
    for idx in range(len(lead)):
        a, b = plain[idx], lead[idx]
        assert torch.equal(a["position_seq"], b["position_seq"]) and torch.equal(a["target_position"],
                                                                                 b["target_position"])
        k, t = b["trajectory"], b["frame"]
        frames = [max(0, f) for f in range(t - 9, t - 6)]  # before frame 0: frame 0
        expected = torch.from_numpy(trajs[k].positions[frames].transpose(1, 0, 2).copy())
        assert torch.equal(b["lead_in"], expected)
    batch = collate_graphs([lead[0], lead[25]])
    assert batch["lead_in"].shape == (batch["position_seq"].shape[0], 3, 2)
    with pytest.raises(ValueError, match="lead_in=-1"):
        OneStepDataset(path, lead_in=-1)


def module(probability: float = 1.0, steps: int = 2) -> GNSModule:
    meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
            "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4], "dt": 0.01}  # fmt: skip
    return GNSModule(MODEL, meta, pushforward={"probability": probability, "steps": steps})


def test_the_pushed_window_is_the_models_own_rollout_and_the_target_corrects_it(split):
    path, trajs = split
    sample = collate_graphs([OneStepDataset(path, lead_in=2)[10]])
    lit = module(steps=2)
    truth = torch.cat([sample["lead_in"], sample["position_seq"]], dim=1)  # frames t-8 .. t-1
    offset = torch.tensor([2e-4, -1e-4])
    calls = []

    def biased(window, types, batch, material=None):  # the true next frame, off by `offset`
        j = len(calls)
        calls.append(window.clone())
        return truth[:, 6 + j] + offset

    lit.gns.predict_positions = biased
    window = lit.push_forward(sample, None)
    kinematic = sample["particle_type"] == KINEMATIC_TYPE
    assert torch.equal(calls[0], truth[:, :6])  # rolled from the ground truth 2 frames earlier
    expected = truth[:, 2:].clone()
    expected[~kinematic, -2:] += offset  # its own two predictions; kinematic particles follow the truth
    torch.testing.assert_close(window, expected)
    # the target acceleration takes the model's window to the true frame t: it undoes the offset
    target = lit.gns.target_acceleration(window, sample["target_position"])
    moving = ~kinematic
    true_acc = lit.gns.target_acceleration(sample["position_seq"], sample["target_position"])
    # x_t - 2 (x_{t-1} + o) + (x_{t-2} + o) = a_true - o, in units of acc_std = 1e-4
    torch.testing.assert_close(target[moving], true_acc[moving] - offset / 1e-4, atol=2e-2, rtol=0)


def test_push_forward_steps_are_a_deterministic_share_of_the_steps():
    lit = module(probability=0.3)
    chosen = [lit.pushes_forward(step) for step in range(4000)]
    assert chosen == [module(probability=0.3).pushes_forward(step) for step in range(4000)]  # resume: same steps
    assert abs(np.mean(chosen) - 0.3) < 0.03
    assert not any(module(probability=0.0).pushes_forward(s) for s in range(100))
    assert all(module(probability=1.0).pushes_forward(s) for s in range(100))


def test_a_push_forward_loss_trains_through_the_last_step_only(split):
    path, _ = split
    sample = collate_graphs([OneStepDataset(path, lead_in=1)[10], OneStepDataset(path, lead_in=1)[30]])
    lit = module(steps=1)
    loss = lit.one_step_loss(sample, step=0)
    loss.backward()
    assert torch.isfinite(loss) and all(p.grad is not None for p in lit.gns.decoder.parameters())
