"""When a training run has converged: the plateau test over the last window of its log rows,
one rule per kind of learner (pure functions of the rows, no torch).

After `train.min_updates` updates, over the last `train.plateau_window` updates (their log
rows), a run has plateaued when all three hold:

- **its return is shown flat** (an equivalence test, not "no evidence of rising", which a noisy
  curve always gives): the whole 95 % t-interval of the return's fitted change over the window
  (the least-squares slope of `charts/mean_reward` against the update, times the window's
  length - 1) lies within +-`train.plateau_return_band` x the return's spread (its standard
  deviation over the run's updates so far). Training episodes draw their demand level, and the
  return follows it, so where the drawn demand (`train/demand_vph`) varies in the window the
  line is fitted with it as a covariate: a window of heavy draws is not read as a trend;
- **its policy has left its start** (a run that never moved is not converged, however flat it
  is):
  - `policy` (PPO, policy gradient): the window's mean entropy is at least
    `train.plateau_min_entropy_drop` nats below the first window's. The entropy is the one
    measure every policy learner logs at no cost, and it is what moving away from the uniform
    start (or from an imitation start, for `hgrl_planner`, which is judged from its PPO updates)
    changes first;
  - `value` (DQN, which has no entropy): the greedy action changed, against the initial
    network, on at least `train.plateau_min_moved` of a fixed probe set of states (the
    observations of the run's first update; `losses/greedy_moved`);
- **its policy has settled**, by the learner's rule (`Learner.plateau_kind`):
  - `policy`: the entropy is shown flat: the 95 % interval of its fitted change over the window
    lies within +-`train.plateau_entropy_tol` nats (a rising entropy is not settled, nor one
    still falling);
  - `value`: epsilon is at its floor in every update of the window; the TD loss neither falls
    nor rises significantly (its slope's interval contains 0, or the fitted line changes by at
    most `train.plateau_loss_tol` of its mean); and the greedy actions no longer change: the
    window's mean of `losses/greedy_change` (the share of an update's observations whose argmax
    action the update changed) is at most `train.plateau_action_tol`.

A value that is not finite in the window (an update in which no agent acted) fails the test. A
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
RETURN_COLUMNS = ("plateau/return_change_lo", "plateau/return_change_hi", "plateau/return_band")
COLUMNS = {
    POLICY: (*RETURN_COLUMNS, MOVED, "plateau/entropy_drop", "plateau/entropy_change_lo", "plateau/entropy_change_hi"),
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
    whether the policy has moved (0/1), and the rule's figures over the window (nan until the
    window is full)."""
    if kind not in RULES:
        raise ValueError(f"unknown plateau rule {kind!r} (one of {', '.join(RULES)})")
    w = cfg.plateau_window
    out = dict.fromkeys(COLUMNS[kind], math.nan)
    settled = False
    if len(rows) >= w:
        flat = _return_flat(rows, cfg, out)
        if kind == POLICY:
            entropy = _window(rows, "losses/entropy", w)
            moved, steady = _policy_moved(rows, entropy, cfg, out), _policy_settled(entropy, cfg, out)
        else:
            moved, steady = _value_moved(rows, cfg, out), _value_settled(rows, cfg, epsilon_floor, out)
        out[MOVED] = int(moved)
        settled = flat and moved and steady
    return {FLAG: int(settled and len(rows) >= cfg.min_updates), **out}


def _return_flat(rows: list[dict], cfg: TrainConfig, out: dict[str, float]) -> bool:
    """The return's fitted change over the window, its whole 95 % interval within the band."""
    w = cfg.plateau_window
    returns = _window(rows, "charts/mean_reward", w)
    if returns is None:
        return False
    demand = _window(rows, "train/demand_vph", w)
    t = trend(returns, demand if demand is not None and w >= 4 else None)
    run = np.array([r["charts/mean_reward"] for r in rows], dtype=float)
    spread = float(np.std(run[np.isfinite(run)], ddof=1))
    band = cfg.plateau_return_band * spread
    lo, hi = t.lo * (w - 1), t.hi * (w - 1)
    out["plateau/return_change_lo"], out["plateau/return_change_hi"], out["plateau/return_band"] = lo, hi, band
    return -band <= lo and hi <= band


def _policy_moved(rows: list[dict], entropy: np.ndarray | None, cfg: TrainConfig, out: dict[str, float]) -> bool:
    """The window's mean entropy at least `plateau_min_entropy_drop` below the first window's."""
    first = np.array([r.get("losses/entropy", math.nan) for r in rows[: cfg.plateau_window]], dtype=float)
    if entropy is None or not np.isfinite(first).all():
        return False
    drop = float(first.mean() - entropy.mean())
    out["plateau/entropy_drop"] = drop
    return drop >= cfg.plateau_min_entropy_drop


def _policy_settled(entropy: np.ndarray | None, cfg: TrainConfig, out: dict[str, float]) -> bool:
    """The 95 % interval of the entropy's fitted change over the window within +-`plateau_entropy_tol`."""
    if entropy is None:
        return False
    t = trend(entropy)
    w = cfg.plateau_window
    lo, hi = t.lo * (w - 1), t.hi * (w - 1)
    out["plateau/entropy_change_lo"], out["plateau/entropy_change_hi"] = lo, hi
    return -cfg.plateau_entropy_tol <= lo and hi <= cfg.plateau_entropy_tol


def _value_moved(rows: list[dict], cfg: TrainConfig, out: dict[str, float]) -> bool:
    moved = rows[-1].get("losses/greedy_moved", math.nan)
    out["plateau/greedy_moved"] = float(moved)
    return bool(np.isfinite(moved)) and float(moved) >= cfg.plateau_min_moved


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
