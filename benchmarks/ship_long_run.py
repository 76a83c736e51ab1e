"""A checkpoint of the long pretraining (issue 24) as matgns's shipped pretrained model, chosen on validation.

  python benchmarks/pretrain_curve.py evaluate CKPT... --split valid   # each candidate on the 8 validation columns
  python benchmarks/pretrain_curve.py evaluate CKPT...                 # and on the bar's splits (test, shapes)
  python benchmarks/ship_long_run.py choose                            # the rule's pick, with the candidates' table
  python benchmarks/ship_long_run.py ship CKPT                         # src/matgns/pretrained/gns_cpu_phi30.ckpt + .md

The rule is the training's own best-checkpoint rule (``val/checkpoint_score``): the fewest validation rollouts
leaving the box, then the lowest validation rollout MSE. The test and held-out-shape numbers go on the card; they
never choose. ``ship`` refuses a checkpoint that is not the rule's pick (``--not-the-pick`` says why one ships
anyway, and the card records it).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path
from typing import Any

sys.path.insert(0, str(Path(__file__).resolve().parent))

from pretrain_curve import OUT, SHIPPED_SAMPLES, _inside, _reached_deposit, checkpoint_step, needed, points  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
DATA = ROOT / "data" / "pretrain_cpu"
REFERENCE = ("test", "traj_00000", 32)  # split, trajectory, one-step frames of the card's reference metrics


def _records(folder: Path) -> list[tuple[str, dict[str, Any]]]:
    """(split, record) of every evaluated point in ``folder``: snapshots (``step_*``) and best checkpoints."""
    return [(split, r) for label in ("step", "best") for split, records in points(folder, label).items()
            for r in records]  # fmt: skip


def candidates(out: Path = OUT, validation: Path | None = None) -> list[dict[str, Any]]:
    """Every step of the long run evaluated on validation, test and shapes, with its rule key. By step, not by
    file: a snapshot and its kept weights (``pretrain_curve.py keep``) are one candidate. ``validation``: a folder
    of other validation points (e.g. ``valid_strat``) ranked instead of the training's validation split."""
    by_step: dict[int, dict[str, Any]] = {}
    for split, r in _records(out):
        by_step.setdefault(int(r["step"]), {"step": int(r["step"])})[split] = r
    if validation is not None:
        for row in by_step.values():
            row.pop("valid", None)
        for _, r in _records(validation):
            if int(r["step"]) in by_step:
                by_step[int(r["step"])]["valid"] = r
    rows = []
    for row in by_step.values():
        if not {"valid", "test", "shapes"} <= set(row):
            continue
        valid = row["valid"]
        n = len(valid["trajectories"] or [])
        row |= {"valid_out_of_box": n - _inside(valid), "valid_n": n,
                "valid_rollout_mse": float(valid["summary"]["rollout_mse"])}  # fmt: skip
        rows.append(row)
    import torch

    from matgns.lit.module import checkpoint_score  # the training's own rule, not a copy of it

    return sorted(rows, key=lambda r: float(checkpoint_score(torch.tensor(float(r["valid_out_of_box"])),
                                                             torch.tensor(r["valid_rollout_mse"]))))  # fmt: skip


def table(rows: list[dict[str, Any]]) -> str:
    head = ["step", "samples", "valid: left the box (of 8)", "valid rollout MSE", "test: in the box (of 12)",
            "test rollout MSE", "test deposit error, median (n reached)", "shapes: in the box (of 5)"]  # fmt: skip
    lines = ["| " + " | ".join(head) + " |", "|" + "---:|" * len(head)]
    for k, r in enumerate(rows):
        pick = " (pick)" if k == 0 else ""
        lines.append(f"| {r['step']:,}{pick} | {r['valid']['samples']:,} | {r['valid_out_of_box']} | "
                     f"{r['valid_rollout_mse']:.3g} | {_inside(r['test'])} | "
                     f"{float(r['test']['summary']['rollout_mse']):.3g} | {_reached_deposit(r['test'])} | "
                     f"{_inside(r['shapes'])} |")  # fmt: skip
    return "\n".join(lines) + "\n"


def reference_batch() -> tuple[dict[str, Any], list[dict[str, Any]]]:
    """The solver and the one scene of the card's reference trajectory, from the dataset file's attributes: with
    ``scene_time_step=per_scene`` a scene simulated alone is bit-identical to its generation batch."""
    import h5py

    split, name, _ = REFERENCE
    with h5py.File(DATA / f"{split}.h5") as f:
        solver = json.loads(f.attrs["metadata"])["solver"]
        scene = dict(f[name]["scene"].attrs)
        material = {k: float(v) for k, v in f[name]["material"].attrs.items()}
    if solver.get("scene_time_step") != "per_scene":
        raise ValueError(f"{DATA}: scene_time_step={solver.get('scene_time_step')!r}; the card's one-scene batch "
                         "needs per_scene (regenerate: python generate.py)")  # fmt: skip
    fields = {"width": float(scene["L0"]), "height": float(scene["H0"]), "x0": float(scene["x0"]),
              "cell_size": float(scene["cell_size"]), "particles_per_cell": int(scene["particles_per_cell"]),
              "jitter": float(scene["jitter"]), "seed": int(scene["seed"]),
              "domain": [float(scene["domain_x"]), float(scene["domain_y"])]}  # fmt: skip
    return solver, [{"split": split, "name": name, "scene": fields, "material": material}]


def _number(value: Any, scale: float = 1.0, spec: str = ".3g", unit: str = "") -> str:
    """A card's number, or a dash where the split has none (NaN: a rollout stopped outside the box)."""
    v = float("nan") if value is None else float(value)
    return "-" if math.isnan(v) else f"{scale * v:{spec}}{unit}"


def card_text(card: dict[str, Any], rows: list[dict[str, Any]], parameters: int) -> str:
    t, s = card["metrics"]["test"], card["metrics"]["shapes"]
    ref = card["reference_trajectory"]
    lines = [
        "# gns_cpu_phi30.ckpt: the shipped cpu-scale pretrained GNS", "",
        "Material phi = 30 deg, c = 0.1 kPa (the pretraining preset `data=pretrain`), `scale=cpu`: latent 64, 10 "
        f"message-passing blocks, {parameters:,} parameters, frames {card['dataset']['frame_dt']} s apart. Weights "
        "and normalisation statistics only (`torch.load(path, weights_only=True)`); every task opens it like any "
        "checkpoint, and `model.pretrained=shipped` names it.", "",
        f"- trained by: `{card['train_command']}`: step {card['source']['step']:,} of the long run "
        f"({card['source']['samples']:,} samples, {card['source']['samples'] / SHIPPED_SAMPLES:.2g}x the 88K of "
        "the model shipped before it), on the fixed ground truth (`mpm.wall_normal_transfer=pic`, per-scene time "
        "steps)",
        f"- dataset plan sha256: `{card['dataset']['plan_sha256']}` ({card['dataset']['counts']} trajectories)",
        f"- source checkpoint sha256: `{card['source']['sha256']}`",
        f"- chosen by: {card['selection']['rule']}" + (f" **Not the pick:** {card['selection']['not_the_pick']}"
                                                        if card["selection"].get("not_the_pick") else ""),
        f"- reference one-step metrics on {ref['split']}/{ref['name']} ({ref['one_step_frames']} frames, float32; "
        "tests/test_shipped_model.py regenerates it with the MPM): acceleration MSE "
        f"{ref['one_step_acc_mse']:.6g}, position MSE {ref['one_step_pos_mse']:.6g}", "",
        "## The bar (issue 24), without the wall projection", "",
        "| split | in the box, full length | deposit-length error median / worst | height error median | "
        "rollout MSE | frozen / GNS | constant velocity / GNS |", "|---|---:|---:|---:|---:|---:|---:|",
    ]  # fmt: skip
    for name, r in (("test (12 columns)", t), ("held-out shapes (5)", s)):
        m = r["summary"]
        lines.append(f"| {name} | {_inside(r)} of {len(r['trajectories'])} | "
                     f"{_number(m['deposit_length_error_median'], 100, '.1f', ' %')} / "
                     f"{_number(m['deposit_length_error_worst'], 100, '.1f', ' %')} | "
                     f"{_number(m['deposit_height_error_median'], 100, '.1f', ' %')} | "
                     f"{_number(m['rollout_mse'])} | {_number(m['frozen_mse_over_gns'])} | "
                     f"{_number(m['constant_velocity_mse_over_gns'])} |")  # fmt: skip
    lines += ["", "A dash: a rollout stopped after leaving the box, so the split has no deposit to compare; "
              f"over the test rollouts that reached the end: {_reached_deposit(t)}. The bar: every rollout "
              "inside, 5 % / 10 % / 5 %, and 10x below both baselines.", "",
              "## The candidates (`python benchmarks/ship_long_run.py choose`)", "", table(rows),
              "The accuracy against training samples: docs/gns.md, `python benchmarks/pretrain_curve.py plot`."]
    curve = points(OUT)
    if curve:
        lines += ["", "## What the curve says the bar would need (`pretrain_curve.py plot`)", "",
                  "Power laws in samples fitted to the long run's evaluated points (bootstrap over the points), "
                  "extrapolated to the bar: an order of magnitude, not a prediction.", "", needed(curve).rstrip()]
    return "\n".join(lines) + "\n"


def ship(ckpt: Path, rows: list[dict[str, Any]], not_the_pick: str | None) -> Path:
    import torch

    from matgns.lit.checkpoints import SHIPPED, file_sha256, load_module, write_shipped
    from matgns.workflows.evaluation import one_step_errors

    sha = file_sha256(ckpt)
    step = checkpoint_step(ckpt)
    chosen = next((r for r in rows if r["step"] == step), None)
    if chosen is None:
        raise SystemExit(f"{ckpt}: step {step} is not evaluated on valid, test and shapes (pretrain_curve.py "
                         "evaluate)")  # fmt: skip
    if chosen is not rows[0] and not not_the_pick:
        raise SystemExit(f"{ckpt} (step {chosen['step']}) is not the validation rule's pick (step {rows[0]['step']}"
                         "): ship the pick, or say why with --not-the-pick")  # fmt: skip
    import h5py
    import numpy as np

    split, name, frames = REFERENCE
    with h5py.File(DATA / f"{split}.h5") as f:
        meta = json.loads(f.attrs["metadata"])
        positions = torch.from_numpy(np.asarray(f[name]["positions"], dtype=np.float32))
        types = torch.from_numpy(np.asarray(f[name]["particle_type"], dtype=np.int64))
    model = load_module(ckpt).gns.eval()
    errors = one_step_errors(model, positions, types, None, frames)
    solver, batch = reference_batch()
    card = {"name": SHIPPED.stem, "train_command": "bash checkpoints/pretrain_long/run.sh",
            "source": {"checkpoint": ckpt.name, "sha256": sha, "step": chosen["step"],
                       "samples": chosen["valid"]["samples"]},
            "dataset": {"preset": "pretrain", "plan_sha256": meta["plan_sha256"], "frame_dt": meta["dt"],
                        "counts": meta.get("counts")},
            "selection": {"rule": "the fewest of the 8 validation rollouts leaving the box, then the lowest "
                                  "validation rollout MSE, among the checkpoints evaluated (the table below); test "
                                  "and held-out shapes were not used to choose.",
                          "not_the_pick": not_the_pick or "",
                          "candidates": [{"step": r["step"], "valid_out_of_box": r["valid_out_of_box"],
                                          "valid_rollout_mse": r["valid_rollout_mse"],
                                          "test_in_box": _inside(r["test"])} for r in rows]},
            "reference_trajectory": {"split": split, "name": name, "one_step_frames": frames,
                                     "one_step_acc_mse": errors["one_step_acc_mse"],
                                     "one_step_pos_mse": errors["one_step_pos_mse"], "solver": solver,
                                     "batch": batch},
            "metrics": {k: chosen[k]["summary"] for k in ("valid", "test", "shapes")}}  # fmt: skip
    write_shipped(ckpt, SHIPPED, card)
    parameters = sum(v.numel() for v in torch.load(SHIPPED, weights_only=True)["state_dict"].values())
    shown = card | {"metrics": {k: chosen[k] for k in ("test", "shapes")}}
    SHIPPED.with_suffix(".md").write_text(card_text(shown, rows, parameters))
    return SHIPPED


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True)
    c = sub.add_parser("choose", help="the candidates' table, the rule's pick first")
    c.add_argument("--validation", type=Path, default=None, metavar="DIR",
                   help="rank by other validation points (pretrain_curve.py evaluate --split valid_strat --out DIR): "
                        "what that split would pick; shipping keeps the training's validation split")  # fmt: skip
    s = sub.add_parser("ship", help="write the shipped model and its card from CKPT")
    s.add_argument("checkpoint", type=Path)
    s.add_argument("--not-the-pick", metavar="WHY", help="ship a checkpoint that is not the rule's pick, saying why")
    args = parser.parse_args()
    rows = candidates(validation=getattr(args, "validation", None))
    if not rows:
        print(f"no checkpoint evaluated on valid, test and shapes under {OUT}", file=sys.stderr)
        return 1
    print(table(rows))
    if args.command == "ship":
        if not args.checkpoint.is_file():
            parser.error(f"{args.checkpoint}: no such checkpoint")
        print(f"shipped {ship(args.checkpoint, rows, args.not_the_pick)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
