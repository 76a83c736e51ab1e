"""Twins: a held-out column that repeats a training column, so a test on it measures memory, not generalisation.

Two columns of one material are twins when they have the same width and height and their left edges differ by a
whole number of grid cells (zero included). The MPM is then the same computation shifted by whole cells: while the
same walls are in reach the trajectories agree to round-off, and the GNS (translation invariant but for its wall
distances) sees the same sample. The rule here is the conservative one, decided before any simulation: it does not
ask whether a shifted column reaches the same walls, so it also rules out some columns that would differ.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass

from matgns.mpm.scene import ColumnScene

ROUND_OFF = 1e-6  # in cells / point spacings: the sizes and positions snap to the spacing grid


@dataclass(frozen=True)
class SceneKey:
    """What decides twinship: the material, the column's size in point spacings, its cell size and x0 in cells."""

    material: tuple[tuple[str, float], ...]
    cell_size: float
    spacing: float
    width_points: int
    height_points: int


def scene_key(scene: ColumnScene, material: Mapping[str, float]) -> SceneKey:
    return SceneKey(
        material=tuple(sorted((k, float(v)) for k, v in material.items())),
        cell_size=float(scene.cell_size),
        spacing=float(scene.spacing),
        width_points=int(round(scene.width / scene.spacing)),
        height_points=int(round(scene.height / scene.spacing)),
    )


def whole_cells_apart(x0_a: float, x0_b: float, cell_size: float) -> bool:
    shift = (x0_a - x0_b) / cell_size
    return abs(shift - round(shift)) < ROUND_OFF


class TwinIndex:
    """The training columns, indexed so that a held-out candidate is checked in O(columns of its size)."""

    def __init__(self, columns: Iterable[tuple[str, ColumnScene, Mapping[str, float]]] = ()):
        self._x0: dict[SceneKey, list[tuple[str, float]]] = {}
        for name, scene, material in columns:
            self.add(name, scene, material)

    def add(self, name: str, scene: ColumnScene, material: Mapping[str, float]) -> None:
        self._x0.setdefault(scene_key(scene, material), []).append((name, float(scene.x0)))

    def twin_of(self, scene: ColumnScene, material: Mapping[str, float]) -> str | None:
        """The name of a training column this one is a twin of, or None."""
        for name, x0 in self._x0.get(scene_key(scene, material), ()):
            if whole_cells_apart(scene.x0, x0, scene.cell_size):
                return name
        return None
