"""Training samples of a graph network simulator: one-step windows, whole trajectories, material features.

A one-step sample predicts frame ``t`` (the *target*) from the ``INPUT_SEQUENCE_LENGTH = 6`` frames
``t-6 .. t-1`` before it (6 positions give the 5 velocities the reference GNS feeds its encoder). Which
target frames a trajectory contributes is set by a *window*:

* ``"full"``: every frame ``t >= 6``;
* ``"early"``: the frames ``t >= 6`` with ``t * frame_dt / tau_c <= bound``, where ``tau_c = sqrt(H0 / g)``
  is the characteristic collapse time of that trajectory (physics-guided windows: the early, fast part of a
  column collapse is where the material matters most).

Datasets read from a *source* (``TrajectorySource``): ``HDF5Source`` reads a ``TrajectoryStore`` split
lazily (one 7-frame slice per sample, the file opened again in each DataLoader worker), ``MemorySource``
holds trajectories already loaded (the reference ``.npz`` format, small in practice). The sample index is
built from frame counts and scene attributes only; positions are read in ``__getitem__``.
"""

from __future__ import annotations

import logging
import math
import os
from abc import ABC, abstractmethod
from collections.abc import Iterable, Mapping, Sequence
from pathlib import Path
from typing import Any

import h5py
import numpy as np
import torch
from torch.utils.data import Dataset

from matgns.data.npz_format import iter_npz, load_metadata_json
from matgns.data.store import DatasetError, TrajectoryStore, _read_attr
from matgns.data.trajectory import MATERIAL_KEYS, Trajectory

__all__ = [
    "INPUT_SEQUENCE_LENGTH",
    "MATERIAL_FEATURES",
    "WINDOW_KINDS",
    "check_window",
    "HDF5Source",
    "MemorySource",
    "OneStepDataset",
    "TrajectoryDataset",
    "TrajectorySource",
    "collate_graphs",
    "fit_material_normalization",
    "material_features",
    "tau_c",
    "window_frames",
]

log = logging.getLogger(__name__)

INPUT_SEQUENCE_LENGTH = 6
WINDOW_KINDS = ("full", "early")
# Relative slack on the early-window test t * dt / tau_c <= bound, so a bound that equals t * dt / tau_c
# in exact arithmetic keeps frame t despite float rounding.
_WINDOW_RTOL = 1e-9
STD_FLOOR = 1e-8

# Material feature name -> (material dict key, conversion from the stored SI value).
MATERIAL_FEATURES: dict[str, tuple[str, Any]] = {
    "tan_phi": ("friction_angle", lambda deg: math.tan(math.radians(deg))),  # tan(friction angle)
    "friction_angle": ("friction_angle", lambda deg: deg),  # degrees
    "cohesion": ("cohesion", lambda pa: pa / 1000.0),  # kPa
    "tension_cutoff": ("tension_cutoff", lambda pa: pa / 1000.0),  # kPa
    "tan_psi": ("dilatancy_angle", lambda deg: math.tan(math.radians(deg))),  # tan(dilatancy angle)
    "dilatancy_angle": ("dilatancy_angle", lambda deg: deg),  # degrees
    "density": ("density", lambda rho: rho / 1000.0),  # t/m^3 (= g/cm^3)
    "youngs_modulus": ("youngs_modulus", lambda e: e / 1e6),  # MPa
    "poisson_ratio": ("poisson_ratio", lambda nu: nu),
}


# ------------------------------------------------------------------------------------------------ windows


def tau_c(scene: Mapping[str, Any] | Trajectory) -> float:
    """Characteristic collapse time ``sqrt(H0 / g)`` (s) from a scene dict or a Trajectory."""
    if isinstance(scene, Trajectory):
        scene = scene.scene
    missing = [k for k in ("H0", "g") if k not in scene]
    if missing:
        raise ValueError(f"scene has no {missing} (needed for tau_c = sqrt(H0 / g)); scene keys: {sorted(scene)}")
    h0, g = float(scene["H0"]), float(scene["g"])
    if not (h0 > 0 and g > 0):
        raise ValueError(f"tau_c = sqrt(H0 / g) needs H0 > 0 and g > 0; got H0={h0}, g={g}")
    return math.sqrt(h0 / g)


def check_window(kind: str, bound: float | None) -> float | None:
    if kind not in WINDOW_KINDS:
        raise ValueError(f"window.kind={kind!r} is not supported; allowed: {', '.join(WINDOW_KINDS)}")
    if kind == "full":
        if bound is not None:
            raise ValueError(f"window.bound={bound!r} is used only by window=early (t / tau_c <= bound); window=full "
                             f"takes every frame: drop window.bound (null), or choose window=early")  # fmt: skip
        return None
    if bound is None:
        raise ValueError("window.bound is required for the 'early' window (a time in units of tau_c, > 0)")
    try:
        value = float(bound)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"window.bound={bound!r} must be a number > 0 (time in units of tau_c)") from exc
    if not (math.isfinite(value) and value > 0):
        raise ValueError(f"window.bound={bound!r} must be finite and > 0 (time in units of tau_c)")
    return value


def window_frames(
    traj_or_scene: Trajectory | Mapping[str, Any],
    num_frames: int | None = None,
    frame_dt: float | None = None,
    kind: str = "full",
    bound: float | None = None,
) -> range:
    """The target frames ``t`` a trajectory contributes as one-step samples (inputs ``t-6 .. t-1``).

    ``traj_or_scene`` is a Trajectory or its scene dict (``H0``, ``g``, ``frame_dt``); ``num_frames`` and
    ``frame_dt`` default to the trajectory's frame count and ``scene["frame_dt"]``. ``kind="full"``: all
    ``t`` in ``[6, num_frames)`` (``bound`` must be None); ``kind="early"``: those with
    ``t * frame_dt / tau_c <= bound`` (``bound > 0``, in units of ``tau_c = sqrt(H0 / g)``). The result is
    a contiguous ``range`` (possibly empty).
    """
    bound_value = check_window(kind, bound)
    scene = traj_or_scene.scene if isinstance(traj_or_scene, Trajectory) else traj_or_scene
    if num_frames is None:
        if not isinstance(traj_or_scene, Trajectory):
            raise ValueError("window_frames: num_frames is required when a scene dict is given")
        num_frames = traj_or_scene.num_frames
    num_frames = int(num_frames)
    first = INPUT_SEQUENCE_LENGTH
    if kind == "full":
        return range(first, max(first, num_frames))
    if frame_dt is None:
        if "frame_dt" not in scene:
            raise ValueError(f"scene has no 'frame_dt' (needed for the early window); keys: {sorted(scene)}")
        frame_dt = float(scene["frame_dt"])
    if not (math.isfinite(frame_dt) and frame_dt > 0):
        raise ValueError(f"frame_dt must be > 0; got {frame_dt!r}")
    times = np.arange(num_frames, dtype=np.float64) * float(frame_dt) / tau_c(scene)
    last = int(np.count_nonzero(times <= bound_value * (1.0 + _WINDOW_RTOL)))  # times increase with t
    return range(first, max(first, min(last, num_frames)))


# ----------------------------------------------------------------------------------------------- material


def material_features(
    material: Mapping[str, Any],
    keys: Sequence[str],
    normalization: Mapping[str, Sequence[float]] | None = None,
    dtype: Any = np.float32,
) -> np.ndarray:
    """Material feature vector [len(keys)] (see ``MATERIAL_FEATURES`` for names and units).

    Computed in float64 and returned as ``dtype`` (default float32, for the model). Fit normalizations on
    ``dtype=np.float64`` values: from float32 ones a single-valued feature (std floored at 1e-8) would not
    normalise to exactly 0.

    ``tan_phi`` = tan(friction_angle in degrees), ``cohesion`` in kPa, etc. With ``normalization``
    ``{key: (mean, std)}`` each feature becomes ``(value - mean) / std`` (every key must be present).
    ``keys=()`` gives an empty vector (no material conditioning, e.g. pretraining).
    """
    values = []
    for key in keys:
        if key not in MATERIAL_FEATURES:
            raise ValueError(f"material key {key!r} is not supported; allowed: {', '.join(MATERIAL_FEATURES)}")
        source, convert = MATERIAL_FEATURES[key]
        if source not in material:
            raise ValueError(
                f"material feature {key!r} needs material[{source!r}], which is missing; "
                f"material has {sorted(material)}"
            )
        value = float(convert(float(material[source])))
        if normalization is not None:
            if key not in normalization:
                raise ValueError(f"material normalization has no entry for {key!r}; it has {sorted(normalization)}")
            mean, std = normalization[key]
            value = (value - float(mean)) / float(std)
        values.append(value)
    return np.asarray(values, dtype=np.float64).astype(dtype).reshape(len(values))


def fit_material_normalization(values: Mapping[str, Iterable[float]]) -> dict[str, tuple[float, float]]:
    """``{key: (mean, std)}`` over the DISTINCT values of each feature (population std, floored at 1e-8).

    Distinct values, not trajectories: a training set with 12 trajectories at 20 deg and 3 at 40 deg is
    normalised as the material grid {20, 40}, so the data budget per material does not shift the scale.
    A single distinct value has std 0, floored at 1e-8: its normalised feature is then exactly 0.
    """
    out: dict[str, tuple[float, float]] = {}
    for key, vals in values.items():
        arr = np.unique(np.asarray(list(vals), dtype=np.float64))
        if arr.size == 0:
            raise ValueError(f"fit_material_normalization: no values for {key!r}")
        if not np.all(np.isfinite(arr)):
            raise ValueError(f"fit_material_normalization: non-finite values for {key!r}: {arr.tolist()}")
        out[key] = (float(arr.mean()), float(max(arr.std(), STD_FLOOR)))
    return out


# ------------------------------------------------------------------------------------------------ sources


class TrajectorySource(ABC):
    """What the datasets read from: per-trajectory frame counts, positions, types, material and scene."""

    description: str = "trajectories"

    @property
    @abstractmethod
    def names(self) -> list[str]:
        ...

    @property
    @abstractmethod
    def metadata(self) -> dict[str, Any]:
        ...

    def __len__(self) -> int:
        return len(self.names)

    @abstractmethod
    def num_frames(self, i: int) -> int:
        ...

    @abstractmethod
    def num_particles(self, i: int) -> int:
        ...

    @abstractmethod
    def dim(self, i: int) -> int:
        ...

    @abstractmethod
    def read_positions(self, i: int, frames: slice = slice(None)) -> np.ndarray:
        ...

    @abstractmethod
    def particle_type(self, i: int) -> np.ndarray:
        ...

    @abstractmethod
    def material(self, i: int) -> dict[str, Any]:
        ...

    @abstractmethod
    def scene(self, i: int) -> dict[str, Any]:
        ...


class MemorySource(TrajectorySource):
    """Trajectories held in memory (e.g. loaded from a reference ``.npz``)."""

    def __init__(
        self, trajectories: Iterable[Trajectory], metadata: Mapping[str, Any] | None = None, description: str = ""
    ) -> None:
        self._trajs = list(trajectories)
        if not self._trajs:
            raise DatasetError(f"{description or 'MemorySource'}: no trajectories")
        for traj in self._trajs:
            where = f"{description or 'MemorySource'}: trajectory '{traj.name}'"
            _check_sizes(where, traj.num_frames, traj.num_particles, traj.dim)
            _check_attributes(where, traj.material, traj.scene)
        self._metadata = dict(metadata or {})
        self.description = description or "in-memory trajectories"

    @classmethod
    def from_npz(
        cls,
        npz_path: str | os.PathLike[str],
        metadata: Mapping[str, Any] | str | os.PathLike[str] | None = None,
        *,
        allow_pickle: bool = False,
        material_feature: str = "tan_phi",
        scene_defaults: Mapping[str, Any] | None = None,
    ) -> MemorySource:
        """Load a reference or plain ``.npz`` split with ``iter_npz`` (metadata: dict, path, or sibling json)."""
        trajs = iter_npz(
            npz_path, allow_pickle=allow_pickle, material_feature=material_feature, metadata=metadata,
            scene_defaults=scene_defaults, min_frames=INPUT_SEQUENCE_LENGTH + 1,
        )  # fmt: skip
        if isinstance(metadata, Mapping):
            meta: dict[str, Any] = dict(metadata)
        elif metadata is not None:
            meta = load_metadata_json(metadata, required=())
        else:
            sibling = Path(npz_path).parent / "metadata.json"
            meta = load_metadata_json(sibling, required=()) if sibling.is_file() else {}
        return cls(trajs, meta, description=str(npz_path))

    @property
    def names(self) -> list[str]:
        return [t.name for t in self._trajs]

    @property
    def metadata(self) -> dict[str, Any]:
        return dict(self._metadata)

    def num_frames(self, i: int) -> int:
        return self._trajs[i].num_frames

    def num_particles(self, i: int) -> int:
        return self._trajs[i].num_particles

    def dim(self, i: int) -> int:
        return self._trajs[i].dim

    def read_positions(self, i: int, frames: slice = slice(None)) -> np.ndarray:
        return self._trajs[i].positions[frames]

    def particle_type(self, i: int) -> np.ndarray:
        return self._trajs[i].particle_type

    def material(self, i: int) -> dict[str, Any]:
        return dict(self._trajs[i].material)

    def scene(self, i: int) -> dict[str, Any]:
        return dict(self._trajs[i].scene)


_SCENE_NUMBERS = ("H0", "L0", "g", "frame_dt")


def _check_attributes(where: str, material: Mapping[str, Any], scene: Mapping[str, Any]) -> None:
    """Material values and the scene numbers the windows use must be finite numbers (foreign files, hand edits)."""
    for group, values, keys in (("material", material, MATERIAL_KEYS), ("scene", scene, _SCENE_NUMBERS)):
        for key in keys:
            if key in values:
                value = values[key]
                if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
                    raise DatasetError(f"{where}: {group} '{key}'={value!r} must be a finite number")


def _check_sizes(where: str, num_frames: int, num_particles: int, dim: int) -> None:
    """A trajectory a GNS can use: particles, a known dim and at least one sample (6 inputs + 1 target)."""
    if num_particles == 0:
        raise DatasetError(f"{where}: trajectory has zero particles")
    if dim not in (1, 2, 3):
        raise DatasetError(f"{where}: positions last axis (dim) must be 1, 2 or 3; got {dim}")
    if num_frames < INPUT_SEQUENCE_LENGTH + 1:
        raise DatasetError(f"{where}: {num_frames} frames, need at least {INPUT_SEQUENCE_LENGTH + 1} "
                           f"({INPUT_SEQUENCE_LENGTH} input frames + 1 target)")  # fmt: skip


class HDF5Source(TrajectorySource):
    """A ``TrajectoryStore`` split read lazily; shapes, types, material and scene are cached at open.

    Picklable (the store drops its HDF5 handle and reopens it in each DataLoader worker process).
    ``verify`` (default) reads every trajectory once at open to check its sha256 and that no position is
    NaN/inf: samples read later are 7-frame slices that cannot be checked on their own, and a flipped bit or
    a NaN would otherwise train silently. ``verify=False`` skips it (the ``complete`` flags are still checked).
    """

    def __init__(self, path: str | os.PathLike[str], *, verify: bool = True) -> None:
        self.path = Path(path)
        self.store = TrajectoryStore(self.path)
        self.description = str(self.path)
        self._names = self.store.names
        if not self._names:
            raise DatasetError(f"{self.path}: split holds no trajectories")
        self._shapes: list[tuple[int, int, int]] = []
        self._types: list[np.ndarray] = []
        self._materials: list[dict[str, Any]] = []
        self._scenes: list[dict[str, Any]] = []
        try:
            with h5py.File(self.path, "r") as f:
                for name in self._names:
                    grp = f[name]
                    self._shapes.append(tuple(int(s) for s in grp["positions"].shape))
                    self._types.append(np.asarray(grp["particle_type"][()], dtype=np.int64))
                    for sub, out in (("material", self._materials), ("scene", self._scenes)):
                        out.append({k: _read_attr(v) for k, v in grp[sub].attrs.items()} if sub in grp else {})
        except (OSError, KeyError, TypeError, ValueError) as exc:
            raise DatasetError(f"{self.path}: unreadable trajectory attributes ({exc})") from exc
        for name, (t, n, dim), material, scene in zip(self._names, self._shapes, self._materials, self._scenes):
            _check_sizes(f"{self.path}: trajectory '{name}'", t, n, dim)
            _check_attributes(f"{self.path}: trajectory '{name}'", material, scene)
        if verify:
            for name in self._names:
                self.store.verify(name, finite=True)
        self._metadata = self.store.metadata

    @property
    def names(self) -> list[str]:
        return list(self._names)

    @property
    def metadata(self) -> dict[str, Any]:
        return dict(self._metadata)

    def num_frames(self, i: int) -> int:
        return self._shapes[i][0]

    def num_particles(self, i: int) -> int:
        return self._shapes[i][1]

    def dim(self, i: int) -> int:
        return self._shapes[i][2]

    def read_positions(self, i: int, frames: slice = slice(None)) -> np.ndarray:
        return self.store.read_positions(self._names[i], frames)

    def particle_type(self, i: int) -> np.ndarray:
        return self._types[i]

    def material(self, i: int) -> dict[str, Any]:
        return dict(self._materials[i])

    def scene(self, i: int) -> dict[str, Any]:
        return dict(self._scenes[i])

    def close(self) -> None:
        self.store.close()


def _as_source(source: TrajectorySource | str | os.PathLike[str]) -> TrajectorySource:
    if isinstance(source, TrajectorySource):
        return source
    path = Path(source)
    if path.suffix == ".npz":
        return MemorySource.from_npz(path)
    return HDF5Source(path)


# ----------------------------------------------------------------------------------------------- datasets


class _SplitDataset(Dataset):
    """Shared set-up: a source, a subset of its trajectories and their material feature vectors."""

    @classmethod
    def from_npz(
        cls, npz_path: str | os.PathLike[str], metadata: Mapping[str, Any] | str | os.PathLike[str] | None = None,
        **kwargs: Any,
    ) -> _SplitDataset:  # fmt: skip
        """The same dataset over a reference/plain ``.npz`` split, loaded into memory.

        ``allow_pickle``, ``material_feature`` and ``scene_defaults`` go to ``MemorySource.from_npz``; every other
        keyword to the dataset.
        """
        options = {k: kwargs.pop(k) for k in ("allow_pickle", "material_feature", "scene_defaults") if k in kwargs}
        return cls(MemorySource.from_npz(npz_path, metadata, **options), **kwargs)

    def __init__(
        self,
        source: TrajectorySource | str | os.PathLike[str],
        *,
        material_keys: Sequence[str] = (),
        material_normalization: Mapping[str, Sequence[float]] | None = None,
        trajectories: Sequence[int] | None = None,
    ) -> None:
        self.source = _as_source(source)
        n = len(self.source)
        self.trajectory_ids = list(range(n)) if trajectories is None else [int(i) for i in trajectories]
        bad = [i for i in self.trajectory_ids if not 0 <= i < n]
        if bad:
            raise IndexError(f"{self.source.description}: trajectory indices {bad} out of range (0..{n - 1})")
        if not self.trajectory_ids:
            raise ValueError(f"{self.source.description}: no trajectories selected")
        self.material_keys = tuple(material_keys)
        self.material_normalization = (
            None if material_normalization is None else {k: tuple(v) for k, v in material_normalization.items()}
        )
        names = self.source.names
        self.names = [names[i] for i in self.trajectory_ids]
        self._materials = []
        for i, name in zip(self.trajectory_ids, self.names):
            try:
                feat = material_features(self.source.material(i), self.material_keys, self.material_normalization)
            except ValueError as exc:
                raise ValueError(f"{self.source.description}: trajectory '{name}': {exc}") from exc
            self._materials.append(feat)

    @property
    def metadata(self) -> dict[str, Any]:
        return self.source.metadata

    def material_vector(self, k: int) -> np.ndarray:
        """The material feature vector of the k-th selected trajectory."""
        return self._materials[k]

    def check_particle_types(self, num_types: int) -> None:
        """Every particle type must have a row in the model's type embedding (0 .. num_types - 1); a foreign dataset
        with other type ids fails here, naming the trajectory, not as an IndexError inside the embedding."""
        for i, name in zip(self.trajectory_ids, self.names):
            types = np.asarray(self.source.particle_type(i))
            if types.size and (int(types.min()) < 0 or int(types.max()) >= int(num_types)):
                raise DatasetError(
                    f"{self.source.description}: trajectory '{name}' has particle types {sorted(set(types.tolist()))} "
                    f"but the model embeds types 0..{int(num_types) - 1} (model.net.num_particle_types={num_types})"
                )


class OneStepDataset(_SplitDataset):
    """One-step samples ``(trajectory, target frame t)`` of a split, within a window (see module docs).

    ``source`` is a split file path (``.h5`` via ``HDF5Source``; ``.npz`` via ``MemorySource``) or a
    ``TrajectorySource``; ``trajectories`` optionally selects trajectory indices of the split. Each item is
    a dict: ``position_seq`` float32 [N, 6, D] (frames t-6..t-1, particle-major as the reference GNS),
    ``target_position`` float32 [N, D] (frame t), ``particle_type`` int64 [N], ``material`` float32 [M],
    ``n_particles`` int, plus ``trajectory`` (index into ``names``) and ``frame`` (t). Only the 7 frames
    ``t-6 .. t`` are read per item.

    ``lead_in`` = k > 0 (push-forward training) adds ``lead_in`` float32 [N, k, D]: frames t-6-k .. t-7, from
    which the model is first rolled forward. Before frame 0 the column is at rest, held: frames before it repeat
    frame 0, so every target frame keeps its sample.
    """

    def __init__(
        self,
        source: TrajectorySource | str | os.PathLike[str],
        *,
        window_kind: str = "full",
        window_bound: float | None = None,
        material_keys: Sequence[str] = (),
        material_normalization: Mapping[str, Sequence[float]] | None = None,
        trajectories: Sequence[int] | None = None,
        lead_in: int = 0,
    ) -> None:
        check_window(window_kind, window_bound)
        if isinstance(lead_in, bool) or int(lead_in) != lead_in or lead_in < 0:
            raise ValueError(f"lead_in={lead_in!r} must be an integer >= 0 (frames before the input window)")
        self.lead_in = int(lead_in)
        super().__init__(
            source, material_keys=material_keys, material_normalization=material_normalization,
            trajectories=trajectories,
        )  # fmt: skip
        self.window_kind = window_kind
        self.window_bound = None if window_kind == "full" else float(window_bound)  # type: ignore[arg-type]
        starts, counts, full_counts = [], [], []
        for i, name in zip(self.trajectory_ids, self.names):
            num_frames = self.source.num_frames(i)
            try:
                frames = window_frames(self.source.scene(i), num_frames, None, window_kind, window_bound)
            except ValueError as exc:
                raise ValueError(f"{self.source.description}: trajectory '{name}': {exc}") from exc
            starts.append(frames.start)
            counts.append(len(frames))
            full_counts.append(max(0, num_frames - INPUT_SEQUENCE_LENGTH))
        self._starts = np.asarray(starts, dtype=np.int64)
        self._counts = np.asarray(counts, dtype=np.int64)
        self._full_counts = np.asarray(full_counts, dtype=np.int64)
        self._offsets = np.concatenate([[0], np.cumsum(self._counts)])
        if self._offsets[-1] == 0:
            raise ValueError(
                f"{self.source.description}: the window {self._window_text()} selects no sample in any of the "
                f"{len(self.names)} trajectories (a sample needs {INPUT_SEQUENCE_LENGTH} input frames before its "
                "target; raise window.bound or use window.kind=full)"
            )

    def _window_text(self) -> str:
        if self.window_kind == "full":
            return "full (t >= 6)"
        return f"early (t * frame_dt / tau_c <= {self.window_bound:g})"

    def __len__(self) -> int:
        return int(self._offsets[-1])

    @property
    def samples_per_trajectory(self) -> dict[str, int]:
        """Number of samples each selected trajectory contributes (in split order)."""
        return {name: int(c) for name, c in zip(self.names, self._counts)}

    def summary(self) -> str:
        """One line for the logs: sample counts of this window (and of the full window, for comparison)."""
        counts = self._counts
        empty = int(np.count_nonzero(counts == 0))
        text = (
            f"{self.source.description}: window {self._window_text()}: {len(self)} samples from "
            f"{len(self.names)} trajectories (per trajectory min {counts.min()}, mean {counts.mean():.1f}, "
            f"max {counts.max()}); full window would give {int(self._full_counts.sum())}"
        )
        if empty:
            text += f"; {empty} trajectories contribute no sample"
        return text

    def locate(self, index: int) -> tuple[int, int]:
        """``(k, t)``: the selected trajectory (index into ``names``) and target frame of sample ``index``."""
        n = len(self)
        if index < 0:
            index += n
        if not 0 <= index < n:
            raise IndexError(f"sample index {index} out of range (0..{n - 1})")
        k = int(np.searchsorted(self._offsets, index, side="right")) - 1
        return k, int(self._starts[k] + index - self._offsets[k])

    def __getitem__(self, index: int) -> dict[str, Any]:
        k, t = self.locate(int(index))
        i = self.trajectory_ids[k]
        first = t - INPUT_SEQUENCE_LENGTH - self.lead_in
        window = self.source.read_positions(i, slice(max(0, first), t + 1))
        window = np.asarray(window, dtype=np.float32)
        if first < 0:  # before frame 0 the column rests where frame 0 has it
            window = np.concatenate([np.repeat(window[:1], -first, axis=0), window])
        if window.shape[0] != INPUT_SEQUENCE_LENGTH + 1 + self.lead_in:
            raise DatasetError(
                f"{self.source.description}: trajectory '{self.names[k]}': read {window.shape[0]} frames for "
                f"target {t}, expected {INPUT_SEQUENCE_LENGTH + 1 + self.lead_in}"
            )
        lead = {}
        if self.lead_in:
            lead = {"lead_in": torch.from_numpy(np.ascontiguousarray(window[: self.lead_in].transpose(1, 0, 2)))}
            window = window[self.lead_in :]
        return lead | {
            "position_seq": torch.from_numpy(np.ascontiguousarray(window[:-1].transpose(1, 0, 2))),
            "target_position": torch.from_numpy(np.ascontiguousarray(window[-1])),
            "particle_type": torch.from_numpy(np.asarray(self.source.particle_type(i), dtype=np.int64)),
            "material": torch.from_numpy(self._materials[k].copy()),
            "n_particles": int(window.shape[1]),
            "trajectory": k,
            "frame": t,
        }


class TrajectoryDataset(_SplitDataset):
    """Whole trajectories of a split, for rollout validation and testing.

    Each item: ``positions`` float32 [T, N, D] (truncated to ``max_frames`` if given), ``particle_type``
    int64 [N], ``material`` float32 [M], ``name``, ``tau_c`` (s; NaN if the scene lacks H0/g),
    ``frame_dt`` (s), ``n_particles``.
    """

    def __init__(
        self,
        source: TrajectorySource | str | os.PathLike[str],
        *,
        material_keys: Sequence[str] = (),
        material_normalization: Mapping[str, Sequence[float]] | None = None,
        trajectories: Sequence[int] | None = None,
        max_frames: int | None = None,
    ) -> None:
        if max_frames is not None and int(max_frames) < INPUT_SEQUENCE_LENGTH + 1:
            raise ValueError(f"rollout max_frames={max_frames} must be >= {INPUT_SEQUENCE_LENGTH + 1} (or None)")
        super().__init__(
            source, material_keys=material_keys, material_normalization=material_normalization,
            trajectories=trajectories,
        )  # fmt: skip
        self.max_frames = None if max_frames is None else int(max_frames)

    def __len__(self) -> int:
        return len(self.trajectory_ids)

    def frame_counts(self) -> list[int]:
        """The frames each item holds (after ``max_frames``), without reading positions."""
        cap = self.max_frames if self.max_frames is not None else math.inf
        return [int(min(self.source.num_frames(i), cap)) for i in self.trajectory_ids]

    def __getitem__(self, index: int) -> dict[str, Any]:
        k = int(index)
        if k < 0:
            k += len(self)
        if not 0 <= k < len(self):
            raise IndexError(f"trajectory index {index} out of range (0..{len(self) - 1})")
        i = self.trajectory_ids[k]
        positions = np.asarray(self.source.read_positions(i, slice(0, self.max_frames)), dtype=np.float32)
        scene = self.source.scene(i)
        try:
            tc = tau_c(scene)
        except ValueError:
            tc = float("nan")
        return {
            "positions": torch.from_numpy(np.ascontiguousarray(positions)),
            "particle_type": torch.from_numpy(np.asarray(self.source.particle_type(i), dtype=np.int64)),
            "material": torch.from_numpy(self._materials[k].copy()),
            "name": self.names[k],
            "tau_c": tc,
            "frame_dt": float(scene.get("frame_dt", float("nan"))),
            "n_particles": int(positions.shape[1]),
        }


# ------------------------------------------------------------------------------------------------ collate


def collate_graphs(samples: list[dict[str, Any]]) -> dict[str, Any]:
    """Batch samples as one disjoint graph: particles concatenated, ``batch`` / ``ptr`` mark the graphs.

    Common outputs: ``particle_type`` int64 [sumN], ``batch`` int64 [sumN] (graph id of each particle),
    ``ptr`` int64 [B+1] (particle offsets), ``material`` float32 [B, M], ``n_particles`` int64 [B].
    One-step samples add ``position_seq`` [sumN, 6, D] and ``target_position`` [sumN, D] (plus
    ``trajectory`` / ``frame`` [B], and ``lead_in`` [sumN, k, D] when they have it).
    Trajectory samples add ``positions`` [T, sumN, D] concatenated along
    the particle axis: every trajectory is TRUNCATED to the shortest T in the batch (batch size 1 keeps all
    frames), and ``name`` (list), ``tau_c`` / ``frame_dt`` float64 [B], ``num_frames`` int64 [B] (before
    truncation).
    """
    if not samples:
        raise ValueError("collate_graphs: empty batch")
    one_step = "position_seq" in samples[0]
    if any(("position_seq" in s) != one_step for s in samples):
        raise ValueError("collate_graphs: a batch mixes one-step samples and trajectories")
    n = torch.tensor([int(s["n_particles"]) for s in samples], dtype=torch.int64)
    ptr = torch.zeros(len(samples) + 1, dtype=torch.int64)
    ptr[1:] = torch.cumsum(n, 0)
    out: dict[str, Any] = {
        "particle_type": torch.cat([s["particle_type"] for s in samples]),
        "batch": torch.repeat_interleave(torch.arange(len(samples), dtype=torch.int64), n),
        "ptr": ptr,
        "material": torch.stack([s["material"] for s in samples]),
        "n_particles": n,
    }
    if one_step:
        out["position_seq"] = torch.cat([s["position_seq"] for s in samples], dim=0)
        out["target_position"] = torch.cat([s["target_position"] for s in samples], dim=0)
        if "lead_in" in samples[0]:
            out["lead_in"] = torch.cat([s["lead_in"] for s in samples], dim=0)
        for key in ("trajectory", "frame"):
            if all(key in s for s in samples):
                out[key] = torch.tensor([int(s[key]) for s in samples], dtype=torch.int64)
    else:
        t_min = min(int(s["positions"].shape[0]) for s in samples)
        out["positions"] = torch.cat([s["positions"][:t_min] for s in samples], dim=1)
        out["num_frames"] = torch.tensor([int(s["positions"].shape[0]) for s in samples], dtype=torch.int64)
        out["name"] = [s["name"] for s in samples]
        for key in ("tau_c", "frame_dt"):
            out[key] = torch.tensor([float(s[key]) for s in samples], dtype=torch.float64)
    return out
