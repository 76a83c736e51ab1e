"""MPM generator speed-accuracy trade: Courant number x points per cell on the reference column.

Run from the repository root::

    PYTHONPATH=src python benchmarks/mpm_tradeoff.py            # full sweep, 400 frames
    PYTHONPATH=src python benchmarks/mpm_tradeoff.py --quick    # smoke run (2 Courant numbers, 80 frames)

The column is 0.3 x 0.3 m at x0 = 0 (against the left wall), phi = 30 deg, c = 0.1 kPa, default solver settings
otherwise (linear / usf / flip). Every Courant number x points-per-cell pair is one trajectory; the finest
(smallest Courant, most points per cell) is the reference. Runs with different points per cell hold different
point sets, so the errors compare fields: the runout and height time series, an area-occupancy field (points
deposited with cloud-in-cell weights onto the MPM grid) and a symmetric Chamfer distance between point clouds.
Where the points per cell match, the per-point position error is given as well.

Each run's result is cached under ``<out>/mpm_tradeoff_runs/`` (JSON + NPZ, written atomically); a rerun skips
settings already done with the same solver sources (``--fresh`` reruns everything). Writes
``<out>/mpm_tradeoff{,_quick}.md``, ``.json`` and ``.png``.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import os
import re
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from scipy.spatial import cKDTree

import matgns.mpm
from matgns.mpm.material import MohrCoulomb, cfl_time_step
from matgns.mpm.scene import ColumnScene
from matgns.mpm.solver import MPMSolver, SimulationError, SolverConfig

WIDTH = HEIGHT = 0.3
X0 = 0.0
MATERIAL = MohrCoulomb(friction_angle=30.0, cohesion=100.0)
FULL_COURANTS = (0.05, 0.1, 0.2, 0.3, 0.5, 0.7, 0.9, 1.0)
QUICK_COURANTS = (0.2, 0.5)
PPCS = (2, 4)
CACHE_VERSION = 2  # bump when what a cached run records changes
OVERRIDES: dict = {}  # SolverConfig fields set with --set (part of every run's key and cache check)


def solver_config(**kw) -> SolverConfig:
    return SolverConfig(**(OVERRIDES | kw))


def override_tag() -> str:
    return "".join(f"_{k}{v}" for k, v in sorted(OVERRIDES.items()))


def parse_overrides(items: list[str]) -> dict:
    fields = SolverConfig().as_dict()
    out = {}
    for item in items:
        key, sep, raw = item.partition("=")
        if not sep or key not in fields or key in ("courant", "num_frames", "device", "domain", "cell_size"):
            raise SystemExit(f"--set {item!r}: expected KEY=VALUE with KEY a SolverConfig field other than "
                             "courant / num_frames / device / domain / cell_size")  # fmt: skip
        default = fields[key]
        out[key] = raw if isinstance(default, str) else type(default if default is not None else 0.0)(raw)
    return out


def source_hash() -> str:
    """Hash of the MPM sources: a cached run is reused only while the solver code is unchanged."""
    h = hashlib.sha256()
    for path in sorted(Path(matgns.mpm.__file__).parent.glob("*.py")):
        h.update(path.name.encode())
        h.update(path.read_bytes())
    return h.hexdigest()[:16]


def atomic_write(path: Path, write) -> None:
    """``write(tmp_path)`` into a temp file beside ``path``, then os.replace (a crash never leaves half a file)."""
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=path.name + ".", suffix=".tmp")
    os.close(fd)
    try:
        write(Path(tmp))
        os.chmod(tmp, 0o644)  # mkstemp makes 0600 files
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


def series(frames: np.ndarray, ppc: int) -> tuple[np.ndarray, np.ndarray]:
    """Runout length L(t) = max x - x0 and height H(t) = max y, per frame, of the material's extent.

    Points sit half a spacing inside the column's edges, so half a spacing is added: L(0) = L0 and H(0) = H0 at
    every resolution (otherwise 2 x 2 would read 2 % shorter than 4 x 4 before anything moves).
    """
    half = 0.5 * SolverConfig().cell_size / ppc
    return frames[..., 0].max(axis=1) - X0 + half, frames[..., 1].max(axis=1) + half


_warmed = False


def warm_up(device: str) -> None:
    """Compile / load the kernels once before the first timed run."""
    global _warmed
    if not _warmed:
        s = MPMSolver([ColumnScene(particles_per_cell=2)], [MATERIAL], SolverConfig(device=device))
        for _ in range(20):
            s.step()
        s.positions()
        _warmed = True


def run_key(courant: float, ppc: int, frames: int) -> str:
    return f"C{courant:g}_ppc{ppc}_F{frames}{override_tag()}"


def run_cached(runs_dir: Path, settings: dict) -> dict | None:
    key = run_key(settings["courant"], settings["ppc"], settings["frames"])
    jpath, npath = runs_dir / f"{key}.json", runs_dir / f"{key}.npz"
    if not jpath.exists():
        return None
    try:
        rec = json.loads(jpath.read_text())
    except (OSError, ValueError):
        return None
    if any(rec.get(k) != v for k, v in settings.items()):
        return None
    if rec["status"] != "crashed" and not npath.exists():
        return None
    return rec


def run_worker(courant: float, ppc: int, frames: int, device: str, runs_dir: Path, src: str) -> None:
    """Child process: one trajectory, saved as <key>.json + <key>.npz (progress bar on stderr)."""
    key = run_key(courant, ppc, frames)
    settings = {"courant": courant, "ppc": ppc, "frames": frames, "source_hash": src, "version": CACHE_VERSION,
                "overrides": OVERRIDES}  # fmt: skip
    warm_up(device)
    scene = ColumnScene(width=WIDTH, height=HEIGHT, x0=X0, particles_per_cell=ppc)
    config = solver_config(courant=courant, num_frames=frames, device=device)
    t0 = time.perf_counter()
    solver = MPMSolver([scene], [MATERIAL], config)
    t1 = time.perf_counter()
    status, error = "ok", None
    try:
        traj = solver.run(frames, progress=True, desc=key)
    except SimulationError as err:
        status, error = "unstable", str(err)
        traj = np.stack(err.frames) if err.frames else solver.positions()[None]
    wall = time.perf_counter() - t1
    length, height = series(traj, ppc)
    rec = settings | describe(courant, ppc, config) | {
        "status": status,
        "error": error,
        "setup_s": t1 - t0,
        "wall_s": wall,
        "frames_done": len(traj) - 1,
        "L": length.tolist(),
        "H": height.tolist(),
        "device": str(solver.device),
    }
    npath, jpath = runs_dir / f"{key}.npz", runs_dir / f"{key}.json"

    def save_npz(p: Path) -> None:
        with open(p, "wb") as fh:
            np.savez_compressed(fh, positions=traj.astype(np.float32))

    atomic_write(npath, save_npz)
    atomic_write(jpath, lambda p: p.write_text(json.dumps(rec)))


def describe(courant: float, ppc: int, config: SolverConfig) -> dict:
    """What a run is, without running it (so a crashed run still has a row)."""
    dt, spf = config.time_step([MATERIAL])
    scene = ColumnScene(width=WIDTH, height=HEIGHT, x0=X0, particles_per_cell=ppc)
    return {
        "key": run_key(courant, ppc, config.num_frames),
        "particles": len(scene.positions()),
        "dt_s": dt,
        "steps_per_frame": spf,
        "effective_courant": dt / cfl_time_step(config.cell_size, MATERIAL),
    }


def run_one(courant: float, ppc: int, frames: int, device: str, runs_dir: Path, src: str, fresh: bool) -> dict:
    """Cached result, or one child process per run: a solver crash (segfault) then costs that run only."""
    settings = {"courant": courant, "ppc": ppc, "frames": frames, "source_hash": src, "version": CACHE_VERSION,
                "overrides": OVERRIDES}  # fmt: skip
    if not fresh:
        rec = run_cached(runs_dir, settings)
        if rec is not None:
            return rec | {"cached": True}
    job = json.dumps(settings | {"device": device, "runs_dir": str(runs_dir)})
    cmd = [sys.executable, "-X", "faulthandler", os.path.abspath(__file__), "--worker", job]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    rec = run_cached(runs_dir, settings)
    if proc.returncode == 0 and rec is not None and rec.get("wall_s") is not None:
        return rec | {"cached": False}
    # The child died without writing its result: record the crash (cached too: it is deterministic).
    rc = proc.returncode
    sig = f" ({signal.Signals(-rc).name})" if rc < 0 else ""
    done = [int(m) for m in re.findall(r"(\d+)/\d+ \[", proc.stderr)]
    lines = [ln.strip() for ln in proc.stderr.replace("\r", "\n").splitlines() if ln.strip()]
    lines = [ln for ln in lines if not re.search(r"\d+/\d+ \[", ln)]
    tail = next((ln for ln in lines if "error" in ln.lower()), lines[-1] if lines else "")
    config = solver_config(courant=courant, num_frames=frames, device=device)
    rec = settings | describe(courant, ppc, config) | {
        "status": "crashed",
        "error": f"solver process exited with {rc}{sig} after frame >= {max(done, default=0)} of {frames}"
        + (f"; stderr: {tail}" if tail else ""),
        "setup_s": None,
        "wall_s": None,
        "frames_done": max(done, default=0),
        "L": [],
        "H": [],
        "device": device,
    }
    atomic_write(runs_dir / f"{rec['key']}.json", lambda p: p.write_text(json.dumps(rec)))
    return rec | {"cached": False}


def load_positions(runs_dir: Path, rec: dict) -> np.ndarray:
    with np.load(runs_dir / f"{rec['key']}.npz") as z:
        return z["positions"].astype(np.float64)


def occupancy(points: np.ndarray, area_per_point: float, h: float, shape: tuple[int, int]) -> np.ndarray:
    """Area fraction on the grid nodes (spacing h): cloud-in-cell deposit of each point's area, clipped to 1."""
    g = points / h
    i = np.floor(g).astype(int)
    f = g - i
    out = np.zeros(shape)
    for di in (0, 1):
        for dj in (0, 1):
            w = (f[:, 0] if di else 1 - f[:, 0]) * (f[:, 1] if dj else 1 - f[:, 1])
            np.add.at(out, (np.clip(i[:, 0] + di, 0, shape[0] - 1), np.clip(i[:, 1] + dj, 0, shape[1] - 1)), w)
    return np.minimum(out * area_per_point / h**2, 1.0)


def chamfer(a: np.ndarray, b: np.ndarray) -> float:
    """Symmetric mean nearest-neighbour distance between two point clouds."""
    da, _ = cKDTree(b).query(a)
    db, _ = cKDTree(a).query(b)
    return 0.5 * (da.mean() + db.mean())


def compare(runs: list[dict], runs_dir: Path, cell: float) -> dict:
    """Errors of every completed run against the reference (and against the finest run with its own ppc)."""
    ok = [r for r in runs if r["status"] == "ok"]
    cmin = min(r["courant"] for r in runs)
    pmax = max(r["ppc"] for r in runs)
    ref = next((r for r in ok if r["courant"] == cmin and r["ppc"] == pmax), None)
    if ref is None:
        raise SystemExit(f"the reference run (Courant {cmin}, {pmax}x{pmax}) did not finish; nothing to compare")
    finest = {p: min((r for r in ok if r["ppc"] == p), key=lambda r: r["courant"]) for p in {r["ppc"] for r in ok}}
    x_ref = load_positions(runs_dir, ref)
    shape = (int(round(1.0 / cell)) + 2, int(round(1.0 / cell)) + 2)
    area0 = WIDTH * HEIGHT
    occ_ref = occupancy(x_ref[-1], area0 / x_ref.shape[1], cell, shape)
    l_ref, h_ref = np.asarray(ref["L"]), np.asarray(ref["H"])
    positions = {r["key"]: load_positions(runs_dir, r) for r in ok}
    floors = {}
    for r in runs:
        r["runout_norm"] = (r["L"][-1] - WIDTH) / WIDTH if r["status"] == "ok" else None
        r["height_norm"] = r["H"][-1] / HEIGHT if r["status"] == "ok" else None
    for r in runs:
        if r["status"] != "ok":
            continue
        x = positions[r["key"]]
        length, height = np.asarray(r["L"]), np.asarray(r["H"])
        r["d_runout_norm"] = r["runout_norm"] - ref["runout_norm"]
        r["d_height_norm"] = r["height_norm"] - ref["height_norm"]
        r["runout_rms"] = float(np.sqrt(np.mean(((length - l_ref) / WIDTH) ** 2)))
        r["height_rms"] = float(np.sqrt(np.mean(((height - h_ref) / HEIGHT) ** 2)))
        occ = occupancy(x[-1], area0 / x.shape[1], cell, shape)
        r["occupancy_l1"] = float(np.abs(occ - occ_ref).sum() * cell**2 / area0)
        r["chamfer_final_mm"] = 1e3 * chamfer(x[-1], x_ref[-1])
        if r["ppc"] not in floors:  # what two resolutions differ by before anything moves
            floors[r["ppc"]] = 1e3 * chamfer(x[0], x_ref[0])
        r["chamfer_floor_mm"] = floors[r["ppc"]]
        r["particle_err_ref_mm"] = (
            float(1e3 * np.linalg.norm(x - x_ref, axis=-1).mean()) if x.shape == x_ref.shape else None
        )
        fin = positions[finest[r["ppc"]]["key"]]
        r["particle_err_same_ppc_mm"] = float(1e3 * np.linalg.norm(x - fin, axis=-1).mean())
        r["same_ppc_ref"] = finest[r["ppc"]]["key"]
    return ref


def fmt(x, spec: str = ".3f") -> str:
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, spec)


def table(runs: list[dict], ref: dict) -> str:
    head = (
        "| Courant | eff. C | ppc | points | dt (us) | steps/frame | wall s | (L_f-L0)/L0 | H_f/H0 | "
        "runout RMS err (L0) | height RMS err (H0) | occupancy L1 (A0) | Chamfer final (mm) | "
        "per-point err vs ref (mm) | per-point err vs finest same ppc (mm) | status |"
    )
    lines = [head, "|" + "---:|" * 15 + "---|"]
    for r in sorted(runs, key=lambda r: (r["ppc"], r["courant"])):
        tag = " (ref)" if r["key"] == ref["key"] else ""
        status = r["status"]
        if r["status"] == "unstable":
            status = f"**unstable** at frame {r['frames_done'] + 1}"
        elif r["status"] == "crashed":
            status = f"**crashed** after frame >= {r['frames_done']}"
        lines.append(
            f"| {r['courant']:g}{tag} | {r['effective_courant']:.3f} | {r['ppc']}x{r['ppc']} | {r['particles']} | "
            f"{r['dt_s'] * 1e6:.1f} | {r['steps_per_frame']} | {fmt(r['wall_s'], '.2f')} | "
            f"{fmt(r.get('runout_norm'))} | {fmt(r.get('height_norm'))} | "
            f"{fmt(r.get('runout_rms'), '.4f')} | {fmt(r.get('height_rms'), '.4f')} | "
            f"{fmt(r.get('occupancy_l1'), '.4f')} | {fmt(r.get('chamfer_final_mm'), '.2f')} | "
            f"{fmt(r.get('particle_err_ref_mm'), '.2f')} | {fmt(r.get('particle_err_same_ppc_mm'), '.2f')} | "
            f"{status} |"
        )
    return "\n".join(lines)


def plot(runs: list[dict], ref: dict, path: Path, frame_dt: float) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    ok = [r for r in runs if r["status"] == "ok"]
    ppcs = sorted({r["ppc"] for r in runs})
    courants = sorted({r["courant"] for r in runs})
    cmap = plt.get_cmap("viridis")
    color = {c: cmap(i / max(1, len(courants) - 1)) for i, c in enumerate(courants)}
    marker = dict(zip(ppcs, "os^dv"))
    fig, axes = plt.subplots(2, 2, figsize=(14, 10))
    for ax, metric, label in (
        (axes[0, 0], "runout_rms", "runout time-series RMS error  |L(t) - L_ref(t)| / L0"),
        (axes[0, 1], "chamfer_final_mm", "Chamfer distance to reference, final frame (mm)"),
    ):
        for p in ppcs:
            pts = sorted((r for r in ok if r["ppc"] == p and r["key"] != ref["key"]), key=lambda r: r["courant"])
            pts = [r for r in pts if r.get(metric) is not None and r[metric] > 0]
            if not pts:
                continue
            xs, ys = [r["wall_s"] for r in pts], [r[metric] for r in pts]
            ax.plot(xs, ys, marker=marker[p], label=f"{p}x{p} points/cell")
            for r, x, y in zip(pts, xs, ys):
                ax.annotate(f"C={r['courant']:g}", (x, y), textcoords="offset points", xytext=(5, 4), fontsize=8)
        if metric == "chamfer_final_mm":
            for p in ppcs:
                floor = next((r["chamfer_floor_mm"] for r in ok if r["ppc"] == p and r["chamfer_floor_mm"] > 0), None)
                if floor:
                    ax.axhline(floor, ls=":", color="grey")
                    ax.annotate(f"{p}x{p} vs ref at t=0 (resolution floor)", (0.02, floor), fontsize=8,
                                xycoords=("axes fraction", "data"), xytext=(0, 3),
                                textcoords="offset points")  # fmt: skip
        ax.axvline(ref["wall_s"], ls="--", color="k", lw=0.8)
        ax.annotate(f"reference C={ref['courant']:g}, {ref['ppc']}x{ref['ppc']}", (ref["wall_s"], 0.97),
                    xycoords=("data", "axes fraction"), rotation=90, ha="right", va="top", fontsize=8)  # fmt: skip
        ax.set(xscale="log", yscale="log", xlabel="wall time per 1 s trajectory (s)", ylabel=label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend()
    for ax, key, norm, offset, label in (
        (axes[1, 0], "L", WIDTH, WIDTH, "normalised runout (L(t) - L0) / L0"),
        (axes[1, 1], "H", HEIGHT, 0.0, "normalised height H(t) / H0"),
    ):
        for r in sorted((r for r in runs if r[key]), key=lambda r: (r["ppc"], r["courant"])):
            vals = (np.asarray(r[key]) - offset) / norm
            t = np.arange(len(vals)) * frame_dt
            is_ref = r["key"] == ref["key"]
            ax.plot(t, vals, color="k" if is_ref else color[r["courant"]], lw=2.2 if is_ref else 1.0,
                    ls="-" if r["ppc"] == max(ppcs) else "--",
                    label=f"C={r['courant']:g}, {r['ppc']}x{r['ppc']}" + (" (ref)" if is_ref else "")
                    + ("" if r["status"] == "ok" else " unstable"))  # fmt: skip
        ax.set(xlabel="t (s)", ylabel=label)
        ax.grid(True, alpha=0.3)
    axes[1, 0].legend(fontsize=7, ncol=2)
    fig.suptitle(
        f"MPM speed vs accuracy: column {WIDTH} x {HEIGHT} m, phi = {MATERIAL.friction_angle:g} deg, "
        f"c = {MATERIAL.cohesion / 1e3:g} kPa (solid: {max(ppcs)}x{max(ppcs)}, dashed: fewer points/cell)"
    )
    fig.tight_layout()
    atomic_write(path, lambda p: fig.savefig(p, dpi=110, format="png"))
    plt.close(fig)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frames", type=int, default=None, help="frames per trajectory (default 400; 80 with --quick)")
    ap.add_argument("--quick", action="store_true", help=f"smoke run: Courant {QUICK_COURANTS}, 80 frames")
    ap.add_argument("--courants", default=None, help=f"comma-separated (default {','.join(map(str, FULL_COURANTS))})")
    ap.add_argument("--ppc", default=",".join(map(str, PPCS)), help="comma-separated points per cell side")
    ap.add_argument("--device", default="auto")
    ap.add_argument("--out", default="outputs/benchmarks")
    ap.add_argument("--fresh", action="store_true", help="ignore cached runs")
    ap.add_argument("--figure", default=None, help="also save the plot here (e.g. docs/figures/mpm_tradeoff.png)")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="override a SolverConfig field for every run, e.g. --set flip_ratio=1.0 (repeatable)")
    ap.add_argument("--worker", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.worker:
        job = json.loads(args.worker)
        OVERRIDES.update(job["overrides"])
        run_worker(job["courant"], job["ppc"], job["frames"], job["device"], Path(job["runs_dir"]),
                   job["source_hash"])  # fmt: skip
        return 0

    frames = args.frames or (80 if args.quick else 400)
    courants = list(QUICK_COURANTS if args.quick else FULL_COURANTS)
    if args.courants:
        courants = [float(c) for c in args.courants.split(",")]
    ppcs = [int(p) for p in args.ppc.split(",")]
    out = Path(args.out)
    runs_dir = out / "mpm_tradeoff_runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    src = source_hash()
    OVERRIDES.update(parse_overrides(args.set))
    config = solver_config()

    runs = []
    t_start = time.perf_counter()
    for ppc in ppcs:
        for c in sorted(courants):
            rec = run_one(c, ppc, frames, args.device, runs_dir, src, args.fresh)
            runs.append(rec)
            note = "cached" if rec["cached"] else f"{fmt(rec['wall_s'], '.1f')} s"
            extra = "" if rec["status"] == "ok" else f"  UNSTABLE: {rec['error']}"
            print(f"  C={c:<5g} ppc={ppc}: {rec['steps_per_frame']} steps/frame, {note}{extra}", flush=True)
    ref = compare(runs, runs_dir, config.cell_size)

    suffix = ("_quick" if args.quick else "") + override_tag()
    lines = [
        f"# MPM speed-accuracy trade ({frames} frames = {frames * config.frame_dt:g} s)",
        "",
        f"Column {WIDTH} x {HEIGHT} m at x0 = {X0}, phi = {MATERIAL.friction_angle:g} deg, "
        f"c = {MATERIAL.cohesion / 1e3:g} kPa, E = {MATERIAL.youngs_modulus:g} Pa "
        f"(c_p = {MATERIAL.p_wave_speed:.2f} m/s, dx/c_p = {cfl_time_step(config.cell_size, MATERIAL) * 1e6:.1f} us); "
        f"solver {config.shape} / {config.scheme} / {config.transfer}, flip_ratio {config.flip_ratio}, "
        f"damping {config.damping}, wall friction {config.wall_friction}, cell {config.cell_size} m"
        + (f" (--set {OVERRIDES})" if OVERRIDES else "") + ", "
        f"device `{ref['device']}`. "
        f"Reference: Courant {ref['courant']:g}, {ref['ppc']}x{ref['ppc']} points per cell.",
        "",
        table(runs, ref),
        "",
        "- eff. C = dt / (dx / c_p): dt is rounded down so a whole number of steps fits one frame.",
        "- wall s: stepping plus frame read-back for one trajectory (kernels compiled beforehand); single run.",
        "- runout / height RMS err: RMS over frames of the difference to the reference series, in L0 / H0.",
        "- occupancy L1: area fraction deposited (cloud-in-cell) on the MPM grid nodes at the final frame; "
        "integral of |f - f_ref| over the integral of the initial column area.",
        "- Chamfer: symmetric mean nearest-neighbour distance between final point clouds; a run with fewer points "
        "per cell can never reach 0 (see the t = 0 floor below).",
        "- per-point err: mean over frames and points of |x - x_ref| (same points only).",
    ]
    floors = sorted({(r["ppc"], r["chamfer_floor_mm"]) for r in runs if r.get("chamfer_floor_mm") is not None})
    lines += [f"- Chamfer floor at t = 0, {p}x{p} vs reference: {f:.2f} mm" for p, f in floors]
    bad = [r for r in runs if r["status"] != "ok"]
    if bad:
        lines += ["", "## Unstable runs", ""] + [
            f"- Courant {r['courant']:g}, {r['ppc']}x{r['ppc']}: `{r['error']}`" for r in bad
        ]
    report = "\n".join(lines) + "\n"
    print()
    print(report)
    atomic_write(out / f"mpm_tradeoff{suffix}.md", lambda p: p.write_text(report))
    record = {"frames": frames, "source_hash": src, "reference": ref["key"],
              "runs": [{k: v for k, v in r.items() if k not in ("L", "H")} | {"L": r["L"], "H": r["H"]}
                       for r in runs]}  # fmt: skip
    atomic_write(out / f"mpm_tradeoff{suffix}.json", lambda p: p.write_text(json.dumps(record, indent=1)))
    plot(runs, ref, out / f"mpm_tradeoff{suffix}.png", config.frame_dt)
    if args.figure:
        plot(runs, ref, Path(args.figure), config.frame_dt)
    print(f"wrote {out}/mpm_tradeoff{suffix}.md/.json/.png in {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
