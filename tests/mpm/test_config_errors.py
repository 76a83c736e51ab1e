"""Loud, specific failures: out-of-range settings name their key, CFL breaches name the limit, blow-ups keep frames."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from matgns.mpm.material import MohrCoulomb, cfl_time_step
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SimulationError, SolverConfig


# ------------------------------------------------------------------ CFL
def test_dt_above_cfl_limit_names_the_limit():
    material = MohrCoulomb()
    limit = cfl_time_step(0.025, material)  # dx / c_p = 6.46e-4 s for the default material
    with pytest.raises(ValueError, match="CFL") as info:
        MPMSolver([ColumnScene()], [material], SolverConfig(dt=1.01 * limit))
    message = str(info.value)
    assert f"{limit:.4g}" in message and "mpm.dt" in message
    # The fastest material of a batch sets the limit: a stiffer second material lowers it.
    stiff = MohrCoulomb(youngs_modulus=8.0e6)
    stiff_limit = cfl_time_step(0.025, stiff)
    with pytest.raises(ValueError, match=re.escape(f"{stiff_limit:.4g}")):
        SolverConfig(dt=0.9 * limit).time_step([material, stiff])


def test_an_explicit_dt_that_divides_the_frame_is_kept_exactly():
    material = MohrCoulomb()
    config = SolverConfig(dt=0.0025 / 4)  # 6.25e-4 s, under the limit 6.46e-4 s
    assert config.time_step([material]) == (0.0025 / 4, 4)
    assert SolverConfig(dt=5.0e-4).time_step([material]) == (5.0e-4, 5)  # 0.0025 / 5e-4 is 5 up to rounding


@pytest.mark.parametrize(("dt", "nearest"), [(6.0e-4, ["0.000625 s (4 steps", "0.0005 s (5 steps"]),
                                             (cfl_time_step(0.025, MohrCoulomb()), ["0.000625 s (4 steps"]),
                                             (3.0e-4, ["0.0003125 s (8 steps", "0.000277778 s (9 steps"])])  # fmt: skip
def test_an_explicit_dt_that_does_not_divide_the_frame_is_refused_never_rounded(dt, nearest):
    """It used to be rounded down silently (6e-4 ran as 5e-4); the error names the nearest allowed values under the
    CFL limit (at the limit itself, 6.46e-4 s, only 6.25e-4 s: 0.0025 s / 3 is above the limit)."""
    with pytest.raises(ValueError, match="does not divide mpm.frame_dt") as info:
        SolverConfig(dt=dt).time_step([MohrCoulomb()])
    text = str(info.value)
    assert f"mpm.dt={dt:.6g}" in text and "never changed" in text and "mpm.dt=null" in text
    for part in nearest:
        assert part in text, text
    assert "0.000833333" not in text  # 3 steps per frame would breach the limit


# ------------------------------------------------------------------ out-of-range settings
@pytest.mark.parametrize(
    "key, value",
    [
        ("friction_angle", 90.0), ("friction_angle", -1.0), ("friction_angle", float("nan")),
        ("cohesion", -1.0), ("density", 0.0), ("youngs_modulus", -2.0e6),
        ("poisson_ratio", 0.5), ("poisson_ratio", 0.0), ("tension_cutoff", -1.0),
        ("dilatancy_angle", 31.0), ("dilatancy_angle", -1.0), ("cohesion", float("inf")),
    ],
)  # fmt: skip
def test_material_out_of_range_names_key(key, value):
    with pytest.raises(ValueError, match=rf"material\.{key}="):
        MohrCoulomb(**{key: value})


@pytest.mark.parametrize(
    "kwargs, key",
    [
        ({"width": 0.0}, "width"), ({"height": 1.5}, "height"), ({"height": -0.1}, "height"),
        ({"x0": 0.8}, "x0"), ({"x0": -0.1}, "x0"), ({"jitter": 0.5}, "jitter"),
        ({"particles_per_cell": 0}, "particles_per_cell"), ({"cell_size": 0.0}, "cell_size"),
    ],
)  # fmt: skip
def test_scene_out_of_range_names_key(kwargs, key):
    with pytest.raises(ValueError, match=rf"scene\.{key}="):
        ColumnScene(**kwargs)


def test_scene_without_points_is_refused():
    with pytest.raises(ValueError, match="holds no material point"):
        ColumnScene(width=0.005, height=0.3)  # narrower than one point spacing (0.0125 m)


@pytest.mark.parametrize(
    "kwargs, key",
    [
        ({"courant": 0.0}, "courant"), ({"courant": 1.5}, "courant"), ({"damping": 1.0}, "damping"),
        ({"flip_ratio": 1.5}, "flip_ratio"), ({"shape": "cubic"}, "shape"), ({"transfer": "pic"}, "transfer"),
        ({"scheme": "musl"}, "scheme"), ({"wall_friction": -0.1}, "wall_friction"), ({"dt": 0.0}, "dt"),
        ({"gravity": -9.81}, "gravity"), ({"gravity_ramp": -1.0}, "gravity_ramp"), ({"frame_dt": 0.0}, "frame_dt"),
        ({"num_frames": 0}, "num_frames"), ({"max_cfl_velocity": 0.0}, "max_cfl_velocity"),
        ({"empty_node_mass_fraction": 1.0}, "empty_node_mass_fraction"), ({"cell_size": -0.025}, "cell_size"),
        ({"domain": (1.01, 1.0)}, "domain[0]"), ({"domain": (1.0, 0.0)}, "domain[1]"),
    ],
)  # fmt: skip
def test_config_out_of_range_names_key(kwargs, key):
    with pytest.raises(ValueError, match=rf"mpm\.{re.escape(key)}="):
        SolverConfig(**kwargs)


def test_unknown_device_names_key():
    with pytest.raises(ValueError, match=r"mpm\.device="):
        MPMSolver([ColumnScene()], [MohrCoulomb()], SolverConfig(device="cuda:99"))


def test_batch_mismatches_are_refused():
    with pytest.raises(ValueError, match="one material per scene"):
        MPMSolver([ColumnScene(), ColumnScene()], [MohrCoulomb()])
    with pytest.raises(ValueError, match="cell_size/domain"):
        MPMSolver([ColumnScene(cell_size=0.05)], [MohrCoulomb()], SolverConfig())


# ------------------------------------------------------------------ blow-ups
def test_blow_up_names_particle_and_steps_and_keeps_frames():
    """A particle kicked out of the box mid-run: the error names it and its step; frames so far are kept."""
    scene = ColumnScene(x0=0.35)  # away from the walls, so the kicked corner point flies out to the left
    config = SolverConfig(max_cfl_velocity=1.0)
    solver = MPMSolver([scene], [MohrCoulomb()], config)
    reference = MPMSolver([scene], [MohrCoulomb()], config).run(3)
    kick_after = 3 * solver.steps_per_frame
    plain_step = solver.step

    def step_with_kick():
        if solver.step_count == kick_after:  # first step of frame 4, after frame 3 was checked and recorded
            v = solver.velocities()
            v[0] = (-1000.0, 0.0)  # point 0: bottom-left corner, the lowest index, so the one reported
            solver.v.assign(v)
        plain_step()

    solver.step = step_with_kick
    with pytest.raises(SimulationError) as info:
        solver.run(10)
    message = str(info.value)
    spf = solver.steps_per_frame
    assert "particle 0 (scene 0)" in message
    # On the CPU the flag is read every step, so the report names one step, inside frame 4 (the kicked momentum
    # is shared with the point's grid nodes, so the point leaves the box a step or two after the kick).
    found = re.search(r"at step (\d+) \(frame 4\)", message)
    assert found, message
    assert 3 * spf < int(found.group(1)) <= 4 * spf
    assert solver.step_count == int(found.group(1)), "the run must stop at the step it reports"
    # The frames recorded before the failure (0..3) come with the error, identical to an undisturbed run
    # (CPU kernels are deterministic; 1e-6 m allows for atomics reordering on a GPU).
    frames = np.stack(info.value.frames)
    assert frames.shape == (4, solver.num_particles, 2)
    np.testing.assert_allclose(frames, reference, atol=1e-6)


def test_speed_limit_breach_names_step_and_keeps_frames():
    """dt at the CFL limit with max_cfl_velocity tiny: the collapse soon moves a point > 0.01 cell per step."""
    material = MohrCoulomb()
    dt = 0.0025 / math.ceil(0.0025 / cfl_time_step(0.025, material))  # the largest dt that divides the frame
    solver = MPMSolver([ColumnScene()], [material], SolverConfig(dt=dt, max_cfl_velocity=0.01))
    with pytest.raises(SimulationError, match=r"moves more than 0\.01 cells per step") as info:
        solver.run(100)
    found = re.search(r"at step (\d+) \(frame (\d+)\)", str(info.value))
    assert found, str(info.value)
    step, frame = int(found.group(1)), int(found.group(2))
    assert step == frame * solver.steps_per_frame and frame > 1
    assert len(info.value.frames) == frame  # frames 0 .. frame - 1
    np.testing.assert_array_equal(info.value.frames[0], ColumnScene().positions().astype(np.float32))
