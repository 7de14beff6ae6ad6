"""PettingZoo ParallelEnv of a network of unsignalized junctions: a CAV is an agent while it is in
any junction's control zone, one agent `<vehicle>@<junction>` per junction it crosses.

Each junction is a `JunctionView`: its movements, conflict relation, control zone and resolver,
and an `EpisodeState` of its own, on which the execution level of one intersection
(`hgrl.env.execution.ExecutionLayer`: resolver, hold bound, speed commands, the box) runs
unchanged. One SUMO simulation holds them all; `NetworkReader` reads it once a step and hands
every junction the snapshot of its own neighbourhood (its inbound lanes and box, and its agents),
positions relative to its centre, each vehicle's movement the one it makes there. As at one
intersection (`hgrl.env.reader`), every step reads lane, position on the lane and speed (what the
watchdog, the speed commands and the box's right of way use), and only a decision step reads the
rest (acceleration, x/y, angle, waiting times) and the lane queues. So a junction's
observation, graph and reward are those of Intersection I, and one policy acts at every junction.

Decision: the global (lane) features are the junction's own twelve inbound lanes, as at one
intersection; the downstream junctions' queues are not added. The observation then has the width
of Intersection I's, so a policy trained there runs on every junction unchanged (the zero-shot
row), and a link's queue is already the downstream junction's inbound lane: the upstream junction
sees it in its exit's occupancy only through the vehicles of its own box (SUMO does not let a
vehicle enter a full link).
"""

from __future__ import annotations

import functools
import math
from pathlib import Path

import numpy as np
from gymnasium import spaces
from pettingzoo import ParallelEnv

from hgrl.config import Config
from hgrl.env import features
from hgrl.env.execution import ExecutionLayer
from hgrl.env.features import GraphInput
from hgrl.env.reader import with_queues
from hgrl.env.reward import CrossingLanes, agent_reward
from hgrl.env.state import HALTING_SPEED_MPS, STOP, EpisodeState, Snapshot, VehicleState
from hgrl.network import scenario as network_scenario
from hgrl.network.scenario import Network, NetworkScenario, conflict_maps, read_net, route_file_vehicles
from hgrl.scenario import Movement
from hgrl.sim import (
    SPEED_MODE_DEFAULT,
    SPEED_MODE_STOP,
    STEP_VARS,
    Simulation,
    episode_args,
)

_LANE, _POS, _SPEED = STEP_VARS
_UNREAD = math.nan  # a decision variable of a step that is not a decision step


def agent_id(vehicle: str, junction: str) -> str:
    return f"{vehicle}@{junction}"


def split_agent(agent: str) -> tuple[str, str]:
    vehicle, _, junction = agent.rpartition("@")
    return vehicle, junction


class JunctionView(ExecutionLayer):
    """One junction of the network: what `ExecutionLayer` reads of an intersection (`cfg`, `sim`,
    `state`, `conflicts`, `movement_lane`, `agent_movements`, `_in_zone`), with its own state.
    Its agents are vehicle ids (SUMO's); the network names them `<vehicle>@<junction>`."""

    has_resolver = True

    def __init__(self, cfg: Config, junction: str, moves: tuple[Movement, ...], conflicts, centre: tuple[float, float]):
        self.cfg = cfg
        self.id = junction
        self.moves = moves
        self.centre = centre
        self.movement_lane = {m.name: m.lane_id for m in moves}
        self.inbound_lanes = [m.lane_id for m in moves]
        self.agent_movements = {m.name for m in moves if m.turn != "R" or cfg.env.right_turn_agents}
        self.conflicts = conflicts
        self._crossing_lanes = CrossingLanes(conflicts, self.movement_lane)
        self.box_prefix = f":{junction}_"
        self.sim: Simulation | None = None
        self.state = EpisodeState()
        self.alive: frozenset[str] | dict = frozenset()  # the vehicles in the network (set by the env each step)
        self.standstill_s = 0.0

    def _in_zone(self, st: VehicleState) -> bool:
        return st.inbound and st.dist_m <= self.cfg.env.control_zone_m

    def policy_snapshot(self, agents: list[str]) -> Snapshot:
        return self.state.snapshot

    def graph_input(self, agents: list[str] | None = None, hdv_nodes: bool = False) -> GraphInput:
        agents = list(self.state.agents if agents is None else agents)
        return features.graph_input(self.cfg, self.state.snapshot, self.inbound_lanes, agents, hdv_nodes)

    def _box_right_of_way(self) -> None:
        """As at one intersection; and a released CAV that has left the box gets SUMO's default
        speed mode back: it drives on to the next junction, whose right of way it must keep
        unless it becomes an agent there."""
        before = set(self.state.box_mode)
        super()._box_right_of_way()
        for vid in before.difference(self.state.box_mode):
            if vid in self.alive:
                self.sim.fast.set_speed_mode(vid, SPEED_MODE_DEFAULT)


class NetworkReader:
    """One SUMO step of the whole network turned into one snapshot per junction (module docstring).
    Every vehicle is subscribed from its departure to the step variables, for its whole trip (the
    env's `alive`: a released CAV gets SUMO's speed mode back wherever it is); `complete` reads the
    decision variables of the vehicles in the snapshots."""

    def __init__(self, sim: Simulation, views: list[JunctionView], static: dict[str, tuple[bool, dict[str, str]]]):
        self.sim = sim
        self.views = views
        self.static = static
        self._lane_kinds: dict[
            str, tuple[int, bool, bool, float]
        ] = {}  # lane -> (view index or -1, inbound, box, length)
        self._inbound = {lane: i for i, v in enumerate(views) for lane in v.inbound_lanes}
        f = sim.fast
        self._decision = (f.acceleration, f.position, f.angle, f.waiting, f.accumulated_waiting)

    def _kind(self, lane: str) -> tuple[int, bool, bool, float]:
        kind = self._lane_kinds.get(lane)
        if kind is None:
            length = max(self.sim.lane.getLength(lane), 1e-6)
            if lane in self._inbound:
                kind = (self._inbound[lane], True, False, length)
            else:
                kind = (-1, False, False, length)
                for i, v in enumerate(self.views):
                    if lane.startswith(v.box_prefix):
                        kind = (i, False, True, length)
                        break
            self._lane_kinds[lane] = kind
        return kind

    def read(self, time_s: float) -> tuple[list[Snapshot], list[bool], dict[str, dict]]:
        """Each junction's snapshot without its decision variables (until `complete`), whether its
        box holds vehicles none of which moves, and every vehicle's raw subscription result."""
        f = self.sim.fast
        for vid in f.departed():
            f.subscribe(vid, STEP_VARS)
        results = f.results()
        per_view: list[dict[str, VehicleState]] = [{} for _ in self.views]
        box_any = [False] * len(self.views)
        box_moving = [False] * len(self.views)
        for vid, d in results.items():
            i, inbound, in_box, length = self._kind(d[_LANE])
            if i < 0:
                continue
            view = self.views[i]
            is_cav, moves = self.static[vid]
            movement = moves.get(view.id)
            if movement is None:  # on a lane of the junction without a movement there: not its traffic
                continue
            if in_box:
                box_any[i] = True
                box_moving[i] = box_moving[i] or d[_SPEED] >= HALTING_SPEED_MPS
            per_view[i][vid] = self._state(view, movement, is_cav, d, inbound, in_box, length)
        for i, view in enumerate(self.views):  # the agents that left: on an exit lane of the junction
            vehicles = per_view[i]
            for a in view.state.agents:
                if a not in vehicles and a in results:
                    d = results[a]
                    is_cav, moves = self.static[a]
                    vehicles[a] = self._state(view, moves[view.id], is_cav, d, False, False, 1.0)
        snaps = [Snapshot(time_s, v, None, None) for v in per_view]
        return snaps, [a and not m for a, m in zip(box_any, box_moving, strict=True)], results

    def complete(self, snaps: list[Snapshot]) -> list[Snapshot]:
        """The junctions' snapshots with their decision variables and lane queues (new objects:
        snapshots already handed out keep what they had); a vehicle seen by two junctions (an
        agent that left one onto the next one's inbound lane) is read once."""
        acceleration, position, angle, waiting, accumulated = self._decision
        new = tuple.__new__
        read: dict[str, tuple] = {}
        out = []
        for snap, view in zip(snaps, self.views, strict=True):
            if snap.queue_veh is not None:
                out.append(snap)
                continue
            cx, cy = view.centre
            vehicles = {}
            for vid, st in snap.vehicles.items():
                got = read.get(vid)
                if got is None:
                    got = read[vid] = (position(vid), acceleration(vid), waiting(vid), accumulated(vid), angle(vid))
                (x, y), acc, wait, acc_wait, heading = got
                movement, is_cav, _, _, speed, _, lane, dist, _, in_box, inbound, _, progress, _ = st
                vehicles[vid] = new(  # as `SnapshotReader.complete`: without the NamedTuple's frames
                    VehicleState,
                    (
                        movement,
                        is_cav,
                        x - cx,
                        y - cy,
                        speed,
                        acc,
                        lane,
                        dist,
                        wait,
                        in_box,
                        inbound,
                        acc_wait,
                        progress,
                        heading,
                    ),
                )
            out.append(with_queues(Snapshot(snap.time_s, vehicles, None, None), view.inbound_lanes))
        return out

    @staticmethod
    def _state(view, movement, is_cav, d, inbound, in_box, length) -> VehicleState:
        pos = d[_POS]
        return VehicleState(
            movement,
            is_cav,
            _UNREAD,
            _UNREAD,
            d[_SPEED],
            _UNREAD,
            d[_LANE],
            length - pos if inbound else 0.0,
            _UNREAD,
            in_box,
            inbound,
            _UNREAD,
            min(pos / length, 1.0) if in_box else 0.0,
            _UNREAD,
        )


class NetworkEnv(ParallelEnv):
    """Stop/Go decisions of the CAVs in the control zones of every junction of a network.

    As `hgrl.env.core.IntersectionEnv`: with `control=False` SUMO drives everything (the TL and
    NoTL rows); steps without an agent anywhere are simulated inside `reset`/`step`; the watchdog
    runs per junction (a box standing `episode.lockup_s` ends the episode)."""

    metadata = {"name": "hgrl_network_v0", "render_modes": []}
    has_resolver = True

    def __init__(
        self,
        cfg: Config,
        scn: NetworkScenario,
        network: Network,
        output_dir: str | Path,
        control: bool = True,
        ssm: bool = False,
    ):
        self.cfg = cfg
        self.scn = scn
        self.network = network
        self.output_dir = Path(output_dir)
        self.control = control
        self.ssm = ssm
        maps = conflict_maps(cfg, network)
        centres = _centres(network)
        self.views = [JunctionView(cfg, j, network.movements[j], maps[j], centres[j]) for j in network.junctions]
        self.view = {v.id: v for v in self.views}
        self._read_route_file()
        width = features.obs_dim(len(self.views[0].inbound_lanes))
        self._obs_space = spaces.Box(-np.inf, np.inf, shape=(width,), dtype=np.float32)
        self._act_space = spaces.Discrete(2)
        self._n_sub = max(1, round(cfg.env.decision_interval_s / cfg.sumo.step_length_s))
        self.sim: Simulation | None = None
        self.reader: NetworkReader | None = None
        self.time_s = 0.0
        self.done = False
        self.end_s = 0.0
        self.locked_up = False

    # -- PettingZoo API ---------------------------------------------------------------------

    @functools.cache  # noqa: B019
    def observation_space(self, agent: str) -> spaces.Box:
        return self._obs_space

    @functools.cache  # noqa: B019
    def action_space(self, agent: str) -> spaces.Discrete:
        return self._act_space

    @property
    def agents(self) -> list[str]:
        return [agent_id(a, v.id) for v in self.views for a in v.state.agents]

    def reset(self, seed: int | None = None, options: dict | None = None):
        if seed is not None and seed != self.scn.seed:  # the same cell with another seed's demand
            s = self.scn
            self.scn, _ = network_scenario.build(
                self.cfg,
                s.network,
                s.demand_vph,
                s.penetration,
                seed,
                signalized=s.signalized,
                green_wave=s.green_wave,
                horizon_s=s.horizon_s,
                out_dir=s.route_file.parent.parent,
            )
            self._read_route_file()
        self.close()
        self.outputs, args = episode_args(self.cfg, self.scn, self.output_dir, self.ssm)
        self.sim = Simulation(args)
        self.done = False
        self.locked_up = False
        self.end_s = self.scn.horizon_s + self.cfg.episode.drain_max_s
        for v in self.views:
            v.sim = self.sim
            v.state = EpisodeState(end_s=self.end_s)
            v.standstill_s = 0.0
        self.reader = NetworkReader(self.sim, self.views, self._static)
        self._sim_step()
        if not self.control:
            return {}, {}
        self._advance_until_agents()
        return self._observations(), {a: self._agent_info(a) for a in self.agents}

    def step(self, actions: dict[str, int]):
        if self.done or self.sim is None:
            raise RuntimeError("step() called on a finished episode; call reset()")
        if not self.control:
            for _ in range(self._n_sub):
                self._sim_step()
                if self._episode_over():
                    self._finish()
                    break
            return {}, {}, {}, {}, {}
        acting = {v.id: list(v.state.agents) for v in self.views}
        before = {v.id: v.state.snapshot for v in self.views}
        executed, reasons = {}, {}
        for v in self.views:
            if not acting[v.id]:
                continue
            chosen = {a: int(actions.get(agent_id(a, v.id), STOP)) for a in acting[v.id]}
            ex, why, differ = v.execute(chosen, acting[v.id], before[v.id])
            c = v.state.counters
            c.resolver_diff += differ
            c.decisions += len(acting[v.id])
            for a in acting[v.id]:
                if why[a] is not None:
                    c.overrides += 1
                    c.overrides_by_reason[why[a]] = c.overrides_by_reason.get(why[a], 0) + 1
            executed[v.id], reasons[v.id] = ex, why
        for k in range(self._n_sub):
            for v in self.views:
                if v.id in executed:
                    v._command(executed[v.id])
            self._sim_step(decision=k == self._n_sub - 1)
            for v in self.views:
                v._release_entered(acting[v.id])
        rewards, terms, infos = {}, {}, {}
        ended_agents = []
        for v in self.views:
            if v.id not in executed:
                continue
            s, after = v.state, v.state.snapshot
            ended = []
            for a in acting[v.id]:
                st0 = before[v.id].vehicles[a]
                st1 = after.vehicles.get(a, st0)
                prev = s.last_acc.get(a, st0.acc_mps2)
                s.last_acc[a] = st1.acc_mps2
                ex, why = executed[v.id][a], reasons[v.id][a]
                r, parts = agent_reward(
                    self.cfg,
                    v._crossing_lanes,
                    v.movement_lane,
                    st0,
                    st1,
                    ex,
                    why is not None,
                    before[v.id],
                    after,
                    prev,
                )
                name = agent_id(a, v.id)
                entered = a not in after.vehicles or not v._in_zone(after.vehicles[a])
                rewards[name], terms[name] = r, entered
                infos[name] = {
                    **self._agent_info(name),
                    "chosen": int(actions.get(name, STOP)),
                    "released": a in s.hold_released,
                    "executed": ex,
                    "override": why,
                    "reward_terms": parts,
                }
                s.executed[a] = ex
                if entered:
                    ended.append(a)
            s.finished.update(ended)
            s.agents = [a for a in acting[v.id] if a not in ended]
            ended_agents += [agent_id(a, v.id) for a in ended]
        obs = self._observations(ended_agents)  # the final observation of the agents that ended, too
        for v in self.views:
            self._add_new_agents(v)
        if not self.agents:
            self._advance_until_agents()
        elif self.time_s >= self.end_s or self.locked_up:
            self._finish()
        obs.update(self._observations([a for a in self.agents if a not in obs]))
        truncs = dict.fromkeys(obs, False)
        if self.done:
            for a in self.agents:
                truncs[a] = True
            for v in self.views:
                v.state.agents = []
        for a in obs:
            if a not in rewards:
                rewards[a] = 0.0
                terms[a] = False
                infos[a] = self._agent_info(a)
        return obs, rewards, terms, truncs, infos

    def close(self) -> None:
        if self.sim is not None:
            self.sim.close()
            self.sim = None

    def _read_route_file(self) -> None:
        """Each vehicle's type and movement at each junction (they never change), and the possible agents."""
        self._static = route_file_vehicles(self.network, self.scn.route_file)
        self.possible_agents = (
            [
                agent_id(vid, j)
                for vid, (is_cav, moves) in self._static.items()
                if is_cav
                for j, m in moves.items()
                if m in self.view[j].agent_movements
            ]
            if self.control
            else []
        )

    # -- what controllers read ----------------------------------------------------------------

    def graph_inputs(self, hdv_nodes: bool = False) -> list[tuple[JunctionView, GraphInput]]:
        """The graph input of every junction with agents (the paper's graph, per junction)."""
        return [(v, v.graph_input(None, hdv_nodes)) for v in self.views if v.state.agents]

    def counters(self) -> dict[str, float]:
        """The episode's counters summed over the junctions."""
        cs = [v.state.counters for v in self.views]
        return {
            "decisions": sum(c.decisions for c in cs),
            "overrides": sum(c.overrides for c in cs),
            "resolver_diff": sum(c.resolver_diff for c in cs),
            "hold_releases": sum(c.hold_releases for c in cs),
            "deadlock_s": sum(c.deadlock_s for c in cs),
            "locked_up": int(self.locked_up),
            "drain_limit_hit": int(any(c.drain_limit_hit for c in cs)),
        }

    # -- simulation ---------------------------------------------------------------------------

    def _sim_step(self, decision: bool = False) -> None:
        """One SUMO step, every junction's snapshot (whole if `decision`) and the watchdogs."""
        fast = self.sim.fast
        fast.step(0.0)
        self.time_s = fast.time()
        snaps, standing, results = self.reader.read(self.time_s)
        if decision:
            snaps = self.reader.complete(snaps)
        dt = self.cfg.sumo.step_length_s
        for v, snap, stands in zip(self.views, snaps, standing, strict=True):
            v.state.snapshot = snap
            v.alive = results
            if stands:
                v.state.counters.deadlock_s += dt
                v.standstill_s += dt
                if v.standstill_s >= self.cfg.episode.lockup_s:
                    v.state.counters.locked_up = True
                    self.locked_up = True
            else:
                v.standstill_s = 0.0

    def _complete_snapshots(self) -> None:
        """Every junction's current snapshot with its decision variables (a decision is made on
        it, or an observer reads it)."""
        for v, snap in zip(self.views, self.reader.complete([v.state.snapshot for v in self.views]), strict=True):
            v.state.snapshot = snap

    def _episode_over(self) -> bool:
        t = self.time_s
        return t >= self.end_s or self.locked_up or (t >= self.scn.horizon_s and self.sim.min_expected() == 0)

    def _finish(self) -> None:
        self.done = True
        hit = self.time_s >= self.end_s and self.sim.min_expected() > 0
        for v in self.views:
            v.state.done = True
            v.state.counters.drain_limit_hit = hit
        self._complete_snapshots()  # the last state an observer sees

    def _advance_until_agents(self) -> None:
        while True:
            for v in self.views:
                self._add_new_agents(v)
            if self.agents:
                return
            if self._episode_over():
                self._finish()
                return
            self._sim_step()
            for v in self.views:
                v._box_right_of_way()

    def _add_new_agents(self, v: JunctionView) -> None:
        s = v.state
        current = set(s.agents)
        new = [
            vid
            for vid, st in s.snapshot.vehicles.items()
            if st.is_cav
            and vid not in current
            and vid not in s.finished
            and st.movement in v.agent_movements
            and v._in_zone(st)
        ]
        if not new:
            return
        self._complete_snapshots()  # a decision follows: every junction's observations and graphs
        vehicles = s.snapshot.vehicles
        for vid in new:
            s.agents.append(vid)
            s.zone_entry_s[vid] = s.snapshot.time_s
            s.last_acc[vid] = vehicles[vid].acc_mps2
            v._set_speed_mode(vid, SPEED_MODE_STOP)

    def _observations(self, agents: list[str] | None = None) -> dict[str, np.ndarray]:
        names = self.agents if agents is None else agents
        out = {}
        by_view: dict[str, list[str]] = {}
        for name in names:
            vid, j = split_agent(name)
            by_view.setdefault(j, []).append(vid)
        for j, vids in by_view.items():
            v = self.view[j]
            obs = features.observations(self.cfg, v.state.snapshot, v.inbound_lanes, vids)
            out.update({agent_id(a, j): o for a, o in obs.items()})
        return out

    def _agent_info(self, agent: str) -> dict:
        vid, j = split_agent(agent)
        snap = self.view[j].state.snapshot
        st = snap.vehicles.get(vid)
        return {"movement": st.movement if st else None, "junction": j, "time_s": snap.time_s}


def _centres(network: Network) -> dict[str, tuple[float, float]]:
    net = read_net(str(network.net_file))
    return {j: tuple(net.getNode(j).getCoord()) for j in network.junctions}
