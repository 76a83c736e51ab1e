"""Import/export of the reference GNS dataset format (DeepMind learning_to_simulate / geoelements gns).

A reference split is a ``.npz`` with one entry per trajectory (e.g. ``simulation_trajectory_0``), each an
object array ``(positions [T, N, dim], particle_type [N], material_property)`` — the material entry is a
scalar or [N] array and is absent in older 2-tuple files — plus a ``metadata.json`` next to it. Object
arrays are pickles, and unpickling an untrusted file can run arbitrary code, so ``load_npz`` refuses them
unless ``allow_pickle=True``. Our own ``format="plain"`` stores ``<traj>/positions``,
``<traj>/particle_type``, ``<traj>/material_property`` and ``<traj>/info`` (JSON of the material and
scene dicts) as ordinary arrays: no pickle, and an exact round trip.

Entries are written one at a time straight into the zip archive (as ``np.savez`` does internally), so
export holds only one trajectory in memory.
"""

from __future__ import annotations

import json
import logging
import math
import os
import pickle
import zipfile
import zlib
from collections.abc import Iterable, Iterator, Mapping
from pathlib import Path
from typing import Any

import numpy as np

from matgns.data.stats import REFERENCE_METADATA_KEYS, STATS_KEYS
from matgns.data.store import DatasetError, _json_default, atomic_write, write_metadata_json
from matgns.data.trajectory import KINEMATIC_TYPE, Trajectory

__all__ = [
    "EXPORT_FORMATS",
    "MATERIAL_FEATURES",
    "export_npz",
    "iter_npz",
    "load_metadata_json",
    "load_npz",
    "material_property",
]

MATERIAL_FEATURES = ("tan_phi", "friction_angle", "cohesion", "none")
EXPORT_FORMATS = ("reference", "plain")
_PLAIN_FIELDS = ("positions", "particle_type", "material_property", "info")
log = logging.getLogger(__name__)

DEFAULT_G = 9.81
INFERRED_SCENE_KEYS = ("L0", "H0", "g")  # what a file without scene values gets assumed (see _infer_scene)
# What reading a damaged archive member can raise: bad CRC / zip structure, truncated data, a broken .npy
# header, and (with allow_pickle) whatever unpickling garbage raises.
_READ_ERRORS = (ValueError, OSError, EOFError, zipfile.BadZipFile, zlib.error, pickle.UnpicklingError, AttributeError,
                ImportError, IndexError, KeyError, TypeError, SyntaxError, MemoryError, NotImplementedError,
                RuntimeError)  # fmt: skip  (zipfile: unknown compression method, "encrypted" flag)


def _check_choice(name: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ValueError(f"{name}={value!r} is not supported; allowed: {', '.join(allowed)}")


# ---------------------------------------------------------------------------------- material conversion


def material_property(traj: Trajectory, material_feature: str = "tan_phi") -> float | None:
    """The scalar material feature the reference GNS consumes (None for ``"none"``).

    ``tan_phi``: tan(friction_angle in degrees); ``friction_angle``: degrees; ``cohesion``: kPa.
    """
    _check_choice("material_feature", material_feature, MATERIAL_FEATURES)
    if material_feature == "none":
        return None
    key = "cohesion" if material_feature == "cohesion" else "friction_angle"
    if key not in traj.material:
        raise ValueError(f"trajectory '{traj.name}': material has no '{key}' (needed for {material_feature})")
    value = float(traj.material[key])
    if material_feature == "tan_phi":
        return math.tan(math.radians(value))
    if material_feature == "cohesion":
        return value / 1000.0
    return value


def _material_from_property(value: float | None, material_feature: str) -> dict[str, float]:
    if value is None or material_feature == "none":
        return {}
    if material_feature == "tan_phi":
        return {"friction_angle": math.degrees(math.atan(value))}
    if material_feature == "cohesion":
        return {"cohesion": value * 1000.0}
    return {"friction_angle": value}


# ---------------------------------------------------------------------------------------------- export


def _entries(
    trajectories: Iterable[Trajectory], material_feature: str, fmt: str
) -> Iterator[tuple[str, np.ndarray]]:
    seen: set[str] = set()
    for traj in trajectories:
        if traj.name in seen:
            raise ValueError(f"duplicate trajectory name {traj.name!r}")
        if fmt == "plain" and "/" in traj.name:
            raise ValueError(f"trajectory name {traj.name!r} must not contain '/' in the plain format")
        seen.add(traj.name)
        prop = material_property(traj, material_feature)
        if fmt == "reference":
            entry = np.empty(2 if prop is None else 3, dtype=object)
            entry[0], entry[1] = traj.positions, traj.particle_type
            if prop is not None:
                entry[2] = prop
            yield traj.name, entry
        else:
            yield f"{traj.name}/positions", traj.positions
            yield f"{traj.name}/particle_type", traj.particle_type
            if prop is not None:
                yield f"{traj.name}/material_property", np.asarray(prop, dtype=np.float64)
            info = {"material": traj.material, "scene": traj.scene, "material_feature": material_feature}
            yield f"{traj.name}/info", np.asarray(json.dumps(info, default=_json_default))
    if not seen:
        raise ValueError("export_npz: no trajectories given")


def export_npz(
    trajectories: Iterable[Trajectory],
    npz_path: str | os.PathLike[str],
    *,
    material_feature: str = "tan_phi",
    format: str = "reference",
    compress: bool = False,
    metadata: Mapping[str, Any] | None = None,
) -> Path:
    """Write trajectories as a GNS ``.npz`` atomically; optionally ``metadata.json`` in the same folder.

    ``format="reference"`` (default) writes tuple entries the reference GNS loads (pickled object
    arrays); ``format="plain"`` writes pickle-free arrays that only ``load_npz`` understands.
    """
    _check_choice("material_feature", material_feature, MATERIAL_FEATURES)
    _check_choice("format", format, EXPORT_FORMATS)
    allow_pickle = format == "reference"
    method = zipfile.ZIP_DEFLATED if compress else zipfile.ZIP_STORED

    def writer(tmp: Path) -> None:
        with zipfile.ZipFile(tmp, "w", compression=method, allowZip64=True) as zf:
            for key, arr in _entries(trajectories, material_feature, format):
                with zf.open(f"{key}.npy", "w", force_zip64=True) as f:
                    np.lib.format.write_array(f, np.asanyarray(arr), allow_pickle=allow_pickle)

    path = atomic_write(npz_path, writer)
    if metadata is not None:
        write_metadata_json(path.parent / "metadata.json", metadata)
    return path


# ---------------------------------------------------------------------------------------------- import


def load_metadata_json(
    path: str | os.PathLike[str], *, required: Iterable[str] = REFERENCE_METADATA_KEYS
) -> dict[str, Any]:
    """Read a reference ``metadata.json``, checking that every required key is present and consistent."""
    path = Path(path)
    try:
        meta = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError as exc:
        raise DatasetError(f"{path}: metadata file not found") from exc
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise DatasetError(f"{path}: not valid JSON ({exc})") from exc
    if not isinstance(meta, dict):
        raise DatasetError(f"{path}: expected a JSON object, got {type(meta).__name__}")
    for key in required:
        if key not in meta:
            raise DatasetError(f"{path}: missing required key '{key}'")
    _check_metadata_values(path, meta)
    return meta


FLOAT32_MAX = float(np.finfo(np.float32).max)


def _number(value: Any) -> float | None:
    """``value`` as a finite float, or None for anything else (bools, strings, NaN, inf, lists)."""
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        return None
    return float(value) if math.isfinite(value) else None


def _check_metadata_values(path: Path, meta: Mapping[str, Any]) -> None:
    """The reference keys that are present must have usable values: a wrong one would otherwise surface as a
    torch error, a NaN loss or a wrong graph deep inside training."""
    dim = meta.get("dim")
    if "dim" in meta:
        if isinstance(dim, bool) or not isinstance(dim, int) or dim not in (1, 2, 3):
            raise DatasetError(f"{path}: key 'dim'={dim!r} must be 1, 2 or 3")
        for key in (*STATS_KEYS, "bounds"):
            if key in meta and (not isinstance(meta[key], list) or len(meta[key]) != dim):
                raise DatasetError(f"{path}: key '{key}'={meta[key]!r} must be a list of length dim={dim}")
    for key in STATS_KEYS:
        if key in meta:
            values = meta[key] if isinstance(meta[key], list) else [meta[key]]
            nums = [_number(v) for v in values]
            usable = bool(values) and all(v is not None and abs(v) <= FLOAT32_MAX for v in nums)  # float32 buffers
            if not usable or (key.endswith("_std") and min(nums) < 0):
                allowed = "finite numbers >= 0" if key.endswith("_std") else "finite numbers"
                allowed += f" of float32's range (|x| <= {FLOAT32_MAX:.4g})"
                raise DatasetError(f"{path}: key '{key}'={meta[key]!r} must be a list of {allowed}")
    if "bounds" in meta:
        pairs = meta["bounds"] if isinstance(meta["bounds"], list) else [meta["bounds"]]
        for pair in pairs:
            ends = [_number(v) for v in pair] if isinstance(pair, list) and len(pair) == 2 else [None]
            if None in ends or ends[0] >= ends[1]:
                raise DatasetError(f"{path}: key 'bounds'={meta['bounds']!r} must be one [low, high] pair per "
                                   "dimension, finite, with low < high")  # fmt: skip
    if "sequence_length" in meta:
        value = meta["sequence_length"]
        if isinstance(value, bool) or not isinstance(value, int) or value < 1:
            raise DatasetError(f"{path}: key 'sequence_length'={value!r} must be an integer >= 1 (frames - 1)")
    for key in ("default_connectivity_radius", "dt"):
        if key in meta:
            value = _number(meta[key])
            if value is None or value <= 0:
                raise DatasetError(f"{path}: key '{key}'={meta[key]!r} must be a finite number > 0")
    vary = meta.get("vary")
    keys_ok = isinstance(vary, list) and all(isinstance(v, str) for v in vary)
    if not (vary is None or isinstance(vary, str) or keys_ok):
        raise DatasetError(f"{path}: key 'vary'={vary!r} must be null, a material key or a list of material keys")


def _pickled_members(path: Path) -> list[str]:
    """Names of ``.npz`` members whose header says they hold Python objects (need unpickling)."""
    found = []
    with zipfile.ZipFile(path) as zf:
        for info in zf.infolist():
            if not info.filename.endswith(".npy"):
                continue
            try:
                with zf.open(info) as f:
                    version = np.lib.format.read_magic(f)
                    if version == (1, 0):
                        _, _, dtype = np.lib.format.read_array_header_1_0(f)
                    elif version == (2, 0):
                        _, _, dtype = np.lib.format.read_array_header_2_0(f)
                    else:  # rare v3 headers: np.load itself refuses object arrays below
                        continue
            except _READ_ERRORS as exc:
                key = info.filename[: -len(".npy")]
                raise DatasetError(f"{path}: entry '{key}' has a damaged .npy header ({exc})") from exc
            if dtype.hasobject:
                found.append(info.filename[: -len(".npy")])
    return found


def _pickle_error(path: Path, key: str) -> DatasetError:
    return DatasetError(
        f"{path}: entry '{key}' contains pickled Python objects (the reference GNS format stores "
        "(positions, particle_type[, material_property]) tuples as object arrays). Loading pickles from an "
        "untrusted file can execute arbitrary code. If you trust this file, allow it: allow_pickle=True in "
        "Python, `loader.allow_pickle=true` for train.py, `allow_pickle=true` for evaluate.py / invert.py, "
        "`--allow-pickle` for `python -m matgns.data.convert to-hdf5`; or convert it once to the pickle-free "
        "format with export_npz(..., format='plain')."
    )


def _validate(
    where: str, positions: Any, particle_type: Any, prop: Any, min_frames: int
) -> tuple[np.ndarray, np.ndarray, float | None]:
    """Check one entry; returns float32 positions, int64 [N] types, and a uniform material value or None."""
    if positions is None:
        raise DatasetError(f"{where}: positions missing")
    try:
        pos = np.asarray(positions)
    except (ValueError, TypeError) as exc:  # ragged nested lists and the like
        raise DatasetError(f"{where}: positions are not an array ({exc})") from exc
    if pos.dtype.kind not in "fiu":
        raise DatasetError(f"{where}: positions must be numeric, got dtype {pos.dtype}")
    if pos.ndim != 3:
        raise DatasetError(f"{where}: positions must be [T, N, dim] (ndim 3); got shape {pos.shape}")
    t, n, dim = pos.shape
    if dim not in (1, 2, 3):
        raise DatasetError(f"{where}: positions last axis (dim) must be 1, 2 or 3; got {dim}")
    if n == 0:
        raise DatasetError(f"{where}: trajectory has zero particles")
    if t < min_frames:
        raise DatasetError(f"{where}: {t} frames, need at least {min_frames} (6 input frames + 1 target)")
    pos = pos.astype(np.float32, copy=False)  # float64 beyond float32's range becomes inf here: check after
    bad = ~np.isfinite(pos)
    if bad.any():
        frame = int(np.argwhere(bad)[0][0])
        raise DatasetError(f"{where}: {int(bad.sum())} NaN/inf position values (first in frame {frame})")
    if particle_type is None:
        raise DatasetError(f"{where}: particle_type missing")
    try:
        pt = np.asarray(particle_type)
    except (ValueError, TypeError) as exc:
        raise DatasetError(f"{where}: particle_type is not an array ({exc})") from exc
    if pt.ndim == 0:
        pt = np.full(n, pt)
    if pt.shape != (n,):
        raise DatasetError(f"{where}: particle_type has shape {pt.shape}, expected ({n},) to match positions")
    integral_floats = pt.dtype.kind == "f" and bool(np.all(np.isfinite(pt))) and bool(np.all(pt == np.round(pt)))
    if pt.dtype.kind not in "iu" and not integral_floats:
        raise DatasetError(f"{where}: particle_type must be integers, got dtype {pt.dtype}")
    if pt.size and pt.min() < 0:
        raise DatasetError(f"{where}: particle_type has negative ids (min {pt.min()}); ids are >= 0")
    value: float | None = None
    if prop is not None:
        try:
            mp = np.asarray(prop, dtype=np.float64)
        except (ValueError, TypeError) as exc:
            raise DatasetError(f"{where}: material_property is not numeric ({exc})") from exc
        if mp.ndim not in (0, 1) or (mp.ndim == 1 and mp.shape != (n,)):
            raise DatasetError(f"{where}: material_property must be a scalar or [{n}]; got shape {mp.shape}")
        if not np.all(np.isfinite(mp)):
            raise DatasetError(f"{where}: material_property has NaN/inf values")
        flat = mp.reshape(-1)
        if np.all(flat == flat[0]):  # per-particle but uniform -> one material for the trajectory
            value = float(flat[0])
    return pos.astype(np.float32, copy=False), pt.astype(np.int64), value


def _infer_scene(
    pos: np.ndarray,
    pt: np.ndarray,
    metadata: Mapping[str, Any] | None,
    defaults: Mapping[str, Any],
    where: str,
) -> dict[str, Any]:
    """Scene dict: frame_dt from metadata dt, H0/L0 from the initial extents of the moving particles, g = 9.81,
    each unless ``defaults`` gives it; the values assumed are listed in ``scene["inferred"]`` ("L0,H0,g")."""
    scene: dict[str, Any] = dict(defaults)
    if "frame_dt" not in scene:
        if metadata is None or "dt" not in metadata:
            raise DatasetError(
                f"{where}: frame_dt unknown: no metadata (dt) and no scene_defaults['frame_dt']"
            )
        scene["frame_dt"] = float(metadata["dt"])
    moving = pt != KINEMATIC_TYPE
    x0 = pos[0][moving] if moving.any() else pos[0]
    extent = x0.max(axis=0) - x0.min(axis=0)
    inferred = [key for key in INFERRED_SCENE_KEYS if key not in scene]
    scene.setdefault("L0", float(extent[0]))
    scene.setdefault("H0", float(extent[-1]))
    scene.setdefault("g", DEFAULT_G)
    if inferred:
        scene["inferred"] = ",".join(inferred)
    return scene


def _report_inferred(path: Path, inferred: dict[str, int], total: int) -> None:
    """One log line per file: which scene values were assumed, how, and for how many trajectories."""
    if not inferred:
        return
    how = {"L0": "L0 (initial width of the non-kinematic particles)", "H0": "H0 (their initial height)",
           "g": f"g = {DEFAULT_G} m/s^2"}  # fmt: skip
    parts = ", ".join(f"{how[k]} for {n}" for k, n in inferred.items())
    log.warning("%s: the file gives no scene values, so %s of %d trajectories are assumed (H0 and g set tau_c = "
                "sqrt(H0 / g), hence t / tau_c and the early window); recorded as scene['inferred']; pass "
                "scene_defaults={'H0': ..., 'L0': ..., 'g': ...} to set them", path, parts, total)  # fmt: skip


def _resolve_metadata(
    path: Path, metadata: Mapping[str, Any] | str | os.PathLike[str] | None
) -> dict[str, Any] | None:
    if metadata is None:
        sibling = path.parent / "metadata.json"
        return load_metadata_json(sibling, required=("dt",)) if sibling.is_file() else None
    if isinstance(metadata, Mapping):
        return dict(metadata)
    return load_metadata_json(metadata, required=("dt",))


def _reference_items(name: str, entry: np.ndarray) -> list[tuple[str, Any]]:
    """(trajectory name, tuple) pairs of one reference entry; ``gns_data`` holds all trajectories."""
    if name == "gns_data":
        return [(f"gns_data_{j}", item) for j, item in enumerate(entry)]
    return [(name, entry)]


def _tuple_parts(where: str, item: Any) -> list[Any]:
    if isinstance(item, np.ndarray) and item.dtype.kind in "fiu":
        raise DatasetError(
            f"{where}: a bare numeric array of shape {item.shape}; expected a "
            "(positions, particle_type[, material_property]) tuple"
        )
    try:
        parts = list(item)
    except TypeError as exc:
        raise DatasetError(f"{where}: expected a (positions, particle_type[, material]) tuple") from exc
    if len(parts) not in (2, 3):
        raise DatasetError(f"{where}: tuple has {len(parts)} items, expected 2 or 3")
    return parts


def _group_keys(files: list[str]) -> list[tuple[str, dict[str, str] | None]]:
    """File-order list of (name, plain field->key map) for plain trajectories, (key, None) for reference."""
    plain: dict[str, dict[str, str]] = {}
    order: list[tuple[str, dict[str, str] | None]] = []
    for key in files:
        prefix, _, field = key.rpartition("/")
        if prefix and field in _PLAIN_FIELDS:
            if prefix not in plain:
                plain[prefix] = {}
                order.append((prefix, plain[prefix]))
            plain[prefix][field] = key
        else:
            order.append((key, None))
    return order


def iter_npz(
    npz_path: str | os.PathLike[str],
    *,
    allow_pickle: bool = False,
    material_feature: str = "tan_phi",
    metadata: Mapping[str, Any] | str | os.PathLike[str] | None = None,
    scene_defaults: Mapping[str, Any] | None = None,
    min_frames: int = 7,
) -> Iterator[Trajectory]:
    """Yield the trajectories of a reference or plain ``.npz`` one at a time (see ``load_npz``).

    File-level problems (missing file, not a zip, pickles refused, bad metadata) raise immediately.
    """
    _check_choice("material_feature", material_feature, MATERIAL_FEATURES)
    path = Path(npz_path)
    if not path.is_file():
        raise DatasetError(f"{path}: no such file")
    if not zipfile.is_zipfile(path):
        raise DatasetError(f"{path}: not an .npz (zip) archive (truncated, or another kind of file)")
    try:
        if not allow_pickle:
            pickled = _pickled_members(path)
            if pickled:
                raise _pickle_error(path, pickled[0])
        with zipfile.ZipFile(path) as zf:  # other members (a README, say) are not trajectories
            keys = [n[: -len(".npy")] for n in zf.namelist() if n.endswith(".npy")]
    except DatasetError:
        raise
    except _READ_ERRORS as exc:
        raise DatasetError(f"{path}: damaged .npz (zip) archive ({exc!r})") from exc
    if not keys:
        raise DatasetError(f"{path}: contains no .npy entries (no trajectories)")
    meta = _resolve_metadata(path, metadata)
    defaults = dict(scene_defaults or {})
    return _iter_entries(path, keys, allow_pickle, material_feature, meta, defaults, min_frames)


def _iter_entries(
    path: Path,
    keys: list[str],
    allow_pickle: bool,
    material_feature: str,
    meta: dict[str, Any] | None,
    defaults: dict[str, Any],
    min_frames: int,
) -> Iterator[Trajectory]:
    try:
        archive = np.load(path, allow_pickle=allow_pickle)
    except _READ_ERRORS as exc:
        raise DatasetError(f"{path}: damaged .npz (zip) archive ({exc})") from exc
    with archive as data:

        def get(key: str | None) -> Any:
            if key is None:
                return None
            try:
                return data[key]
            except ValueError as exc:
                if "pickle" in str(exc):
                    raise _pickle_error(path, key) from exc
                raise DatasetError(f"{path}: entry '{key}' unreadable ({exc})") from exc
            except _READ_ERRORS as exc:
                raise DatasetError(f"{path}: entry '{key}' unreadable (damaged archive member: {exc!r})") from exc

        def info_of(where: str, key: str | None) -> dict[str, Any]:
            if key is None:
                return {}
            try:
                info = json.loads(str(get(key)))
            except ValueError as exc:
                raise DatasetError(f"{where}: entry '{key}' is not valid JSON ({exc})") from exc
            if not isinstance(info, dict) or not all(isinstance(info.get(k, {}), dict) for k in ("material", "scene")):
                raise DatasetError(f"{where}: entry '{key}' must be a JSON object with 'material' and 'scene' objects")
            return info

        inferred: dict[str, int] = {}
        total = 0

        def scene_of(pos: np.ndarray, pt: np.ndarray, where: str) -> dict[str, Any]:
            scene = _infer_scene(pos, pt, meta, defaults, where)
            for key in filter(None, str(scene.get("inferred", "")).split(",")):
                inferred[key] = inferred.get(key, 0) + 1
            return scene

        try:
            for name, fields in _group_keys(keys):
                if fields is not None:  # plain format
                    where = f"{path}: trajectory '{name}'"
                    info = info_of(where, fields.get("info"))
                    prop = get(fields.get("material_property")) if material_feature != "none" else None
                    pos, pt, value = _validate(
                        where, get(fields.get("positions")), get(fields.get("particle_type")), prop, min_frames
                    )
                    _check_dim(where, pos, meta)
                    material = info.get("material") or _material_from_property(value, material_feature)
                    scene = info.get("scene") or scene_of(pos, pt, where)
                    total += 1
                    yield Trajectory(name=name, positions=pos, particle_type=pt, material=material, scene=scene)
                    continue
                for traj_name, item in _reference_items(name, get(name)):
                    where = f"{path}: entry '{traj_name}'"
                    parts = _tuple_parts(where, item)
                    prop = parts[2] if len(parts) == 3 and material_feature != "none" else None
                    pos, pt, value = _validate(where, parts[0], parts[1], prop, min_frames)
                    _check_dim(where, pos, meta)
                    total += 1
                    yield Trajectory(
                        name=traj_name,
                        positions=pos,
                        particle_type=pt,
                        material=_material_from_property(value, material_feature),
                        scene=scene_of(pos, pt, where),
                    )
        finally:  # also when the reader stops early: what was assumed so far
            _report_inferred(path, inferred, total)


def _check_dim(where: str, pos: np.ndarray, meta: Mapping[str, Any] | None) -> None:
    if meta is not None and "dim" in meta and int(meta["dim"]) != pos.shape[2]:
        raise DatasetError(f"{where}: positions have dim {pos.shape[2]} but metadata says dim={meta['dim']}")


def load_npz(
    npz_path: str | os.PathLike[str],
    *,
    allow_pickle: bool = False,
    material_feature: str = "tan_phi",
    metadata: Mapping[str, Any] | str | os.PathLike[str] | None = None,
    scene_defaults: Mapping[str, Any] | None = None,
    min_frames: int = 7,
) -> list[Trajectory]:
    """Load every trajectory of a reference or plain ``.npz`` as validated ``Trajectory`` objects.

    ``allow_pickle`` must be True for reference files (object arrays). ``material_feature`` says what the
    third tuple entry means (converted back to friction_angle in degrees or cohesion in Pa). ``metadata``
    (dict or path; default: ``metadata.json`` next to the file) provides ``frame_dt``; ``scene_defaults``
    overrides inferred scene values (H0/L0 from initial extents of non-kinematic particles, g = 9.81).
    Plain files restore the exported material and scene dicts exactly.
    """
    return list(
        iter_npz(
            npz_path,
            allow_pickle=allow_pickle,
            material_feature=material_feature,
            metadata=metadata,
            scene_defaults=scene_defaults,
            min_frames=min_frames,
        )
    )
