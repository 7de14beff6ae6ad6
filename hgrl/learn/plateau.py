"""When a training run has converged: the plateau test over the last window of its log rows,
one rule per kind of learner (pure functions of the rows, no torch).

After `train.min_updates` updates, over the last `train.plateau_window` updates (their log
rows), a run has plateaued when

- its return is no longer rising: the ordinary least-squares slope of `charts/mean_reward`
  against the update has a 95 % t-interval whose lower bound is <= 0 (training episodes draw
  their demand level, so the curve is noisy: a slope test, not two window means that compare
  equal because both are noisy), and
- its policy has settled, by the learner's rule (`Learner.plateau_kind`):
  - `policy` (PPO, policy gradient): the entropy is no longer falling: the upper bound of the
    95 % interval of the slope of `losses/entropy` is >= 0, or the fitted line changes by at
    most `train.plateau_entropy_tol` nats over the window;
  - `value` (DQN): epsilon is at its floor in every update of the window; the TD loss neither
    falls nor rises significantly (its slope's interval contains 0, or the fitted line changes
    by at most `train.plateau_loss_tol` of its mean); and the greedy actions no longer change:
    the window's mean of `losses/greedy_change` (the share of an update's observations whose
    argmax action the update changed) is at most `train.plateau_action_tol`.

A value that is not finite in the window (an update in which no agent acted) fails the test.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy import stats

from hgrl.config import TrainConfig

POLICY = "policy"
VALUE = "value"
RULES = (POLICY, VALUE)
FLAG = "plateau"  # the log row's 0/1 column
# The log columns a rule adds beside the flag (nan until the window is full), for a reader of the
# log to see why a run has or has not plateaued.
COLUMNS = {
    POLICY: ("plateau/return_slope_lo", "plateau/entropy_slope_hi", "plateau/entropy_change"),
    VALUE: ("plateau/return_slope_lo", "plateau/td_loss_change", "plateau/greedy_change"),
}
EPSILON_ATOL = 1e-12  # epsilon "at its floor": equal to it up to float rounding


@dataclass(frozen=True)
class Trend:
    """The OLS line of a series against its index: slope, its 95 % t-interval, and the fitted
    change over the series (slope x (n - 1))."""

    slope: float
    lo: float
    hi: float
    change: float


def trend(values) -> Trend:
    """The least-squares slope of `values` against 0, 1, ..., n - 1 with its two-sided 95 %
    t-interval (n - 2 degrees of freedom); n >= 3 finite values."""
    y = np.asarray(values, dtype=float)
    n = len(y)
    if n < 3 or not np.isfinite(y).all():
        raise ValueError(f"a trend needs at least 3 finite values, got {list(y)}")
    x = np.arange(n, dtype=float) - (n - 1) / 2.0
    sxx = float(x @ x)
    slope = float(x @ (y - y.mean())) / sxx
    residual = y - y.mean() - slope * x
    se = math.sqrt(float(residual @ residual) / (n - 2) / sxx)
    half = float(stats.t.ppf(0.975, n - 2)) * se
    return Trend(slope, slope - half, slope + half, slope * (n - 1))


def _window(rows: list[dict], key: str, w: int) -> np.ndarray | None:
    """The last `w` values of `key`, or None when a row lacks it or one is not finite."""
    if any(key not in r for r in rows[-w:]):
        return None
    values = np.array([r[key] for r in rows[-w:]], dtype=float)
    return values if np.isfinite(values).all() else None


def assess(rows: list[dict], cfg: TrainConfig, kind: str, epsilon_floor: float = 0.0) -> dict[str, float]:
    """The plateau columns of the last row of `rows` (the run's log so far): its flag (0/1) and
    the rule's figures over the window (nan until the window is full)."""
    if kind not in RULES:
        raise ValueError(f"unknown plateau rule {kind!r} (one of {', '.join(RULES)})")
    w = cfg.plateau_window
    out = dict.fromkeys(COLUMNS[kind], math.nan)
    settled = False
    if len(rows) >= w:
        returns = _window(rows, "charts/mean_reward", w)
        rising = True
        if returns is not None:
            t = trend(returns)
            out["plateau/return_slope_lo"] = t.lo
            rising = t.lo > 0
        if kind == POLICY:
            settled = _policy_settled(rows, cfg, out)
        else:
            settled = _value_settled(rows, cfg, epsilon_floor, out)
        settled = settled and not rising
    return {FLAG: int(settled and len(rows) >= cfg.min_updates), **out}


def _policy_settled(rows: list[dict], cfg: TrainConfig, out: dict[str, float]) -> bool:
    entropy = _window(rows, "losses/entropy", cfg.plateau_window)
    if entropy is None:
        return False
    t = trend(entropy)
    out["plateau/entropy_slope_hi"], out["plateau/entropy_change"] = t.hi, t.change
    return t.hi >= 0 or abs(t.change) <= cfg.plateau_entropy_tol


def _value_settled(rows: list[dict], cfg: TrainConfig, epsilon_floor: float, out: dict[str, float]) -> bool:
    w = cfg.plateau_window
    epsilon, loss, changed = (_window(rows, k, w) for k in ("charts/epsilon", "losses/td_loss", "losses/greedy_change"))
    if changed is not None:
        out["plateau/greedy_change"] = float(changed.mean())
    loss_flat = False
    if loss is not None:
        t = trend(loss)
        scale = abs(float(loss.mean()))
        out["plateau/td_loss_change"] = abs(t.change) / scale if scale > 0 else math.nan
        loss_flat = t.lo <= 0 <= t.hi or abs(t.change) <= cfg.plateau_loss_tol * scale
    at_floor = epsilon is not None and bool((epsilon <= epsilon_floor + EPSILON_ATOL).all())
    actions_settled = changed is not None and float(changed.mean()) <= cfg.plateau_action_tol
    return at_floor and loss_flat and actions_settled


def first_plateau(rows) -> int | None:
    """The update at which the plateau test first held in a log (its rows, or a DataFrame's
    records), None if it never did."""
    for r in rows:
        if int(r.get(FLAG, 0)):
            return int(r["iteration"])
    return None
