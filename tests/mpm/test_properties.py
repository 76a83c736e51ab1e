"""Property tests of the MPM over random valid materials and small scenes (hypothesis): no NaN anywhere, mass
conserved, and kinetic + potential energy never above its initial value by more than a stated tolerance.

test_physics.py checks each law on one hand-picked case; here the same laws must hold for any material and
column the generator may be given. Scenes are a few cells (<= 6 x 6 cells, <= 144 points each) and 0.2 s long,
two per solver (one launch), so the whole file runs in seconds.
"""

from __future__ import annotations

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SolverConfig

G = 9.81
CELL = 0.025
FRAMES = 80  # 0.2 s: a 0.15 m column (tau_c = 0.12 s) has collapsed and its front is moving
# E_k + E_p may exceed E(0) by at most this fraction of E_p(0). Measured with the generator's defaults (Cundall
# damping 0.05, unilateral walls), 80 frames, over 400 random draws from slightly wider ranges (E from 0.5 MPa,
# nu from 0.1): at most 0.42 %; over the 256 corners of these ranges (60 frames): 0.065 %. The rises come from
# short, stiff, cohesive columns with a low Poisson ratio, which stand and ring; flowing columns lose energy from
# the first frame (E(0.2 s) = 0.70-0.99 E(0)). Without damping the ringing ratchets the column upwards on the
# unilateral floor (see test_undamped_elastic_column_on_a_unilateral_floor_gains_energy).
ENERGY_TOLERANCE = 0.01


@st.composite
def materials(draw) -> MohrCoulomb:
    """Valid Mohr-Coulomb materials, dilatancy up to phi / 3. Stronger dilatancy can add energy (no critical
    state: points dilate without bound and lift the material): measured on the 0.3 x 0.3 m collapse, 1 s, psi =
    phi / 2 = 30 deg rises 4.7 % above E(0) (V / V0 up to 85); psi = phi / 3 at phi = 30 and 50 never rises."""
    phi = draw(st.floats(5.0, 50.0))
    return MohrCoulomb(
        friction_angle=phi,
        cohesion=draw(st.floats(0.0, 5.0e3)),
        dilatancy_angle=draw(st.floats(0.0, phi / 3.0)),
        density=draw(st.floats(1500.0, 2500.0)),
        youngs_modulus=draw(st.floats(1.0e6, 2.0e7)),
        poisson_ratio=draw(st.floats(0.15, 0.45)),
    )


@st.composite
def scenes(draw) -> ColumnScene:
    """A column of 1-6 x 1-6 cells anywhere on the floor (against either wall included), optionally jittered."""
    width = draw(st.integers(1, 6)) * CELL
    return ColumnScene(
        width=width,
        height=draw(st.integers(1, 6)) * CELL,
        x0=draw(st.floats(0.0, 1.0)) * (1.0 - width),
        jitter=draw(st.sampled_from([0.0, 0.2])),
        seed=draw(st.integers(0, 2**16)),
    )


def energy(solver: MPMSolver, sl: slice) -> float:
    """E_k + E_p of one scene, potential relative to the floor (y = 0), in float64."""
    m = solver.particle_mass[sl].astype(np.float64)
    x, v = solver.positions()[sl].astype(np.float64), solver.velocities()[sl].astype(np.float64)
    return float(0.5 * (m * (v**2).sum(axis=1)).sum() + G * (m * x[:, 1]).sum())


def slices(solver: MPMSolver) -> list[slice]:
    return [slice(int(solver.offsets[k]), int(solver.offsets[k + 1])) for k in range(len(solver.scenes))]


@settings(max_examples=15, deadline=None, derandomize=True, database=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.lists(st.tuples(scenes(), materials()), min_size=2, max_size=2))
def test_random_materials_and_scenes_stay_finite_conserve_mass_and_never_gain_energy(warp_cache, cases):
    scene_list, material_list = zip(*cases)
    solver = MPMSolver(list(scene_list), list(material_list), SolverConfig())
    mass0 = solver.mass.numpy().copy()
    parts = slices(solver)
    e0 = [energy(solver, sl) for sl in parts]  # at rest: E(0) = E_p(0) > 0
    worst = [0.0] * len(parts)
    lx, ly = solver.config.domain
    for _ in range(FRAMES):
        solver.run(1)  # raises SimulationError on a NaN or a point leaving the box
        x, v = solver.positions(), solver.velocities()
        assert np.isfinite(x).all() and np.isfinite(v).all()
        assert (x[:, 0] >= 0).all() and (x[:, 0] <= lx).all() and (x[:, 1] >= 0).all() and (x[:, 1] <= ly).all()
        for k, sl in enumerate(parts):
            worst[k] = max(worst[k], (energy(solver, sl) - e0[k]) / e0[k])
    assert np.isfinite(solver.stresses()).all()
    volume = solver.volume.numpy()
    assert np.isfinite(volume).all() and (volume > 0).all()
    assert max(worst) <= ENERGY_TOLERANCE, (worst, cases)
    # Mass: particle masses are never touched (exact); one more P2G puts exactly that mass on each scene's grid
    # block, to float32 accumulation error (the weights of every point sum to one).
    np.testing.assert_array_equal(solver.mass.numpy(), mass0)
    solver.step()
    grid = solver.grid_m.numpy().astype(np.float64).reshape(len(parts), -1).sum(axis=1)
    for k, sl in enumerate(parts):
        assert grid[k] == pytest.approx(mass0[sl].astype(np.float64).sum(), rel=1e-5)
    assert np.isfinite(solver.grid_v.numpy()).all()


SOFT_ELASTIC = MohrCoulomb(friction_angle=47.3, cohesion=1.0e6, tension_cutoff=1.0e6, density=1550.0,
                           youngs_modulus=5.38e5, poisson_ratio=0.124)  # fmt: skip
UNILATERAL_RATCHET = (
    "known limitation: an undamped elastic column standing on the unilateral floor rings, and the floor, which "
    "removes only downward nodal velocity, rectifies the ringing: the column climbs off the floor (4.4 mm in 1 s "
    "for this soft 0.125 x 0.05 m block) and E_k + E_p rises 20 % at Courant 0.5 (3 % at 0.1: first order in dt); "
    "the generator's damping 0.05 cuts it to 0.6 %, bilateral walls do not show it"
)


@pytest.mark.parametrize(
    "contact",
    [pytest.param("bilateral", id="bilateral"),
     pytest.param("unilateral", id="unilateral", marks=pytest.mark.xfail(strict=True, reason=UNILATERAL_RATCHET))],
)  # fmt: skip
def test_undamped_elastic_column_on_a_unilateral_floor_gains_energy(warp_cache, contact):
    """Energy of an undamped elastic block at rest under sudden gravity: it may only ring, never gain.

    Measured after 1 s: bilateral E = 0.9987 E(0), max rise 1e-4; unilateral 1.20 E(0)."""
    solver = MPMSolver([ColumnScene(width=0.125, height=0.05, x0=0.3)], [SOFT_ELASTIC],
                       SolverConfig(damping=0.0, wall_friction=0.0, wall_contact=contact))  # fmt: skip
    sl = slice(0, solver.num_particles)
    e0 = energy(solver, sl)
    rise = 0.0
    for _ in range(400):
        solver.run(1)
        rise = max(rise, (energy(solver, sl) - e0) / e0)
    assert rise <= ENERGY_TOLERANCE, rise
