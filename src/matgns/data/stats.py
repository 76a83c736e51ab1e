"""Normalisation statistics and the ``metadata.json`` dict that the reference GNS reads.

The reference GNS normalises finite-difference velocities and accelerations in per-frame units (dt = 1):
v_t = x_t - x_{t-1} and a_t = v_t - v_{t-1} = x_t - 2 x_{t-1} + x_{t-2}. The statistics are pooled over all
particles and frames of all trajectories. They are accumulated per trajectory in float64 and merged with
Chan's parallel update, so only one trajectory is ever in memory and large means do not cancel the
variance the way naive sums of squares would.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Iterable, Mapping, Sequence
from typing import Any

import numpy as np

from matgns.data.trajectory import Trajectory

__all__ = ["REFERENCE_METADATA_KEYS", "STATS_KEYS", "RunningMoments", "build_metadata", "compute_stats"]

STATS_KEYS = ("vel_mean", "vel_std", "acc_mean", "acc_std")
REFERENCE_METADATA_KEYS = (
    "bounds",
    "sequence_length",
    "default_connectivity_radius",
    "dim",
    "dt",
    *STATS_KEYS,
)


class RunningMoments:
    """Per-component count, mean and sum of squared deviations, mergeable across batches."""

    def __init__(self, dim: int) -> None:
        self.dim = dim
        self.count = 0
        self.mean = np.zeros(dim, np.float64)
        self.m2 = np.zeros(dim, np.float64)

    def update(self, samples: np.ndarray) -> None:
        """Add samples of shape [..., dim] (two-pass within the batch, Chan merge with the total)."""
        x = np.asarray(samples, dtype=np.float64).reshape(-1, self.dim)
        n = x.shape[0]
        if n == 0:
            return
        b_mean = x.mean(axis=0)
        b_m2 = ((x - b_mean) ** 2).sum(axis=0)
        total = self.count + n
        delta = b_mean - self.mean
        self.mean = self.mean + delta * (n / total)
        self.m2 = self.m2 + b_m2 + delta**2 * (self.count * n / total)
        self.count = total

    @property
    def std(self) -> np.ndarray:
        """Population standard deviation (ddof = 0)."""
        return np.sqrt(self.m2 / max(self.count, 1))


def compute_stats(
    trajectories: Iterable[Trajectory | np.ndarray], *, exclude_types: Collection[int] = ()
) -> dict[str, list[float]]:
    """``vel_mean``, ``vel_std``, ``acc_mean``, ``acc_std`` (each a list of length dim) in per-frame units.

    Accepts Trajectory objects or raw [T, N, dim] position arrays, consumed lazily (pass a generator or
    a ``TrajectoryStore`` to stream a split). Particles whose type is in ``exclude_types`` are skipped
    (requires Trajectory inputs); by default every particle counts, as in the reference GNS.
    """
    vel: RunningMoments | None = None
    acc: RunningMoments | None = None
    for i, item in enumerate(trajectories):
        if isinstance(item, Trajectory):
            pos = item.positions
            if exclude_types:
                pos = pos[:, ~np.isin(item.particle_type, list(exclude_types))]
        else:
            if exclude_types:
                raise ValueError("exclude_types needs Trajectory inputs (raw arrays carry no particle types)")
            pos = np.asarray(item)
        if pos.ndim != 3:
            raise ValueError(f"trajectory {i}: positions must be [T, N, dim]; got shape {pos.shape}")
        if vel is None or acc is None:
            vel, acc = RunningMoments(pos.shape[2]), RunningMoments(pos.shape[2])
        elif pos.shape[2] != vel.dim:
            raise ValueError(
                f"trajectory {i}: dim {pos.shape[2]} differs from earlier trajectories ({vel.dim})"
            )
        pos64 = np.asarray(pos, dtype=np.float64)
        v = np.diff(pos64, axis=0)
        vel.update(v)
        acc.update(np.diff(v, axis=0))
    if vel is None or acc is None or vel.count == 0 or acc.count == 0:
        raise ValueError("compute_stats: need at least one trajectory with >= 3 frames and >= 1 particle")
    return {
        "vel_mean": vel.mean.tolist(),
        "vel_std": vel.std.tolist(),
        "acc_mean": acc.mean.tolist(),
        "acc_std": acc.std.tolist(),
    }


def _finite_vector(stats: Mapping[str, Any], key: str, dim: int) -> list[float]:
    if key not in stats:
        raise ValueError(f"stats: missing key '{key}'")
    values = np.asarray(stats[key], dtype=np.float64).reshape(-1)
    if values.shape != (dim,):
        raise ValueError(f"stats['{key}'] has length {values.size}, but dim is {dim}")
    if not np.all(np.isfinite(values)):
        raise ValueError(f"stats['{key}'] is not finite: {values.tolist()}")
    if key.endswith("_std") and np.any(values < 0):
        raise ValueError(f"stats['{key}'] is negative: {values.tolist()}")
    return [float(v) for v in values]


def build_metadata(
    stats: Mapping[str, Any],
    *,
    bounds: Sequence[Sequence[float]],
    sequence_length: int,
    connectivity_radius: float,
    dim: int,
    dt: float,
    **extra: Any,
) -> dict[str, Any]:
    """The reference ``metadata.json`` dict, validated, plus ``extra`` keys (e.g. material_feature_len).

    ``sequence_length`` is the number of steps (frames - 1) of a trajectory; ``bounds`` is one
    ``[lo, hi]`` pair per dimension; ``dt`` is the physical time between frames (s), kept for reference —
    the statistics themselves are per frame.
    """
    if not isinstance(dim, (int, np.integer)) or isinstance(dim, bool) or dim not in (1, 2, 3):
        raise ValueError(f"dim must be 1, 2 or 3; got {dim!r}")
    dim = int(dim)
    b = np.asarray(bounds, dtype=np.float64)
    if b.shape != (dim, 2):
        raise ValueError(f"bounds must be {dim} pairs [lo, hi] (shape ({dim}, 2)); got shape {b.shape}")
    if not np.all(np.isfinite(b)) or np.any(b[:, 0] >= b[:, 1]):
        raise ValueError(f"bounds must be finite with lo < hi in every dimension; got {b.tolist()}")
    if (
        not isinstance(sequence_length, (int, np.integer))
        or isinstance(sequence_length, bool)
        or sequence_length < 1
    ):
        raise ValueError(f"sequence_length must be a positive int (frames - 1); got {sequence_length!r}")
    radius = float(connectivity_radius)
    if not math.isfinite(radius) or radius <= 0:
        raise ValueError(f"default_connectivity_radius must be > 0; got {connectivity_radius!r}")
    dt_f = float(dt)
    if not math.isfinite(dt_f) or dt_f <= 0:
        raise ValueError(f"dt must be > 0; got {dt!r}")
    clash = sorted(set(extra) & set(REFERENCE_METADATA_KEYS))
    if clash:
        raise ValueError(f"extra keys {clash} would overwrite reference metadata keys")
    meta: dict[str, Any] = {
        "bounds": [[float(lo), float(hi)] for lo, hi in b],
        "sequence_length": int(sequence_length),
        "default_connectivity_radius": radius,
        "dim": dim,
        "dt": dt_f,
    }
    for key in STATS_KEYS:
        meta[key] = _finite_vector(stats, key, dim)
    meta.update(extra)
    return meta
