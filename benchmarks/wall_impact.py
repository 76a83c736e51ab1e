"""Flow into a wall: how high material climbs the left wall, and how hard it is thrown, as the grid refines.

The scene is pretraining test column traj_00000 of the cpu preset (0.2875 x 0.1625 m at x0 = 0.0875 m, phi 30 deg,
c 0.1 kPa): it collapses towards the left wall and into it at ~1 m/s. Per grid (cell size, points per cell side)
and wall option, prints the closest approach to the left wall, the highest material near it (x < 5 cm) over the run
and at t = 1 s, the number of points that end above the column's initial height, and the largest upward
acceleration between frames (in g). Issue 23 is the story; ``tests/mpm/test_wall_impact.py`` asserts its bounds.

    python benchmarks/wall_impact.py                       # the default wall, cells 0.025 / 0.0125 / 0.00625 m
    python benchmarks/wall_impact.py --cross-checks        # plus bilateral walls and 4 points per cell
    python benchmarks/wall_impact.py --json docs/results/wall_impact/table.json
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SolverConfig
from matgns.runtime import cpu_name

SCENE = dict(width=0.2875, height=0.1625, x0=0.0875)
MATERIAL = MohrCoulomb(friction_angle=30.0, cohesion=100.0)
NEAR_WALL = 0.05  # m: "near the wall"
G = 9.81


@dataclass
class WallImpact:
    cell: float
    ppc: int
    option: str
    closest_mm: float
    peak_height: float
    peak_frame: int
    final_height: float
    points_above_h0: int
    final_runout: float
    max_up_acc_g: float
    seconds: float


def run_case(cell: float, ppc: int, option: str = "default", frames: int = 100, frame_dt: float = 0.01,
             **solver: object) -> tuple[WallImpact, np.ndarray]:
    """One run of the scene; ``solver`` overrides SolverConfig fields (wall_contact, wall_friction, ...)."""
    scene = ColumnScene(cell_size=cell, particles_per_cell=ppc, **SCENE)
    config = SolverConfig(cell_size=cell, frame_dt=frame_dt, num_frames=frames, **solver)
    start = time.perf_counter()
    x = MPMSolver([scene], [MATERIAL], config).run().astype(np.float64)
    seconds = time.perf_counter() - start
    return summarise(x, cell, ppc, option, frame_dt, seconds), x


def summarise(x: np.ndarray, cell: float, ppc: int, option: str, frame_dt: float, seconds: float) -> WallImpact:
    near = x[..., 0] < NEAR_WALL
    heights = np.where(near, x[..., 1], 0.0).max(axis=1)  # [T + 1]
    acc = (x[2:, :, 1] - 2 * x[1:-1, :, 1] + x[:-2, :, 1]) / frame_dt**2
    return WallImpact(
        cell=cell, ppc=ppc, option=option,
        closest_mm=1000 * float(x[..., 0].min()),
        peak_height=float(heights.max()), peak_frame=int(heights.argmax()), final_height=float(heights[-1]),
        points_above_h0=int((x[-1, :, 1] > SCENE["height"]).sum()),
        final_runout=float(x[-1, :, 0].max() - x[-1, :, 0].min()),
        max_up_acc_g=float(acc.max() / G), seconds=seconds,
    )  # fmt: skip


CASES = {
    "default": [(0.025, 2, {}), (0.0125, 2, {}), (0.00625, 2, {})],
    "cross": [(0.025, 4, {}), (0.0125, 4, {}), (0.025, 2, {"wall_contact": "bilateral"}),
              (0.0125, 2, {"wall_contact": "bilateral"}), (0.00625, 2, {"wall_contact": "bilateral"}),
              (0.0125, 2, {"wall_friction": 0.0})],
}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cross-checks", action="store_true", help="also bilateral walls, 4 points per cell, mu=0")
    parser.add_argument("--json", type=Path, help="write the rows here")
    args = parser.parse_args()
    cases = CASES["default"] + (CASES["cross"] if args.cross_checks else [])
    rows = []
    print(f"CPU: {cpu_name()}")
    print("| cell (m) | points per cell | option | closest approach (mm) | highest near the wall (m, frame) | "
          "at t = 1 s (m) | points above H0 at 1 s | runout at 1 s (m) | largest upward acceleration (g) | run (s) |")
    print("|---|---:|---|---:|---|---:|---:|---:|---:|---:|")
    for cell, ppc, options in cases:
        label = ",".join(f"{k}={v}" for k, v in options.items()) or "default"
        r, _ = run_case(cell, ppc, label, **options)
        rows.append(asdict(r))
        print(f"| {r.cell} | {r.ppc} | {r.option} | {r.closest_mm:.1f} | {r.peak_height:.3f} ({r.peak_frame}) | "
              f"{r.final_height:.3f} | {r.points_above_h0} | {r.final_runout:.3f} | {r.max_up_acc_g:.1f} | "
              f"{r.seconds:.0f} |", flush=True)  # fmt: skip
    if args.json:
        args.json.parent.mkdir(parents=True, exist_ok=True)
        args.json.write_text(json.dumps({"cpu": cpu_name(), "scene": SCENE, "rows": rows}, indent=1) + "\n")


if __name__ == "__main__":
    main()
