"""Granular column scenes: where the material points start, and what the trajectory records about them."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from matgns.validation import check_ranges


@dataclass(frozen=True)
class ColumnScene:
    """A rectangular column of material points resting on the floor of the box.

    ``x0`` is the left edge of the column (0 puts it against the left wall). Points sit evenly spaced,
    ``particles_per_cell`` per side of a cell (the reference uses 4 x 4), optionally jittered by a fraction of
    the spacing (seeded, so a scene is reproducible).
    """

    width: float = 0.3
    height: float = 0.3
    x0: float = 0.0
    cell_size: float = 0.025
    particles_per_cell: int = 2
    jitter: float = 0.0
    seed: int = 0
    domain: tuple[float, float] = (1.0, 1.0)

    def __post_init__(self) -> None:
        lx, ly = self.domain
        checks = (
            ("cell_size", self.cell_size > 0.0, "> 0"),
            ("particles_per_cell", int(self.particles_per_cell) >= 1, ">= 1 (points per cell side)"),
            ("width", 0.0 < self.width, "> 0 m"),
            ("height", 0.0 < self.height <= ly, f"(0, {ly}] m (the box height)"),
            ("x0", 0.0 <= self.x0 and self.x0 + self.width <= lx, f"[0, {lx} - width] m (inside the box)"),
            ("jitter", 0.0 <= self.jitter < 0.5, "[0, 0.5) of the point spacing"),
        )
        check_ranges("scene", self, checks)
        if self.width < self.spacing or self.height < self.spacing:
            raise ValueError(
                f"scene {self.width} x {self.height} m holds no material point at spacing {self.spacing:.4g} m"
            )

    @property
    def spacing(self) -> float:
        return self.cell_size / int(self.particles_per_cell)

    @property
    def particle_volume(self) -> float:
        """Area per point (plane strain, unit thickness): dx^2 / ppc^2."""
        return self.spacing**2

    def positions(self) -> np.ndarray:
        """Initial material-point positions [N, 2] (float64), ordered row by row from the floor up."""
        h = self.spacing
        nx = int(round(self.width / h))
        ny = int(round(self.height / h))
        ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="xy")
        pts = np.stack([self.x0 + (ix.ravel() + 0.5) * h, (iy.ravel() + 0.5) * h], axis=1)
        if self.jitter > 0.0:
            rng = np.random.default_rng(self.seed)
            pts += rng.uniform(-self.jitter, self.jitter, size=pts.shape) * h
        return pts

    def attributes(self) -> dict[str, float | int]:
        """What a trajectory records about its scene (H0 and L0 drive t / tau_c and runout normalisation)."""
        return {
            "H0": float(self.height),
            "L0": float(self.width),
            "x0": float(self.x0),
            "cell_size": float(self.cell_size),
            "particles_per_cell": int(self.particles_per_cell),
            "jitter": float(self.jitter),
            "seed": int(self.seed),
            "domain_x": float(self.domain[0]),
            "domain_y": float(self.domain[1]),
        }
