"""Where a GNS's error lives (issue 24, "diagnosis before levers"): one-step and rollout error split by particle
state (at rest / moving), place (near the floor, near a side wall, inside) and time (t / tau_c <= 1 or later).

For every trajectory of a split: the teacher-forced one-step normalised-acceleration error of every particle at every
frame, and the position error of a free rollout (no wall projection; a stopped rollout held at its last frame). Each
particle-frame is classed by the MPM's state at that frame: at rest when its speed is below ``--rest`` m per frame;
near the floor / a side wall within the connectivity radius R; early when t / tau_c <= 1. Prints, per class, its
share of the particle-frames and of the summed error, and its mean error; then the trajectories' one-step scores and
the particle-frames that carry most of the worst one's error; then how resting particles drift in the rollouts.

    python benchmarks/error_diagnosis.py --ckpt shipped --dataset data/pretrain_cpu --split test \
        --out docs/results/pretrain_study/diagnosis
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from matgns.data.store import TrajectoryStore
from matgns.lit.checkpoints import find_checkpoint, load_module
from matgns.rollout import rollout
from matgns.runtime import cpu_name

G = 9.81


def classes(x: np.ndarray, frame_dt: float, tau_c: float, radius: float, rest: float, width: float) -> dict:
    """Boolean masks [T, N] for frames 1..T-2 (those with a velocity and a next frame) of positions x [T, N, 2]."""
    v = np.linalg.norm(x[1:-1] - x[:-2], axis=-1)  # m per frame, at frames 1..T-2
    pos = x[1:-1]
    t = np.arange(1, len(x) - 1)[:, None] * frame_dt / tau_c
    floor = pos[..., 1] < radius
    wall = (pos[..., 0] < radius) | (pos[..., 0] > width - radius)
    return {"at rest": v < rest, "moving": v >= rest, "near the floor": floor, "near a side wall": wall & ~floor,
            "inside": ~floor & ~wall, "early (t/tau_c <= 1)": np.broadcast_to(t <= 1, v.shape),
            "late (t/tau_c > 1)": np.broadcast_to(t > 1, v.shape)}  # fmt: skip


def one_step_errors(model, x: torch.Tensor, types: torch.Tensor) -> np.ndarray:
    """Squared normalised-acceleration error [T, N] (per particle, summed over axes / D) at frames 1..T-2; frames
    before the model's input window are NaN."""
    length = model.config.input_sequence_length
    batch = torch.zeros(x.shape[1], dtype=torch.long)
    out = np.full((x.shape[0] - 2, x.shape[1]), np.nan)
    with torch.inference_mode():
        for t in range(length, x.shape[0]):  # predict frame t from frames t-length .. t-1
            seq = x[t - length : t].transpose(0, 1)
            err = (model(seq, types, batch, None) - model.target_acceleration(seq, x[t])) ** 2
            out[t - 2] = err.mean(dim=1).numpy()  # classed by the state at frame t-1
    return out


def diagnose(ckpt: str, dataset: Path, split: str, rest: float) -> dict:
    module = load_module(ckpt)
    model = module.gns.eval()
    meta = json.loads((dataset / "metadata.json").read_text())
    radius = float(meta["default_connectivity_radius"])
    width = float(np.asarray(meta["bounds"])[0, 1])
    sums: dict[str, dict[str, float]] = {}
    per_traj, drift = [], []
    worst = None
    with TrajectoryStore(dataset / f"{split}.h5") as store:
        for traj in store:
            x = np.asarray(traj.positions, dtype=np.float64)
            tau_c = float(np.sqrt(traj.scene["H0"] / traj.scene.get("g", G)))
            masks = classes(x, float(traj.scene["frame_dt"]), tau_c, radius, rest, width)
            xt = torch.from_numpy(x.astype(np.float32))
            types = torch.from_numpy(np.asarray(traj.particle_type, dtype=np.int64))
            one = one_step_errors(model, xt, types)
            result = rollout(model, xt, types, torch.zeros(x.shape[1], dtype=torch.long))
            pred = result.held_to(len(x)).numpy().astype(np.float64)
            roll = ((pred - x) ** 2).mean(axis=-1)[1:-1]  # [T-2, N], classed like the one-step error
            valid = ~np.isnan(one)
            for name, m in masks.items():
                row = sums.setdefault(name, {"pf": 0.0, "pf_total": 0.0, "one": 0.0, "one_total": 0.0, "roll": 0.0,
                                             "roll_total": 0.0})  # fmt: skip
                row["pf"] += float((m & valid).sum())
                row["pf_total"] += float(valid.sum())
                row["one"] += float(one[m & valid].sum())
                row["one_total"] += float(one[valid].sum())
                row["roll"] += float(roll[m & valid].sum())
                row["roll_total"] += float(roll[valid].sum())
            score = float(np.nanmean(one))
            flat = np.sort(one[valid])[::-1]
            top = max(1, int(0.01 * flat.size))
            per_traj.append({"name": traj.name, "one_step_acc_mse": score, "rollout_mse": float(roll[valid].mean()),
                             "top1pct_share": float(flat[:top].sum() / flat.sum()),
                             "stopped": result.failure is not None})  # fmt: skip
            if worst is None or score > worst[0]:
                worst = (score, traj.name, one, masks, x)
            # Resting particles in the rollout: where the MPM has them at rest over the last quarter, how far the
            # rollout moves them down and whether they end below the floor.
            quarter = len(x) - len(x) // 4
            resting = np.all(np.linalg.norm(np.diff(x[quarter:], axis=0), axis=-1) < rest, axis=0)
            if resting.any():
                sink = x[-1, resting, 1] - pred[-1, resting, 1]
                # the layer on the floor (within R of it at the end): its MPM height, and its mean vertical
                # velocity in the rollout over the last quarter (0 for a model that keeps it at rest)
                bottom = resting & (x[-1, :, 1] < radius)
                on_floor = bool(bottom.any())
                creep = (pred[-1, bottom, 1] - pred[quarter, bottom, 1]) / (len(x) - 1 - quarter)
                ran = on_floor and result.num_frames >= len(x)  # a stopped rollout is held still: no creep
                drift.append({"name": traj.name, "resting": int(resting.sum()), "mean_sink_m": float(sink.mean()),
                              "below_floor": int((pred[:, resting, 1] < 0).any(axis=0).sum()),
                              "bottom_layer": int(bottom.sum()),
                              "bottom_height_median_m": float(np.median(x[-1, bottom, 1])) if on_floor else None,
                              "bottom_creep_m_per_frame": float(creep.mean()) if ran else None})  # fmt: skip
    table = []
    for name, r in sums.items():
        table.append({"class": name, "share_of_particle_frames": r["pf"] / r["pf_total"],
                      "share_of_one_step_error": r["one"] / r["one_total"],
                      "mean_one_step_error": r["one"] / max(r["pf"], 1.0),
                      "share_of_rollout_error": r["roll"] / r["roll_total"],
                      "mean_rollout_error_m2": r["roll"] / max(r["pf"], 1.0)})  # fmt: skip
    score, name, one, masks, x = worst
    valid = ~np.isnan(one)
    flat_idx = np.argsort(np.where(valid, one, -1).ravel())[::-1][: max(1, int(0.01 * valid.sum()))]
    frames, particles = np.unravel_index(flat_idx, one.shape)
    top_pos = x[1:-1][frames, particles]
    worst_info = {"name": name, "one_step_acc_mse": score,
                  "top1pct_share": float(one.ravel()[flat_idx].sum() / np.nansum(one)),
                  "top1pct_frames": sorted(set((frames + 1).tolist()))[:20],
                  "top1pct_near_a_side_wall": float(masks["near a side wall"][frames, particles].mean()),
                  "top1pct_near_the_floor": float(masks["near the floor"][frames, particles].mean()),
                  "top1pct_mean_x_m": float(top_pos[:, 0].mean()), "top1pct_mean_y_m": float(top_pos[:, 1].mean()),
                  "one_step_acc_mse_without_top1pct": float(np.delete(one.ravel(), flat_idx)[
                      ~np.isnan(np.delete(one.ravel(), flat_idx))].mean())}  # fmt: skip
    return {"ckpt": ckpt, "dataset": str(dataset), "split": split, "rest_m_per_frame": rest, "radius": radius,
            "classes": table, "trajectories": per_traj, "worst": worst_info, "resting_drift": drift}  # fmt: skip


def markdown(report: dict) -> str:
    lines = [f"Checkpoint `{report['ckpt']}` on `{report['dataset']}` {report['split']} "
             f"({len(report['trajectories'])} trajectories; at rest: < {report['rest_m_per_frame']:g} m per frame; "
             f"near: within R = {report['radius']:g} m)", "",
             "| class | share of particle-frames | share of one-step error | mean one-step error | share of rollout "
             "error | mean rollout error (m^2) |", "|---|---:|---:|---:|---:|---:|"]  # fmt: skip
    for r in report["classes"]:
        lines.append(f"| {r['class']} | {r['share_of_particle_frames']:.1%} | {r['share_of_one_step_error']:.1%} | "
                     f"{r['mean_one_step_error']:.3g} | {r['share_of_rollout_error']:.1%} | "
                     f"{r['mean_rollout_error_m2']:.3g} |")  # fmt: skip
    lines += ["", "| trajectory | one-step acc MSE | share of it in its top 1 % particle-frames | rollout MSE (m^2) | "
              "stopped |", "|---|---:|---:|---:|---|"]  # fmt: skip
    for t in report["trajectories"]:
        lines.append(f"| {t['name']} | {t['one_step_acc_mse']:.3g} | {t['top1pct_share']:.1%} | "
                     f"{t['rollout_mse']:.3g} | {t['stopped']} |")
    w = report["worst"]
    lines += ["", f"Worst one-step score: {w['name']} ({w['one_step_acc_mse']:.3g}); its top 1 % particle-frames carry "
              f"{w['top1pct_share']:.1%} of it (without them {w['one_step_acc_mse_without_top1pct']:.3g}); "
              f"{w['top1pct_near_a_side_wall']:.0%} of them near a side wall, {w['top1pct_near_the_floor']:.0%} near "
              f"the floor, mean position ({w['top1pct_mean_x_m']:.3f}, {w['top1pct_mean_y_m']:.3f}) m; frames "
              f"{w['top1pct_frames']}", "",
              "| trajectory | resting particles (last quarter, MPM) | mean sink in the rollout (m) | of them below the "
              "floor at some frame | on the floor (within R) | their MPM height, median (m) | their rollout creep over "
              "the last quarter (m per frame, + up) |", "|---|---:|---:|---:|---:|---:|---:|"]  # fmt: skip
    for d in report["resting_drift"]:
        height, creep = d.get("bottom_height_median_m"), d.get("bottom_creep_m_per_frame")
        lines.append(f"| {d['name']} | {d['resting']} | {d['mean_sink_m']:.4f} | {d['below_floor']} | "
                     f"{d.get('bottom_layer', '-')} | {'-' if height is None else f'{height:.4f}'} | "
                     f"{'-' if creep is None else f'{creep:+.2e}'} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ckpt", default="shipped", help="a checkpoint path or `shipped`")
    parser.add_argument("--dataset", type=Path, default=Path("data/pretrain_cpu"))
    parser.add_argument("--split", default="test")
    parser.add_argument("--rest", type=float, default=1e-4, help="m per frame below which a particle is at rest")
    parser.add_argument("--out", type=Path, help="write <out>.json and <out>.md")
    args = parser.parse_args()
    torch.set_grad_enabled(False)
    report = diagnose(find_checkpoint(args.ckpt, Path(".")), args.dataset, args.split, args.rest)
    report["cpu"] = cpu_name()
    text = markdown(report)
    print(text)
    if args.out:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.with_name(args.out.name + ".json").write_text(json.dumps(report, indent=1) + "\n")  # names with
        args.out.with_name(args.out.name + ".md").write_text(text)  # dots (mirror0.5) keep them


if __name__ == "__main__":
    main()
