"""Physics of the MPM solver against closed-form and experimental references (CPU scale, 2 x 2 points per cell).

Each assertion states its tolerance and why. Reference facts: ../shared/REFERENCE.md "Validation facts".
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from matgns.mpm.material import MohrCoulomb, cfl_time_step
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SimulationError, SolverConfig

G = 9.81
RHO = 1800.0
# Elastic for every stress these tests make (c = 1 MPa against a few kPa of self-weight).
STRONG = MohrCoulomb(cohesion=1.0e6, tension_cutoff=1.0e6)


def scene_slices(solver: MPMSolver) -> list[slice]:
    return [slice(int(solver.offsets[k]), int(solver.offsets[k + 1])) for k in range(len(solver.scenes))]


# ------------------------------------------------------------------ geostatic column
@pytest.mark.parametrize("shape", ["linear", "quadratic"])
def test_elastic_column_geostatic_stress(shape):
    """sigma_yy = -rho g (H - y0), sigma_xx = sigma_zz = K0 sigma_yy between frictionless walls."""
    height, nu = 0.2, STRONG.poisson_ratio
    k0 = nu / (1.0 - nu)
    config = SolverConfig(shape=shape, damping=0.5, wall_friction=0.0, gravity_ramp=0.1)
    solver = MPMSolver([ColumnScene(width=1.0, height=height)], [STRONG], config)
    x0 = solver.positions()
    solver.run(200)  # 0.5 s: five ramp times, heavily damped
    stress = solver.stresses()
    ref = RHO * G * height
    # Static at the end: |v| < 1e-4 m/s (measured ~1e-8 linear, ~2e-6 quadratic).
    assert np.abs(solver.velocities()).max() < 1e-4
    y0, xc = x0[:, 1], x0[:, 0]
    exact = -RHO * G * (height - y0)
    if shape == "linear":
        interior = np.ones(len(y0), dtype=bool)  # linear elements: no boundary layer, the whole box
        # Linear shape functions give one strain per cell, so each point carries its cell-centre stress: off by
        # up to a quarter cell (spacing / 2 = 0.00625 m = 3.1 % of H) from its own depth. Measured max 3.2 %.
        per_point = 0.035
    else:
        # Quadratic B-splines have a boundary layer 2-3 cells deep at walls and floor (see the report); test the
        # interior. Measured there: max 1.6 % of rho g H.
        interior = (y0 > 3 * config.cell_size) & (xc > 0.1) & (xc < 0.9)
        per_point = 0.025
    err = (stress[interior, 1] - exact[interior]) / ref
    assert np.abs(err).max() < per_point
    # Mean signed error: the quarter-cell offsets cancel (measured 1e-6 linear, 1.5e-3 quadratic interior).
    assert abs(err.mean()) < 0.005
    # K0 state, sum(s_xx) / sum(s_yy) and sum(s_zz) / sum(s_yy) against K0. Linear: within 1 % (measured 3e-6).
    # Quadratic: the wall boundary layer (K0 off by ~15 % in the two point columns next to each wall) lets the
    # interior stretch laterally by a few micrometres, so s_xx / s_yy sits 1.0 % low (measured 0.9897 K0); allow
    # 2 %. s_zz = nu (s_xx + s_yy) feels it less (measured 0.9969 K0 quadratic): 1 %.
    syy = stress[interior, 1]
    for col, rel in ((0, 0.01 if shape == "linear" else 0.02), (3, 0.01)):
        ratio = stress[interior, col].sum() / syy.sum()
        assert ratio == pytest.approx(k0, rel=rel)
        # Point by point, within 3 % of K0 rho g H (measured 1e-5 linear, 0.7 % quadratic).
        assert np.abs(stress[interior, col] - k0 * syy).max() < 0.03 * k0 * ref
    # No shear between frictionless walls: |sxy| < 0.5 % rho g H (measured 6e-7 linear, 1e-3 quadratic).
    assert np.abs(stress[interior, 2]).max() < 0.005 * ref


# ------------------------------------------------------------------ block sliding on the floor
BILATERAL_FLIP = (
    "known limitation of the CB-Geo wall convention: with bilateral walls (zero normal velocity always, friction "
    "from the nodal acceleration) an undamped FLIP block grows a vertical oscillation (|v_y| ~ 0.5 m/s) whose "
    "normal-force swings the friction law rectifies: it stops at 0.70 of the Coulomb distance, at any dt"
)


@pytest.mark.parametrize(
    "shape, transfer, flip_ratio, courant, contact, rel",
    [
        # Unilateral walls (the default): friction from the contact impulse. Measured travel / Coulomb distance:
        # linear FLIP 1.000 (Courant 0.2) and 0.999 (0.5, default), quadratic FLIP 1.004, quadratic APIC 0.996,
        # PIC 0.999, linear APIC 0.998.
        pytest.param("linear", "flip", 1.0, 0.5, "unilateral", 0.02, id="linear-flip-default"),
        pytest.param("linear", "flip", 1.0, 0.2, "unilateral", 0.02, id="linear-flip-c0.2"),
        pytest.param("quadratic", "flip", 1.0, 0.5, "unilateral", 0.02, id="quadratic-flip"),
        pytest.param("quadratic", "apic", 1.0, 0.5, "unilateral", 0.02, id="quadratic-apic"),
        pytest.param("linear", "apic", 1.0, 0.5, "unilateral", 0.02, id="linear-apic"),
        pytest.param("linear", "flip", 0.0, 0.5, "unilateral", 0.02, id="linear-pic"),
        # Bilateral walls are exact under the dissipative transfers (measured PIC 0.997, linear APIC 0.987) ...
        pytest.param("linear", "flip", 0.0, 0.5, "bilateral", 0.03, id="bilateral-pic"),
        pytest.param("linear", "apic", 1.0, 0.5, "bilateral", 0.03, id="bilateral-linear-apic"),
        # ... but not under FLIP.
        pytest.param("linear", "flip", 1.0, 0.5, "bilateral", 0.03, id="bilateral-flip",
                     marks=pytest.mark.xfail(strict=True, reason=BILATERAL_FLIP)),
    ],
)  # fmt: skip
def test_block_sliding_stopping_distance(shape, transfer, flip_ratio, courant, contact, rel):
    """An elastic block launched at v0 on a floor with friction mu stops after v0^2 / (2 mu g).

    Damping is baked into the recorded launches, so the block first settles in a damped solver (gravity ramped,
    Cundall damping 0.5) whose state (x, stress, volume, affine) is copied into an undamped one; only then is v0
    added. Without the settling phase the sudden gravity load rings the block for the whole slide.
    """
    mu, v0 = 0.4, 1.0
    scene = ColumnScene(width=0.2, height=0.1, x0=0.1)
    common = dict(
        shape=shape, transfer=transfer, flip_ratio=flip_ratio, wall_friction=mu, courant=courant, wall_contact=contact
    )
    settle = MPMSolver([scene], [STRONG], SolverConfig(damping=0.5, gravity_ramp=0.05, **common))
    settle.run(80)
    solver = MPMSolver([scene], [STRONG], SolverConfig(damping=0.0, **common))
    for name in ("x", "stress", "volume", "affine"):
        getattr(solver, name).assign(getattr(settle, name).numpy())
    v = settle.velocities()
    v[:, 0] += v0
    solver.v.assign(v)
    m = solver.particle_mass.astype(np.float64)
    frames = solver.run(160)  # 0.4 s; the Coulomb stop comes at v0 / (mu g) = 0.255 s
    com = (frames[:, :, 0] * m).sum(axis=1) / m.sum()
    travel = com[-1] - com[0]
    expected = v0**2 / (2.0 * mu * G)  # 0.1274 m
    # The block is elastic (it shears and rocks a little as the base friction decelerates it) and friction acts on
    # the nodal normal acceleration rather than a contact force; tolerances per case above.
    assert travel == pytest.approx(expected, rel=rel)
    # It has stopped: mean |v_x| < 1 cm/s (the residual is elastic ringing).
    assert abs(float((solver.velocities()[:, 0] * m).sum() / m.sum())) < 0.01


# ------------------------------------------------------------------ mass
@pytest.mark.parametrize("shape", ["linear", "quadratic"])
def test_mass_conserved(shape):
    solver = MPMSolver([ColumnScene(), ColumnScene(x0=0.5, width=0.2)], [MohrCoulomb()] * 2, SolverConfig(shape=shape))
    mass0 = solver.mass.numpy().copy()
    solver.run(40)  # 0.1 s of collapse: points have moved off their initial lattice
    # Particle masses are never touched: exact.
    np.testing.assert_array_equal(solver.mass.numpy(), mass0)
    np.testing.assert_array_equal(solver.particle_mass, mass0)
    solver.step()
    # P2G scatters with weights that sum to one: grid mass = particle mass to float32 accumulation error
    # (~1e-7 per add, a few thousand adds: 1e-5 relative is ~10x what float32 summation can drift).
    grid_m = solver.grid_m.numpy().astype(np.float64)
    assert grid_m.sum() == pytest.approx(mass0.astype(np.float64).sum(), rel=1e-5)
    # ...scene by scene (each scene owns its block of nodes).
    per_scene = grid_m.reshape(len(solver.scenes), -1).sum(axis=1)
    for k, sl in enumerate(scene_slices(solver)):
        assert per_scene[k] == pytest.approx(mass0[sl].astype(np.float64).sum(), rel=1e-5)


# ------------------------------------------------------------------ energy
@pytest.mark.slow
def test_energy_never_rises_during_collapse():
    """E_k + E_p of a phi = 30 collapse (undamped) never rises by more than 1 % of E_p(0) and ends lower."""
    solver = MPMSolver([ColumnScene()], [MohrCoulomb(friction_angle=30.0)], SolverConfig(damping=0.0))
    m = solver.particle_mass.astype(np.float64)
    energy = []
    for frame in range(401):
        x, v = solver.positions().astype(np.float64), solver.velocities().astype(np.float64)
        energy.append(0.5 * (m * (v**2).sum(axis=1)).sum() + G * (m * x[:, 1]).sum())
        if frame < 400:
            solver.run(1)
    energy = np.array(energy)
    ep0 = energy[0]
    # 1 % of E_p(0): room for elastic strain energy flowing back into motion (measured max rise 8.5e-6 E_p(0)).
    assert np.diff(energy).max() < 0.01 * ep0
    # Plastic work and floor friction dissipate: measured E(1 s) = 0.72 E(0); 0.9 is a loose bound.
    assert energy[-1] < 0.9 * ep0


# ------------------------------------------------------------------ cohesive vertical cut
def test_cohesive_vertical_cut_critical_height():
    """phi = 0, c = 1 kPa: H_c = N_s c / (rho g) with N_s between 2.67 (tension cracks) and 3.83 (Taylor).

    c / (rho g) = 5.66 cm, so H_c lies in [0.151, 0.217] m: 0.10 and 0.13 m (N = 1.8, 2.3) must stand, 0.25 and
    0.30 m (N = 4.4, 5.3) must collapse. Gravity is applied suddenly (the harder case: a dynamic overshoot up
    to 2x the static stress) and the standing cuts still stay elastic, so no ramp is needed.
    """
    heights = (0.10, 0.13, 0.25, 0.30)
    material = MohrCoulomb(friction_angle=0.0, cohesion=1000.0)
    scenes = [ColumnScene(width=0.4, height=h, x0=0.0) for h in heights]
    solver = MPMSolver(scenes, [material] * len(scenes), SolverConfig())
    frames = solver.run(160)  # 0.4 s
    moved = []
    for sl in scene_slices(solver):
        p0 = frames[0, sl]
        corner = np.argmax(p0[:, 0] + p0[:, 1])  # the top-right corner point
        moved.append(float(np.linalg.norm(frames[-1, sl][corner] - p0[corner])))
    # Stands: corner moves < 5 mm (elastic settlement; measured 0.31 and 0.62 mm).
    assert moved[0] < 0.005 and moved[1] < 0.005, moved
    # Collapses: corner moves > 3 cm (measured 10 and 14 cm).
    assert moved[2] > 0.03 and moved[3] > 0.03, moved


# ------------------------------------------------------------------ runout
@pytest.mark.slow
def test_runout_falls_with_friction_angle_and_matches_experiments():
    """Aspect ratio 1 (0.3 x 0.3 m at the left wall), 1 s: runout falls as phi rises; phi = 30 near Lube et al."""
    phis = (17.5, 25.0, 30.0, 35.0, 42.5)
    width = 0.3
    solver = MPMSolver(
        [ColumnScene(width=width, height=0.3)] * len(phis), [MohrCoulomb(friction_angle=p) for p in phis],
        SolverConfig(),
    )  # fmt: skip
    frames = solver.run(400)
    runout = []
    for sl in scene_slices(solver):
        front = frames[-1, sl, 0].max()
        runout.append((front - width) / width)
        # Deposits have come to rest: the front moved < 5 mm in the last 10 frames (measured <= 1.7 mm).
        assert np.abs(frames[-1, sl] - frames[-11, sl]).max() < 0.005
    runout = np.array(runout)
    # Measured (ppc 2, default solver): 1.95, 1.41, 1.19, 0.98, 0.75; each step of phi lowers the runout >= 0.2.
    assert np.all(np.diff(runout) < -0.1), runout
    # Lube et al. 2005: (L_inf - L0) / L0 ~ 1.2 a = 1.2 at a = 1 (their scatter ~ +-0.15). Measured here 1.19 (ppc 2)
    # and 1.33 at the paper's ppc 4, converged in dt (1.18 at Courant 0.05). Band [0.95, 1.45]: the experimental
    # scatter widened by the 0.13 spread between our two resolutions (continuum Mohr-Coulomb MPM of this set-up is
    # commonly reported somewhat below the experiments, our smoother base, mu 0.4 < tan 30, pushes the other way).
    assert 0.95 < runout[2] < 1.45, runout


# ------------------------------------------------------------------ extremes
def assert_sane(solver: MPMSolver, frames: np.ndarray) -> None:
    lx, ly = solver.config.domain
    assert np.all(np.isfinite(frames))
    assert np.all(frames[..., 0] >= 0) and np.all(frames[..., 0] <= lx)
    assert np.all(frames[..., 1] >= 0) and np.all(frames[..., 1] <= ly)
    assert np.all(np.isfinite(solver.stresses())) and np.all(np.isfinite(solver.velocities()))


def test_extreme_materials_finish():
    materials = [
        MohrCoulomb(friction_angle=0.0, cohesion=0.0),  # Tresca with no strength: flows like a liquid
        MohrCoulomb(friction_angle=60.0),
        MohrCoulomb(cohesion=10000.0, tension_cutoff=10000.0),
    ]
    solver = MPMSolver([ColumnScene()] * len(materials), materials, SolverConfig())
    frames = solver.run(200)
    assert_sane(solver, frames)
    slices = scene_slices(solver)
    # The strengthless material spreads to the far wall (measured front 0.99 m), c = 10 kPa (N = rho g H / c
    # = 0.5) barely moves: < 1 mm (measured 0.33 mm).
    assert frames[-1, slices[0], 0].max() > 0.8
    assert np.abs(frames[-1, slices[2]] - frames[0, slices[2]]).max() < 0.001


def test_dilatant_collapse_adapts_the_time_step():
    """psi > 0 dilates without bound (constant-psi Mohr-Coulomb has no critical state): density falls, the p-wave
    speed rises as sqrt(V / V0) and the solver must shrink dt to stay under the CFL limit (it used to blow up)."""
    material = MohrCoulomb(friction_angle=60.0, cohesion=0.0, dilatancy_angle=30.0)
    solver = MPMSolver([ColumnScene()], [material], SolverConfig())
    frames = solver.run(400)
    assert_sane(solver, frames)
    # Measured: V / V0 up to ~28 and dt 1.25e-4 -> 2.4e-5 s over 81 adaptations.
    assert solver.dt < 0.5 * solver.initial_dt and solver.dt_changes > 0


def test_explicit_dt_past_the_current_cfl_limit_is_an_error():
    material = MohrCoulomb(friction_angle=60.0, cohesion=0.0, dilatancy_angle=30.0)
    dt = 0.0025 / math.ceil(0.0025 / (0.9 * cfl_time_step(0.025, material)))  # ~0.9 of the limit, divides the frame
    solver = MPMSolver([ColumnScene()], [material], SolverConfig(dt=dt))
    with pytest.raises(SimulationError, match="CFL limit has fallen") as err:
        solver.run(400)
    assert len(err.value.frames) > 1


@pytest.mark.parametrize(
    "scene, num_frames",
    [
        pytest.param(ColumnScene(width=0.025, height=0.025), 200, id="one-cell"),
        pytest.param(ColumnScene(width=0.025, height=0.025, x0=0.975), 200, id="one-cell-right-wall"),
        pytest.param(ColumnScene(width=1.0, height=1.0), 60, id="full-box"),
    ],
)
def test_extreme_columns_finish(scene, num_frames):
    solver = MPMSolver([scene], [MohrCoulomb()], SolverConfig())
    frames = solver.run(num_frames)
    assert_sane(solver, frames)


@pytest.mark.parametrize(
    "options",
    [
        pytest.param({"courant": 0.9}, id="courant-0.9"),
        pytest.param({"shape": "quadratic", "transfer": "apic"}, id="quadratic-apic"),
        pytest.param({"shape": "linear", "transfer": "flip"}, id="linear-flip"),
        pytest.param({"shape": "linear", "transfer": "apic"}, id="linear-apic"),
        pytest.param({"shape": "quadratic", "transfer": "flip"}, id="quadratic-flip"),
        pytest.param({"shape": "quadratic", "scheme": "usl"}, id="quadratic-usl"),
    ],
)
def test_numerical_options_finish(options):
    config = SolverConfig(**options)
    solver = MPMSolver([ColumnScene(), ColumnScene(x0=0.6, width=0.2, height=0.4)], [MohrCoulomb()] * 2, config)
    frames = solver.run(200)
    assert_sane(solver, frames)


def test_explicit_dt_is_kept_until_the_flow_breaches_the_cfl_limit_then_stops_clearly():
    """An explicit dt is never changed: an elastic column finishes with it, a collapse stops naming the limit.

    dt = 5e-4 s = frame_dt / 5 (0.77 of the initial limit dx / c_p = 6.46e-4 s; a divisor of the frame, so no
    rounding is involved). The limit uses each point's current density and speed; tension-cutoff opening at the
    free surface of a collapse lowers densities until dx / max(c_p + |v|) falls below dt (measured: at frame 95,
    step 470, limit 4.91e-4 s). The limit at the stop is recomputed here from E, nu, each point's volume, mass
    and velocity.
    """
    dt = SolverConfig().frame_dt / 5
    material = MohrCoulomb()
    assert 0.7 * cfl_time_step(0.025, material) < dt < 0.8 * cfl_time_step(0.025, material)
    strong = MohrCoulomb(cohesion=1e6, tension_cutoff=1e6)
    solver = MPMSolver([ColumnScene()], [strong], SolverConfig(dt=dt))
    assert solver.dt == dt and solver.steps_per_frame == 5
    assert_sane(solver, solver.run(200))  # an elastic column never approaches the limit
    assert solver.dt == dt
    collapse = MPMSolver([ColumnScene()], [material], SolverConfig(dt=dt))
    with pytest.raises(SimulationError, match="CFL limit has fallen") as err:
        collapse.run(400)
    message = str(err.value)
    found = re.search(r"at frame (\d+) \(step (\d+)\) the CFL limit has fallen to ([0-9.e-]+) s", message)
    assert found and "mpm.dt=null" in message and f"mpm.dt={dt:.4g}" in message, message
    frame, step = int(found.group(1)), int(found.group(2))
    # It stops before stepping that frame: no step ran with dt above the limit, and dt was never changed.
    assert 10 < frame < 400 and step == collapse.step_count == 5 * (frame - 1) and collapse.dt == dt
    assert len(err.value.frames) == frame and np.all(np.isfinite(np.stack(err.value.frames)))
    modulus = material.bulk_modulus + 4.0 * material.shear_modulus / 3.0
    c_p = np.sqrt(modulus * collapse.volume.numpy().astype(np.float64) / collapse.particle_mass)
    limit = 0.025 / (c_p + np.linalg.norm(collapse.velocities().astype(np.float64), axis=1)).max()
    assert limit < dt and limit == pytest.approx(float(found.group(3)), rel=1e-3)
