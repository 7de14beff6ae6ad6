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
        plateau_min_entropy_drop=0.1,
        plateau_min_moved=0.05,
        plateau_loss_tol=0.1,
        plateau_policy_action_tol=0.02,
        plateau_action_tol=0.02,
    )
    .train
)
FLOOR = 0.02  # Wang's epsilon_end
N = 40  # updates of every synthetic log


def _noise(n: int, scale: float, seed: int = 0) -> np.ndarray:
    return np.random.default_rng(seed).normal(0.0, scale, n)


def policy_log(returns, entropies, demand=None, changed=None) -> list[dict]:
    changed = LEARNED_CHANGE if changed is None else changed
    rows = [
        {"iteration": i + 1, "charts/mean_reward": r, "losses/entropy": e, "losses/greedy_change": c}
        for i, (r, e, c) in enumerate(zip(map(float, returns), map(float, entropies), map(float, changed), strict=True))
    ]
    for r, d in zip(rows, demand if demand is not None else [], strict=False):
        r["train/demand_vph"] = float(d)
    return rows


def value_log(returns, epsilons, losses, changed, moved) -> list[dict]:
    return [
        {
            "iteration": i + 1,
            "charts/mean_reward": float(r),
            "charts/epsilon": float(e),
            "losses/td_loss": float(loss),
            "losses/greedy_change": float(c),
            "losses/greedy_moved": float(m),
        }
        for i, (r, e, loss, c, m) in enumerate(zip(returns, epsilons, losses, changed, moved, strict=True))
    ]


def flag(rows, kind=plateau.POLICY) -> int:
    return plateau.assess(rows, CFG, kind, FLOOR)[plateau.FLAG]


def first(rows, kind=plateau.POLICY) -> int | None:
    """The first update at which the test holds, judging the log as training does (row by row)."""
    return next((n for n in range(1, len(rows) + 1) if flag(rows[:n], kind)), None)


# A PPO run that learned and settled: the return rises from -0.8 to -0.2 over the first 20
# updates and is then flat with noise; the entropy falls from 0.69 to 0.05 and stays there; the
# greedy actions an update changes fall from 30 % to 0.5 %.
RAMP = np.minimum(np.arange(N), 20) / 20
LEARNED_RETURN = -0.8 + 0.6 * RAMP + _noise(N, 0.03, seed=10)
LEARNED_ENTROPY = 0.69 - 0.64 * RAMP + _noise(N, 0.002, seed=1)
LEARNED_CHANGE = 0.005 + 0.295 * (1 - RAMP)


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


def test_the_demand_covariate_takes_the_draws_out_of_the_trend():
    """A flat return that follows the drawn demand: alone, a window that drew its heavy demands
    late reads as a falling trend; beside the demand the trend is 0 within a tight interval."""
    demand = np.array([600, 750, 600, 900, 750, 1050, 900, 1200, 1050, 1200], dtype=float)
    y = -0.2 - 0.0005 * (demand - 900) + _noise(10, 0.005, seed=7)
    alone, beside = plateau.trend(y), plateau.trend(y, demand)
    assert alone.hi < 0  # significantly falling, by the draws alone
    assert beside.lo < 0 < beside.hi and beside.hi - beside.lo < 0.2 * (alone.hi - alone.lo)
    assert plateau.trend(y, np.full(10, 900.0)) == alone  # a constant demand is no covariate
    with pytest.raises(ValueError, match="one finite value per point"):
        plateau.trend(y, demand[:9])


def test_assess_fits_the_drawn_demand_beside_the_trend():
    """A settled run whose last third (14 of 40 updates) drew its heavy demands first: its return
    rises with the draws only. `assess` reads `train/demand_vph` and holds; the same returns
    without the column read as a rising return and fail."""
    demand = np.full(N, 900.0)
    demand[-14:] = [1200, 1200, 1050, 1200, 900, 1050, 900, 1050, 750, 900, 600, 750, 600, 600]
    returns = -0.2 - 0.0005 * (demand - 900) + _noise(N, 0.005, seed=7)
    returns[:20] = -0.8 + 0.6 * RAMP[:20] + _noise(20, 0.005, seed=8)
    beside, alone = policy_log(returns, LEARNED_ENTROPY, demand), policy_log(returns, LEARNED_ENTROPY)
    held, failed = plateau.assess(beside, CFG, plateau.POLICY), plateau.assess(alone, CFG, plateau.POLICY)
    assert held[plateau.FLAG] == 1 and failed[plateau.FLAG] == 0
    assert failed["plateau/return_change_lo"] > 0.1  # rising, by the draws
    assert held["plateau/return_change_lo"] < 0 < held["plateau/return_change_hi"]
    assert held["plateau/return_span"] == failed["plateau/return_span"] == 14  # the last third of 40


def test_a_run_that_learned_and_settled_passes():
    rows = policy_log(LEARNED_RETURN, LEARNED_ENTROPY)
    out = plateau.assess(rows, CFG, plateau.POLICY)
    assert out[plateau.FLAG] == 1 and out[plateau.MOVED] == 1
    assert out["plateau/return_change_lo"] <= 0 < out["plateau/return_change_hi"]
    assert out["plateau/greedy_change"] == pytest.approx(0.005)
    assert out["plateau/entropy_drop"] == pytest.approx(0.64 - 0.64 * np.mean(RAMP[:10]), abs=0.01)
    # not while it is still learning: the greedy change's window mean is above 0.02 until update
    # 25 (the ramp's last values), and the return is shown rising while the span holds the ramp
    # (to update 26)
    assert first(rows) == 27
    assert all(plateau.rising(rows[:n], CFG) for n in range(20, 27))


def test_a_run_flat_from_its_start_never_moved_and_trains_to_its_cap():
    """Yan's committed runs: a flat noisy return and the uniform policy's entropy ln 3 for 40
    updates. The old rule called it settled at update 20; it has not left its start."""
    flat = -0.5 + _noise(N, 0.03, seed=2)
    uniform = math.log(3) + _noise(N, 0.001, seed=3)
    rows = policy_log(flat, uniform, changed=np.zeros(N))  # flat and settled: only "moved" fails
    assert first(rows) is None
    out = plateau.assess(rows, CFG, plateau.POLICY)
    assert out[plateau.MOVED] == 0 and abs(out["plateau/entropy_drop"]) < 0.01
    logged = [r | plateau.assess(rows[: i + 1], CFG, plateau.POLICY) for i, r in enumerate(rows)]
    assert not plateau.ever_moved(logged) and plateau.ever_moved(
        [
            r | plateau.assess(policy_log(LEARNED_RETURN, LEARNED_ENTROPY)[: i + 1], CFG, plateau.POLICY)
            for i, r in enumerate(policy_log(LEARNED_RETURN, LEARNED_ENTROPY))
        ]
    )


def test_a_rising_return_fails_at_every_update():
    """Still learning: the return rising by 0.02 an update under noise 0.03 for 40 updates, the
    greedy actions as settled as the learned run's. The trend over the last third is shown above
    0 at every update from the window's first, so the run is never stopped while it rises."""
    still = -0.8 + 0.02 * np.arange(N) + _noise(N, 0.03, seed=4)
    rows = policy_log(still, LEARNED_ENTROPY, changed=np.full(N, 0.005))
    assert first(rows) is None
    assert all(plateau.rising(rows[:n], CFG) for n in range(10, N + 1))
    assert not plateau.rising(policy_log(LEARNED_RETURN, LEARNED_ENTROPY), CFG)


def test_the_return_span_is_the_last_third_and_at_least_the_window():
    assert [plateau.return_span(n, CFG) for n in (5, 10, 20, 30, 31, 60, 200)] == [5, 10, 10, 10, 11, 20, 67]


def test_greedy_actions_still_changing_are_not_settled_whatever_the_return():
    """A flat return and a falling entropy, but an update changes 8 % of the greedy actions: the
    policy that evaluation plays is still moving."""
    out = plateau.assess(policy_log(LEARNED_RETURN, LEARNED_ENTROPY, changed=np.full(N, 0.08)), CFG, plateau.POLICY)
    assert out[plateau.FLAG] == 0 and out["plateau/greedy_change"] == pytest.approx(0.08)
    assert out["plateau/return_change_lo"] <= 0 and out[plateau.MOVED] == 1


def test_an_entropy_still_falling_under_settled_greedy_actions_is_a_plateau():
    """The cap study's HGRL runs: the entropy falls for 150 updates more while the greedy policy
    (what evaluation plays) has stopped changing. The old rule (the entropy shown flat) never
    held on such a run; this one holds."""
    falling = 0.69 - 0.012 * np.arange(N) + _noise(N, 0.003, seed=5)  # -0.108 over the window
    assert plateau.trend(falling[-10:]).hi < -0.01
    assert flag(policy_log(LEARNED_RETURN, falling)) == 1


def test_nothing_plateaus_before_min_updates():
    returns = np.where(np.arange(N) < 10, -0.8, -0.2) + _noise(N, 0.01)  # learned at update 10
    rows = policy_log(returns, np.full(N, 0.05) + _noise(N, 0.001, seed=6), changed=np.full(N, 0.005))
    learned = [{**r, "losses/entropy": 0.69} if i < 10 else r for i, r in enumerate(rows)]
    assert [flag(learned[:n]) for n in (9, 10, 19)] == [0, 0, 0]  # the window full at 10, min_updates 20
    assert flag(learned[:20]) == 1
    assert math.isnan(plateau.assess(learned[:9], CFG, plateau.POLICY)["plateau/return_change_lo"])
    assert not math.isnan(plateau.assess(learned[:10], CFG, plateau.POLICY)["plateau/return_change_lo"])


def test_an_update_without_decisions_in_the_window_fails():
    entropy = LEARNED_ENTROPY.copy()
    entropy[-3] = float("nan")  # an update in which no agent acted
    assert flag(policy_log(LEARNED_RETURN, entropy)) == 0
    returns = LEARNED_RETURN.copy()
    returns[-1] = float("nan")
    assert flag(policy_log(returns, LEARNED_ENTROPY)) == 0
    changed = LEARNED_CHANGE.copy()
    changed[-5] = float("nan")
    assert flag(policy_log(LEARNED_RETURN, LEARNED_ENTROPY, changed=changed)) == 0
    assert flag(policy_log(LEARNED_RETURN, LEARNED_ENTROPY)) == 1


# A settled DQN run: epsilon decayed to its floor over the first 10 updates, the TD loss flat
# around 2.0, the greedy actions changing for 1 % of the observations.
EPSILON = np.maximum(FLOOR, 1.0 - 0.098 * np.arange(N))
EPSILON[10:] = FLOOR
TD_LOSS = 2.0 + _noise(N, 0.05, seed=4)
CHANGED = np.full(N, 0.01)
MOVED = np.minimum(0.3, 0.02 * np.arange(N))  # the greedy actions against the initial network


def dqn(returns=LEARNED_RETURN, epsilons=EPSILON, losses=TD_LOSS, changed=CHANGED, moved=MOVED) -> list[dict]:
    return value_log(returns, epsilons, losses, changed, moved)


def test_a_settled_dqn_passes():
    out = plateau.assess(dqn(), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 1 and out[plateau.MOVED] == 1 and out["plateau/greedy_moved"] == pytest.approx(0.3)
    assert out["plateau/greedy_change"] == pytest.approx(0.01) and out["plateau/td_loss_change"] < 0.1


def test_a_dqn_whose_greedy_actions_never_left_the_initial_network_fails():
    """Every other test settled, but the probe's greedy actions are the initial network's on 98 %
    of its states: the run has not moved."""
    out = plateau.assess(dqn(moved=np.full(N, 0.02)), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 0 and out[plateau.MOVED] == 0


def test_a_dqn_still_exploring_fails():
    slow = np.maximum(FLOOR, 1.0 - 0.026 * np.arange(N))  # at its floor only from update 39
    assert flag(dqn(epsilons=slow), plateau.VALUE) == 0
    assert flag(dqn(), plateau.VALUE) == 1


def test_a_dqn_whose_greedy_actions_still_change_fails():
    out = plateau.assess(dqn(changed=np.full(N, 0.08)), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 0 and out["plateau/greedy_change"] == pytest.approx(0.08)


def test_a_dqn_whose_td_loss_still_falls_fails():
    falling = 3.0 - 0.03 * np.arange(N) + _noise(N, 0.02, seed=5)  # -0.27 over the window: 15 % of its mean
    out = plateau.assess(dqn(losses=falling), CFG, plateau.VALUE, FLOOR)
    assert out[plateau.FLAG] == 0 and 0.1 < out["plateau/td_loss_change"] < 0.2
    loose = CFG.model_copy(update={"plateau_loss_tol": 0.2})
    assert plateau.assess(dqn(losses=falling), loose, plateau.VALUE, FLOOR)["plateau"]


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
        assert len(r["updates"]) == len(r["plateau"]) == len(r["last"]) == len(r["moved"]) >= 1
        assert set(r["moved"]) <= {"yes", "never moved", "-"}
        assert all(p == "cap" or 1 <= int(p) <= u for p, u in zip(r["plateau"], r["updates"], strict=True))
