"""The PettingZoo environment: API, the conflict resolver, and the reward terms."""

from __future__ import annotations

import itertools
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from hgrl import sim
from hgrl.env.core import IntersectionEnv
from hgrl.env.resolver import BOX_OCCUPIED, YIELD_PRIORITY
from hgrl.env.reward import reward_terms, total_reward
from hgrl.env.state import GO, SPEED_LIMIT_MPS, STOP

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture
def make_env(cfg, build, tmp_path):
    envs = []

    def _make(cfg=cfg, **kw):
        env = IntersectionEnv(cfg, build(**kw), output_dir=tmp_path / f"sumo{len(envs)}")
        envs.append(env)
        return env

    yield _make
    for env in envs:
        env.close()


@pytest.mark.filterwarnings("error")  # the API test reports most mistakes as warnings
def test_parallel_api(make_env):
    env = make_env(intersection="I", demand=600, penetration=0.5, seed=1)
    env.action_space("any").seed(0)  # one space object for all agents: the test's random actions are seeded
    parallel_api_test(env, num_cycles=300)


def test_observation_layout(make_env):
    env = make_env(intersection="I", demand=900, penetration=1.0, seed=0)
    obs, infos = env.reset()
    assert env.agents and set(obs) == set(env.agents)
    # ego {x, y, speed, acc} + (queue, wait) for each of the 12 inbound lanes
    assert env.obs_dim == 4 + 2 * 12
    a = env.agents[0]
    st = env.snapshot.vehicles[a]
    assert obs[a].shape == (env.obs_dim,) and obs[a].dtype == np.float32
    assert obs[a][0] == pytest.approx(st.x_m / 130.0)
    assert obs[a][2] == pytest.approx(st.speed_mps / SPEED_LIMIT_MPS)
    assert st.dist_m <= env.cfg.env.control_zone_m and st.movement in env.agent_movements
    assert infos[a]["movement"] == st.movement


def test_right_turns_are_agents_only_when_asked(cfg, make_env):
    default = make_env(intersection="I", demand=900, penetration=1.0, seed=0)
    assert not any(m.endswith("-R") for m in default.agent_movements)
    assert all(".".join(a.split(".")[:-1])[-1] != "R" for a in default.possible_agents)
    on = make_env(cfg=cfg.replace("env", right_turn_agents=True), demand=900, penetration=1.0, seed=0)
    assert {m for m in on.agent_movements if m.endswith("-R")} == {"N-R", "E-R", "S-R", "W-R"}


def _conflicting_pairs_in_box(env):
    box = {v.movement for v in env.snapshot.vehicles.values() if v.in_box}
    return [(a, b) for a, b in itertools.combinations(sorted(box), 2) if b in env.conflicts[a]]


@pytest.mark.parametrize(("intersection", "source"), [("I", "paper"), ("I", "derived"), ("II", "derived")])
def test_resolver_keeps_conflicting_movements_apart_when_everyone_goes(cfg, make_env, intersection, source):
    env = make_env(
        cfg=cfg.replace("env", conflict_source=source),
        intersection=intersection,
        demand=1200,
        penetration=1.0,
        seed=0,
        horizon_s=300,
    )
    env.reset()
    seen_box, violations, overrides = set(), [], 0
    while not env.done:
        _, _, _, _, infos = env.step(dict.fromkeys(env.agents, GO))
        overrides += sum(1 for i in infos.values() if i.get("override"))
        seen_box |= {v.movement for v in env.snapshot.vehicles.values() if v.in_box}
        violations += _conflicting_pairs_in_box(env)
    assert violations == []
    assert overrides == env.counters.overrides > 0  # the resolver did act, and was counted
    assert len(seen_box) >= 4  # many movements used the box over the episode


def test_longest_waiting_movement_goes_first(make_env, make_state, make_snapshot):
    env = make_env(intersection="I")
    # N-S and E-S conflict; W-S conflicts with N-S but not E-S... use three Go agents:
    snap = make_snapshot(
        env,
        {"a": make_state("N-S", 1.0), "b": make_state("E-S", 1.0), "c": make_state("S-S", 1.0)},
        {"N-S": 5.0, "E-S": 20.0, "S-S": 1.0},
    )
    executed, reasons = env.resolve({"a": GO, "b": GO, "c": GO}, ["a", "b", "c"], snap)
    # E-S waited longest and goes; N-S and S-S both conflict with E-S and yield.
    assert executed == {"a": STOP, "b": GO, "c": STOP}
    assert reasons == {"a": YIELD_PRIORITY, "b": None, "c": YIELD_PRIORITY}
    # N-S and S-S do not conflict: without E-S both go
    executed, reasons = env.resolve({"a": GO, "b": STOP, "c": GO}, ["a", "b", "c"], snap)
    assert executed == {"a": GO, "b": STOP, "c": GO} and set(reasons.values()) == {None}


def test_go_into_an_occupied_box_becomes_stop(make_env, make_state, make_snapshot):
    env = make_env(intersection="I")
    snap = make_snapshot(
        env,
        {"a": make_state("N-L", 2.0), "b": make_state("N-S", 2.0), "h": make_state("S-S", 0.0, speed=8.0, in_box=True)},
        {"N-L": 30.0},
    )
    executed, reasons = env.resolve({"a": GO, "b": GO}, ["a", "b"], snap)
    assert executed == {"a": STOP, "b": GO}  # S-S conflicts with N-L, not with N-S
    assert reasons == {"a": BOX_OCCUPIED, "b": None}


def test_a_committed_agent_keeps_its_go_and_holds_the_box(make_env, make_state, make_snapshot):
    env = make_env(intersection="I")
    env.state.executed = {"a": GO}
    # 10 m/s at 3 m from the line cannot stop with 4.5 m/s^2: it counts as in the box
    snap = make_snapshot(env, {"a": make_state("E-S", 3.0, speed=10.0), "b": make_state("N-S", 1.0)}, {"N-S": 50.0})
    executed, reasons = env.resolve({"a": GO, "b": GO}, ["a", "b"], snap)
    assert executed == {"a": GO, "b": STOP} and reasons["b"] == BOX_OCCUPIED


def test_reward_terms_by_hand(cfg):
    rc = cfg.reward
    # Go with lane wait 0.5, speed 6.945 m/s (half the limit), acc from -1.0 to 2.55 m/s^2
    terms = reward_terms(rc, 0.5, GO, False, 6.945, 2.55, -1.0)
    assert terms["r_w"] == 0.5
    assert terms["r_v"] == pytest.approx(0.5, abs=1e-4)
    assert terms["p_j"] == pytest.approx(3.55 / 7.1)
    assert terms["p_c"] == 0.0
    # r = 1.0 * 0.5 + 0.3 * 0.5 - 1.0 * 0.5 + 0
    assert total_reward(rc, terms) == pytest.approx(0.15, abs=1e-4)
    # an overridden Go executes as Stop: -wait and the conflict penalty
    terms = reward_terms(rc, 0.25, STOP, True, 0.0, 0.0, 0.0)
    assert terms == {"r_w": -0.25, "r_v": 0.0, "p_j": 0.0, "p_c": -1.0, "r_team": -0.0}
    assert total_reward(rc, terms) == pytest.approx(-1.25)
    # the cooperative term: off by default, else its weight times the crossing queues' wait
    terms = reward_terms(rc, 0.25, STOP, False, 0.0, 0.0, 0.0, team_wait=0.4)
    assert terms["r_team"] == -0.4 and total_reward(rc, terms) == pytest.approx(-0.25)
    team = cfg.replace("reward", w_team=2.0).reward
    assert total_reward(team, terms) == pytest.approx(-0.25 - 0.8)


def test_env_reports_the_terms_it_rewards(make_env):
    env = make_env(intersection="I", demand=1200, penetration=1.0, seed=0, horizon_s=200)
    env.reset()
    checked = 0
    while not env.done and checked < 200:
        before = env.snapshot
        acting = list(env.agents)
        _, rewards, _, _, infos = env.step(dict.fromkeys(acting, GO))
        for a in acting:
            parts = infos[a]["reward_terms"]
            # eq. 4 with the paper's weights w_w = 1.0, w_v = 0.3, w_j = -1.0
            assert rewards[a] == pytest.approx(parts["r_w"] + 0.3 * parts["r_v"] - parts["p_j"] + parts["p_c"])
            w = min(env.movement_wait_s(before.vehicles[a].movement, before) / 60.0, 1.0)
            assert parts["r_w"] == pytest.approx(w if infos[a]["executed"] == GO else -w)
            assert parts["p_c"] == (-1.0 if infos[a]["override"] else 0.0)
            crossing = env.conflicts[before.vehicles[a].movement]
            assert -1.0 <= parts["r_team"] <= 0.0 and (crossing or parts["r_team"] == 0.0)
            after = env.snapshot.vehicles.get(a)
            if after is not None and a not in env.finished:
                assert parts["r_v"] == pytest.approx(after.speed_mps / SPEED_LIMIT_MPS)
            checked += 1
    assert checked >= 100


def test_a_stop_held_past_the_bound_is_released(cfg, make_env):
    """Every agent always chooses Stop: an agent standing env.max_hold_s is released and crosses
    through the resolver, with no conflict penalty for a Go it did not choose."""
    env = make_env(cfg=cfg.replace("env", max_hold_s=5.0), intersection="I", demand=600, penetration=1.0, seed=3)
    env.reset()
    released, crossed = set(), set()
    while not env.done and env.sim.time_s() < 100:
        before = env.snapshot
        _, _, terms, _, infos = env.step(dict.fromkeys(env.agents, STOP))
        for a, info in infos.items():
            if "chosen" not in info:
                continue
            assert info["chosen"] == STOP and info["override"] is None and info["reward_terms"]["p_c"] == 0.0
            if info["released"] and a not in released:
                released.add(a)
                assert before.vehicles[a].waiting_s >= 5.0  # stood the bound out first
            if info["executed"] == GO:
                assert a in released
            if terms[a]:
                crossed.add(a)
    assert released and crossed and crossed <= released
    assert env.counters.hold_releases == len(released)


_HASH_SEED_EPISODE = """
import sys
from hgrl import config, scenario
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO
cfg = config.load(sys.argv[1]).replace("episode", horizon_s=100.0, warmup_s=10.0, drain_max_s=0.0)
env = IntersectionEnv(cfg, scenario.build(cfg, "I", 1200.0, 1.0, 0, out_dir=sys.argv[2]), output_dir=sys.argv[3])
env.reset()
while not env.done:
    _, rewards, _, _, infos = env.step(dict.fromkeys(env.agents, GO))
    for a in sorted(rewards):
        print(a, repr(rewards[a]), repr(infos[a].get("reward_terms")))
env.close()
"""


def test_rewards_do_not_depend_on_the_hash_seed(tmp_path):
    """Python randomises the iteration order of sets of strings per process (PYTHONHASHSEED), and
    forked workers inherit the parent's: no reward may depend on it (a float sum over a set of
    movements in hash order would)."""
    procs = []
    for hash_seed in ("1", "2"):
        d = tmp_path / hash_seed
        cmd = [sys.executable, "-c", _HASH_SEED_EPISODE, str(ROOT / "params.yaml"), str(d / "scn"), str(d / "out")]
        env = {**os.environ, "PYTHONHASHSEED": hash_seed}
        procs.append(
            subprocess.Popen(cmd, cwd=ROOT, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        )
    (out1, err1), (out2, _) = (p.communicate(timeout=300) for p in procs)
    assert procs[0].returncode == 0, err1
    assert len(out1.splitlines()) > 500 and "r_team" in out1
    assert out1 == out2


def test_second_simulation_in_one_process_is_refused(make_env):
    env = make_env(intersection="I")
    env.reset()
    with pytest.raises(sim.SimulationAlreadyRunning, match="already running"):
        sim.Simulation(["sumo"])
    env.close()
    env.reset()  # after close a new one may start
    assert env.sim is not None
