"""A scene's trajectory does not depend on the scenes simulated in the same launch (issue 27).

Before, a launch stepped every scene with one dt, the smallest any of them needed, so a scene's ground truth moved
with its batch-mates, with ``batch_size`` and with ``workers`` (3.4 mm at 1 s for the column below).
"""

from __future__ import annotations

import numpy as np

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SolverConfig

COLUMN = ColumnScene(width=0.3, height=0.3, x0=0.1)
MATERIAL = MohrCoulomb(friction_angle=25.0)
# A batch-mate that needs a smaller time step: a strengthless material flows fast, and fast points lower the CFL
# limit dx / (c_p + |v|), so its dt shrinks during the run while the column's does not shrink as far.
FAST = (ColumnScene(width=0.2, height=0.35, x0=0.6), MohrCoulomb(friction_angle=0.0, cohesion=0.0))


def run(scenes, materials, **options) -> tuple[np.ndarray, MPMSolver]:
    solver = MPMSolver(scenes, materials, SolverConfig(frame_dt=0.01, num_frames=60, **options))
    return solver.run(), solver


def test_a_scene_batched_with_another_gives_the_same_trajectory_as_alone():
    alone, solo = run([COLUMN], [MATERIAL])
    batched, pair = run([COLUMN, FAST[0]], [MATERIAL, FAST[1]])
    n = len(COLUMN.positions())
    # The batch-mate really runs at another dt (else the test would show nothing).
    assert pair.scene_dt[1] < pair.scene_dt[0] and pair.scene_steps[1] > pair.scene_steps[0]
    assert pair.scene_dt[0] == solo.scene_dt[0] and pair.scene_steps[0] == solo.scene_steps[0]
    np.testing.assert_array_equal(batched[:, :n], alone)  # bit-identical
    # The batch-mate is the same as alone too.
    fast_alone, _ = run([FAST[0]], [FAST[1]])
    np.testing.assert_array_equal(batched[:, n:], fast_alone)
    # Its trajectory records its own time step.
    trajs = pair.trajectories(batched, ["a", "b"])
    assert trajs[0].scene["steps_per_frame"] == solo.scene_steps[0] < trajs[1].scene["steps_per_frame"]


def test_a_shared_time_step_reproduces_the_old_batch_dependence():
    """``scene_time_step="shared"`` (kept to regenerate data made before): the column moves with its batch-mate."""
    alone, _ = run([COLUMN], [MATERIAL], scene_time_step="shared")
    batched, pair = run([COLUMN, FAST[0]], [MATERIAL, FAST[1]], scene_time_step="shared")
    assert pair.scene_dt[0] == pair.scene_dt[1]
    n = len(COLUMN.positions())
    assert np.abs(batched[:, :n] - alone).max() > 1e-4  # measured: see the README's validation table
