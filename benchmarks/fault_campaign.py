"""A fault campaign across the whole pipeline (issue 27): generate -> pretrain -> finetune -> evaluate -> analyze ->
invert at smoke size, killed with SIGKILL at seeded random points, each stage hit in every round; every killed stage
is rerun with the same command, and the campaign's final results are compared with those of an unkilled run.

Exact where the code claims it: the datasets (every trajectory's sha256), the two trainings (every weight tensor
bit-identical, the same global step: exact resume), and the evaluation, sensitivity and inversion numbers (the same
computations on the same inputs; wall times left out). Then, for each stage, its output folder on a read-only and
on a full file system (1 MiB, filled; a private mount namespace, ``unshare -r -m``): the stage must fail with an error
naming the folder, and nothing written before (the upstream stages' files) may change.

    python benchmarks/fault_campaign.py --rounds 4 --seed 0 --out docs/results/fault_campaign   # ~20 min here

Prints a table per kill and a summary; writes ``campaign.json`` and ``campaign.md``; exit 1 on any difference.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import os
import random
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import torch

ROOT = Path(__file__).resolve().parents[1]
TINY = ["experiment=smoke", "scale.model.latent_dim=16", "scale.model.num_message_passing=2",
        "scale.train.max_steps=12", "scale.train.adapt_max_steps=12", "scale.train.val_check_interval=4",
        "scale.train.rollout_steps=8", "scale.train.checkpoint_every_n_steps=2", "final_check_steps=0",
        "logger=csv", "progress=false"]  # fmt: skip
STAGES = ("generate", "pretrain", "finetune", "evaluate", "analyze", "invert")
# Left out of the comparison: wall times, and paths (they name each round's own folder).
TIME_KEYS = ("wall_time_s", "wall_s", "seconds", "_s", "time", "minutes", "output_dir", "checkpoint", "path", "source",
             "dataset", "file")


def commands(work: Path) -> dict[str, tuple[list[str], Path]]:
    """Each stage's command and its output folder (all under ``work``)."""
    py, paths = sys.executable, [f"paths.data_dir={work / 'data'}", f"paths.log_dir={work / 'logs'}"]
    data = ["data=cohesion"]
    pre, ft = work / "pre", work / "ft"
    return {
        "generate": ([py, str(ROOT / "generate.py"), "experiment=smoke", *data, *paths, "progress=false",
                      "workers=1", "batch_size=2", f"hydra.run.dir={work / 'gen'}"], work / "data"),
        "pretrain": ([py, str(ROOT / "train.py"), *TINY, *data, *paths, f"hydra.run.dir={pre}"], pre),
        "finetune": ([py, str(ROOT / "train.py"), *TINY, *data, *paths, "model=finetune", "ablation.layers=1",
                      "material=1000.0", f"model.pretrained={pre / 'checkpoints' / 'last.ckpt'}",
                      f"hydra.run.dir={ft}"], ft),
        "evaluate": ([py, str(ROOT / "evaluate.py"), "experiment=smoke", *data, *paths, "render_count=1",
                      f"ckpt_path={ft / 'checkpoints' / 'last.ckpt'}", "wandb.enabled=false",
                      f"hydra.run.dir={work / 'eval'}"], work / "eval"),
        "analyze": ([py, str(ROOT / "analyze.py"), *paths, "analysis=sensitivity", "wandb.enabled=false",
                     f"analysis.pretrained={pre / 'checkpoints' / 'last.ckpt'}",
                     f"analysis.finetuned={ft / 'checkpoints' / 'last.ckpt'}", f"hydra.run.dir={work / 'ana'}"],
                    work / "ana"),
        "invert": ([py, str(ROOT / "invert.py"), "experiment=smoke", *data, *paths, "forward=mpm", "methods=[bo]",
                    "material=1125", "bo.n_trials=4", "bo.startup_trials=2", "landscape_points=0",
                    "wandb.enabled=false", f"hydra.run.dir={work / 'inv'}"], work / "inv"),
    }  # fmt: skip


def run(cmd: list[str], kill_after: float | None = None, prefix: list[str] | None = None) -> dict:
    """Run ``cmd`` in its own process group; with ``kill_after`` SIGKILL the group after that many seconds (if it
    is still running). Returns rc, wall time, whether it was killed, the tail of its output."""
    start = time.perf_counter()
    proc = subprocess.Popen([*(prefix or []), *cmd], cwd=ROOT, start_new_session=True, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            env=os.environ | {"PROJECT_ROOT": str(ROOT), "HYDRA_FULL_ERROR": "1"})  # fmt: skip
    killed = False
    try:
        out, _ = proc.communicate(timeout=kill_after if kill_after is not None else 900)
    except subprocess.TimeoutExpired:
        if kill_after is None:
            raise
        os.killpg(proc.pid, signal.SIGKILL)
        out, _ = proc.communicate()
        killed = True
    return {"rc": proc.returncode, "wall_s": time.perf_counter() - start, "killed": killed, "tail": out[-2500:]}


def _numbers(obj, prefix: str = "") -> dict[str, object]:
    """The leaves of a JSON document, timings and paths left out."""
    out: dict[str, object] = {}
    if isinstance(obj, dict):
        for k, v in obj.items():
            if any(t in str(k) for t in TIME_KEYS):
                continue
            out |= _numbers(v, f"{prefix}{k}.")
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            out |= _numbers(v, f"{prefix}{i}.")
    else:
        out[prefix[:-1]] = obj
    return out


def results(work: Path) -> dict[str, object]:
    """What the pipeline produced: dataset checksums, weight hashes and steps, and the numbers of the reports."""
    from matgns.data.store import TrajectoryStore

    out: dict[str, object] = {}
    for split in ("train", "valid", "test"):
        with TrajectoryStore(work / "data" / "smoke_cpu" / f"{split}.h5") as store:
            for name in store.names:
                traj = store.read(name)
                out[f"data.{split}.{name}"] = hashlib.sha256(traj.positions.tobytes()).hexdigest()
    for stage in ("pre", "ft"):
        ckpt = torch.load(work / stage / "checkpoints" / "last.ckpt", map_location="cpu", weights_only=True)
        digest = hashlib.sha256()
        for key in sorted(ckpt["state_dict"]):
            digest.update(key.encode() + ckpt["state_dict"][key].numpy().tobytes())
        out[f"{stage}.weights"] = digest.hexdigest()
        out[f"{stage}.global_step"] = int(ckpt["global_step"])
    for stage, name in (("eval", "metrics.json"), ("ana", "sensitivity.json"), ("inv", "inverse.json")):
        out |= {f"{stage}.{k}": v for k, v in _numbers(json.loads((work / stage / name).read_text())).items()}
    return out


def pipeline(work: Path, kills: dict[str, float], log: list[dict]) -> dict[str, float]:
    """Every stage in order; a stage in ``kills`` is killed after that many seconds, then rerun to the end.
    Returns each stage's wall time (unkilled runs)."""
    walls = {}
    for stage, (cmd, _) in commands(work).items():
        if stage in kills:
            first = run(cmd, kill_after=kills[stage])
            second = run(cmd)
            log.append({"stage": stage, "kill_after_s": round(kills[stage], 2), "killed": first["killed"],
                        "first_rc": first["rc"], "rerun_rc": second["rc"],
                        "rerun_tail": "" if second["rc"] == 0 else second["tail"]})  # fmt: skip
            if second["rc"] != 0:
                raise RuntimeError(f"{stage}: the rerun after a kill failed:\n{second['tail']}")
        else:
            r = run(cmd)
            if r["rc"] != 0:
                raise RuntimeError(f"{stage} failed:\n{r['tail']}")
            walls[stage] = r["wall_s"]
    return walls


def tree_digest(folder: Path) -> str:
    digest = hashlib.sha256()
    for path in sorted(p for p in folder.rglob("*") if p.is_file()):
        digest.update(str(path.relative_to(folder)).encode() + path.read_bytes())
    return digest.hexdigest()


def disk_faults(work: Path) -> list[dict]:
    """Each stage once more with its output folder on a read-only and on a 1 MiB file system."""
    if shutil.which("unshare") is None or subprocess.run(["unshare", "-r", "-m", "true"]).returncode != 0:
        return [{"stage": "-", "fault": "-", "ok": None, "note": "no unprivileged mount namespaces here"}]
    out = []
    for stage, (cmd, folder) in commands(work).items():
        upstream = [work / d for d in ("data", "pre", "ft") if (work / d) != folder and (work / d).exists()]
        before = {str(u): tree_digest(u) for u in upstream}
        for fault, mount in (("read-only", 'mount -t tmpfs -o ro tmpfs "$0"'),
                             ("full disk", 'mount -t tmpfs -o size=1m tmpfs "$0" && '  # filled: 0 bytes left
                                           'dd if=/dev/zero of="$0/filler" bs=64k 2>/dev/null; true')):
            target = folder if stage != "generate" else work / "data"
            fresh = Path(tempfile.mkdtemp(dir=work, prefix=f"{stage}-{fault.replace(' ', '')}-"))
            moved = [c.replace(str(target), str(fresh)) for c in cmd]
            if stage == "generate":  # a new dataset folder on the faulty disk, nothing else
                moved = [c.replace(str(work / "data"), str(fresh)) for c in cmd]
            shell = f'{mount} && exec "$@"'
            r = run(moved, prefix=["unshare", "-r", "-m", "sh", "-c", shell, str(fresh)])
            text = r["tail"]
            clear = str(fresh) in text and any(w in text for w in ("Read-only", "read-only", "free", "No space",
                                                                     "ENOSPC", "EROFS", "cannot write"))  # fmt: skip
            intact = all(tree_digest(Path(u)) == d for u, d in before.items())
            message = next((ln for ln in text.splitlines()[::-1] if str(fresh) in ln), text[-300:])[:300]
            out.append({"stage": stage, "fault": fault, "rc": r["rc"], "clear_error": clear,
                        "upstream_intact": intact, "ok": r["rc"] != 0 and clear and intact, "message": message})
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=4, help="pipelines with every stage killed once (>= 20 kills: 4)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=ROOT / "docs" / "results" / "fault_campaign")
    parser.add_argument("--work", type=Path, help="scratch folder (default: a temporary one, removed)")
    args = parser.parse_args()
    rng = random.Random(args.seed)
    scratch = Path(args.work or tempfile.mkdtemp(prefix="matgns-faults-"))
    start = time.perf_counter()
    reference_dir = scratch / "reference"
    walls = pipeline(reference_dir, {}, [])
    reference = results(reference_dir)
    rounded = {k: round(v, 1) for k, v in walls.items()}
    print(f"reference run: {len(reference)} values; stage wall times {json.dumps(rounded)}", flush=True)
    kills, rounds = [], []
    for k in range(args.rounds):
        plan = {stage: rng.uniform(0.15, 0.9) * walls[stage] for stage in STAGES}
        work = scratch / f"round{k}"
        log: list[dict] = []
        pipeline(work, plan, log)
        got = results(work)
        diff = sorted(key for key in set(reference) | set(got) if reference.get(key) != got.get(key))
        rounds.append({"round": k, "differences": diff})
        kills += [dict(entry, round=k) for entry in log]
        print(f"round {k}: {sum(e['killed'] for e in log)} of {len(log)} stages killed mid-run, reruns all "
              f"completed; {len(diff)} differences from the unkilled run{': ' + ', '.join(diff[:8]) if diff else ''}",
              flush=True)  # fmt: skip
    faults = disk_faults(reference_dir)
    report = {"seed": args.seed, "rounds": args.rounds, "stages": list(STAGES), "reference_walls_s": walls,
              "kills": kills, "rounds_detail": rounds, "disk_faults": faults, "wall_s": time.perf_counter() - start,
              "compared_values": len(reference)}  # fmt: skip
    killed = sum(e["killed"] for e in kills)
    differences = sum(len(r["differences"]) for r in rounds)
    lines = [f"Fault campaign (`python benchmarks/fault_campaign.py --rounds {args.rounds} --seed {args.seed}`): "
             f"{len(kills)} SIGKILLs planned over {args.rounds} rounds x {len(STAGES)} stages, {killed} of them "
             f"landed while the stage ran (the rest found it finished); every rerun completed; {differences} of "
             f"{len(reference)} compared values differ from the unkilled run.", "",
             "| round | stage | killed after (s) | killed mid-run | rerun exit |",
             "|---:|---|---:|---|---:|"]  # fmt: skip
    lines += [f"| {e['round']} | {e['stage']} | {e['kill_after_s']} | {e['killed']} | {e['rerun_rc']} |"
              for e in kills]
    lines += ["", "| stage | fault | exit | clear error naming the folder | upstream files intact |",
              "|---|---|---:|---|---|"]
    lines += [f"| {f['stage']} | {f['fault']} | {f.get('rc', '-')} | {f.get('clear_error', '-')} | "
              f"{f.get('upstream_intact', '-')} |" for f in faults]  # fmt: skip
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "campaign.json").write_text(json.dumps(report, indent=1) + "\n")
    (args.out / "campaign.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    if args.work is None:
        shutil.rmtree(scratch, ignore_errors=True)
    failed = differences or any(f.get("ok") is False for f in faults)
    sys.exit(1 if failed else 0)


if __name__ == "__main__":
    main()
