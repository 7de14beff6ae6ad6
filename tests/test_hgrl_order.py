"""HGRL (order) (`hgrl.learn.order`, `hgrl.env.ordering`): the admitted set under any priority
levels satisfies the resolver's invariant on random snapshots and the highest level goes first;
equal levels reproduce the resolver's row; a short real training run is deterministic, its
policy file drives the ordering environment; bad params and actions are refused."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from hgrl import checkpoint
from hgrl.baselines.rules import ResolverOnly
from hgrl.config import ConfigError
from hgrl.controllers import make_controller
from hgrl.env.ordering import OrderEnv, level_priority
from hgrl.env.resolver import YIELD_PRIORITY, passing_order, resolve
from hgrl.env.state import GO, Snapshot, VehicleState
from hgrl.episode import BaseController, run_episode
from hgrl.graph import input_and_graph_of
from hgrl.learn.order import OrderController
from hgrl.learn.train import train
from hgrl.methods import LABELS
from tests.test_resolver import CMAP, LANE, granted_safely, random_step

pytestmark = pytest.mark.xdist_group("hgrl_order")  # one worker: the module's training, once

HORIZON_S = 40.0  # demand of the short episodes [s]


def test_levels_keep_the_resolver_invariant_on_random_snapshots():
    rng = np.random.default_rng(7)
    granted_total = 0
    for _ in range(1500):
        snap, acting, committed, entering = random_step(rng)
        # levels as a training episode samples them, or a greedy policy's expected levels (reals)
        levels = {a: int(rng.integers(0, 3)) if rng.random() < 0.5 else 2.0 * rng.random() for a in acting}
        base = passing_order("longest_wait", snap, LANE, {}, 50.0)
        go = dict.fromkeys(acting, GO)
        executed, reasons = resolve(go, acting, snap, CMAP, LANE, committed, entering, level_priority(levels, base))
        granted = granted_safely(executed, snap, acting, committed, entering)
        vehicles = snap.vehicles
        for a in acting:  # a request that yielded did so to a conflicting Go of at least its level
            if reasons[a] == YIELD_PRIORITY:
                assert any(
                    vehicles[g].movement in CMAP[vehicles[a].movement] and levels[g] >= levels[a] for g in granted
                )
        granted_total += len(granted)
    assert granted_total > 1000


def test_the_higher_level_goes_first_and_equal_levels_keep_the_resolver_order():
    def at(movement, dist, wait_lane):
        return VehicleState(movement, True, 0.0, 0.0, 5.0, 0.0, LANE[movement], dist, 0.0, False, True)

    vehicles = {"a": at("N-S", 20.0, 10.0), "b": at("E-S", 5.0, 0.0)}
    waits = {lane: 0.0 for lane in LANE.values()} | {LANE["N-S"]: 10.0}
    snap = Snapshot(0.0, vehicles, dict.fromkeys(waits, 0), waits)
    base = passing_order("longest_wait", snap, LANE, {}, 50.0)
    go = {"a": GO, "b": GO}

    def admitted(levels):
        executed, _ = resolve(go, ["a", "b"], snap, CMAP, LANE, set(), set(), level_priority(levels, base))
        return {v for v, x in executed.items() if x == GO}

    assert admitted({"a": 1, "b": 1}) == {"a"} == admitted({}) == admitted({"a": 0, "b": 0})  # the longer wait
    assert admitted({"a": 0, "b": 2}) == {"b"}


class _Level(BaseController):
    """Every agent at one priority level."""

    name = "level"
    env_class = OrderEnv

    def __init__(self, level: int):
        self.level = level

    def act(self, env):
        return dict.fromkeys(env.agents, self.level)


def _episode(cfg, controller, scenario_dir):
    return run_episode(cfg, controller, "I", 1200, 1.0, 0, HORIZON_S, scenario_dir, ssm=False)[0]


def test_equal_levels_reproduce_the_resolver_row(cfg, scenario_dir):
    ref = _episode(cfg, ResolverOnly(), scenario_dir)
    for level in (0, 2):
        row = _episode(cfg, _Level(level), scenario_dir)
        assert {k: v for k, v in row.items() if k != "controller"} == {
            k: v for k, v in ref.items() if k != "controller"
        }
        assert row["resolver_diff_share"] == 0.0
    with pytest.raises(ValueError, match=r"priority level of .* must be in \[0, 2\], got 3"):
        _episode(cfg, _Level(3), scenario_dir)


@pytest.mark.parametrize(
    "changes, key",
    [
        ({"levels": 1}, "hgrl_order.levels"),
        ({"levels": 9}, "hgrl_order.levels"),
        ({"penetrations": [0.55]}, "hgrl_order.penetrations"),
        ({"greedy_by": "best"}, "hgrl_order.greedy_by"),
    ],
)
def test_bad_hgrl_order_params_name_the_key(cfg, changes, key):
    with pytest.raises(ConfigError, match=rf"^{key}"):
        cfg.replace("hgrl_order", **changes)


@pytest.fixture(scope="module")
def tiny(cfg):
    """Two PPO updates of one 40 s episode each, in this process."""
    tiny = cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0).replace("train", min_updates=1)
    return tiny.replace(
        "ppo",
        max_iterations=2,
        workers=0,
        episodes_per_update=1,
        horizon_s=HORIZON_S,
        update_epochs=2,
        minibatches=2,
        compile=False,
    )


def test_a_short_run_is_deterministic_and_its_policy_orders_the_resolver(tiny, tmp_path, scenario_dir):
    scn = tmp_path / "scn"
    a, b = tmp_path / "a", tmp_path / "b"
    train(tiny, "I", 1.0, "hgrl_order", 0, a, scn, log=lambda s: None)
    train(tiny, "I", 1.0, "hgrl_order", 0, b, scn, log=lambda s: None)
    assert (a / checkpoint.LOG_FILE).read_bytes() == (b / checkpoint.LOG_FILE).read_bytes()
    done = checkpoint.load(a)
    assert done["complete"] and done["meta"]["config"]["reward"]["w_team"] == tiny.team.w_team  # the team reward
    ctl = make_controller(tiny, "hgrl_order", a, "I", scenario_dir)
    assert isinstance(ctl, OrderController) and ctl.env_class is OrderEnv
    assert ctl.model.actor[2].out_features == tiny.hgrl_order.levels
    row = _episode(tiny, ctl, scenario_dir)
    assert row["controller"] == "hgrl_order" and 0.0 <= row["resolver_diff_share"] <= 1.0
    assert row["collisions"] == 0 and row["locked_up"] == 0
    assert _episode(tiny, make_controller(tiny, "hgrl_order", a, "I", scenario_dir), scenario_dir) == row
    by_level = make_controller(tiny.replace("hgrl_order", greedy_by="level"), "hgrl_order", a, "I", scenario_dir)
    assert by_level.greedy_by == "level" and ctl.greedy_by == tiny.hgrl_order.greedy_by == "score"


class _Seen(OrderController):
    """OrderController keeping each step's priorities and the policy's level probabilities."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.seen = []

    def act(self, env):
        _, data = input_and_graph_of(env, True, hdv_nodes=self.model.dims.hdv_nodes)
        with torch.no_grad():
            probs = self.model.get_action_and_value(data, greedy=True)[4]
        out = super().act(env)
        self.seen.append((probs, [out[a] for a in env.agents]))
        return out


def test_a_greedy_order_policy_ranks_the_agents_by_their_expected_level(tiny, tmp_path, scenario_dir):
    train(tiny, "I", 1.0, "hgrl_order", 0, tmp_path / "a", tmp_path / "scn", log=lambda s: None)
    model = make_controller(tiny, "hgrl_order", tmp_path / "a", "I", scenario_dir).model
    rows = {}
    for greedy_by in ("score", "level"):
        ctl = _Seen(model, True, name="hgrl_order", greedy_by=greedy_by)
        rows[greedy_by] = _episode(tiny, ctl, scenario_dir)
        many = [(p, x) for p, x in ctl.seen if len(x) >= 2]
        assert many  # steps with two or more agents to order
        for probs, x in ctl.seen:
            if greedy_by == "score":  # the expected level, a real number in [0, levels - 1]
                expected = probs @ torch.arange(tiny.hgrl_order.levels, dtype=probs.dtype)
                assert x == pytest.approx(expected.tolist()) and all(0.0 <= v <= 2.0 for v in x)
            else:  # the most probable level
                assert x == probs.argmax(dim=1).tolist()
        if greedy_by == "score":  # the policy tells agents apart: no step of two or more has all equal
            assert all(len(set(x)) > 1 for _, x in many)
    for row in rows.values():
        assert row["collisions"] == 0 and 0.0 <= row["resolver_diff_share"] <= 1.0
    assert LABELS["hgrl_order"] == "HGRL (order)"
