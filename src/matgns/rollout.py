"""Autoregressive rollout of a GNS from the first frames of one or several trajectories (batched)."""

from __future__ import annotations

from dataclasses import dataclass

import torch

from matgns.data.trajectory import KINEMATIC_TYPE


@dataclass
class RolloutResult:
    """``positions`` [T, N, D]: the first ``input_length`` frames are ground truth, the rest predicted.

    ``failure`` is None, or says where the rollout stopped: {step, frame, particle, graph, reason}; then
    ``positions`` holds only the frames up to the last good one.
    """

    positions: torch.Tensor
    failure: dict | None = None

    @property
    def num_frames(self) -> int:
        return int(self.positions.shape[0])


@torch.inference_mode()
def rollout(
    model,
    ground_truth: torch.Tensor,
    particle_type: torch.Tensor,
    batch: torch.Tensor,
    material: torch.Tensor | None = None,
    num_steps: int | None = None,
    escape_margin: float | None = None,
) -> RolloutResult:
    """Predict frame after frame from ``ground_truth[:input_length]`` ([T, N, D], graphs concatenated).

    Kinematic particles follow the ground truth. A non-finite prediction, or a particle further than
    ``escape_margin`` (default: one connectivity radius) outside the dataset bounds, stops the rollout and is
    reported with its step instead of being propagated.
    """
    length = model.config.input_sequence_length
    total = ground_truth.shape[0]
    if total < length:
        raise ValueError(f"a rollout needs at least {length} frames; got {total}")
    steps = total - length if num_steps is None else int(num_steps)
    if steps < 0:
        raise ValueError(f"num_steps={num_steps} must be >= 0")
    if length + steps > total and bool(torch.any(particle_type == KINEMATIC_TYPE)):
        raise ValueError(f"num_steps={steps} runs past the {total} ground-truth frames the kinematic particles need")
    margin = model.config.connectivity_radius if escape_margin is None else float(escape_margin)
    lower = model.bounds[:, 0] - margin
    upper = model.bounds[:, 1] + margin
    kinematic = (particle_type == KINEMATIC_TYPE)[:, None]
    window = ground_truth[:length].transpose(0, 1).clone()  # [N, length, D]
    frames = [ground_truth[k] for k in range(length)]
    for step in range(steps):
        nxt = model.predict_positions(window, particle_type, batch, material)
        frame = length + step
        if frame < total:
            nxt = torch.where(kinematic, ground_truth[frame], nxt)
        bad = ~torch.isfinite(nxt).all(dim=1) | (nxt < lower).any(dim=1) | (nxt > upper).any(dim=1)
        if bool(bad.any()):
            particle = int(torch.nonzero(bad)[0])
            reason = "non-finite" if not bool(torch.isfinite(nxt[particle]).all()) else "left the domain"
            failure = {"step": step + 1, "frame": frame, "particle": particle, "graph": int(batch[particle]),
                       "reason": reason, "position": nxt[particle].tolist()}  # fmt: skip
            return RolloutResult(torch.stack(frames), failure)
        frames.append(nxt)
        window = torch.cat([window[:, 1:], nxt[:, None]], dim=1)
    return RolloutResult(torch.stack(frames))
