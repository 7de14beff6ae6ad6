"""The environment's hot path changes nothing it computes: short real episodes of every environment
(Stop/Go with the resolver, a hold-releasing random policy, right-turn agents, observation faults,
Yan's accelerations, the planner's lookahead) give the same result rows and the same step-by-step
trace (observations, rewards, executed actions, override reasons, graph inputs) as the stored
expectation, which was written by the environment before its hot path was rewritten (and written
again, once, when a committed agent's Stop came to run as Go: a change of what the resolver
executes, made after the hot path was shown to change nothing)."""

from __future__ import annotations

import dataclasses
import hashlib
import pickle

import numpy as np
import pytest
import yaml

from hgrl.baselines.planner import Planner
from hgrl.baselines.rules import ResolverOnly
from hgrl.baselines.yan import YanEnv
from hgrl.env.core import IntersectionEnv
from hgrl.env.lookahead import BranchEnv, PlannerEnv
from hgrl.env.state import GO, EpisodeState
from hgrl.episode import BaseController, run_episode
from hgrl.sim import STATE_ARGS

pytestmark = pytest.mark.xdist_group("hot_path")


class RandomStopGo(BaseController):
    """Go with probability `p_go`, drawn per agent in the env's agent order; records a digest of
    every step's observations, rewards, infos and graph input."""

    name = "random"

    def __init__(self, seed: int, p_go: float = 0.6, env_class: type[IntersectionEnv] = IntersectionEnv, n: int = 2):
        self.rng = np.random.default_rng(seed)
        self.p_go = p_go
        self.env_class = env_class
        self.n = n  # actions: 0..n-1 (2: Stop/Go; Yan's accelerations)
        self.trace = hashlib.sha256()
        self.steps = 0
        self.parts: dict[str, hashlib._Hash] = {}  # the current chunk's digest of each part of the trace
        self.chunks: list[dict[str, str]] = []

    def act(self, env):
        inp = env.graph_input(hdv_nodes=True)
        self._add(inp.ids, inp.movements, inp.xy_m, inp.features, inp.agent, part="graph")
        draws = self.rng.random(len(env.agents))
        if self.n == 2:
            return {a: int(d < self.p_go) for a, d in zip(env.agents, draws, strict=True)}
        return {a: int(d * self.n) for a, d in zip(env.agents, draws, strict=True)}

    def observe(self, env, result):
        obs, rewards, terms, truncs, infos = result
        self.steps += 1
        for a in sorted(obs):
            info = infos[a]
            self._add(a, obs[a], part="observation")
            self._add(rewards[a], part="reward")
            self._add(terms[a], truncs[a], part="done")
            self._add(
                info.get("chosen"), info.get("executed"), info.get("override"), info.get("released"), part="action"
            )
            self._add(sorted((info.get("reward_terms") or {}).items()), part="reward")
        self._add(env.agents, env.snapshot.time_s, sorted(env.snapshot.queue_veh.items()), part="queues")
        self._add(sorted(env.snapshot.queue_wait_s.items()), part="queues")
        if self.steps % CHUNK == 0:
            self._close_chunk()

    def _add(self, *values, part: str) -> None:
        """Feed the values to the episode's digest, and to the current chunk's digest of `part`."""
        hasher = self.parts.setdefault(part, hashlib.sha256())
        for v in values:
            if isinstance(v, np.ndarray):
                v = np.round(v.astype(np.float64), 9).tolist()
            elif isinstance(v, float):
                v = round(v, 9)
            self.trace.update(repr(v).encode())
            hasher.update(repr(v).encode())

    def _close_chunk(self) -> None:
        first = len(self.chunks) * CHUNK + 1
        self.chunks.append(
            {"steps": f"{first}-{self.steps}", **{k: h.hexdigest()[:12] for k, h in sorted(self.parts.items())}}
        )
        self.parts = {}

    def digests(self) -> list[dict[str, str]]:
        """Per chunk of CHUNK steps, a short digest of each part of the trace (the last chunk closed)."""
        if self.parts:
            self._close_chunk()
        return self.chunks


CHUNK = 100  # steps per chunk of the trace's part digests


def first_difference(stored: list[dict[str, str]], now: list[dict[str, str]]) -> str:
    """Where a trace first changed: the chunk's steps and the parts that differ."""
    for old, new in zip(stored, now, strict=False):
        parts = sorted(k for k in {*old, *new} - {"steps"} if old.get(k) != new.get(k))
        if parts or old["steps"] != new["steps"]:
            return f"steps {old['steps']} (now {new['steps']}): {', '.join(parts) or 'the step count'}"
    return f"after the stored {len(stored)} chunks: the episode has {len(now)}"


def _row(row: dict) -> dict:
    return {
        k: round(v, 6) if isinstance(v, float) else v
        for k, v in row.items()
        if k not in ("sumo_version", "hgrl_version")
    }


CASES = {
    # name: (params changes, controller factory, intersection, demand, penetration, seed)
    "resolver_I_900_p07": ({}, lambda: ResolverOnly(), "I", 900, 0.7, 3),
    "random_I_1200_p10": ({}, lambda: RandomStopGo(1, p_go=0.5), "I", 1200, 1.0, 4),
    "random_II_900_p06": ({}, lambda: RandomStopGo(2, p_go=0.7), "II", 900, 0.6, 5),
    "right_turns_I_900_p08": (
        {"env": {"right_turn_agents": True}},
        lambda: RandomStopGo(3, p_go=0.8),
        "I",
        900,
        0.8,
        6,
    ),
    "faults_I_900_p07": (
        {"faults": {"position_noise_m": 1.0, "speed_noise_mps": 0.5, "delay_steps": 1, "loss_prob": 0.3}},
        lambda: RandomStopGo(4, p_go=0.7),
        "I",
        900,
        0.7,
        7,
    ),
    "hdv_variability_I_900_p06": (
        {"faults": {"hdv_variability": True}},
        lambda: RandomStopGo(5, p_go=0.7),
        "I",
        900,
        0.6,
        8,
    ),
    "yan_I_900_p10": ({}, lambda: RandomStopGo(6, env_class=YanEnv, n=3), "I", 900, 1.0, 9),
}


def _changed(cfg, changes: dict):
    for section, keys in changes.items():
        cfg = cfg.replace(section, **keys)
    return cfg


@pytest.mark.parametrize("case", sorted(CASES))
def test_episode_rows_and_traces_are_unchanged(cfg, scenario_dir, data_regression, original_datadir, request, case):
    """Each case's episode row, and the digest of its whole trace (observations, rewards, actions,
    the graph input, the queues of every step) as stored. Where the trace changed, the failure
    names the first chunk of steps that differs and its parts (`trace_parts`)."""
    changes, make, intersection, demand, penetration, seed = CASES[case]
    controller = make()
    row, _ = run_episode(
        _changed(cfg, changes), controller, intersection, demand, penetration, seed, scenario_dir=scenario_dir
    )
    out = {"row": _row(row)}
    if isinstance(controller, RandomStopGo):
        assert controller.steps > 20  # the trace covers a real episode
        out["steps"] = controller.steps
        out["trace_sha256"] = controller.trace.hexdigest()
        out["trace_parts"] = controller.digests()
        stored = original_datadir / f"{request.node.name.replace('[', '_').replace(']', '_')}.yml"
        if stored.exists() and not request.config.getoption("force_regen"):
            old = yaml.safe_load(stored.read_text())
            if old.get("trace_sha256") != out["trace_sha256"]:
                pytest.fail(
                    f"the episode's trace changed, first at {first_difference(old['trace_parts'], out['trace_parts'])}"
                )
    data_regression.check(out)


class _TracedPlanner(Planner):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.trace = hashlib.sha256()

    def observe(self, env, result):
        super().observe(env, result)
        _, rewards, _, _, infos = result
        for a in sorted(rewards):
            self.trace.update(repr((a, round(rewards[a], 9), infos[a].get("executed"))).encode())


def test_the_planner_episode_is_unchanged(cfg, scenario_dir, data_regression):
    short = cfg.replace("episode", horizon_s=60.0, drain_max_s=60.0).replace("planner", horizon_s=10.0)
    planner = _TracedPlanner(short, "I", scenario_dir)
    assert planner.env_class is PlannerEnv
    row, _ = run_episode(short, planner, "I", 1125, 1.0, seed=10, scenario_dir=scenario_dir)
    assert row["planner_branches"] > 0  # the lookahead ran
    data_regression.check({"row": _row(row), "trace_sha256": planner.trace.hexdigest()})


@dataclasses.dataclass
class _ExtendedState(EpisodeState):
    """The episode state with a field added (as a later change would add one)."""

    probe: list[str] = dataclasses.field(default_factory=list)


def test_a_field_added_to_the_episode_state_travels_through_the_lookahead(cfg, build, tmp_path):
    """`reset` starts a fresh state, and the lookahead's second environment restores the real
    one's whole (through the pickling of the pipe), every field, the new one too."""
    scn = build(intersection="I", demand=900, penetration=1.0, seed=11)
    real = IntersectionEnv(cfg, scn, tmp_path / "real")
    real.extra_sumo_args = STATE_ARGS
    real.reset()
    for _ in range(15):
        real.step(dict.fromkeys(real.agents, GO))
    assert real.agents and real.state.executed  # a state worth exporting
    state_file = tmp_path / "state.xml"
    real.sim.save_state(state_file)
    exported = pickle.loads(pickle.dumps(_ExtendedState(**vars(real.state), probe=["travels"]).copy()))
    real.close()

    branch = BranchEnv(cfg, scn, tmp_path / "branch")
    try:
        branch.branch(state_file, exported, dict.fromkeys(exported.agents, GO), (None, ()), horizon_s=2.0)
        restored = branch.state
        assert isinstance(restored, _ExtendedState) and restored.probe == ["travels"]
        assert restored.finished >= exported.finished and restored.end_s <= exported.end_s
        branch.reset()
        fresh = branch.state  # reset starts afresh
        assert (
            type(fresh) is EpisodeState and not fresh.executed and not fresh.finished and fresh.counters.decisions == 0
        )
    finally:
        branch.close()


class _EveryStepEnv(IntersectionEnv):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **{**kwargs, "read_every_step": True})


def test_reading_every_step_whole_changes_nothing(cfg, scenario_dir, datadir):
    """A recorded episode reads every step whole (exit lanes too): the same episode as ever."""

    controller = RandomStopGo(1, p_go=0.5, env_class=_EveryStepEnv)
    row, _ = run_episode(cfg, controller, "I", 1200, 1.0, 4, scenario_dir=scenario_dir)
    stored = yaml.safe_load((datadir / "test_episode_rows_and_traces_are_unchanged_random_I_1200_p10_.yml").read_text())
    assert _row(row) == stored["row"]
    assert controller.trace.hexdigest() == stored["trace_sha256"]
