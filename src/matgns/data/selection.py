"""Which trajectories of a split a run uses: material ids, ``material=`` selections, per-material budgets.

Kept free of Lightning and torch so that config checks and ``generate.py`` can use it without their import
cost (seconds); ``matgns.data.datamodule`` re-exports everything here.
"""

from __future__ import annotations

import logging
from collections.abc import Mapping, Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from matgns.data.samples import TrajectorySource

__all__ = ["material_id", "select_trajectories", "vary_keys"]

log = logging.getLogger("matgns.data.datamodule")  # the name these messages always had


def vary_keys(vary: str | Sequence[str] | None) -> tuple[str, ...]:
    """The material keys a dataset varies (metadata ``vary``: null, one key, or a list of keys)."""
    if vary is None:
        return ()
    return (vary,) if isinstance(vary, str) else tuple(vary)


def material_id(material: Mapping[str, Any], vary: str | Sequence[str] | None = None) -> tuple:
    """What tells two trajectories' materials apart: the varied values, else the whole material dict."""
    keys = vary_keys(vary)
    if keys and all(k in material for k in keys):
        return tuple(round(float(material[k]), 9) for k in keys)
    return tuple(sorted((k, round(float(v), 9) if isinstance(v, (int, float)) else v) for k, v in material.items()))


def _as_material_ids(materials: Any, vary: str | Sequence[str] | None) -> set[tuple]:
    """``material=35`` / ``[35, 40]`` (one varied key) or ``[[25, 500], ...]`` (several) as material ids."""
    keys = vary_keys(vary)
    if not keys:
        raise ValueError(f"material={materials} selects by the varied material value, but the dataset varies none")
    items = list(materials) if isinstance(materials, (list, tuple)) else [materials]
    if len(keys) > 1 and items and not isinstance(items[0], (list, tuple)):
        items = [items]  # a single point [phi, c]
    ids = set()
    for item in items:
        values = tuple(item) if isinstance(item, (list, tuple)) else (item,)
        if len(values) != len(keys):
            raise ValueError(f"material={materials}: each entry needs {len(keys)} value(s) for {list(keys)}")
        ids.add(tuple(round(float(v), 9) for v in values))
    return ids


def select_trajectories(
    source: TrajectorySource,
    vary: str | Sequence[str] | None = None,
    materials: Any = None,
    n_per_material: int | None = None,
    split: str = "train",
) -> list[int]:
    """Indices of the trajectories (split order) whose material is one of ``materials`` (all if None), keeping
    the first ``n_per_material`` of each material (all if None). An unmatched material is an error."""
    if n_per_material is not None and int(n_per_material) < 1:
        raise ValueError(f"n_per_material={n_per_material} must be >= 1 (or None for all trajectories)")
    wanted = None if materials is None else _as_material_ids(materials, vary)
    kept: list[int] = []
    seen: dict[tuple, int] = {}
    for i in range(len(source)):
        key = material_id(source.material(i), vary)
        if wanted is not None and key not in wanted:
            continue
        if n_per_material is None or seen.get(key, 0) < int(n_per_material):
            seen[key] = seen.get(key, 0) + 1
            kept.append(i)
    if wanted is not None and (missing := wanted - set(seen)):
        found = sorted({material_id(source.material(i), vary) for i in range(len(source))})
        raise ValueError(f"material={materials}: {sorted(missing)} not in the {split} split; it holds {found}")
    if n_per_material is not None and (short := {k: c for k, c in seen.items() if c < int(n_per_material)}):
        log.warning("n_per_material=%d: some materials have fewer trajectories in %s: %s", int(n_per_material),
                    split, short)  # fmt: skip
    return kept
