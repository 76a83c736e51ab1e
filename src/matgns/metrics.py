"""torchmetrics metrics of the GNS: one-step errors and rollout position error by horizon."""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torchmetrics import Metric

HORIZONS = (1, 5, 10, 20, 50, 100)


class MaskedMSE(Metric):
    """Mean squared error over the particles that count (non-kinematic), averaged over components."""

    full_state_update = False

    def __init__(self, **kwargs):
        super().__init__(**kwargs)
        self.add_state("sum_sq", default=torch.tensor(0.0, dtype=torch.float64), dist_reduce_fx="sum")
        self.add_state("count", default=torch.tensor(0.0, dtype=torch.float64), dist_reduce_fx="sum")

    def update(self, pred: torch.Tensor, target: torch.Tensor, mask: torch.Tensor | None = None) -> None:
        err = ((pred - target) ** 2).to(torch.float64)
        if mask is not None:
            err = err[mask]
        self.sum_sq += err.sum()
        self.count += err.numel()

    def compute(self) -> torch.Tensor:
        return (self.sum_sq / self.count.clamp(min=1)).to(torch.float32)


class RolloutMSE(Metric):
    """Position MSE of rollouts per predicted step: ``compute()`` gives the mean over all steps and the
    values at the horizons (1, 5, 10, 20, 50, 100 predicted steps) that the rollouts reached."""

    full_state_update = False

    def __init__(self, max_steps: int = 1000, horizons: Sequence[int] = HORIZONS, **kwargs):
        super().__init__(**kwargs)
        self.max_steps = int(max_steps)
        self.horizons = tuple(int(h) for h in horizons)
        zeros = torch.zeros(self.max_steps, dtype=torch.float64)
        self.add_state("sum_sq", default=zeros.clone(), dist_reduce_fx="sum")
        self.add_state("count", default=zeros.clone(), dist_reduce_fx="sum")

    def update(self, predicted: torch.Tensor, ground_truth: torch.Tensor, input_length: int,
               mask: torch.Tensor | None = None) -> None:  # fmt: skip
        """``predicted`` / ``ground_truth`` [T, N, D]; frames from ``input_length`` on are the predictions."""
        steps = min(predicted.shape[0], ground_truth.shape[0]) - input_length
        steps = min(steps, self.max_steps)
        if steps <= 0:
            return
        window = slice(input_length, input_length + steps)
        err = (predicted[window] - ground_truth[window]) ** 2
        if mask is not None:
            err = err[:, mask]
        err = err.to(torch.float64)
        self.sum_sq[:steps] += err.sum(dim=(1, 2))
        self.count[:steps] += err[0].numel()

    def compute(self) -> dict[str, torch.Tensor]:
        seen = self.count > 0
        per_step = self.sum_sq[seen] / self.count[seen]
        out = {"mean": per_step.mean().to(torch.float32) if len(per_step) else torch.tensor(float("nan"))}
        for h in self.horizons:
            if h <= self.max_steps and self.count[h - 1] > 0:
                out[f"h{h}"] = (self.sum_sq[h - 1] / self.count[h - 1]).to(torch.float32)
        return out
