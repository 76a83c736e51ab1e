"""The CUDA paths, checked on a machine with a GPU (no GPU has run this code yet): at most ~8 minutes.

1. The Warp MPM on CUDA against the CPU: one cpu-scale column, 50 frames (0.5 s). GPU atomics add in another order,
   so float32 round-off differs and grows through the flow; bound: every point within 1 mm of the CPU's, and the
   runout within 0.5 %.
2. The GPU neighbour search (``radius_graph`` cell list on CUDA) against the k-d tree on the host: the same edges in
   the same order (exact), at paper density, 2 x 2,304 points.
3. One paper-scale training step on the GPU against the same step on the CPU (same weights, same frames, no noise):
   loss within 1e-4 relative, gradients within 1e-3 (relative to their norm) in float32 (TF32 off).
4. Paper-scale training steps per second on the GPU (float32, batch of 2 columns of 2,304 points).
5. A 1-GPU ``trainer=ddp`` run of ``train.py`` at smoke size: exit 0, and its summary says world size 1 on cuda.

    python benchmarks/gpu_check.py --out docs/results/gpu_check      # writes gpu_check.json and gpu_check.md

Exit 1 if any check fails; every check runs and is reported regardless.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
import traceback
from pathlib import Path

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "benchmarks"))


def check_mpm() -> dict:
    from matgns.mpm.material import MohrCoulomb
    from matgns.mpm.scene import ColumnScene
    from matgns.mpm.solver import MPMSolver, SolverConfig

    scene, material = ColumnScene(width=0.3, height=0.3, x0=0.1), MohrCoulomb(friction_angle=30.0)
    frames = {}
    for device in ("cpu", "cuda:0"):
        config = SolverConfig(frame_dt=0.01, num_frames=50, device=device)
        start = time.perf_counter()
        frames[device] = MPMSolver([scene], [material], config).run().astype(np.float64)
        frames[device + "_s"] = time.perf_counter() - start
    cpu, gpu = frames["cpu"], frames["cuda:0"]
    gap = float(np.abs(cpu - gpu).max())
    runout = [float(x[-1, :, 0].max() - x[-1, :, 0].min()) for x in (cpu, gpu)]
    rel = abs(runout[1] - runout[0]) / runout[0]
    return {"ok": gap < 1e-3 and rel < 5e-3, "max_point_gap_m": gap, "runout_cpu_m": runout[0],
            "runout_gpu_m": runout[1], "runout_rel": rel, "cpu_s": frames["cpu_s"], "gpu_s": frames["cuda:0_s"],
            "bound": "every point within 1 mm, runout within 0.5 %"}  # fmt: skip


def check_neighbours() -> dict:
    from gns_speed import SCALES, column

    from matgns.graph.neighbors import radius_graph

    spacing, radius, _, _, n = SCALES["paper"]
    a, b = column(n, spacing, 0)[:, -1], column(n, spacing, 1)[:, -1]
    pos = torch.cat([a, b])
    batch = torch.repeat_interleave(torch.arange(2), torch.tensor([len(a), len(b)]))
    host = radius_graph(pos, radius, batch, method="kdtree")
    device = radius_graph(pos.cuda(), radius, batch.cuda(), method="cell").cpu()
    same = host.shape == device.shape and bool(torch.equal(host, device))
    return {"ok": same, "edges_kdtree": int(host.shape[1]), "edges_gpu": int(device.shape[1]), "bound": "identical"}


def _step(model, seq, batch, types, target):
    model.zero_grad()
    acc = model.target_acceleration(seq, target)
    loss = ((model(seq, types, batch) - acc) ** 2).mean()
    loss.backward()
    grads = torch.cat([p.grad.flatten() for p in model.parameters() if p.grad is not None])
    return float(loss), grads


def check_training_step() -> dict:
    from gns_speed import META, SCALES, column

    from matgns.data.trajectory import SAND_TYPE
    from matgns.models.gns import GNS, GNSConfig

    torch.backends.cuda.matmul.allow_tf32 = False
    torch.backends.cudnn.allow_tf32 = False
    spacing, radius, latent, blocks, n = SCALES["paper"]
    torch.manual_seed(0)
    config = GNSConfig(latent_dim=latent, hidden_dim=latent, num_message_passing=blocks, connectivity_radius=radius)
    model = GNS(config, META)
    a, b = column(n, spacing, 0), column(n, spacing, 1)
    seq = torch.cat([a, b])
    batch = torch.repeat_interleave(torch.arange(2), torch.tensor([len(a), len(b)]))
    types = torch.full((len(seq),), SAND_TYPE)
    target = seq[:, -1] + 1.01 * (seq[:, -1] - seq[:, -2])
    loss_cpu, grad_cpu = _step(model, seq, batch, types, target)
    model.cuda()
    args = [t.cuda() for t in (seq, batch, types, target)]
    loss_gpu, grad_gpu = _step(model, *args)
    loss_rel = abs(loss_gpu - loss_cpu) / abs(loss_cpu)
    grad_rel = float((grad_gpu.cpu() - grad_cpu).norm() / grad_cpu.norm())
    # Speed: float32 steps with Adam on the GPU.
    optimizer = torch.optim.Adam(model.parameters(), lr=1e-4)

    def train_step() -> None:
        optimizer.zero_grad()
        acc = model.target_acceleration(args[0], args[3])
        ((model(args[0], args[2], args[1]) - acc) ** 2).mean().backward()
        optimizer.step()

    for _ in range(5):
        train_step()
    torch.cuda.synchronize()
    start, steps = time.perf_counter(), 50
    for _ in range(steps):
        train_step()
    torch.cuda.synchronize()
    per_step = (time.perf_counter() - start) / steps
    return {"ok": loss_rel < 1e-4 and grad_rel < 1e-3, "loss_cpu": loss_cpu, "loss_gpu": loss_gpu,
            "loss_rel": loss_rel, "grad_rel": grad_rel, "steps_per_s": 1.0 / per_step, "ms_per_step": 1e3 * per_step,
            "samples_per_s": 2.0 / per_step, "bound": "loss 1e-4 relative, gradients 1e-3 of their norm"}  # fmt: skip


def check_ddp() -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        run = Path(tmp) / "run"
        cmd = [sys.executable, str(ROOT / "train.py"), "experiment=smoke", "trainer=ddp", "trainer.devices=1",
               "scale.model.latent_dim=16", "scale.model.num_message_passing=2", "scale.train.max_steps=6",
               "scale.train.val_check_interval=3", "scale.train.rollout_steps=8", "final_check_steps=0",
               "logger=csv", "progress=false", f"paths.data_dir={tmp}/data", f"paths.log_dir={tmp}/logs",
               f"hydra.run.dir={run}"]  # fmt: skip
        start = time.perf_counter()
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300,
                              env=os.environ | {"PROJECT_ROOT": str(ROOT)})  # fmt: skip
        out = {"returncode": proc.returncode, "wall_s": time.perf_counter() - start}
        if proc.returncode == 0:
            summary = json.loads((run / "train_summary.json").read_text())
            out |= {k: summary.get(k) for k in ("world_size", "device", "global_step", "numerics")}
        else:
            out["stderr_tail"] = proc.stderr[-3000:]
        out["ok"] = proc.returncode == 0 and out.get("world_size") == 1 and "cuda" in str(out.get("device"))
        return out


CHECKS = {"mpm_cuda_vs_cpu": check_mpm, "neighbours_gpu_vs_kdtree": check_neighbours,
          "paper_training_step_gpu_vs_cpu": check_training_step, "ddp_one_gpu": check_ddp}  # fmt: skip


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results" / "gpu_check")
    args = parser.parse_args()
    if not torch.cuda.is_available():
        print("no CUDA device: nothing to check here (run this on a machine with a GPU)", file=sys.stderr)
        sys.exit(2)
    report = {"gpu": torch.cuda.get_device_name(0), "torch": torch.__version__, "checks": {}}
    for name, check in CHECKS.items():
        start = time.perf_counter()
        try:
            result = check()
        except Exception:  # noqa: BLE001 (every check is reported; a crash is a failed check)
            result = {"ok": False, "error": traceback.format_exc()[-3000:]}
        result["check_s"] = time.perf_counter() - start
        report["checks"][name] = result
        print(f"{name}: {'ok' if result['ok'] else 'FAILED'} {json.dumps(result)[:400]}", flush=True)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "gpu_check.json").write_text(json.dumps(report, indent=1) + "\n")
    lines = [f"GPU: {report['gpu']}, torch {report['torch']}", "", "| check | result | numbers |", "|---|---|---|"]
    for name, r in report["checks"].items():
        numbers = ", ".join(f"{k} {v:.4g}" if isinstance(v, float) else f"{k} {v}" for k, v in r.items()
                            if k not in ("ok", "error", "stderr_tail"))  # fmt: skip
        lines.append(f"| {name} | {'ok' if r['ok'] else 'FAILED'} | {numbers} |")
    (args.out / "gpu_check.md").write_text("\n".join(lines) + "\n")
    sys.exit(0 if all(r["ok"] for r in report["checks"].values()) else 1)


if __name__ == "__main__":
    main()
