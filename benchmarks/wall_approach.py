"""How close the MPM lets material come to the walls, against the reach of the GNS's wall features.

The GNS sees a wall only through the distance features (distance / boundary_range, clipped at 1; the reference
scales by the connectivity radius R). Where the MPM stops arriving material further from a wall than that reach,
a model cannot tell a particle at rest against the wall from one in free flow. Prints, per dataset split, the
closest approach to the left wall of the material of each column that starts away from it (more than 2 R), and the
share of all particle-frames within R of that wall.

    python benchmarks/wall_approach.py data/pretrain_cpu_dt10ms_per_value100
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import h5py
import numpy as np


def approach(folder: Path, split: str) -> dict[str, float] | None:
    path = folder / f"{split}.h5"
    if not path.exists():
        return None
    meta = json.loads((folder / "metadata.json").read_text())
    radius, bounds = float(meta["default_connectivity_radius"]), np.asarray(meta["bounds"], dtype=np.float64)
    closest, within, total = [], 0, 0
    with h5py.File(path) as f:
        for name in f:
            x = np.asarray(f[name]["positions"], dtype=np.float64)[..., 0] - bounds[0, 0]  # [T, N] to the left wall
            total += x.size
            within += int((x < radius).sum())
            if x[0].min() > 2 * radius:  # the column starts away from the wall: where does arriving material stop?
                closest.append(float(x.min()))
    out = {"R": radius, "trajectories_arriving": len(closest), "share_within_R": within / max(total, 1)}
    if closest:
        q = np.quantile(closest, [0.0, 0.1, 0.5, 0.9])
        out |= {"closest_min": q[0], "closest_p10": q[1], "closest_median": q[2], "closest_p90": q[3]}
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dataset", type=Path, help="a dataset folder (metadata.json, train.h5, ...)")
    args = parser.parse_args()
    print("| split | R (m) | columns arriving at the left wall | closest approach min / p10 / median / p90 (m) | "
          "particle-frames within R |")
    print("|---|---:|---:|---|---:|")
    for split in ("train", "valid", "test"):
        a = approach(args.dataset, split)
        if a is None:
            continue
        closest = " / ".join(f"{a[k]:.4f}" for k in ("closest_min", "closest_p10", "closest_median", "closest_p90")) \
            if a["trajectories_arriving"] else "-"  # fmt: skip
        print(f"| {split} | {a['R']:.4f} | {a['trajectories_arriving']} | {closest} | {a['share_within_R']:.2%} |")


if __name__ == "__main__":
    main()
