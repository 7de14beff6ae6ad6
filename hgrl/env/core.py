"""PettingZoo ParallelEnv of one intersection: agents are the CAVs in the control zone (SPEC section 3).

The SUMO side of the environment: it steps the simulation, reads the snapshot, commands the
agents' speeds and hands the rest to the pure parts beside it (resolver, reward, features).
"""

from __future__ import annotations

import functools
import math
import xml.etree.ElementTree as ET
from pathlib import Path

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from hgrl import conflicts, scenario
from hgrl.config import Config
from hgrl.env import faults, features
from hgrl.env.features import GraphInput
from hgrl.env.resolver import is_committed, is_entering, resolve
from hgrl.env.reward import reward_terms, total_reward
from hgrl.env.state import (
    GO,
    HALTING_SPEED_MPS,
    LANE_LENGTH_M,
    SPEED_LIMIT_MPS,
    STOP,
    Snapshot,
    StepCounters,
    VehicleState,
)
from hgrl.sim import (
    SPEED_MODE_DEFAULT,
    SPEED_MODE_GO,
    SPEED_MODE_STOP,
    Simulation,
    SsmDevice,
    SumoOutputs,
    sumo_args,
    tc,
)

BOX_PREFIX = f":{scenario.JUNCTION_ID}_"  # internal lanes of the junction = the box
SUBSCRIPTION_RADIUS_M = 150.0  # approach (100 m) + half box (15 m) + margin


class IntersectionEnv(ParallelEnv):
    """Stop/Go decisions of the CAVs in the control zone of one SUMO intersection.

    With `control=False` no vehicle is an agent: SUMO drives everything (the TL and NoTL
    baselines run through the same episode loop). Steps in which no CAV is in the control
    zone are simulated inside `reset`/`step` without returning, so every returned step has
    at least one agent or ends the episode.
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
    ):
        self.cfg = cfg
        self.scn = scn
        self.output_dir = Path(output_dir)
        self.control = control
        self.ssm = ssm  # SUMO's ssm device on every vehicle (evaluation: surrogate safety measures)
        self.gui = gui  # run in sumo-gui through TraCI (watching an episode)
        self.moves = scenario.movements(scn.net_file)
        self.move_by_name = {m.name: m for m in self.moves}
        self.movement_lane = {m.name: m.lane_id for m in self.moves}
        self.inbound_lanes = [m.lane_id for m in self.moves]
        self.lane_movement = {m.lane_id: m.name for m in self.moves}
        self.agent_movements = {m.name for m in self.moves if m.turn != "R" or cfg.env.right_turn_agents}
        self._lane_lengths: dict[str, float] = {}  # internal lane -> length, read from SUMO once
        rel = conflicts.relation(cfg.env.conflict_source, scn.net_file)
        self.conflicts = conflicts.conflict_map(rel, [m.name for m in self.moves])
        self.obs_dim = features.obs_dim(len(self.inbound_lanes))
        self._obs_space = spaces.Box(-np.inf, np.inf, shape=(self.obs_dim,), dtype=np.float32)
        self._act_space = spaces.Discrete(2)
        self.sim: Simulation | None = None
        self._faults: faults.ObservationFaults | None = None  # None: the policy sees the true snapshot
        self._view: tuple[float, Snapshot, dict[str, VehicleState]] | None = None  # (time, view, egos) cached
        self._hdv_params: dict[str, faults.HDVParams] = {}  # HDV -> parameters set at its departure
        self.possible_agents = self._read_possible_agents()
        self._clear_episode_state()

    def _clear_episode_state(self) -> None:
        self.counters = StepCounters()
        self.done = False
        self.agents: list[str] = []
        self._finished: set[str] = set()  # agents whose trajectory has ended
        self._executed: dict[str, int] = {}  # agent -> action executed in its last step
        self._last_acc: dict[str, float] = {}
        self._released: set[str] = set()  # agents handed back to car following in the box
        self._hold_released: set[str] = set()  # agents past env.max_hold_s: their Stops execute as Go
        self._standstill_s = 0.0  # current run of steps with a standing, occupied box
        self._box_mode: dict[str, int] = {}  # released CAV still in the box -> its speed mode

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
            self.possible_agents = self._read_possible_agents()
        self.close()
        self.output_dir.mkdir(parents=True, exist_ok=True)
        self.outputs = SumoOutputs(
            tripinfo=self.output_dir / "tripinfo.xml",
            collisions=self.output_dir / "collisions.xml",
            statistics=self.output_dir / "statistics.xml",
            ssm=self.output_dir / "ssm.xml" if self.ssm else None,
        )
        safety = self.cfg.safety
        device = SsmDevice(safety.range_m, safety.ttc_log_s, safety.pet_log_s) if self.ssm else None
        args = sumo_args(
            self.scn, self.cfg.sumo.step_length_s, self.cfg.sumo.emergency_brake_threshold, self.outputs, device
        ) + list(self.extra_sumo_args)
        self.sim = Simulation(args, gui=self.gui)
        self._clear_episode_state()
        self._start_faults()
        self.end_s = self.scn.horizon_s + self.cfg.episode.drain_max_s
        self.sim.subscribe_junction(SUBSCRIPTION_RADIUS_M)
        self._sim_step()
        if not self.control:
            return {}, {}
        self._advance_until_agents()
        return self.observations(self.agents), {a: self._agent_info(a) for a in self.agents}

    def step(self, actions: dict[str, int]):
        if self.done or self.sim is None:
            raise RuntimeError("step() called on a finished episode; call reset()")
        n_sub = max(1, round(self.cfg.env.decision_interval_s / self.cfg.sumo.step_length_s))
        if not self.control:  # TL / NoTL: SUMO drives every vehicle; one decision interval per step
            for _ in range(n_sub):
                self._sim_step()
                if self._episode_over():
                    self._finish()
                    break
            return {}, {}, {}, {}, {}
        acting = list(self.agents)
        before = self.snapshot
        chosen = actions
        if self.has_resolver:
            occupying = self._occupying(acting, before)
            actions = self._release_holds(actions, acting, before)
            executed, reasons = resolve(actions, acting, before, self.conflicts, self.movement_lane, *occupying)
            for a in self._hold_released.intersection(acting):
                if chosen.get(a, STOP) == STOP:
                    reasons[a] = None  # a refused release is the agent's own Stop, not an override
            # what the resolver alone (everyone Go) would have executed in the same state
            alone, _ = resolve(
                dict.fromkeys(acting, GO), acting, before, self.conflicts, self.movement_lane, *occupying
            )
            self.counters.resolver_diff += sum(executed[a] != alone[a] for a in acting)
        else:
            executed, reasons = self.resolve(actions, acting, before)
        self.counters.decisions += len(acting)
        for a in acting:
            if reasons[a] is not None:
                self.counters.overrides += 1
                r = reasons[a]
                self.counters.overrides_by_reason[r] = self.counters.overrides_by_reason.get(r, 0) + 1
        self._begin_step()
        for _ in range(n_sub):
            self._command(executed)
            self._sim_step()
            self._after_sim_step()
            self._release_entered(acting)
        after = self.snapshot

        rewards, terms, infos, ended = {}, {}, {}, []
        for a in acting:
            st = after.vehicles.get(a)
            entered = st is None or not self._in_zone(st)
            r, parts = self._reward(a, executed[a], reasons[a], before, after)
            rewards[a] = r
            terms[a] = entered
            infos[a] = {
                **self._agent_info(a),
                "chosen": int(chosen.get(a, STOP)),
                "released": a in self._hold_released,
                "executed": executed[a],
                "override": reasons[a],
                "reward_terms": parts,
            }
            if entered:
                ended.append(a)
            self._executed[a] = executed[a]
        obs = self.observations(acting)  # final observation of the agents that ended, too
        self._finished.update(ended)
        self.agents = [a for a in acting if a not in ended]
        self._add_new_agents()
        if not self.agents:
            self._advance_until_agents()
        elif self.sim.time_s() >= self.end_s or self.counters.locked_up:
            self._finish()  # the drain limit or a lock-up ends the episode even with agents waiting
        obs.update(self.observations([a for a in self.agents if a not in obs]))
        truncs = {a: False for a in obs}
        if self.done:
            for a in self.agents:
                truncs[a] = True
            self.agents = []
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

    # -- the conflict resolver (execution level, not part of the learning objective) --------

    def resolve(
        self, actions: dict[str, int], acting: list[str], snap: Snapshot
    ) -> tuple[dict[str, int], dict[str, str | None]]:
        """Executed action and override reason per agent (`hgrl.env.resolver.resolve`)."""
        return resolve(actions, acting, snap, self.conflicts, self.movement_lane, *self._occupying(acting, snap))

    def _release_holds(self, actions: dict[str, int], acting: list[str], snap: Snapshot) -> dict[str, int]:
        """The liveness bound of the execution level (env.max_hold_s; beyond the paper): an agent
        that has stood `max_hold_s` under its own Stop is released, and from then on until it
        enters the box its Stops are executed as the resolver alone would execute them (as Go,
        through the same resolver check; no conflict penalty: the agent did not choose that Go).
        Without it, a policy that Stops in a state whose way is clear holds its lane, and the
        vehicles SUMO drives behind it, until the episode ends."""
        bound = self.cfg.env.max_hold_s
        if bound <= 0:
            return actions
        for a in acting:
            if a in self._hold_released or actions.get(a, STOP) != STOP:
                continue
            if snap.vehicles[a].waiting_s >= bound and self._executed.get(a) == STOP:
                self._hold_released.add(a)
                self.counters.hold_releases += 1
        return {a: GO if a in self._hold_released else actions.get(a, STOP) for a in acting}

    def _occupying(self, acting: list[str], snap: Snapshot) -> tuple[set[str], set[str]]:
        """What counts as in the box besides the vehicles inside it: the committed agents (Go
        earlier, can no longer stop) and the vehicles SUMO drives that are about to enter."""
        v, e = self.cfg.vehicles, self.cfg.env
        agents = set(acting)
        committed = {
            a
            for a in acting
            if self._executed.get(a) == GO and is_committed(snap.vehicles[a], v.decel_mps2, e.stop_gap_m)
        }
        entering = {vid for vid, st in snap.vehicles.items() if vid not in agents and self._entering(st)}
        return committed, entering

    def _sumo_driven(self, st: VehicleState) -> bool:
        """HDVs, and CAVs of movements that are never agents (right turns by default). CAVs of
        agent movements still short of the zone become agents and can stop."""
        return not (st.is_cav and st.movement in self.agent_movements)

    def _entering(self, st: VehicleState) -> bool:
        """A vehicle SUMO drives that may be in the box before the next decision."""
        v, e = self.cfg.vehicles, self.cfg.env
        return (
            st.inbound
            and self._sumo_driven(st)
            and is_entering(st, v.decel_mps2, e.stop_gap_m, e.entry_lookahead_s, e.entry_ready_m)
        )

    def movement_wait_s(self, movement: str, snap: Snapshot) -> float:
        return snap.queue_wait_s[self.movement_lane[movement]]

    # -- simulation ----------------------------------------------------------------------

    def _read_possible_agents(self) -> list[str]:
        root = ET.parse(self.scn.route_file).getroot()
        if not self.control:
            return []
        return [
            v.get("id")
            for v in root.iter("vehicle")
            if v.get("type") == "cav" and v.get("route") in self.agent_movements
        ]

    def _sim_step(self) -> None:
        """One SUMO step, the new snapshot and the lock-up watchdog. Right of way in the box is
        set after it, once per step: by `_release_entered` in a decision step, else here below."""
        self.sim.step()
        self.snapshot = self._observe()
        if self._faults is not None:
            self._faults.record(self.snapshot)
        if self._hdv_params:
            self._vary_departed_hdvs()
        self._watch()

    def _start_faults(self) -> None:
        """The fault layer of this episode (`faults` in params.yaml), seeded from the scenario
        seed; with every fault off there is none and the env runs as the paper's."""
        f = self.cfg.faults
        self._view = None
        self._faults = None
        if f.observation_faults:
            n_sub = max(1, round(self.cfg.env.decision_interval_s / self.cfg.sumo.step_length_s))
            self._faults = faults.ObservationFaults(f, self.scn.seed, f.delay_steps * n_sub, self._lane_length)
        self._hdv_params = {}
        if f.hdv_variability:
            root = ET.parse(self.scn.route_file).getroot()
            listed = [(v.get("id"), v.get("type")) for v in root.iter("vehicle")]
            drawn = faults.hdv_parameters(f, self.cfg.vehicles, self.scn.seed, [vid for vid, _ in listed])
            self._hdv_params = {vid: drawn[vid] for vid, vtype in listed if vtype == "hdv"}

    def _vary_departed_hdvs(self) -> None:
        """Give the HDVs that departed in the last step their own parameters (a per-vehicle copy
        of the `hdv` vType: SUMO's setAccel & co.). Their insertion step used the vType's."""
        veh = self.sim.vehicle
        for vid in self.sim.simulation.getDepartedIDList():
            p = self._hdv_params.get(vid)
            if p is not None:
                veh.setAccel(vid, p.accel_mps2)
                veh.setDecel(vid, p.decel_mps2)
                veh.setTau(vid, p.tau_s)
                veh.setSpeedFactor(vid, p.speed_factor)
                veh.setImperfection(vid, p.sigma)

    def _watch(self) -> None:
        """Watchdog: time during which vehicles were in the box and none of them moved
        (`deadlock_s`); a standstill of `episode.lockup_s` without a break is a lock-up."""
        box = [st for st in self.snapshot.vehicles.values() if st.in_box]
        if box and all(st.speed_mps < HALTING_SPEED_MPS for st in box):
            dt = self.cfg.sumo.step_length_s
            self.counters.deadlock_s += dt
            self._standstill_s += dt
            if self._standstill_s >= self.cfg.episode.lockup_s:
                self.counters.locked_up = True
        else:
            self._standstill_s = 0.0

    def _episode_over(self) -> bool:
        t = self.sim.time_s()
        return t >= self.end_s or self.counters.locked_up or (t >= self.scn.horizon_s and self.sim.min_expected() == 0)

    def _finish(self) -> None:
        """The episode ends; it hit the drain limit if measured vehicles were still expected."""
        self.done = True
        self.counters.drain_limit_hit = self.sim.time_s() >= self.end_s and self.sim.min_expected() > 0

    def _advance_until_agents(self) -> None:
        """Simulate the steps in which no CAV is in the control zone."""
        while True:
            self._add_new_agents()
            if self.agents:
                return
            if self._episode_over():
                self._finish()
                return
            self._sim_step()
            if self._box_mode:
                self._box_right_of_way()

    def _observe(self) -> Snapshot:
        raw = self.sim.junction_vehicles()
        vehicles = {}
        queue = dict.fromkeys(self.inbound_lanes, 0)
        wait = dict.fromkeys(self.inbound_lanes, 0.0)
        for vid, d in raw.items():
            lane = d[tc.VAR_LANE_ID]
            x, y = d[tc.VAR_POSITION]
            speed = d[tc.VAR_SPEED]
            inbound = lane in queue
            dist = LANE_LENGTH_M - d[tc.VAR_LANEPOSITION] if inbound else 0.0
            in_box = lane.startswith(BOX_PREFIX)
            st = VehicleState(
                movement=d[tc.VAR_ROUTE_ID],
                is_cav=d[tc.VAR_TYPE] == "cav",
                x_m=x,
                y_m=y,
                speed_mps=speed,
                acc_mps2=d[tc.VAR_ACCELERATION],
                lane=lane,
                dist_m=dist,
                waiting_s=d[tc.VAR_WAITING_TIME],
                in_box=in_box,
                inbound=inbound,
                accumulated_waiting_s=d[tc.VAR_ACCUMULATED_WAITING_TIME],
                box_progress=min(d[tc.VAR_LANEPOSITION] / self._lane_length(lane), 1.0) if in_box else 0.0,
                heading_deg=d[tc.VAR_ANGLE],
            )
            vehicles[vid] = st
            if inbound and speed < HALTING_SPEED_MPS:
                queue[lane] += 1
                wait[lane] += st.waiting_s
        for lane, n in queue.items():
            if n:
                wait[lane] /= n
        return Snapshot(self.sim.time_s(), vehicles, queue, wait)

    def _lane_length(self, lane: str) -> float:
        if lane not in self._lane_lengths:
            self._lane_lengths[lane] = max(self.sim.lane.getLength(lane), 1e-6)
        return self._lane_lengths[lane]

    def _begin_step(self) -> None:
        """Hook for subclasses: a decision step starts."""

    def _after_sim_step(self) -> None:
        """Hook for subclasses: one SUMO step of a decision step has run."""

    def _in_zone(self, st: VehicleState) -> bool:
        return st.inbound and st.dist_m <= self.cfg.env.control_zone_m

    def _add_new_agents(self) -> None:
        current = set(self.agents)
        for vid, st in self.snapshot.vehicles.items():
            if (
                st.is_cav
                and vid not in current
                and vid not in self._finished
                and st.movement in self.agent_movements
                and self._in_zone(st)
            ):
                self.agents.append(vid)
                self._last_acc[vid] = st.acc_mps2
                self.sim.vehicle.setSpeedMode(vid, SPEED_MODE_STOP)
                current.add(vid)

    def _command(self, executed: dict[str, int]) -> None:
        """Speed commands of one simulation step for the agents still in the zone."""
        dt = self.cfg.sumo.step_length_s
        for a, action in executed.items():
            if a in self._released:
                continue
            st = self.snapshot.vehicles.get(a)
            if st is None:
                continue
            if action == GO:
                # accelerate at a_max towards the speed limit; SUMO's safe speed still applies
                self.sim.vehicle.setSpeedMode(a, SPEED_MODE_GO)
                self.sim.vehicle.setSpeed(a, SPEED_LIMIT_MPS)
            else:
                self.sim.vehicle.setSpeedMode(a, SPEED_MODE_STOP)
                self.sim.vehicle.setSpeed(a, max(0.0, st.speed_mps + self._stop_acc(st) * dt))

    def _stop_acc(self, st: VehicleState) -> float:
        """IDM acceleration towards a standing virtual leader at the stop line."""
        v = self.cfg.vehicles
        gap = max(st.dist_m, 0.01)
        s_star = (
            self.cfg.env.stop_gap_m
            + st.speed_mps * v.tau_s
            + st.speed_mps**2 / (2.0 * math.sqrt(v.accel_mps2 * v.decel_mps2))
        )
        acc = v.accel_mps2 * (1.0 - (st.speed_mps / SPEED_LIMIT_MPS) ** 4 - (s_star / gap) ** 2)
        return max(acc, -v.emergency_decel_mps2)

    def _release_entered(self, acting: list[str]) -> None:
        """Hand a CAV that has entered the box back to SUMO's car following."""
        for a in acting:
            if a in self._released:
                continue
            st = self.snapshot.vehicles.get(a)
            if st is not None and not self._in_zone(st):
                self.sim.vehicle.setSpeed(a, -1.0)
                self._released.add(a)
                self._box_mode[a] = SPEED_MODE_GO  # as commanded in the zone
        self._box_right_of_way()

    def _box_right_of_way(self) -> None:
        """SUMO's junction checks for the released CAVs in the box: off while only CAVs can cross
        their path (the resolver already keeps conflicting CAVs apart, and a CAV that never waits
        for a foe cannot be part of a mutual wait), on while a vehicle SUMO drives of a conflicting
        movement is in the box or about to enter it, so that CAV and HDV yield by one rule."""
        threats = {
            st.movement
            for st in self.snapshot.vehicles.values()
            if self._sumo_driven(st) and (st.in_box or self._entering(st))
        }
        for a in list(self._box_mode):
            st = self.snapshot.vehicles.get(a)
            if st is None or not st.in_box:
                del self._box_mode[a]  # out of the box: no junction ahead
                continue
            mode = SPEED_MODE_DEFAULT if self.conflicts[st.movement] & threats else SPEED_MODE_GO
            if self._box_mode.get(a) != mode:
                self.sim.vehicle.setSpeedMode(a, mode)
                self._box_mode[a] = mode

    # -- observation and reward ----------------------------------------------------------

    def observations(self, agents: list[str]) -> dict[str, np.ndarray]:
        """The observations of `agents` at the current snapshot, as the policy sees it."""
        return features.observations(self.cfg, self.policy_snapshot(agents), self.inbound_lanes, agents)

    def graph_input(self, agents: list[str] | None = None, hdv_nodes: bool = False) -> GraphInput:
        """The graph input of the current snapshot, `agents` (default: the current ones) first;
        with `hdv_nodes`, the HDVs near the junction as nodes too (features.graph_input)."""
        agents = list(self.agents if agents is None else agents)
        return features.graph_input(self.cfg, self.policy_snapshot(agents), self.inbound_lanes, agents, hdv_nodes)

    def policy_snapshot(self, agents: list[str]) -> Snapshot:
        """What the policy sees of the current snapshot, `agents` as the egos: the snapshot itself
        unless a fault of `faults` is on (`hgrl.env.faults`). The faulted view is drawn once per
        snapshot, however often it is read."""
        if self._faults is None:
            return self.snapshot
        if self._view is None or self._view[0] != self.snapshot.time_s:
            self._view = (self.snapshot.time_s, *self._faults.observe(self.snapshot))
        return faults.policy_snapshot(self._view[1], self._view[2], agents)

    def _agent_info(self, agent: str) -> dict:
        st = self.snapshot.vehicles.get(agent)
        return {"movement": st.movement if st else None, "time_s": self.snapshot.time_s}

    def _reward(
        self, agent: str, executed: int, reason: str | None, before: Snapshot, after: Snapshot
    ) -> tuple[float, dict[str, float]]:
        """r_w takes the sign of the executed action and the agent's lane wait at the decision;
        r_v and the jerk term use the state at the end of the step."""
        st0 = before.vehicles[agent]
        st1 = after.vehicles.get(agent, st0)
        w_lane = min(self.movement_wait_s(st0.movement, before) / self.cfg.env.waiting_norm_s, 1.0)
        prev_acc = self._last_acc.get(agent, st0.acc_mps2)
        self._last_acc[agent] = st1.acc_mps2
        crossing = sorted(self.conflicts.get(st0.movement, ()))  # a set: sum in one order, whatever the hash seed
        norm = self.cfg.env.waiting_norm_s
        team = (
            sum(min(self.movement_wait_s(m, after) / norm, 1.0) for m in crossing) / len(crossing) if crossing else 0.0
        )
        terms = reward_terms(
            self.cfg.reward, w_lane, executed, reason is not None, st1.speed_mps, st1.acc_mps2, prev_acc, team
        )
        return total_reward(self.cfg.reward, terms), terms
