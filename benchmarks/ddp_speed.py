"""Real training on this machine's cores: one process (all torch threads) against ``trainer=ddp_cpu`` (2 gloo
processes, Lightning gives each ``cpus // 2`` threads), same global batch, same steps, measured through
``train.py`` itself so Lightning, data loading and logging are in the time.

    python benchmarks/ddp_speed.py                          # data=cohesion, 150 - 10 steps of 8, 2 rounds: ~10 min
    python benchmarks/ddp_speed.py --data pretrain --steps 300 --rounds 3 --out docs/results/ddp_speed

A first run of 1 step generates the dataset if it is missing (not timed). Every round runs both set-ups, in
alternating order, so a drifting shared machine spreads over both. The time per step is the difference of
``trainer.fit``'s wall time (``train_summary.json``: ``wall_time_s``) between a run of ``--steps`` and one of
``--short`` steps, over the step difference: start-up, the first steps and the validation every fit ends with
(2-step rollouts here) cancel. The table gives the medians and every round's ratio.
That both set-ups compute the same training is tested in ``tests/test_ddp.py`` (losses to 1e-6 relative).
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from matgns.atomic import atomic_write
from matgns.runtime import cpu_name

ROOT = Path(__file__).resolve().parents[1]
SETUPS = ("one process", "ddp_cpu (2 processes)")


def train_overrides(data: str, steps: int, batch: int, setup: str, run_dir: Path) -> list[str]:
    """``train.py`` overrides of one timed run: only the validation every fit ends with (2-step rollouts), no
    final check, so the time is mostly the training steps."""
    common = [f"data={data}", f"scale.train.max_steps={steps}", "scale.train.val_check_interval=1000000",
              "scale.train.rollout_steps=2", "final_check_steps=0", "logger=csv", "progress=false",
              "optimized_metric=null", f"hydra.run.dir={run_dir}"]  # fmt: skip
    if setup == SETUPS[0]:
        return [*common, f"scale.train.batch_size={batch}"]
    return [*common, "trainer=ddp_cpu", f"scale.train.batch_size={batch // 2}"]


def timed_run(overrides: list[str], run_dir: Path) -> dict:
    """Run ``train.py`` and return its steps and wall time; a failure stops the benchmark with its log tail."""
    env = {k: v for k, v in os.environ.items() if k != "OMP_NUM_THREADS"}  # Lightning's thread split applies
    done = subprocess.run([sys.executable, str(ROOT / "train.py"), *overrides], cwd=ROOT, env=env,
                          capture_output=True, text=True, check=False)  # fmt: skip
    if done.returncode:
        raise SystemExit(f"train.py {' '.join(overrides)} failed (exit {done.returncode}):\n{done.stderr[-3000:]}")
    summary = json.loads((run_dir / "train_summary.json").read_text())
    steps = int(summary["global_step"])
    return {"steps": steps, "wall_s": float(summary["wall_time_s"])}


def per_step(args, setup: str, run_dir: Path) -> dict:
    """Seconds per training step of ``setup``: wall time of the ``--steps`` run minus that of the ``--short`` run,
    over the difference of the steps they ran."""
    short = timed_run(train_overrides(args.data, args.short, args.batch, setup, run_dir / "short"), run_dir / "short")
    long = timed_run(train_overrides(args.data, args.steps, args.batch, setup, run_dir / "long"), run_dir / "long")
    seconds = (long["wall_s"] - short["wall_s"]) / (long["steps"] - short["steps"])
    return {"short": short, "long": long, "s_per_step": seconds}


def table(rows: list[dict], batch: int) -> list[str]:
    """Markdown: median s per step and samples/s per set-up, and the speed-up of ddp_cpu in every round."""
    one = [r[SETUPS[0]]["s_per_step"] for r in rows]
    ddp = [r[SETUPS[1]]["s_per_step"] for r in rows]
    cpus = os.cpu_count() or 1
    med_one, med_ddp = float(np.median(one)), float(np.median(ddp))
    return ["| set-up | threads per process | s per step (median) | samples/s | speed-up | per round |",
            "|---|---:|---:|---:|---:|---|",
            f"| {SETUPS[0]} | {cpus} | {med_one:.3f} | {batch / med_one:.1f} | 1.00x | "
            + ", ".join(f"{t:.3f} s" for t in one) + " |",
            f"| {SETUPS[1]} | {max(1, cpus // 2)} | {med_ddp:.3f} | {batch / med_ddp:.1f} | {med_one / med_ddp:.2f}x | "
            + ", ".join(f"{a / b:.2f}x" for a, b in zip(one, ddp)) + " |"]  # fmt: skip


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--data", default="cohesion", help="data preset (conf/data), generated first if missing")
    ap.add_argument("--steps", type=int, default=150, help="training steps of the long run")
    ap.add_argument("--short", type=int, default=10, help="training steps of the short run (subtracted)")
    ap.add_argument("--batch", type=int, default=8, help="global batch (even: half per DDP rank)")
    ap.add_argument("--rounds", type=int, default=2)
    ap.add_argument("--out", default="outputs/benchmarks/ddp_speed")
    args = ap.parse_args()
    if args.batch < 2 or args.batch % 2:
        ap.error(f"--batch={args.batch}: must be an even number >= 2 (each of the 2 DDP ranks takes half)")
    if not 1 <= args.short < args.steps or args.rounds < 1:
        ap.error(f"--short={args.short}, --steps={args.steps}, --rounds={args.rounds}: need 1 <= short < steps, "
                 "rounds >= 1")  # fmt: skip
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="ddp_speed_") as tmp:
        warm = Path(tmp) / "warmup"  # generates the dataset if missing; not timed
        timed_run(train_overrides(args.data, 1, args.batch, SETUPS[0], warm), warm)
        rows = []
        for k in range(args.rounds):
            row = {}
            for setup in SETUPS if k % 2 == 0 else SETUPS[::-1]:
                run_dir = Path(tmp) / f"round{k}_{SETUPS.index(setup)}"
                row[setup] = per_step(args, setup, run_dir)
                print(f"round {k + 1}/{args.rounds} {setup}: {row[setup]['s_per_step']:.3f} s per step", flush=True)
            rows.append(row)
    cpu = cpu_name()
    lines = [f"`python benchmarks/ddp_speed.py --data {args.data} --steps {args.steps} --short {args.short} "
             f"--batch {args.batch} --rounds {args.rounds}` on {cpu}, {os.cpu_count()} CPUs", "",
             *table(rows, args.batch)]  # fmt: skip
    print("\n".join(lines))
    record = {"args": vars(args), "cpu": cpu, "cpus": os.cpu_count(), "rounds": rows}
    atomic_write(out / "ddp_speed.md", lambda p: p.write_text("\n".join(lines) + "\n"))
    atomic_write(out / "ddp_speed.json", lambda p: p.write_text(json.dumps(record, indent=2)))


if __name__ == "__main__":
    main()
