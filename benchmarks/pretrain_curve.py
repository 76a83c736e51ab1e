"""The pretraining's accuracy against training samples (issue 24): evaluate checkpoints of one run on the bar's
splits, then plot the bar's numbers against samples on a log axis. The curve is the speed-accuracy trade of
pretraining: what 3x or 10x the samples buy, and so what a GPU would.

  python benchmarks/pretrain_curve.py evaluate ~/runs/pretrain_long/snapshots/*.ckpt   # the 12 test columns and
                                                                                        # the 5 held-out shapes
  python benchmarks/pretrain_curve.py evaluate CKPT --split valid --out DIR             # e.g. choosing a lever
  python benchmarks/pretrain_curve.py plot                                              # curve.png, curve.md
  python benchmarks/pretrain_curve.py levers --collect ema=~/runs/levers/ema --eval ~/runs/levers/eval
  python benchmarks/pretrain_curve.py levers                                            # the lever table
  python benchmarks/pretrain_curve.py keep SNAPSHOT                                     # commit a point's weights
  python benchmarks/pretrain_curve.py validations ~/runs/pretrain_long                  # its validations, committed

Each point is one `python evaluate.py` run (no wall projection), kept as its metrics.json summary under
docs/results/pretrain_study/curve/ (or --out), named by the checkpoint's training step; samples = step x the
run's graphs per step (--batch-size, 8 for the long run). Rerunning skips points already evaluated.
"""

from __future__ import annotations

import argparse
import json
import math
import statistics
import subprocess
import sys
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
OUT = ROOT / "docs" / "results" / "pretrain_study" / "curve"
RUNS = ROOT / "outputs" / "pretrain_curve"  # the evaluate.py run folders (git-ignored)
SHIPPED_SAMPLES = 88_000  # the shipped model: 11,000 steps of 8
# name -> (data preset, split, extra overrides). valid_strat: 8 validation columns with x0 stratified (4 of 8 within
# 0.14 m of the left wall, where the shipped model's test failures are), in their own dataset folder so the
# training's dataset plan stays as it is (`python generate.py data=pretrain data.name=pretrain_strat
# "+data.splits.valid.stratify=[x0]"`)
SPLITS = {"test": ("pretrain", "test", []), "shapes": ("pretrain_shapes", "test", []),
          "valid": ("pretrain", "valid", []),
          "valid_strat": ("pretrain", "valid", ["data.name=pretrain_strat", "+data.splits.valid.stratify=[x0]"])}
# The bar (issue 24 "Done when"), read from evaluate.py's summary: (key, label, target, lower is better)
BAR = [("deposit_length_error_median", "deposit-length error, median", 0.05),
       ("deposit_length_error_worst", "deposit-length error, worst", 0.10),
       ("deposit_height_error_median", "deposit-height error, median", 0.05)]  # fmt: skip


def checkpoint_step(path: Path) -> int:
    import torch

    return int(torch.load(path, map_location="cpu", weights_only=True)["global_step"])


def evaluate(ckpt: Path, split: str, out: Path, batch_size: int, label: str | None = None,
             step_offset: int = 0) -> Path:  # fmt: skip
    """One point: ``evaluate.py`` on ``split`` (test, shapes or valid), its summary and provenance in a JSON.
    ``step_offset``: the steps its weights had before a warm start (whose own steps count from 0)."""
    step = checkpoint_step(ckpt) + step_offset
    name = f"{label or 'step'}_{step:06d}_{split}.json"
    target = out / name
    if target.is_file():
        print(f"{target} exists: skipped")
        return target
    preset, which, extra = SPLITS[split]
    run_dir = RUNS / name.removesuffix(".json")  # rollouts and GIFs stay out of the committed results
    command = [sys.executable, "evaluate.py", f"ckpt_path='{ckpt}'",  # quoted: snapshot names hold '='
               f"data={preset}", f"split={which}",
               *extra, "render_count=0", "wall_projection=false", f"hydra.run.dir={run_dir}", "wandb.enabled=false"]
    print("$", " ".join(command), flush=True)
    subprocess.run(command, cwd=ROOT, check=True)
    report = json.loads((run_dir / "metrics.json").read_text())
    from matgns.lit.checkpoints import file_sha256

    record = {"checkpoint": str(ckpt), "sha256": file_sha256(ckpt), "step": step, "step_offset": step_offset,
              "samples": step * batch_size,
              "split": split, "command": " ".join(command[1:]), "summary": report["summary"],
              "trajectories": report.get("trajectories")}  # fmt: skip
    out.mkdir(parents=True, exist_ok=True)
    target.write_text(json.dumps(record, indent=1, default=float) + "\n")
    return target


def points(out: Path, label: str = "step") -> dict[str, list[dict[str, Any]]]:
    found: dict[str, list[dict[str, Any]]] = {}
    for path in sorted(out.glob(f"{label}_*.json")):
        record = json.loads(path.read_text())
        found.setdefault(record["split"], []).append(record)
    return {k: sorted(v, key=lambda r: r["samples"]) for k, v in found.items()}


def _value(summary: dict, key: str) -> float:
    value = summary.get(key)
    return float("nan") if value is None else float(value)


def _inside(record: dict[str, Any]) -> int:
    """How many of the point's rollouts ran their full length inside the box."""
    rollouts = record["trajectories"] or []
    return int(sum(float(t.get("in_box", 0.0)) * float(t.get("full_length", 0.0)) for t in rollouts))


def _reached(record: dict[str, Any]) -> list[float]:
    """The deposit-length errors of the point's rollouts that reached the end (a stopped rollout has none)."""
    return [float(t["deposit_length_error"]) for t in record["trajectories"] or []
            if t.get("deposit_length_error") is not None and math.isfinite(float(t["deposit_length_error"]))]


def _reached_deposit(record: dict[str, Any]) -> str:
    """The median deposit-length error over the point's rollouts that reached the end, and how many did."""
    reached = _reached(record)
    return f"{100 * statistics.median(reached):.1f} % ({len(reached)})" if reached else "- (0)"


def table(found: dict[str, list[dict[str, Any]]]) -> str:
    head = ["split", "step", "samples", "x 88K", "in the box, full length", "rollout MSE (m^2)", "frozen / GNS",
            "constant velocity / GNS", *[label for _, label, _ in BAR],
            "deposit-length error, median of those that reached the end (n)"]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    for split, records in found.items():
        for r in records:
            s = r["summary"]
            inside = _inside(r)
            cells = [split, f"{r['step']:,}", f"{r['samples']:,}", f"{r['samples'] / SHIPPED_SAMPLES:.2g}",
                     f"{inside:.0f} of {len(r['trajectories'] or [])}", f"{_value(s, 'rollout_mse'):.3g}",
                     f"{_value(s, 'frozen_mse_over_gns'):.3g}", f"{_value(s, 'constant_velocity_mse_over_gns'):.3g}"]
            cells += [f"{100 * _value(s, key):.1f} %" for key, _, _ in BAR]
            cells.append(_reached_deposit(r))
            lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def power_law(samples: list[float], values: list[float], draws: int = 2000, seed: int = 0) -> dict[str, Any]:
    """Least-squares fit of log10 value = a + b log10 samples, with a bootstrap over the points (resampled with
    replacement; draws with fewer than 2 distinct sample counts are redrawn) for the spread of b."""
    import numpy as np

    x, y = np.log10(np.asarray(samples, float)), np.log10(np.asarray(values, float))
    if len(x) < 3 or len(set(x.tolist())) < 2:
        raise ValueError(f"a power law needs >= 3 points at 2 or more sample counts, got {len(x)}")
    b, a = np.polyfit(x, y, 1)
    rng = np.random.default_rng(seed)
    fits = []
    while len(fits) < draws:
        i = rng.integers(0, len(x), len(x))
        if len(set(x[i].tolist())) >= 2:
            fits.append(np.polyfit(x[i], y[i], 1))
    fits = np.asarray(fits)
    return {"a": float(a), "b": float(b), "b_lo": float(np.percentile(fits[:, 0], 5)),
            "b_hi": float(np.percentile(fits[:, 0], 95)), "fits": fits}  # fmt: skip


def samples_for(fit: dict[str, Any], target: float) -> tuple[float, float, float]:
    """Samples at which the fitted law reaches ``target`` (inf where it does not fall), and the 5th-95th percentile
    of that over the bootstrap fits."""

    def reach(b: float, a: float) -> float:
        decades = (math.log10(target) - a) / b if b < 0 else math.inf
        return 10.0**decades if decades < 300 else math.inf  # beyond float range: as good as never

    spread = sorted(reach(b, a) for b, a in fit["fits"])  # may hold inf: order statistics, not interpolation
    last = len(spread) - 1
    return reach(fit["b"], fit["a"]), spread[int(0.05 * last)], spread[math.ceil(0.95 * last)]


def _samples_text(value: float) -> str:
    return "never" if math.isinf(value) else f"{value:.2g}"


def needed(found: dict[str, list[dict[str, Any]]]) -> str:
    """What the curve says the bar would need: a power law in samples fitted to the rollout MSE (target: 10x below
    the better naive baseline on the same columns) and to the median deposit-length error of the rollouts that
    reached the end (target 5 %), extrapolated to the target. The in-box count flips between checkpoints and is
    not extrapolated. An extrapolation of a few noisy points: an order of magnitude, not a prediction."""
    head = ["split", "measure", "points", "exponent b (value ~ samples^b) [90 %]", "last point", "target",
            "samples needed [90 %]", "x 88K"]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|---|---|---:|---|---:|---:|---:|---:|"]
    for split, records in found.items():
        n = [float(r["samples"]) for r in records]
        mse = [_value(r["summary"], "rollout_mse") for r in records]
        summaries = [r["summary"] for r in records]
        naive = [min(_value(x, "frozen_mse"), _value(x, "constant_velocity_mse")) for x in summaries]
        baseline = statistics.median(naive)
        reached = [(x, statistics.median(v)) for x, r in zip(n, records, strict=True) if (v := _reached(r))]
        measures = [("rollout MSE (m^2)", n, mse, baseline / 10, "{:.2g}"),
                    ("deposit-length error, median (reached the end)", [x for x, _ in reached],
                     [v for _, v in reached], 0.05, "{:.1%}")]  # fmt: skip
        for label, xs, ys, target, fmt in measures:
            if len(xs) < 3:
                continue
            fit = power_law(xs, ys)
            best, lo, hi = samples_for(fit, target)
            slope = f"{fit['b']:+.2f} [{fit['b_lo']:+.2f}, {fit['b_hi']:+.2f}]"
            lines.append(f"| {split} | {label} | {len(xs)} | {slope} | {fmt.format(ys[-1])} | {fmt.format(target)} | "
                         f"{_samples_text(best)} [{_samples_text(lo)}, {_samples_text(hi)}] | "
                         f"{_samples_text(best / SHIPPED_SAMPLES)} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def plot(found: dict[str, list[dict[str, Any]]], path: Path) -> Path:
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(11, 3.8), layout="constrained")
    FigureCanvasAgg(fig)
    ax_in, ax_dep, ax_mse = fig.subplots(1, 3)
    for k, (split, records) in enumerate(found.items()):
        x = [r["samples"] for r in records]
        color = f"C{k}"
        share = [_inside(r) / max(1, len(r["trajectories"] or [])) for r in records]
        ax_in.plot(x, share, "o-", color=color, label=split)
        for key, label, _ in BAR[:2]:
            ax_dep.plot(x, [100 * _value(r["summary"], key) for r in records], "o-" if "median" in key else "s--",
                        color=color, label=f"{split}: {label.split(', ')[1]}")  # fmt: skip
        ax_mse.plot(x, [_value(r["summary"], "rollout_mse") for r in records], "o-", color=color, label=split)
    ax_dep.axhline(5, color="grey", lw=0.8)
    ax_dep.axhline(10, color="grey", lw=0.8, ls="--")
    for ax, title, ylabel in ((ax_in, "rollouts inside the box, full length", "share"),
                              (ax_dep, "deposit-length error (NaN: a rollout left the box)", "% of L_MPM"),
                              (ax_mse, "rollout MSE (reached steps)", "m^2")):  # fmt: skip
        ax.set(xscale="log", xlabel="training samples", title=title, ylabel=ylabel)
        ax.axvline(SHIPPED_SAMPLES, color="black", lw=0.6, ls=":")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
    ax_mse.set_yscale("log")
    fig.savefig(path, dpi=120)
    return path


KEPT = ROOT / "checkpoints" / "pretrain_long" / "curve"
TRAINING_STATE = ("optimizer_states", "lr_schedulers", "loops", "callbacks")


def keep_weights(ckpt: Path, folder: Path = KEPT) -> Path:
    """A curve point's checkpoint without its training state (optimiser, loops, callbacks): ~1/3 of the size,
    still loadable by evaluate.py, analyze.py and as model.pretrained; named by its step."""
    import torch

    from matgns.atomic import atomic_path

    state = torch.load(ckpt, map_location="cpu", weights_only=True)
    light = {k: v for k, v in state.items() if k not in TRAINING_STATE}
    folder.mkdir(parents=True, exist_ok=True)
    target = folder / f"step-{int(state['global_step'])}.ckpt"
    with atomic_path(target, keep_suffix=True) as tmp:
        torch.save(light, tmp)
    return target


LEVERS = ROOT / "docs" / "results" / "pretrain_study" / "levers"
VALIDATION_KEYS = ("step", "val/rollout_mse", "val/one_step_acc_mse", "val/rollout_failures",
                   "val/rollout_out_of_box")  # the last: logged since 2026-12-22 (empty before)
LONG_RUN_VALIDATIONS = ROOT / "checkpoints" / "pretrain_long" / "validation.csv"


def validation_rows(run: Path, step_offset: int = 0) -> list[dict[str, str]]:
    """A run's in-training validations (every CSV logger version of its folder: one per resume), by step
    (+ ``step_offset``: a warm-started branch counts its steps from 0)."""
    import csv

    rows: dict[int, dict[str, str]] = {}
    for path in sorted(run.glob("csv/version_*/metrics.csv")):
        with path.open() as f:
            for r in csv.DictReader(f):
                if r.get("val/rollout_mse"):
                    step = int(r["step"]) + step_offset
                    rows[step] = {k: r.get(k, "") for k in VALIDATION_KEYS} | {"step": str(step)}
    return [rows[k] for k in sorted(rows)]


def update_validations(run: Path, path: Path = LONG_RUN_VALIDATIONS) -> list[int]:
    """Add the run folder's validations that ``path`` lacks (the committed record outlives run folders lost with a
    machine; a step already recorded is kept as it is); returns the steps added."""
    import csv

    columns = [k.replace("/", "_") for k in VALIDATION_KEYS]
    with path.open() as f:
        kept = {int(r["step"]): r for r in csv.DictReader(f)}
    added = [r for r in validation_rows(run) if int(r["step"]) not in kept]
    for r in added:
        kept[int(r["step"])] = {k.replace("/", "_"): v for k, v in r.items()}
    from matgns.atomic import atomic_path

    with atomic_path(path, keep_suffix=True) as tmp, open(tmp, "w", newline="") as f:
        writer = csv.DictWriter(f, columns, restval="")
        writer.writeheader()
        writer.writerows(kept[k] for k in sorted(kept))
    return [int(r["step"]) for r in added]


def _points_of(folder: Path, name: str) -> list[Path]:
    """``<name>_<6-digit step>_valid.json`` of exactly this name (``control`` is not ``control_seed43``)."""
    import re

    return sorted(p for p in folder.glob("*_valid.json") if re.fullmatch(re.escape(name) + r"_\d{6}_valid\.json",
                                                                          p.name))  # fmt: skip


def collect_lever(name: str, run: Path, evaluated: Path | None, step_offset: int = 0) -> list[Path]:
    """Copy a lever branch's validations and its evaluated points (``<name>_<step>_valid.json``) into
    docs/results/pretrain_study/levers/ (small files: no checkpoints)."""
    import csv
    import shutil

    LEVERS.mkdir(parents=True, exist_ok=True)
    rows = validation_rows(run, step_offset)
    if not rows:
        raise FileNotFoundError(f"{run}: no validation rows under csv/version_*/metrics.csv")
    out = [LEVERS / f"{name}_validation.csv"]
    with out[0].open("w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(VALIDATION_KEYS))
        writer.writeheader()
        writer.writerows(rows)
    config = run / ".hydra" / "overrides.yaml"
    if config.is_file():
        out.append(Path(shutil.copy2(config, LEVERS / f"{name}_overrides.yaml")))
    for path in _points_of(evaluated or run, name):
        out.append(Path(shutil.copy2(path, LEVERS / path.name)))
    return out


def lever_table(folder: Path = LEVERS) -> str:
    """Per lever branch: the validation rollout MSE over the 8 validation columns and how many of their rollouts
    left the box, at each validation at least two branches share, and the evaluated points."""
    import csv

    names = sorted(p.name.removesuffix("_validation.csv") for p in folder.glob("*_validation.csv"))
    per = [{int(r["step"]) for r in csv.DictReader((folder / f"{n}_validation.csv").open())} for n in names]
    # the validations at least two branches share (a warm-started branch validates at other steps than a resumed one)
    steps = sorted(s for s in set().union(*per) if sum(s in p for p in per) >= 2)
    head = ["branch", *[f"val. rollout MSE, failures at {s + 1:,}" for s in steps],
            "evaluated at", "in the box, full length", "rollout MSE (m^2)", "deposit-length error median (n)"]
    lines = ["| " + " | ".join(head) + " |", "|---|" + "---:|" * (len(head) - 1)]
    for n in names:
        rows = {int(r["step"]): r for r in csv.DictReader((folder / f"{n}_validation.csv").open())}
        cells = [n] + [f"{float(rows[s]['val/rollout_mse']):.2g}, {float(rows[s]['val/rollout_failures']):.0f}"
                       if s in rows else "-" for s in steps]  # fmt: skip
        points = [json.loads(p.read_text()) for p in _points_of(folder, n)]
        for r in points or [None]:
            if r is None:
                lines.append("| " + " | ".join(cells + ["-", "-", "-", "-"]) + " |")
                continue
            lines.append("| " + " | ".join(cells + [f"{r['step']:,}", f"{_inside(r)} of {len(r['trajectories'])}",
                                                     f"{_value(r['summary'], 'rollout_mse'):.2g}",
                                                     _reached_deposit(r)]) + " |")  # fmt: skip
            cells = [n] + ["" for _ in steps]
    return "\n".join(lines) + "\n"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    e = sub.add_parser("evaluate", help="evaluate checkpoints on the bar's splits")
    e.add_argument("checkpoints", nargs="+", type=Path)
    e.add_argument("--split", action="append", choices=list(SPLITS), help="default: test and shapes")
    e.add_argument("--out", type=Path, default=OUT)
    e.add_argument("--label", default="step", help="file-name prefix (default: step)")
    e.add_argument("--batch-size", type=int, default=8, help="graphs per training step (the long run: 8)")
    offset_help = "steps the weights had before a warm start (model.pretrained): its own steps count from 0"
    e.add_argument("--step-offset", type=int, default=0, help=offset_help)
    v = sub.add_parser("validations", help="add a run folder's validations to checkpoints/pretrain_long/validation.csv")
    v.add_argument("run", type=Path, nargs="?", default=Path.home() / "runs" / "pretrain_long")
    k = sub.add_parser("keep", help="a curve point's weights without training state (checkpoints/pretrain_long/curve/)")
    k.add_argument("checkpoints", nargs="+", type=Path)
    lv = sub.add_parser("levers", help="the lever branches' table (after --collect NAME=RUN_DIR)")
    lv.add_argument("--collect", action="append", default=[], metavar="NAME=RUN_DIR")
    lv.add_argument("--eval", type=Path, default=None, help="where `evaluate --label NAME` wrote the branch's points")
    lv.add_argument("--step-offset", type=int, default=0, help=offset_help + " (for every --collect of this call)")
    p = sub.add_parser("plot", help="curve.png and curve.md from the evaluated points")
    p.add_argument("--out", type=Path, default=OUT)
    p.add_argument("--label", default="step")
    args = parser.parse_args()
    if getattr(args, "step_offset", 0) < 0:
        parser.error(f"--step-offset={args.step_offset}: want >= 0")
    if args.command == "evaluate":
        if args.batch_size < 1:
            parser.error(f"--batch-size={args.batch_size}: want >= 1")
        for ckpt in args.checkpoints:
            if not ckpt.is_file():
                parser.error(f"{ckpt}: no such checkpoint")
        for ckpt in args.checkpoints:
            for split in args.split or ["test", "shapes"]:
                print(evaluate(ckpt, split, args.out, args.batch_size, args.label, args.step_offset))
        return 0
    if args.command == "validations":
        print(f"added steps {update_validations(args.run.expanduser())} to {LONG_RUN_VALIDATIONS}")
        return 0
    if args.command == "keep":
        for ckpt in args.checkpoints:
            print(keep_weights(ckpt))
        return 0
    if args.command == "levers":
        for item in args.collect:
            name, _, run = item.partition("=")
            if not name or not run:
                parser.error(f"--collect {item!r}: want NAME=RUN_DIR")
            print("\n".join(map(str, collect_lever(name, Path(run).expanduser(), args.eval, args.step_offset))))
        text = lever_table()
        (LEVERS / "levers.md").write_text("# Lever branches (`python benchmarks/pretrain_curve.py levers`)\n\n" + text)
        print(text)
        return 0
    found = points(args.out, args.label)
    if not found:
        print(f"no points under {args.out}: run `evaluate` first", file=sys.stderr)
        return 1
    text = table(found)
    text += ("\n## What the curve says the bar would need (power laws in samples; `needed` in the script)\n\n"
             + needed(found))  # fmt: skip
    (args.out / "curve.md").write_text("# Accuracy against training samples (`python benchmarks/pretrain_curve.py "
                                       "plot`)\n\n" + text)  # fmt: skip
    print(text)
    print(plot(found, args.out / "curve.png"))
    return 0 if all(math.isfinite(r["samples"]) for v in found.values() for r in v) else 1


if __name__ == "__main__":
    sys.exit(main())
