"""The interquartile mean and its stratified bootstrap interval."""

from __future__ import annotations

import numpy as np
import pytest

from hgrl.stats import iqm_interval


def test_iqm_is_the_mean_of_the_middle_half():
    scores = np.array([[8.0, 1.0, 3.0, 100.0], [2.0, 7.0, 5.0, 6.0]])  # 8 values: 1 2 3 5 6 7 8 100
    iqm, lo, hi = iqm_interval(scores)
    assert iqm == pytest.approx(np.mean([3.0, 5.0, 6.0, 7.0]))  # 2 cut from each end; 100 does not count
    assert lo <= iqm <= hi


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


def test_the_interval_is_a_pure_function_of_the_scores():
    scores = np.random.default_rng(3).normal(size=(3, 5))
    assert iqm_interval(scores) == iqm_interval(scores.copy())


def test_missing_entries_are_dropped():
    scores = np.array([[1.0, 2.0, np.nan], [3.0, 4.0, 5.0]])
    iqm, lo, hi = iqm_interval(scores)
    assert iqm == pytest.approx(np.mean([2.0, 3.0, 4.0]))  # 5 values: 1 cut from each end
    assert lo <= iqm <= hi
    assert all(np.isnan(iqm_interval(np.full((2, 2), np.nan))))
