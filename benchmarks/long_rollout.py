"""Numerics at the extremes for trained GNS checkpoints: 3x-long rollouts, FiLM far outside its source range, and
bfloat16 autocast against float32.

1. Long rollouts: every test trajectory rolled out ``--factor`` x the dataset's sequence length (3 x 400 = 1,200
   steps at cpu scale; past frame 400 the model alone drives it). First with the default checks of
   ``matgns.rollout`` (where and why it stops), then, if it stopped, with the domain and runaway checks off (how
   long it stays finite, how many particles end outside the box, the largest per-frame jump).
2. FiLM at kappa far outside its sources (phi = 5 and 60 deg with the checkpoint's own normalisation): one-step
   accelerations on the ground-truth frames of a test column (finite? RMS against in-range kappa) and the same
   long rollouts as in 1.
3. bf16: ``torch.autocast("cpu", dtype=torch.bfloat16)`` around the pretrained model on the validation split:
   one-step normalised-acceleration difference to float32 (relative, and against the model's own error) and the
   position difference over a 100-step rollout.

    OMP_NUM_THREADS=1 python benchmarks/long_rollout.py            # ~10-20 min on a shared 2-core CPU
    OMP_NUM_THREADS=1 python benchmarks/long_rollout.py --quick    # 60-step rollouts, seconds

``--pretrained`` defaults to the shipped cpu-scale model (``shipped``); the FiLM parts need ``--film PATH`` (a
checkpoint of ``python train.py model=film data=friction``) and are left out, with a note, without it. Pass the
datasets (``--pretrained-data``, ``--film-data``) for other checkpoints. Writes
``outputs/benchmarks/long_rollout.{json,md}`` and prints the tables.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import math
import platform
import time
from pathlib import Path

import numpy as np
import torch

from matgns.atomic import atomic_write
from matgns.data.samples import TrajectoryDataset, material_features
from matgns.data.store import TrajectoryStore
from matgns.data.trajectory import KINEMATIC_TYPE
from matgns.lit import load_module
from matgns.lit.checkpoints import shipped_checkpoint
from matgns.rollout import FAILURE_KINDS, rollout


def load(path: str):
    if path == "shipped":
        path = shipped_checkpoint()
    if not Path(path).is_file():
        raise SystemExit(f"checkpoint {path} does not exist; pass --pretrained / --film PATH")
    module = load_module(path)
    return module.gns.eval(), dict(module.hparams.get("material") or {})


def first_violation(frames: torch.Tensor, model, types: torch.Tensor) -> tuple[int | None, str | None]:
    """The step at which the default checks of ``rollout`` would stop ``frames`` (an unchecked rollout)."""
    length, radius = model.config.input_sequence_length, float(model.config.connectivity_radius)
    lower, upper = model.bounds[:, 0] - radius, model.bounds[:, 1] + radius
    moving = types != KINEMATIC_TYPE
    for k in range(length, frames.shape[0]):
        x = frames[k]
        if bool(((x < lower) | (x > upper)).any()):
            return k - length + 1, FAILURE_KINDS[1]
        if bool(((x - frames[k - 1]).norm(dim=1)[moving] > 2 * radius).any()):
            return k - length + 1, FAILURE_KINDS[2]
    return None, None


def long_rollout(model, positions, types, material, steps: int) -> dict:
    """Checked rollout; if it stops, the unchecked one too (identical up to that step: the rollout is
    deterministic, which the post-hoc check below confirms)."""
    batch = torch.zeros(positions.shape[1], dtype=torch.long)
    t0 = time.perf_counter()
    checked = rollout(model, positions, types, batch, material, num_steps=steps)
    seconds = time.perf_counter() - t0
    done = checked.num_frames - model.config.input_sequence_length
    row = {
        "steps_asked": steps,
        "checked_steps": done,
        "failure": checked.failure,
        "finite_frames": bool(torch.isfinite(checked.positions).all()),
        "s_per_step": seconds / max(done, 1),
    }
    if checked.failure is None:
        return row | {"unchecked_steps": done, "unchecked_failure": None, "outside_at_end": 0,
                      "max_jump_R": max_jump(checked.positions, model)}  # fmt: skip
    t0 = time.perf_counter()
    free = rollout(model, positions, types, batch, material, num_steps=steps, escape_margin=math.inf,
                   max_displacement=math.inf)  # fmt: skip
    free_done = free.num_frames - model.config.input_sequence_length
    step, kind = first_violation(free.positions, model, types)
    lo, hi = model.bounds[:, 0], model.bounds[:, 1]
    last = free.positions[-1]
    row |= {"unchecked_steps": free_done, "unchecked_failure": free.failure,
            "unchecked_finite": bool(torch.isfinite(free.positions).all()),
            "outside_at_end": int(((last < lo) | (last > hi)).any(dim=1).sum()), "n_particles": int(last.shape[0]),
            "max_jump_R": max_jump(free.positions, model), "post_hoc_step": step, "post_hoc_kind": kind,
            "s_per_step": (seconds + time.perf_counter() - t0) / max(done + free_done, 1)}  # fmt: skip
    return row


def max_jump(frames: torch.Tensor, model) -> float:
    length = model.config.input_sequence_length
    jumps = (frames[length:] - frames[length - 1 : -1]).norm(dim=-1)
    return float(jumps.max() / model.config.connectivity_radius) if len(jumps) else 0.0


def kappa_of(material_hp: dict, friction_angle: float) -> torch.Tensor:
    keys, norm = list(material_hp["keys"]), dict(material_hp["normalization"])
    feats = material_features({"friction_angle": friction_angle, "cohesion": 100.0}, keys, norm)
    return torch.as_tensor(feats, dtype=torch.float32)[None]


def one_step_acc(model, positions, types, material, every: int = 10, autocast: bool = False) -> list[torch.Tensor]:
    length = model.config.input_sequence_length
    batch = torch.zeros(positions.shape[1], dtype=torch.long)
    ctx = torch.autocast("cpu", dtype=torch.bfloat16) if autocast else contextlib.nullcontext()
    out = []
    with torch.inference_mode(), ctx:
        for t in range(length, positions.shape[0], every):
            out.append(model(positions[t - length : t].transpose(0, 1), types, batch, material).float())
    return out


def rms(x: torch.Tensor) -> float:
    return float(x.pow(2).mean().sqrt())


# ------------------------------------------------------------------------------------------------ sections
def section_long(args) -> list[dict]:
    rows = []
    runs = [("pretrained", args.pretrained, args.pretrained_data, None, [None])]
    if args.film is not None:
        runs.append(("FiLM", args.film, args.film_data, [args.film_trajectory], [None, *args.angles]))
    for label, ckpt, data, picks, angles in runs:
        model, material_hp = load(ckpt)
        seq_len = int(json.loads((Path(data) / "metadata.json").read_text())["sequence_length"])
        steps = args.steps or args.factor * seq_len
        ds = TrajectoryDataset(Path(data) / "test.h5", material_keys=material_hp.get("keys") or (),
                               material_normalization=material_hp.get("normalization") or None)  # fmt: skip
        with TrajectoryStore(Path(data) / "test.h5") as store:
            for i in picks or range(len(ds)):
                item, traj = ds[i], store.read(i)
                for phi in angles:
                    material = None
                    if material_hp.get("keys"):
                        material = item["material"][None] if phi is None else kappa_of(material_hp, phi)
                    true_phi = float(traj.material["friction_angle"])
                    print(f"[long] {label} {item['name']} phi={phi or true_phi} ({steps} steps) ...", flush=True)
                    row = long_rollout(model, item["positions"], item["particle_type"], material, steps)
                    rows.append({"model": label, "trajectory": item["name"], "particles": int(item["n_particles"]),
                                 "true_phi": true_phi, "phi": true_phi if phi is None else phi,
                                 "kappa": None if material is None else float(material[0, 0])} | row)  # fmt: skip
    return rows


def section_film_one_step(args) -> list[dict]:
    model, material_hp = load(args.film)
    ds = TrajectoryDataset(Path(args.film_data) / "test.h5", material_keys=material_hp["keys"],
                           material_normalization=material_hp["normalization"])  # fmt: skip
    item = ds[args.film_trajectory]
    pos, types = item["positions"], item["particle_type"]
    reference = torch.cat(one_step_acc(model, pos, types, item["material"][None]))
    length = model.config.input_sequence_length
    targets = torch.cat([model.target_acceleration(pos[t - length : t].transpose(0, 1), pos[t])
                         for t in range(length, pos.shape[0], 10)])  # fmt: skip
    rows = []
    for phi in (5.0, 20.0, 30.0, 40.0, 60.0):
        kappa = kappa_of(material_hp, phi)
        acc = torch.cat(one_step_acc(model, pos, types, kappa))
        rows.append({"phi": phi, "kappa": float(kappa[0, 0]), "finite": bool(torch.isfinite(acc).all()),
                     "rms_acc": rms(acc), "rms_acc_true_kappa": rms(reference), "rms_target": rms(targets),
                     "rms_change_vs_true_kappa": rms(acc - reference)})  # fmt: skip
    return rows


def section_bf16(args) -> dict:
    model, _ = load(args.pretrained)
    ds = TrajectoryDataset(Path(args.pretrained_data) / "valid.h5")
    per_traj = []
    for i in range(len(ds)):
        item = ds[i]
        pos, types = item["positions"], item["particle_type"]
        a32 = one_step_acc(model, pos, types, None)
        a16 = one_step_acc(model, pos, types, None, autocast=True)
        length = model.config.input_sequence_length
        targets = [model.target_acceleration(pos[t - length : t].transpose(0, 1), pos[t])
                   for t in range(length, pos.shape[0], 10)]  # fmt: skip
        rel = [float((b - a).norm() / a.norm()) for a, b in zip(a32, a16)]
        diff = torch.cat([b - a for a, b in zip(a32, a16)])
        err = torch.cat([a - t for a, t in zip(a32, targets)])
        steps = min(args.bf16_steps, pos.shape[0] - length)
        batch = torch.zeros(pos.shape[1], dtype=torch.long)
        t0 = time.perf_counter()
        r32 = rollout(model, pos, types, batch, num_steps=steps)
        t32 = time.perf_counter() - t0
        with torch.autocast("cpu", dtype=torch.bfloat16):
            t0 = time.perf_counter()
            r16 = rollout(model, pos, types, batch, num_steps=steps)
            t16 = time.perf_counter() - t0
        n = min(r32.num_frames, r16.num_frames)
        gap = (r16.positions[length:n].float() - r32.positions[length:n]).norm(dim=-1)  # [steps, N] m
        truth_err = (r32.positions[length:n] - pos[length:n]).norm(dim=-1)
        per_traj.append({"trajectory": item["name"], "one_step_rel_median": float(np.median(rel)),
                         "one_step_rel_max": float(np.max(rel)), "one_step_rms_diff": rms(diff),
                         "one_step_rms_model_error": rms(err), "one_step_rms_fp32": rms(torch.cat(a32)),
                         "rollout_steps": n - length, "rollout_failures": [r32.failure, r16.failure],
                         "rollout_mean_gap_m": float(gap.mean()), "rollout_max_gap_m": float(gap.max()),
                         "rollout_final_mean_gap_m": float(gap[-1].mean()),
                         "rollout_final_mean_error_fp32_m": float(truth_err[-1].mean()),
                         "s_per_step_fp32": t32 / max(r32.num_frames - length, 1),
                         "s_per_step_bf16": t16 / max(r16.num_frames - length, 1)})  # fmt: skip
    return {"trajectories": per_traj}


SECTIONS = {"long": section_long, "film_one_step": section_film_one_step, "bf16": section_bf16}


# ------------------------------------------------------------------------------------------------ report
def fmt_failure(f: dict | None) -> str:
    return "completed" if f is None else f"{f['reason']} at step {f['step']}"


def markdown(report: dict) -> str:
    """The tables of the sections that ran."""
    lines: list[str] = []
    if "long" in report:
        lines += ["## Long rollouts", "",
                  "| model | trajectory | phi (deg) | steps asked | checked: outcome | unchecked: finite steps | "
                  "outside box at end | largest jump (R / frame) | s / step |",
                  "|---|---|---:|---:|---|---:|---:|---:|---:|", ""]  # fmt: skip
        for r in report["long"]:
            unchecked = r.get("unchecked_failure")
            finite = r["unchecked_steps"] if unchecked is None else f"{r['unchecked_steps']} ({fmt_failure(unchecked)})"
            lines.insert(-1, f"| {r['model']} | {r['trajectory']} | {r['phi']:g} | {r['steps_asked']} | "
                             f"{fmt_failure(r['failure'])} | {finite} | {r['outside_at_end']} / {r['particles']} | "
                             f"{r['max_jump_R']:.2f} | {r['s_per_step']:.3f} |")  # fmt: skip
    if "film_one_step" in report:
        lines += ["## FiLM one-step at far kappa (teacher forced, normalised acceleration)", "",
                  "| phi (deg) | kappa | finite | RMS acc | RMS change vs the column's own kappa | RMS target |",
                  "|---:|---:|---|---:|---:|---:|", ""]  # fmt: skip
        for r in report["film_one_step"]:
            lines.insert(-1, f"| {r['phi']:g} | {r['kappa']:.2f} | {r['finite']} | {r['rms_acc']:.3f} | "
                             f"{r['rms_change_vs_true_kappa']:.3f} | {r['rms_target']:.3f} |")  # fmt: skip
    if "bf16" in report:
        lines += ["## bf16 autocast vs float32 (pretrained, validation split)", "",
                  "| trajectory | one-step rel. diff median / max | RMS diff vs RMS model error | rollout steps | "
                  "mean / max position gap (mm) | final mean gap vs fp32 error to truth (mm) | s / step fp32, bf16 |",
                  "|---|---|---|---:|---|---|---|", ""]  # fmt: skip
        for r in report["bf16"]["trajectories"]:
            lines.insert(-1, f"| {r['trajectory']} | {r['one_step_rel_median']:.3f} / {r['one_step_rel_max']:.3f} | "
                             f"{r['one_step_rms_diff']:.4f} vs {r['one_step_rms_model_error']:.4f} | "
                             f"{r['rollout_steps']} | {1e3 * r['rollout_mean_gap_m']:.3f} / "
                             f"{1e3 * r['rollout_max_gap_m']:.3f} | {1e3 * r['rollout_final_mean_gap_m']:.3f} vs "
                             f"{1e3 * r['rollout_final_mean_error_fp32_m']:.3f} | {r['s_per_step_fp32']:.3f}, "
                             f"{r['s_per_step_bf16']:.3f} |")  # fmt: skip
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--pretrained", default="shipped", help="a checkpoint, or `shipped` (the default)")
    p.add_argument("--pretrained-data", default="data/pretrain_cpu")
    p.add_argument("--film", default=None, help="a FiLM checkpoint (friction); without it the FiLM parts are left out")
    p.add_argument("--film-data", default="data/friction_cpu")
    p.add_argument("--film-trajectory", type=int, default=60, help="test trajectory (60: phi = 30, interpolated)")
    p.add_argument("--angles", type=float, nargs="*", default=[5.0, 60.0], help="far-out phi for FiLM (deg)")
    p.add_argument("--factor", type=int, default=3, help="rollout length in dataset sequence lengths")
    p.add_argument("--steps", type=int, default=None, help="rollout steps (overrides --factor)")
    p.add_argument("--bf16-steps", type=int, default=100)
    p.add_argument("--quick", action="store_true", help="60-step rollouts, 20-step bf16 rollouts")
    p.add_argument("--sections", nargs="+", choices=SECTIONS, default=None,
                   help="what to run (default: every section the given checkpoints allow)")
    p.add_argument("--out", default="outputs/benchmarks/long_rollout")
    args = p.parse_args()
    if args.sections is None:
        args.sections = [name for name in SECTIONS if args.film is not None or name != "film_one_step"]
        if args.film is None:
            print("no --film: the FiLM long rollouts and the section film_one_step are left out", flush=True)
    elif "film_one_step" in args.sections and args.film is None:
        p.error("--sections film_one_step needs --film PATH (a checkpoint of python train.py model=film "
                "data=friction)")
    if args.quick:
        args.steps, args.bf16_steps = 60, 20
    t0 = time.perf_counter()
    report = {"machine": f"{platform.processor() or platform.machine()}, torch {torch.__version__}, "
                         f"{torch.get_num_threads()} thread(s)", "args": vars(args)}  # fmt: skip
    for name in args.sections:
        report[name] = SECTIONS[name](args)
    report["wall_s"] = time.perf_counter() - t0
    text = markdown(report) + f"\n{report['machine']}; {report['wall_s']:.0f} s in all\n"
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    payload = json.dumps(report, indent=2, default=str)
    atomic_write(out.with_suffix(".json"), lambda tmp: tmp.write_text(payload))
    atomic_write(out.with_suffix(".md"), lambda tmp: tmp.write_text(text))
    print(text)


if __name__ == "__main__":
    main()
