"""Distances between a rolled-out and a target particle cloud at one frame, as torch functions (gradients flow).

Each takes ``predicted`` [N, D] and ``target`` [M, D] (kinematic particles already removed) and returns a
scalar tensor. ``mean_distance`` and ``max_paired_distance`` need the same particles in the same order (N == M);
the others compare the clouds as sets.
"""

from __future__ import annotations

from collections.abc import Callable

import torch

# torch.cdist's default matrix-product path computes sqrt(|x|^2 + |y|^2 - 2 x.y): in float32 two coincident points
# come out ~1e-4 m apart (cancellation), as large as the differences an inversion must resolve. The direct path is
# exact to rounding, at the same O(N M) memory.
CDIST_MODE = "donot_use_mm_for_euclid_dist"

OBJECTIVES = ("mped", "max_paired_distance", "mean_distance", "chamfer", "runout_height")
Objective = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]


def _check_clouds(name: str, predicted: torch.Tensor, target: torch.Tensor, same_count: bool = False) -> None:
    for what, x in (("predicted", predicted), ("target", target)):
        if x.ndim != 2 or x.shape[0] < 1 or x.shape[1] < 1:
            raise ValueError(f"{name}: {what} positions must be [particles >= 1, dim >= 1]; got {tuple(x.shape)}")
    if predicted.shape[1] != target.shape[1]:
        raise ValueError(f"{name}: predicted positions have dim {predicted.shape[1]}, target dim {target.shape[1]}")
    if same_count and predicted.shape[0] != target.shape[0]:
        raise ValueError(f"{name} pairs particle i with particle i: it needs the same particle count; got "
                         f"{predicted.shape[0]} predicted and {target.shape[0]} target particles")  # fmt: skip


def mped(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """The paper's maximum pairwise Euclidean distance, max over ALL pairs (i, j) of |x_i - y_j|.

    Ill-posed as a fitting loss: with both clouds fixed it is (about) the distance between their two most
    distant points, so it measures how spread out the two clouds are together, not whether they agree. Two
    identical clouds score their diameter, not 0, and a prediction more compact than the target can score
    lower than the truth. Its gradient reaches a single particle (the one in the farthest pair). Kept because
    it is what the paper optimises; prefer ``mean_distance`` or ``chamfer``.
    """
    _check_clouds("mped", predicted, target)
    return torch.cdist(predicted, target, compute_mode=CDIST_MODE).max()


def max_paired_distance(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """max over particles of |x_i - y_i| (m): the paper's "maximum pairwise Euclidean distance" read as pairs of
    the same particle, not all pairs. Why it is here: the paper reports MPED = 5.81e-5 at its optimum, far below
    any deposit's diameter, which the all-pairs max (``mped``) can never reach; this reading is 0 when the clouds
    agree. Its gradient reaches the single worst particle."""
    _check_clouds("max_paired_distance", predicted, target, same_count=True)
    return (predicted - target).norm(dim=-1).max()


def mean_distance(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Mean over particles of |x_i - y_i| (m): the rollout starts from the target's own frames, so the
    particle ordering is the same and this is the most direct measure of agreement."""
    _check_clouds("mean_distance", predicted, target, same_count=True)
    return (predicted - target).norm(dim=-1).mean()


def chamfer(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
    """Symmetric Chamfer distance (m): mean nearest-target distance of the predicted particles plus the mean
    nearest-prediction distance of the target particles. Needs no correspondence (e.g. observed deposits)."""
    _check_clouds("chamfer", predicted, target)
    d = torch.cdist(predicted, target, compute_mode=CDIST_MODE)
    return d.min(dim=1).values.mean() + d.min(dim=0).values.mean()


def runout_and_height(positions: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Horizontal extent (max - min of the first axis) and height (max of the last axis), as in evaluation."""
    return positions[:, 0].max() - positions[:, 0].min(), positions[:, -1].max()


def runout_height(predicted: torch.Tensor, target: torch.Tensor, length0: float, height0: float) -> torch.Tensor:
    """|L_pred - L_target| / L0 + |H_pred - H_target| / H0: the deposit's extent and height error relative to
    the initial column (what a field survey measures); L1 so that the gradient stays finite at 0."""
    _check_clouds("runout_height", predicted, target)
    if predicted.shape[1] < 2:
        raise ValueError(f"runout_height needs a horizontal and a vertical axis (dim >= 2); got {predicted.shape[1]}")
    if not (length0 > 0 and height0 > 0):
        raise ValueError(f"runout_height: the initial extent L0={length0} and height H0={height0} must be > 0")
    lp, hp = runout_and_height(predicted)
    lt, ht = runout_and_height(target)
    return (lp - lt).abs() / length0 + (hp - ht).abs() / height0


def make_objective(name: str, initial: torch.Tensor | None = None) -> Objective:
    """The objective ``name`` as ``f(predicted, target)``; ``runout_height`` normalises by the initial
    extent and height of ``initial`` [N, D] (the target's first frame)."""
    if name not in OBJECTIVES:
        raise ValueError(f"objective={name!r}; allowed: {', '.join(OBJECTIVES)}")
    if name == "mped":
        return mped
    if name == "max_paired_distance":
        return max_paired_distance
    if name == "mean_distance":
        return mean_distance
    if name == "chamfer":
        return chamfer
    if initial is None:
        raise ValueError("objective=runout_height needs the target's initial frame (its L0 and H0)")
    length0, height0 = (float(v) for v in runout_and_height(initial.detach()))
    return lambda predicted, target: runout_height(predicted, target, length0, height0)
