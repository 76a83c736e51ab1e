"""Finding C8 at cpu scale, the compute-time table: what pretraining, fine-tuning and FiLM cost on this machine.

The paper's table (one A100) gives whole stages: pretraining 192.96 h over 780 epochs, fine-tuning 10 min and FiLM
2.65 h over 25 epochs each. Whole stages at cpu scale take hours (FiLM's 25 epochs on the friction sources are
57,000 steps), so each stage's cost is measured by its rate and multiplied out:

- each stage of ``experiment=findings_compute`` (its points' overrides, minus ``model.epochs``) trains twice here,
  ``--short`` and ``--long`` steps, in its own process; the difference of their training times without validation
  (``train_summary.json``: ``training_time_s - validation_time_s``) over the difference of steps is the cost of a
  step (start-up, the first compiled step and the closing validation cancel); one validation's cost is the median
  of the runs' ``validation_time_s / validations``;
- a stage's time = cost of a step x its steps + cost of a validation x its validations (one per
  ``val_check_interval`` and one at the end): the pretraining as shipped (27,500 steps of 8, the shipped model's
  card), each adaptation at the paper's 25 epochs (steps = 25 x its training samples / its batch);
- ``--repeats`` rounds in alternating stage order; each round's shares of the pretraining's time go to
  ``compute.json``, which ``benchmarks/findings.py collect C8 --from <out>`` takes.

Every stage trains at the same numerics (``scale.precision=auto``: this machine's speed mode), one torch thread;
the shipped model itself was pretrained in float32 over several sessions and machines, so its own wall time is not
comparable. Timings compare only within one run of this script, on an otherwise idle machine.

    python benchmarks/findings_compute.py                      # 3 rounds: 17 min on 1 thread (AVX-512 BF16 EPYC)
    python benchmarks/findings_compute.py --dry-run            # the commands only
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from findings_gate import study_points  # noqa: E402

from matgns.atomic import atomic_write  # noqa: E402
from matgns.runtime import cpu_name  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
STUDY = "findings_compute"
PRETRAIN_STEPS = 27_500  # the shipped model: step 27,500 of the long run (src/matgns/pretrained/gns_cpu_phi30.md)
EPOCHS = 25  # the paper's adaptation budget
STAGES = {"pretrain": "pretrain", "finetune": "finetune_l1_phi40_e25", "film": "film_e25"}  # stage -> point


def stage_overrides() -> dict[str, list[str]]:
    """stage -> the C8 preset's overrides of its point, without its epoch budget (set per timed run here)."""
    _, points = study_points(STUDY)
    return {stage: [o for o in points[point] if not o.startswith("model.epochs=")] for stage, point in STAGES.items()}


def timed_run(stage: str, overrides: list[str], steps: int, folder: Path, dry_run: bool) -> dict | None:
    """One training of ``steps`` steps (resumed if interrupted: the summary's times cover every fit)."""
    summary = folder / "train_summary.json"
    cmd = [sys.executable, "train.py", *overrides, f"model.max_steps={steps}", "model.epochs=null", "progress=false",
           "final_check_steps=0", "logger=csv", f"hydra.run.dir={folder}"]  # fmt: skip
    print(f"{time.strftime('%H:%M:%S')} {stage} {steps} steps: {' '.join(cmd[1:])}", flush=True)
    if dry_run:
        return None
    if not summary.is_file():
        subprocess.run(cmd, cwd=ROOT, check=True, env=os.environ | {"OMP_NUM_THREADS": "1"})
    record = json.loads(summary.read_text())
    if not record.get("training_time_covers_resumes"):
        raise RuntimeError(f"{summary}: its training time does not cover its fits (resumed from an older checkpoint)")
    return record


def stage_cost(short: dict, long: dict) -> dict:
    """Seconds per step (the long run minus the short one, validation left out) and per validation, and the
    facts of the stage's data (training samples, batch) from the runs' summaries."""

    def training(record: dict) -> float:
        return float(record["training_time_s"]) - float(record["validation_time_s"])

    steps = int(long["global_step"]) - int(short["global_step"])
    per_validation = statistics.median(float(r["validation_time_s"]) / int(r["validations"]) for r in (short, long))
    return {"seconds_per_step": (training(long) - training(short)) / steps, "seconds_per_validation": per_validation,
            "train_samples": int(long["train_samples"]), "batch": int(long["samples_seen"]) // int(long["global_step"]),
            "machine": (long.get("numerics") or {}).get("machine"), "precision": long.get("precision")}  # fmt: skip


def stage_time(stage: str, cost: dict, val_check_interval: int) -> dict:
    """The whole stage: the pretraining as shipped, an adaptation at the paper's 25 epochs."""
    steps = PRETRAIN_STEPS if stage == "pretrain" else math.ceil(EPOCHS * cost["train_samples"] / cost["batch"])
    validations = steps // val_check_interval + (steps % val_check_interval != 0)  # the grid's, and one at the end
    seconds = cost["seconds_per_step"] * steps + cost["seconds_per_validation"] * validations
    return {"steps": steps, "epochs": steps * cost["batch"] / cost["train_samples"], "validations": validations,
            "seconds": seconds}  # fmt: skip


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=3, help="rounds (>= 3 for the finding's verdict)")
    parser.add_argument("--short", type=int, default=200, help="steps of the short run of each stage")
    parser.add_argument("--long", type=int, default=600, help="steps of the long run of each stage")
    parser.add_argument("--val-check-interval", type=int, default=1000, help="the recipes' (scale.train)")
    parser.add_argument("--out", type=Path, default=ROOT / "outputs" / "compute")
    parser.add_argument("--dry-run", action="store_true", help="print the commands only")
    args = parser.parse_args()
    if not 0 < args.short < args.long:
        parser.error(f"--short {args.short} / --long {args.long}: want 0 < short < long")
    if args.repeats < 1:
        parser.error(f"--repeats {args.repeats}: want >= 1")
    overrides = stage_overrides()
    begin = time.perf_counter()
    rounds = []
    for k in range(args.repeats):
        order = list(STAGES) if k % 2 == 0 else list(reversed(STAGES))  # alternating: drift in load evens out
        costs = {}
        for stage in order:
            runs = [timed_run(stage, overrides[stage], n, args.out / f"round{k}" / f"{stage}_{n}", args.dry_run)
                    for n in (args.short, args.long)]  # fmt: skip
            if not args.dry_run:
                costs[stage] = stage_cost(*runs)
        if args.dry_run:
            continue
        stages = {s: costs[s] | stage_time(s, costs[s], args.val_check_interval) for s in STAGES}
        pre = stages["pretrain"]["seconds"]
        rounds.append({s: v | {"share_of_pretraining": v["seconds"] / pre} for s, v in stages.items()})
        print(f"round {k}: " + ", ".join(f"{s} {v['seconds'] / 60:.1f} min ({100 * v['share_of_pretraining']:.1f} "
                                         f"%)" for s, v in rounds[-1].items()), flush=True)  # fmt: skip
    if args.dry_run:
        return 0
    report = {"device": cpu_name(), "threads": 1, "short": args.short, "long": args.long,
              "pretrain_steps": PRETRAIN_STEPS, "epochs": EPOCHS, "val_check_interval": args.val_check_interval,
              "rounds": rounds, "wall_time_s": time.perf_counter() - begin}  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write(args.out / "compute.json", lambda p: p.write_text(json.dumps(report, indent=1) + "\n"))
    print(f"wrote {args.out / 'compute.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
