"""The plateau test on synthetic training logs: each rule fails while its learner is still
learning and holds once it has settled."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from hgrl import config
from hgrl.learn import plateau

CFG = (  # params.yaml's train section at the tolerances these logs are built around
    config.load(Path(__file__).resolve().parent.parent / "params.yaml")
    .replace(
        "train",
        min_updates=20,
        plateau_window=10,
        plateau_entropy_tol=0.02,
        plateau_loss_tol=0.1,
        plateau_action_tol=0.02,
    )
    .train
)
FLOOR = 0.02  # Wang's epsilon_end


def _noise(n: int, scale: float, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).normal(0.0, scale, n)


def policy_log(returns, entropies) -> list[dict]:
    return [
        {"iteration": i + 1, "charts/mean_reward": float(r), "losses/entropy": float(e)}
        for i, (r, e) in enumerate(zip(returns, entropies, strict=True))
    ]


def value_log(returns, epsilons, losses, changed) -> list[dict]:
    return [
        {
            "iteration": i + 1,
            "charts/mean_reward": float(r),
            "charts/epsilon": float(e),
            "losses/td_loss": float(loss),
            "losses/greedy_change": float(c),
        }
        for i, (r, e, loss, c) in enumerate(zip(returns, epsilons, losses, changed, strict=True))
    ]


def flag(rows, kind=plateau.POLICY) -> int:
    return plateau.assess(rows, CFG, kind, FLOOR)[plateau.FLAG]


# A settled PPO run: 30 updates, the return flat around -0.2 with noise, the entropy at 0.04
SETTLED_RETURN = -0.2 + _noise(30, 0.03)
SETTLED_ENTROPY = 0.04 + _noise(30, 0.002, seed=1)


def test_the_slope_and_its_interval_are_those_of_ordinary_least_squares():
    x = np.arange(12.0)
    y = 0.5 * x + 3.0 + _noise(12, 0.2)
    t = plateau.trend(y)
    slope, intercept = np.polyfit(x, y, 1)
    assert t.slope == pytest.approx(slope) and t.change == pytest.approx(slope * 11)
    se = math.sqrt(np.sum((y - (slope * x + intercept)) ** 2) / 10 / np.sum((x - x.mean()) ** 2))
    assert t.hi - t.slope == pytest.approx(2.2281389 * se, rel=1e-6)  # t(0.975, 10 dof)
    assert t.lo < 0.5 < t.hi
    with pytest.raises(ValueError, match="at least 3 finite values"):
        plateau.trend([1.0, float("nan"), 2.0])


def test_a_settled_policy_passes():
    rows = policy_log(SETTLED_RETURN, SETTLED_ENTROPY)
    out = plateau.assess(rows, CFG, plateau.POLICY)
    assert out[plateau.FLAG] == 1
    assert out["plateau/return_slope_lo"] <= 0 and abs(out["plateau/entropy_change"]) <= 0.02


def test_a_rising_return_fails():
    rising = -0.8 + 0.02 * np.arange(30) + _noise(30, 0.01)
    out = plateau.assess(policy_log(rising, SETTLED_ENTROPY), CFG, plateau.POLICY)
    assert out[plateau.FLAG] == 0 and out["plateau/return_slope_lo"] > 0


def test_flat_returns_at_a_high_falling_entropy_fail():
    """Two flat return windows compare equal, but the policy is still sharpening: entropy 0.6
    falling by 0.01 nats an update."""
    entropy = 0.75 - 0.01 * np.arange(30) + _noise(30, 0.003, seed=2)
    rows = policy_log(SETTLED_RETURN, entropy)
    assert abs(np.mean(SETTLED_RETURN[-10:]) - np.mean(SETTLED_RETURN[-20:-10])) < 0.05  # flat windows
    assert 0.4 < entropy[-10:].mean() < 0.6
    out = plateau.assess(rows, CFG, plateau.POLICY)
    assert out[plateau.FLAG] == 0
    assert out["plateau/entropy_slope_hi"] < 0 and out["plateau/entropy_change"] < -0.02


def test_a_flat_high_entropy_is_settled_and_a_slow_drift_within_tolerance_too():
    flat_high = 0.6 + _noise(30, 0.01, seed=3)  # not falling: the interval of its slope reaches 0
    assert flag(policy_log(SETTLED_RETURN, flat_high)) == 1
    drifting = 0.05 - 0.001 * np.arange(30)  # significantly falling, but by 0.009 nats over the window
    assert plateau.trend(drifting[-10:]).hi < 0
    assert flag(policy_log(SETTLED_RETURN, drifting)) == 1


def test_nothing_plateaus_before_min_updates():
    rows = policy_log(SETTLED_RETURN, SETTLED_ENTROPY)
    assert [flag(rows[:n]) for n in (9, 10, 19)] == [0, 0, 0]  # the window full at 10, min_updates 20
    assert flag(rows[:20]) == 1
    assert math.isnan(plateau.assess(rows[:9], CFG, plateau.POLICY)["plateau/return_slope_lo"])
    assert not math.isnan(plateau.assess(rows[:10], CFG, plateau.POLICY)["plateau/return_slope_lo"])


def test_an_update_without_decisions_in_the_window_fails():
    entropy = SETTLED_ENTROPY.copy()
    entropy[-3] = float("nan")  # an update in which no agent acted
    assert flag(policy_log(SETTLED_RETURN, entropy)) == 0
    returns = SETTLED_RETURN.copy()
    returns[-1] = float("nan")
    assert flag(policy_log(returns, SETTLED_ENTROPY)) == 0


# A settled DQN run: epsilon decayed to its floor over the first 10 updates, the TD loss flat
# around 2.0, the greedy actions changing for 1 % of the observations.
EPSILON = np.maximum(FLOOR, 1.0 - 0.098 * np.arange(30))
EPSILON[10:] = FLOOR
TD_LOSS = 2.0 + _noise(30, 0.05, seed=4)
CHANGED = np.full(30, 0.01)


def test_a_settled_dqn_passes():
    out = plateau.assess(value_log(SETTLED_RETURN, EPSILON, TD_LOSS, CHANGED), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 1
    assert out["plateau/greedy_change"] == pytest.approx(0.01) and out["plateau/td_loss_change"] < 0.1


def test_a_dqn_still_exploring_fails():
    slow = np.maximum(FLOOR, 1.0 - 0.04 * np.arange(30))  # at its floor only from update 26
    assert flag(value_log(SETTLED_RETURN, slow, TD_LOSS, CHANGED), plateau.VALUE) == 0
    assert flag(value_log(SETTLED_RETURN, EPSILON, TD_LOSS, CHANGED), plateau.VALUE) == 1


def test_a_dqn_whose_greedy_actions_still_change_fails():
    changing = np.full(30, 0.08)
    out = plateau.assess(value_log(SETTLED_RETURN, EPSILON, TD_LOSS, changing), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 0 and out["plateau/greedy_change"] == pytest.approx(0.08)


def test_a_dqn_whose_td_loss_still_falls_fails():
    falling = 3.0 - 0.03 * np.arange(30) + _noise(30, 0.02, seed=5)  # -0.27 over the window: 12 % of its mean
    out = plateau.assess(value_log(SETTLED_RETURN, EPSILON, falling, CHANGED), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 0 and 0.1 < out["plateau/td_loss_change"] < 0.2
    loose = CFG.model_copy(update={"plateau_loss_tol": 0.2})
    assert plateau.assess(value_log(SETTLED_RETURN, EPSILON, falling, CHANGED), loose, plateau.VALUE, FLOOR)["plateau"]


def test_the_first_plateau_of_a_log():
    rows = [{"iteration": i + 1, "plateau": int(i >= 22)} for i in range(30)]
    assert plateau.first_plateau(rows) == 23
    assert plateau.first_plateau(rows[:22]) is None
    with pytest.raises(ValueError, match="unknown plateau rule"):
        plateau.assess(rows, CFG, "greedy")


def test_the_convergence_benchmark_reads_every_committed_training_stage():
    from hgrl.cli.bench import bench_convergence

    root = Path(__file__).resolve().parent.parent
    lock = root / "dvc.lock"
    rows = bench_convergence(root, [lock], root / "data/stage_times.tsv")
    trained = {r["stage"]: r for r in rows}
    expected = {s for s in yaml.safe_load(lock.read_text())["stages"] if s.startswith("train_")}
    assert set(trained) == expected
    for r in rows:  # one entry per training seed, each ended at its plateau or its cap
        assert len(r["updates"]) == len(r["plateau"]) == len(r["last"]) >= 1
        assert all(p == "cap" or 1 <= int(p) <= u for p, u in zip(r["plateau"], r["updates"], strict=True))
