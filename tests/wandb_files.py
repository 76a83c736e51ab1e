"""Read an offline wandb run folder (``run-*.wandb``) in tests: the run record (group, job type, name, tags), the
summary and the history keys. The file is wandb's record log (LevelDB log format: 32 KiB blocks of records, each
with a 7-byte header crc32 / length / type, FULL or FIRST..MIDDLE..LAST fragments) of ``Record`` protobufs."""

from __future__ import annotations

import json
import struct
from pathlib import Path

from wandb.proto import wandb_internal_pb2 as pb

BLOCK = 32768
FILE_HEADER = struct.Struct("<4sHB")  # ":W&B", magic 0xBEE1, version
RECORD_HEADER = struct.Struct("<IHB")  # crc32, length, type
FULL, FIRST, MIDDLE, LAST = 1, 2, 3, 4


def records(path: Path) -> list[pb.Record]:
    data = Path(path).read_bytes()
    ident, magic, _ = FILE_HEADER.unpack_from(data, 0)
    assert ident == b":W&B" and magic == 0xBEE1, path
    pos, out, pending = FILE_HEADER.size, [], b""
    while pos + RECORD_HEADER.size <= len(data):
        room = BLOCK - pos % BLOCK
        if room < RECORD_HEADER.size:  # the block's tail is padding
            pos += room
            continue
        _, length, kind = RECORD_HEADER.unpack_from(data, pos)
        if kind == 0 and length == 0:
            pos += room
            continue
        chunk = data[pos + RECORD_HEADER.size : pos + RECORD_HEADER.size + length]
        pos += RECORD_HEADER.size + length
        if kind == FULL:
            pending = chunk
        elif kind == FIRST:
            pending = chunk
            continue
        elif kind == MIDDLE:
            pending += chunk
            continue
        else:  # LAST
            pending += chunk
        record = pb.Record()
        record.ParseFromString(pending)
        out.append(record)
        pending = b""
    return out


def read_run(folder: Path) -> dict:
    """{"run": {group, job_type, name, tags}, "summary": {key: value}, "history_keys": set, "config": {...}}."""
    [path] = list(Path(folder).glob("run-*.wandb"))
    out = {"run": {}, "summary": {}, "history_keys": set(), "config": {}}
    for record in records(path):
        kind = record.WhichOneof("record_type")
        if kind == "run":
            r = record.run
            out["run"] = {"group": r.run_group, "job_type": r.job_type, "name": r.display_name, "tags": list(r.tags)}
            out["config"] |= {u.key: json.loads(u.value_json) for u in r.config.update}
        elif kind == "config":
            out["config"] |= {u.key: json.loads(u.value_json) for u in record.config.update}
        elif kind == "summary":
            out["summary"] |= {u.key or "/".join(u.nested_key): json.loads(u.value_json) for u in record.summary.update}
        elif kind == "history":
            out["history_keys"] |= {i.key or "/".join(i.nested_key) for i in record.history.item}
    return out


def run_folders(root: Path) -> list[Path]:
    return sorted(Path(root).rglob("offline-run-*"))
