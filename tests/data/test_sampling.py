"""The training order: a function of (seed, epoch), continued exactly mid-epoch, split across ranks."""

import pytest
import torch

from matgns.data.sampling import EpochShuffleSampler, ResumableLoader, ShardSampler


def stream(sampler: EpochShuffleSampler, epochs: range) -> list[int]:
    out: list[int] = []
    for epoch in epochs:
        sampler.set_epoch(epoch)
        out += list(sampler)
    return out


@pytest.mark.parametrize("n, batch", [(10, 2), (11, 3), (7, 7), (5, 8)])
def test_a_resumed_sampler_continues_the_uninterrupted_stream_at_every_batch(n, batch):
    whole = stream(EpochShuffleSampler(n, batch_size=batch, seed=3), range(3))
    per_epoch = -(-n // batch)
    for done in range(3 * per_epoch):
        resumed = EpochShuffleSampler(n, batch_size=batch, seed=3, start_batch=done)
        first_epoch = done // per_epoch
        rest = stream(resumed, range(first_epoch, 3))
        assert rest == whole[len(whole) - len(rest) :]
        # the skipped part is exactly the batches already trained on (the last batch of an epoch may be short)
        skipped = first_epoch * n + (done % per_epoch) * batch
        assert len(whole) - len(rest) == skipped


def test_every_epoch_is_a_permutation_and_epochs_differ():
    sampler = EpochShuffleSampler(50, batch_size=4, seed=0)
    epochs = [sampler.epoch_indices(e) for e in range(3)]
    assert all(sorted(e) == list(range(50)) for e in epochs)
    assert epochs[0] != epochs[1] != epochs[2]
    assert EpochShuffleSampler(50, batch_size=4, seed=0).epoch_indices(1) == epochs[1]  # a function of (seed, epoch)
    assert EpochShuffleSampler(50, batch_size=4, seed=1).epoch_indices(1) != epochs[1]


@pytest.mark.parametrize("n, world", [(12, 2), (12, 3), (13, 2), (7, 4), (3, 4)])
def test_ranks_share_an_epoch_without_dropping_and_duplicate_only_the_padding(n, world):
    shards = [EpochShuffleSampler(n, batch_size=2, seed=5, rank=r, world_size=world).epoch_indices(0)
              for r in range(world)]  # fmt: skip
    assert len({len(s) for s in shards}) == 1  # every rank runs the same number of steps
    seen = [i for s in shards for i in s]
    assert set(seen) == set(range(n))  # nothing dropped
    assert len(seen) - n == (-n) % world  # duplicated: only the padding to a multiple of world_size
    if n % world == 0:
        assert sorted(seen) == list(range(n))


def test_two_ranks_batch_b_see_the_samples_of_one_process_batch_2b():
    single = EpochShuffleSampler(12, batch_size=4, seed=2).epoch_indices(0)
    ranks = [EpochShuffleSampler(12, batch_size=2, seed=2, rank=r, world_size=2).epoch_indices(0) for r in range(2)]
    for k in range(3):
        assert sorted(single[4 * k : 4 * k + 4]) == sorted(ranks[0][2 * k : 2 * k + 2] + ranks[1][2 * k : 2 * k + 2])


def test_validation_shards_cover_every_trajectory_once():
    shards = [list(ShardSampler(7, rank=r, world_size=3)) for r in range(3)]
    assert sorted(i for s in shards for i in s) == list(range(7))
    assert [list(ShardSampler(1, rank=r, world_size=2)) for r in range(2)] == [[0], [0]]  # no rank left idle


BAD = [({"num_samples": 0}, "num_samples=0"), ({"batch_size": 0}, "batch_size=0"),
       ({"rank": 2, "world_size": 2}, "rank=2"), ({"start_batch": -1}, "start_batch=-1")]


@pytest.mark.parametrize("kwargs, key", BAD)
def test_bad_sampler_arguments_are_named(kwargs, key):
    args = {"num_samples": 4, "batch_size": 2} | kwargs
    n = args.pop("num_samples")
    with pytest.raises(ValueError, match=key):
        EpochShuffleSampler(n, **args)


def test_training_noise_depends_on_the_sample_and_step_not_on_the_batch():
    from matgns.lit import GNSModule

    meta = {"dim": 2, "bounds": [[0.0, 1.0], [0.0, 1.0]], "vel_mean": [0.0, 0.0], "vel_std": [1e-3, 1e-3],
            "acc_mean": [0.0, 0.0], "acc_std": [1e-4, 1e-4], "dt": 1e-3}  # fmt: skip
    module = GNSModule(model={"latent_dim": 8, "num_message_passing": 1, "connectivity_radius": 0.1, "dim": 2},
                       metadata=meta, seed=7)  # fmt: skip

    def sample(sizes, trajectories, frames):
        ptr = torch.tensor([0, *torch.tensor(sizes).cumsum(0).tolist()])
        return {"position_seq": torch.rand(int(ptr[-1]), 6, 2), "particle_type": torch.full((int(ptr[-1]),), 6),
                "ptr": ptr, "trajectory": torch.tensor(trajectories), "frame": torch.tensor(frames)}  # fmt: skip

    pair = module.sample_noise(sample([5, 3], [0, 4], [10, 20]), step=9)
    alone = module.sample_noise(sample([3], [4], [20]), step=9)
    assert torch.equal(pair[5:], alone)  # same sample, same step: same noise, whatever else is in the batch
    assert not torch.equal(module.sample_noise(sample([3], [4], [20]), step=10), alone)
    assert pair.abs().sum() > 0 and torch.equal(pair[:, 0], torch.zeros_like(pair[:, 0]))  # first frame clean


def test_a_resume_with_another_sample_order_is_reported(caplog):
    loader = ResumableLoader(list(range(8)), batch_size=2, sampler=EpochShuffleSampler(8, batch_size=2, seed=1))
    state = loader.state_dict()
    assert state == {"seed": 1, "batch_size": 2, "world_size": 1, "num_samples": 8}
    loader.load_state_dict(state)
    assert not caplog.records
    loader.load_state_dict(state | {"batch_size": 4})
    assert "batch_size" in caplog.text and "different sample order" in caplog.text
