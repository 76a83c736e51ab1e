"""matgns.stats: the bootstrap intervals cover what they should, paired ratios pair, and the gate stays shut
when adaptation does not help beyond the seed spread."""

from __future__ import annotations

import numpy as np
import pytest

from matgns.stats import MIN_SEEDS, bootstrap_median, gate, paired_ratio


def _coverage(shape: tuple[int, int], replications: int = 300) -> float:
    rng = np.random.default_rng(1)
    hits = 0
    for k in range(replications):
        _, low, high = bootstrap_median(rng.lognormal(0.0, 0.5, size=shape), resamples=800, seed=k)
        hits += low <= 1.0 <= high  # the log-normal's median
    return hits / replications


def test_bootstrap_interval_covers_the_true_median_at_about_its_level():
    # One seed of 15 columns: the percentile bootstrap of a median covers at about its 95 % (measured here: 0.92).
    assert 0.88 <= _coverage((1, 15)) <= 0.99


def test_two_stage_interval_is_conservative_when_seeds_do_not_matter():
    # 3 seeds x 15 columns of independent cells: resampling the seeds too can only widen the interval.
    assert _coverage((3, 15)) >= 0.95


def test_disagreeing_seeds_widen_the_interval():
    rng = np.random.default_rng(2)
    columns = rng.lognormal(0.0, 0.2, size=15)
    agree = np.stack([columns, columns, columns])
    disagree = np.stack([columns * 0.5, columns, columns * 2.0])
    _, lo_a, hi_a = bootstrap_median(agree)
    _, lo_d, hi_d = bootstrap_median(disagree)
    assert hi_d - lo_d > 2 * (hi_a - lo_a)


def test_bootstrap_is_deterministic_and_skips_nan():
    values = np.array([[1.0, 2.0, np.nan, 4.0], [2.0, 3.0, 5.0, np.nan]])
    assert bootstrap_median(values, seed=3) == bootstrap_median(values, seed=3)
    assert bootstrap_median(values)[0] == pytest.approx(np.nanmedian(values))
    assert all(np.isnan(bootstrap_median([np.nan, np.nan])))


def test_one_cell_gives_a_zero_width_interval():
    assert bootstrap_median([[2.5]]) == (2.5, 2.5, 2.5)


@pytest.mark.parametrize("bad, match", [({"level": 1.0}, "level=1.0"), ({"resamples": 0}, "resamples=0")])
def test_bad_settings_are_refused_by_name(bad, match):
    with pytest.raises(ValueError, match=match):
        bootstrap_median([1.0, 2.0], **bad)


def test_paired_ratio_pairs_columns_not_pools():
    # Columns differ 100x among themselves; the method is 0.8x the reference on every one of them. A paired
    # comparison sees 0.8 exactly; comparing pooled medians would be lost in the spread between columns.
    reference = np.geomspace(1e-4, 1e-2, 15)
    method = np.stack([0.8 * reference] * 3)
    c = paired_ratio(method, reference)
    assert (c.ratio, c.low, c.high) == pytest.approx((0.8, 0.8, 0.8))
    assert c.better and c.seeds == 3 and c.seeds_better == 3 and c.columns == 15


def test_paired_ratio_refuses_unpaired_shapes():
    with pytest.raises(ValueError, match="same test columns"):
        paired_ratio(np.ones((3, 15)), np.ones(14))
    with pytest.raises(ValueError, match="reference has 2 seeds"):
        paired_ratio(np.ones((3, 15)), np.ones((2, 15)))


def test_gate_shut_when_full_finetuning_equals_the_pretrained_model():
    # The case the issue names: at 20 deg fine-tuning all 10 blocks = the pretrained model (0.0012 vs 0.0012).
    rng = np.random.default_rng(4)
    pretrained = rng.lognormal(np.log(1.2e-3), 0.4, size=15)
    same = pretrained * rng.lognormal(0.0, 0.15, size=(3, 15))
    open_, why = gate(same, pretrained)
    assert not open_ and "does not help" in why


def test_gate_open_when_every_seed_helps_and_shut_with_too_few_seeds():
    rng = np.random.default_rng(5)
    pretrained = rng.lognormal(np.log(1.2e-3), 0.4, size=15)
    helps = pretrained * rng.lognormal(np.log(0.5), 0.1, size=(MIN_SEEDS, 15))
    assert gate(helps, pretrained)[0]
    open_, why = gate(helps[:1], pretrained)
    assert not open_ and "fewer than 3 seeds" in why


def test_gate_shut_when_one_seed_does_not_help():
    # Two seeds halve the error, one doubles it: the interval may sit below 1, but not every seed helps.
    pretrained = np.full(15, 1e-3)
    mixed = np.stack([0.5 * pretrained, 0.5 * pretrained, 2.0 * pretrained])
    c = paired_ratio(mixed, pretrained)
    assert c.seeds_better == 2 and not c.better
    assert not gate(mixed, pretrained)[0]
