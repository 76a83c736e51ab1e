"""Replicated comparisons: medians with bootstrap confidence intervals over seeds and test columns, paired
ratios between two methods on the same columns, and the gate a findings verdict must pass first.

Why a two-stage bootstrap: a result varies with the test column *and* with the training seed, and a handful of
seeds is the scarcer of the two. Resampling both (seeds with replacement, then columns with replacement) gives an
interval that widens when the seeds disagree, which a bootstrap over the pooled cells would hide.

Values come as an array ``[seeds, columns]`` (a single model: one row). NaN cells (a metric not measured) are
left out of every statistic.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

LEVEL = 0.95
RESAMPLES = 4000


def _matrix(values) -> np.ndarray:
    out = np.asarray(values, dtype=np.float64)
    if out.ndim == 1:
        out = out[None]
    if out.ndim != 2 or out.size == 0:
        raise ValueError(f"values: want [seeds, columns] (or [columns]) with at least one cell, got shape {out.shape}")
    return out


def _check_level(level: float) -> None:
    if not 0.0 < level < 1.0:
        raise ValueError(f"level={level}: want a confidence level in (0, 1)")


def bootstrap_median(values, *, level: float = LEVEL, resamples: int = RESAMPLES, seed: int = 0) -> tuple[float, ...]:
    """(median, low, high): the median over all cells of ``values`` [seeds, columns] and its ``level`` percentile
    interval from a two-stage bootstrap (seeds, then columns, each with replacement). Deterministic for one
    ``seed``. One seed and one column give a zero-width interval: nothing to resample."""
    _check_level(level)
    if resamples < 1:
        raise ValueError(f"resamples={resamples}: want >= 1")
    data = _matrix(values)
    if not np.isfinite(data).any():
        return (float("nan"),) * 3
    rng = np.random.default_rng(seed)
    seeds, columns = data.shape
    rows = rng.integers(0, seeds, size=(resamples, seeds))
    cols = rng.integers(0, columns, size=(resamples, columns))
    sample = data[rows[:, :, None], cols[:, None, :]].reshape(resamples, -1)  # [resamples, seeds * columns]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)  # an all-NaN resample: dropped below
        medians = np.nanmedian(sample, axis=1)
    medians = medians[np.isfinite(medians)]
    tail = 100 * (1 - level) / 2
    low, high = np.percentile(medians, [tail, 100 - tail])
    return float(np.nanmedian(data)), float(low), float(high)


@dataclass(frozen=True)
class Comparison:
    """``method`` against ``reference`` on the same columns: the median of the per-cell ratio method / reference,
    its bootstrap interval, and how many seeds' own median ratio is below 1 (the method better)."""

    ratio: float
    low: float
    high: float
    seeds: int
    seeds_better: int
    columns: int

    @property
    def better(self) -> bool:
        """Better beyond the spread: the whole interval below 1 and every seed's median ratio below 1."""
        return self.high < 1.0 and self.seeds_better == self.seeds

    @property
    def worse(self) -> bool:
        return self.low > 1.0 and self.seeds_better == 0

    def text(self, digits: int = 2) -> str:
        return (f"{self.ratio:.{digits}g}x [{self.low:.{digits}g}, {self.high:.{digits}g}] "
                f"({self.seeds_better} of {self.seeds} seeds below 1, {self.columns} columns)")  # fmt: skip


def paired_ratio(method, reference, *, level: float = LEVEL, resamples: int = RESAMPLES, seed: int = 0) -> Comparison:
    """Compare ``method`` [seeds, columns] with ``reference`` [seeds or 1, columns] column by column (a paired
    comparison: the same test columns). A reference with one row (a model without seeds, e.g. the pretrained one)
    is compared with every seed of ``method``; with as many rows, seed k with seed k."""
    a, b = _matrix(method), _matrix(reference)
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"paired_ratio: {a.shape[1]} columns against {b.shape[1]}: a paired comparison needs the "
                         "same test columns")  # fmt: skip
    if b.shape[0] not in (1, a.shape[0]):
        raise ValueError(f"paired_ratio: reference has {b.shape[0]} seeds; want 1 or {a.shape[0]} (the method's)")
    if (b[np.isfinite(b)] <= 0).any() or (a[np.isfinite(a)] < 0).any():
        raise ValueError("paired_ratio: want non-negative errors and a positive reference")
    ratios = a / b
    median, low, high = bootstrap_median(ratios, level=level, resamples=resamples, seed=seed)
    per_seed = [np.nanmedian(r) for r in ratios if np.isfinite(r).any()]
    return Comparison(median, low, high, len(per_seed), int(sum(r < 1.0 for r in per_seed)), a.shape[1])


MIN_SEEDS = 3


def gate(adapted, pretrained, label: str = "full fine-tuning", **kwargs) -> tuple[bool, str]:
    """The findings' first question: does adaptation help at all here? The adapted model (full fine-tuning) must
    beat the pretrained model beyond the seed spread (``Comparison.better``) with at least ``MIN_SEEDS`` seeds.
    Returns (open, why): a method comparison only means something once the gate is open."""
    c = paired_ratio(adapted, pretrained, **kwargs)
    if c.seeds < MIN_SEEDS:
        return False, f"{label} / pretrained {c.text()}: fewer than {MIN_SEEDS} seeds, no verdict"
    if not c.better:
        return False, f"{label} / pretrained {c.text()}: adaptation does not help beyond the seed spread"
    return True, f"{label} / pretrained {c.text()}"
