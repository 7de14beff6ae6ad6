"""The conflict resolver (execution level, after the policy, not part of the learning objective):
a pure function of one snapshot (SPEC section 3)."""

from __future__ import annotations

from collections.abc import Mapping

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


def resolve(
    actions: Mapping[str, int],
    acting: list[str],
    snap: Snapshot,
    conflicts: Mapping[str, frozenset[str]],
    movement_lane: Mapping[str, str],
    committed: set[str],
    entering: set[str] = frozenset(),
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
    movements that choose Go in the same step, the movement with the longest mean queue wait
    goes first (ties: the agent nearer the line, then the id); the others Stop. Same-movement
    agents never conflict.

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

    def wait_s(a: str) -> float:
        return snap.queue_wait_s[movement_lane[snap.vehicles[a].movement]]

    candidates.sort(key=lambda a: (-wait_s(a), snap.vehicles[a].dist_m, a))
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
