"""Flow into a wall (issue 23): the run-up, the deposit and the impact converge as the cell halves.

The scene is pretraining test column traj_00000 of the cpu preset (0.2875 x 0.1625 m at x0 = 0.0875 m, phi 30 deg,
c 0.1 kPa, 1 s): it collapses towards the left wall and hits it at ~1 m/s. Before the fix (points next to a side
wall kept their FLIP normal velocity: ``wall_normal_transfer="flip"``) the material climbed the wall, 0.13 / 0.30 /
0.50 m at cells 0.025 / 0.0125 / 0.00625 m, with upward accelerations of 13 / 22 / 27 g; every assertion below fails
there. The numbers quoted are from ``python benchmarks/wall_impact.py --cross-checks``
(docs/results/wall_impact/table.md).
"""

from __future__ import annotations

import sys
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[2]))
from benchmarks.wall_impact import SCENE, WallImpact, run_case  # noqa: E402

pytestmark = pytest.mark.slow
CELLS = (0.025, 0.0125, 0.00625)


@pytest.fixture(scope="module")
def refinement() -> dict[float, WallImpact]:
    """The default solver at the three cells, 2 x 2 points per cell (~50 s here)."""
    return {cell: run_case(cell, 2)[0] for cell in CELLS}


def test_run_up_and_deposit_converge_as_the_cell_halves(refinement):
    fine, finer = refinement[0.0125], refinement[0.00625]
    # The bar: the run-up height at t = 1 s within 15 % between 0.0125 and 0.00625 m (measured 0.077 and
    # 0.073 m, 4.6 %; before the fix 0.265 and 0.501 m).
    assert finer.final_height == pytest.approx(fine.final_height, rel=0.15)
    # The highest run-up over the run, at every cell within 15 % of the finest (measured 0.097 / 0.094 / 0.093 m).
    for cell in CELLS:
        assert refinement[cell].peak_height == pytest.approx(finer.peak_height, rel=0.15), cell
    # The deposit: its length at t = 1 s within 10 % between the two finer cells (measured 0.518 and 0.537 m, 3.6 %;
    # the coarse cell's 0.481 m is 10 % shorter, the usual first-order convergence of runout with the cell).
    assert finer.final_runout == pytest.approx(fine.final_runout, rel=0.10)


def test_no_material_ends_above_what_the_impact_allows(refinement):
    """The column hits the wall at ~1 m/s, which lifts material v^2 / 2g ~ 5 cm above where it strikes; nothing
    may end above the column's own top (H0 = 0.1625 m), and near the wall nothing rises above 0.17 m at any time."""
    for cell, r in refinement.items():
        assert r.points_above_h0 == 0, cell
        # Measured 0.097 / 0.094 / 0.093 m (before: 0.130 / 0.304 m, and 0.501 m at 1 s on the finest cell).
        assert r.peak_height < 0.17, (cell, r.peak_height)
        assert r.final_height < SCENE["height"], (cell, r.final_height)


def test_impact_acceleration_stays_bounded_as_the_grid_refines(refinement):
    """The largest upward frame-to-frame acceleration of any point: bounded, and not growing with refinement."""
    acc = [refinement[cell].max_up_acc_g for cell in CELLS]
    # Measured 11.0 / 5.2 / 3.9 g (before: 13 / 22 / 27 g, growing).
    assert max(acc) < 12.0, acc
    assert acc[2] <= acc[1] * 1.25 and acc[1] <= acc[0] * 1.25, acc


@pytest.mark.parametrize(
    "ppc, options",
    [pytest.param(4, {}, id="4-points-per-cell"), pytest.param(2, {"wall_contact": "bilateral"}, id="bilateral")],
)
def test_cross_checks_agree_at_cell_0_0125(refinement, ppc, options):
    """Bilateral walls (no climbing before the fix either) and 4 x 4 points per cell give the same run-up."""
    other, _ = run_case(0.0125, ppc, **options)
    # Run-up at 1 s within 20 % of the default (measured: see docs/results/wall_impact/table.md).
    assert other.final_height == pytest.approx(refinement[0.0125].final_height, rel=0.20)
    assert other.points_above_h0 == 0
