"""Lightning data module of the GNS: one-step training samples, whole trajectories for rollouts.

``dataset_dir`` holds ``metadata.json`` and the split files, either matgns HDF5 (``train.h5``,
``valid.h5``, ``test.h5``) or the reference format (``train.npz``, ...; detected by suffix, HDF5 first).
Training uses ``OneStepDataset`` over the train split within a window (``full`` or ``early``); validation
rolls out the ``valid`` split (the ``test`` split if there is no ``valid``: a warning says that model selection
then sees the test data, and ``val_split`` records it), testing the ``test`` split.
"""

from __future__ import annotations

import logging
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import lightning as L
import numpy as np
import torch
from torch.utils.data import DataLoader

from matgns.data.npz_format import load_metadata_json
from matgns.data.samples import (
    MATERIAL_FEATURES,
    HDF5Source,
    MemorySource,
    OneStepDataset,
    TrajectoryDataset,
    TrajectorySource,
    check_window,
    collate_graphs,
    fit_material_normalization,
    material_features,
)
from matgns.data.sampling import EpochShuffleSampler, ResumableLoader, ShardSampler
from matgns.data.selection import _as_material_ids, material_id, select_trajectories, vary_keys
from matgns.data.stats import REFERENCE_METADATA_KEYS, STATS_KEYS
from matgns.data.store import DatasetError

__all__ = ["GNSDataModule", "_as_material_ids", "material_id", "select_trajectories", "vary_keys"]

log = logging.getLogger(__name__)

SPLITS = ("train", "valid", "test")
FORMATS = {".h5": "hdf5", ".npz": "npz"}


def _default_num_workers() -> int:
    return min(2, os.cpu_count() or 1)


class GNSDataModule(L.LightningDataModule):
    """Train/val/test data of a GNS (see module docs).

    ``window_kind`` / ``window_bound``: one-step sample window (``bound`` in units of tau_c, for
    ``early``). ``material_keys``: material features fed to the model (``()``: none, pretraining);
    normalised with ``material_normalization`` if given (e.g. restored from a checkpoint), otherwise with
    mean/std fitted on the distinct values of the (selected) train trajectories. ``materials``: keep only
    these values of the varied material key(s) in every split (one material per fine-tuning run;
    ``None``: all). ``n_per_material``: keep only the first n train trajectories of each material
    (data-budget studies). ``rollout_max_frames``:
    truncate validation/test trajectories. ``allow_pickle`` / ``material_feature`` apply to ``.npz``.
    ``verify_checksums``: check every HDF5 trajectory's sha256 (and that it is finite) once at setup.
    """

    def __init__(
        self,
        dataset_dir: str | os.PathLike[str],
        *,
        batch_size: int = 2,
        rollout_batch_size: int = 1,
        num_workers: int | None = None,
        pin_memory: bool | None = None,
        window_kind: str = "full",
        window_bound: float | None = None,
        material_keys: Sequence[str] = (),
        material_normalization: Mapping[str, Sequence[float]] | None = None,
        materials: Any = None,
        n_per_material: int | None = None,
        rollout_max_frames: int | None = None,
        seed: int = 0,
        allow_pickle: bool = False,
        material_feature: str = "tan_phi",
        verify_checksums: bool = True,
        lead_in: int = 0,
    ) -> None:
        super().__init__()
        self.lead_in = int(lead_in)  # training samples' frames before the input window (push-forward training)
        self.dataset_dir = Path(dataset_dir)
        if int(batch_size) < 1 or int(rollout_batch_size) < 1:
            raise ValueError(f"batch_size={batch_size} and rollout_batch_size={rollout_batch_size} must be >= 1")
        self.batch_size = int(batch_size)
        self.rollout_batch_size = int(rollout_batch_size)
        self.num_workers = _default_num_workers() if num_workers is None else int(num_workers)
        if self.num_workers < 0:
            raise ValueError(f"num_workers={num_workers} must be >= 0")
        cuda = torch.cuda.is_available()
        self.pin_memory = cuda if pin_memory is None else bool(pin_memory) and cuda
        check_window(window_kind, window_bound)
        self.window_kind = window_kind
        self.window_bound = window_bound
        self.material_keys = tuple(material_keys)
        for key in self.material_keys:  # unknown names fail here, before any file is opened
            if key not in MATERIAL_FEATURES:
                raise ValueError(f"material key {key!r} is not supported; allowed: {', '.join(MATERIAL_FEATURES)}")
        self._given_normalization = None
        if material_normalization is not None:
            self._given_normalization = {k: (float(v[0]), float(v[1])) for k, v in material_normalization.items()}
        if n_per_material is not None and int(n_per_material) < 1:
            raise ValueError(f"n_per_material={n_per_material} must be >= 1 (or None for all trajectories)")
        self.n_per_material = None if n_per_material is None else int(n_per_material)
        self.materials = materials
        self.rollout_max_frames = rollout_max_frames
        self.seed = int(seed)
        self.allow_pickle = bool(allow_pickle)
        self.material_feature = material_feature
        self.verify_checksums = bool(verify_checksums)
        self.format, self.split_paths = self._find_splits()
        self._metadata = load_metadata_json(self.dataset_dir / "metadata.json", required=REFERENCE_METADATA_KEYS)
        self.material_normalization: dict[str, tuple[float, float]] | None = self._given_normalization
        self.train_dataset: OneStepDataset | None = None
        self.val_dataset: TrajectoryDataset | None = None
        self.test_dataset: TrajectoryDataset | None = None
        self.val_split: str | None = None  # the split validation rolls out: valid, else test (set up by ``setup``)

    # ------------------------------------------------------------------------------------------ files

    def _find_splits(self) -> tuple[str, dict[str, Path]]:
        folder = self.dataset_dir
        if not folder.is_dir():
            raise FileNotFoundError(f"dataset_dir {folder} does not exist or is not a folder")
        found = sorted(p.name for p in folder.iterdir())
        paths: dict[str, Path] = {}
        suffix = fmt = ""
        for suffix, fmt in FORMATS.items():  # noqa: B007 (the matching pair is used below)
            paths = {s: folder / f"{s}{suffix}" for s in SPLITS if (folder / f"{s}{suffix}").is_file()}
            if paths:
                break
        if not paths:
            raise FileNotFoundError(
                f"dataset_dir {folder} holds no split file (expected train/valid/test .h5 or .npz); "
                f"found: {found or 'nothing'}"
            )
        if "valid" not in paths and "test" not in paths:
            raise FileNotFoundError(
                f"dataset_dir {folder}: neither valid{suffix} nor test{suffix} (needed for rollouts); found: {found}"
            )
        if not (folder / "metadata.json").is_file():
            raise FileNotFoundError(f"dataset_dir {folder}: no metadata.json; found: {found}")
        return fmt, paths

    def _source(self, split: str) -> TrajectorySource:
        path = self.split_paths[split]
        if self.format == "npz":
            source: TrajectorySource = MemorySource.from_npz(
                path, self._metadata, allow_pickle=self.allow_pickle, material_feature=self.material_feature
            )
        else:
            source = HDF5Source(path, verify=self.verify_checksums)
        dim = int(self._metadata["dim"])
        for i, name in enumerate(source.names):
            if source.dim(i) != dim:
                raise DatasetError(
                    f"{path}: trajectory '{name}' has positions of dim {source.dim(i)} but "
                    f"{self.dataset_dir / 'metadata.json'} says dim={dim}"
                )
        return source

    # ------------------------------------------------------------------------------------- properties

    @property
    def metadata(self) -> dict[str, Any]:
        """The dataset's ``metadata.json`` (bounds, sequence_length, connectivity radius, dim, dt, stats)."""
        return dict(self._metadata)

    @property
    def normalization_stats(self) -> dict[str, torch.Tensor]:
        """``vel_mean``, ``vel_std``, ``acc_mean``, ``acc_std`` float32 [dim] (per-frame units)."""
        return {k: torch.tensor(self._metadata[k], dtype=torch.float32) for k in STATS_KEYS}

    @property
    def material_dim(self) -> int:
        return len(self.material_keys)

    # ------------------------------------------------------------------------------------------ setup

    def setup(self, stage: str | None = None) -> None:
        if "train" not in self.split_paths:  # evaluation-only datasets (e.g. data=pretrain_shapes) have none
            found = sorted(p.name for p in self.dataset_dir.iterdir())
            raise FileNotFoundError(f"dataset_dir {self.dataset_dir}: no train split to train on; found: {found}")
        if self.train_dataset is None:
            train = self._source("train")
            selected = self._select(train, "train", self.n_per_material)
            if self.material_normalization is None and self.material_keys:
                feats = []
                for i in selected:
                    try:
                        feats.append(material_features(train.material(i), self.material_keys, dtype=np.float64))
                    except ValueError as exc:
                        raise DatasetError(f"{train.description}: trajectory '{train.names[i]}': {exc}") from exc
                self.material_normalization = fit_material_normalization(
                    {k: [f[j] for f in feats] for j, k in enumerate(self.material_keys)}
                )
                log.info("material normalization fitted on train (distinct values): %s", self.material_normalization)
                single = [k for k, (_, std) in self.material_normalization.items() if std <= 1e-8]
                if single:
                    log.warning("material feature(s) %s take a single value in train: std floored at 1e-8, so any "
                                "other value normalises to a huge number", single)  # fmt: skip
            self.train_dataset = OneStepDataset(
                train, window_kind=self.window_kind, window_bound=self.window_bound, material_keys=self.material_keys,
                material_normalization=self.material_normalization, trajectories=selected, lead_in=self.lead_in,
            )  # fmt: skip
            if len(selected) < len(train):
                log.info("material=%s, n_per_material=%s: %d of %d train trajectories kept", self.materials,
                         self.n_per_material, len(selected), len(train))  # fmt: skip
            log.info("train %s", self.train_dataset.summary())
        if self.val_dataset is None:
            split = "valid" if "valid" in self.split_paths else "test"
            if split == "test":
                log.warning("%s has no valid split: validation rolls out the TEST split, so model selection (the best "
                            "checkpoint, early stopping, the optimized metric) sees the test data and its test "
                            "metrics are not held out; generate a valid split to keep them apart",
                            self.dataset_dir)  # fmt: skip
            self.val_split = split
            self.val_dataset = self.trajectory_dataset(split)
            log.info("val: %d trajectories from %s", len(self.val_dataset), self.split_paths[split])
        if self.test_dataset is None and stage in (None, "test", "predict"):
            split = "test" if "test" in self.split_paths else "valid"
            self.test_dataset = self.trajectory_dataset(split)
            log.info("test: %d trajectories from %s", len(self.test_dataset), self.split_paths[split])

    def _select(self, source: TrajectorySource, split: str, n_per_material: int | None = None) -> list[int]:
        return select_trajectories(source, self._metadata.get("vary"), self.materials, n_per_material, split)

    def trajectory_dataset(self, split: str, n_per_material: int | None = None) -> TrajectoryDataset:
        """Whole trajectories of ``split`` (only the selected ``materials``; the first ``n_per_material`` of each),
        for rollouts; call after the material normalization is known (``setup``, or given to the constructor)."""
        if split not in self.split_paths:
            raise ValueError(f"split={split!r} not in {self.dataset_dir}; available: {sorted(self.split_paths)}")
        source = self._source(split)
        ids = self._select(source, split, n_per_material)
        return TrajectoryDataset(source, material_keys=self.material_keys, trajectories=ids,
                                 material_normalization=self.material_normalization,
                                 max_frames=self.rollout_max_frames)  # fmt: skip

    # ------------------------------------------------------------------------------------ dataloaders

    def _placement(self) -> tuple[int, int, int]:
        """(rank, world size, batches this rank already trained on): from the attached trainer, else a fresh
        single process. A resumed fit restores ``global_step`` before it asks for the train loader."""
        trainer = getattr(self, "trainer", None)
        if trainer is None:
            return 0, 1, 0
        done = int(trainer.global_step) * int(getattr(trainer, "accumulate_grad_batches", 1) or 1)
        return int(trainer.global_rank), int(trainer.world_size), done

    def _loader(self, dataset: Any, batch_size: int, shuffle: bool) -> DataLoader:
        """Our samplers, not Lightning's: the train order is a function of (seed, epoch) that a resumed run
        continues mid-epoch, each rank takes its own share (trainer configs set use_distributed_sampler=false)."""
        rank, world, done = self._placement()
        if shuffle:
            sampler: Any = EpochShuffleSampler(len(dataset), batch_size=batch_size, seed=self.seed, rank=rank,
                                               world_size=world, start_batch=done)  # fmt: skip
        else:
            sampler = ShardSampler(len(dataset), rank=rank, world_size=world)
        return ResumableLoader(
            dataset, batch_size=batch_size, sampler=sampler, collate_fn=collate_graphs,
            num_workers=self.num_workers, pin_memory=self.pin_memory,
            persistent_workers=self.num_workers > 0,
        )  # fmt: skip

    def _need(self, dataset: Any, what: str) -> Any:
        if dataset is None:
            raise RuntimeError(f"GNSDataModule.{what}: call setup() first")
        return dataset

    def train_dataloader(self) -> DataLoader:
        return self._loader(self._need(self.train_dataset, "train_dataloader"), self.batch_size, shuffle=True)

    def val_dataloader(self) -> DataLoader:
        dataset = self._need(self.val_dataset, "val_dataloader")
        self._report_truncation(dataset, "validation")
        return self._loader(dataset, self.rollout_batch_size, shuffle=False)

    def test_dataloader(self) -> DataLoader:
        dataset = self._need(self.test_dataset, "test_dataloader")
        self._report_truncation(dataset, "test")
        return self._loader(dataset, self.rollout_batch_size, shuffle=False)

    def _report_truncation(self, dataset: TrajectoryDataset, what: str) -> None:
        """A batch of trajectories is cut to its shortest (``collate_graphs``): say so when lengths differ."""
        counts = dataset.frame_counts()
        if self.rollout_batch_size > 1 and len(set(counts)) > 1:
            log.warning("%s trajectories have %d to %d frames and loader.rollout_batch_size=%d: each batch of them is "
                        "cut to its shortest, so longer ones are rolled out and scored on fewer frames; "
                        "loader.rollout_batch_size=1 keeps every frame", what, min(counts), max(counts),
                        self.rollout_batch_size)  # fmt: skip

    def state_dict(self) -> dict[str, Any]:
        """Stored in Lightning checkpoints: the material normalization and the data set-up."""
        return {
            "material_keys": list(self.material_keys),
            "material_normalization": self.material_normalization,
            "window_kind": self.window_kind,
            "window_bound": self.window_bound,
            "n_per_material": self.n_per_material,
            "materials": self.materials,
        }

    def load_state_dict(self, state_dict: dict[str, Any]) -> None:
        """Resuming: Lightning calls this after ``setup``. A stored material normalization that differs from this
        data module's is refused: the rest of the run would feed the model other material inputs than it was
        trained on (pass the checkpoint's as ``material_normalization=`` to resume with it)."""
        norm = state_dict.get("material_normalization")
        if norm is None:
            return
        stored = {k: tuple(float(x) for x in v) for k, v in norm.items()}
        if self.material_normalization is None:
            self.material_normalization = stored
        elif not _same_normalization(stored, self.material_normalization):
            was = {k: state_dict.get(k) for k in ("material_keys", "materials", "n_per_material")}
            now = {"material_keys": list(self.material_keys), "materials": self.materials,
                   "n_per_material": self.n_per_material}  # fmt: skip
            raise ValueError(
                f"the checkpoint being resumed normalised the material as {stored}, this run's data gives "
                f"{self.material_normalization} (its selection {was}, this run's {now}): resuming would change "
                f"what the model's material input means mid-run. Resume with the data selection it was trained on "
                f"(data, material=, data.n_per_material), or start a new run in another hydra.run.dir, from its "
                f"weights if you like (model.pretrained=<that checkpoint>); in code, GNSDataModule("
                f"material_normalization=<the checkpoint's>) resumes with the checkpoint's normalization"
            )


def _same_normalization(a: Mapping[str, Sequence[float]], b: Mapping[str, Sequence[float]]) -> bool:
    """The same keys and (mean, std) pairs, up to float rounding."""
    if set(a) != set(b):
        return False
    pairs = [(x, y) for k in a for x, y in zip(a[k], b[k], strict=True)]
    return all(math.isclose(float(x), float(y), rel_tol=1e-9, abs_tol=1e-12) for x, y in pairs)
