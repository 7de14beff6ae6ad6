"""The conflict resolver (execution level, after the policy, not part of the learning objective):
a pure function of one snapshot (SPEC section 3)."""

from __future__ import annotations

from collections.abc import Callable, Mapping

from hgrl.config import RESOLVER_ORDERS
from hgrl.env.state import GO, STOP, Snapshot, VehicleState

# Override reasons.
BOX_OCCUPIED = "box_occupied"  # a conflicting movement is in the box (or committed to it)
YIELD_PRIORITY = "yield_priority"  # a conflicting movement with a longer wait goes first
COMMITTED = "committed"  # a Stop of an agent that can no longer stop before its line: it goes on


def is_committed(st: VehicleState, decel_mps2: float, stop_gap_m: float) -> bool:
    """An agent moving under Go that can no longer stop before its line at `decel_mps2`."""
    stopping_m = st.speed_mps**2 / (2.0 * decel_mps2)
    return stopping_m > st.dist_m - stop_gap_m


def is_entering(st: VehicleState, decel_mps2: float, stop_gap_m: float, horizon_s: float, ready_m: float) -> bool:
    """A vehicle SUMO drives (an HDV, or a CAV that is not an agent) that may be in the box before
    the next decision: it stands ready at its line (within `ready_m`), or, keeping its speed for
    `horizon_s`, it could no longer stop before the line at `decel_mps2`."""
    if st.dist_m <= ready_m:
        return True
    ahead_m = st.dist_m - st.speed_mps * horizon_s
    return st.speed_mps**2 / (2.0 * decel_mps2) > ahead_m - stop_gap_m


Priority = Callable[[str], tuple]  # an agent's sort key: the smallest goes first


def passing_order(
    order: str,
    snap: Snapshot,
    movement_lane: Mapping[str, str],
    zone_entry_s: Mapping[str, float],
    platoon_m: float,
) -> Priority:
    """The sort key of `resolver.order` among the conflicting Go requests of one step (every key
    ends in the distance to the line, then the id, so the order is total):

    - `longest_wait` (the paper's): the longest mean queue wait of the agent's lane first;
    - `fcfs`: first come first served, the earliest entry into the control zone first;
    - `longest_queue`: the most halting vehicles on the lane first (ties: the longer wait);
    - `largest_platoon`: the most vehicles of the lane within `platoon_m` of its line first (ties:
      the longer wait), so that a Go lets the most vehicles through;
    - `nearest`: the agent nearest its line first.
    """
    if order not in RESOLVER_ORDERS:
        raise ValueError(f"unknown passing order {order!r} (one of {', '.join(RESOLVER_ORDERS)})")
    vehicles, waits, queues = snap.vehicles, snap.queue_wait_s, snap.queue_veh

    def lane(a: str) -> str:
        return movement_lane[vehicles[a].movement]

    def dist(a: str) -> float:
        return vehicles[a].dist_m

    if order == "longest_wait":
        return lambda a: (-waits[lane(a)], dist(a), a)
    if order == "fcfs":
        return lambda a: (zone_entry_s.get(a, snap.time_s), dist(a), a)
    if order == "longest_queue":
        return lambda a: (-queues[lane(a)], -waits[lane(a)], dist(a), a)
    if order == "largest_platoon":
        near: dict[str, int] = {}
        for st in vehicles.values():
            if st.inbound and st.dist_m <= platoon_m:
                near[st.lane] = near.get(st.lane, 0) + 1
        return lambda a: (-near.get(lane(a), 0), -waits[lane(a)], dist(a), a)
    return lambda a: (dist(a), a)


def resolve(
    actions: Mapping[str, int],
    acting: list[str],
    snap: Snapshot,
    conflicts: Mapping[str, frozenset[str]],
    movement_lane: Mapping[str, str],
    committed: set[str],
    entering: set[str] = frozenset(),
    priority: Priority | None = None,
) -> tuple[dict[str, int], dict[str, str | None]]:
    """Executed action and override reason per agent.

    Invariant (tested on random snapshots): a Go of an agent that is not in `committed` is
    executed only if
      1. no vehicle of a conflicting movement, CAV or HDV, is in the box, in `committed` (agents
         that chose Go earlier and can no longer stop before their line) or in `entering`
         (vehicles SUMO drives that may be in the box before the next decision), and
      2. no other Go executed in the same step is of a conflicting movement.
    Committed agents keep their Go whatever they choose now: one that chooses Stop could only
    brake at or inside its line, so its Stop runs as Go, an override with its own reason
    (`COMMITTED`). Among agents of mutually conflicting
    movements that choose Go in the same step, the one first by `priority` goes first (None: the
    paper's order, the movement with the longest mean queue wait, ties: the agent nearer the
    line, then the id; `passing_order` gives the others); the others Stop. Same-movement agents
    never conflict. The invariant holds whatever the order.

    Why this cannot lock up (`IntersectionEnv` supplies the rest): CAVs enter only a box free of
    conflicting traffic; a CAV held at Stop does not claim its link, so HDVs never wait for it;
    inside the box a released CAV ignores foes only while nothing but CAVs can cross its path
    (conflicting CAVs are never admitted together), and obeys SUMO's junction rules, as the
    HDVs do, while a conflicting HDV is in the box or about to enter. The watchdog ends and
    flags any episode where this fails (`locked_up`).
    """
    occupied = {v.movement for v in snap.vehicles.values() if v.in_box}
    occupied |= {snap.vehicles[a].movement for a in committed | set(entering)}
    executed = {a: STOP for a in acting}
    reasons: dict[str, str | None] = {a: None for a in acting}
    for a in committed:
        executed[a] = GO
        if actions.get(a, STOP) != GO:
            reasons[a] = COMMITTED
    granted: set[str] = set()
    candidates = [a for a in acting if actions.get(a, STOP) == GO and a not in committed]

    candidates.sort(key=priority or passing_order("longest_wait", snap, movement_lane, {}, 0.0))
    for a in candidates:
        m = snap.vehicles[a].movement
        foes = conflicts[m]
        if foes & occupied:
            reasons[a] = BOX_OCCUPIED
        elif foes & granted:
            reasons[a] = YIELD_PRIORITY
        else:
            executed[a] = GO
            granted.add(m)
    return executed, reasons
