"""Cell statistics of per-episode rows: mean and 95 % confidence interval per metric."""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
import pandas as pd
from scipy import stats


def mean_ci95(values) -> tuple[float, float]:
    """Mean and half-width of the Student-t 95 % confidence interval (nan for one value)."""
    x = np.asarray(values, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) == 0:
        return math.nan, math.nan
    if len(x) == 1:
        return float(x[0]), math.nan
    return float(x.mean()), float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))


def cell_stats(rows: pd.DataFrame, keys: list[str], metrics: Iterable[str], sort: bool) -> pd.DataFrame:
    """One row per group of `keys`: the episode count, then `<metric>` (mean) and
    `<metric>_ci95` for every metric."""
    out = []
    for cell, group in rows.groupby(keys, sort=sort):
        rec = dict(zip(keys, cell if isinstance(cell, tuple) else (cell,), strict=True))
        rec["episodes"] = len(group)
        for m in metrics:
            rec[m], rec[f"{m}_ci95"] = mean_ci95(group[m])
        out.append(rec)
    return pd.DataFrame(out)
