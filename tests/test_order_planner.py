"""The order planner: its crossing-time model and branch and bound against brute force, the
execution of a plan through the resolver on random snapshots, its bad input, and on a short real
scenario: the resolver's row with the rule alone, determinism, the choice it executes against the
branches of its lookahead scored here, and a failed lookahead."""

from __future__ import annotations

import itertools
import json
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from hgrl.baselines.order_planner import OrderPlanner, crossing_model
from hgrl.baselines.rules import ResolverOnly
from hgrl.config import RESOLVER_ORDERS, ConfigError
from hgrl.controllers import make_controller
from hgrl.env import order_plan
from hgrl.env.lookahead import LookaheadFailed
from hgrl.env.order_plan import NO_PLAN, CrossingModel, PlannedPlatoon
from hgrl.env.resolver import passing_order, resolve
from hgrl.env.state import GO, STOP, Snapshot, VehicleState
from hgrl.episode import run_episode
from hgrl.metrics import PLANNER_METRICS
from pipeline import evaluate
from tests.test_planner import CorruptEnv, RecordingEnv, check_lookaheads, lowest_total_time
from tests.test_resolver import CMAP, LANE, MOVES, granted_safely, random_step

ROOT = Path(__file__).resolve().parent.parent
HORIZON_S = 60.0  # demand of the short episodes [s]
MODEL = CrossingModel(accel_mps2=2.6, headway_s=2.0, clearance_s=2.0, platoon_gap_s=3.0)


def test_free_arrival_closed_form():
    assert order_plan.free_arrival_s(0.0, 5.0, 2.6) == 0.0
    # from standstill, 10 m at 2.6 m/s^2 stays below the limit: t = sqrt(2 d / a)
    assert order_plan.free_arrival_s(10.0, 0.0, 2.6) == pytest.approx(math.sqrt(20.0 / 2.6))
    # at the limit already: d / v
    assert order_plan.free_arrival_s(50.0, 13.89, 2.6) == pytest.approx(50.0 / 13.89)
    # 100 m from 5 m/s: accelerate (13.89 - 5) / 2.6 s, then cruise
    t_acc = (13.89 - 5.0) / 2.6
    d_acc = 5.0 * t_acc + 0.5 * 2.6 * t_acc**2
    assert order_plan.free_arrival_s(100.0, 5.0, 2.6) == pytest.approx(t_acc + (100.0 - d_acc) / 13.89)


def _inbound(movement: str, dist_m: float, speed_mps: float = 0.0, is_cav: bool = True) -> VehicleState:
    return VehicleState(movement, is_cav, 0.0, 0.0, speed_mps, 0.0, LANE[movement], dist_m, 0.0, False, True)


def test_platoons_split_by_arrival_gap_and_keep_lane_order():
    vehicles = {
        "a1": _inbound("N-S", 0.0),
        "a2": _inbound("N-S", 7.5),
        "a3": _inbound("N-S", 80.0, 13.89),  # 5.8 s behind: a second platoon
        "b1": _inbound("E-L", 20.0, 10.0, is_cav=False),  # an HDV counts as a vehicle of its lane
        "r1": _inbound("N-R", 1.0),  # not a movement ordered
    }
    snap = Snapshot(0.0, vehicles, None, None)
    found = order_plan.platoons(snap, LANE, ["E-L", "N-S"], MODEL, 10)
    assert [(p.movement, p.vehicles) for p in found] == [("N-S", ("a1", "a2")), ("E-L", ("b1",)), ("N-S", ("a3",))]
    assert all(p.free_s == tuple(sorted(p.free_s)) for p in found)
    limited = order_plan.platoons(snap, LANE, ["E-L", "N-S"], MODEL, 2)
    assert limited == found[:2]


def _brute_force(found, k):
    """Every order that keeps each lane's platoons in lane order, scored, one per precedence."""
    best = {}
    for perm in itertools.permutations(found):
        seen_first: dict[str, float] = {}
        ok = True
        for p in perm:
            if seen_first.get(p.movement, -1.0) > p.free_s[0]:
                ok = False
            seen_first[p.movement] = p.free_s[0]
        if not ok:
            continue
        d = order_plan.schedule_delay_s(list(perm), CMAP, MODEL)
        key = order_plan.precedence(order_plan.as_plan(list(perm)), CMAP)
        best[key] = min(best.get(key, math.inf), d)
    return sorted(best.values())[:k]


def test_branch_and_bound_finds_the_brute_force_best_orders():
    rng = np.random.default_rng(3)
    searched = 0
    for _ in range(60):
        n = int(rng.integers(1, 6))
        found = []
        for i in range(n):
            m = str(rng.choice([m for m in MOVES if not m.endswith("R")]))
            size = int(rng.integers(1, 4))
            t0 = float(rng.uniform(0, 8))
            found.append(
                PlannedPlatoon(m, tuple(f"p{i}v{j}" for j in range(size)), tuple(t0 + 1.5 * j for j in range(size)))
            )
        # a lane's platoons arrive one after another, as `platoons` gives them
        for m in {p.movement for p in found}:
            same = [i for i, p in enumerate(found) if p.movement == m]
            for rank, i in enumerate(same):
                p = found[i]
                found[i] = PlannedPlatoon(m, p.vehicles, tuple(t + 20.0 * rank for t in p.free_s))
        got = order_plan.best_orders(found, CMAP, MODEL, 3)
        want = _brute_force(found, 3)
        assert [d for d, _ in got] == pytest.approx(want)
        for d, order in got:
            assert order_plan.schedule_delay_s(order, CMAP, MODEL) == pytest.approx(d)
            assert sorted(p.vehicles for p in order) == sorted(p.vehicles for p in found)
        keys = [order_plan.precedence(order_plan.as_plan(o), CMAP) for _, o in got]
        assert len(set(keys)) == len(keys)  # each a different order of the conflicting platoons
        searched += len(got) > 1
    assert searched > 20
    assert order_plan.best_orders([], CMAP, MODEL, 3) == [] and order_plan.best_orders(found, CMAP, MODEL, 0) == []


def test_model_prefers_the_long_platoon_first():
    """Five standing vehicles of N-S against one of E-S arriving 1 s later: N-S first delays the one
    vehicle until its platoon's last crossing at 8 s plus the clearance (9 s); E-S first delays each
    of the five by the clearance and the headway after its crossing at 1 s (5 x 3 s)."""
    long = PlannedPlatoon("N-S", tuple(f"n{j}" for j in range(5)), (0.0, 2.0, 4.0, 6.0, 8.0))
    one = PlannedPlatoon("E-S", ("e0",), (1.0,))
    assert "E-S" in CMAP["N-S"]
    (d0, first), (d1, second) = order_plan.best_orders([long, one], CMAP, MODEL, 2)
    assert [p.movement for p in first] == ["N-S", "E-S"] and d0 == pytest.approx(8.0 + 2.0 - 1.0)
    assert [p.movement for p in second] == ["E-S", "N-S"] and d1 == pytest.approx(5 * 3.0)


def test_plan_execution_keeps_the_resolver_invariant_on_random_snapshots():
    """Whatever the plan: an agent whose platoon is not due Stops, a due one asks Go, and what the
    resolver admits under the plan's priority satisfies its invariant."""
    rng = np.random.default_rng(5)
    held_total = granted_total = 0
    for _ in range(1500):
        snap, acting, committed, entering = random_step(rng)
        vehicles = snap.vehicles
        planned = [v for v in vehicles if rng.random() < 0.7]
        rng.shuffle(planned)
        plan = tuple((vehicles[v].movement, (v,)) for v in planned)
        actions = order_plan.plan_actions(plan, acting, snap, CMAP)
        rank = order_plan.plan_rank(plan)
        for a in acting:
            m = vehicles[a].movement
            r = rank.get(a, len(plan))
            blocked = any(
                i < r and m2 in CMAP[m] and any(vehicles[v].inbound for v in vs) for i, (m2, vs) in enumerate(plan)
            )
            assert actions[a] == (STOP if blocked else GO)
        base = passing_order("longest_wait", snap, LANE, {}, 50.0)
        executed, _ = resolve(
            actions, acting, snap, CMAP, LANE, committed, entering, order_plan.plan_priority(plan, base)
        )
        granted = granted_safely(executed, snap, acting, committed, entering)
        assert all(actions[a] == GO for a in granted)
        held_total += sum(actions[a] == STOP for a in acting)
        granted_total += len(granted)
    assert held_total > 500 and granted_total > 500
    assert order_plan.plan_actions((), ["a"], Snapshot(0.0, {"a": _inbound("N-S", 3.0)}, None, None), CMAP) == {"a": GO}


@pytest.mark.parametrize(
    "changes, key",
    [
        ({"top_k": -1}, "order_planner.top_k"),
        ({"max_platoons": 11}, "order_planner.max_platoons"),
        ({"horizon_s": 5.0}, "order_planner.horizon_s"),
        ({"replan_s": 20.0}, "order_planner.replan_s"),
        ({"penetrations": [0.5]}, "order_planner.penetrations"),
        ({"orders": 3}, "order_planner.orders"),
    ],
)
def test_bad_order_planner_params_name_the_key(cfg, changes, key):
    with pytest.raises(ConfigError, match=rf"^{key}"):
        cfg.replace("order_planner", **changes)


def test_order_planner_refuses_a_horizon_longer_than_the_episode(cfg, scenario_dir):
    long = cfg.replace("order_planner", horizon_s=5000.0)  # valid params: the episode decides
    with pytest.raises(ConfigError, match=r"^order_planner.horizon_s: must not exceed the episode"):
        make_controller(long, "order_planner", None, "I", scenario_dir)


def test_order_planner_refuses_faults(cfg, scenario_dir):
    faulty = cfg.replace("faults", loss_prob=0.2)
    with pytest.raises(ConfigError, match=r"^faults: the order planner runs on the true state only"):
        make_controller(faulty, "order_planner", None, "I", scenario_dir)


def test_evaluate_takes_an_order_for_the_order_planner_only(tmp_path, capsys):
    code = evaluate.main(
        [
            "--controller",
            "order_planner",
            "--intersection",
            "I",
            "--penetration",
            "1.0",
            "--out",
            str(tmp_path / "x.csv"),
        ]
    )
    assert (
        code == 2
        and "--order: given for, and only for, the controllers resolver_best, order_planner" in capsys.readouterr().err
    )
    assert not (tmp_path / "x.csv").exists()


def _episode(cfg, controller, scenario_dir, ssm=False):
    return run_episode(cfg, controller, "I", 1200, 1.0, 0, HORIZON_S, scenario_dir, ssm=ssm)[0]


def test_rule_alone_reproduces_the_resolver_row(cfg, scenario_dir):
    """top_k 0 and no other rule: no choice but the rule's, so no lookahead, and the resolver's row
    under that rule."""
    alone = cfg.replace("order_planner", top_k=0, rules=False).replace("resolver", order="longest_queue")
    row = _episode(alone, OrderPlanner(alone, "I", scenario_dir), scenario_dir, ssm=True)
    ref = _episode(alone, ResolverOnly(), scenario_dir, ssm=True)
    assert {k: v for k, v in row.items() if k not in (*PLANNER_METRICS, "controller")} == {
        k: v for k, v in ref.items() if k != "controller"
    }
    assert (row["planner_branches"], row["lookahead_sim_s"]) == (0, 0.0)


class _Watched(OrderPlanner):
    """The shipped order planner, its lookaheads recorded (`RecordingEnv`) with the choice it makes
    at each re-plan."""

    env_class = RecordingEnv

    def plan(self, env):
        self.plans, self.env = getattr(self, "plans", []), env
        before = len(env.looked)
        choice = super().plan(env)
        self.plans.append((env.looked[before:], choice))
        return choice


def test_order_planner_executes_its_best_choice_and_is_deterministic(cfg, scenario_dir):
    """At each re-plan with a lookahead, the shipped order planner executes the choice of the least
    total time in its lookahead (`lowest_total_time`, ties to no plan, then the earlier choice);
    at the first two, each choice simulated again alone gives the branch it was scored by; its
    choices are no plan, each other rule alone, then plans; the row counts the lookaheads and the
    departures from no plan; the same episode again gives the same row."""
    short = cfg.replace("order_planner", horizon_s=20.0)
    planner = _Watched(short, "I", scenario_dir)
    row = _episode(short, planner, scenario_dir)
    rules = [r for r in RESOLVER_ORDERS if r != short.resolver.order]
    chosen = []
    for looked, choice in planner.plans:
        if not looked:
            assert choice == NO_PLAN  # nothing to order: no lookahead
            continue
        ((candidates, branches),) = looked
        assert all(actions is None for actions, _ in candidates)  # a choice is executed from its first step
        choices = [c for _, c in candidates]
        assert choices[0] == NO_PLAN
        assert choices[1 : 1 + len(rules)] == [(r, ()) for r in rules]  # each other rule alone
        assert all(plan for _, plan in choices[1 + len(rules) :])  # then plans
        assert len(set(choices)) == len(choices)
        k = lowest_total_time(branches)
        assert choice == choices[k]
        chosen.append(k)
    assert chosen and row["planner_branches"] == len(chosen)
    assert row["planner_changed"] == sum(k != 0 for k in chosen) > 0
    assert len({k for k in chosen if k}) > 1  # more than one other choice was executed
    check_lookaheads(planner.env)
    assert row["collisions"] == 0 and row["locked_up"] == 0
    again = _episode(short, OrderPlanner(short, "I", scenario_dir), scenario_dir)
    assert again == row


def test_failed_order_lookahead_ends_the_episode_with_a_clear_error(cfg, scenario_dir):
    planner = OrderPlanner(cfg, "I", scenario_dir)
    planner.env_class = CorruptEnv
    with pytest.raises(LookaheadFailed, match="cannot load the saved state"):
        _episode(cfg, planner, scenario_dir)


def test_crossing_model_reads_its_params(cfg):
    m = crossing_model(cfg.replace("order_planner", headway_s=1.7, clearance_s=0.5, platoon_gap_s=4.0))
    assert m == CrossingModel(cfg.vehicles.accel_mps2, 1.7, 0.5, 4.0)


@pytest.mark.parametrize(
    "section, changes, key",
    [
        ("order_planner", {"max_platoons": 0}, "order_planner.max_platoons"),
        ("order_planner", {"horizon_s": 5.0}, "order_planner.horizon_s"),
        ("resolver", {"order": "shortest_first"}, "resolver.order"),
        ("faults", {"loss_prob": 0.2}, "faults"),
    ],
)
def test_evaluate_stage_exits_2_with_one_line_naming_the_key(tmp_path, capsys, section, changes, key):
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    params[section] = {**params[section], **changes}
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    (tmp_path / "order.json").write_text(json.dumps({"order": "nearest"}))
    args = ["--controller", "order_planner", "--intersection", "I", "--penetration", "1.0"]
    args += ["--order", str(tmp_path / "order.json"), "--params", str(tmp_path / "params.yaml")]
    args += ["--scenario-dir", str(tmp_path / "scn"), "--out", str(tmp_path / "x.csv")]
    assert evaluate.main(args) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and key in err[0] and err[0].startswith("error: stage evaluate:")
    assert not (tmp_path / "x.csv").exists()
