"""The lookahead planner: its candidates' invariant on random snapshots, its bad input, and on a
short real scenario: the resolver's row with the resolver's action alone, determinism, the
candidate it executes against the branches of its lookahead scored here, and a failed
lookahead."""

from __future__ import annotations

import dataclasses
import itertools
import math

import numpy as np
import pytest

from hgrl import config
from hgrl.baselines.planner import Planner
from hgrl.baselines.rules import ResolverOnly
from hgrl.config import ConfigError
from hgrl.controllers import CLAIRVOYANT_CONTROLLERS, make_controller
from hgrl.env import planning
from hgrl.env.lookahead import LookaheadFailed, PlannerEnv
from hgrl.env.order_plan import NO_PLAN
from hgrl.env.resolver import resolve
from hgrl.env.state import GO, STOP, Snapshot
from hgrl.episode import run_episode
from hgrl.methods import CLAIRVOYANT, LABELS
from hgrl.metrics import METRICS, PLANNER_METRICS
from tests.test_resolver import CMAP, LANE, MOVES, _vehicle

HORIZON_S = 40.0  # demand of the short episodes [s]


def test_candidates_invariant_on_random_snapshots():
    rng = np.random.default_rng(1)
    branched = 0
    for _ in range(2000):
        n = int(rng.integers(1, 14))
        vehicles = {
            f"v{k}": _vehicle(rng, str(rng.choice(MOVES)), bool(rng.random() < 0.2), bool(rng.random() < 0.8))
            for k in range(n)
        }
        acting = [v for v, st in vehicles.items() if st.inbound and st.is_cav]
        committed = {a for a in acting if rng.random() < 0.2}
        entering = {v for v, st in vehicles.items() if st.inbound and v not in acting and rng.random() < 0.3}
        released = {a for a in acting if rng.random() < 0.1}
        waits = {LANE[m]: float(rng.uniform(0, 100)) for m in MOVES}
        snap = Snapshot(0.0, vehicles, dict.fromkeys(waits, 1), waits)
        args = (acting, snap, CMAP, LANE, committed, entering)
        cands = planning.candidates(*args, ("resolver", "hold_each"), 30.0, None, released)
        assert cands[0] == dict.fromkeys(acting, GO)
        assert planning.candidates(*args, ("resolver",), 30.0, None, released) == cands[:1]
        executed = [resolve(c, *args)[0] for c in cands]
        for a, b in itertools.combinations(executed, 2):
            assert a != b  # no two candidates execute the same action
        for c in cands[1:]:
            held = {a for a in acting if c[a] == STOP}
            assert held and len({vehicles[a].movement for a in held}) == 1  # one movement held back
            assert not held & (committed | released)
        branched += len(cands) > 1
    assert branched > 100  # the hold candidates were exercised


def test_best_prefers_the_resolver_on_ties():
    assert planning.best([3.0, 3.0, 5.0]) == 0
    assert planning.best([3.0, 2.0, 2.0]) == 1
    with pytest.raises(ValueError):
        planning.best([])


def test_planner_is_one_registry_entry():
    assert tuple(CLAIRVOYANT_CONTROLLERS) == CLAIRVOYANT
    assert all(c in LABELS for c in CLAIRVOYANT)
    assert not set(PLANNER_METRICS) & set(METRICS)


@pytest.mark.parametrize(
    "changes, key",
    [
        ({"horizon_s": 0.0}, "planner.horizon_s"),
        ({"horizon_s": 5000.0}, "planner.horizon_s"),
        ({"candidates": []}, "planner.candidates"),
        ({"candidates": ["hold_each"]}, "planner.candidates"),
        ({"candidates": ["resolver", "everything"]}, "planner.candidates"),
        ({"waiting_m": 0.0}, "planner.waiting_m"),
        ({"penetrations": ()}, "planner.penetrations"),
        ({"penetrations": (1.0, 0.65)}, "planner.penetrations"),  # not a rate of scenario.penetrations
        ({"penetrations": (1.5,)}, "planner.penetrations"),
    ],
)
def test_bad_planner_params_name_the_key(cfg, changes, key):
    with pytest.raises(ConfigError, match=f"^{key}:") as err:
        cfg.replace("planner", **changes)
    assert "\n" not in str(err.value)


def test_movements_of_another_intersection(cfg, scenario_dir):
    on_ii = cfg.replace("planner", movements={"II": ("E-L", "S-L")})
    with pytest.raises(ConfigError, match=r"^planner.movements: no movements for intersection I \(given for II\)$"):
        make_controller(on_ii, "planner", None, "I", scenario_dir)
    of_i = cfg.replace("planner", movements={"II": ("N-L",)})
    with pytest.raises(ConfigError, match=r"^planner.movements.II: 'N-L' is not a movement of intersection II"):
        make_controller(of_i, "planner", None, "II", scenario_dir)
    right = cfg.replace("planner", movements={"I": ("N-R",)})
    with pytest.raises(ConfigError, match=r"^planner.movements.I: 'N-R' is a right turn"):
        make_controller(right, "planner", None, "I", scenario_dir)
    assert make_controller(cfg.replace("planner", movements={"I": ("N-L",)}), "planner", None, "I", scenario_dir)


def test_horizon_longer_than_a_short_episode(cfg, scenario_dir):
    long = cfg.replace("planner", horizon_s=200.0)  # the episode of demand 40 s + drain 120 s is shorter
    with pytest.raises(ConfigError, match=r"^planner.horizon_s: 200 s is longer than the episode"):
        run_episode(long, Planner(long, "I", scenario_dir), "I", 900, 1.0, 0, HORIZON_S, scenario_dir, ssm=False)


def _episode(cfg, controller, scenario_dir, ssm=False):
    return run_episode(cfg, controller, "I", 1200, 1.0, 0, HORIZON_S, scenario_dir, ssm=ssm)[0]


def test_resolver_action_alone_reproduces_the_resolver_row(cfg, scenario_dir):
    alone = cfg.replace("planner", candidates=("resolver",))
    row = _episode(alone, Planner(alone, "I", scenario_dir), scenario_dir, ssm=True)
    ref = _episode(cfg, ResolverOnly(), scenario_dir, ssm=True)
    assert {k: v for k, v in row.items() if k not in (*PLANNER_METRICS, "controller")} == {
        k: v for k, v in ref.items() if k != "controller"
    }
    assert set(METRICS) <= set(row)
    assert (row["planner_branches"], row["lookahead_sim_s"]) == (0, 0.0)
    assert row["controller"] == "planner" and "planner_branches" not in ref


class RecordingEnv(PlannerEnv):
    """The planners' real episode, keeping every lookahead: its candidates and their branches, and
    for the first `alone` lookaheads each candidate simulated again on its own from the same state
    (the planner's counters left as they were, so the episode's row is the planner's own)."""

    alone = 2

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.looked: list[tuple[list, list]] = []  # (candidates, branches) per lookahead
        self.each_alone: list[list] = []  # per re-checked lookahead: each candidate's branch alone

    def _simulate(self, candidates, horizon_s):
        branches = super()._simulate(candidates, horizon_s)
        self.looked.append((candidates, branches))
        if len(self.each_alone) < self.alone:
            kept = dataclasses.replace(self.planner_counters)
            self.each_alone.append([super(RecordingEnv, self)._simulate([c], horizon_s)[0] for c in candidates])
            self.planner_counters = kept
        return branches


def lowest_total_time(branches) -> int:
    """The candidate the planners' docstrings say they execute, computed here from the branches
    alone: the least total time in the network or waiting for insertion, a locked-up branch never
    (+inf), ties to the earliest candidate (the resolver's, or no plan)."""
    scores = [math.inf if b.locked_up else b.total_s for b in branches]
    return min(k for k, s in enumerate(scores) if s == min(scores))


def check_lookaheads(env: RecordingEnv) -> None:
    """Each candidate's branch in a lookahead is the one it gives simulated alone (the candidates
    are evaluated apart from each other)."""
    assert len(env.each_alone) == min(env.alone, len(env.looked))
    for (_, branches), alone in zip(env.looked, env.each_alone, strict=False):
        assert alone == branches


class _Watched(Planner):
    """The shipped planner, its lookaheads recorded (`RecordingEnv`) with the action it executes."""

    env_class = RecordingEnv

    def act(self, env):
        self.steps, self.env = getattr(self, "steps", []), env
        before = len(env.looked)
        action = super().act(env)
        self.steps.append((env.looked[before:], action))
        return action


def test_planner_executes_its_best_candidate_and_is_deterministic(cfg, scenario_dir):
    """At each decision step with a lookahead, the shipped planner executes the candidate of the
    least total time in its lookahead (`lowest_total_time`, ties to the resolver's own action);
    at the first two, each candidate simulated again alone gives the branch it was scored by; the
    row counts these steps and those it departed from the resolver's action; the same episode
    again gives the same row."""
    short = cfg.replace("planner", horizon_s=20.0)  # 10 s ahead: the resolver's action is never beaten
    planner = _Watched(short, "I", scenario_dir)
    row = _episode(short, planner, scenario_dir)
    chosen = []
    for looked, action in planner.steps:
        assert len(looked) <= 1  # one lookahead a step at most
        if looked:
            ((candidates, branches),) = looked
            actions = [a for a, _ in candidates]
            assert actions[0] == dict.fromkeys(action, GO) and len(actions) >= 2  # the resolver's own first
            assert all(choice == NO_PLAN for _, choice in candidates)
            k = lowest_total_time(branches)
            assert action == actions[k]
            chosen.append(k)
        else:
            assert action == dict.fromkeys(action, GO)  # nothing to branch on: the resolver's action
    assert chosen and row["planner_branches"] == len(chosen)
    assert row["planner_changed"] == sum(k != 0 for k in chosen) > 0  # the choice mattered somewhere
    check_lookaheads(planner.env)
    assert row["lookahead_sim_s"] >= 20.0 * 2 * row["planner_branches"]
    assert row["collisions"] == 0 and row["locked_up"] == 0
    assert set(PLANNER_METRICS) <= set(row)
    again = _episode(short, Planner(short, "I", scenario_dir), scenario_dir)
    assert again == row


class CorruptEnv(PlannerEnv):
    """Saves a state SUMO cannot read back (the file cut short): each planner's lookahead fails."""

    def _simulate(self, candidates, horizon_s):
        save = self.sim.save_state

        def cut(path):
            save(path)
            text = path.read_text()
            path.write_text(text[: len(text) // 2])

        self.sim.save_state = cut
        return super()._simulate(candidates, horizon_s)


def test_failed_lookahead_ends_the_episode_with_a_clear_error(cfg, scenario_dir):
    planner = Planner(cfg, "I", scenario_dir)
    planner.env_class = CorruptEnv
    with pytest.raises(LookaheadFailed, match="cannot load the saved state"):
        _episode(cfg, planner, scenario_dir)


def test_params_yaml_has_the_planner_section():
    cfg = config.load(config.Path(__file__).resolve().parent.parent / "params.yaml")
    assert cfg.planner.candidates[0] == "resolver" and cfg.planner.horizon_s > 0
