"""Collect the runs of one sweep (a Hydra multirun folder) into one table (CSV + Markdown).

Every job folder holds ``.hydra/overrides.yaml`` (what the sweep varied) and ``train_summary.json`` (what
the run measured); a row joins the two. Jobs that crashed before writing a summary are listed with their
overrides and ``status=failed`` so a table never silently drops a point of the grid.
"""

from __future__ import annotations

import csv
import json
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import yaml

from matgns.atomic import atomic_write

SUMMARY_FILE = "train_summary.json"
LEADING = ("job", "status", "method", "material", "n_per_material", "window", "trainable_parameters",
           "global_step", "wall_time_s", "best_score")  # fmt: skip


def newest_sweep(log_dir: Path) -> Path:
    """The newest ``multiruns/<time>`` folder under ``log_dir`` (``sweep_dir=last``)."""
    sweeps = sorted(log_dir.glob("*/multiruns/*"), key=os.path.getmtime)
    if not sweeps:
        raise FileNotFoundError(f"sweep_dir=last: no multirun folder under {log_dir}/*/multiruns")
    return sweeps[-1]


def _flat(prefix: str, value: Any, out: dict[str, Any]) -> None:
    if isinstance(value, dict):
        for k, v in value.items():
            _flat(f"{prefix}.{k}" if prefix else str(k), v, out)
    else:
        out[prefix] = value


def job_row(job_dir: Path, sweep_dir: Path) -> dict[str, Any]:
    overrides = yaml.safe_load((job_dir / ".hydra" / "overrides.yaml").read_text()) or []
    row: dict[str, Any] = {"job": str(job_dir.relative_to(sweep_dir))}
    for item in overrides:
        key, _, value = str(item).partition("=")
        row[f"override.{key.lstrip('+~')}"] = value
    summary_path = job_dir / SUMMARY_FILE
    if not summary_path.is_file():
        return row | {"status": "failed"}
    summary = json.loads(summary_path.read_text())
    row |= {"status": "ok", **{k: summary.get(k) for k in LEADING[2:]}}
    if isinstance(row.get("window"), dict):
        window = row["window"]
        row["window"] = window["kind"] + (f"<={window['bound']}" if window.get("bound") is not None else "")
    _flat("metric", summary.get("metrics", {}), row)
    if summary.get("final_rollout"):
        row["final_rollout.position_mse"] = summary["final_rollout"].get("position_mse")
        row["final_rollout.failure"] = (summary["final_rollout"].get("failure") or {}).get("reason", "")
    return row


def collect(sweep_dir: Path) -> list[dict[str, Any]]:
    """One row per job of the sweep, in job order."""
    if not sweep_dir.is_dir():
        raise FileNotFoundError(f"sweep_dir={sweep_dir} is not a folder")
    jobs = sorted((p.parents[1] for p in sweep_dir.glob("**/.hydra/overrides.yaml")),
                  key=lambda p: [int(s) if s.isdigit() else s for s in p.relative_to(sweep_dir).parts])  # fmt: skip
    if not jobs:
        raise FileNotFoundError(f"sweep_dir={sweep_dir} holds no job folder (no */.hydra/overrides.yaml)")
    return [job_row(job, sweep_dir) for job in jobs]


def _columns(rows: Sequence[dict[str, Any]]) -> list[str]:
    seen = [k for k in LEADING if any(k in r for r in rows)]
    overrides = sorted({k for r in rows for k in r if k.startswith("override.")})
    rest = sorted({k for r in rows for k in r} - set(seen) - set(overrides))
    return ["job", *overrides, *[k for k in seen if k != "job"], *rest]


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return f"{value:.4g}"
    return str(value)


def write_table(rows: Sequence[dict[str, Any]], out_dir: Path, name: str = "sweep") -> dict[str, Path]:
    """``{name}.csv`` (every column) and ``{name}.md`` (overrides and the main numbers)."""
    columns = _columns(rows)
    paths = {"csv": out_dir / f"{name}.csv", "md": out_dir / f"{name}.md"}

    def write_csv(tmp: Path) -> None:
        with open(tmp, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=columns)
            writer.writeheader()
            writer.writerows(rows)

    atomic_write(paths["csv"], write_csv)
    main = [c for c in columns if c.startswith("override.") or c in LEADING[1:] or c in (
        "metric.val/rollout_mse", "metric.val/one_step_acc_mse", "final_rollout.position_mse")]  # fmt: skip
    main = ["job", *main]
    lines = ["| " + " | ".join(c.removeprefix("override.").removeprefix("metric.") for c in main) + " |",
             "|" + "---|" * len(main)]  # fmt: skip
    lines += ["| " + " | ".join(_cell(r.get(c)) for c in main) + " |" for r in rows]
    atomic_write(paths["md"], lambda tmp: tmp.write_text("\n".join(lines) + "\n"))
    return paths
