"""The planner's lookahead: the real episode's environment saves its SUMO state where the planner
branches, and a second libsumo process loads it and simulates each candidate ahead, so the real
simulation is never reloaded.

The lookahead is a model of the future, not a replay: SUMO's state files do not hold everything
(measured by `python -m hgrl.cli.bench planner`, which reports how far the lookahead of the
resolver's own action is from the real continuation of the same episode). What the environment
keeps in Python (the agents, their last executed actions, who was released into the box) is
handed to the second process with the state file; what SUMO drops on loading (subscriptions,
speed modes) is set again there.
"""

from __future__ import annotations

import multiprocessing as mp
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

from hgrl import scenario
from hgrl.config import Config, ConfigError
from hgrl.env import planning
from hgrl.env.core import IntersectionEnv
from hgrl.env.order_plan import NO_PLAN, Choice
from hgrl.env.state import EpisodeState, StepCounters
from hgrl.sim import LOAD_ARGS, SPEED_MODE_STOP, STATE_ARGS


class LookaheadFailed(RuntimeError):
    """The lookahead could not simulate a candidate (e.g. the saved state did not load): the
    episode ends with this error and no result row."""


@dataclass(frozen=True)
class Branch:
    """One candidate simulated ahead from the saved state."""

    total_s: float  # vehicle-seconds in the network or waiting for insertion over the lookahead
    arrived: int  # vehicles that left the network in it
    sim_s: float  # simulated seconds
    locked_up: bool  # the watchdog ended it: the candidate scores +inf


@dataclass
class PlannerCounters:
    """What the planner counts over an episode (its columns of the result row)."""

    branches: int = 0  # decision steps simulated ahead (more than one candidate)
    changed: int = 0  # of them, those where a candidate other than the resolver's was executed
    lookahead_sim_s: float = 0.0  # simulated seconds of every lookahead (all candidates)


def branch_score(branch: Branch) -> float:
    """The planner's score of a candidate: total time in the network or waiting for insertion
    over the lookahead, +inf if the watchdog ended it."""
    return float("inf") if branch.locked_up else branch.total_s


class PlannerEnv(IntersectionEnv):
    """The real episode of the planner: `IntersectionEnv` with its state saved at a branch and
    simulated ahead by a second libsumo process (started at the first branch of an episode)."""

    extra_sumo_args = STATE_ARGS

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._worker: _Worker | None = None
        self.planner_counters = PlannerCounters()

    def reset(self, seed: int | None = None, options: dict | None = None):
        self._stop_worker()
        self.planner_counters = PlannerCounters()
        out = super().reset(seed, options)
        episode_s = self.scn.horizon_s + self.cfg.episode.drain_max_s
        if self.cfg.planner.horizon_s > episode_s:
            self.close()
            raise ConfigError(
                f"planner.horizon_s: {self.cfg.planner.horizon_s:g} s is longer than the episode "
                f"({self.scn.horizon_s:g} s of demand + {self.cfg.episode.drain_max_s:g} s drain)"
            )
        return out

    def candidates(self, holdable: frozenset[str] | None) -> list[dict[str, int]]:
        """The planner's candidate joint actions at the current step (`planning.candidates`)."""
        acting = list(self.agents)
        committed, entering = self.occupying(acting, self.snapshot)
        p = self.cfg.planner
        return planning.candidates(
            acting,
            self.snapshot,
            self.conflicts,
            self.movement_lane,
            committed,
            entering,
            p.candidates,
            p.waiting_m,
            holdable,
            self.state.hold_released,
            self.priority(self.snapshot),
        )

    def lookahead(self, candidates: list[dict[str, int]]) -> list[Branch]:
        """Each candidate simulated `planner.horizon_s` ahead from the current state, the resolver
        alone after its first decision step."""
        return self._simulate([(c, NO_PLAN) for c in candidates], self.cfg.planner.horizon_s)

    def lookahead_plans(self, choices: list[Choice], horizon_s: float) -> list[Branch]:
        """Each of the order planner's choices (a passing order of platoons under an order rule)
        simulated `horizon_s` ahead from the current state, executed through the resolver as the
        real episode would execute it (`plan_actions`): the plan until its platoons have passed,
        the resolver alone under the rule after that (the order planner's lookahead)."""
        return self._simulate([(None, c) for c in choices], horizon_s)

    def _simulate(self, candidates: list[tuple[dict[str, int] | None, Choice]], horizon_s: float) -> list[Branch]:
        if self.sim is None or self.done:
            raise RuntimeError("lookahead: no running episode")
        if self._worker is None:
            self._worker = _Worker(self.cfg, self.scn, self.ssm)
        path = self._worker.dir / "state.xml"
        self.sim.save_state(path)
        branches = self._worker.run(path, self.state.copy(), candidates, horizon_s, self.snapshot.time_s)
        self.planner_counters.branches += 1
        self.planner_counters.lookahead_sim_s += sum(b.sim_s for b in branches)
        return branches

    def record_choice(self, k: int) -> None:
        """The planner executes candidate `k` of the last lookahead (0: the resolver's)."""
        self.planner_counters.changed += int(k != 0)

    def extra_row(self) -> dict[str, float | int]:
        c = self.planner_counters
        return {"planner_branches": c.branches, "planner_changed": c.changed, "lookahead_sim_s": c.lookahead_sim_s}

    def close(self) -> None:
        self._stop_worker()
        super().close()

    def _stop_worker(self) -> None:
        if self._worker is not None:
            self._worker.close()
            self._worker = None


class BranchEnv(IntersectionEnv):
    """The lookahead's environment, in the second process: loads a saved state with the real
    environment's Python state, then runs one candidate and the resolver alone after it."""

    extra_sumo_args = LOAD_ARGS

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._total_s = 0.0
        self._arrived = 0
        self._starting = False

    def _advance_until_agents(self) -> None:
        if not self._starting:  # starting: the saved state replaces whatever would be simulated
            super()._advance_until_agents()

    def branch(
        self, state_file: Path, state: EpisodeState, actions: dict[str, int] | None, choice: Choice, horizon_s: float
    ) -> Branch:
        """One candidate from the saved state: `actions` at the first step (None: those of
        `choice`), then `choice` executed through the resolver (NO_PLAN: the resolver alone)."""
        # A fresh SUMO per branch: loading a state into a simulation that has run past its time
        # inserts route-file vehicles twice (measured: 55 vehicles against the real 50 after 20 s);
        # a start costs about as much as a load.
        self._starting = True
        self.reset()
        self._starting = False
        self.sim.load_state(state_file)
        self.reader.subscribe(self.sim.vehicle_ids())  # SUMO drops subscriptions on loading
        self._restore(state)
        self.state.order_rule, self.state.order_plan = choice
        t0 = self.sim.time_s()
        self.state.end_s = min(state.end_s, t0 + horizon_s)
        self._total_s, self._arrived = 0.0, 0
        self.step(self.plan_actions() if actions is None else actions)
        while not self.done:
            self.step(self.plan_actions())
        return Branch(self._total_s, self._arrived, self.sim.time_s() - t0, self.counters.locked_up)

    def _restore(self, state: EpisodeState) -> None:
        """The real episode's Python state, its counters fresh, and what SUMO dropped on loading
        sent again: the agents' speed modes (their speeds follow in `step`) and the box's."""
        s = self.state = state.copy()
        s.counters = StepCounters()
        s.done = False
        s.commanded = {}
        for a in s.agents:
            if a not in s.released:
                self._set_speed_mode(a, SPEED_MODE_STOP)
        for a, mode in s.box_mode.items():
            self.sim.vehicle.setSpeedMode(a, mode)

    def _sim_step(self, decision: bool = False) -> None:
        super()._sim_step(decision)
        self._total_s += self.cfg.sumo.step_length_s * (self.sim.vehicle_count() + self.sim.pending_count())
        self._arrived += self.sim.arrived_number()


def _serve(conn, cfg: Config, scn: scenario.Scenario, ssm: bool, out_dir: str) -> None:
    """The second process: one `BranchEnv`, one request (state, candidates) at a time."""
    try:
        env = BranchEnv(cfg, scn, Path(out_dir) / "sumo", control=True, ssm=ssm)
    except Exception as err:  # reported to the real episode, which ends with it)
        conn.send(("error", f"the lookahead simulation did not start: {type(err).__name__}: {err}"))
        return
    conn.send(("ready", None))
    while True:
        msg = conn.recv()
        if msg is None:
            break
        state_file, state, candidates, horizon_s = msg
        try:
            branches = [env.branch(Path(state_file), state, a, choice, horizon_s) for a, choice in candidates]
            conn.send(("ok", branches))
        except Exception as err:
            conn.send(("error", f"{type(err).__name__}: {err}"))
    env.close()


class _Worker:
    """The second libsumo process of one episode and the folder of its state file and outputs.
    Spawned, not forked: this process holds the real simulation (hgrl.sim.worker_context)."""

    def __init__(self, cfg: Config, scn: scenario.Scenario, ssm: bool):
        ctx = mp.get_context("spawn")
        self.dir = Path(tempfile.mkdtemp(prefix="hgrl-lookahead-"))
        self.conn, child = ctx.Pipe()
        self.proc = ctx.Process(target=_serve, args=(child, cfg, scn, ssm, str(self.dir)), daemon=True)
        self.proc.start()
        child.close()
        self._receive("start")

    def run(
        self,
        state_file: Path,
        state: EpisodeState,
        candidates: list[tuple[dict[str, int] | None, Choice]],
        horizon_s: float,
        time_s: float,
    ) -> list[Branch]:
        self.conn.send((str(state_file), state, candidates, horizon_s))
        return self._receive(f"t = {time_s:g} s")

    def _receive(self, where: str):
        try:
            kind, payload = self.conn.recv()
        except EOFError:
            self.proc.join(5)
            raise LookaheadFailed(
                f"lookahead at {where}: the lookahead process ended (exit code {self.proc.exitcode})"
            ) from None
        if kind == "error":
            raise LookaheadFailed(f"lookahead at {where}: {payload}")
        return payload

    def close(self) -> None:
        try:
            self.conn.send(None)
        except (BrokenPipeError, OSError):
            pass
        self.proc.join(10)
        if self.proc.is_alive():
            self.proc.kill()
            self.proc.join()
        self.conn.close()
        shutil.rmtree(self.dir, ignore_errors=True)
