"""The interquartile mean and its stratified bootstrap interval."""

from __future__ import annotations

import numpy as np
import pytest

from hgrl import stats
from hgrl.stats import iqm_interval


def test_iqm_is_the_mean_of_the_middle_half():
    scores = np.array([[8.0, 1.0, 3.0, 100.0], [2.0, 7.0, 5.0, 6.0]])  # 8 values: 1 2 3 5 6 7 8 100
    iqm, lo, hi = iqm_interval(scores)
    assert iqm == pytest.approx(np.mean([3.0, 5.0, 6.0, 7.0]))  # 2 cut from each end; 100 does not count
    assert lo <= iqm <= hi


@pytest.mark.parametrize("rows", [(), (7,), (2000,), (3, 5)])  # a cell's scores, a bootstrap's replicates
def test_the_iqm_is_scipys_trim_mean_bit_for_bit(rows):
    """`_iqm` computes what rliable's `scipy.stats.trim_mean(x, 0.25, axis=-1)` does without
    importing scipy.stats: the same bits for every length (every cut point and remainder), so
    the rows, tables and intervals written before it are the ones it writes."""
    from scipy.stats import trim_mean

    rng = np.random.default_rng(0)
    for n in range(1, 41):
        x = rng.normal(60.0, 15.0, size=(*rows, n))
        ours, theirs = stats._iqm(x), trim_mean(x, 0.25, axis=-1)
        assert np.shape(ours) == np.shape(theirs) and np.asarray(ours).tobytes() == np.asarray(theirs).tobytes(), n


def test_the_bootstrap_resamples_runs_within_each_evaluation_seed():
    # three identical runs: resampling runs per seed never changes the matrix, so the interval
    # is the point; resampling the seeds would spread it
    seeds = np.array([10.0, 20.0, 30.0, 40.0, 50.0])
    same_runs = np.tile(seeds, (3, 1))
    assert iqm_interval(same_runs) == pytest.approx((30.0, 30.0, 30.0))
    # one run (a rule): the seeds are resampled instead
    _, lo, hi = iqm_interval(seeds[None, :])
    assert lo < 30.0 < hi
    # runs that differ: the interval covers their spread
    runs = np.stack([seeds, seeds + 10.0, seeds + 20.0])
    iqm, lo, hi = iqm_interval(runs)
    assert iqm == pytest.approx(40.0) and lo < iqm < hi and hi - lo <= 20.0 + 1e-9


def _iqm_by_hand(values: np.ndarray) -> float:
    """The mean of the middle half: a quarter of the values (rounded down) cut from each end."""
    x = np.sort(values.reshape(-1))
    cut = len(x) // 4
    return float(x[cut : len(x) - cut].mean())


def _interval_by_hand(scores: np.ndarray, seed: int, samples: int) -> tuple[float, float]:
    """The stratified bootstrap as `iqm_interval` documents it, written out: per replicate, each
    column (evaluation seed) redrawn over the runs with replacement (one run: the columns redrawn
    instead), the replicate's IQM; the interval the 2.5 and 97.5 percentiles of the replicates."""
    rng = np.random.default_rng(seed)
    runs, tasks = scores.shape
    if runs >= 2:
        picks = rng.integers(runs, size=(samples, runs, tasks))
        replicates = [_iqm_by_hand(scores[p, np.arange(tasks)]) for p in picks]
    else:
        replicates = [_iqm_by_hand(scores[0, p]) for p in rng.integers(tasks, size=(samples, tasks))]
    lo, hi = np.percentile(replicates, [2.5, 97.5])
    return float(lo), float(hi)


@pytest.mark.parametrize("shape", [(3, 4), (1, 8)])
def test_the_interval_is_the_seeded_stratified_bootstrap_of_the_iqm(shape, monkeypatch):
    """12 (or 8) values, so that the IQM cuts 3 (2) from each end, where a 20 % trim would cut 2
    (1): the IQM and the interval are those computed by hand with the bootstrap's seed; the same
    scores give the same interval every time, and another seed another interval."""
    scores = np.random.default_rng(3).normal(50.0, 10.0, size=shape)
    iqm, lo, hi = stats.iqm_interval(scores, samples=500)
    assert iqm == pytest.approx(_iqm_by_hand(scores))
    assert (lo, hi) == pytest.approx(_interval_by_hand(scores, stats.BOOTSTRAP_SEED, 500))
    assert lo < iqm < hi
    assert stats.iqm_interval(scores, samples=500) == (iqm, lo, hi)
    monkeypatch.setattr(stats, "BOOTSTRAP_SEED", stats.BOOTSTRAP_SEED + 1)
    other = stats.iqm_interval(scores, samples=500)
    assert other[0] == iqm and other[1:] != (lo, hi)
    assert other[1:] == pytest.approx(_interval_by_hand(scores, stats.BOOTSTRAP_SEED, 500))


def test_missing_entries_are_dropped():
    scores = np.array([[1.0, 2.0, np.nan], [3.0, 4.0, 5.0]])
    iqm, lo, hi = iqm_interval(scores)
    assert iqm == pytest.approx(np.mean([2.0, 3.0, 4.0]))  # 5 values: 1 cut from each end
    assert lo <= iqm <= hi
    assert all(np.isnan(iqm_interval(np.full((2, 2), np.nan))))
