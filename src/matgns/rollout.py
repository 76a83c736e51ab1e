"""Autoregressive rollout of a GNS from the first frames of one or several trajectories (batched).

A rollout is checked after every step, so a divergence is reported where it starts instead of being propagated
into NaN-filled metrics: a non-finite position, a particle further than ``escape_margin`` outside the dataset's
bounds, or a particle moving more than ``max_displacement`` in one frame (a runaway velocity) stops it. A rollout
may run past the ground truth (e.g. 3x the training sequence length); the model alone drives it there.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch

from matgns.data.trajectory import KINEMATIC_TYPE

NON_FINITE = "non-finite"
RUNAWAY = "runaway velocity"
LEFT_DOMAIN = "left the domain"
# The kinds a failure's ``reason`` takes, in the order they are reported when several happen in the same step
# (``counts`` in the failure has all of them): a runaway velocity is the warning sign inside the box, or with the
# domain check off; a particle that is already outside is reported as such.
FAILURE_KINDS = (NON_FINITE, LEFT_DOMAIN, RUNAWAY)


@dataclass
class RolloutResult:
    """``positions`` [T, N, D]: the first ``input_length`` frames are ground truth, the rest predicted.

    ``failure`` is None, or says where the rollout stopped: ``step`` (1-based predicted step), ``frame`` (the
    index the bad frame would have had), ``particle`` and ``graph`` (the first offending particle of the kind),
    ``reason`` (one of ``FAILURE_KINDS``), its ``position`` and per-frame ``displacement`` (m), the ``limits``
    in force and ``counts`` (offending particles per kind at that step); then ``positions`` holds only the frames
    up to the last good one, all finite.
    """

    positions: torch.Tensor
    failure: dict | None = None

    @property
    def num_frames(self) -> int:
        return int(self.positions.shape[0])

    def held_to(self, frames: int) -> torch.Tensor:
        """``positions`` over ``frames`` frames, a stopped rollout continued frozen at its last good frame.

        Why: a rollout that stopped early has errors only over its first steps, which are the smallest; averaged
        as they are, a model whose rollouts fail early would score better than one that tracks the whole horizon.
        Held frozen, a failed rollout scores at least about the frozen baseline over the rest of the horizon."""
        missing = int(frames) - self.num_frames
        if missing <= 0:
            return self.positions[:frames]
        last = self.positions[-1:].expand(missing, *self.positions.shape[1:])
        return torch.cat([self.positions, last])

    def graphs_out_of_box(self, bounds: torch.Tensor, particle_type: torch.Tensor, batch: torch.Tensor,
                          input_length: int) -> torch.Tensor:  # fmt: skip
        """[G] bool per graph of ``batch``: its rollout did not run its length inside ``bounds`` [D, 2] (the
        usable-simulator bar's first criterion, issue 24): a predicted position of a non-kinematic particle lies
        outside them, however little, or the rollout stopped on one of its particles. Stricter than the stop
        checks, whose ``escape_margin`` lets a particle sink a connectivity radius into the floor unnoticed."""
        predicted = self.positions[int(input_length) :][:, particle_type != KINEMATIC_TYPE]  # [T', N', D]
        bounds = bounds.to(predicted)
        outside = ((predicted < bounds[:, 0]) | (predicted > bounds[:, 1])).any(dim=(0, 2))  # [N']
        graphs = batch[particle_type != KINEMATIC_TYPE]
        count = int(batch.max()) + 1 if batch.numel() else 0
        out = torch.zeros(count, dtype=torch.bool, device=batch.device)
        out.index_fill_(0, torch.unique(graphs[outside]), True)
        if self.failure is not None and self.failure.get("graph") is not None:
            out[int(self.failure["graph"])] = True
        return out


def _limit(value: float | None, default: float, name: str) -> float:
    limit = default if value is None else float(value)
    if math.isnan(limit) or limit <= 0:
        raise ValueError(f"{name}={value!r} must be > 0 m (math.inf turns the check off) or None (default {default})")
    return limit


@torch.inference_mode()
def rollout(
    model,
    ground_truth: torch.Tensor,
    particle_type: torch.Tensor,
    batch: torch.Tensor,
    material: torch.Tensor | None = None,
    num_steps: int | None = None,
    escape_margin: float | None = None,
    max_displacement: float | None = None,
    wall_projection: bool = False,
) -> RolloutResult:
    """Predict frame after frame from ``ground_truth[:input_length]`` ([T, N, D], graphs concatenated).

    ``num_steps`` (default: to the end of the ground truth) may exceed the ground truth: kinematic particles
    follow the ground truth while it lasts and then stay at their last known position. Each step is checked
    (see the module docstring); ``escape_margin`` defaults to one connectivity radius R outside the bounds and
    ``max_displacement`` to 2 R per frame (a particle jumping that far per frame leaves its whole neighbourhood;
    the fastest point in the cpu friction training data moves 0.59 R per frame, free fall through the 1 m box
    ends at 0.49 R). ``math.inf`` turns either check off; non-finite values always stop the rollout.

    ``wall_projection``: every predicted position is clamped into the dataset's bounds before the checks (a
    physical wall that the model did not learn). Off by default, so that a model that leaves the box is seen to;
    evaluate.py reports its metrics with and without it (``wall_projection=true``).
    """
    length = model.config.input_sequence_length
    total = ground_truth.shape[0]
    if total < length:
        raise ValueError(f"a rollout needs at least {length} frames; got {total}")
    steps = total - length if num_steps is None else int(num_steps)
    if steps < 0:
        raise ValueError(f"num_steps={num_steps} must be >= 0")
    radius = float(model.config.connectivity_radius)
    margin = _limit(escape_margin, radius, "escape_margin")
    jump = _limit(max_displacement, 2.0 * radius, "max_displacement")
    lower = model.bounds[:, 0] - margin
    upper = model.bounds[:, 1] + margin
    kinematic = (particle_type == KINEMATIC_TYPE)[:, None]
    predicted = ~kinematic[:, 0]
    window = ground_truth[:length].transpose(0, 1).clone()  # [N, length, D]
    frames = [ground_truth[k] for k in range(length)]
    for step in range(steps):
        nxt = model.predict_positions(window, particle_type, batch, material)
        frame = length + step
        if wall_projection:
            nxt = torch.minimum(torch.maximum(nxt, model.bounds[:, 0]), model.bounds[:, 1])
        nxt = torch.where(kinematic, ground_truth[min(frame, total - 1)], nxt)
        displacement = (nxt - window[:, -1]).norm(dim=1)
        finite = torch.isfinite(nxt).all(dim=1)
        kinds = {
            NON_FINITE: ~finite,
            LEFT_DOMAIN: finite & ((nxt < lower).any(dim=1) | (nxt > upper).any(dim=1)),
            RUNAWAY: finite & predicted & (displacement > jump),
        }
        if bool(torch.stack(list(kinds.values())).any()):
            reason = next(kind for kind in FAILURE_KINDS if bool(kinds[kind].any()))
            particle = int(torch.nonzero(kinds[reason])[0])
            failure = {"step": step + 1, "frame": frame, "particle": particle, "graph": int(batch[particle]),
                       "reason": reason, "position": nxt[particle].tolist(),
                       "displacement": float(displacement[particle]),
                       "limits": {"escape_margin": margin, "max_displacement": jump},
                       "counts": {kind: int(mask.sum()) for kind, mask in kinds.items()}}  # fmt: skip
            return RolloutResult(torch.stack(frames), failure)
        frames.append(nxt)
        window = torch.cat([window[:, 1:], nxt[:, None]], dim=1)
    return RolloutResult(torch.stack(frames))
