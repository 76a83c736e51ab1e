"""Radius-graph neighbour search speed: ms per ``matgns.graph.radius_graph`` call vs particle count and back end.

Run from the repository root::

    PYTHONPATH=src python benchmarks/neighbor_search.py            # --repeats 20 --graphs 4 --device cuda

Point sets are granular-column-like: a regular square lattice of spacing ``s`` filling a column twice as tall as it
is wide, jittered by ``--jitter`` x ``s`` (uniform, seeded). Two scales: ``paper`` (s = 0.00625 m, R = 0.020 m,
~30 neighbours) and ``cpu`` (s = 0.0125 m, R = 0.025 m, ~12 neighbours). ``--graphs k`` splits the N points into
``k`` graphs of different sizes (a batch, as in training). Back ends: ``kdtree`` (scipy cKDTree, host), ``cell``
(pure-torch cell list, on ``--device``), ``brute`` (all pairs, only N <= ``--brute-max``). Every case is warmed
up once; the best (``--stat min``, default: robust to other load on the machine) or the median of ``--repeats``
calls is reported, plus us per particle (flat = linear scaling). Prints a Markdown table; ``--out FILE`` also writes it.
"""

from __future__ import annotations

import argparse
import math
import platform
import statistics
import time
from pathlib import Path

import numpy as np
import torch

from matgns.graph import radius_graph

SCALES = {"paper": (0.00625, 0.020), "cpu": (0.0125, 0.025)}  # (lattice spacing s, connectivity radius R) in m
SIZES = (500, 1000, 2300, 5000, 10000, 20000)


def column(n: int, spacing: float, jitter: float, rng: np.random.Generator) -> np.ndarray:
    """``n`` points of a ``w x 2w`` lattice column (row-major, last row partial), jittered by ``jitter * spacing``."""
    nx = max(1, round(math.sqrt(n / 2)))
    idx = np.arange(n)
    pts = np.stack([idx % nx, idx // nx], axis=1).astype(np.float64) * spacing + spacing / 2
    pts += rng.uniform(-jitter * spacing, jitter * spacing, size=pts.shape)
    return pts


def batch_ids(n: int, graphs: int) -> torch.Tensor | None:
    if graphs <= 1:
        return None
    weights = np.arange(1, graphs + 1, dtype=np.float64)  # sizes 1 : 2 : ... : k
    sizes = np.floor(n * weights / weights.sum()).astype(np.int64)
    sizes[-1] += n - sizes.sum()
    return torch.repeat_interleave(torch.arange(graphs), torch.from_numpy(sizes))


def time_call(fn, repeats: int, sync, stat: str) -> float:
    fn()
    sync()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        sync()
        times.append(time.perf_counter() - t0)
    return (min(times) if stat == "min" else statistics.median(times)) * 1e3


def main(argv: list[str] | None = None) -> str:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--sizes", type=int, nargs="+", default=list(SIZES))
    p.add_argument("--scales", nargs="+", choices=sorted(SCALES), default=["paper", "cpu"])
    p.add_argument("--methods", nargs="+", choices=["kdtree", "cell", "brute"], default=["kdtree", "cell", "brute"])
    p.add_argument("--device", default="cpu", help="device of the cell back end (kdtree always runs on the host)")
    p.add_argument("--repeats", type=int, default=10)
    p.add_argument("--stat", choices=["min", "median"], default="min", help="min is robust to a busy machine")
    p.add_argument("--graphs", type=int, default=1, help="split the points into this many graphs (a batch)")
    p.add_argument("--jitter", type=float, default=0.05, help="uniform jitter, fraction of the lattice spacing")
    p.add_argument("--brute-max", type=int, default=5000)
    p.add_argument("--threads", type=int, default=0, help="torch.set_num_threads (0: leave torch's default)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    device = torch.device(args.device)
    sync = torch.cuda.synchronize if device.type == "cuda" else (lambda: None)
    rng = np.random.default_rng(args.seed)

    lines = [
        f"radius_graph, ms per call ({args.stat} of {args.repeats}); {args.graphs} graph(s) per batch; "
        f"cell on {device}; "
        f"torch {torch.__version__}, {torch.get_num_threads()} thread(s), {platform.processor() or platform.machine()}",
        "",
        "| scale | s (m) | R (m) | N | edges | mean nbrs (self incl.) | "
        + " | ".join(f"{m} ms | {m} us/pt" for m in args.methods)
        + " |",
        "|---|---|---|---|---|---|" + "---|---|" * len(args.methods),
    ]
    for scale in args.scales:
        s, r = SCALES[scale]
        for n in args.sizes:
            x = torch.from_numpy(column(n, s, args.jitter, rng)).to(torch.float32)
            b = batch_ids(n, args.graphs)
            ref = radius_graph(x, r, b, method="kdtree", max_num_neighbors=None)
            cells = []
            for m in args.methods:
                if m == "brute" and n > args.brute_max:
                    cells += ["-", "-"]
                    continue
                xd, bd = (x.to(device), None if b is None else b.to(device)) if m == "cell" else (x, b)
                out = radius_graph(xd, r, bd, method=m, max_num_neighbors=None)
                if not torch.equal(out.cpu(), ref):
                    raise SystemExit(f"{m} disagrees with kdtree at scale={scale}, N={n}")
                call = lambda m=m, xd=xd, bd=bd, r=r: radius_graph(xd, r, bd, method=m)  # noqa: E731
                ms = time_call(call, args.repeats, sync, args.stat)
                cells += [f"{ms:.2f}", f"{ms * 1e3 / n:.2f}"]
            lines.append(
                f"| {scale} | {s} | {r} | {n} | {ref.shape[1]} | {ref.shape[1] / n:.1f} | " + " | ".join(cells) + " |"
            )
            print(lines[-1], flush=True)
    table = "\n".join(lines)
    print()
    print(table)
    if args.out is not None:
        args.out.parent.mkdir(parents=True, exist_ok=True)
        args.out.write_text(table + "\n")
    return table


if __name__ == "__main__":
    main()
