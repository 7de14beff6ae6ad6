"""The SUMO reader: one simulation step of the junction turned into a `Snapshot`, in one pass.

What a step costs is what it reads (measured by `python -m hgrl.cli.bench env`), so it reads only
what a step needs:
- the vehicles on the inbound lanes and in the box, by a subscription per vehicle from its
  departure (SUMO's junction context subscription would return the exit lanes too: the network
  is 100 m approaches and exits around a 30 m box); a vehicle is unsubscribed once it is on an
  exit lane, unless it is an agent (its last step's reward reads its state there);
- every step, lane, position on the lane and speed (what the watchdog, the speed commands, the
  release into the box and the box's right of way use);
- at a decision step, the rest (acceleration, x/y, angle, waiting times) and the lane queues,
  for the vehicles in the snapshot (`complete`);
- type and route, which never change, from the route file once.
With `every_step` (observation faults: their delay buffer and their draws per vehicle want the
snapshot of every step, exit lanes included) every step is read whole, as SUMO's junction context
subscription returned it.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Callable, Collection
from pathlib import Path

from hgrl import scenario
from hgrl.env.state import HALTING_SPEED_MPS, LANE_LENGTH_M, Snapshot, VehicleState
from hgrl.sim import DECISION_VARS, STEP_VARS, Simulation

BOX_PREFIX = f":{scenario.JUNCTION_ID}_"  # internal lanes of the junction = the box
_LANE, _POS, _SPEED = STEP_VARS
_ACC, _XY, _ANGLE, _WAIT, _ACC_WAIT = DECISION_VARS
_UNREAD = math.nan  # a decision variable of a step that is not a decision step


def route_file_vehicles(route_file: Path) -> dict[str, tuple[str, bool]]:
    """vehicle id -> (movement = route id, is a CAV), from the route file."""
    root = ET.parse(route_file).getroot()
    return {v.get("id"): (v.get("route"), v.get("type") == "cav") for v in root.iter("vehicle")}


class SnapshotReader:
    """Reads one running simulation's junction into snapshots (module docstring)."""

    def __init__(
        self,
        sim: Simulation,
        inbound_lanes: list[str],
        static: dict[str, tuple[str, bool]],
        lane_length: Callable[[str], float],
        every_step: bool = False,
    ):
        self.sim = sim
        self.inbound_lanes = inbound_lanes
        self._inbound = frozenset(inbound_lanes)
        self.static = static
        self.lane_length = lane_length
        self.every_step = every_step
        self._vars = STEP_VARS + DECISION_VARS if every_step else STEP_VARS
        self._lane_kinds: dict[str, tuple[bool, bool, float]] = {}  # lane -> (inbound, in the box, length)
        f = sim.fast
        self._decision = (f.acceleration, f.position, f.angle, f.waiting, f.accumulated_waiting)

    def subscribe(self, vehicles: Collection[str] = ()) -> None:
        """Subscribe `vehicles` (those already in the network: after loading a saved state, whose
        subscriptions SUMO drops); the ones that depart later are subscribed by `read`."""
        for vid in vehicles:
            self.sim.subscribe_vehicle(vid, self._vars)

    def read(self, time_s: float, keep: Collection[str]) -> tuple[Snapshot, bool]:
        """The snapshot of the step just simulated (whole with `every_step`, else without the
        decision variables until `complete`), and whether vehicles are in the box and none of
        them moves (the watchdog's test). `keep`: vehicles kept on an exit lane (the agents)."""
        f = self.sim.fast
        subscribe, variables = f.subscribe, self._vars
        for vid in f.departed():
            subscribe(vid, variables)
        static, every, kinds = self.static, self.every_step, self._lane_kinds
        new = tuple.__new__  # VehicleState(...) without the frame of its generated __new__
        vehicles = {}
        box_any = box_moving = False
        unsubscribe = f.unsubscribe
        for vid, d in f.results().items():
            lane = d[_LANE]
            kind = kinds.get(lane)
            if kind is None:
                kind = self._lane_kind(lane)
            inbound, in_box, length_m = kind
            speed = d[_SPEED]
            if in_box:
                box_any = True
                if speed >= HALTING_SPEED_MPS:
                    box_moving = True
            elif not inbound and not every and vid not in keep:
                unsubscribe(vid)  # on its exit lane: nothing reads it any more
                continue
            pos = d[_POS]
            movement, is_cav = static[vid]
            if every:
                x, y = d[_XY]
                acc, wait, acc_wait, heading = d[_ACC], d[_WAIT], d[_ACC_WAIT], d[_ANGLE]
            else:
                x = y = acc = wait = acc_wait = heading = _UNREAD
            vehicles[vid] = new(
                VehicleState,
                (
                    movement,
                    is_cav,
                    x,
                    y,
                    speed,
                    acc,
                    lane,
                    LANE_LENGTH_M - pos if inbound else 0.0,
                    wait,
                    in_box,
                    inbound,
                    acc_wait,
                    min(pos / length_m, 1.0) if in_box else 0.0,
                    heading,
                ),
            )
        snap = Snapshot(time_s, vehicles, None, None)
        if every:
            snap = self._with_queues(snap)
        return snap, box_any and not box_moving

    def _lane_kind(self, lane: str) -> tuple[bool, bool, float]:
        inbound = lane in self._inbound
        in_box = not inbound and lane.startswith(BOX_PREFIX)
        kind = self._lane_kinds[lane] = (inbound, in_box, self.lane_length(lane) if in_box else 0.0)
        return kind

    def complete(self, snap: Snapshot) -> Snapshot:
        """The snapshot with its decision variables and lane queues (a new object: snapshots
        already handed out keep what they had)."""
        if snap.queue_veh is not None:
            return snap
        acceleration, position, angle, waiting, accumulated = self._decision
        new = tuple.__new__
        vehicles = {}
        for vid, st in snap.vehicles.items():
            x, y = position(vid)
            movement, is_cav, _, _, speed, _, lane, dist, _, in_box, inbound, _, progress, _ = st
            vehicles[vid] = new(
                VehicleState,
                (
                    movement,
                    is_cav,
                    x,
                    y,
                    speed,
                    acceleration(vid),
                    lane,
                    dist,
                    waiting(vid),
                    in_box,
                    inbound,
                    accumulated(vid),
                    progress,
                    angle(vid),
                ),
            )
        return self._with_queues(Snapshot(snap.time_s, vehicles, None, None))

    def _with_queues(self, snap: Snapshot) -> Snapshot:
        return with_queues(snap, self.inbound_lanes)


def with_queues(snap: Snapshot, inbound_lanes: list[str]) -> Snapshot:
    """The snapshot with the halting vehicles per inbound lane and their mean waiting time."""
    queue = dict.fromkeys(inbound_lanes, 0)
    wait = dict.fromkeys(inbound_lanes, 0.0)
    for st in snap.vehicles.values():
        if st.inbound and st.speed_mps < HALTING_SPEED_MPS:
            queue[st.lane] += 1
            wait[st.lane] += st.waiting_s
    for lane, n in queue.items():
        if n:
            wait[lane] /= n
    snap.queue_veh, snap.queue_wait_s = queue, wait
    return snap
