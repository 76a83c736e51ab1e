"""Training-sample order that survives a kill and splits across processes.

The order is a pure function of ``(seed, epoch)``: epoch ``e`` is a permutation drawn from a generator seeded with
``seed`` and ``e``, and rank ``r`` of ``w`` processes takes every ``w``-th index of it starting at ``r``, as
``torch.utils.data.DistributedSampler`` does (padded with the permutation's first indices when ``w`` does not
divide the sample count, so every rank runs the same number of steps). Nothing about the order is stored: a
resumed run is told how many batches it already trained on (Lightning's restored ``global_step``) and skips that
many in the epoch they fall in, so it sees exactly the batches the uninterrupted run would have seen.
"""

from __future__ import annotations

import logging
from collections.abc import Iterator
from typing import Any

import torch
from torch.utils.data import DataLoader, Sampler

__all__ = ["EpochShuffleSampler", "ResumableLoader", "ShardSampler"]

log = logging.getLogger(__name__)


def _check_rank(rank: int, world_size: int) -> None:
    if int(world_size) < 1 or not 0 <= int(rank) < int(world_size):
        raise ValueError(f"rank={rank}, world_size={world_size}: need world_size >= 1 and 0 <= rank < world_size")


class EpochShuffleSampler(Sampler[int]):
    """This rank's share of epoch ``epoch``'s permutation, starting ``start_batch`` batches into the run.

    ``start_batch`` counts batches of ``batch_size`` this rank already trained on since the start of the run (all
    epochs); only the first iteration skips them (the rest of that epoch), later epochs run whole.
    """

    def __init__(self, num_samples: int, *, batch_size: int, seed: int = 0, rank: int = 0, world_size: int = 1,
                 start_batch: int = 0) -> None:  # fmt: skip
        if int(num_samples) < 1:
            raise ValueError(f"num_samples={num_samples}: a training set needs at least one sample")
        if int(batch_size) < 1:
            raise ValueError(f"batch_size={batch_size} must be >= 1")
        if int(start_batch) < 0:
            raise ValueError(f"start_batch={start_batch} must be >= 0")
        _check_rank(rank, world_size)
        self.num_samples, self.batch_size, self.seed = int(num_samples), int(batch_size), int(seed)
        self.rank, self.world_size = int(rank), int(world_size)
        self.per_rank = -(-self.num_samples // self.world_size)  # ceil: padded share of every rank
        self.batches_per_epoch = -(-self.per_rank // self.batch_size)
        self.epoch, self._skip = divmod(int(start_batch), self.batches_per_epoch)
        self._skip *= self.batch_size

    def set_epoch(self, epoch: int) -> None:
        """Lightning calls this before each epoch; a resumed run's own epoch keeps its pending skip."""
        if int(epoch) != self.epoch:
            self.epoch, self._skip = int(epoch), 0

    def epoch_indices(self, epoch: int) -> list[int]:
        """Epoch ``epoch``'s indices for this rank, in order (no skip)."""
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + int(epoch))
        order = torch.randperm(self.num_samples, generator=generator).tolist()
        padding = self.per_rank * self.world_size - self.num_samples
        order += (order * (padding // self.num_samples + 1))[:padding]
        return order[self.rank :: self.world_size]

    def __iter__(self) -> Iterator[int]:
        indices = self.epoch_indices(self.epoch)[self._skip :]
        self._skip = 0
        return iter(indices)

    def __len__(self) -> int:
        """The whole epoch's share (Lightning counts an epoch's batches from it, resumed or not)."""
        return self.per_rank


class ShardSampler(Sampler[int]):
    """Indices ``rank, rank + world_size, ...`` in order: every rank validates its own trajectories once.

    With fewer samples than ranks every rank takes all of them (a rank without a batch would stall the others;
    the metrics' mean is unchanged when every rank adds the same values)."""

    def __init__(self, num_samples: int, *, rank: int = 0, world_size: int = 1) -> None:
        _check_rank(rank, world_size)
        step = int(world_size) if int(num_samples) >= int(world_size) else 1
        self.indices = list(range(int(rank) if step > 1 else 0, int(num_samples), step))

    def __iter__(self) -> Iterator[int]:
        return iter(self.indices)

    def __len__(self) -> int:
        return len(self.indices)


class ResumableLoader(DataLoader):
    """A DataLoader Lightning treats as resumable (it has ``state_dict`` / ``load_state_dict``).

    The position itself comes from the restored ``global_step`` (see the module docs); the state only records the
    order's parameters, so a resume that changes them (batch size, processes, seed) is reported: its samples then
    differ from the uninterrupted run's.
    """

    def order(self) -> dict[str, int]:
        sampler = self.sampler
        if not isinstance(sampler, EpochShuffleSampler):
            return {}
        return {"seed": sampler.seed, "batch_size": sampler.batch_size, "world_size": sampler.world_size,
                "num_samples": sampler.num_samples}  # fmt: skip

    def state_dict(self) -> dict[str, Any]:
        return self.order()

    def load_state_dict(self, state_dict: dict[str, Any]) -> None:
        now = self.order()
        changed = {k: (v, now[k]) for k, v in state_dict.items() if k in now and now[k] != v}
        if changed:
            log.warning("resuming with a different sample order than the checkpoint's (checkpoint -> now: %s): "
                        "the run continues, but not the uninterrupted run's sample sequence", changed)  # fmt: skip
