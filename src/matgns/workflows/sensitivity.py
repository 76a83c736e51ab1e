"""Layer sensitivity: where a full fine-tuning moved the pretrained parameters (the paper's update CDF).

From a pretrained and a fine-tuned state dict: per-parameter update magnitude |delta theta|, its cumulative
distribution overall and per component (encoder, each block's edge and node MLP, decoder), the fraction of
parameters that carries a given share (85 %) of the total update, and each component's share of the update.
"""

from __future__ import annotations

import csv
import json
import re
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np
import torch
from scipy.special import ndtri

from matgns.atomic import atomic_path, atomic_write
from matgns.lit.checkpoints import load_state  # noqa: F401  (the checkpoints' weights, as the notebooks load them)


def component_of(name: str) -> str:
    """``processor.3.edge_mlp.linears.1.weight`` -> ``block3.edge``; encoders, embedding and decoder by name."""
    name = name.removeprefix("gns.")
    match = re.match(r"processor\.(\d+)\.(edge|node)_mlp\.", name)
    if match:
        return f"block{int(match.group(1))}.{match.group(2)}"
    for prefix, label in (("node_encoder", "encoder.node"), ("edge_encoder", "encoder.edge"),
                          ("type_embedding", "encoder.embedding"), ("decoder", "decoder")):  # fmt: skip
        if name.startswith(prefix):
            return label
    return "other"


State = Mapping[str, torch.Tensor]


def update_magnitudes(pretrained: State, tuned: State) -> dict[str, np.ndarray]:
    """|delta theta| per component (flattened), over the parameters both state dicts share."""
    shared = sorted(k for k in pretrained if k in tuned and torch.is_floating_point(pretrained[k])
                    and not k.startswith(("gns.film.", "film.")) and pretrained[k].shape == tuned[k].shape
                    and not k.endswith(("vel_mean", "vel_std", "acc_mean", "acc_std", "bounds")))  # fmt: skip
    if not shared:
        raise ValueError("the two checkpoints share no parameter of the same shape")
    out: dict[str, list[np.ndarray]] = {}
    for k in shared:
        delta = (tuned[k].double() - pretrained[k].double()).abs().flatten().numpy()
        out.setdefault(component_of(k), []).append(delta)
    return {c: np.concatenate(v) for c, v in out.items()}


def concentration(delta: np.ndarray, share: float = 0.85) -> float:
    """Smallest fraction of parameters whose updates add up to ``share`` of the total update."""
    if delta.sum() == 0:
        return 0.0
    ordered = np.sort(delta)[::-1]
    k = int(np.searchsorted(np.cumsum(ordered), share * ordered.sum())) + 1
    return k / len(ordered)


def analyse(pretrained: State, tuned: State, share: float = 0.85) -> dict[str, Any]:
    by_component = update_magnitudes(pretrained, tuned)
    everything = np.concatenate(list(by_component.values()))
    total = float(everything.sum())
    components = {
        c: {"parameters": int(len(d)), "update_share": float(d.sum() / total) if total else 0.0,
            "mean_update": float(d.mean()), "fraction_for_share": concentration(d, share)}
        for c, d in sorted(by_component.items(), key=lambda kv: _order(kv[0]))
    }  # fmt: skip
    return {"share": share, "parameters": int(len(everything)), "total_update": total,
            "fraction_for_share": concentration(everything, share), "components": components,
            "_deltas": by_component}  # fmt: skip


def _order(component: str) -> tuple:
    if component.startswith("encoder"):
        return (0, component)
    if component.startswith("block"):
        k, kind = component[5:].split(".")
        return (1, int(k), kind)
    return (2, component)


def write_report(result: Mapping[str, Any], out_dir: str | Path) -> dict[str, Path]:
    """``sensitivity.json``, ``sensitivity.csv`` (one row per component) and ``sensitivity_cdf.png``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    out = Path(out_dir)
    public = {k: v for k, v in result.items() if not k.startswith("_")}
    paths = {"json": out / "sensitivity.json", "csv": out / "sensitivity.csv", "png": out / "sensitivity_cdf.png"}
    atomic_write(paths["json"], lambda p: p.write_text(json.dumps(public, indent=1)))

    def write_csv(tmp: Path) -> None:
        with open(tmp, "w", newline="") as f:
            writer = csv.writer(f)
            writer.writerow(["component", "parameters", "update_share", "mean_update", "fraction_for_share"])
            for c, row in result["components"].items():
                keys = ("parameters", "update_share", "mean_update", "fraction_for_share")
                writer.writerow([c, *(row[k] for k in keys)])

    atomic_write(paths["csv"], write_csv)
    fig = Figure(figsize=(10, 4), layout="constrained")
    FigureCanvasAgg(fig)
    ax_cdf, ax_share = fig.subplots(1, 2)
    # The finding's own picture: the share of the total update carried by the largest-moving fraction of the
    # parameters (a Lorenz curve), against what equally spread (Gaussian) updates would give.
    groups: dict[str, list[np.ndarray]] = {"all": list(result["_deltas"].values())}
    for c, d in result["_deltas"].items():
        groups.setdefault("processor" if c.startswith("block") else c.split(".")[0], []).append(d)
    for key, arrays in groups.items():
        d = np.sort(np.abs(np.concatenate(arrays)))[::-1]
        fraction = np.arange(1, len(d) + 1) / len(d)
        ax_cdf.plot(fraction, np.cumsum(d) / max(float(d.sum()), 1e-30), label=key, lw=2 if key == "all" else 1)
    f = np.logspace(-4, 0, 200)
    ax_cdf.plot(f, np.exp(-0.5 * ndtri(1 - f / 2) ** 2), "k:", label="Gaussian updates")
    share, found = float(result["share"]), float(result["fraction_for_share"])
    ax_cdf.axhline(share, color="0.6", lw=0.8)
    ax_cdf.plot([found], [share], "ko", ms=4)
    ax_cdf.plot([0.0628], [0.85], "r*", ms=9, label="the paper: 6.28 % carry 85 %")
    ax_cdf.set(xscale="log", xlim=(1e-4, 1), ylim=(0, 1.02), xlabel="fraction of the parameters (largest |delta theta| "
               "first)", ylabel="share of the total update",
               title=f"{100 * found:.2f} % of the parameters carry {100 * share:.0f} % of the update")  # fmt: skip
    ax_cdf.legend(fontsize=7, loc="upper left")
    names = list(result["components"])
    ax_share.bar(range(len(names)), [result["components"][c]["update_share"] for c in names])
    ax_share.set_xticks(range(len(names)), names, rotation=90, fontsize=6)
    ax_share.set(ylabel="share of the total update", title="by component")
    with atomic_path(paths["png"], keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=120)
    return paths
