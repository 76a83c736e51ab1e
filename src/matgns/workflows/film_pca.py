"""PCA of FiLM's modulation parameters (gamma, beta) over a continuous sweep of the material (the paper's figure).

For every material value of the sweep and every particle state of a few held trajectories, the FiLM model's
forward pass records the (gamma, beta) of each conditioned layer; for each block and each function (edge MLP,
node MLP) the rows (particles or edges, subsampled) of layers 2 and 3 are concatenated and projected onto
their first two principal components, coloured by the material value. Smooth, ordered bands mean the
conditioner turns the material into a continuous modulation that also depends on the particle state.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from matgns.atomic import atomic_path, write_json


def pca(x: np.ndarray, components: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Projections [rows, components] of the centred rows of ``x`` and the explained-variance ratios of
    all principal components (descending, summing to 1 unless ``x`` is constant)."""
    if x.ndim != 2 or len(x) < 2:
        raise ValueError(f"PCA needs a [rows >= 2, features] matrix; got shape {x.shape}")
    centred = x - x.mean(axis=0, keepdims=True)
    _, s, vt = np.linalg.svd(centred, full_matrices=False)
    var = s**2
    ratio = var / var.sum() if var.sum() > 0 else np.zeros_like(var)
    k = min(components, vt.shape[0])
    return centred @ vt[:k].T, ratio


def collect_modulations(model, states: Sequence[Mapping[str, torch.Tensor]], kappas: torch.Tensor,
                        rows_per_state: int = 32, seed: int = 0) -> dict[str, dict[str, np.ndarray]]:  # fmt: skip
    """Per ``block{k}.{edge|node}``: ``features`` [points, 4 * width] (gamma and beta of layers 2 and 3 for the
    same rows) and ``kappa_index`` [points] (which sweep value each point belongs to).

    ``states``: dicts with ``position_seq`` [N, 6, D] and ``particle_type`` [N]; ``kappas``: [K, kappa_dim]
    normalised. The same rows of each state are kept for every kappa, so the plot compares like with like.
    """
    rng = np.random.default_rng(seed)
    out: dict[str, dict[str, list]] = {}
    model.eval()
    for s, state in enumerate(states):
        seq, types = state["position_seq"], state["particle_type"]
        batch = torch.zeros(len(types), dtype=torch.long)
        chosen: dict[str, np.ndarray] = {}
        for k in range(len(kappas)):
            with torch.no_grad(), model.recording() as records:
                model(seq, types, batch, kappas[k : k + 1])
            grouped: dict[str, list[torch.Tensor]] = {}
            for r in sorted(records, key=lambda r: (r["block"], r["kind"], r["layer"])):
                grouped.setdefault(f"block{r['block']}.{r['kind']}", []).extend([r["gamma"], r["beta"]])
            for name, parts in grouped.items():
                feats = torch.cat(parts, dim=-1).numpy()
                if name not in chosen:  # fixed per state (same rows for every kappa)
                    n = len(feats)
                    chosen[name] = np.sort(rng.choice(n, size=min(rows_per_state, n), replace=False))
                entry = out.setdefault(name, {"features": [], "kappa_index": [], "state": []})
                entry["features"].append(feats[chosen[name]])
                entry["kappa_index"].append(np.full(len(chosen[name]), k))
                entry["state"].append(np.full(len(chosen[name]), s))
    return {name: {key: np.concatenate(v) for key, v in entry.items()} for name, entry in out.items()}


def analyse(modulations: Mapping[str, Mapping[str, np.ndarray]], values: np.ndarray) -> dict[str, Any]:
    """PCA per block and function: projections, explained variance, and how ordered PC1 is by the material
    (|Spearman rho| of PC1 against the material value over the points)."""
    from scipy.stats import spearmanr

    result: dict[str, Any] = {}
    for name, entry in modulations.items():
        proj, ratio = pca(entry["features"], 2)
        material = values[entry["kappa_index"]]
        rho = spearmanr(proj[:, 0], material).statistic if np.ptp(material) > 0 and np.ptp(proj[:, 0]) > 0 else 0.0
        result[name] = {"projection": proj, "material": material, "explained_variance": ratio[:2].tolist(),
                        "pc1_material_rank_correlation": abs(float(rho)), "points": int(len(proj))}  # fmt: skip
    return result


def write_report(result: Mapping[str, Any], out_dir: Path, label: str) -> dict[str, Path]:
    """``film_pca.png`` (one panel per block and function), ``film_pca.json`` and ``film_pca.npz``."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    names = sorted(result, key=lambda n: (int(n.split(".")[0][5:]), n.split(".")[1]))
    blocks = sorted({n.split(".")[0] for n in names}, key=lambda b: int(b[5:]))
    fig = Figure(figsize=(7.0, 3.0 * len(blocks)), layout="constrained")
    FigureCanvasAgg(fig)
    axes = np.atleast_2d(fig.subplots(len(blocks), 2, squeeze=False))
    mappable = None
    for name in names:
        block, kind = name.split(".")
        ax = axes[blocks.index(block), 0 if kind == "edge" else 1]
        r = result[name]
        mappable = ax.scatter(r["projection"][:, 0], r["projection"][:, 1], c=r["material"], s=4, cmap="viridis")
        ev = r["explained_variance"]
        ax.set_title(f"block {int(block[5:]) + 1} {kind} (PC1 {100 * ev[0]:.1f} %, PC2 {100 * ev[1]:.1f} %)",
                     fontsize=9)  # fmt: skip
        ax.set(xlabel="PC1", ylabel="PC2")
    if mappable is not None:
        fig.colorbar(mappable, ax=axes.ravel().tolist(), label=label)
    paths = {"png": out_dir / "film_pca.png", "json": out_dir / "film_pca.json", "npz": out_dir / "film_pca.npz"}
    with atomic_path(paths["png"], keep_suffix=True) as tmp:
        fig.savefig(tmp, dpi=130)
    write_json(paths["json"], {n: {k: v for k, v in result[n].items() if k not in ("projection", "material")}
                               for n in names} | {"material_label": label})  # fmt: skip
    with atomic_path(paths["npz"], keep_suffix=True) as tmp:
        np.savez_compressed(tmp, **{f"{n}/{k}": result[n][k] for n in names for k in ("projection", "material")})
    return paths
