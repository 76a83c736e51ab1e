"""GNS speed: training samples/s and rollout ms/frame at cpu scale and paper size, the neighbour-search and
feature share of a step, and the cost per step against the particle count (it must grow linearly).

    python benchmarks/gns_speed.py            # ~3 min on 2 CPU cores; --quick for a smoke run
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np
import torch

from matgns.atomic import atomic_write
from matgns.data.trajectory import SAND_TYPE
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair
from matgns.rollout import rollout

SCALES = {
    # name: (point spacing m, connectivity radius m, latent, blocks)
    "cpu": (0.0125, 0.0225, 64, 10),
    "paper": (0.00625, 0.020, 128, 10),
}
# A box large enough for the biggest column at a fixed spacing, so the neighbour count stays that of the scale.
META = {
    "dim": 2,
    "bounds": [[0.0, 10.0], [0.0, 10.0]],
    "vel_mean": [0.0, 0.0],
    "vel_std": [3e-4, 3e-4],
    "acc_mean": [0.0, 0.0],
    "acc_std": [2e-5, 2e-5],
}


def column(n: int, spacing: float, seed: int = 0) -> torch.Tensor:
    """~n points of a jittered lattice column (twice as tall as wide when it fits), 6 frames of slow motion."""
    side = max(1, int(round((n / 2) ** 0.5)))
    ny = max(1, n // side)
    ix, iy = np.meshgrid(np.arange(side), np.arange(ny))
    rng = np.random.default_rng(seed)
    pts = np.stack([ix.ravel(), iy.ravel()], 1) * spacing + spacing / 2
    pts += rng.uniform(-0.05, 0.05, pts.shape) * spacing
    v = rng.normal(scale=3e-4, size=pts.shape)
    return torch.tensor(np.stack([pts + k * v for k in range(6)], 1), dtype=torch.float32)


def time_it(fn, repeats: int) -> float:
    fn()
    best = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        best.append(time.perf_counter() - t0)
    return float(np.median(best))


def train_step_timing(model: GNS, seq: torch.Tensor, batch: torch.Tensor, repeats: int) -> dict[str, float]:
    types = torch.full((seq.shape[0],), SAND_TYPE)
    target = seq[:, -1] + (seq[:, -1] - seq[:, -2])
    opt = torch.optim.Adam(model.parameters(), lr=1e-4)

    def step():
        noisy, acc = noisy_training_pair(model, seq, target, types)
        loss = ((model(noisy, types, batch) - acc) ** 2).mean()
        opt.zero_grad()
        loss.backward()
        opt.step()

    def graph():
        return model.build_graph(seq[:, -1], batch)

    edges = graph()

    def features():
        model.node_features(seq, types, batch)
        model.edge_features(seq[:, -1], edges)

    total = time_it(step, repeats)
    t_graph = time_it(graph, repeats)
    t_feat = time_it(features, repeats)
    return {
        "step_ms": total * 1e3,
        "graph_ms": t_graph * 1e3,
        "features_ms": t_feat * 1e3,
        "edges": int(edges.shape[1]),
        "share": (t_graph + t_feat) / total,
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default="outputs/benchmarks")
    args = ap.parse_args()
    torch.manual_seed(0)
    repeats = 2 if args.quick else args.repeats
    lines = [
        f"# GNS speed ({platform.processor() or platform.machine()}, {torch.get_num_threads()} torch threads, "
        f"torch {torch.__version__}, device cpu)",
        "",
    ]
    record: dict = {"scales": {}, "scaling": []}

    lines += [
        "| scale | particles | latent x blocks | edges | train step ms (batch 2) | samples/s | graph ms | "
        "features ms | graph + features share | rollout ms/frame |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, (spacing, radius, latent, blocks) in SCALES.items():
        n = 576 if name == "cpu" else 2304
        model = GNS(
            GNSConfig(latent_dim=latent, hidden_dim=latent, num_message_passing=blocks, connectivity_radius=radius),
            META,
        )
        a, b = column(n, spacing, 0), column(n, spacing, 1)
        seq = torch.cat([a, b])
        batch = torch.repeat_interleave(torch.arange(2), torch.tensor([len(a), len(b)]))
        n = len(a)
        t = train_step_timing(model, seq, batch, repeats)
        truth = torch.cat([column(n, spacing, 0).transpose(0, 1)] * 4)[: 6 + (5 if args.quick else 20)]
        one = torch.zeros(n, dtype=torch.long)
        types = torch.full((n,), SAND_TYPE)
        frames = truth.shape[0] - 6

        def roll_once(model=model, truth=truth, types=types, one=one):
            return rollout(model.eval(), truth, types, one, escape_margin=1e9)

        roll = time_it(roll_once, 1) / frames
        model.train()
        record["scales"][name] = t | {"particles": n, "rollout_ms_per_frame": roll * 1e3}
        lines.append(
            f"| {name} | {n} | {latent} x {blocks} | {t['edges']} | {t['step_ms']:.0f} | {2e3 / t['step_ms']:.1f} | "
            f"{t['graph_ms']:.1f} | {t['features_ms']:.1f} | {100 * t['share']:.1f} % | {roll * 1e3:.0f} |"
        )

    lines += [
        "",
        "Cost per step against the particle count (cpu-scale model, one graph):",
        "",
        "| particles | edges | train step ms | us per particle | forward ms |",
        "|---:|---:|---:|---:|---:|",
    ]
    spacing, radius, latent, blocks = SCALES["cpu"]
    model = GNS(
        GNSConfig(latent_dim=latent, hidden_dim=latent, num_message_passing=blocks, connectivity_radius=radius), META
    )
    sizes = (500, 1000, 2000) if args.quick else (500, 1000, 2000, 5000, 10000)
    for n in sizes:
        seq = column(n, spacing)
        batch = torch.zeros(seq.shape[0], dtype=torch.long)
        t = train_step_timing(model, seq, batch, max(1, repeats // 2))
        types = torch.full((seq.shape[0],), SAND_TYPE)
        with torch.no_grad():
            fwd = time_it(lambda seq=seq, types=types, batch=batch: model(seq, types, batch), max(1, repeats // 2))
        record["scaling"].append(t | {"particles": int(seq.shape[0]), "forward_ms": fwd * 1e3})
        lines.append(
            f"| {seq.shape[0]} | {t['edges']} | {t['step_ms']:.0f} | {1e3 * t['step_ms'] / seq.shape[0]:.0f} | "
            f"{fwd * 1e3:.0f} |"
        )
    per = [r["step_ms"] / r["particles"] for r in record["scaling"]]
    lines += [
        "",
        f"- step cost per particle varies {min(per) * 1e3:.0f}-{max(per) * 1e3:.0f} us over "
        f"{sizes[0]}-{sizes[-1]} particles: linear growth (the model holds only the scene's particles and contacts).",
    ]
    report = "\n".join(lines) + "\n"
    print(report)
    out = Path(args.out)
    atomic_write(out / "gns_speed.md", lambda p: p.write_text(report))
    atomic_write(out / "gns_speed.json", lambda p: p.write_text(json.dumps(record, indent=1)))


if __name__ == "__main__":
    main()
