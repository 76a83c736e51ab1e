"""The return mapping's apex fallback (no admissible active set) is counted per scene and reported by the run."""

from __future__ import annotations

import logging

import numpy as np

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SolverConfig


def test_apex_fallbacks_are_counted_per_scene_logged_and_recorded(caplog):
    """A NaN trial stress satisfies no active set (every comparison is false), so it takes the fallback: one point of
    the second scene, once. It used to be replaced by the apex stress without a trace."""
    scenes = [ColumnScene(), ColumnScene(x0=0.6, width=0.2, height=0.2)]
    solver = MPMSolver(scenes, [MohrCoulomb()] * 2, SolverConfig())
    stress = solver.stresses()
    stress[solver.offsets[1]] = np.nan  # the first point of scene 1
    solver.stress.assign(stress)
    with caplog.at_level(logging.WARNING, logger="matgns"):
        frames = solver.run(2)
    assert solver.return_mapping_fallbacks().tolist() == [0, 1]
    assert np.isfinite(solver.stresses()).all()  # the apex is a finite, admissible stress
    trajs = solver.trajectories(frames, ["a", "b"])
    assert [t.scene["return_mapping_fallbacks"] for t in trajs] == [0, 1]
    assert "no admissible active set in 1 point-steps (per scene: [0, 1])" in caplog.text


def test_a_normal_collapse_has_no_fallback_and_logs_none(caplog):
    solver = MPMSolver([ColumnScene()], [MohrCoulomb()], SolverConfig())
    with caplog.at_level(logging.WARNING, logger="matgns"):
        solver.run(20)
    assert solver.return_mapping_fallbacks().tolist() == [0] and "active set" not in caplog.text
