"""Per-material comparison of methods (the paper's friction and cohesion figures): ``analysis=materials``.

Every method (a checkpoint, or one checkpoint per material for per-material fine-tuning; either may be a list
of checkpoints, one per training seed) rolls out the test trajectories of every material of the data preset; per
trajectory and seed: rollout position MSE averaged over the reached steps and over the whole horizon (a stopped
rollout held at its last frame), one-step acceleration MSE, normalised kinetic / potential energy error, final
runout error and the deposit-length error. The naive simulators (frozen, constant velocity) are rolled out beside
them. Per (method, material): median, quartiles and a bootstrap 95 % interval of the median over seeds and
columns (``matgns.stats``). Box plots per material, materials grouped and coloured as source / interpolated /
extrapolated, methods side by side; a table as CSV and Markdown; the energy error over t / tau_c per method; and
a qualitative figure (ground truth and every method at chosen times, particles coloured by speed).
"""

from __future__ import annotations

import csv
import logging
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from matgns.atomic import atomic_path, atomic_write, write_json
from matgns.data.trajectory import KINEMATIC_TYPE, Trajectory
from matgns.physics import energy_errors
from matgns.rollout import rollout
from matgns.stats import bootstrap_median
from matgns.workflows.evaluation import (
    baseline_rollouts,
    full_horizon_metrics,
    one_step_errors,
    runout_and_height,
    trajectory_metrics,
)

log = logging.getLogger("matgns")

CATEGORY_COLORS = {"source": "#d9ead3", "interpolated": "#fce5cd", "extrapolated": "#f4cccc", "pretraining": "#cfe2f3"}


def categorise(value: Any, source: Sequence, interpolated: Sequence, extrapolated: Sequence,
               pretraining: Any = None) -> str:  # fmt: skip
    """source / interpolated / extrapolated (the data preset's lists) or pretraining / other."""

    def has(values: Sequence) -> bool:
        return any(np.allclose(np.atleast_1d(value), np.atleast_1d(v)) for v in values)

    if has(source):
        return "source"
    if has(interpolated):
        return "interpolated"
    if has(extrapolated):
        return "extrapolated"
    if pretraining is not None and has([pretraining]):
        return "pretraining"
    return "other"


def evaluate_trajectory(model, traj: Mapping[str, Any], one_step_frames: int | None, horizon: int = 100,
                        wall_projection: bool = False) -> dict[str, Any]:  # fmt: skip
    """The per-trajectory numbers of one method (see module docs), plus the rollout for the figures.

    A rollout stops when a particle leaves the box, so ``rollout_mse`` of two methods may average different
    numbers of steps; ``rollout_mse_full`` (the whole horizon, a stopped rollout held at its last good frame, as
    validation and evaluate.py score it), ``rollout_mse_first`` (the first ``horizon`` steps, NaN if the rollout
    stopped before) and ``survived_steps`` compare like with like. ``wall_projection``: predicted positions are
    clamped into the box each step (``rollout``), so a model that pushes particles through a wall is still
    compared over the whole trajectory."""
    positions, types = traj["positions"], traj["particle_type"]
    material = traj["material"][None] if traj["material"].numel() else None
    length = model.config.input_sequence_length
    result = rollout(model, positions, types, torch.zeros(positions.shape[1], dtype=torch.long), material,
                     wall_projection=wall_projection)  # fmt: skip
    pred, truth, types_np = result.positions.numpy(), positions.numpy(), types.numpy()
    row = _rollout_row(pred, truth, types_np, length, float(traj["frame_dt"]), horizon)
    row["rollout_mse_full"] = full_horizon_metrics(result, truth, length, types_np)["rollout_mse"]
    row |= one_step_errors(model, positions, types, material, one_step_frames)
    row["failed_at_step"] = None if result.failure is None else int(result.failure["step"])
    return row


def _rollout_row(pred: np.ndarray, truth: np.ndarray, types: np.ndarray, length: int, frame_dt: float,
                 horizon: int) -> dict[str, Any]:  # fmt: skip
    """The rollout's numbers shared by a GNS and a naive simulator (``pred`` may stop before ``truth`` ends)."""
    row: dict[str, Any] = trajectory_metrics(pred, truth, length, types)
    row["survived_steps"] = len(pred) - length
    first = trajectory_metrics(pred[: length + horizon], truth, length, types)
    row["rollout_mse_first"] = first["rollout_mse"] if row["survived_steps"] >= horizon else float("nan")
    energy = energy_errors(pred, truth[: len(pred)], frame_dt, mask=types != KINEMATIC_TYPE)
    row |= {"kinetic_energy_error": energy["kinetic_mean"], "potential_energy_error": energy["potential_mean"]}
    runout_t, _ = runout_and_height(truth, types)
    runout_p, _ = runout_and_height(pred, types)
    row["final_runout_error"] = float(abs(runout_p[-1] - runout_t[len(runout_p) - 1]) / runout_t[0])
    full = len(pred) >= len(truth)  # the field's figure, |L_GNS - L_MPM| / L_MPM at the end (evaluation.bar_metrics)
    row["deposit_length_error"] = float(abs(runout_p[-1] - runout_t[-1]) / runout_t[-1]) if full else float("nan")
    return row | {"_prediction": pred, "_energy": energy}


NAIVE = {"frozen": "frozen", "constant velocity": "constant_velocity"}  # label -> evaluation.baseline_rollouts key


def naive_rows(traj: Mapping[str, Any], input_length: int, horizon: int = 100) -> dict[str, dict[str, Any]]:
    """The naive simulators' numbers on one trajectory, by label. They see the same first ``input_length`` frames
    as a GNS and never leave the box in a way that stops them; their one-step acceleration MSE is not defined
    here (NaN): they are rollout baselines."""
    truth, types = traj["positions"].numpy(), traj["particle_type"].numpy()
    rollouts = baseline_rollouts(truth, input_length)
    out = {}
    for label, key in NAIVE.items():
        row = _rollout_row(rollouts[key], truth, types, input_length, float(traj["frame_dt"]), horizon)
        out[label] = row | {"rollout_mse_full": row["rollout_mse"], "one_step_acc_mse": float("nan"),
                            "one_step_pos_mse": float("nan"), "failed_at_step": None}  # fmt: skip
    return out


METRICS = ("rollout_mse", "rollout_mse_full", "rollout_mse_first", "survived_steps", "one_step_acc_mse",
           "kinetic_energy_error", "potential_energy_error", "final_runout_error", "deposit_length_error")


def _label(value: Any) -> str:
    return "/".join(f"{v:g}" for v in np.atleast_1d(value))


def seed_matrix(rows: Sequence[Mapping[str, Any]], metric: str, columns: Sequence[str] | None = None) -> np.ndarray:
    """``metric`` of one (method, material) group as [seeds, trajectories] (NaN where a cell is missing), the
    layout ``matgns.stats`` resamples; rows without a ``seed`` are seed 0. ``columns``: these trajectories in this
    order (another method's, for a paired comparison; rows of other trajectories left out)."""
    seeds = sorted({float(r.get("seed") or 0) for r in rows})
    names = list(columns) if columns is not None else list(dict.fromkeys(r["trajectory"] for r in rows))
    out = np.full((len(seeds), len(names)), np.nan)
    for r in (r for r in rows if r["trajectory"] in names):
        value = r.get(metric)
        out[seeds.index(float(r.get("seed") or 0)), names.index(r["trajectory"])] = np.nan if value is None else value
    return out


def summarise(rows: Sequence[Mapping[str, Any]]) -> list[dict[str, Any]]:
    """Per (method, material): the number of trajectories and seeds, and for every metric the median, quartiles
    and bootstrap 95 % interval of the median (over seeds and trajectories, ``matgns.stats.bootstrap_median``)."""
    groups: dict[tuple, list[Mapping[str, Any]]] = {}
    for r in rows:
        groups.setdefault((r["method"], _label(r["material"]), r["category"]), []).append(r)
    out = []
    for (method, material, category), rs in groups.items():
        seeds = len({float(r.get("seed") or 0) for r in rs})
        entry: dict[str, Any] = {"method": method, "material": material, "category": category,
                                 "n": len({r["trajectory"] for r in rs}), "seeds": seeds,
                                 "failed": sum(r["failed_at_step"] is not None for r in rs)}  # fmt: skip
        for m in METRICS:
            if not any(m in r for r in rs):  # a table written before the metric existed
                continue
            values = seed_matrix(rs, m)
            finite = np.isfinite(values).any()
            q25, q50, q75 = np.nanpercentile(values, [25, 50, 75]) if finite else [np.nan] * 3
            _, low, high = bootstrap_median(values) if finite else (np.nan,) * 3
            entry |= {f"{m}_median": float(q50), f"{m}_q25": float(q25), f"{m}_q75": float(q75),
                      f"{m}_ci_low": float(low), f"{m}_ci_high": float(high)}  # fmt: skip
        out.append(entry)
    return out


def _write_csv(path: Path, rows: Sequence[Mapping[str, Any]]) -> Path:
    public = [{k: v for k, v in r.items() if not k.startswith("_")} for r in rows]
    fields = list(dict.fromkeys(k for r in public for k in r))

    def write(tmp: Path) -> None:
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=fields)
            writer.writeheader()
            writer.writerows(public)

    return atomic_write(path, write)


def markdown_table(summary: Sequence[Mapping[str, Any]], metric: str = "rollout_mse") -> str:
    """Materials as rows, methods as columns: median [q25, q75] of ``metric``, and where the summary has it the
    bootstrap 95 % interval of the median and the number of seeds."""
    methods = list(dict.fromkeys(s["method"] for s in summary))
    materials = list(dict.fromkeys((s["material"], s["category"]) for s in summary))
    cell = {(s["method"], s["material"]): s for s in summary}
    lines = [f"| material | category | {' | '.join(methods)} |", "|---|---|" + "---:|" * len(methods)]
    for material, category in materials:
        vals = []
        for m in methods:
            s = cell.get((m, material))
            if s is None or f"{metric}_median" not in s:
                vals.append("-")
                continue
            text = f"{s[f'{metric}_median']:.3g} [{s[f'{metric}_q25']:.2g}, {s[f'{metric}_q75']:.2g}]"
            if f"{metric}_ci_low" in s:
                text += f" CI {s[f'{metric}_ci_low']:.2g}-{s[f'{metric}_ci_high']:.2g}"
            if s.get("seeds", 1) > 1:
                text += f" ({s['seeds']} seeds)"
            vals.append(text + (f" ({s['failed']} failed)" if s["failed"] else ""))
        lines.append(f"| {material} | {category} | {' | '.join(vals)} |")
    return "\n".join(lines) + "\n"


def plot_boxes(rows: Sequence[Mapping[str, Any]], path: Path, metric: str = "rollout_mse", unit: str = "m^2") -> Path:
    """Box plots per material (x, shaded by category), methods side by side (colours)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure
    from matplotlib.patches import Patch

    methods = list(dict.fromkeys(r["method"] for r in rows))
    materials = sorted(dict.fromkeys((tuple(np.atleast_1d(r["material"])), r["category"]) for r in rows))
    width = 0.8 / max(1, len(methods))
    fig = Figure(figsize=(max(6.0, 1.1 * len(materials) * max(1, len(methods)) ** 0.5), 4.2), layout="constrained")
    FigureCanvasAgg(fig)
    ax = fig.subplots()
    for i, (material, category) in enumerate(materials):
        ax.axvspan(i - 0.45, i + 0.45, color=CATEGORY_COLORS.get(category, "#eeeeee"), zorder=0)
        for j, method in enumerate(methods):
            vals = [r[metric] for r in rows if r["method"] == method and tuple(np.atleast_1d(r["material"])) == material
                    and np.isfinite(r[metric])]  # fmt: skip
            if not vals:
                continue
            box = ax.boxplot(vals, positions=[i - 0.4 + width * (j + 0.5)], widths=width * 0.85, patch_artist=True,
                             showfliers=False,
                             medianprops={"color": "black"})  # fmt: skip
            for patch in box["boxes"]:
                patch.set_facecolor(f"C{j % 10}")
            # the points themselves (every column and seed): with a few values a box alone hides how few they are
            x = i - 0.4 + width * (j + 0.5) + np.linspace(-0.25, 0.25, len(vals)) * width
            ax.scatter(x, vals, s=5, color="black", alpha=0.6, zorder=3, linewidths=0)
    ax.set_xticks(range(len(materials)), [_label(m) for m, _ in materials])
    ax.set(yscale="log", ylabel=f"{metric} ({unit})", xlabel="material")
    handles = [Patch(color=f"C{j % 10}", label=m) for j, m in enumerate(methods)]
    handles += [Patch(color=CATEGORY_COLORS[c], label=c) for c in CATEGORY_COLORS if any(c == m[1] for m in materials)]
    ax.legend(handles=handles, fontsize=7, ncols=2)
    with atomic_path(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=130)
    return path


def plot_energy(rows: Sequence[Mapping[str, Any]], trajectories: Mapping[str, Mapping[str, Any]], path: Path) -> Path:
    """Mean normalised |E_pred - E_true| / E_p(0) over t / tau_c per method and category (the energy figure)."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    fig = Figure(figsize=(10, 4), layout="constrained")
    FigureCanvasAgg(fig)
    ax_p, ax_k = fig.subplots(1, 2)
    methods = list(dict.fromkeys(r["method"] for r in rows))
    styles = {"source": "-", "interpolated": "--", "extrapolated": ":", "pretraining": "-.", "other": "-"}
    for j, method in enumerate(methods):
        for category in dict.fromkeys(r["category"] for r in rows):
            sel = [r for r in rows if r["method"] == method and r["category"] == category]
            if not sel:
                continue
            n = min(len(r["_energy"]["potential"]) for r in sel)
            item = trajectories[sel[0]["trajectory"]]
            t = (np.arange(n) + 1) * float(item["frame_dt"]) / float(item["tau_c"])
            for ax, key in ((ax_p, "potential"), (ax_k, "kinetic")):
                ax.plot(t, np.mean([r["_energy"][key][:n] for r in sel], axis=0), color=f"C{j % 10}",
                        ls=styles.get(category, "-"), label=f"{method} ({category})")  # fmt: skip
    for ax, key in ((ax_p, "potential"), (ax_k, "kinetic")):
        ax.set(xlabel="t / tau_c", ylabel=f"|E_{key[0]},pred - E_{key[0]},true| / E_p(0)", title=f"{key} energy")
        ax.grid(alpha=0.3)
    ax_p.legend(fontsize=6)
    with atomic_path(path, keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=130)
    return path


def plot_qualitative(rows: Sequence[Mapping[str, Any]], item: Mapping[str, Any], path: Path,
                     times: Sequence[float]) -> Path:  # fmt: skip
    """Ground truth and every method's rollout of one trajectory at ``times`` (t / tau_c), coloured by speed."""
    from matgns.viz import snapshot_grid

    name = item["name"]
    types = item["particle_type"].numpy()
    scene = {"H0": float(item["tau_c"]) ** 2 * 9.81, "g": 9.81, "frame_dt": float(item["frame_dt"])}
    truth = item["positions"].numpy()
    trajs = [Trajectory("MPM", truth, types, scene=scene)]
    trajs += [Trajectory(r["method"], r["_prediction"], types, scene=scene) for r in rows
              if r["trajectory"] == name and not r.get("seed") and r["method"] not in NAIVE]  # seed 0, learned ones
    reach = min(t.num_frames for t in trajs) * float(item["frame_dt"]) / float(item["tau_c"])
    return snapshot_grid(trajs, path, times=[t for t in times if t <= reach] or [0.0],
                         labels=[t.name for t in trajs])  # fmt: skip


def write_report(rows: Sequence[Mapping[str, Any]], trajectories: Mapping[str, Mapping[str, Any]], out_dir: Path,
                 qualitative: str | None, times: Sequence[float], horizon: int = 100) -> dict[str, Path]:  # fmt: skip
    """materials.csv (per trajectory), materials_summary.csv / .json, materials.md, and the figures."""
    summary = summarise(rows)
    paths = {"csv": _write_csv(out_dir / "materials.csv", rows),
             "summary_csv": _write_csv(out_dir / "materials_summary.csv", summary),
             "json": write_json(out_dir / "materials_summary.json", summary)}  # fmt: skip
    text = ("# Rollout MSE per material (m^2) over the reached steps (up to a particle leaving the box): median [25th, "
            "75th percentile] and the bootstrap 95 % interval of the median (seeds and columns resampled)\n\n"
            + markdown_table(summary))
    text += ("\n# Rollout MSE over the whole horizon (m^2; a stopped rollout held at its last frame)\n\n"
             + markdown_table(summary, "rollout_mse_full"))
    text += "\n# Deposit-length error |L - L_MPM| / L_MPM at the end (rollouts that reached it)\n\n" + markdown_table(
        summary, "deposit_length_error")
    text += (f"\n# Rollout MSE over the first {horizon} steps (m^2; rollouts that got that far)\n\n"
             + markdown_table(summary, "rollout_mse_first"))
    text += "\n# Steps before a particle left the box (the whole rollout if none did)\n\n" + markdown_table(
        summary, "survived_steps")
    text += "\n# One-step acceleration MSE (normalised)\n\n" + markdown_table(summary, "one_step_acc_mse")
    text += "\n# Normalised potential-energy error (mean over the rollout)\n\n" + markdown_table(
        summary, "potential_energy_error")
    paths["md"] = atomic_write(out_dir / "materials.md", lambda tmp: tmp.write_text(text))
    paths["boxes"] = plot_boxes(rows, out_dir / "materials_rollout_mse.png")
    paths["boxes_first"] = plot_boxes(rows, out_dir / "materials_rollout_mse_first.png", "rollout_mse_first")
    paths["one_step"] = plot_boxes(rows, out_dir / "materials_one_step_acc_mse.png", "one_step_acc_mse", "normalised")
    paths["energy"] = plot_energy(rows, trajectories, out_dir / "materials_energy.png")
    if qualitative is not None:
        paths["qualitative"] = plot_qualitative(rows, trajectories[qualitative], out_dir / "materials_qualitative.png",
                                                times)  # fmt: skip
    return paths
