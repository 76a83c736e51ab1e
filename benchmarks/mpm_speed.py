"""MPM generator speed: time per step and per 1 s (400-frame) trajectory, per variant and per batch size.

Run from the repository root::

    PYTHONPATH=src python benchmarks/mpm_speed.py --device auto --repeats 3

Cases: the reference column (0.3 x 0.3 m at x0 = 0, phi = 30 deg, c = 0.1 kPa) at paper resolution (4 x 4 points
per cell, 2,304 points) and cpu resolution (2 x 2, 576 points), for every shape x scheme x transfer variant
(the default config is linear / usf / flip), and batches of 1, 2, 4, 8 scenes stepped by one solver (default
config). Warp compiles the kernels on first use; every case is warmed up by a few steps before it is timed, so
compile time never enters the numbers. Targets (from the issue): <= 0.5 ms per step at 2.3K points, <= 15 s per
1 s trajectory at paper resolution; missed targets print FAIL but never make the exit status nonzero.
Writes ``<out>/mpm_speed.md`` and ``<out>/mpm_speed.json`` (default out: outputs/benchmarks).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import platform
import signal
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import warp as wp

from matgns.mpm.material import MohrCoulomb
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SimulationError, SolverConfig
from matgns.runtime import cpu_name

RESOLUTIONS = {"paper": 4, "cpu": 2}  # points per cell side
STEP_TARGET_MS = 0.5  # per step at ~2.3K points
TRAJ_TARGET_S = 15.0  # per 1 s trajectory at paper resolution
DEFAULT_VARIANT = ("linear", "usf", "flip")
WARMUP_STEPS = 5


def device_info(device: str) -> dict:
    d = wp.get_device(device)
    return {
        "warp_device": str(device),
        "warp_device_name": d.name,
        "warp_version": wp.__version__,
        "cpu": cpu_name(),
        "cpu_count": os.cpu_count(),
        "python": platform.python_version(),
        "platform": platform.platform(),
    }


def make_solver(ppc: int, scenes: int, config: SolverConfig) -> MPMSolver:
    """``scenes`` copies of the reference column; friction angles spread over 25..40 deg when batched."""
    phis = [30.0] if scenes == 1 else list(np.linspace(25.0, 40.0, scenes))
    cols = [ColumnScene(width=0.3, height=0.3, x0=0.0, particles_per_cell=ppc) for _ in phis]
    mats = [MohrCoulomb(friction_angle=float(p), cohesion=100.0) for p in phis]
    return MPMSolver(cols, mats, config)


def sync(solver: MPMSolver) -> None:
    wp.synchronize_device(solver.device)


def time_steps(solver: MPMSolver, steps: int, repeats: int) -> list[float]:
    """ms per step, one value per repeat (after a warm-up)."""
    for _ in range(WARMUP_STEPS):
        solver.step()
    sync(solver)
    out = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(steps):
            solver.step()
        sync(solver)
        out.append((time.perf_counter() - t0) / steps * 1e3)
    return out


def time_trajectory(ppc: int, scenes: int, config: SolverConfig, frames: int, repeats: int) -> dict:
    """Seconds per full trajectory from rest (fresh solver each repeat; construction timed apart, not included).

    A run that stops with a SimulationError gives an estimate instead: its time per step so far x all steps.
    """
    runs, setups, error, frames_done, est = [], [], None, None, None
    for _ in range(repeats):
        t0 = time.perf_counter()
        solver = make_solver(ppc, scenes, config)  # kernels are already loaded by the warm-up
        sync(solver)
        t1 = time.perf_counter()
        try:
            solver.run(frames)
        except SimulationError as err:
            elapsed = time.perf_counter() - t1
            error, frames_done = str(err), max(0, len(err.frames) - 1)
            if frames_done:
                est = elapsed / frames_done * frames
            break
        sync(solver)
        runs.append(time.perf_counter() - t1)
        setups.append(t1 - t0)
    steps = frames * solver.steps_per_frame
    return {
        "traj_s": runs,
        "traj_s_median": statistics.median(runs) if runs else None,
        "traj_s_min": min(runs) if runs else None,
        "traj_ms_per_step": statistics.median(runs) / steps * 1e3 if runs else (est / steps * 1e3 if est else None),
        "traj_s_estimate": est,
        "setup_s_median": statistics.median(setups) if setups else None,
        "steps_per_traj": steps,
        "error": error,
        "frames_done": frames_done,
    }


def run_case(case: dict) -> None:
    """Worker: time one case, print ``RESULT <json>`` lines (per-step first, so a later crash keeps it)."""
    cfg = SolverConfig(device=case["device"], num_frames=case["frames"], shape=case["shape"],
                       scheme=case["scheme"], transfer=case["transfer"])  # fmt: skip
    probe = make_solver(2, 1, SolverConfig(device=case["device"]))
    for _ in range(100):  # compile / load the kernels, then let the CPU settle before timing
        probe.step()
    sync(probe)
    solver = make_solver(case["ppc"], case["scenes"], cfg)
    step_ms = time_steps(solver, case["steps"], case["repeats"])
    rec = {
        "info": device_info(solver.device) | {"dt_s": solver.dt, "steps_per_frame": solver.steps_per_frame},
        "particles": solver.num_particles, "dt_s": solver.dt, "steps_per_frame": solver.steps_per_frame,
        "step_ms": step_ms, "step_ms_median": statistics.median(step_ms), "step_ms_min": min(step_ms),
    }  # fmt: skip
    print("RESULT " + json.dumps(rec), flush=True)
    if case["trajectory"]:
        rec = time_trajectory(case["ppc"], case["scenes"], cfg, case["frames"], case["repeats"])
        print("RESULT " + json.dumps(rec), flush=True)


def spawn(case: dict, timeout: float) -> dict:
    """Run one case in a child process: a solver crash (e.g. a segfault) then costs that case only."""
    cmd = [sys.executable, "-X", "faulthandler", os.path.abspath(__file__), "--worker", json.dumps(case)]
    rec = dict(case)
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        rc, out, err = proc.returncode, proc.stdout, proc.stderr
    except subprocess.TimeoutExpired as exc:
        rc, out, err = "timeout", exc.stdout or "", exc.stderr or ""
        out = out.decode() if isinstance(out, bytes) else out
        err = err.decode() if isinstance(err, bytes) else err
    for line in out.splitlines():
        if line.startswith("RESULT "):
            rec |= json.loads(line[len("RESULT ") :])
    if rc != 0:
        sig = ""
        if isinstance(rc, int) and rc < 0:
            sig = f" ({signal.Signals(-rc).name})"
        lines = [ln.strip() for ln in err.splitlines() if ln.strip()]
        tail = next((ln for ln in lines if ln.startswith("Fatal Python error")), lines[-1] if lines else "")
        rec["error"] = f"worker exited with {rc}{sig} during the " + (
            "trajectory run" if "step_ms" in rec else "per-step timing") + (f": {tail}" if tail else "")
        rec["crashed"] = True
    return rec


def fmt(x, spec: str = ".3f", none: str = "—") -> str:
    return none if x is None else format(x, spec)


def status(r: dict) -> str:
    if r.get("crashed"):
        return "**crashed**"
    if r.get("error"):
        return f"**unstable** (frame {fmt(r.get('frames_done'), 'd')} done)"
    return "ok"


def verdict(value, target) -> str:
    if value is None:
        return "FAIL (no result)"
    return "PASS" if value <= target else "FAIL"


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--device", default="auto", help="auto | cpu | cuda:N")
    ap.add_argument("--repeats", type=int, default=3, help="timed repeats per case (median reported)")
    ap.add_argument("--steps", type=int, default=200, help="steps per per-step timing repeat")
    ap.add_argument("--frames", type=int, default=400, help="frames per trajectory (400 = 1 s)")
    ap.add_argument("--batches", default="1,2,4,8", help="comma-separated scene counts for the batching table")
    ap.add_argument("--resolutions", default="paper,cpu", help=f"comma-separated subset of {list(RESOLUTIONS)}")
    ap.add_argument("--no-trajectory", action="store_true", help="per-step timings only (fast)")
    ap.add_argument("--out", default="outputs/benchmarks", help="folder for mpm_speed.md / .json")
    ap.add_argument("--timeout", type=float, default=1800.0, help="seconds per case before it is abandoned")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        run_case(json.loads(args.worker))
        return 0

    resolutions = [r.strip() for r in args.resolutions.split(",") if r.strip()]
    for r in resolutions:
        if r not in RESOLUTIONS:
            ap.error(f"unknown resolution {r!r}; choose from {list(RESOLUTIONS)}")
    batches = [int(b) for b in args.batches.split(",") if b.strip()]

    base = SolverConfig(device=args.device, num_frames=args.frames)
    common = {"device": args.device, "frames": args.frames, "steps": args.steps, "repeats": args.repeats,
              "trajectory": not args.no_trajectory}  # fmt: skip
    info = None

    def note(rec: dict) -> str:
        traj = ""
        if not args.no_trajectory:
            traj = f", {fmt(rec.get('traj_s_median'), '.2f')} s/traj"
        return f"{fmt(rec.get('step_ms_median'))} ms/step{traj}" + (f"  [{rec['error']}]" if rec.get("error") else "")

    variants = []
    for res in resolutions:
        ppc = RESOLUTIONS[res]
        for shape, scheme, transfer in itertools.product(("linear", "quadratic"), ("usf", "usl"), ("flip", "apic")):
            case = common | {"resolution": res, "ppc": ppc, "scenes": 1, "shape": shape, "scheme": scheme,
                             "transfer": transfer, "default": (shape, scheme, transfer) == DEFAULT_VARIANT}  # fmt: skip
            rec = spawn(case, args.timeout)
            info = info or rec.get("info")
            variants.append(rec)
            print(f"  {res:5s} {shape:9s} {scheme} {transfer:4s}: {note(rec)}", flush=True)

    batched = []
    for res in resolutions:
        ppc = RESOLUTIONS[res]
        for nb in batches:
            case = common | {"resolution": res, "ppc": ppc, "scenes": nb, "shape": base.shape,
                             "scheme": base.scheme, "transfer": base.transfer, "default": True}  # fmt: skip
            rec = spawn(case, args.timeout)
            info = info or rec.get("info")
            if rec.get("step_ms_median") is not None:
                rec["step_ms_per_scene"] = rec["step_ms_median"] / nb
            if rec.get("traj_s_median") is not None:
                rec["traj_s_per_scene"] = rec["traj_s_median"] / nb
            batched.append(rec)
            print(f"  {res:5s} batch {nb}: {note(rec)}", flush=True)
    for rec in variants + batched:
        rec.pop("info", None)
    if info is None:
        print("no case produced a result; see the errors below")
        info = {k: "?" for k in ("warp_device", "warp_device_name", "warp_version", "cpu", "cpu_count", "python",
                                 "platform", "dt_s", "steps_per_frame")}  # fmt: skip
        info["dt_s"] = 0.0

    # ---------------------------------------------------------------- report
    traj = not args.no_trajectory
    lines = [
        "# MPM generator speed",
        "",
        f"- Warp device: `{info['warp_device']}` ({info['warp_device_name']}), Warp {info['warp_version']}",
        f"- CPU: {info['cpu']} ({info['cpu_count']} logical cores; Warp CPU kernels run single-threaded)",
        f"- Python {info['python']}, {info['platform']}",
        f"- dt = {info['dt_s'] * 1e3:.4f} ms, {info['steps_per_frame']} steps/frame (Courant {base.courant}), "
        f"{args.frames} frames = {args.frames * base.frame_dt:g} s simulated; "
        f"{args.repeats} repeats, median (min) shown; per-step timing over {args.steps} steps after "
        f"{WARMUP_STEPS} warm-up steps; compile time excluded",
        "",
        "## Variants (one scene)",
        "",
    ]
    head = "| resolution | points | shape | scheme | transfer | ms/step | us/point-step |"
    rule = "|---|---:|---|---|---|---:|---:|"
    if traj:
        head += " ms/step (traj avg) | s / trajectory | status |"
        rule += "---:|---:|---|"
    lines += [head, rule]
    for r in variants:
        name = f"**{r['shape']}**" if r["default"] else r["shape"]
        per_point = None if r.get("step_ms_median") is None else r["step_ms_median"] * 1e3 / r["particles"]
        row = (f"| {r['resolution']} ({r['ppc']}x{r['ppc']}) | {fmt(r.get('particles'), 'd')} | {name} | "
               f"{r['scheme']} | {r['transfer']} | {fmt(r.get('step_ms_median'))} ({fmt(r.get('step_ms_min'))}) | "
               f"{fmt(per_point)} |")  # fmt: skip
        if traj:
            row += f" {fmt(r.get('traj_ms_per_step'))} | "
            if r.get("traj_s_median") is not None:
                row += f"{r['traj_s_median']:.2f} ({r['traj_s_min']:.2f}) |"
            elif r.get("traj_s_estimate") is not None:
                row += f"~{r['traj_s_estimate']:.2f} (est.) |"
            else:
                row += " — |"
            row += f" {status(r)} |"
        lines.append(row)
    lines += ["", "Bold shape = the default config (linear / usf / flip).", ""]
    lines += ["## Batched scenes (default config)", ""]
    head = "| resolution | scenes | points | ms/step | ms/step per scene |"
    rule = "|---|---:|---:|---:|---:|"
    if traj:
        head += " s / trajectory (batch) | s per scene-trajectory | speed-up vs 1 scene | status |"
        rule += "---:|---:|---:|---|"
    lines += [head, rule]
    single = {r["resolution"]: r for r in batched if r["scenes"] == 1}
    for r in batched:
        row = (f"| {r['resolution']} ({r['ppc']}x{r['ppc']}) | {r['scenes']} | {fmt(r.get('particles'), 'd')} | "
               f"{fmt(r.get('step_ms_median'))} | {fmt(r.get('step_ms_per_scene'))} |")  # fmt: skip
        if traj:
            one = single.get(r["resolution"])
            speed = None
            if one and one.get("traj_s_per_scene") and r.get("traj_s_per_scene"):
                speed = one["traj_s_per_scene"] / r["traj_s_per_scene"]
            row += (f" {fmt(r.get('traj_s_median'), '.2f')} | {fmt(r.get('traj_s_per_scene'), '.2f')} | "
                    f"{fmt(speed, '.2f')}x | {status(r)} |")  # fmt: skip
        lines.append(row)

    # targets: the default config at paper resolution
    checks = []
    ref = next((r for r in variants if r["resolution"] == "paper" and r["default"]), None)
    if ref is not None:
        checks.append(("step time, default config, paper resolution "
                       f"({ref.get('particles')} points): {fmt(ref.get('step_ms_median'))} ms <= {STEP_TARGET_MS} ms",
                       verdict(ref.get("step_ms_median"), STEP_TARGET_MS)))  # fmt: skip
        if traj:
            checks.append(("1 s trajectory, default config, paper resolution: "
                           f"{fmt(ref.get('traj_s_median'), '.2f')} s <= {TRAJ_TARGET_S} s",
                           verdict(ref.get("traj_s_median"), TRAJ_TARGET_S)))  # fmt: skip
        if traj and ref.get("traj_ms_per_step") is not None:
            checks.append(("step time averaged over the whole trajectory (incl. frame read-back), default config, "
                           f"paper resolution: {ref['traj_ms_per_step']:.3f} ms <= {STEP_TARGET_MS} ms",
                           verdict(ref["traj_ms_per_step"], STEP_TARGET_MS)))  # fmt: skip
        paper = [r for r in variants if r["resolution"] == "paper"]
        ok = [r for r in paper if (r.get("step_ms_median") or math.inf) <= STEP_TARGET_MS]
        checks.append((f"variants at paper resolution within the step target: {len(ok)} / {len(paper)}",
                       "PASS" if len(ok) == len(paper) else "FAIL"))  # fmt: skip
        if traj:
            ok = [r for r in paper if r.get("traj_s_median") is not None and r["traj_s_median"] <= TRAJ_TARGET_S]
            checks.append((f"variants at paper resolution that finish a trajectory within the target: "
                           f"{len(ok)} / {len(paper)}",
                           "PASS" if len(ok) == len(paper) else "FAIL"))  # fmt: skip
    else:
        checks.append(("targets need the paper resolution (--resolutions paper)", "SKIPPED"))
    lines += ["", "## Targets", ""] + [f"- **{v}** {text}" for text, v in checks]
    errors = [r for r in variants + batched if r.get("error")]
    if errors:
        lines += ["", "## Errors", ""] + [
            f"- {r['resolution']} {r.get('shape', 'default')} {r.get('scheme', '')} {r.get('transfer', '')} "
            f"x{r['scenes']}: `{r['error']}`"
            for r in errors
        ]
    report = "\n".join(lines) + "\n"
    print()
    print(report)

    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    record = {"info": info, "args": vars(args), "variants": variants, "batched": batched,
              "targets": [{"check": t, "result": v} for t, v in checks]}  # fmt: skip
    for name, text in (("mpm_speed.md", report), ("mpm_speed.json", json.dumps(record, indent=2))):
        tmp = out / (name + ".tmp")
        tmp.write_text(text)
        os.replace(tmp, out / name)
    print(f"wrote {out / 'mpm_speed.md'} and {out / 'mpm_speed.json'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
