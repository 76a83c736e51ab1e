"""Finding C6's inversion grid (issue 25): can Bayesian optimisation through the FiLM surrogate recover cohesion?

The first round inverted one target (the 1,125 Pa test column) with one BO seed, from the same deterministic solver
and scene that made the training data (an inverse crime), and its best MPM result was a random start. Here every
run is ``python invert.py ... methods=[bo]`` with ``bo.seeds=5`` (the estimate: the median of the points the five
GPs chose, apart from their random initial designs) over one prior, ``PRIOR`` (the paper's [500, 1375] Pa would
put the extrapolated 1,375 Pa target on its bound and 375 Pa outside it), and

- targets (``TARGETS``): the first test column at 1,125 Pa (interpolated), 375 and 1,375 Pa (extrapolated), the
  1,125 Pa column as a noisy measurement (2 mm Gaussian noise on every particle, about a sixth of the particle
  spacing), and the same scene simulated at another MPM time step (``mpm.courant=0.25``, half the default: a
  target the forward model did not make; its dataset is generated first);
- forward models: the C5 FiLM model (``findings_cohesion`` point ``film_s42``; the primary objective also
  through ``film_s43`` and ``film_s44``) and our MPM (the reference without surrogate error, clean targets only);
- objectives: ``max_paired_distance`` (MPED as the paper must have computed it: 0 at agreement, so its 5.8e-5 at
  the optimum is possible), ``mean_distance``, and the literal all-pairs ``mped`` (clean targets only).

A run whose ``inverse.json`` exists is skipped, so rerunning after an interruption runs only the rest;
``--part K/N`` takes every N-th run from the K-th, so that two processes share the grid. Then
``python benchmarks/findings.py collect C6 --from outputs/inversions/<run>=<run>`` for each run (``--collect``
prints those commands) and ``python benchmarks/findings.py readme``.

    python benchmarks/findings_inversion.py --dry-run
    python benchmarks/findings_inversion.py --part 1/2 & python benchmarks/findings_inversion.py --part 2/2
"""

from __future__ import annotations

import argparse
import functools
import subprocess
import sys
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
OUT = Path("outputs/inversions")
FILM = "outputs/studies/findings_cohesion_cpu/film_s{seed}"
PRIOR = (250.0, 1500.0)  # Pa: both extrapolated targets inside, and the sources (500..1250 Pa)
NOISE_STD = 0.002  # m
COURANT = 0.25  # the other MPM time step of the courant target (the default is 0.5)
COURANT_DATASET = Path(f"data/cohesion_cpu_courant{COURANT:g}")
PRIMARY = "max_paired_distance"
OBJECTIVES = (PRIMARY, "mean_distance", "mped")
# target -> (cohesion in Pa, clean: a trajectory of the dataset itself; extra invert.py overrides)
TARGETS: dict[str, tuple[float, bool, list[str]]] = {
    "c1125": (1125.0, True, []),
    "c375": (375.0, True, []),
    "c1375": (1375.0, True, []),
    "c1125_noise2mm": (1125.0, False, [f"target_noise_std={NOISE_STD}"]),
    "c1125_courant0.25": (1125.0, False, ["target_file=@courant"]),
}


@functools.cache
def courant_target_index(material: float) -> int:
    """The index in the courant dataset's test split of its first trajectory at ``material`` (invert.py's
    ``target_index`` counts every trajectory of a ``target_file``; the dataset keeps the plan's order)."""
    from matgns.data.store import TrajectoryStore

    with TrajectoryStore(COURANT_DATASET / "test.h5") as store:
        for i in range(len(store)):
            if abs(float(store.read(i, verify=False).material["cohesion"]) - material) < 1e-6:
                return i
    raise ValueError(f"{COURANT_DATASET}/test.h5 has no trajectory at cohesion {material:g} Pa")


def plan() -> list[tuple[str, list[str]]]:
    """(run name, invert.py overrides) of the whole grid, in the order of what the verdict needs: the primary
    objective at every target (FiLM, then the MPM), the other FiLM seeds, then the other objectives."""
    common = ["data=cohesion", "methods=[bo]", "bo.seeds=5", "landscape_points=0", "progress=false",
              f"prior=[{PRIOR[0]:g},{PRIOR[1]:g}]"]  # fmt: skip
    primary, repeats, others = [], [], []
    for objective in OBJECTIVES:
        for target, (value, clean, extra) in TARGETS.items():
            if objective == "mped" and not clean:
                continue  # the literal MPED is ill-posed already on a clean target (the first round)
            own = [f"material={value:g}", f"objective={objective}", *extra]
            runs = primary if objective == PRIMARY else others
            runs.append((f"gns_s42_{objective}_{target}", [f"ckpt_path={FILM.format(seed=42)}", *own]))
            if clean:
                runs.append((f"mpm_{objective}_{target}", ["forward=mpm", *own]))
            if objective == PRIMARY and target == "c1125":  # the FiLM model's own seed, on one target
                repeats += [(f"gns_s{seed}_{objective}_{target}", [f"ckpt_path={FILM.format(seed=seed)}", *own])
                            for seed in (43, 44)]  # fmt: skip
    return [(name, [*common, *overrides, f"hydra.run.dir={OUT / name}"]) for name, overrides in
            primary + repeats + others]  # fmt: skip


def _resolve(overrides: list[str]) -> list[str]:
    if not any(o == "target_file=@courant" for o in overrides):
        return overrides
    value = float(next(o for o in overrides if o.startswith("material=")).split("=", 1)[1])
    return [f"target_file={COURANT_DATASET / 'test.h5'}" if o == "target_file=@courant" else o for o in overrides] + \
        [f"target_index={courant_target_index(value)}"]  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--dry-run", action="store_true", help="print the commands only")
    parser.add_argument("--part", default="1/1", metavar="K/N", help="every N-th run from the K-th (default 1/1)")
    parser.add_argument("--collect", action="store_true", help="print the findings.py collect command of the runs done")
    args = parser.parse_args()
    try:
        k, n = (int(v) for v in args.part.split("/"))
    except ValueError:
        parser.error(f"--part {args.part!r}: want K/N, e.g. 1/2")
    if not 1 <= k <= n:
        parser.error(f"--part {args.part!r}: want 1 <= K <= N")
    runs = plan()[k - 1 :: n]
    if args.collect:
        done = [name for name, _ in plan() if (ROOT / OUT / name / "inverse.json").is_file()]
        print("python benchmarks/findings.py collect C6 " + " ".join(f"--from {OUT / d}={d}" for d in done))
        return 0
    if not args.dry_run and not (ROOT / COURANT_DATASET / "test.h5").is_file():
        cmd = [sys.executable, "generate.py", "data=cohesion", f"mpm.courant={COURANT:g}",
               f"dataset_dir={COURANT_DATASET}"]  # fmt: skip
        print("generating the courant target's dataset:", " ".join(cmd[1:]), flush=True)
        subprocess.run(cmd, cwd=ROOT, check=True)
    for i, (name, overrides) in enumerate(runs, 1):
        done = (ROOT / OUT / name / "inverse.json").is_file()
        print(f"[{i}/{len(runs)}] {name}: {'done, skipped' if done else time.strftime('%H:%M:%S')}", flush=True)
        if done:
            continue
        cmd = [sys.executable, "invert.py", *(overrides if args.dry_run else _resolve(overrides))]
        if args.dry_run:
            print("  " + " ".join(cmd[1:]))
            continue
        proc = subprocess.run(cmd, cwd=ROOT)
        if proc.returncode != 0:
            print(f"{name}: invert.py exited {proc.returncode}", file=sys.stderr)
            return proc.returncode
    return 0


if __name__ == "__main__":
    sys.exit(main())
