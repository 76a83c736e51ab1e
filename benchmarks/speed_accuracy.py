"""Speed-accuracy trade of the MPM and the GNS in one run on one machine: time per trajectory vs error, Pareto plot.

Run from the repository root::

    python benchmarks/speed_accuracy.py                  # full: 16 MPM settings, 6 GNS variants (trains 4)
    python benchmarks/speed_accuracy.py --quick          # smoke run: 2 MPM settings, 2 GNS variants, 40 frames
    python benchmarks/speed_accuracy.py --figure docs/figures/speed_accuracy.png

Every point simulates the same held-out column, the reference of ``mpm_tradeoff.py`` (0.3 x 0.3 m at x0 = 0 against
the left wall, phi 30 deg, c 0.1 kPa; no training column touches the wall), and is scored against the finest MPM run
(Courant 0.05, 4 x 4 points per cell) with the field measures of ``mpm_tradeoff.py``: runout and height time-series
RMS error, Chamfer distance between the final point clouds, the mean per-point error where the point sets match.

* **MPM points**: Courant number x points per cell, run and cached by ``mpm_tradeoff.py`` (imported; its cache under
  ``<out>/mpm_tradeoff_runs/`` is shared). The trajectories come from that cache; their wall times are re-measured
  here (``--repeats`` timing rounds, each timing every MPM setting and rolling out every GNS variant once, so all
  points share the load of the same minutes on a shared machine): every time in the table is from this run.
* **GNS points**: the cpu-scale GNS of ``conf/`` (``scale=cpu``) and one-factor variants: 5 instead of 10
  message-passing blocks, latent 128 instead of 64, connectivity radius 0.03 instead of 0.0225 m, each trained with
  ``GNSModule`` + a Lightning Trainer on ``data/pretrain_cpu`` for ``--train-steps`` steps from the same seed (lr
  decaying tenfold over the run, as the preset does over its 5,000 steps); and two inference-only variants of the
  base model: bfloat16 autocast, and ``--batch`` copies of the column rolled out together as one batched graph
  (time per trajectory = wall / copies). Checkpoints are cached under ``<out>/speed_accuracy_runs/<key>/``, keyed by
  the settings, the dataset plan and a hash of the GNS sources; an interrupted training resumes from its last
  checkpoint. The GNS rolls out from the first 6 frames of the MPM run at its training resolution (2 x 2, the
  dataset's Courant number); its error against that run (model error) is given beside its error against the
  reference (model + resolution error).

Times: warm (kernels compiled, a short rollout first), median of ``--repeats``; per frame and per 1 s trajectory
(= per frame x 400). Warp's CPU kernels are single-threaded; torch runs ``--threads`` threads (default 1: like for
like with the MPM, and stable on a shared CPU, where two spin-waiting torch threads measured up to 10x slower).
The GNS errors are those of a ``--train-steps`` model (default 400 steps): what that budget buys, not what a GNS
can reach (the reference trains millions of steps). Writes ``<out>/speed_accuracy{,_quick}.md``, ``.json``, ``.png``.
"""

from __future__ import annotations

import argparse
import contextlib
import hashlib
import json
import logging
import math
import os
import shutil
import sys
import time
import warnings
from dataclasses import asdict, dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
import mpm_tradeoff as mt  # noqa: E402  (the trade-off benchmark's runs, cache and error measures)

from matgns.atomic import atomic_path, atomic_write, write_json  # noqa: E402
from matgns.models.gns import INPUT_SEQUENCE_LENGTH  # noqa: E402
from matgns.runtime import cpu_name  # noqa: E402

FRAMES_PER_SECOND = 400  # one 1 s trajectory
QUICK_MPM = ((0.05, 4), (0.5, 2))  # the reference and the GNS's training resolution
ALT = {"blocks": 5, "latent": 128, "radius": 0.03}  # the second value of each one-factor GNS variant
VARIANTS = ("base", "blocks", "latent", "radius", "bf16", "batch")
QUICK_VARIANTS = ("base", "bf16")
CACHE_VERSION = 1  # bump when what a cached training records changes
# What defines a pretrained GNS (network, features, samples and their order, loss and optimiser): a change to any of
# them retrains the cached variants (conservative: a change to validation code in lit.py retrains too).
TRAINING_SOURCES = ("models/gns.py", "models/mlp.py", "graph", "lit.py", "data/samples.py", "data/datamodule.py")
METRICS = {"runout_rms": "runout RMS error (L0)", "chamfer_final_mm": "Chamfer distance, final frame (mm)"}


# ---------------------------------------------------------------------------------------------------- set-up


def project_config():
    """The composed ``train.py`` config: the base GNS, its optimiser and its dataset come from ``conf/``, not here."""
    os.environ.setdefault("PROJECT_ROOT", str(ROOT))
    from hydra import compose, initialize_config_dir

    with initialize_config_dir(config_dir=str(ROOT / "conf"), version_base="1.3"):
        return compose("train", overrides=["logger=none"])


def device_line() -> str:
    load = " / ".join(f"{x:.1f}" for x in os.getloadavg()) if hasattr(os, "getloadavg") else "n/a"
    threads = torch.get_num_threads()
    return (f"{cpu_name()}, {os.cpu_count()} logical cores, torch {torch.__version__} with {threads} "
            f"thread{'s' if threads != 1 else ''} (GNS), Warp CPU kernels single-threaded (MPM), no GPU used; "
            f"load average {load} (1 / 5 / 15 min)")  # fmt: skip


def sources_hash(*folders: Path) -> str:
    """A cached checkpoint is reused only while the code that trained and runs it is unchanged."""
    h = hashlib.sha256()
    for folder in folders:
        for path in sorted(folder.rglob("*.py")) if folder.is_dir() else [folder]:
            h.update(path.name.encode())
            h.update(path.read_bytes())
    return h.hexdigest()[:16]


def fmt(x: Any, spec: str = ".3g") -> str:
    return mt.fmt(x, spec)


# ---------------------------------------------------------------------------------------------------- errors


def errors(x: np.ndarray, ppc: int, ref_x: np.ndarray, ref_ppc: int, tag: str = "") -> dict[str, float | None]:
    """The measures of ``mpm_tradeoff.compare`` for one trajectory [T, N, 2] against one reference run.

    Written once for MPM and GNS points alike (``check_against_tradeoff`` verifies it reproduces ``compare``).
    A trajectory shorter than the reference (a rollout that stopped) is compared on its own frames.
    """
    n = len(x)
    length, height = mt.series(x, ppc)
    l_ref, h_ref = mt.series(ref_x[:n], ref_ppc)
    w, h = mt.WIDTH, mt.HEIGHT
    cell = mt.SolverConfig().cell_size
    shape = (int(round(1.0 / cell)) + 2, int(round(1.0 / cell)) + 2)
    occ = mt.occupancy(x[-1], w * h / x.shape[1], cell, shape)
    occ_ref = mt.occupancy(ref_x[n - 1], w * h / ref_x.shape[1], cell, shape)
    out = {
        "runout_norm": float((length[-1] - w) / w),
        "height_norm": float(height[-1] / h),
        "d_runout_norm": float((length[-1] - l_ref[-1]) / w),
        "runout_rms": float(np.sqrt(np.mean(((length - l_ref) / w) ** 2))),
        "height_rms": float(np.sqrt(np.mean(((height - h_ref) / h) ** 2))),
        "occupancy_l1": float(np.abs(occ - occ_ref).sum() * cell**2 / (w * h)),
        "chamfer_final_mm": 1e3 * mt.chamfer(x[-1], ref_x[n - 1]),
        "particle_err_mm": float(1e3 * np.linalg.norm(x - ref_x[:n], axis=-1).mean())
        if x.shape[1:] == ref_x.shape[1:] else None,
    }  # fmt: skip
    return {k + tag: v for k, v in out.items()}


def check_against_tradeoff(mpm: list[dict], runs_dir: Path) -> float:
    """Largest difference between ``errors`` and ``mpm_tradeoff.compare`` on the MPM points (should be ~1e-9)."""
    runs = json.loads(json.dumps([p["run"] for p in mpm]))
    mt.compare(runs, runs_dir, mt.SolverConfig().cell_size)
    worst = 0.0
    pairs = (("runout_rms", "runout_rms"), ("height_rms", "height_rms"), ("chamfer_final_mm", "chamfer_final_mm"),
             ("occupancy_l1", "occupancy_l1"), ("particle_err_mm", "particle_err_ref_mm"))  # fmt: skip
    for p, r in zip(mpm, runs):
        for mine, theirs in pairs:
            if p.get(mine) is not None and r.get(theirs) is not None:
                worst = max(worst, abs(p[mine] - r[theirs]) / max(1.0, abs(r[theirs])))
    return worst


# ---------------------------------------------------------------------------------------------------- MPM points


def mpm_points(settings: list[tuple[float, int]], frames: int, runs_dir: Path, fresh: bool) -> list[dict]:
    """Trajectories from the trade-off cache (simulated if missing; then that run's wall time is a first sample)."""
    runs_dir.mkdir(parents=True, exist_ok=True)
    src = mt.source_hash()
    points = []
    for courant, ppc in settings:
        rec = mt.run_one(courant, ppc, frames, "cpu", runs_dir, src, fresh)
        fresh_wall = [] if rec["cached"] or rec["wall_s"] is None else [rec["wall_s"]]
        print(f"  MPM C={courant:g} {ppc}x{ppc}: {'cached' if rec['cached'] else 'simulated'} ({rec['status']})",
              flush=True)  # fmt: skip
        points.append({"kind": "MPM", "name": f"MPM C={courant:g} {ppc}x{ppc}", "short": f"C={courant:g} {ppc}x{ppc}",
                       "courant": courant, "ppc": ppc, "key": rec["key"], "run": rec, "times_s": fresh_wall,
                       "status": rec["status"]})  # fmt: skip
    return points


def mpm_timing_pass(points: list[dict], r: int, frames: int, timing_dir: Path) -> None:
    """Timing-only run r of every setting that lacks it (one child process each, warm; result files dropped)."""
    timing_dir.mkdir(parents=True, exist_ok=True)
    src = mt.source_hash()
    for p in points:
        if len(p["times_s"]) > r or p["status"] != "ok":
            continue
        rec = mt.run_one(p["courant"], p["ppc"], frames, "cpu", timing_dir, src, True)
        for suffix in (".json", ".npz"):
            (timing_dir / f"{rec['key']}{suffix}").unlink(missing_ok=True)
        if rec["status"] == "ok" and rec["wall_s"] is not None:
            p["times_s"].append(rec["wall_s"])


def finish_mpm(p: dict) -> None:
    """Median time per frame of an MPM point (the cached run's own time if no timing run finished)."""
    rec = p["run"]
    wall = float(np.median(p["times_s"])) if p["times_s"] else rec["wall_s"]
    done = max(1, rec["frames_done"])
    p |= {"timed_here": bool(p["times_s"]), "particles": rec["particles"], "parameters": None,
          "dt_us": rec["dt_s"] * 1e6, "steps_per_frame": rec["steps_per_frame"], "frames": done,
          "ms_per_frame": None if wall is None else 1e3 * wall / done,
          "s_per_traj": None if wall is None else wall / done * FRAMES_PER_SECOND, "device": rec["device"]}  # fmt: skip


# ---------------------------------------------------------------------------------------------------- GNS points


@dataclass(frozen=True)
class Variant:
    """One GNS point: an architecture (trained) and how it is run (dtype, trajectories per batch)."""

    name: str
    blocks: int
    latent: int
    radius: float
    dtype: str = "float32"
    batch: int = 1

    @property
    def label(self) -> str:
        extra = ("" if self.dtype == "float32" else ", bf16") + ("" if self.batch == 1 else f", batch {self.batch}")
        return f"GNS {self.blocks}x{self.latent} R={self.radius:g}{extra}"

    @property
    def short(self) -> str:
        """What the variant changes, for the plot."""
        return {"base": f"base {self.blocks}x{self.latent}", "blocks": f"{self.blocks} blocks",
                "latent": f"latent {self.latent}", "radius": f"R={self.radius:g}", "bf16": "bf16",
                "batch": f"batch {self.batch}"}[self.name]  # fmt: skip


def make_variants(cfg, batch: int) -> dict[str, Variant]:
    net = cfg.model.net
    base = Variant("base", int(net.num_message_passing), int(net.latent_dim), float(cfg.data.connectivity_radius))
    return {
        "base": base,
        "blocks": replace(base, name="blocks", blocks=ALT["blocks"]),
        "latent": replace(base, name="latent", latent=ALT["latent"]),
        "radius": replace(base, name="radius", radius=ALT["radius"]),
        "bf16": replace(base, name="bf16", dtype="bfloat16"),
        "batch": replace(base, name="batch", batch=batch),
    }


def train_settings(cfg, v: Variant, steps: int) -> dict:
    """Everything a trained checkpoint depends on (its cache key hashes this)."""
    from omegaconf import OmegaConf

    from matgns.data.npz_format import load_metadata_json

    net = OmegaConf.to_container(cfg.model.net, resolve=True) | {
        "num_message_passing": v.blocks, "latent_dim": v.latent, "hidden_dim": v.latent,
        "connectivity_radius": v.radius,
    }  # fmt: skip
    meta = load_metadata_json(Path(cfg.dataset_dir) / "metadata.json")
    return {
        "net": net,
        "optimizer": {"lr": float(cfg.model.optimizer.lr), "decay_steps": steps,
                      "lr_min": float(cfg.model.optimizer.lr_min)},  # fmt: skip
        "steps": steps,
        "batch_size": int(cfg.loader.batch_size),
        "seed": int(cfg.seed),
        "dataset": str(Path(cfg.dataset_dir).name),
        "dataset_plan": meta.get("plan_sha256"),
        "sources": sources_hash(*(ROOT / "src/matgns" / f for f in TRAINING_SOURCES)),
        "version": CACHE_VERSION,
    }


def train_key(settings: dict) -> str:
    net = settings["net"]
    digest = hashlib.sha256(json.dumps(settings, sort_keys=True).encode()).hexdigest()[:8]
    return (f"B{net['num_message_passing']}_L{net['latent_dim']}_R{net['connectivity_radius']:g}_"
            f"S{settings['steps']}_seed{settings['seed']}_{digest}")  # fmt: skip


class LossTrace:
    """Keeps every training-step loss (a Lightning callback, built lazily so importing this file stays light)."""

    @staticmethod
    def make():
        import lightning as L

        class _Trace(L.Callback):
            def __init__(self) -> None:
                self.losses: list[float] = []
                self.steps: list[int] = []

            def on_train_batch_end(self, trainer, module, outputs, batch, batch_idx) -> None:
                loss = outputs["loss"] if isinstance(outputs, dict) else outputs
                self.losses.append(float(loss))
                self.steps.append(int(trainer.global_step))

        return _Trace()


def train_variant(cfg, v: Variant, steps: int, runs_dir: Path, fresh: bool):
    """The trained ``GNSModule`` of ``v``'s architecture: from the cache, or trained now (resuming if interrupted)."""
    import lightning as L
    from lightning.pytorch.callbacks import ModelCheckpoint

    from matgns.data.datamodule import GNSDataModule
    from matgns.lit import GNSModule, load_module

    logging.getLogger("lightning.pytorch").setLevel(logging.WARNING)  # after the import, which sets INFO
    settings = train_settings(cfg, v, steps)
    key = train_key(settings)
    folder = runs_dir / key
    ckpt, info = folder / "model.ckpt", folder / "train.json"
    if fresh and folder.exists():
        shutil.rmtree(folder)
    if ckpt.is_file() and info.is_file():
        rec = json.loads(info.read_text())
        if rec.get("settings") == settings:
            return load_module(ckpt), rec | {"cached": True}
    folder.mkdir(parents=True, exist_ok=True)
    resume_dir = folder / "resume"
    resume = resume_dir / "last.ckpt"
    if resume.is_file():
        try:
            torch.load(resume, map_location="cpu", weights_only=True)
        except Exception as err:  # a torn file from a kill: start again
            print(f"  {key}: unreadable {resume.name} ({type(err).__name__}); training from scratch")
            shutil.rmtree(resume_dir)
    L.seed_everything(settings["seed"], workers=True, verbose=False)
    dm = GNSDataModule(cfg.dataset_dir, batch_size=settings["batch_size"], num_workers=0, seed=settings["seed"])
    dm.setup("fit")
    module = GNSModule(model=settings["net"], metadata=dm.metadata, optimizer=settings["optimizer"],
                       validation={"rollout_steps": 1})  # fmt: skip
    trace = LossTrace.make()
    saver = ModelCheckpoint(dirpath=resume_dir, save_last=True, save_top_k=0, every_n_train_steps=max(1, steps // 10))
    trainer = L.Trainer(
        accelerator="cpu", devices=1, max_steps=steps, max_epochs=-1, limit_val_batches=0, num_sanity_val_steps=0,
        logger=False, callbacks=[trace, saver], enable_model_summary=False, default_root_dir=folder,
    )  # fmt: skip
    started = resume.is_file()
    t0 = time.perf_counter()
    trainer.fit(module, datamodule=dm, ckpt_path=str(resume) if started else None)
    wall = time.perf_counter() - t0
    with atomic_path(ckpt, keep_suffix=True) as tmp:
        trainer.save_checkpoint(tmp, weights_only=True)  # weights + hyperparameters: all a rollout needs
    tail = trace.losses[-max(1, len(trace.losses) // 10):]
    rec = {
        "settings": settings, "key": key, "wall_s": wall, "resumed": started, "steps_done": int(trainer.global_step),
        "s_per_step": wall / max(1, len(trace.losses)), "loss_last_10pct": float(np.mean(tail)) if tail else None,
        "parameters": sum(p.numel() for p in module.gns.parameters()),
        "loss_curve": [[s, loss] for s, loss in zip(trace.steps, trace.losses)][:: max(1, steps // 200)],
    }  # fmt: skip
    write_json(info, rec)
    shutil.rmtree(resume_dir, ignore_errors=True)
    return module.eval(), rec | {"cached": False}


class GNSRoll:
    """Rollouts of one variant from the first frames of ``truth`` [T, N, 2]: warmed up once, then timed one at a time
    (so the timing rounds can interleave every variant and the MPM under the same machine load)."""

    def __init__(self, module, v: Variant, truth: np.ndarray) -> None:
        from matgns.data.trajectory import SAND_TYPE

        self.v, self.model, self.n = v, module.gns.eval(), truth.shape[1]
        self.gt = torch.from_numpy(truth.astype(np.float32)).repeat(1, v.batch, 1)  # copies along the particles
        self.types = torch.full((self.n * v.batch,), SAND_TYPE, dtype=torch.long)
        self.batch = torch.repeat_interleave(torch.arange(v.batch), self.n)
        self.times: list[float] = []
        self.result = None
        self.once(min(3, len(truth) - self.model.config.input_sequence_length))  # warm-up

    def once(self, steps: int | None = None):
        from matgns.rollout import rollout

        bf16 = self.v.dtype == "bfloat16"
        ctx = torch.autocast("cpu", dtype=torch.bfloat16) if bf16 else contextlib.nullcontext()
        with ctx:  # escape check off: a particle through a wall costs accuracy (counted in finish), not the timing
            return rollout(self.model, self.gt, self.types, self.batch, num_steps=steps, escape_margin=1e9)

    def timed(self) -> None:
        t0 = time.perf_counter()
        self.result = self.once()
        self.times.append(time.perf_counter() - t0)

    def finish(self) -> dict:
        """The point: median times, graph 0's trajectory (``positions``), what went wrong in the rollout."""
        v, model, n, result = self.v, self.model, self.n, self.result
        pos = result.positions.float().numpy()
        pred = pos[:, :n].astype(np.float64)
        spread = float(np.abs(pos - np.tile(pos[:, :n], (1, v.batch, 1))).max()) if v.batch > 1 else 0.0
        lo, hi = model.bounds[:, 0].numpy(), model.bounds[:, 1].numpy()
        outside = ((pred < lo) | (pred > hi)).any(axis=-1)
        left = np.nonzero(outside.any(axis=1))[0]
        length = model.config.input_sequence_length
        predicted = result.num_frames - length
        wall = float(np.median(self.times))
        with torch.inference_mode():
            edges = model.build_graph(self.gt[length - 1], self.batch).shape[1] / (n * v.batch)
        notes = []
        if result.failure is not None:
            notes.append(f"rollout stopped at frame {result.failure['frame']} ({result.failure['reason']})")
        if len(left):
            notes.append(f"{int(outside[-1].sum())} particles outside the box at the end (first at frame {left[0]})")
        if v.batch > 1:
            notes.append(f"{v.batch} copies batched; max difference between copies {spread * 1e3:.2g} mm")
        return {
            "kind": "GNS", "name": v.label, "short": v.short, "variant": asdict(v),
            "status": "ok" if result.failure is None else "stopped", "particles": n,
            "parameters": sum(p.numel() for p in model.parameters()), "edges_per_particle": edges,
            "frames": predicted, "times_s": self.times, "timed_here": True,
            "ms_per_frame": 1e3 * wall / max(1, predicted) / v.batch,
            "s_per_traj": wall / max(1, predicted) / v.batch * FRAMES_PER_SECOND,
            "notes": "; ".join(notes), "positions": pred,
        }  # fmt: skip


# ---------------------------------------------------------------------------------------------------- report


def pareto(points: list[dict], metric: str) -> list[str]:
    """Names of the points no other point beats in both time and ``metric`` (lower is better for both)."""
    pts = sorted((p for p in points if p.get(metric) and p.get("s_per_traj") and p["status"] == "ok"),
                 key=lambda p: (p["s_per_traj"], p[metric]))  # fmt: skip
    front, best = [], math.inf
    for p in pts:
        if p[metric] < best:
            front.append(p["name"])
            best = p[metric]
    return front


def table(points: list[dict], ref: dict, test: dict) -> str:
    own = f"C={test['courant']:g} {test['ppc']}x{test['ppc']}"
    head = (f"| point | particles | parameters | edges / particle | ms / frame | s / 1 s traj | runout RMS err (L0) | "
            f"height RMS err (H0) | Chamfer final (mm) | per-point err vs ref (mm) | runout RMS vs MPM {own} | "
            f"Chamfer vs MPM {own} (mm) | per-point vs MPM {own} (mm) | train steps (s) | "
            "Pareto (runout / Chamfer) | notes |")  # fmt: skip
    lines = [head, "|---|" + "---:|" * 13 + "---|---|"]
    for p in points:
        tag = " (ref)" if p is ref else (" (GNS input)" if p is test else "")
        train = "—" if p["kind"] == "MPM" else f"{p['train']['steps_done']} ({p['train']['wall_s']:.0f})"
        if p["kind"] == "GNS" and p["train"]["resumed"]:
            train += ", resumed"
        if p["kind"] == "GNS" and (p["variant"]["dtype"] != "float32" or p["variant"]["batch"] > 1):
            train = "base model"
        front = "/".join("x" if p["name"] in p0 else "·" for p0 in (p["front_runout"], p["front_chamfer"]))
        notes = p.get("notes", "")
        if p["kind"] == "MPM":
            notes = f"dt {p['dt_us']:.1f} us, >= {p['steps_per_frame']} steps/frame" + ("" if p["timed_here"] else
                                                                                        ", time from the cache")
            if p["status"] != "ok":
                notes += f"; **{p['status']}**: {p['run']['error']}"
        lines.append(
            f"| {p['name']}{tag} | {p['particles']} | {fmt(p['parameters'], ',')} | "
            f"{fmt(p.get('edges_per_particle'), '.1f')} | {fmt(p['ms_per_frame'], '.2f')} | "
            f"{fmt(p['s_per_traj'], '.2f')} | {fmt(p.get('runout_rms'), '.4f')} | {fmt(p.get('height_rms'), '.4f')} | "
            f"{fmt(p.get('chamfer_final_mm'), '.2f')} | {fmt(p.get('particle_err_mm'), '.2f')} | "
            f"{fmt(p.get('runout_rms_own'), '.4f')} | {fmt(p.get('chamfer_final_mm_own'), '.2f')} | "
            f"{fmt(p.get('particle_err_mm_own'), '.2f')} | {train} | {front} | {notes} |"
        )
    return "\n".join(lines)


def plot(points: list[dict], ref: dict, floor_mm: float | None, title: str, paths: list[Path]) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    colours = {"MPM": "tab:blue", "GNS": "tab:orange"}
    fig, axes = plt.subplots(1, 2, figsize=(15, 6.5))
    for ax, (metric, label) in zip(axes, METRICS.items()):
        for kind in ("MPM", "GNS"):
            pts = [p for p in points if p["kind"] == kind and p.get(metric) and p.get("s_per_traj")]
            for i, p in enumerate(pts):
                marker = "s" if p.get("ppc") == 4 else "o"
                hollow = p["status"] != "ok" or "outside the box" in p.get("notes", "")
                ax.scatter(p["s_per_traj"], p[metric], marker=marker, s=55, zorder=3, color=colours[kind],
                           facecolors="none" if hollow else colours[kind])  # fmt: skip
                ax.annotate(p["short"], (p["s_per_traj"], p[metric]), fontsize=7, textcoords="offset points",
                            xytext=(5, 3 if i % 2 == 0 else -10), color=colours[kind])  # fmt: skip
            ax.scatter([], [], color=colours[kind], label=f"{kind} ({len(pts)})")
        names = points[0]["front_runout" if metric == "runout_rms" else "front_chamfer"]
        front = sorted((p for p in points if p["name"] in names), key=lambda p: p["s_per_traj"])
        if front:
            ax.scatter([p["s_per_traj"] for p in front], [p[metric] for p in front], s=150, facecolors="none",
                       edgecolors="k", lw=1, zorder=4)  # fmt: skip
            ax.step([p["s_per_traj"] for p in front], [p[metric] for p in front], where="post", color="k", lw=1,
                    ls="--", label="Pareto front", zorder=2)  # fmt: skip
        if ref.get("s_per_traj"):
            ax.axvline(ref["s_per_traj"], color="grey", ls=":", lw=1)
            ax.annotate("reference MPM (error 0)", (ref["s_per_traj"], 0.97), xycoords=("data", "axes fraction"),
                        rotation=90, ha="right", va="top", fontsize=8)  # fmt: skip
        if metric == "chamfer_final_mm" and floor_mm:
            ax.axhline(floor_mm, color="grey", ls=":", lw=1)
            ax.annotate("2x2 vs 4x4 points at t = 0 (sampling offset)", (0.01, floor_mm), fontsize=8,
                        xycoords=("axes fraction", "data"), xytext=(0, 3), textcoords="offset points")  # fmt: skip
        ax.set(xscale="log", yscale="log", xlabel="time per 1 s trajectory (s, warm, median)", ylabel=label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    for path in paths:
        with atomic_path(path, keep_suffix=True) as tmp:
            fig.savefig(tmp, dpi=110, format="png")
    plt.close(fig)


def comparison(points: list[dict], test: dict) -> list[str]:
    """The plain speed comparison: on a CPU the MPM is faster than the GNS; say so with the measured numbers."""
    gns = [p for p in points if p["kind"] == "GNS" and p.get("ms_per_frame")]
    mpm = [p for p in points if p["kind"] == "MPM" and p.get("ms_per_frame") and p["status"] == "ok"]
    if not gns or not mpm or not test.get("ms_per_frame"):
        return []
    base = next((p for p in gns if p["variant"]["name"] == "base"), None)
    first = base or gns[0]
    fastest = min(gns, key=lambda p: p["ms_per_frame"])
    slowest_mpm = max(mpm, key=lambda p: p["ms_per_frame"])
    ms_step = test["ms_per_frame"] / test["steps_per_frame"]
    lines = [
        f"- **Speed, plainly:** the MPM at the GNS's own resolution ({test['name']}) takes "
        f"{test['ms_per_frame']:.2f} ms per frame (<= {ms_step:.2f} ms per step, >= {test['steps_per_frame']} steps "
        f"per frame); the GNS ({first['name']}) takes {first['ms_per_frame']:.1f} ms per frame: the MPM is "
        f"{first['ms_per_frame'] / test['ms_per_frame']:.0f}x faster on this CPU.",
        f"- The fastest GNS point ({fastest['name']}, {fastest['ms_per_frame']:.1f} ms per frame) is "
        + (f"{fastest['ms_per_frame'] / slowest_mpm['ms_per_frame']:.1f}x slower than the slowest MPM setting "
           f"({slowest_mpm['name']}, {slowest_mpm['ms_per_frame']:.2f} ms per frame)."
           if fastest["ms_per_frame"] > slowest_mpm["ms_per_frame"] else
           f"faster than the slowest MPM setting ({slowest_mpm['name']}, {slowest_mpm['ms_per_frame']:.2f} ms).")
    ]  # fmt: skip
    for name, what in (("bf16", "bfloat16 autocast"), ("batch", "batching")):
        other = next((p for p in gns if p["variant"]["name"] == name), None)
        if other is not None and base is not None:
            speed = base["ms_per_frame"] / other["ms_per_frame"]
            lines.append(f"- {what} ({other['name']}): {speed:.2f}x the speed of the float32 base per trajectory, "
                         f"runout error {other['runout_rms']:.4f} vs {base['runout_rms']:.4f}.")  # fmt: skip
    for key, label in (("front_runout", "runout error"), ("front_chamfer", "Chamfer distance")):
        names = [p["name"] for p in gns if p["name"] in p[key]]
        lines.append(f"- Pareto front ({label}): " + (f"GNS points on it: {', '.join(names)}." if names else
                                                      "no GNS point is on it: some MPM setting beats every GNS "
                                                      "variant in both time and error."))  # fmt: skip
    return lines


# ---------------------------------------------------------------------------------------------------- main


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true",
                    help=f"smoke run: MPM {QUICK_MPM}, GNS {QUICK_VARIANTS}, 40 frames, 20 train steps, 2 repeats")
    ap.add_argument("--train-steps", type=int, default=None, help="training steps per GNS variant (default 400)")
    ap.add_argument("--frames", type=int, default=None, help="frames per trajectory (default 400; 40 with --quick)")
    ap.add_argument("--repeats", type=int, default=None, help="timed runs per point, median (default 3; --quick 2)")
    ap.add_argument("--variants", default=None, help=f"comma-separated GNS variants of {','.join(VARIANTS)} or all")
    ap.add_argument("--batch", type=int, default=4, help="trajectories rolled out together by the batch variant")
    ap.add_argument("--courants", default=None, help="comma-separated MPM Courant numbers (default: mpm_tradeoff's)")
    ap.add_argument("--threads", type=int, default=1,
                    help="torch threads (default 1, as the MPM's Warp CPU kernels; on a shared CPU 2 threads measured "
                         "up to 10x slower than 1, from spin-waiting threads)")  # fmt: skip
    ap.add_argument("--out", default="outputs/benchmarks")
    ap.add_argument("--fresh", action="store_true", help="retrain the GNS variants and rerun the MPM trajectories")
    ap.add_argument("--figure", default=None, help="also save the plot here (e.g. docs/figures/speed_accuracy.png)")
    args = ap.parse_args(argv)
    torch.set_num_threads(max(1, args.threads))
    frames = args.frames or (40 if args.quick else FRAMES_PER_SECOND)
    steps = args.train_steps or (20 if args.quick else 400)
    repeats = args.repeats or (2 if args.quick else 3)
    chosen = (args.variants or ",".join(QUICK_VARIANTS if args.quick else VARIANTS)).split(",")
    chosen = list(VARIANTS) if chosen == ["all"] else chosen
    if unknown := [v for v in chosen if v not in VARIANTS]:
        ap.error(f"--variants: unknown {unknown}; choose from {', '.join(VARIANTS)} or all")
    if frames < 8 or steps < 1 or repeats < 1 or args.batch < 1:
        ap.error("--frames must be >= 8, --train-steps, --repeats and --batch >= 1")
    for message in (".*does not have many workers.*", ".*LeafSpec.*"):
        warnings.filterwarnings("ignore", message)
    out = Path(args.out)
    runs_dir = out / "speed_accuracy_runs"
    runs_dir.mkdir(parents=True, exist_ok=True)
    t_start = time.perf_counter()
    device = device_line()

    cfg = project_config()
    from matgns.tasks.builders import ensure_dataset

    ensure_dataset(cfg, cfg.data, Path(cfg.dataset_dir))  # data/pretrain_cpu: generated (~11 s) if missing
    train_c, train_ppc = float(cfg.mpm.courant), int(cfg.scale.particles_per_cell)
    ref_setting = (min(mt.FULL_COURANTS), max(mt.PPCS))
    if args.quick and not args.courants:
        settings = list(QUICK_MPM)
    else:
        courants = [float(c) for c in args.courants.split(",")] if args.courants else list(mt.FULL_COURANTS)
        settings = [(c, p) for p in mt.PPCS for c in sorted(courants)]
    for need in (ref_setting, (train_c, train_ppc)):
        if need not in settings:
            settings.append(need)
    settings.sort(key=lambda s: (s[1], s[0]))

    tradeoff_dir = out / "mpm_tradeoff_runs"
    print(f"MPM: {len(settings)} settings x {frames} frames", flush=True)
    mpm = mpm_points(settings, frames, tradeoff_dir, args.fresh)
    ref = next(p for p in mpm if (p["courant"], p["ppc"]) == ref_setting)
    test = next(p for p in mpm if (p["courant"], p["ppc"]) == (train_c, train_ppc))
    for need, what in ((ref, "reference"), (test, "GNS input")):
        if need["status"] != "ok":
            raise SystemExit(f"the {what} MPM run ({need['name']}) did not finish: {need['run']['error']}")
    x_ref = mt.load_positions(tradeoff_dir, ref["run"])
    x_test = mt.load_positions(tradeoff_dir, test["run"])
    for p in mpm:
        if p["status"] == "ok":
            x = mt.load_positions(tradeoff_dir, p["run"])
            p |= errors(x, p["ppc"], x_ref, ref["ppc"]) | errors(x, p["ppc"], x_test, test["ppc"], "_own")
    drift = check_against_tradeoff([p for p in mpm if p["status"] == "ok"], tradeoff_dir)

    variants = make_variants(cfg, args.batch)
    print(f"GNS: variants {', '.join(chosen)}; {steps} training steps each (seed {cfg.seed})", flush=True)
    rolls, modules = [], {}
    for name in chosen:
        v = variants[name]
        arch = (v.blocks, v.latent, v.radius)
        if arch not in modules:
            t0 = time.perf_counter()
            modules[arch] = train_variant(cfg, v, steps, runs_dir, args.fresh)
            rec = modules[arch][1]
            print(f"  trained {rec['key']}: {'cached' if rec['cached'] else f'{time.perf_counter() - t0:.0f} s'}, "
                  f"{rec['s_per_step']:.3f} s/step, loss {fmt(rec['loss_last_10pct'])}", flush=True)  # fmt: skip
        rolls.append((GNSRoll(modules[arch][0], v, x_test), modules[arch][1]))

    # Timing rounds: each round times every MPM setting (unless a fresh trade-off run already gave that sample) and
    # rolls out every GNS variant once, so all points share the machine's load of the same minutes.
    for r in range(repeats):
        t0 = time.perf_counter()
        mpm_timing_pass(mpm, r, frames, runs_dir / "mpm_timing")
        for roll, _ in rolls:
            roll.timed()
        print(f"  timing round {r + 1}/{repeats}: {time.perf_counter() - t0:.0f} s", flush=True)
    for p in mpm:
        finish_mpm(p)
    gns = []
    for roll, rec in rolls:
        p = roll.finish()
        x = p.pop("positions")
        p |= errors(x, test["ppc"], x_ref, ref["ppc"]) | errors(x, test["ppc"], x_test, test["ppc"], "_own")
        p["train"] = {k: rec[k] for k in ("key", "steps_done", "wall_s", "s_per_step", "loss_last_10pct", "cached",
                                          "resumed")}  # fmt: skip
        gns.append(p)
        print(f"  {p['name']}: {p['ms_per_frame']:.1f} ms/frame, runout RMS {p['runout_rms']:.4f}, "
              f"Chamfer {p['chamfer_final_mm']:.2f} mm {p['notes']}", flush=True)  # fmt: skip

    points = mpm + gns
    fronts = {"front_runout": pareto(points, "runout_rms"), "front_chamfer": pareto(points, "chamfer_final_mm")}
    for p in points:
        p |= fronts
    floor = mt.chamfer(x_test[0], x_ref[0]) * 1e3
    suffix = "_quick" if args.quick else ""
    lines = [
        f"# Speed-accuracy trade: MPM vs GNS ({frames} frames = {frames * mt.SolverConfig().frame_dt:g} s)",
        "",
        f"Device: {device}.",
        "",
        f"Column {mt.WIDTH} x {mt.HEIGHT} m at x0 = {mt.X0} (held out: no training column touches the wall), "
        f"phi = {mt.MATERIAL.friction_angle:g} deg, c = {mt.MATERIAL.cohesion / 1e3:g} kPa. Errors against the "
        f"reference {ref['name']}; 'vs MPM {test['name'].removeprefix('MPM ')}' against the MPM run at the GNS's "
        f"training resolution, from whose first {INPUT_SEQUENCE_LENGTH} frames the GNS rolls out (model error "
        "without the resolution error). "
        f"GNS variants trained {steps} steps each on `{Path(cfg.dataset_dir).name}` (seed {cfg.seed}, batch "
        f"{cfg.loader.batch_size}, lr {cfg.model.optimizer.lr:g} decaying tenfold over the run).",
        "",
        table(points, ref, test),
        "",
        *comparison(points, test),
        f"- ms / frame: warm, median of {repeats} timed runs in rounds that interleave every MPM setting and GNS "
        "variant (MPM: one process per run, kernels loaded first, a trajectory simulated in this run counts as its "
        "first sample; GNS: after a 3-step rollout), wall / frames (GNS: predicted frames, per trajectory when "
        f"batched); s / 1 s traj = ms / frame x {FRAMES_PER_SECOND}"
        + (f" (extrapolated from {frames} frames: the MPM's dt shrinks later in a run, so its full-length cost per "
           "frame is higher)" if frames < 400 else "") + ".",
        "- runout / height RMS err: RMS over frames of (L(t) - L_ref(t)) / L0 and (H(t) - H_ref(t)) / H0; Chamfer: "
        "symmetric mean nearest-neighbour distance of the final point clouds; per-point: mean |x - x_ref| over frames "
        "and points (same point sets only); the measures of `mpm_tradeoff.py`, recomputed here for every point "
        f"(largest relative difference to `mpm_tradeoff.compare` on the MPM points: {drift:.1e}).",
        f"- Chamfer offset: the 2x2 and 4x4 point sets differ by {floor:.2f} mm at t = 0, before anything moves, so "
        "the Chamfer distance of a 2x2 point (every GNS) to the 4x4 reference is mostly sampling until it is well "
        "above that (it can even fall a little below once the lattices mix); rank 2x2 points by the runout error or "
        "by the columns against the 2x2 MPM run.",
        "- Pareto: x = on the front (no other point is both faster and more accurate) for the runout / Chamfer error; "
        "the reference (error 0) is left out.",
        "- GNS rollouts run to the end with the escape check off; particles that left the box are named in the notes.",
        f"- The GNS errors are those of {steps}-step models (the reference GNS trains millions of steps): what this "
        "training budget buys on this machine, not the accuracy a GNS can reach.",
    ]
    if args.quick:
        lines.append(f"- **--quick**: {steps} training steps and {frames} frames; the GNS errors mean nothing here.")
    report = "\n".join(lines) + "\n"
    print()
    print(report)
    atomic_write(out / f"speed_accuracy{suffix}.md", lambda p: p.write_text(report))
    record = {
        "device": device, "frames": frames, "train_steps": steps, "repeats": repeats, "reference": ref["key"],
        "gns_input": test["key"], "chamfer_floor_mm": floor, "compare_drift": drift, **fronts,
        "points": [{k: v for k, v in p.items() if k not in ("run", "front_runout", "front_chamfer")} for p in points],
        "wall_s": time.perf_counter() - t_start,
    }  # fmt: skip
    write_json(out / f"speed_accuracy{suffix}.json", record)
    title = (f"Speed vs accuracy, MPM vs GNS on one column ({frames} frames; errors against {ref['name']}; hollow: "
             f"particles left the box)\n{device}")  # fmt: skip
    figures = [out / f"speed_accuracy{suffix}.png"] + ([Path(args.figure)] if args.figure else [])
    plot(points, ref, floor, title, figures)
    print(f"wrote {out}/speed_accuracy{suffix}.md/.json/.png in {time.perf_counter() - t_start:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
