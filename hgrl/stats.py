"""Cell statistics of per-episode rows: the interquartile mean (IQM) with a stratified bootstrap
95 % confidence interval over training runs, as the `rliable` package computes them
(Agarwal et al., 2021), and the Student-t interval of a plain mean."""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pandas as pd

BOOTSTRAP_SAMPLES = 2000
BOOTSTRAP_SEED = 0  # the intervals are a pure function of the rows
RUN = "train_seed"  # the column naming a cell's training run (absent or -1: one run, a rule)


def mean_ci95(values) -> tuple[float, float]:
    """Mean and half-width of the Student-t 95 % confidence interval (nan for one value)."""
    x = np.asarray(values, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) == 0:
        return math.nan, math.nan
    if len(x) == 1:
        return float(x[0]), math.nan
    from scipy import stats  # noqa: PLC0415  (start-up cost, 1.5 s: an evaluation stage only writes rows)

    return float(x.mean()), float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))


def _iqm(samples: np.ndarray) -> np.ndarray:
    """Interquartile mean along the last axis: the mean of the middle half, 25 % cut from each
    end, as rliable takes it with `scipy.stats.trim_mean(samples, 0.25, axis=-1)`. Computed as
    trim_mean computes it (a partition at the two cut points, then the mean of what lies between),
    without importing scipy.stats, 1.5 s of every evaluation stage's start-up; tests/test_stats.py
    holds it to trim_mean bit for bit."""
    x = np.asarray(samples, dtype=float)
    n = x.shape[-1]
    low = int(0.25 * n)
    kept = np.partition(x, (low, n - low - 1), axis=-1)[..., low : n - low]
    return np.mean(kept, axis=-1)


def iqm(scores) -> float:
    """The IQM of all non-NaN scores (nan if none)."""
    x = np.asarray(scores, dtype=float).reshape(-1)
    x = x[~np.isnan(x)]
    return float(_iqm(x)) if x.size else math.nan


def iqm_interval(scores: np.ndarray, samples: int = BOOTSTRAP_SAMPLES) -> tuple[float, float, float]:
    """IQM of a (runs, tasks) score matrix and its 95 % percentile bootstrap interval.

    With two or more runs the bootstrap is stratified as rliable's: each task's column is
    resampled over the runs, so the interval reflects the spread of training runs (the tasks
    here are the evaluation seeds, the same scenarios for every run). With one run (a rule, or
    one trained model) the tasks themselves are resampled. NaN entries are dropped (an
    incomplete matrix is flattened and its values resampled).
    """
    x = np.asarray(scores, dtype=float)
    if x.ndim == 1:
        x = x[None, :]
    rng = np.random.default_rng(BOOTSTRAP_SEED)
    if np.isnan(x).any():
        flat = x[~np.isnan(x)]
        if flat.size == 0:
            return math.nan, math.nan, math.nan
        boot = flat[rng.integers(flat.size, size=(samples, flat.size))]
        lo, hi = np.percentile(_iqm(boot), [2.5, 97.5])
        return iqm(flat), float(lo), float(hi)
    runs, tasks = x.shape
    if runs >= 2:
        boot = x[rng.integers(runs, size=(samples, runs, tasks)), np.arange(tasks)]
    else:
        boot = x[:, rng.integers(tasks, size=(samples, tasks))].transpose(1, 0, 2)
    lo, hi = np.percentile(_iqm(boot.reshape(samples, -1)), [2.5, 97.5])
    return iqm(x), float(lo), float(hi)


def runs(rows: pd.DataFrame) -> pd.Series:
    """Each row's training run: its `train_seed`, or -1 for a rule (which has none)."""
    return rows[RUN].fillna(-1) if RUN in rows else pd.Series(-1, index=rows.index)


def score_frame(group: pd.DataFrame, metric: str) -> pd.DataFrame:
    """A cell's runs x evaluation seeds table of one metric; NaN where a run lacks a seed."""
    return group.assign(_run=runs(group)).pivot_table(index="_run", columns="seed", values=metric, aggfunc="mean")


def score_matrix(group: pd.DataFrame, metric: str) -> np.ndarray:
    return score_frame(group, metric).to_numpy()


def cell_stats(rows: pd.DataFrame, keys: list[str], metrics: Iterable[str], sort: bool) -> pd.DataFrame:
    """One row per group of `keys`: the episode and run counts, then per metric `<metric>`
    (IQM over runs x evaluation seeds) and `<metric>_lo`, `<metric>_hi` (its 95 % interval)."""
    out = []
    for cell, group in rows.groupby(keys, sort=sort):
        rec = dict(zip(keys, cell if isinstance(cell, tuple) else (cell,), strict=True))
        rec["episodes"] = len(group)
        rec["runs"] = int(runs(group).nunique())
        for m in metrics:
            rec[m], rec[f"{m}_lo"], rec[f"{m}_hi"] = iqm_interval(score_matrix(group, m))
        out.append(rec)
    return pd.DataFrame(out)
