"""Energies and normalised energy errors of rollouts against hand-computed values."""

import numpy as np
import pytest
import torch

from matgns.physics import EnergyError, energies, energy_errors, finite_difference_velocities

DT = 0.1


def constant_velocity(frames: int = 4) -> np.ndarray:
    """Particle 0 from (0, 1) with v = (1, 2), particle 1 from (0.5, 0.5) with v = (-3, 0)."""
    t = DT * np.arange(frames)[:, None]
    p0 = np.array([0.0, 1.0]) + t * np.array([1.0, 2.0])
    p1 = np.array([0.5, 0.5]) + t * np.array([-3.0, 0.0])
    return np.stack([p0, p1], axis=1)


def resting(frames: int = 4) -> np.ndarray:
    """Two particles at rest at heights 0.5 m and 1.5 m: sum of heights 2 m."""
    return np.tile(np.array([[0.2, 0.5], [0.7, 1.5]]), (frames, 1, 1))


def test_backward_difference_velocities():
    v = finite_difference_velocities(constant_velocity(), DT)
    assert v.shape == (3, 2, 2)
    np.testing.assert_allclose(v, np.tile([[1.0, 2.0], [-3.0, 0.0]], (3, 1, 1)), atol=1e-12)


def test_constant_velocity_energies():
    e = energies(constant_velocity(), DT, g=10.0)
    # E_k = 1/2 (1^2 + 2^2) + 1/2 (3^2) = 2.5 + 4.5 = 7 on every frame 1..3.
    np.testing.assert_allclose(e["kinetic"], [7.0, 7.0, 7.0], rtol=1e-12)
    # Heights at frames 1..3: particle 0 1.2, 1.4, 1.6; particle 1 0.5 -> E_p = 10 * (1.7, 1.9, 2.1).
    np.testing.assert_allclose(e["potential"], [17.0, 19.0, 21.0], rtol=1e-12)


def test_free_fall_sampled_exactly():
    g, m, y0 = 9.81, 2.0, 2.0
    t = DT * np.arange(3)
    y = y0 - g * t**2 / 2  # 2, 1.95095, 1.8038
    positions = np.stack([np.zeros(3), y], axis=-1)[:, None, :]
    e = energies(positions, DT, g=g, mass=m)
    # Backward velocities: (1.95095 - 2) / 0.1 = -0.4905, (1.8038 - 1.95095) / 0.1 = -1.4715.
    np.testing.assert_allclose(e["kinetic"], [0.5 * 2 * 0.4905**2, 0.5 * 2 * 1.4715**2], rtol=1e-12)
    np.testing.assert_allclose(e["kinetic"], [0.24059025, 2.16531225], rtol=1e-12)
    # E_p = m g y = 19.62 * (1.95095, 1.8038); it drops by m g dh = 19.62 * 0.14715 = 2.887083.
    np.testing.assert_allclose(e["potential"], [38.277639, 35.390556], rtol=1e-12)
    assert e["potential"][0] - e["potential"][1] == pytest.approx(2.887083, rel=1e-10)


def test_mass_per_particle():
    uniform = energies(constant_velocity(), DT, g=10.0, mass=np.array([2.0, 2.0]))
    scalar = energies(constant_velocity(), DT, g=10.0, mass=2.0)
    np.testing.assert_allclose(uniform["kinetic"], scalar["kinetic"], rtol=1e-12)
    np.testing.assert_allclose(uniform["kinetic"], [14.0, 14.0, 14.0], rtol=1e-12)
    np.testing.assert_allclose(uniform["potential"], [34.0, 38.0, 42.0], rtol=1e-12)
    mixed = energies(constant_velocity(), DT, g=10.0, mass=np.array([1.0, 3.0]))
    # E_k = 1/2 * 1 * 5 + 1/2 * 3 * 9 = 16; E_p = 10 * (1 * y0 + 3 * 0.5) = 27, 29, 31.
    np.testing.assert_allclose(mixed["kinetic"], [16.0, 16.0, 16.0], rtol=1e-12)
    np.testing.assert_allclose(mixed["potential"], [27.0, 29.0, 31.0], rtol=1e-12)


def test_mask_excludes_particles():
    e = energies(constant_velocity(), DT, g=10.0, mass=np.array([1.0, 3.0]), mask=np.array([True, False]))
    np.testing.assert_allclose(e["kinetic"], [2.5, 2.5, 2.5], rtol=1e-12)
    np.testing.assert_allclose(e["potential"], [12.0, 14.0, 16.0], rtol=1e-12)
    none = energies(constant_velocity(), DT, mask=np.array([False, False]))
    np.testing.assert_array_equal(none["kinetic"], [0.0, 0.0, 0.0])


def test_identical_rollouts_have_zero_error():
    truth = constant_velocity()
    err = energy_errors(truth.copy(), truth, DT)
    np.testing.assert_array_equal(err["kinetic"], [0.0, 0.0, 0.0])
    np.testing.assert_array_equal(err["potential"], [0.0, 0.0, 0.0])
    assert err["kinetic_mean"] == 0.0 and err["potential_mean"] == 0.0


@pytest.mark.parametrize("g", [9.81, 3.0])
def test_height_offset_gives_normalised_potential_error(g):
    truth = resting()
    predicted = truth + np.array([0.0, 0.1])
    err = energy_errors(predicted, truth, DT, g=g)
    # |g (2.2 - 2.0)| / (g * 2.0) = 0.1 on every frame, whatever g; the offset does not change velocities.
    np.testing.assert_allclose(err["potential"], [0.1, 0.1, 0.1], rtol=1e-12)
    np.testing.assert_allclose(err["kinetic"], [0.0, 0.0, 0.0], atol=1e-15)
    assert err["potential_mean"] == pytest.approx(0.1, rel=1e-12)


def test_horizontal_motion_gives_normalised_kinetic_error():
    truth = resting()
    predicted = truth + DT * np.arange(4)[:, None, None] * np.array([1.0, 0.0])  # v_x = 1 m/s for both
    err = energy_errors(predicted, truth, DT, g=10.0)
    # E_k,pred = 1/2 * 2 * 1 = 1 against E_p,true(0) = 10 * 2 = 20 -> 0.05; heights are unchanged.
    np.testing.assert_allclose(err["kinetic"], [0.05, 0.05, 0.05], rtol=1e-12)
    np.testing.assert_allclose(err["potential"], [0.0, 0.0, 0.0], atol=1e-15)


def test_mask_excludes_particles_from_errors():
    truth = resting()
    predicted = truth.copy()
    predicted[:, 1, 1] += 5.0  # a wild particle 1
    assert energy_errors(predicted, truth, DT)["potential_mean"] == pytest.approx(2.5, rel=1e-12)  # 5 / 2
    masked = energy_errors(predicted, truth, DT, mask=np.array([True, False]))
    np.testing.assert_array_equal(masked["potential"], [0.0, 0.0, 0.0])


def test_truncated_rollout_compares_on_common_frames():
    truth = resting(frames=6)
    predicted = truth[:3] + np.array([0.0, 0.1])
    err = energy_errors(predicted, truth, DT)
    assert err["potential"].shape == (2,) and err["kinetic"].shape == (2,)
    np.testing.assert_allclose(err["potential"], [0.1, 0.1], rtol=1e-12)
    # And the other way round: a short ground truth cuts the comparison too.
    assert energy_errors(truth, predicted, DT)["kinetic"].shape == (2,)


def test_metric_over_two_trajectories_is_mean_of_numpy_values():
    truth = resting()
    offset = truth + np.array([0.0, 0.1])  # potential 0.1, kinetic 0
    moving = truth + DT * np.arange(4)[:, None, None] * np.array([1.0, 0.0])  # kinetic 0.05, potential 0
    metric = EnergyError(g=10.0)
    for predicted in (offset, moving):
        metric.update(torch.tensor(predicted, dtype=torch.float32), torch.tensor(truth, dtype=torch.float32), DT)
    out = metric.compute()
    assert out["kinetic"].item() == pytest.approx(0.025, rel=1e-6)
    assert out["potential"].item() == pytest.approx(0.05, rel=1e-5)
    per_trajectory = [energy_errors(p, truth, DT, g=10.0) for p in (offset, moving)]
    assert out["kinetic"].item() == pytest.approx(np.mean([e["kinetic_mean"] for e in per_trajectory]), rel=1e-6)
    assert out["potential"].item() == pytest.approx(np.mean([e["potential_mean"] for e in per_trajectory]), rel=1e-5)
    metric.reset()
    metric.update(torch.tensor(offset), torch.tensor(truth), DT, mask=torch.tensor([True, False]))
    # Particle 0 alone: |0.1| / 0.5 = 0.2.
    assert metric.compute()["potential"].item() == pytest.approx(0.2, rel=1e-6)


@pytest.mark.filterwarnings("ignore:The ``compute`` method of metric EnergyError was called before")
def test_metric_without_updates_is_nan():
    out = EnergyError().compute()
    assert torch.isnan(out["kinetic"]) and torch.isnan(out["potential"])


@pytest.mark.parametrize(
    ("call", "message"),
    [
        (lambda: energies(np.zeros((4, 2)), DT), r"shape \[T, N, D\].*got shape \(4, 2\)"),
        (lambda: energies(np.ones((1, 2, 2)), DT), r"T >= 2.*got T = 1"),
        (lambda: energies(resting(), 0.0), r"dt must be a finite number > 0, got 0.0"),
        (lambda: finite_difference_velocities(resting(), -0.1), r"dt must be .* > 0, got -0.1"),
        (lambda: energies(resting(), float("nan")), r"dt must be a finite number > 0, got nan"),
        (lambda: energies(resting(), DT, g=0.0), r"g must be a finite number > 0, got 0.0"),
        (lambda: energies(resting(), DT, mass=np.ones(3)), r"mass must be a scalar or have shape \[N\] = \(2,\)"),
        (lambda: energies(resting(), DT, mass=-1.0), r"mass must be finite and > 0.*got minimum -1.0"),
        (lambda: energies(resting(), DT, mask=np.array([1, 0])), r"mask must be a boolean array of shape \[N\]"),
        (lambda: energies(resting(), DT, mask=np.array([True])), r"mask must be .*shape \[N\] = \(2,\).*\(1,\)"),
        (lambda: energy_errors(resting(), resting()[:, :1], DT), r"same \[N, D\].*\(4, 2, 2\).*\(4, 1, 2\)"),
        (lambda: energy_errors(resting()[:1], resting(), DT), r"predicted needs T >= 2"),
        (lambda: energy_errors(resting(), resting() * [1.0, 0.0], DT), r"true potential energy .* > 0.*got 0.0"),
        (lambda: EnergyError().update(torch.zeros(4, 2, 2), torch.zeros(4, 2), DT), r"truth must have shape"),
        (lambda: EnergyError().update(torch.ones(4, 2, 2), torch.ones(4, 2, 2), 0.0), r"dt must be .* got 0.0"),
    ],
)
def test_bad_input_raises_with_a_clear_message(call, message):
    with pytest.raises(ValueError, match=message):
        call()
