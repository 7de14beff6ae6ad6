"""When a training run has converged: the plateau test over its log rows, one rule per kind of
learner (pure functions of the rows, no torch).

After `train.min_updates` updates, a run has plateaued when all three hold:

- **its return is no longer rising**: over the last third of the run so far (at least
  `train.plateau_window` updates), the 95 % t-interval of the return's fitted change (the
  least-squares slope of `charts/mean_reward` against the update, times the span's length - 1)
  does not lie above 0. Training episodes draw their demand level, and the return follows it, so
  where the drawn demand (`train/demand_vph`) varies in the span the line is fitted with it as a
  covariate: a span of heavy draws is not read as a trend. This is the test a finished run is
  held to (`bench convergence`), so a run stopped at its plateau never ends still rising;
- **its policy has left its start** (a run that never moved is not converged, however flat it
  is):
  - `policy` (PPO, policy gradient): the window's mean entropy is at least
    `train.plateau_min_entropy_drop` nats below the first window's (`hgrl_planner`, judged from
    its PPO updates, starts from the imitated policy);
  - `value` (DQN, which has no entropy): the greedy action changed, against the initial
    network, on at least `train.plateau_min_moved` of a fixed probe set of states (the
    observations of the run's first update; `losses/greedy_moved`);
- **its greedy policy has settled**: over the last `train.plateau_window` updates, the mean of
  `losses/greedy_change` (the share of an update's decisions whose argmax action the update
  changed) is at most `train.plateau_policy_action_tol` (`policy`) or `train.plateau_action_tol`
  (`value`: a DQN flips near-tie states more). Evaluation plays the greedy policy, so this is
  the policy a table reports. A PPO entropy that is still falling is not a reason to go on: the
  cap study (pipeline/cap-study, docs/method.md) showed HGRL's greedy travel time flat from
  update 10-20 while its entropy fell for 150 updates more. `value` (DQN) adds: epsilon at its
  floor in every update of the window, and the TD loss neither falling nor rising significantly
  (its slope's interval contains 0, or the fitted line changes by at most `train.plateau_loss_tol`
  of its mean).

A value that is not finite in the span (an update in which no agent acted) fails the test. A
run that never moves trains to its cap, and its log's `plateau/moved` column stays 0 (`bench
convergence` says "never moved").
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
MOVED = "plateau/moved"  # 0/1: the policy has left its start (by the window just judged)
# The log columns a rule adds beside the flag (nan until the window is full), for a reader of the
# log to see why a run has or has not plateaued.
RETURN_COLUMNS = ("plateau/return_change_lo", "plateau/return_change_hi", "plateau/return_span")
COLUMNS = {
    POLICY: (*RETURN_COLUMNS, MOVED, "plateau/entropy_drop", "plateau/greedy_change"),
    VALUE: (*RETURN_COLUMNS, MOVED, "plateau/greedy_moved", "plateau/td_loss_change", "plateau/greedy_change"),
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


def trend(values, covariate=None) -> Trend:
    """The least-squares slope of `values` against 0, 1, ..., n - 1 with its two-sided 95 %
    t-interval; with `covariate` (one value per point, not constant) fitted beside it, so that
    the slope is the trend at a fixed covariate. n >= 3 finite values (4 with a covariate)."""
    y = np.asarray(values, dtype=float)
    n = len(y)
    x = np.arange(n, dtype=float) - (n - 1) / 2.0
    columns = [np.ones(n), x]
    if covariate is not None:
        c = np.asarray(covariate, dtype=float)
        if len(c) != n or not np.isfinite(c).all():
            raise ValueError(f"a covariate needs one finite value per point, got {list(c)}")
        if np.ptp(c) > 0:
            columns.append(c - c.mean())
    if n < len(columns) + 1 or not np.isfinite(y).all():
        raise ValueError(f"a trend needs at least {len(columns) + 1} finite values, got {list(y)}")
    design = np.stack(columns, axis=1)
    beta, *_ = np.linalg.lstsq(design, y, rcond=None)
    residual = y - design @ beta
    dof = n - design.shape[1]
    se = math.sqrt(float(residual @ residual) / dof * float(np.linalg.inv(design.T @ design)[1, 1]))
    slope = float(beta[1])
    half = float(stats.t.ppf(0.975, dof)) * se
    return Trend(slope, slope - half, slope + half, slope * (n - 1))


def _window(rows: list[dict], key: str, w: int) -> np.ndarray | None:
    """The last `w` values of `key`, or None when a row lacks it or one is not finite."""
    if any(key not in r for r in rows[-w:]):
        return None
    values = np.array([r[key] for r in rows[-w:]], dtype=float)
    return values if np.isfinite(values).all() else None


def assess(rows: list[dict], cfg: TrainConfig, kind: str, epsilon_floor: float = 0.0) -> dict[str, float]:
    """The plateau columns of the last row of `rows` (the run's log so far): its flag (0/1),
    whether the policy has moved (0/1), and the rule's figures (nan until the window is full)."""
    if kind not in RULES:
        raise ValueError(f"unknown plateau rule {kind!r} (one of {', '.join(RULES)})")
    w = cfg.plateau_window
    out = dict.fromkeys(COLUMNS[kind], math.nan)
    settled = False
    if len(rows) >= w:
        flat = not rising(rows, cfg, out)
        if kind == POLICY:
            moved = _policy_moved(rows, cfg, out)
            steady = _greedy_settled(rows, cfg, cfg.plateau_policy_action_tol, out)
        else:
            moved = _value_moved(rows, cfg, out)
            steady = _greedy_settled(rows, cfg, cfg.plateau_action_tol, out)
            steady = _value_settled(rows, cfg, epsilon_floor, out) and steady
        out[MOVED] = int(moved)
        settled = flat and moved and steady
    return {FLAG: int(settled and len(rows) >= cfg.min_updates), **out}


def return_span(n: int, cfg: TrainConfig) -> int:
    """The updates the return's trend is fitted over after `n` updates: the last third, at least
    the window (all `n` while fewer)."""
    return min(n, max(cfg.plateau_window, math.ceil(n / 3)))


def rising(rows: list[dict], cfg: TrainConfig, out: dict[str, float] | None = None) -> bool:
    """Whether the return is still rising at the end of `rows`: the whole 95 % interval of its
    fitted change over the last third (`return_span`; the drawn demand a covariate) above 0. True
    also where a value of the span is not finite (not shown to have stopped)."""
    out = {} if out is None else out
    span = return_span(len(rows), cfg)
    returns = _window(rows, "charts/mean_reward", span)
    if returns is None or span < 3:
        return True
    demand = _window(rows, "train/demand_vph", span)
    t = trend(returns, demand if demand is not None and span >= 4 else None)
    lo, hi = t.lo * (span - 1), t.hi * (span - 1)
    out["plateau/return_change_lo"], out["plateau/return_change_hi"], out["plateau/return_span"] = lo, hi, span
    return lo > 0


def _policy_moved(rows: list[dict], cfg: TrainConfig, out: dict[str, float]) -> bool:
    """The window's mean entropy at least `plateau_min_entropy_drop` below the first window's."""
    w = cfg.plateau_window
    first = np.array([r.get("losses/entropy", math.nan) for r in rows[:w]], dtype=float)
    entropy = _window(rows, "losses/entropy", w)
    if entropy is None or not np.isfinite(first).all():
        return False
    drop = float(first.mean() - entropy.mean())
    out["plateau/entropy_drop"] = drop
    return drop >= cfg.plateau_min_entropy_drop


def _greedy_settled(rows: list[dict], cfg: TrainConfig, tol: float, out: dict[str, float]) -> bool:
    """The window's mean share of greedy actions an update changed at most `tol`."""
    changed = _window(rows, "losses/greedy_change", cfg.plateau_window)
    if changed is None:
        return False
    out["plateau/greedy_change"] = float(changed.mean())
    return float(changed.mean()) <= tol


def _value_moved(rows: list[dict], cfg: TrainConfig, out: dict[str, float]) -> bool:
    moved = rows[-1].get("losses/greedy_moved", math.nan)
    out["plateau/greedy_moved"] = float(moved)
    return bool(np.isfinite(moved)) and float(moved) >= cfg.plateau_min_moved


def _value_settled(rows: list[dict], cfg: TrainConfig, epsilon_floor: float, out: dict[str, float]) -> bool:
    """DQN's own clauses: epsilon at its floor over the window, the TD loss's trend not shown."""
    w = cfg.plateau_window
    epsilon, loss = (_window(rows, k, w) for k in ("charts/epsilon", "losses/td_loss"))
    loss_flat = False
    if loss is not None:
        t = trend(loss)
        scale = abs(float(loss.mean()))
        out["plateau/td_loss_change"] = abs(t.change) / scale if scale > 0 else math.nan
        loss_flat = t.lo <= 0 <= t.hi or abs(t.change) <= cfg.plateau_loss_tol * scale
    at_floor = epsilon is not None and bool((epsilon <= epsilon_floor + EPSILON_ATOL).all())
    return at_floor and loss_flat


def ever_moved(rows) -> bool:
    """Whether the policy left its start at any update of a log (its `plateau/moved` column)."""
    return any(r.get(MOVED) == 1 for r in rows)


def first_plateau(rows) -> int | None:
    """The update at which the plateau test first held in a log (its rows, or a DataFrame's
    records), None if it never did."""
    for r in rows:
        if int(r.get(FLAG, 0)):
            return int(r["iteration"])
    return None
