"""Regenerate the README's MPM figures: `python docs/make_figures.py` (about a minute on 2 CPU cores).

The trade-off plot comes from `python benchmarks/mpm_tradeoff.py --figure docs/figures/mpm_tradeoff.png`.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from matgns.mpm import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SolverConfig
from matgns.viz import snapshot_grid

HERE = Path(__file__).resolve().parent


def collapse_snapshots(out: Path, particles_per_cell: int) -> Path:
    """Aspect-ratio-1 columns (0.3 x 0.3 m at the left wall) for three friction angles and two cohesions."""
    materials = [
        MohrCoulomb(friction_angle=17.5),
        MohrCoulomb(friction_angle=30.0),
        MohrCoulomb(friction_angle=42.5),
        MohrCoulomb(friction_angle=0.0, cohesion=500.0),
        MohrCoulomb(friction_angle=0.0, cohesion=1250.0),
    ]
    scenes = [ColumnScene(width=0.3, height=0.3, particles_per_cell=particles_per_cell)] * len(materials)
    solver = MPMSolver(scenes, materials, SolverConfig())
    trajs = solver.trajectories(solver.run(progress=True), [f"m{k}" for k in range(len(materials))])
    return snapshot_grid(trajs, out, bounds=((0.0, 1.0), (0.0, 0.45)), times=(0.0, 0.5, 1.0, 2.0, 4.0))


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=str(HERE / "figures"))
    ap.add_argument("--particles-per-cell", type=int, default=4, help="4 = the paper's resolution")
    args = ap.parse_args()
    out = Path(args.out)
    print("wrote", collapse_snapshots(out / "mpm_collapse_snapshots.png", args.particles_per_cell))


if __name__ == "__main__":
    main()
