"""The findings' gate first (issue 25): does adaptation help at all at cpu scale?

Runs only the study points that the gate of finding C1 and its control need, read from the studies' own grids so
that the overrides are the grid's, into the folders the full studies use. A later ``python train.py -m
experiment=findings_layers`` (or ``findings_friction``) then finds them finished: a finished point resumes at its
last step and only validates.

- full fine-tuning of the first 10 blocks of the shipped model at 20, 35 and 40 deg, seeds 42, 43, 44
  (``experiment=findings_layers``, points ``finetune_l10_phi{m}_s{seed}``);
- the continued-training control: the shipped model trained as long again on its own 30 deg data, every weight
  trainable (``experiment=findings_friction``, points ``continued_s{seed}``).

A point whose ``train_summary.json`` exists is skipped, so rerunning after an interruption runs only the rest.
Then ``python analyze.py analysis=findings_layers "material=[20,35,40]"`` analyses every point trained so far (a
point not trained yet is left out), and ``python benchmarks/findings.py collect C1 --from <that run> --study
outputs/studies/findings_layers_cpu --study outputs/studies/findings_friction_cpu``. Points trained after that
analysis can be analysed alone into a subfolder (the same test columns), e.g. the first block:
``python analyze.py analysis=findings_layers "material=[20,35,40]" "~analysis.methods"
"+analysis.methods={pretrained: shipped}" "~analysis.study_methods"
"+analysis.study_methods={first 1: 'finetune_l1_{prefix}{m}_s{seed}'}"``, collected with ``--from <run>=first_block``.

    python benchmarks/findings_gate.py            # --dry-run: print the commands; extra train.py overrides after --
    python benchmarks/findings_gate.py --point 'findings_layers:finetune_l1_phi*_s{seed}'   # C1's first block next
"""

from __future__ import annotations

import argparse
import fnmatch
import subprocess
import sys
import time
from pathlib import Path

from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from matgns.workflows.sweeps import expand_points

ROOT = Path(__file__).resolve().parents[1]
# (study preset, point-name pattern) of the gate's trainings, in the order they run (seed by seed, so that an
# interrupted campaign has whole seeds)
GATE_POINTS = (("findings_layers", "finetune_l10_phi*_s{seed}"), ("findings_friction", "continued_s{seed}"))
SEEDS = (42, 43, 44)


def study_points(experiment: str, overrides: list[str] | None = None) -> tuple[Path, dict[str, list[str]]]:
    """(study folder, {point name: overrides}) of a study preset, as its sweeper would expand them."""
    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        cfg = compose("train", overrides=[f"experiment={experiment}", *(overrides or [])], return_hydra_config=True)
    points = OmegaConf.to_container(cfg.hydra.sweeper.points, resolve=True)
    return Path(cfg.hydra.sweep.dir), expand_points(points)


def plan(overrides: list[str] | None = None, selection: tuple[tuple[str, str], ...] = GATE_POINTS,
         ) -> list[tuple[Path, list[str]]]:  # fmt: skip
    """The gate's trainings: (run folder, ``experiment=<study>`` and the point's overrides), in order: the study
    preset's own settings (``final_check_required=false``, ``optimized_metric``) apply as in the study."""
    studies = {name: study_points(name, overrides) for name, _ in selection}
    out = []
    for seed in SEEDS:
        for name, pattern in selection:
            if "{seed}" not in pattern and seed != SEEDS[0]:
                continue  # a pattern without a seed (e.g. a learning-rate grid's points): its points once
            folder, points = studies[name]
            chosen = [p for p in points if fnmatch.fnmatchcase(p, pattern.format(seed=seed))]
            if not chosen:
                raise ValueError(f"experiment={name} has no point matching {pattern.format(seed=seed)!r}")
            out += [(folder / p, [f"experiment={name}", *points[p]]) for p in chosen]
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--dry-run", action="store_true", help="print the commands only")
    parser.add_argument("--point", action="append", default=[], metavar="STUDY:PATTERN",
                        help="other points instead of the gate's, e.g. 'findings_layers:finetune_l1_phi*_s{seed}' "
                             "(the first block, once the gate is open); {seed} runs over 42, 43, 44; a pattern "
                             "without it runs its points once, e.g. 'findings_lr:budget_*'")  # fmt: skip
    parser.add_argument("overrides", nargs="*", help="extra train.py overrides, applied to every point")
    args = parser.parse_args()
    selection = []
    for item in args.point:
        study, sep, pattern = item.partition(":")
        if not sep or not study or not pattern:
            parser.error(f"--point {item!r}: want STUDY:PATTERN")
        selection.append((study, pattern))
    runs = plan(args.overrides, tuple(selection) or GATE_POINTS)
    for i, (folder, point) in enumerate(runs, 1):
        cmd = [sys.executable, "train.py", *point, "progress=false", f"hydra.run.dir={folder}", *args.overrides]
        if (folder / "train_summary.json").is_file():
            print(f"[{i}/{len(runs)}] {folder.name}: finished, skipped", flush=True)
            continue
        print(f"[{i}/{len(runs)}] {folder.name}: {time.strftime('%H:%M:%S')} {' '.join(cmd[1:])}", flush=True)
        if not args.dry_run:
            subprocess.run(cmd, cwd=ROOT, check=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
