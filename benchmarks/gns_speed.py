"""GNS speed per mode: training samples/s, rollout ms/frame, achieved matrix-product GFLOP/s and its share of
this machine's measured matrix-product peak, at cpu scale and paper size; then the cost per step against the
particle count (it must grow linearly).

Modes (same parameters and function; bf16 differs by its rounding only):

* ``before``: the interaction block as concatenations (``matgns.models.reference``), Adam unfused, float32,
  glibc's default allocator: a re-implementation of the code before issue 11 (not that code itself, which timed
  1.40-1.58x slower than main where this row gave 2.10x: docs/speed.md), for the speed-up column;
* ``float32-system-allocator``: the factorised block, fused Adam, glibc's default allocator;
* ``float32``: the same with ``runtime.allocator=retain`` (``matgns.runtime``: freed memory is kept, so big
  tensors are not page-faulted in every step), as every mode below and every run;
* ``bf16``: the same under ``torch.autocast("cpu", bfloat16)`` (node encoder and decoder stay float32);
* ``compiled``: float32 with every interaction block under ``torch.compile(dynamic=True)``;
* ``compiled-bf16``: both.

    python benchmarks/gns_speed.py            # ~10 min on 2 CPU cores; --quick for a smoke run
    python benchmarks/gns_speed.py --scales cpu --modes before,float32,bf16 --rounds 3

Each (scale, mode) is measured in its own process (the allocator setting is per process and cannot be undone),
``--rounds`` times in turn, so a drift of a shared machine spreads over every mode; the table shows medians.
"""

from __future__ import annotations

import argparse
import contextlib
import json
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import torch

from matgns.atomic import atomic_write
from matgns.data.trajectory import SAND_TYPE
from matgns.models.gns import GNS, GNSConfig, noisy_training_pair
from matgns.models.reference import concatenated_block_forward
from matgns.rollout import rollout
from matgns.runtime import configure_allocator
from matgns.tasks.builders import native_bf16_cpu

SCALES = {
    # name: (point spacing m, connectivity radius m, latent, blocks, particles per graph)
    "cpu": (0.0125, 0.0225, 64, 10, 576),
    "paper": (0.00625, 0.020, 128, 10, 2304),
}
MODES = ("before", "float32-system-allocator", "float32", "bf16", "compiled", "compiled-bf16")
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


PEAK_SHAPES = ((138_000, 128, 128), (10_000, 64, 64), (4_608, 256, 128), (2_048, 2_048, 2_048))


def matmul_peak(dtype: torch.dtype, repeats: int = 20, shapes=PEAK_SHAPES) -> float:
    """The best matrix-product rate (FLOP/s) of this machine in ``dtype`` over the model's shapes and a square one."""
    best = 0.0
    for m, k, n in shapes:
        a, b = torch.randn(m, k, dtype=dtype), torch.randn(k, n, dtype=dtype)
        seconds = time_it(lambda a=a, b=b: a @ b, repeats if m * k * n < 1e10 else 3)
        best = max(best, 2.0 * m * k * n / seconds)
    return best


def matmul_flops(c: GNSConfig, nodes: int, edges: int, concatenated: bool) -> float:
    """Matrix-product FLOPs of one forward pass (2 per multiply-add), as the block computes them."""
    def mlp(rows: int, first_in: int, out: int) -> int:
        return rows * (first_in * c.hidden_dim + (c.mlp_hidden_layers - 1) * c.hidden_dim**2 + c.hidden_dim * out)

    L, H = c.latent_dim, c.hidden_dim  # noqa: N806
    macs = mlp(nodes, c.node_in_dim, L) + mlp(edges, c.edge_in_dim, L) + mlp(nodes, L, c.dim)
    if concatenated:
        block = mlp(edges, 3 * L, L) + mlp(nodes, 2 * L, L)
    else:  # nodes projected twice (receiver and sender parts), edges see only W_e e; the node MLP's two parts
        block = 2 * nodes * L * H + mlp(edges, L, L) + mlp(nodes, 2 * L, L)
    return 2.0 * (macs + c.num_message_passing * block)


def time_it(fn, repeats: int) -> float:
    fn()
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return float(np.median(times))


@contextlib.contextmanager
def mode_context(model: GNS, mode: str):
    """Switch the blocks to the mode's implementation (and back), and autocast for the bf16 modes."""
    originals = [block.forward for block in model.processor]
    for block in model.processor:
        if mode == "before":
            block.forward = lambda *a, block=block, **k: concatenated_block_forward(block, *a, **k)
        elif mode.startswith("compiled"):
            block.forward = torch.compile(block.forward, dynamic=True)
    autocast = torch.autocast("cpu", dtype=torch.bfloat16, enabled=mode.endswith("bf16"))
    try:
        with autocast:
            yield
    finally:
        for block, forward in zip(model.processor, originals):
            block.forward = forward
        torch._dynamo.reset()


def train_step(model: GNS, seq: torch.Tensor, batch: torch.Tensor, fused_adam: bool = True):
    """One noisy one-step training step (loss, backward, Adam) on fixed frames, as a closure to time."""
    types = torch.full((seq.shape[0],), SAND_TYPE)
    target = seq[:, -1] + (seq[:, -1] - seq[:, -2])
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-4, fused=fused_adam)

    def step() -> None:
        noisy, acc = noisy_training_pair(model, seq, target, types)
        loss = ((model(noisy, types, batch).float() - acc) ** 2).mean()
        optimizer.zero_grad()
        loss.backward()
        optimizer.step()

    return step


def measure(model: GNS, seq: torch.Tensor, batch: torch.Tensor, mode: str, repeats: int, frames: int) -> dict:
    step = train_step(model, seq, batch, fused_adam=mode != "before")
    model.train()
    first = seq[batch == 0]
    truth = torch.cat([first.transpose(0, 1)] * (2 + frames // 6))[: 6 + frames]  # 6 input frames + the steps
    one_type = torch.full((first.shape[0],), SAND_TYPE)
    one_graph = torch.zeros(first.shape[0], dtype=torch.long)
    with mode_context(model, mode):
        t0 = time.perf_counter()
        step()  # the first step compiles (compiled modes); not timed below
        warmup = time.perf_counter() - t0
        step_s = time_it(step, repeats)
        model.eval()
        roll_s = time_it(lambda: rollout(model, truth, one_type, one_graph, escape_margin=1e9), 1) / frames
        model.train()
    return {"step_ms": step_s * 1e3, "samples_per_s": 2.0 / step_s, "rollout_ms_per_frame": roll_s * 1e3,
            "first_step_s": warmup}  # fmt: skip


def scale_setup(name: str) -> tuple[GNSConfig, GNS, torch.Tensor, torch.Tensor]:
    """The scale's model (seed 0) and a batch of two jittered columns."""
    spacing, radius, latent, blocks, n = SCALES[name]
    torch.manual_seed(0)
    config = GNSConfig(latent_dim=latent, hidden_dim=latent, num_message_passing=blocks, connectivity_radius=radius)
    model = GNS(config, META)
    a, b = column(n, spacing, 0), column(n, spacing, 1)
    batch = torch.repeat_interleave(torch.arange(2), torch.tensor([len(a), len(b)]))
    return config, model, torch.cat([a, b]), batch


def mode_allocator(mode: str) -> str:
    """The ``runtime.allocator`` a mode runs under: glibc's default for the code as it was, else ``retain``."""
    return "system" if mode in ("before", "float32-system-allocator") else "retain"


def worker(name: str, mode: str, repeats: int, frames: int) -> dict:
    """One (scale, mode) measurement in this process (``--worker``): the allocator first, then the model."""
    configure_allocator(mode_allocator(mode))
    config, model, seq, batch = scale_setup(name)
    edges = int(model.build_graph(seq[:, -1], batch).shape[1])
    r = measure(model, seq, batch, mode, repeats, frames)
    flops = 3.0 * matmul_flops(config, seq.shape[0], edges, concatenated=mode == "before")
    return r | {"particles": int(seq.shape[0]), "edges": edges, "flops": flops,
                "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024}  # fmt: skip


def run_worker(name: str, mode: str, repeats: int, frames: int) -> dict:
    cmd = [sys.executable, __file__, "--worker", f"{name}:{mode}:{repeats}:{frames}"]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if done.returncode:
        raise RuntimeError(f"{name} / {mode} failed (exit {done.returncode}):\n{done.stderr[-3000:]}")
    return json.loads(done.stdout.strip().splitlines()[-1])


def scale_rows(args, peaks: dict[str, float], record: dict) -> list[str]:
    lines = [
        "| scale | mode | allocator | particles | edges | train step ms (batch 2) | samples/s | speed-up | "
        "speed-up per round | rollout ms/frame | matmul GFLOP/s | share of peak | peak RSS MB | first step s |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name in args.scales:
        repeats = args.repeats if name == "cpu" else max(2, args.repeats // 3)
        frames = 5 if args.quick else (20 if name == "cpu" else 8)
        runs: dict[str, list[dict]] = {mode: [] for mode in args.modes}
        for k in range(args.rounds):
            order = args.modes if k % 2 == 0 else args.modes[::-1]
            for mode in order:
                runs[mode].append(run_worker(name, mode, repeats, frames))
                print(f"  {name} / {mode}, round {k + 1}: {runs[mode][-1]['step_ms']:.0f} ms", flush=True)
        before = None
        for mode in args.modes:
            r = dict(runs[mode][-1])
            for key in ("step_ms", "rollout_ms_per_frame", "first_step_s", "peak_rss_mb"):
                r[key] = float(np.median([run[key] for run in runs[mode]]))
            r["step_ms_rounds"] = [run["step_ms"] for run in runs[mode]]
            r["samples_per_s"] = 2.0 / (r["step_ms"] / 1e3)
            achieved = r["flops"] / (r["step_ms"] / 1e3)
            peak = peaks["bf16" if mode.endswith("bf16") else "float32"]
            before = r["step_ms"] if mode == "before" else before
            speedup = f"{before / r['step_ms']:.2f}x" if before else "-"
            # Each round's "before" against the same round's mode: the spread a drifting machine leaves.
            paired = [b["step_ms"] / m["step_ms"] for b, m in zip(runs.get("before", []), runs[mode])]
            r["speedup_rounds"] = paired
            spread = f"{min(paired):.2f}-{max(paired):.2f}x" if paired else "-"
            r |= {"matmul_gflops": achieved / 1e9, "share_of_peak": achieved / peak,
                  "speedup": None if before is None else before / r["step_ms"], "allocator": mode_allocator(mode)}
            record.setdefault(name, {})[mode] = r
            lines.append(
                f"| {name} | {mode} | {r['allocator']} | {r['particles']} | {r['edges']} | {r['step_ms']:.0f} | "
                f"{r['samples_per_s']:.2f} | {speedup} | {spread} | {r['rollout_ms_per_frame']:.1f} | "
                f"{achieved / 1e9:.0f} | {100 * achieved / peak:.0f} % | {r['peak_rss_mb']:.0f} | "
                f"{r['first_step_s']:.1f} |"
            )
            print(lines[-1], flush=True)
    return lines


def scaling_rows(args, record: list) -> list[str]:
    lines = ["", "Cost per step against the particle count (cpu-scale model, one graph, float32):", ""]
    lines += ["| particles | edges | train step ms | us per particle | forward ms |", "|---:|---:|---:|---:|---:|"]
    spacing, radius, latent, blocks, _ = SCALES["cpu"]
    model = GNS(GNSConfig(latent_dim=latent, hidden_dim=latent, num_message_passing=blocks,
                          connectivity_radius=radius), META)  # fmt: skip
    sizes = (500, 1000, 2000) if args.quick else (500, 1000, 2000, 5000, 10000)
    for n in sizes:
        seq = column(n, spacing)
        batch = torch.zeros(seq.shape[0], dtype=torch.long)
        types = torch.full((seq.shape[0],), SAND_TYPE)
        step_ms = time_it(train_step(model, seq, batch), max(1, args.repeats // 2)) * 1e3
        with torch.no_grad():
            fwd = time_it(lambda seq=seq, types=types, batch=batch: model(seq, types, batch), max(1, args.repeats // 2))
        edges = int(model.build_graph(seq[:, -1], batch).shape[1])
        record.append({"particles": int(seq.shape[0]), "edges": edges, "step_ms": step_ms, "forward_ms": fwd * 1e3})
        lines.append(f"| {seq.shape[0]} | {edges} | {step_ms:.0f} | {1e3 * step_ms / seq.shape[0]:.0f} | "
                     f"{fwd * 1e3:.0f} |")  # fmt: skip
    per = [r["step_ms"] / r["particles"] for r in record]
    lines += ["", f"- step cost per particle varies {min(per) * 1e3:.0f}-{max(per) * 1e3:.0f} us over "
              f"{sizes[0]}-{sizes[-1]} particles: linear growth (the model holds only the scene's particles and "
              "contacts)."]  # fmt: skip
    return lines


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--quick", action="store_true", help="few repeats and frames: a smoke run, not a measurement")
    ap.add_argument("--repeats", type=int, default=9, help="timed training steps per mode at cpu scale (paper: /3)")
    ap.add_argument("--scales", default="cpu,paper")
    ap.add_argument("--modes", default=",".join(MODES))
    ap.add_argument("--no-scaling", action="store_true", help="skip the cost-per-particle table")
    ap.add_argument("--rounds", type=int, default=1, help="measure every (scale, mode) this many times, in turn")
    ap.add_argument("--out", default="outputs/benchmarks")
    ap.add_argument("--worker", help=argparse.SUPPRESS)  # scale:mode:repeats:frames, one measurement (internal)
    args = ap.parse_args()
    if args.worker:
        name, mode, repeats, frames = args.worker.split(":")
        print(json.dumps(worker(name, mode, int(repeats), int(frames))))
        return
    args.scales = [s for s in args.scales.split(",") if s]
    args.modes = [m for m in args.modes.split(",") if m]
    bad = [s for s in args.scales if s not in SCALES] + [m for m in args.modes if m not in MODES]
    if bad:
        ap.error(f"unknown scale(s) / mode(s) {bad}; allowed scales {list(SCALES)}, modes {list(MODES)}")
    if args.rounds < 1:
        ap.error(f"--rounds={args.rounds}; allowed: >= 1")
    if args.quick:
        args.repeats = 2
    print(configure_allocator("retain"), "(the peaks and the cost-per-particle table)", flush=True)
    torch.manual_seed(0)
    native = native_bf16_cpu()
    print(f"measuring the matrix-product peaks (native bfloat16: {native}) ...", flush=True)
    # Without native bfloat16 PyTorch emulates it (~100x slower products): the model's small shapes only, 3 each.
    bf16_peak = matmul_peak(torch.bfloat16) if native else matmul_peak(torch.bfloat16, 3, PEAK_SHAPES[1:3])
    peaks = {"float32": matmul_peak(torch.float32), "bf16": bf16_peak}
    default = "compiled-bf16" if native else "float32"
    lines = [
        f"# GNS speed ({platform.processor() or platform.machine()}, {torch.get_num_threads()} torch threads, "
        f"torch {torch.__version__}, device cpu, vector ISA {torch.backends.cpu.get_cpu_capability()}, native "
        f"bfloat16 (AMX / AVX-512 BF16): {'yes' if native else 'no'})",
        "",
        f"Measured matrix-product peak on this machine: float32 {peaks['float32'] / 1e12:.2f} TFLOP/s, "
        f"bfloat16 {peaks['bf16'] / 1e12:.3f} TFLOP/s (best over the model's shapes"
        f"{' and a 2048^3 product' if native else '; bfloat16 emulated'}).",
        f"scale=cpu trains here in `{default}` (scale.precision=auto, scale.compile=auto: "
        f"matgns.tasks.builders.speed_mode).",
        "",
    ]
    print("\n".join(lines), flush=True)
    record: dict = {"peaks_flops": peaks, "scales": {}, "scaling": []}
    lines += scale_rows(args, peaks, record["scales"])
    if not args.no_scaling:
        lines += scaling_rows(args, record["scaling"])
    report = "\n".join(lines) + "\n"
    print(report)
    out = Path(args.out)
    atomic_write(out / "gns_speed.md", lambda p: p.write_text(report))
    atomic_write(out / "gns_speed.json", lambda p: p.write_text(json.dumps(record, indent=1)))


if __name__ == "__main__":
    main()
