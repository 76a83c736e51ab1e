"""Physics metrics of rollouts: kinetic and potential energy of the particles and the paper's normalised
energy difference between a predicted and a true trajectory.

The formulas are written once, in torch (float64), and the numpy functions call them: a rollout judged in
numpy (evaluation scripts, figures) and in torchmetrics (Lightning validation) gets the same numbers.

Velocities are backward differences ``(x_t - x_{t-1}) / dt``, so they exist from frame 1 on; the energies
are defined on the same frames 1..T-1 (the potential too, so both series line up), and "frame 0 of the
energy series" is frame 1 of the trajectory.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from numpy.typing import ArrayLike
from torchmetrics import Metric

GRAVITY = 9.81


# --------------------------------------------------------------------------------------------- validation
def _check_positions(name: str, shape: tuple[int, ...]) -> None:
    """Positions must be [T, N, D] with T >= 2: a backward difference needs two frames."""
    if len(shape) != 3:
        raise ValueError(f"{name} must have shape [T, N, D] (3 dimensions), got shape {tuple(shape)}")
    if shape[0] < 2:
        raise ValueError(f"{name} needs T >= 2 frames for a finite-difference velocity, got T = {shape[0]}")
    if shape[1] < 1 or shape[2] < 1:
        raise ValueError(f"{name} needs N >= 1 particles and D >= 1 coordinates, got shape {tuple(shape)}")


def _check_positive(name: str, value: float) -> float:
    """A time step or gravity that is zero, negative or not finite gives meaningless energies."""
    value = float(value)
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value}")
    return value


def _check_mask(mask: torch.Tensor | None, n: int) -> torch.Tensor | None:
    """The mask selects particles, so it must be a boolean vector of length N."""
    if mask is None:
        return None
    if mask.dtype != torch.bool or tuple(mask.shape) != (n,):
        raise ValueError(f"mask must be a boolean array of shape [N] = ({n},), "
                         f"got dtype {mask.dtype} and shape {tuple(mask.shape)}")  # fmt: skip
    return mask


def _check_mass(mass: torch.Tensor, n: int) -> torch.Tensor:
    """Mass is a scalar or one value per particle, all finite and > 0."""
    if mass.ndim == 0:
        mass = mass.expand(n)
    elif tuple(mass.shape) != (n,):
        raise ValueError(f"mass must be a scalar or have shape [N] = ({n},), got shape {tuple(mass.shape)}")
    if not bool(torch.all(torch.isfinite(mass) & (mass > 0))):
        raise ValueError(f"mass must be finite and > 0 for every particle, got minimum {float(mass.min())}")
    return mass


def _check_pair(predicted: torch.Tensor, truth: torch.Tensor) -> None:
    """Predicted and true trajectories must describe the same particles in the same space."""
    _check_positions("predicted", tuple(predicted.shape))
    _check_positions("truth", tuple(truth.shape))
    if predicted.shape[1:] != truth.shape[1:]:
        raise ValueError(f"predicted and truth must have the same [N, D], got predicted {tuple(predicted.shape)} "
                         f"and truth {tuple(truth.shape)}")  # fmt: skip


# ------------------------------------------------------------------------------------ torch core (shared)
def _velocities(positions: torch.Tensor, dt: float) -> torch.Tensor:
    """Backward differences [T-1, N, D] in float64 (float32 positions lose digits when subtracted)."""
    x = positions.to(torch.float64)
    return (x[1:] - x[:-1]) / dt


def _energies(positions: torch.Tensor, dt: float, g: float, mass: torch.Tensor,
              mask: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:  # fmt: skip
    """Kinetic and potential energy [T-1] of validated inputs; the vertical is the last coordinate."""
    x = positions.to(torch.float64)
    m = mass.to(device=x.device, dtype=torch.float64)
    if mask is not None:
        x, m = x[:, mask.to(x.device)], m[mask.to(m.device)]
    v = _velocities(x, dt)
    kinetic = 0.5 * (m * (v**2).sum(dim=-1)).sum(dim=-1)
    potential = g * (m * x[1:, :, -1]).sum(dim=-1)
    return kinetic, potential


def _energy_errors(predicted: torch.Tensor, truth: torch.Tensor, dt: float, g: float,
                   mask: torch.Tensor | None) -> tuple[torch.Tensor, torch.Tensor]:  # fmt: skip
    """Normalised |E_pred - E_true| / E_p,true(first energy frame), [T'-1] each, on the common frames."""
    frames = min(predicted.shape[0], truth.shape[0])
    unit = torch.ones((), dtype=torch.float64)
    ek_pred, ep_pred = _energies(predicted[:frames], dt, g, unit.expand(predicted.shape[1]), mask)
    ek_true, ep_true = _energies(truth[:frames], dt, g, unit.expand(truth.shape[1]), mask)
    reference = ep_true[0]
    if not float(reference) > 0:
        raise ValueError(f"the true potential energy at the first energy frame must be > 0 to normalise by it, "
                         f"got {float(reference)} (are the selected particles above the floor y = 0?)")  # fmt: skip
    return (ek_pred - ek_true).abs() / reference, (ep_pred - ep_true).abs() / reference


# ------------------------------------------------------------------------------------------------- numpy
def _to_torch(array: np.ndarray) -> torch.Tensor:
    # Not np.ascontiguousarray: it turns a 0-d scalar mass into shape (1,).
    return torch.from_numpy(array if array.flags.c_contiguous else array.copy())


def _as_tensor(array: ArrayLike) -> torch.Tensor:
    return _to_torch(np.asarray(array, dtype=np.float64))


def _mask_tensor(mask: ArrayLike | None) -> torch.Tensor | None:
    # Keep the given dtype so that a non-boolean mask is refused rather than silently cast.
    return None if mask is None else _to_torch(np.asarray(mask))


def finite_difference_velocities(positions: ArrayLike, dt: float) -> np.ndarray:
    """Velocities [T-1, N, D] of frames 1..T-1 by backward differences ``(x_t - x_{t-1}) / dt``: the same
    velocity the GNS sees as input, so the energies judge what the model is trained on."""
    x = _as_tensor(positions)
    _check_positions("positions", tuple(x.shape))
    return _velocities(x, _check_positive("dt", dt)).numpy()


def energies(positions: ArrayLike, dt: float, g: float = GRAVITY, mass: float | ArrayLike = 1.0,
             mask: ArrayLike | None = None) -> dict[str, np.ndarray]:  # fmt: skip
    """Kinetic ``1/2 sum m |v|^2`` and potential ``sum m g y`` energy [T-1] of frames 1..T-1 of a trajectory
    [T, N, D] (metres), over the particles where ``mask`` [N] is True. ``y`` is the last coordinate and the
    floor y = 0 is the reference, so the potential measures how much of the column is still standing."""
    x = _as_tensor(positions)
    _check_positions("positions", tuple(x.shape))
    n = x.shape[1]
    m = _check_mass(_as_tensor(mass), n)
    kinetic, potential = _energies(x, _check_positive("dt", dt), _check_positive("g", g), m,
                                   _check_mask(_mask_tensor(mask), n))  # fmt: skip
    return {"kinetic": kinetic.numpy(), "potential": potential.numpy()}


def energy_errors(predicted: ArrayLike, truth: ArrayLike, dt: float, g: float = GRAVITY,
                  mask: ArrayLike | None = None) -> dict[str, np.ndarray | float]:  # fmt: skip
    """The paper's normalised energy difference ``|E(t)_pred - E(t)_true| / E_p,true(0)`` for kinetic and
    potential energy, [T'-1] each with T' = min of the two lengths (a rollout that stopped early still
    compares on its frames), plus their means over frames (``kinetic_mean``, ``potential_mean``).

    E_p,true(0) is the true potential at the first energy frame (trajectory frame 1). The particle mass
    cancels in the ratio, which is why there is no ``mass`` argument; ``g`` cancels in the potential error
    but not in the kinetic one."""
    pred, true = _as_tensor(predicted), _as_tensor(truth)
    _check_pair(pred, true)
    kinetic, potential = _energy_errors(pred, true, _check_positive("dt", dt), _check_positive("g", g),
                                        _check_mask(_mask_tensor(mask), true.shape[1]))  # fmt: skip
    return {"kinetic": kinetic.numpy(), "potential": potential.numpy(),
            "kinetic_mean": float(kinetic.mean()), "potential_mean": float(potential.mean())}  # fmt: skip


# ------------------------------------------------------------------------------------------- torchmetrics
class EnergyError(Metric):
    """Normalised kinetic and potential energy errors of rollouts: each ``update`` adds one trajectory's
    mean-over-frames errors (as :func:`energy_errors`), ``compute()`` gives the mean over trajectories."""

    full_state_update = False

    def __init__(self, g: float = GRAVITY, **kwargs):
        super().__init__(**kwargs)
        self.g = _check_positive("g", g)
        self.add_state("kinetic_sum", default=torch.tensor(0.0, dtype=torch.float64), dist_reduce_fx="sum")
        self.add_state("potential_sum", default=torch.tensor(0.0, dtype=torch.float64), dist_reduce_fx="sum")
        self.add_state("count", default=torch.tensor(0.0, dtype=torch.float64), dist_reduce_fx="sum")

    def update(self, predicted: torch.Tensor, truth: torch.Tensor, dt: float,
               mask: torch.Tensor | None = None) -> None:  # fmt: skip
        """``predicted`` / ``truth`` [T, N, D] positions of one trajectory; ``mask`` [N] bool selects particles."""
        _check_pair(predicted, truth)
        kinetic, potential = _energy_errors(predicted, truth, _check_positive("dt", dt), self.g,
                                            _check_mask(mask, truth.shape[1]))  # fmt: skip
        self.kinetic_sum += kinetic.mean().to(self.kinetic_sum.device)
        self.potential_sum += potential.mean().to(self.potential_sum.device)
        self.count += 1

    def compute(self) -> dict[str, torch.Tensor]:
        if self.count == 0:
            nan = torch.tensor(float("nan"))
            return {"kinetic": nan, "potential": nan.clone()}
        return {"kinetic": (self.kinetic_sum / self.count).to(torch.float32),
                "potential": (self.potential_sum / self.count).to(torch.float32)}  # fmt: skip
