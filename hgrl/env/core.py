"""PettingZoo ParallelEnv of one intersection: agents are the CAVs in the control zone (SPEC section 3).

The facade and the episode's lifecycle. Its parts: `hgrl.env.reader` turns a SUMO step into a
`Snapshot`, `hgrl.env.execution` executes the agents' actions (resolver, hold bound, speed
commands, the box), `hgrl.env.reward` rewards them, `hgrl.env.features` observes; everything
the episode keeps in Python is one `EpisodeState` (`env.state`).

What a controller may read, besides the PettingZoo API: `snapshot` (the current step's traffic,
the truth), `policy_snapshot(agents)` (what the policy sees of it), `graph_input(...)`,
`conflicts` (movement -> conflicting movements), `movement_lane`, `cfg` and `counters`.
"""

from __future__ import annotations

import functools
from pathlib import Path

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from hgrl import conflicts, scenario
from hgrl.config import Config
from hgrl.env import faults, features
from hgrl.env.execution import ExecutionLayer
from hgrl.env.features import GraphInput
from hgrl.env.reader import SnapshotReader, route_file_vehicles
from hgrl.env.reward import CrossingLanes, agent_reward
from hgrl.env.state import STOP, EpisodeState, Snapshot, StepCounters
from hgrl.sim import SPEED_MODE_STOP, Simulation, episode_args


class IntersectionEnv(ExecutionLayer, ParallelEnv):
    """Stop/Go decisions of the CAVs in the control zone of one SUMO intersection.

    With `control=False` no vehicle is an agent: SUMO drives everything (the TL and NoTL
    baselines run through the same episode loop). Steps in which no CAV is in the control
    zone are simulated inside `reset`/`step` without returning, so every returned step has
    at least one agent or ends the episode. With `read_every_step` every SUMO step is read
    whole, exit lanes included (a recorded episode's map; the same episode either way).
    """

    metadata = {"name": "hgrl_intersection_v0", "render_modes": []}
    has_resolver = True  # Go/Stop executed through the conflict resolver
    extra_sumo_args: tuple[str, ...] = ()  # appended to SUMO's command line (a subclass's needs)

    def __init__(
        self,
        cfg: Config,
        scn: scenario.Scenario,
        output_dir: str | Path,
        control: bool = True,
        ssm: bool = False,
        gui: bool = False,
        read_every_step: bool = False,
    ):
        self.cfg = cfg
        self.scn = scn
        self.output_dir = Path(output_dir)
        self.control = control
        self.ssm = ssm  # SUMO's ssm device on every vehicle (evaluation: surrogate safety measures)
        self.gui = gui  # run in sumo-gui through TraCI (watching an episode)
        self.read_every_step = read_every_step
        self.moves = scenario.movements(scn.net_file)
        self.move_by_name = {m.name: m for m in self.moves}
        self.movement_lane = {m.name: m.lane_id for m in self.moves}
        self.inbound_lanes = [m.lane_id for m in self.moves]
        self.lane_movement = {m.lane_id: m.name for m in self.moves}
        self.agent_movements = {m.name for m in self.moves if m.turn != "R" or cfg.env.right_turn_agents}
        self._lane_lengths: dict[str, float] = {}  # internal lane -> length, read from SUMO once
        rel = conflicts.relation(cfg.env.conflict_source, scn.net_file)
        self.conflicts = conflicts.conflict_map(rel, [m.name for m in self.moves])
        self._crossing_lanes = CrossingLanes(self.conflicts, self.movement_lane)
        self.obs_dim = features.obs_dim(len(self.inbound_lanes))
        self._obs_space = spaces.Box(-np.inf, np.inf, shape=(self.obs_dim,), dtype=np.float32)
        self._act_space = spaces.Discrete(2)
        self._n_sub = max(1, round(cfg.env.decision_interval_s / cfg.sumo.step_length_s))
        self.sim: Simulation | None = None
        self.reader: SnapshotReader | None = None
        self._faults: faults.ObservationFaults | None = None  # None: the policy sees the true snapshot
        self._view: tuple[float, Snapshot, dict] | None = None  # (time, view, egos) cached
        self._hdv_params: dict[str, faults.HDVParams] = {}  # HDV -> parameters set at its departure
        self._read_route_file()
        self.state = EpisodeState()

    # -- what controllers read ------------------------------------------------------------

    @property
    def snapshot(self) -> Snapshot:
        """The current step's traffic around the junction (the truth; whole at a decision step)."""
        return self.state.snapshot

    @property
    def agents(self) -> list[str]:
        return self.state.agents

    @agents.setter
    def agents(self, value: list[str]) -> None:
        self.state.agents = value

    @property
    def done(self) -> bool:
        return self.state.done

    @property
    def counters(self) -> StepCounters:
        return self.state.counters

    @property
    def finished(self) -> set[str]:
        """Agents whose trajectory has ended (they entered the box)."""
        return self.state.finished

    # -- PettingZoo API -------------------------------------------------------------------

    @functools.cache  # noqa: B019  (one space object per agent, as PettingZoo asks)
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Discrete:
        return self._act_space

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None and seed != self.scn.seed:
            s = self.scn
            self.scn = scenario.build(
                self.cfg,
                s.intersection,
                s.demand_vph,
                s.penetration,
                seed,
                signalized=s.signalized,
                horizon_s=s.horizon_s,
                out_dir=s.route_file.parent.parent,
            )
            self._read_route_file()
        self.close()
        self.outputs, args = episode_args(self.cfg, self.scn, self.output_dir, self.ssm)
        self.sim = self._start_simulation(args + list(self.extra_sumo_args))
        self.state = EpisodeState(end_s=self.scn.horizon_s + self.cfg.episode.drain_max_s)
        self._start_faults()
        self.reader = SnapshotReader(
            self.sim,
            self.inbound_lanes,
            self._static,
            self._lane_length,
            every_step=self._faults is not None or self.read_every_step,
        )
        self._sim_step()
        if not self.control:
            return {}, {}
        self._advance_until_agents()
        return self.observations(self.agents), {a: self._agent_info(a) for a in self.agents}

    def step(self, actions: dict[str, int]):
        s = self.state
        if s.done or self.sim is None:
            raise RuntimeError("step() called on a finished episode; call reset()")
        n_sub = self._n_sub
        if not self.control:  # TL / NoTL: SUMO drives every vehicle; one decision interval per step
            for _ in range(n_sub):
                self._sim_step()
                if self._episode_over():
                    self._finish()
                    break
            return {}, {}, {}, {}, {}
        acting = list(s.agents)
        before = s.snapshot
        chosen = actions
        c = s.counters
        if self.has_resolver:
            executed, reasons, differ = self.execute(actions, acting, before)
            c.resolver_diff += differ
        else:
            executed, reasons = self.resolve(actions, acting, before)
        c.decisions += len(acting)
        for a in acting:
            r = reasons[a]
            if r is not None:
                c.overrides += 1
                c.overrides_by_reason[r] = c.overrides_by_reason.get(r, 0) + 1
        self._begin_step()
        for k in range(n_sub):
            self._command(executed)
            self._sim_step(decision=k == n_sub - 1)
            self._after_sim_step()
            self._release_entered(acting)
        after = s.snapshot

        rewards, terms, infos, ended = {}, {}, {}, []
        hold_released = s.hold_released
        for a in acting:
            st = after.vehicles.get(a)
            entered = st is None or not self._in_zone(st)
            r, parts = self._reward(a, executed[a], reasons[a], before, after)
            rewards[a] = r
            terms[a] = entered
            infos[a] = {
                **self._agent_info(a),
                "chosen": int(chosen.get(a, STOP)),
                "released": a in hold_released,
                "executed": executed[a],
                "override": reasons[a],
                "reward_terms": parts,
            }
            if entered:
                ended.append(a)
            s.executed[a] = executed[a]
        obs = self.observations(acting)  # final observation of the agents that ended, too
        s.finished.update(ended)
        s.agents = [a for a in acting if a not in ended]
        self._add_new_agents()
        if not s.agents:
            self._advance_until_agents()
        elif s.snapshot.time_s >= s.end_s or c.locked_up:
            self._finish()  # the drain limit or a lock-up ends the episode even with agents waiting
        obs.add(self, [a for a in s.agents if a not in obs])
        truncs = dict.fromkeys(obs, False)
        if s.done:
            for a in s.agents:
                truncs[a] = True
            s.agents = []
        for a in obs:
            if a not in rewards:  # a new agent: first observation, nothing earned yet
                rewards[a] = 0.0
                terms[a] = False
                infos[a] = self._agent_info(a)
        return obs, rewards, terms, truncs, infos

    def extra_row(self) -> dict[str, float | int]:
        """Columns a subclass adds to the episode's result row (none here)."""
        return {}

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def movement_wait_s(self, movement: str, snap: Snapshot) -> float:
        return snap.queue_wait_s[self.movement_lane[movement]]

    # -- simulation ----------------------------------------------------------------------

    def _start_simulation(self, args: list[str]) -> Simulation:
        """SUMO with the episode's command line (`hgrl.cli.bench` logs the calls of its own)."""
        return Simulation(args, gui=self.gui)

    def _read_route_file(self) -> None:
        """Each vehicle's movement and type (they never change), and the possible agents."""
        self._static = route_file_vehicles(self.scn.route_file)
        self.possible_agents = (
            [vid for vid, (route, is_cav) in self._static.items() if is_cav and route in self.agent_movements]
            if self.control
            else []
        )

    def _sim_step(self, decision: bool = False) -> None:
        """One SUMO step, its snapshot (whole if `decision`) and the lock-up watchdog. Right of
        way in the box is set after it, once per step: by `_release_entered` in a decision step,
        else in `_advance_until_agents`."""
        fast = self.sim.fast
        fast.step(0.0)
        s = self.state
        snap, box_standing = self.reader.read(fast.time(), s.agents)
        if decision:
            snap = self.reader.complete(snap)
        s.snapshot = snap
        if self._faults is not None:
            self._faults.record(snap)
        if self._hdv_params:
            self._vary_departed_hdvs()
        self._watch(box_standing)

    def _complete_snapshot(self) -> None:
        """The current snapshot with its decision variables (a decision is made on it)."""
        self.state.snapshot = self.reader.complete(self.state.snapshot)

    def _start_faults(self) -> None:
        """The fault layer of this episode (`faults` in params.yaml), seeded from the scenario
        seed; with every fault off there is none and the env runs as the paper's."""
        f = self.cfg.faults
        self._view = None
        self._faults = None
        if f.observation_faults:
            self._faults = faults.ObservationFaults(f, self.scn.seed, f.delay_steps * self._n_sub, self._lane_length)
        self._hdv_params = {}
        if f.hdv_variability:
            listed = list(self._static)  # route-file order
            drawn = faults.hdv_parameters(f, self.cfg.vehicles, self.scn.seed, listed)
            self._hdv_params = {vid: drawn[vid] for vid in listed if not self._static[vid][1]}

    def _vary_departed_hdvs(self) -> None:
        """Give the HDVs that departed in the last step their own parameters (a per-vehicle copy
        of the `hdv` vType: SUMO's setAccel & co.). Their insertion step used the vType's."""
        veh = self.sim.vehicle
        for vid in self.sim.departed_ids():
            p = self._hdv_params.get(vid)
            if p is not None:
                veh.setAccel(vid, p.accel_mps2)
                veh.setDecel(vid, p.decel_mps2)
                veh.setTau(vid, p.tau_s)
                veh.setSpeedFactor(vid, p.speed_factor)
                veh.setImperfection(vid, p.sigma)

    def _watch(self, box_standing: bool) -> None:
        """Watchdog: time during which vehicles were in the box and none of them moved
        (`deadlock_s`); a standstill of `episode.lockup_s` without a break is a lock-up."""
        s = self.state
        if box_standing:
            dt = self.cfg.sumo.step_length_s
            s.counters.deadlock_s += dt
            s.standstill_s += dt
            if s.standstill_s >= self.cfg.episode.lockup_s:
                s.counters.locked_up = True
        else:
            s.standstill_s = 0.0

    def _episode_over(self) -> bool:
        s = self.state
        t = s.snapshot.time_s
        return t >= s.end_s or s.counters.locked_up or (t >= self.scn.horizon_s and self.sim.min_expected() == 0)

    def _finish(self) -> None:
        """The episode ends; it hit the drain limit if measured vehicles were still expected."""
        s = self.state
        s.done = True
        s.counters.drain_limit_hit = s.snapshot.time_s >= s.end_s and self.sim.min_expected() > 0
        self._complete_snapshot()  # the last state an observer sees

    def _advance_until_agents(self) -> None:
        """Simulate the steps in which no CAV is in the control zone."""
        s = self.state
        while True:
            self._add_new_agents()
            if s.agents:
                return
            if self._episode_over():
                self._finish()
                return
            self._sim_step()
            self._box_right_of_way()

    def _lane_length(self, lane: str) -> float:
        if lane not in self._lane_lengths:
            self._lane_lengths[lane] = max(self.sim.lane.getLength(lane), 1e-6)
        return self._lane_lengths[lane]

    def _begin_step(self) -> None:
        """Hook for subclasses: a decision step starts."""

    def _after_sim_step(self) -> None:
        """Hook for subclasses: one SUMO step of a decision step has run."""

    def _in_zone(self, st) -> bool:
        return st.inbound and st.dist_m <= self.cfg.env.control_zone_m

    def _add_new_agents(self) -> None:
        s = self.state
        current = set(s.agents)
        new = [
            vid
            for vid, st in s.snapshot.vehicles.items()
            if st.is_cav
            and vid not in current
            and vid not in s.finished
            and st.movement in self.agent_movements
            and self._in_zone(st)
        ]
        if not new:
            return
        self._complete_snapshot()
        vehicles = s.snapshot.vehicles
        for vid in new:
            s.agents.append(vid)
            s.zone_entry_s[vid] = s.snapshot.time_s
            s.last_acc[vid] = vehicles[vid].acc_mps2
            self._set_speed_mode(vid, SPEED_MODE_STOP)

    # -- observation and reward ----------------------------------------------------------

    def observations(self, agents: list[str]) -> features.Observations:
        """The observations of `agents` at the current snapshot, as the policy sees it (each
        array built when it is first read: graph controllers read `graph_input` instead)."""
        obs = features.Observations(self.cfg, self.inbound_lanes)
        obs.add(self, agents)
        return obs

    def graph_input(self, agents: list[str] | None = None, hdv_nodes: bool = False) -> GraphInput:
        """The graph input of the current snapshot, `agents` (default: the current ones) first;
        with `hdv_nodes`, the HDVs near the junction as nodes too (features.graph_input)."""
        agents = list(self.agents if agents is None else agents)
        return features.graph_input(self.cfg, self.policy_snapshot(agents), self.inbound_lanes, agents, hdv_nodes)

    def policy_snapshot(self, agents: list[str]) -> Snapshot:
        """What the policy sees of the current snapshot, `agents` as the egos: the snapshot itself
        unless a fault of `faults` is on (`hgrl.env.faults`). The faulted view is drawn once per
        snapshot, however often it is read."""
        snap = self.state.snapshot
        if self._faults is None:
            return snap
        if self._view is None or self._view[0] != snap.time_s:
            self._view = (snap.time_s, *self._faults.observe(snap))
        return faults.policy_snapshot(self._view[1], self._view[2], agents)

    def _agent_info(self, agent: str) -> dict:
        snap = self.state.snapshot
        st = snap.vehicles.get(agent)
        return {"movement": st.movement if st else None, "time_s": snap.time_s}

    def _reward(
        self, agent: str, executed: int, reason: str | None, before: Snapshot, after: Snapshot
    ) -> tuple[float, dict[str, float]]:
        """`hgrl.env.reward.agent_reward` of one agent's step; remembers its acceleration."""
        st0 = before.vehicles[agent]
        st1 = after.vehicles.get(agent, st0)
        last_acc = self.state.last_acc
        prev_acc = last_acc.get(agent, st0.acc_mps2)
        last_acc[agent] = st1.acc_mps2
        return agent_reward(
            self.cfg,
            self._crossing_lanes,
            self.movement_lane,
            st0,
            st1,
            executed,
            reason is not None,
            before,
            after,
            prev_acc,
        )
