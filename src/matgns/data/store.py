"""HDF5 storage of trajectories: crash-safe per-trajectory parts, assembled split files, lazy reading.

Generation runs for hours in worker processes that may be killed at any moment, so every file is written
to a temporary name in the destination folder, flushed to disk and then renamed over the final name
(``os.replace`` is atomic on POSIX and Windows). A file under a final name is therefore always whole; on
top of that each trajectory group carries ``complete=True`` and a ``sha256`` of its arrays, written last,
so damage after the fact (truncation, bit rot, a hand edit) is detected on read.

Layout of a trajectory group ``/<name>``: datasets ``positions`` [T, N, dim] float32 (one chunk per frame)
and ``particle_type`` [N] int64; subgroups ``material`` and ``scene`` whose attributes are the dict entries;
attributes ``complete``, ``sha256`` (positions and types) and ``attrs_sha256`` (material and scene values,
canonical JSON; absent in files written before it existed). The root carries ``format``, ``trajectory_names``
(JSON list, the order of the split) and, for split files, ``metadata`` (JSON dict).
"""

from __future__ import annotations

import hashlib
import json
import os
import re
from collections.abc import Iterator, Mapping
from pathlib import Path
from typing import Any

import h5py
import numpy as np

from matgns.atomic import TMP_SUFFIX, atomic_write
from matgns.data.trajectory import Trajectory

__all__ = [
    "DatasetError",
    "TrajectoryStore",
    "assemble_split",
    "atomic_write",
    "clean_part_temp_files",
    "clean_temp_files",
    "part_exists",
    "part_path",
    "part_problem",
    "trajectory_checksum",
    "write_metadata_json",
    "write_part",
]

FORMAT = "matgns-trajectories"
FORMAT_VERSION = 1
_NAME_RE = re.compile(r"^[A-Za-z0-9_][A-Za-z0-9_.\-]*$")
_HASH_BLOCK_BYTES = 16 * 2**20


class DatasetError(ValueError):
    """A dataset file is missing, unreadable, incomplete or fails its checksum."""


# --------------------------------------------------------------------------------------------- atomic I/O


def _json_default(obj: Any) -> Any:
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, Path):
        return str(obj)
    raise TypeError(f"{type(obj).__name__} is not JSON serialisable")


def write_metadata_json(path: str | os.PathLike[str], metadata: Mapping[str, Any]) -> Path:
    """Write ``metadata`` as indented JSON atomically (numpy scalars/arrays become plain JSON)."""
    text = json.dumps(dict(metadata), indent=2, default=_json_default) + "\n"
    return atomic_write(path, lambda tmp: tmp.write_text(text, encoding="utf-8"))


def clean_temp_files(folder: str | os.PathLike[str]) -> int:
    """Delete temporaries left by killed writers in ``folder``; returns how many were removed.

    Call it once before (re)starting generation, when no writer is running: a live writer's temp file
    looks exactly like an abandoned one.
    """
    folder = Path(folder)
    if not folder.is_dir():
        return 0
    removed = 0
    for p in folder.glob(f".*{TMP_SUFFIX}"):
        p.unlink(missing_ok=True)
        removed += 1
    return removed


def clean_part_temp_files(parts_dir: str | os.PathLike[str], names: list[str]) -> int:
    """Delete the temporaries of the parts ``names`` only; safe while other processes (other generation
    shards) write the parts of *other* names into the same folder. Returns how many were removed."""
    folder = Path(parts_dir)
    if not folder.is_dir():
        return 0
    removed = 0
    for name in names:
        for p in folder.glob(f".{part_path(folder, name).name}.*{TMP_SUFFIX}"):
            p.unlink(missing_ok=True)
            removed += 1
    return removed


# ------------------------------------------------------------------------------------- trajectory groups


def _check_name(name: str) -> None:
    if not isinstance(name, str) or not _NAME_RE.match(name):
        raise ValueError(
            f"trajectory name {name!r} is not usable as a file/group name: use letters, digits, '_', '-', "
            "'.' and do not start with '.'"
        )


def trajectory_checksum(positions: np.ndarray, particle_type: np.ndarray) -> str:
    """sha256 hex digest of the little-endian float32 positions bytes followed by the int64 type bytes."""
    h = hashlib.sha256()
    h.update(np.ascontiguousarray(positions, dtype="<f4").tobytes())
    h.update(np.ascontiguousarray(particle_type, dtype="<i8").tobytes())
    return h.hexdigest()


def _attr_value(key: str, value: Any) -> Any:
    """Check that a dict entry survives an HDF5 attribute round trip unchanged."""
    if isinstance(value, (bool, int, float, str, np.bool_, np.integer, np.floating)):
        return value
    if isinstance(value, (list, tuple, np.ndarray)):
        arr = np.asarray(value)
        if arr.ndim == 1 and arr.dtype.kind in "biuf":
            return arr
    raise TypeError(
        f"{key}={value!r}: only bool, int, float, str or 1-D numeric lists can be stored as HDF5 attributes"
    )


def _read_attr(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    if isinstance(value, bytes):
        return value.decode("utf-8")
    return value


def _write_group(root: h5py.Group, traj: Trajectory, compression: str | None) -> None:
    """Write one trajectory; ``complete`` and ``sha256`` go last so a partial group never looks whole."""
    _check_name(traj.name)
    t, n, dim = traj.positions.shape
    opts: dict[str, Any] = {}
    if compression is not None:
        if compression not in ("gzip", "lzf"):
            raise ValueError(f"compression must be None, 'gzip' or 'lzf'; got {compression!r}")
        opts["compression"] = compression
        if compression == "gzip":
            opts["compression_opts"] = 4
    grp = root.create_group(traj.name, track_order=True)
    grp.create_dataset(
        "positions", data=traj.positions, dtype="<f4", chunks=(1, n, dim) if t * n > 0 else None, **opts
    )
    grp.create_dataset("particle_type", data=traj.particle_type, dtype="<i8")
    for sub, values in (("material", traj.material), ("scene", traj.scene)):
        sg = grp.create_group(sub, track_order=True)
        for key, value in values.items():
            sg.attrs[key] = _attr_value(f"{traj.name}/{sub}/{key}", value)
    grp.attrs["sha256"] = trajectory_checksum(traj.positions, traj.particle_type)
    grp.attrs["attrs_sha256"] = _attrs_checksum(grp)
    grp.attrs["complete"] = True


def _attrs_checksum(grp: h5py.Group) -> str:
    """sha256 of the material and scene attributes as stored (canonical JSON): a flipped bit in a friction angle
    or a column height would otherwise change kappa or tau_c silently."""
    values = {sub: {k: _read_attr(v) for k, v in grp[sub].attrs.items()} for sub in ("material", "scene") if sub in grp}
    text = json.dumps(values, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def _group_checksum(grp: h5py.Group) -> tuple[str, tuple[int, int] | None]:
    """Hash a stored trajectory a block of frames at a time, so verifying needs little memory; the same pass
    counts NaN/inf positions: returns (sha256 hex, (count, first frame) or None when all are finite)."""
    pos = grp["positions"]
    frame_bytes = max(1, int(np.prod(pos.shape[1:])) * 4)
    step = max(1, _HASH_BLOCK_BYTES // frame_bytes)
    h = hashlib.sha256()
    bad_count, first_bad = 0, -1
    for start in range(0, pos.shape[0], step):
        block = np.ascontiguousarray(pos[start : start + step], dtype="<f4")
        h.update(block.tobytes())
        bad = ~np.isfinite(block)
        if bad.any():
            first_bad = start + int(np.argwhere(bad)[0][0]) if first_bad < 0 else first_bad
            bad_count += int(bad.sum())
    h.update(np.ascontiguousarray(grp["particle_type"][()], dtype="<i8").tobytes())
    return h.hexdigest(), ((bad_count, first_bad) if bad_count else None)


def _check_group(path: Path, root: h5py.File, name: str, *, checksum: bool, finite: bool = False) -> h5py.Group:
    """Raise DatasetError unless ``/<name>`` is a complete (and, optionally, checksum-valid and finite)
    trajectory."""
    where = f"{path}: trajectory '{name}'"
    try:
        grp = root.get(name)
        if not isinstance(grp, h5py.Group):
            raise DatasetError(f"{where}: group is missing")
        for key in ("positions", "particle_type"):
            if not isinstance(grp.get(key), h5py.Dataset):
                raise DatasetError(f"{where}: dataset '{key}' is missing")
        if not bool(grp.attrs.get("complete", False)):
            raise DatasetError(f"{where}: not marked complete (the writer was interrupted)")
        if "sha256" not in grp.attrs:
            raise DatasetError(f"{where}: no sha256 attribute")
        for key, kinds, allowed in (("positions", "fiu", "float32"), ("particle_type", "iu", "int64")):
            if grp[key].dtype.kind not in kinds:
                raise DatasetError(f"{where}: dataset '{key}' has dtype {grp[key].dtype}, expected {allowed}")
        pos_shape, pt_shape = grp["positions"].shape, grp["particle_type"].shape
        if len(pos_shape) != 3 or pt_shape != (pos_shape[1],):
            raise DatasetError(
                f"{where}: inconsistent shapes positions {pos_shape}, particle_type {pt_shape}"
            )
        if checksum or finite:
            digest, nonfinite = _group_checksum(grp)
            if checksum and digest != _read_attr(grp.attrs["sha256"]):
                raise DatasetError(f"{where}: sha256 checksum mismatch (data damaged or modified)")
            stored = _read_attr(grp.attrs["attrs_sha256"]) if "attrs_sha256" in grp.attrs else None  # older files: none
            if checksum and stored is not None and _attrs_checksum(grp) != stored:
                raise DatasetError(f"{where}: material/scene attributes fail their sha256 (damaged or modified)")
            if finite and nonfinite is not None:
                raise DatasetError(f"{where}: {nonfinite[0]} NaN/inf position values (first in frame {nonfinite[1]})")
    except DatasetError:
        raise
    except (OSError, KeyError, RuntimeError, TypeError, ValueError) as exc:
        raise DatasetError(f"{where}: unreadable ({exc})") from exc
    return grp


def _read_group(grp: h5py.Group, name: str) -> Trajectory:
    return Trajectory(
        name=name,
        positions=grp["positions"][()],
        particle_type=grp["particle_type"][()],
        material={k: _read_attr(v) for k, v in grp["material"].attrs.items()} if "material" in grp else {},
        scene={k: _read_attr(v) for k, v in grp["scene"].attrs.items()} if "scene" in grp else {},
    )


def _write_file(
    tmp: Path, trajs: Iterator[Trajectory], names: list[str], root_attrs: dict[str, Any], comp: str | None
) -> None:
    # rdcc_nbytes=0: no chunk cache. With it, a disk that fills during the write crashed h5py 3.16 (HDF5 2.0)
    # with a segfault at close; without it the write fails with a clean OSError(ENOSPC) (tests/test_preflight.py).
    with h5py.File(tmp, "w", track_order=True, rdcc_nbytes=0) as f:
        f.attrs["format"] = FORMAT
        f.attrs["format_version"] = FORMAT_VERSION
        for key, value in root_attrs.items():
            f.attrs[key] = value
        for traj in trajs:
            _write_group(f, traj, comp)
        # Written last: a file without the list of names is not accepted by TrajectoryStore.
        f.attrs["trajectory_names"] = json.dumps(names)


# -------------------------------------------------------------------------------------------------- parts


def part_path(parts_dir: str | os.PathLike[str], name: str) -> Path:
    """Where the part of trajectory ``name`` lives."""
    _check_name(name)
    return Path(parts_dir) / f"{name}.h5"


def write_part(
    parts_dir: str | os.PathLike[str], traj: Trajectory, *, compression: str | None = None
) -> Path:
    """Write one trajectory to ``parts_dir/<name>.h5`` atomically; overwrites an existing part."""
    path = part_path(parts_dir, traj.name)
    return atomic_write(path, lambda tmp: _write_file(tmp, iter([traj]), [traj.name], {}, compression))


def part_exists(parts_dir: str | os.PathLike[str], name: str, *, verify_checksum: bool = True) -> bool:
    """True only if the part of ``name`` exists, is complete and (by default) passes its checksum.

    Used to resume generation: anything else (absent, truncated, interrupted, damaged) means "redo it".
    """
    return part_problem(parts_dir, name, verify_checksum=verify_checksum) is None


def part_problem(parts_dir: str | os.PathLike[str], name: str, *, verify_checksum: bool = True) -> str | None:
    """None if the part of ``name`` is usable, else why not: ``"missing"`` or the damage found (for logs and
    the merge report of sharded generation)."""
    path = part_path(parts_dir, name)
    if not path.is_file():
        return "missing"
    try:
        with h5py.File(path, "r") as f:
            _check_group(path, f, name, checksum=verify_checksum)
    except DatasetError as exc:
        return f"damaged ({exc})"
    except OSError as exc:
        return f"damaged ({path}: not readable as HDF5: {exc})"
    return None


def _read_part(path: Path, name: str) -> Trajectory:
    if not path.is_file():
        raise DatasetError(f"missing part {path} (trajectory '{name}')")
    try:
        with h5py.File(path, "r") as f:
            grp = _check_group(path, f, name, checksum=False)
            traj = _read_group(grp, name)
            expected = _read_attr(grp.attrs["sha256"])
    except OSError as exc:
        raise DatasetError(
            f"{path}: trajectory '{name}': damaged part, not readable as HDF5 ({exc})"
        ) from exc
    if trajectory_checksum(traj.positions, traj.particle_type) != expected:
        raise DatasetError(f"{path}: trajectory '{name}': sha256 checksum mismatch in part")
    return traj


def assemble_split(
    parts_dir: str | os.PathLike[str],
    names: list[str],
    out_path: str | os.PathLike[str],
    metadata: Mapping[str, Any],
    *,
    compression: str | None = None,
) -> Path:
    """Combine the parts ``names`` (in this order) into one split file, atomically.

    Each part is checksum-verified as it is copied, so a damaged part fails the assembly (naming the part)
    instead of silently entering the dataset. Only one trajectory is held in memory at a time.
    """
    names = list(names)
    if not names:
        raise ValueError("assemble_split: names is empty")
    dupes = sorted({n for n in names if names.count(n) > 1})
    if dupes:
        raise ValueError(f"assemble_split: duplicate trajectory names {dupes}")
    paths = [part_path(parts_dir, n) for n in names]
    missing = [str(p) for p in paths if not p.is_file()]
    if missing:
        raise DatasetError(f"assemble_split: {len(missing)} missing part(s), first: {missing[0]}")
    meta_json = json.dumps(dict(metadata), default=_json_default)

    def trajs() -> Iterator[Trajectory]:
        for p, n in zip(paths, names, strict=True):
            yield _read_part(p, n)

    return atomic_write(
        out_path, lambda tmp: _write_file(tmp, trajs(), names, {"metadata": meta_json}, compression)
    )


# ---------------------------------------------------------------------------------------------- reading


class TrajectoryStore:
    """Read-only, lazy view of a split (or part) file: trajectories are read one at a time on demand.

    Opening checks the file structure and every trajectory's ``complete`` flag (cheap, attributes only);
    checksums are verified on ``read`` (full trajectory) and by ``verify`` — or for all at open with
    ``verify=True``. Any problem raises ``DatasetError`` naming the file and trajectory.
    """

    def __init__(self, path: str | os.PathLike[str], *, verify: bool = False) -> None:
        self.path = Path(path)
        self._h5: h5py.File | None = None
        self._pid = -1
        try:
            self._open_checks(verify)
        except BaseException:
            self.close()
            raise

    @property
    def _file(self) -> h5py.File:
        """The open HDF5 handle, reopened in a new process (HDF5 handles must not cross a fork)."""
        if self._h5 is None or self._pid != os.getpid():
            if not self.path.is_file():
                raise DatasetError(f"{self.path}: no such dataset file")
            try:
                self._h5 = h5py.File(self.path, "r")
            except OSError as exc:
                raise DatasetError(
                    f"{self.path}: not a readable HDF5 file (truncated or corrupt?): {exc}"
                ) from exc
            self._pid = os.getpid()
        return self._h5

    def __getstate__(self) -> dict[str, Any]:
        """Pickle without the HDF5 handle (e.g. for DataLoader workers); it is reopened on first use."""
        state = self.__dict__.copy()
        state["_h5"], state["_pid"] = None, -1
        return state

    def _open_checks(self, verify: bool) -> None:
        attrs = self._file.attrs
        if _read_attr(attrs.get("format", "")) != FORMAT or "trajectory_names" not in attrs:
            raise DatasetError(
                f"{self.path}: not a complete matgns trajectory file (format/trajectory_names attributes "
                "missing; interrupted writer or a different kind of HDF5 file)"
            )
        try:
            self._names: list[str] = list(json.loads(_read_attr(attrs["trajectory_names"])))
            self._metadata: dict[str, Any] = json.loads(_read_attr(attrs.get("metadata", "{}")))
        except (TypeError, ValueError) as exc:
            raise DatasetError(f"{self.path}: unreadable root attributes ({exc})") from exc
        self._index = {n: i for i, n in enumerate(self._names)}
        for name in self._names:
            _check_group(self.path, self._file, name, checksum=verify)

    # context manager / lifetime
    def __enter__(self) -> TrajectoryStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Close the HDF5 file (idempotent); a later read reopens it."""
        if self._h5 is not None and self._pid == os.getpid():
            self._h5.close()
        self._h5 = None

    # contents
    @property
    def names(self) -> list[str]:
        """Trajectory names in split order."""
        return list(self._names)

    @property
    def metadata(self) -> dict[str, Any]:
        """The dataset metadata dict stored at assembly ({} for a part file)."""
        return json.loads(json.dumps(self._metadata))

    def __len__(self) -> int:
        return len(self._names)

    def __iter__(self) -> Iterator[Trajectory]:
        for i in range(len(self)):
            yield self.read(i)

    def _name(self, i_or_name: int | str) -> str:
        if isinstance(i_or_name, str):
            if i_or_name not in self._index:
                raise KeyError(f"{self.path}: no trajectory named {i_or_name!r}")
            return i_or_name
        i = int(i_or_name)
        if not -len(self) <= i < len(self):
            raise IndexError(f"{self.path}: trajectory index {i} out of range (0..{len(self) - 1})")
        return self._names[i]

    def read(self, i_or_name: int | str, *, verify: bool = True) -> Trajectory:
        """Load one whole trajectory; its checksum is checked unless ``verify=False``."""
        name = self._name(i_or_name)
        grp = _check_group(self.path, self._file, name, checksum=False)
        try:
            traj = _read_group(grp, name)
            expected = _read_attr(grp.attrs["sha256"])
        except (OSError, KeyError) as exc:
            raise DatasetError(f"{self.path}: trajectory '{name}': unreadable ({exc})") from exc
        if verify and trajectory_checksum(traj.positions, traj.particle_type) != expected:
            raise DatasetError(f"{self.path}: trajectory '{name}': sha256 checksum mismatch")
        return traj

    def read_positions(self, i_or_name: int | str, frames: slice = slice(None)) -> np.ndarray:
        """Read only ``positions[frames]`` (float32 [t, N, dim]); partial reads are not checksummed."""
        name = self._name(i_or_name)
        grp = _check_group(self.path, self._file, name, checksum=False)
        try:
            return np.asarray(grp["positions"][frames], dtype=np.float32)
        except OSError as exc:
            raise DatasetError(f"{self.path}: trajectory '{name}': unreadable positions ({exc})") from exc

    def num_frames(self, i_or_name: int | str) -> int:
        """Frame count without reading the data (for sampling windows)."""
        return int(self._file[self._name(i_or_name)]["positions"].shape[0])

    def verify(self, i_or_name: int | str, *, finite: bool = False) -> None:
        """Raise DatasetError unless the trajectory is complete and matches its sha256 (and, with ``finite``,
        holds no NaN/inf position: what a training loader needs, checked in the same pass)."""
        _check_group(self.path, self._file, self._name(i_or_name), checksum=True, finite=finite)
