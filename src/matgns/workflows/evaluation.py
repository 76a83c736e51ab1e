"""Evaluate a trained GNS on a split: per-trajectory metrics, saved rollouts, GIFs and runout / height plots."""

from __future__ import annotations

import csv
import json
import logging
import pickle
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from matgns.atomic import atomic_path, atomic_write
from matgns.data.store import assemble_split, write_part
from matgns.data.trajectory import KINEMATIC_TYPE, Trajectory
from matgns.metrics import HORIZONS
from matgns.rollout import rollout

log = logging.getLogger("matgns")


def runout_and_height(positions: np.ndarray, particle_type: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Per frame: the deposit's horizontal extent (max x - min x) and its height (max y), in metres."""
    pts = positions if particle_type is None else positions[:, particle_type != KINEMATIC_TYPE]
    return pts[..., 0].max(axis=1) - pts[..., 0].min(axis=1), pts[..., 1].max(axis=1)


def trajectory_metrics(predicted: np.ndarray, truth: np.ndarray, input_length: int,
                       particle_type: np.ndarray) -> dict[str, float]:  # fmt: skip
    """Rollout position MSE averaged over the predicted frames and at the standard horizons."""
    mask = particle_type != KINEMATIC_TYPE
    frames = min(len(predicted), len(truth))
    err = ((predicted[input_length:frames, mask] - truth[input_length:frames, mask]) ** 2).mean(axis=(1, 2))
    out = {"rollout_mse": float(err.mean()) if len(err) else float("nan"), "rollout_steps": int(len(err))}
    for h in HORIZONS:
        if h <= len(err):
            out[f"rollout_mse_h{h}"] = float(err[h - 1])
    return out


def full_horizon_metrics(result, truth: np.ndarray, input_length: int, particle_type: np.ndarray) -> dict[str, float]:
    """``trajectory_metrics`` over the whole horizon, a stopped rollout (a ``RolloutResult``) held frozen at its
    last good frame, as validation does; ``rollout_steps`` is the number of predicted steps it reached.

    Why: averaged over the reached steps only, a rollout that fails early scores better than one that tracks the
    flow to the end (its first steps have the smallest errors)."""
    held = result.held_to(len(truth)).numpy()
    out = trajectory_metrics(held, truth, input_length, particle_type)
    out["rollout_steps"] = int(result.num_frames - input_length)
    return out


def baseline_rollouts(truth: np.ndarray, input_length: int) -> dict[str, np.ndarray]:
    """The two naive simulators a GNS must beat, from the same ``input_length`` first frames [T, N, D]:
    ``frozen`` (every particle stays where it was) and ``constant_velocity`` (each keeps its last velocity)."""
    last, velocity = truth[input_length - 1], truth[input_length - 1] - truth[input_length - 2]
    steps = np.arange(1, len(truth) - input_length + 1, dtype=truth.dtype)[:, None, None]
    head = truth[:input_length]
    frozen = np.concatenate([head, np.broadcast_to(last, (len(steps), *last.shape))])
    return {"frozen": frozen, "constant_velocity": np.concatenate([head, last + steps * velocity])}


def bar_metrics(predicted: np.ndarray, truth: np.ndarray, input_length: int, particle_type: np.ndarray,
                bounds: np.ndarray) -> dict[str, float]:  # fmt: skip
    """What makes a GNS a usable simulator of a trajectory (README "A usable cpu-scale GNS"):

    ``steps_survived`` (predicted steps before the rollout stopped) and ``full_length`` (1.0 if it reached the
    last recorded frame); ``in_box_fraction`` (share of predicted particle positions inside ``bounds`` [D, 2])
    and ``in_box`` (1.0 if all of them are); ``runout_error_end`` = |L_GNS - L_MPM| / L0 and
    ``height_error_end`` = |H_GNS - H_MPM| / H0 at the last recorded frame, and the field's accuracy figure
    ``deposit_length_error`` = |L_GNS - L_MPM| / L_MPM there (the gns JOSS paper: "within 5 % of the MPM"), with
    ``deposit_height_error`` = |H_GNS - H_MPM| / H_MPM beside it (all NaN when the rollout did not reach the end);
    the naive baselines' full-length MSE (``frozen_mse``, ``constant_velocity_mse``); where it first left
    the box (``first_exit``).
    """
    mask = particle_type != KINEMATIC_TYPE
    moving = predicted[input_length:, mask]
    outside = np.stack([moving < bounds[:, 0], moving > bounds[:, 1]], axis=-1)  # [T, N, D, 2]: below / above
    inside = ~outside.any(axis=(-2, -1))
    full = len(predicted) >= len(truth)
    runout_t, height_t = runout_and_height(truth, particle_type)
    runout_p, height_p = runout_and_height(predicted, particle_type)
    nan = float("nan")
    out = {"steps_survived": int(len(predicted) - input_length), "full_length": float(full),
           "in_box_fraction": float(inside.mean()) if inside.size else 1.0, "in_box": float(inside.all()),
           "runout_error_end": float(abs(runout_p[-1] - runout_t[-1]) / runout_t[0]) if full else nan,
           "height_error_end": float(abs(height_p[-1] - height_t[-1]) / height_t[0]) if full else nan,
           "deposit_length_error": float(abs(runout_p[-1] - runout_t[-1]) / runout_t[-1]) if full else nan,
           "deposit_height_error": float(abs(height_p[-1] - height_t[-1]) / height_t[-1]) if full else nan}  # fmt: skip
    out |= first_exit(outside)
    for name, baseline in baseline_rollouts(truth, input_length).items():
        out[f"{name}_mse"] = trajectory_metrics(baseline, truth, input_length, particle_type)["rollout_mse"]
    return out


def wall_names(dim: int) -> list[str]:
    """``x_low``, ``x_high``, ``y_low`` ... (2D: the left wall, the right wall, the floor, the top)."""
    return [f"{axis}_{side}" for axis in "xyz"[:dim] for side in ("low", "high")]


def first_exit(outside: np.ndarray) -> dict[str, Any]:
    """Where a rollout first leaves the box, from ``outside`` [T, N, D, 2] (below / above each axis' bounds):
    ``first_exit_step`` (1-based predicted step; NaN if never) and ``exit_walls`` (the walls crossed at that step,
    e.g. ``x_low`` or ``x_low+y_low``; '' if never)."""
    steps = np.flatnonzero(outside.any(axis=(1, 2, 3))) if outside.size else np.empty(0, dtype=int)
    if not steps.size:
        return {"first_exit_step": float("nan"), "exit_walls": ""}
    crossed = outside[steps[0]].any(axis=0).reshape(-1)  # [D * 2] in wall_names order
    names = wall_names(outside.shape[-2])
    return {"first_exit_step": float(steps[0] + 1), "exit_walls": "+".join(n for n, c in zip(names, crossed) if c)}


def bar_summary(table: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    """Split-level numbers of the bar: medians and worst of the end errors (NaN, i.e. failed, if any rollout did
    not reach the end), the share of trajectories kept in the box over their whole length, and how far below the
    naive baselines the GNS's mean full-rollout MSE is (NaN unless every rollout reached the end)."""
    def column(key: str) -> np.ndarray:
        return np.asarray([float(t[key]) for t in table], dtype=np.float64)

    full = bool(column("full_length").all())
    out: dict[str, float] = {"all_full_length_in_box": float(full and column("in_box").all())}
    for key in ("runout_error_end", "height_error_end", "deposit_length_error", "deposit_height_error"):
        values = column(key)
        out[f"{key}_median"] = float(np.median(values)) if full else float("nan")
        out[f"{key}_worst"] = float(values.max()) if full else float("nan")
    walls = [w for t in table for w in str(t.get("exit_walls", "")).split("+") if w]
    for wall in sorted(set(walls)):  # how many rollouts first left through each wall
        out[f"exits_{wall}"] = float(walls.count(wall))
    gns = float(column("rollout_mse").mean())
    for name in ("frozen", "constant_velocity"):
        out[f"{name}_mse_over_gns"] = float(column(f"{name}_mse").mean() / gns) if full and gns > 0 else float("nan")
    return out


def one_step_errors(model, positions: torch.Tensor, particle_type: torch.Tensor, material: torch.Tensor | None,
                    frames: int | None = 32) -> dict[str, float]:  # fmt: skip
    """Teacher-forced one-step normalised-acceleration and position MSE on ``frames`` evenly spaced frames, or on
    every frame (None: the mean the paper's test loss is; a few sampled frames can be dominated by one impact)."""
    length = model.config.input_sequence_length
    frames = positions.shape[0] - length if frames is None else frames
    batch = torch.zeros(positions.shape[1], dtype=torch.long)
    mask = particle_type != KINEMATIC_TYPE
    acc, pos = [], []
    with torch.inference_mode():
        for t in torch.linspace(length, positions.shape[0] - 1, frames).long().unique().tolist():
            seq = positions[t - length : t].transpose(0, 1)
            pred = model(seq, particle_type, batch, material)
            acc.append(float(((pred - model.target_acceleration(seq, positions[t])) ** 2)[mask].mean()))
            pos.append(float(((model.next_positions(seq, pred) - positions[t]) ** 2)[mask].mean()))
    return {"one_step_acc_mse": float(np.mean(acc)), "one_step_pos_mse": float(np.mean(pos))}


def plot_runout_height(rows: Sequence[Mapping[str, Any]], path: Path) -> Path:
    """Normalised runout (L - L0) / L0 and height H / H0 against t / tau_c, prediction vs truth."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 4), layout="constrained")
    FigureCanvasAgg(fig)
    ax_l, ax_h = fig.subplots(1, 2)
    for k, row in enumerate(rows):
        color = f"C{k % 10}"
        t = row["t_over_tau"]
        for ax, key, norm in ((ax_l, "runout", "L0"), (ax_h, "height", "H0")):
            ref = row[norm]
            shift = ref if key == "runout" else 0.0
            truth = (np.asarray(row[f"{key}_true"]) - shift) / ref
            pred = (np.asarray(row[f"{key}_pred"]) - shift) / ref
            ax.plot(t[: len(truth)], truth, color=color, lw=1.5, label=f"{row['name']} MPM" if k < 4 else None)
            ax.plot(t[: len(pred)], pred, color=color, lw=1.2, ls="--", label=f"{row['name']} GNS" if k < 4 else None)
    ax_l.set(xlabel="t / tau_c", ylabel="(L - L0) / L0", title="runout")
    ax_h.set(xlabel="t / tau_c", ylabel="H / H0", title="height")
    ax_l.legend(fontsize=7)
    for ax in (ax_l, ax_h):
        ax.grid(alpha=0.3)
    with atomic_path(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=120)
    return path


def evaluate_split(model, dataset, out_dir: str | Path, *, render_count: int = 2, save_pkl: bool = False,
                   one_step_frames: int | None = 32, wall_projection: bool = False) -> dict[str, Any]:  # fmt: skip
    """Roll out every trajectory of ``dataset`` (a TrajectoryDataset) over its whole length and write the
    evaluation outputs (``wall_projection``: positions clamped into the box each step, ``rollout``)."""
    from matgns.viz import animate

    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    model.eval()
    length = model.config.input_sequence_length
    rows, predictions, pickles = [], [], []
    for i in range(len(dataset)):
        traj = dataset[i]
        positions, types = traj["positions"], traj["particle_type"]
        n = positions.shape[1]
        material = traj["material"][None] if traj["material"].numel() else None
        result = rollout(model, positions, types, torch.zeros(n, dtype=torch.long), material,
                         wall_projection=wall_projection)  # fmt: skip
        pred, truth = result.positions.numpy(), positions.numpy()
        types_np = types.numpy()
        row: dict[str, Any] = {"name": traj["name"]} | full_horizon_metrics(result, truth, length, types_np)
        row |= one_step_errors(model, positions, types, material, one_step_frames)
        row |= bar_metrics(pred, truth, length, types_np, model.bounds.cpu().numpy())
        row["failure"] = result.failure
        runout_t, height_t = runout_and_height(truth, types_np)
        runout_p, height_p = runout_and_height(pred, types_np)
        tau = float(traj["tau_c"])
        row |= {"L0": float(runout_t[0]), "H0": float(height_t[0]),
                "t_over_tau": np.arange(len(truth)) * float(traj["frame_dt"]) / tau,
                "runout_true": runout_t, "height_true": height_t, "runout_pred": runout_p, "height_pred": height_p,
                "final_runout_error": float(abs(runout_p[-1] - runout_t[len(runout_p) - 1]) / runout_t[0])}  # fmt: skip
        row["curves"] = {"t": (np.arange(len(truth)) * float(traj["frame_dt"])).tolist(),
                         "runout_true": runout_t.tolist(), "runout_pred": runout_p.tolist(),
                         "height_true": height_t.tolist(), "height_pred": height_p.tolist()}  # fmt: skip
        rows.append(row)
        scene = {"H0": float(height_t[0]), "L0": float(runout_t[0]), "g": 9.81, "frame_dt": float(traj["frame_dt"])}
        predictions.append(Trajectory(traj["name"], pred, types_np, scene=scene))
        if save_pkl:
            pickles.append({"initial_positions": truth[:length].transpose(1, 0, 2), "predicted_rollout": pred[length:],
                            "ground_truth_rollout": truth[length:], "particle_types": types_np})  # fmt: skip
        if i < render_count:
            gt = Trajectory("MPM", truth[: len(pred)], types_np, scene=scene)
            animate([gt, Trajectory("GNS", pred, types_np, scene=scene)], out / f"rollout_{traj['name']}.gif",
                    stride=4, labels=["MPM (ground truth)", "GNS"])  # fmt: skip
        log.info("%s: rollout MSE %.3g over %d steps%s", traj["name"], row["rollout_mse"], row["rollout_steps"],
                 "" if result.failure is None else f" (stopped: {result.failure})")  # fmt: skip

    parts = out / "parts"
    for traj in predictions:
        write_part(parts, traj)
    assemble_split(parts, [t.name for t in predictions], out / "rollouts.h5", {"source": "matgns.evaluate"})
    for p in parts.glob("*"):
        p.unlink()
    parts.rmdir()
    if save_pkl:
        for traj, record in zip(predictions, pickles):
            with atomic_path(out / f"rollout_{traj.name}.pkl") as tmp, open(tmp, "wb") as f:
                pickle.dump(record, f)
    scalar_keys = list(dict.fromkeys(k for r in rows for k, v in r.items()
                                     if isinstance(v, int | float) and not isinstance(v, bool)))  # fmt: skip
    # A rollout that stopped early has no value at the horizons it did not reach: NaN there.
    table = [{"name": r["name"], **{k: r.get(k, float("nan")) for k in scalar_keys}, "failed": r["failure"] is not None,
              "exit_walls": r.get("exit_walls", "")} for r in rows]  # fmt: skip

    def write_csv(tmp: Path) -> None:
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(table[0]))
            writer.writeheader()
            writer.writerows(table)

    atomic_write(out / "metrics.csv", write_csv)
    summary = {k: float(np.nanmean([t[k] for t in table])) for k in scalar_keys if k not in ("L0", "H0")}
    summary["failed_rollouts"] = sum(t["failed"] for t in table)
    summary |= bar_summary(table)
    summary["wall_projection"] = bool(wall_projection)
    report = {"summary": summary,
              "trajectories": [dict(t, failure=r["failure"], curves=r["curves"]) for t, r in zip(table, rows)]}
    atomic_write(out / "metrics.json", lambda tmp: tmp.write_text(json.dumps(report, indent=1)))
    plot_runout_height(rows, out / "runout_height.png")
    return report
