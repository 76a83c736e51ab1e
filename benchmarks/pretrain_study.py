"""The cpu-scale pretraining study (README "A usable cpu-scale GNS"): which setting makes the pretrained GNS a
usable simulator of its material within the 90-minute budget of a 2-core machine.

Each row is one `python train.py` run (phi = 30 deg, c = 0.1 kPa) followed by `python evaluate.py` on the test
split and on the held-out column shapes (`data=pretrain_shapes`), without and with the wall projection. Rows run
one after another (two cores: one heavy job at a time); a row whose results are recorded is skipped, a row whose
training was interrupted resumes from its `last.ckpt` (train.py's auto_resume in the row's run folder).

    python benchmarks/pretrain_study.py                 # every row not done yet (hours); then the table
    python benchmarks/pretrain_study.py --rows s4_n1e-4 # chosen rows
    python benchmarks/pretrain_study.py --table         # only print the table of what is recorded
    python benchmarks/pretrain_study.py --ship s4_n1e-4 # ship that row's model (src/matgns/pretrained/) + card
    python benchmarks/pretrain_study.py --refresh-eval --rows s4_n1e-4   # evaluate recorded rows again

Results: docs/results/pretrain_study/rows.json (one entry per row, committed) and study.md (the table).
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "docs" / "results" / "pretrain_study"
RUNS = ROOT / "outputs" / "pretrain_study"
DATA = ROOT / "data"

# name -> (MPM frame interval in s, training overrides, data overrides). The reference frame interval is 0.0025 s
# (400 frames per 1 s trajectory); a coarser one is a frame stride: one GNS step spans several reference frames.
# Data overrides change the pretraining dataset (its own folder); the held-out shapes stay the same.
D26 = ["data.splits.train.per_value=26"]  # the pretraining preset before this study: 26 training columns
D100 = ["data.splits.train.per_value=100"]
ROWS: dict[str, tuple[float, list[str], list[str]]] = {
    "s1_n1e-4": (0.0025, ["scale.train.batch_size=2", "scale.train.max_steps=5000", "scale.train.decay_steps=5000"],
                 D26),  # main before this study: 0.0025 s frames, noise 1e-4, 5,000 steps of 2 (not run here)
    "s4_n1e-4": (0.01, [], D26),  # stride 4
    "s4_n3e-4": (0.01, ["model.net.noise_std=3e-4"], D26),
    "s4_n6.7e-4": (0.01, ["model.net.noise_std=6.7e-4"], D26),  # the reference noise (not run here)
    "s4_n1e-4_pf": (0.01, ["scale.train.pushforward=0.5"], D26),  # push-forward on half the steps (not run here)
    "s4_n1e-4_d100": (0.01, [], D100),  # 100 training columns instead of 26
    # 8 graphs per step: 1.65x the samples/s of 2 (0.28 vs 0.115 s/step; 16 graphs: 0.54 s/step); 11,000 steps ~ 55 min
    "s4_d100_b8_11k": (0.01, ["scale.train.batch_size=8", "scale.train.max_steps=11000",
                              "scale.train.decay_steps=11000"], D100),
    # the same with the wall features varying over 0.05 m (2 cells) instead of R = 0.0225 m: the MPM stops arriving
    # material about one cell (0.021-0.023 m) from the left wall, where features / R already read 1 ("no wall")
    "s4_d100_b8_11k_bw5": (0.01, ["scale.train.batch_size=8", "scale.train.max_steps=11000",
                                  "scale.train.decay_steps=11000", "model.net.boundary_range=0.05"], D100),
}
# Rows with 5,000 steps of 2 graphs (the cpu preset before this study) pin it; the others name what they change.
for _name in ("s4_n1e-4", "s4_n3e-4", "s4_n6.7e-4", "s4_n1e-4_pf", "s4_n1e-4_d100"):
    ROWS[_name][1][:0] = ["scale.train.batch_size=2", "scale.train.max_steps=5000", "scale.train.decay_steps=5000"]
# Every row is evaluated on the same test split and held-out shapes (the 26-column plan's test split).
EVAL_DATA = D26
DURATION_S = 1.0  # every MPM trajectory records 1 s


def frame_overrides(frame_dt: float) -> list[str]:
    frames = round(DURATION_S / frame_dt)
    return [f"mpm.frame_dt={frame_dt}", f"mpm.num_frames={frames}"]


def dataset_dir(preset: str, frame_dt: float, data_overrides: list[str] = ()) -> Path:
    tag = "".join(f"_{o.rsplit('.', 1)[-1].replace('=', '')}" for o in data_overrides if preset == "pretrain")
    return DATA / f"{preset}_cpu_dt{frame_dt * 1000:g}ms{tag}"


def run(command: list[str]) -> None:
    print("$", " ".join(command), flush=True)
    subprocess.run(command, cwd=ROOT, check=True)


def evaluate(ckpt: Path, out: Path, preset: str, frame_dt: float, wall_projection: bool) -> dict[str, Any]:
    metrics = out / "metrics.json"
    if not metrics.exists():
        run([sys.executable, "evaluate.py", f"ckpt_path={ckpt}", f"data={preset}", "split=test",
             f"dataset_dir={dataset_dir(preset, frame_dt, EVAL_DATA)}", f"hydra.run.dir={out}", "render_count=0",
             f"wall_projection={str(wall_projection).lower()}", *frame_overrides(frame_dt)])  # fmt: skip
    return json.loads(metrics.read_text())["summary"]


def run_row(name: str) -> dict[str, Any]:
    frame_dt, overrides, data = ROWS[name]
    for preset, extra in (("pretrain", data), ("pretrain", EVAL_DATA), ("pretrain_shapes", [])):
        run([sys.executable, "generate.py", f"data={preset}", f"dataset_dir={dataset_dir(preset, frame_dt, extra)}",
             "progress=false", *frame_overrides(frame_dt), *extra])  # fmt: skip
    folder = RUNS / name
    summary_file = folder / "train_summary.json"
    if not summary_file.exists():
        # final_check_required=false: a model that leaves the box is a study result, not a crash
        run([sys.executable, "train.py", f"dataset_dir={dataset_dir('pretrain', frame_dt, data)}",
             f"hydra.run.dir={folder}", "progress=false", "final_check_required=false", *frame_overrides(frame_dt),
             *data, *overrides])  # fmt: skip
    train = json.loads(summary_file.read_text())
    ckpt = folder / "checkpoints" / "last.ckpt"
    row: dict[str, Any] = {"name": name, "frame_dt": frame_dt, "overrides": data + overrides,
                           "train_minutes": train.get("wall_time_s", float("nan")) / 60.0,
                           "steps": train.get("global_step")}  # fmt: skip
    for preset, label in (("pretrain", "test"), ("pretrain_shapes", "shapes")):
        for wall in (False, True):
            key = f"{label}{'_wall' if wall else ''}"
            row[key] = evaluate(ckpt, folder / f"eval_{key}", preset, frame_dt, wall)
    return row


def train_command(name: str) -> str:
    frame_dt, overrides, data = ROWS[name]
    defaults = frame_dt == 0.01  # the scale=cpu frame interval since this study
    extra = ([] if defaults else frame_overrides(frame_dt)) + data + overrides
    return " ".join(["python train.py", *extra])


def ship(name: str, row: dict[str, Any]) -> Path:
    """The row's last checkpoint as the shipped pretrained model, with its card (the .md beside it)."""
    import h5py
    import numpy as np
    import torch

    from matgns.lit.checkpoints import SHIPPED, load_module, write_shipped
    from matgns.workflows.evaluation import one_step_errors

    frame_dt, _, data_overrides = ROWS[name]
    folder = RUNS / name
    data = dataset_dir("pretrain", frame_dt, data_overrides)
    meta = json.loads((data / "metadata.json").read_text())
    with h5py.File(data / "test.h5") as f:
        first = sorted(f)[0]
        positions = torch.from_numpy(np.asarray(f[first]["positions"], dtype=np.float32))
        types = torch.from_numpy(np.asarray(f[first]["particle_type"], dtype=np.int64))
    # on the training dataset's own test split: the trajectory the default config regenerates (the MPM batches it
    # with its plan neighbours, so another plan's test split differs in the last digits)
    model = load_module(folder / "checkpoints" / "last.ckpt").gns.eval()
    reference = one_step_errors(model, positions, types, None, 32)
    card = {"name": SHIPPED.stem, "study_row": name, "train_command": train_command(name),
            "dataset": {"preset": "pretrain", "plan_sha256": meta["plan_sha256"], "frame_dt": meta["dt"],
                        "counts": meta.get("counts")},
            "training": {"minutes": row["train_minutes"], "steps": row["steps"],
                         "machine": "2-core Xeon (AMX), 2 torch threads, no GPU"},
            "reference_trajectory": {"split": "test", "name": first, "one_step_frames": 32,
                                     "one_step_acc_mse": reference["one_step_acc_mse"],
                                     "one_step_pos_mse": reference["one_step_pos_mse"]},
            "metrics": {key: row[key] for key in ("test", "test_wall", "shapes", "shapes_wall")}}  # fmt: skip
    SHIPPED.parent.mkdir(parents=True, exist_ok=True)
    write_shipped(folder / "checkpoints" / "last.ckpt", SHIPPED, card)
    (SHIPPED.parent / "__init__.py").touch()
    parameters = sum(v.numel() for v in torch.load(SHIPPED, weights_only=True)["state_dict"].values())
    lines = [f"# {SHIPPED.name}: the shipped cpu-scale pretrained GNS", "",
             "Material phi = 30 deg, c = 0.1 kPa (the pretraining preset `data=pretrain`), `scale=cpu`: latent 64, "
             f"10 message-passing blocks, {parameters:,} parameters, frames {meta['dt']} s apart. Weights and "
             "normalisation statistics only (`torch.load(path, weights_only=True)`); every task opens it like any "
             "checkpoint, and `model.pretrained=shipped` names it.", "",
             f"- trained by: `{card['train_command']}` (study row `{name}` of `benchmarks/pretrain_study.py`)",
             f"- dataset plan sha256: `{meta['plan_sha256']}` ({meta.get('counts')} trajectories)",
             f"- training: {row['steps']} steps in {row['train_minutes']:.1f} min on this 2-core CPU",
             f"- reference one-step metrics on test/{first} (32 frames, float32; tests/test_shipped_model.py "
             f"regenerates it): acceleration MSE {reference['one_step_acc_mse']:.6g}, position MSE "
             f"{reference['one_step_pos_mse']:.6g}", "", "## Evaluation (`python evaluate.py`)", "",
             table([row])]  # fmt: skip
    SHIPPED.with_suffix(".md").write_text("\n".join(lines) + "\n")
    return SHIPPED


def fmt(value: Any, spec: str = ".3g") -> str:
    try:
        v = float(value)
    except (TypeError, ValueError):
        return str(value)
    return "failed" if v != v else format(v, spec)


def exits(summary: dict[str, Any]) -> str:
    """Through which walls the rollouts first left the box: ``x_low 2, y_low 1`` (rollouts), ``none``, or ``-``
    for a row evaluated before evaluate.py recorded it (``--refresh-eval``)."""
    if "first_exit_step" not in summary:
        return "-"
    walls = {k.removeprefix("exits_"): int(v) for k, v in summary.items() if k.startswith("exits_")}
    return ", ".join(f"{w} {n}" for w, n in sorted(walls.items())) or "none"


def table(rows: list[dict[str, Any]]) -> str:
    head = ("| row | frame dt | train min | split | in box (all full) | runout err median / worst | height err "
            "median / worst | rollout MSE | frozen / GNS | const-vel / GNS | one-step acc MSE | first exits "
            "|")  # fmt: skip
    lines = [head, "|" + "---|" * 12]
    for row in rows:
        for key in ("test", "test_wall", "shapes", "shapes_wall"):
            s = row.get(key)
            if s is None:
                continue
            lines.append(f"| {row['name']} | {row['frame_dt']:g} s | {fmt(row['train_minutes'], '.1f')} | {key} | "
                         f"{fmt(s['in_box'], '.2f')} ({'yes' if s['all_full_length_in_box'] == 1.0 else 'no'}) | "
                         f"{fmt(s['runout_error_end_median'])} / {fmt(s['runout_error_end_worst'])} | "
                         f"{fmt(s['height_error_end_median'])} / {fmt(s['height_error_end_worst'])} | "
                         f"{fmt(s['rollout_mse'])} | {fmt(s['frozen_mse_over_gns'])} | "
                         f"{fmt(s['constant_velocity_mse_over_gns'])} | {fmt(s['one_step_acc_mse'])} | "
                         f"{exits(s)} |")  # fmt: skip
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rows", nargs="*", default=list(ROWS), help=f"rows to run (default all: {list(ROWS)})")
    parser.add_argument("--table", action="store_true", help="only print the table of the recorded rows")
    parser.add_argument("--ship", metavar="ROW", help="ship this recorded row's model as the pretrained model")
    parser.add_argument("--refresh-eval", action="store_true",
                        help="evaluate the chosen recorded rows again (their checkpoints), e.g. after evaluate.py "
                             "gained a metric; training is not repeated")  # fmt: skip
    args = parser.parse_args()
    unknown = sorted(set(args.rows) - set(ROWS))
    if unknown:
        parser.error(f"unknown rows {unknown}; allowed: {list(ROWS)}")
    RESULTS.mkdir(parents=True, exist_ok=True)
    record = RESULTS / "rows.json"
    done = json.loads(record.read_text()) if record.exists() else {}
    if args.ship:
        if args.ship not in done:
            parser.error(f"--ship {args.ship}: no recorded results for it; recorded: {sorted(done)}")
        print(f"shipped {ship(args.ship, done[args.ship])}")
        return
    if args.refresh_eval:
        for name in args.rows:
            if name in done:
                for metrics in (RUNS / name).glob("eval_*/metrics.json"):
                    metrics.unlink()
                done[name] = run_row(name) | {"row_wall_minutes": done[name].get("row_wall_minutes")}
                record.write_text(json.dumps(done, indent=1))
    elif not args.table:
        for name in args.rows:
            if name in done:
                continue
            start = time.perf_counter()
            done[name] = run_row(name) | {"row_wall_minutes": (time.perf_counter() - start) / 60.0}
            record.write_text(json.dumps(done, indent=1))
    text = table([done[name] for name in ROWS if name in done])
    (RESULTS / "study.md").write_text(text + "\n")
    print(text)


if __name__ == "__main__":
    main()
