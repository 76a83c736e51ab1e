"""Normalisation statistics against analytic values, and the reference metadata dict."""

from __future__ import annotations

import json

import numpy as np
import pytest

from matgns.data.stats import REFERENCE_METADATA_KEYS, build_metadata, compute_stats
from matgns.data.trajectory import KINEMATIC_TYPE, SAND_TYPE, Trajectory

REFERENCE_KEYS = {
    "bounds",
    "sequence_length",
    "default_connectivity_radius",
    "dim",
    "dt",
    "vel_mean",
    "vel_std",
    "acc_mean",
    "acc_std",
}


def constant_acceleration(t: int, n: int, a: np.ndarray, seed: int) -> tuple[np.ndarray, np.ndarray]:
    """x = x0 + v0 t + a t^2 / 2 with dyadic values, so float32 positions are exact."""
    rng = np.random.default_rng(seed)
    x0 = rng.integers(-16, 16, size=(n, a.size)) / 16.0
    v0 = rng.integers(-8, 8, size=(n, a.size)) / 8.0
    steps = np.arange(t, dtype=np.float64)[:, None, None]
    pos = x0 + v0 * steps + 0.5 * a * steps**2
    assert np.array_equal(pos.astype(np.float32).astype(np.float64), pos)
    return pos, v0


def test_constant_acceleration_matches_analytic() -> None:
    a = np.array([0.25, -0.5])
    t, n = 20, 30
    pos, v0 = constant_acceleration(t, n, a, seed=1)
    traj = Trajectory("c", pos, np.full(n, SAND_TYPE))
    stats = compute_stats([traj])
    # v_t = v0 + a (t - 1/2) for t = 1..T-1; the (particle, frame) grid makes the variances add.
    m = t - 1
    assert stats["acc_mean"] == a.tolist()
    assert stats["acc_std"] == [0.0, 0.0]
    np.testing.assert_allclose(stats["vel_mean"], v0.mean(axis=0) + a * (m / 2.0), rtol=0, atol=1e-12)
    expected_var = v0.var(axis=0) + a**2 * (m**2 - 1) / 12.0
    np.testing.assert_allclose(stats["vel_std"], np.sqrt(expected_var), rtol=1e-12)
    assert all(isinstance(v, float) for key in stats for v in stats[key])


def test_streaming_equals_pooled_over_uneven_trajectories() -> None:
    rng = np.random.default_rng(2)
    trajs = [rng.normal(size=(t, n, 3)).cumsum(axis=0) + 100.0 for t, n in [(9, 5), (30, 17), (4, 60)]]
    stats = compute_stats(t for t in trajs)  # a generator: consumed once, one at a time
    vel = np.concatenate([np.diff(p, axis=0).reshape(-1, 3) for p in trajs])
    acc = np.concatenate([np.diff(p, n=2, axis=0).reshape(-1, 3) for p in trajs])
    np.testing.assert_allclose(stats["vel_mean"], vel.mean(0), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(stats["vel_std"], vel.std(0), rtol=1e-12)
    np.testing.assert_allclose(stats["acc_mean"], acc.mean(0), rtol=1e-12, atol=1e-14)
    np.testing.assert_allclose(stats["acc_std"], acc.std(0), rtol=1e-12)


def test_large_offset_does_not_cancel_variance() -> None:
    rng = np.random.default_rng(3)
    steps = np.arange(50.0)[:, None, None]
    pos = 1e8 + 1e4 * steps + rng.normal(scale=1e-3, size=(50, 20, 2))
    v = np.diff(pos, axis=0).reshape(-1, 2)
    stats = compute_stats([pos[:, :10], pos[:, 10:]])
    np.testing.assert_allclose(stats["vel_std"], v.std(0), rtol=1e-6)


def test_exclude_types_skips_walls() -> None:
    pos, _ = constant_acceleration(10, 6, np.array([0.5, 0.25]), seed=4)
    pos[:, :2] = 0.0  # static walls would pull the mean towards zero
    types = np.array([KINEMATIC_TYPE] * 2 + [SAND_TYPE] * 4)
    stats = compute_stats([Trajectory("w", pos, types)], exclude_types={KINEMATIC_TYPE})
    assert stats["acc_mean"] == [0.5, 0.25]


def test_compute_stats_errors() -> None:
    with pytest.raises(ValueError, match="at least one trajectory"):
        compute_stats([np.zeros((2, 3, 2))])
    with pytest.raises(ValueError, match="dim"):
        compute_stats([np.zeros((5, 3, 2)), np.zeros((5, 3, 3))])
    with pytest.raises(ValueError, match="Trajectory"):
        compute_stats([np.zeros((5, 3, 2))], exclude_types={3})


def _meta(**over):
    stats = {"vel_mean": [0.0, 0.1], "vel_std": [1.0, 2.0], "acc_mean": [0.0, -1e-4], "acc_std": [0.0, 3e-4]}
    kwargs = dict(
        bounds=[[0.0, 1.0], [0.0, 0.5]], sequence_length=320, connectivity_radius=0.03, dim=2, dt=0.0025
    )
    kwargs.update(over)
    return build_metadata(stats, **kwargs)


def test_metadata_has_exactly_reference_keys() -> None:
    meta = _meta()
    assert set(meta) == REFERENCE_KEYS == set(REFERENCE_METADATA_KEYS)
    assert meta["bounds"] == [[0.0, 1.0], [0.0, 0.5]]
    assert meta["sequence_length"] == 320 and isinstance(meta["sequence_length"], int)
    assert meta["default_connectivity_radius"] == 0.03 and meta["dim"] == 2 and meta["dt"] == 0.0025
    assert json.loads(json.dumps(meta)) == meta
    extra = _meta(material_feature_len=1)
    assert set(extra) == REFERENCE_KEYS | {"material_feature_len"} and extra["material_feature_len"] == 1


@pytest.mark.parametrize(
    ("over", "key"),
    [
        ({"dim": 3, "bounds": [[0, 1]] * 3}, "vel_mean"),
        ({"connectivity_radius": 0.0}, "default_connectivity_radius"),
        ({"connectivity_radius": float("nan")}, "default_connectivity_radius"),
        ({"bounds": [[0.0, 1.0]]}, "bounds"),
        ({"bounds": [[1.0, 0.0], [0.0, 1.0]]}, "bounds"),
        ({"sequence_length": 0}, "sequence_length"),
        ({"sequence_length": 3.5}, "sequence_length"),
        ({"dt": -1.0}, "dt"),
        ({"dim": 4}, "dim"),
        ({"vel_std": [1.0, 1.0]}, "vel_std"),
    ],
)
def test_metadata_validation_names_key(over: dict, key: str) -> None:
    with pytest.raises(ValueError, match=key):
        _meta(**over)


def test_metadata_rejects_bad_stats() -> None:
    base = {"vel_mean": [0.0, 0.0], "vel_std": [1.0, 1.0], "acc_mean": [0.0, 0.0]}
    common = dict(bounds=[[0, 1], [0, 1]], sequence_length=5, connectivity_radius=0.1, dim=2, dt=1.0)
    with pytest.raises(ValueError, match="acc_std"):
        build_metadata(base, **common)
    with pytest.raises(ValueError, match="acc_std"):
        build_metadata({**base, "acc_std": [-1.0, 1.0]}, **common)
    with pytest.raises(ValueError, match="vel_std"):
        build_metadata({**base, "vel_std": [np.inf, 1.0], "acc_std": [1.0, 1.0]}, **common)
