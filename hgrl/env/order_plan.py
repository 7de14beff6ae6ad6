"""Passing orders of platoons: the order planner's crossing-time model, its branch and bound over
orders, and the execution of a chosen order through the resolver. Pure functions of one
snapshot, as the resolver is (`hgrl.env.resolver`); the lookahead that checks the best orders in
SUMO is `hgrl.env.lookahead`, the controller `hgrl.baselines.order_planner`.

A platoon is a run of vehicles of one agent movement's inbound lane whose free-flow arrival
times at the line follow each other within `platoon_gap_s`. An order is a sequence of platoons;
executed, a platoon is *due* while no platoon earlier in the order of a conflicting movement still
has a vehicle short of the box, and an agent of a platoon that is not due Stops (the resolver
then admits the due agents, earlier platoons first; `plan_actions`, `plan_priority`).
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

from hgrl.env.resolver import Priority
from hgrl.env.state import GO, SPEED_LIMIT_MPS, STOP, Snapshot

# One planned platoon: (movement, the ids of its vehicles, nearest the line first). A plan is a
# tuple of them, the first to pass first; () is no plan (the resolver's own order).
Platoon = tuple[str, tuple[str, ...]]
Plan = tuple[Platoon, ...]
# What the order planner executes: a plan under a passing order rule of `resolver.order` (None: the
# cell's own). (None, ()) is the resolver alone under its own order.
Choice = tuple[str | None, Plan]
NO_PLAN: Choice = (None, ())


@dataclass(frozen=True)
class CrossingModel:
    """The crossing-time model that scores an order (`order_planner` in params.yaml)."""

    accel_mps2: float  # a free vehicle reaches the line accelerating at this up to the speed limit
    headway_s: float  # saturation headway: a lane's vehicles cross the line at least this far apart
    clearance_s: float  # after a platoon's last vehicle crosses, a conflicting one may start this late
    platoon_gap_s: float  # a lane's next vehicle arriving later than this after the last starts a platoon


@dataclass(frozen=True)
class PlannedPlatoon:
    """A platoon with the model's free-flow arrival time of each of its vehicles."""

    movement: str
    vehicles: tuple[str, ...]
    free_s: tuple[float, ...]  # seconds from now until each vehicle could be at the line


def free_arrival_s(dist_m: float, speed_mps: float, accel_mps2: float, vmax_mps: float = SPEED_LIMIT_MPS) -> float:
    """Seconds to cover `dist_m` from `speed_mps`, accelerating at `accel_mps2` up to `vmax_mps`."""
    if dist_m <= 0.0:
        return 0.0
    v = min(speed_mps, vmax_mps)
    t_max = (vmax_mps - v) / accel_mps2
    d_acc = v * t_max + 0.5 * accel_mps2 * t_max**2
    if d_acc >= dist_m:
        return (-v + math.sqrt(v * v + 2.0 * accel_mps2 * dist_m)) / accel_mps2
    return t_max + (dist_m - d_acc) / vmax_mps


def platoons(
    snap: Snapshot, movement_lane: Mapping[str, str], movements: list[str], model: CrossingModel, max_platoons: int
) -> list[PlannedPlatoon]:
    """The platoons of `movements` short of the line in `snap`, nearest first per lane; of all of
    them the `max_platoons` that arrive first (the branching limit). Every vehicle of the lane
    counts, CAV or HDV: an HDV takes the line's time as a CAV does."""
    lane_movement = {movement_lane[m]: m for m in movements}
    by_lane: dict[str, list[tuple[float, str, float]]] = {}
    for vid, st in snap.vehicles.items():
        if st.inbound and st.lane in lane_movement:
            t = free_arrival_s(st.dist_m, st.speed_mps, model.accel_mps2)
            by_lane.setdefault(st.lane, []).append((st.dist_m, vid, t))
    out: list[PlannedPlatoon] = []
    for lane in sorted(by_lane):
        runs: list[list[tuple[str, float]]] = []
        last = -math.inf
        for _, vid, t in sorted(by_lane[lane]):
            t = max(t, last)  # a vehicle cannot reach the line before the one ahead of it
            if not runs or t - last > model.platoon_gap_s:
                runs.append([])
            runs[-1].append((vid, t))
            last = t
        for run in runs:
            out.append(PlannedPlatoon(lane_movement[lane], tuple(v for v, _ in run), tuple(t for _, t in run)))
    # the first to arrive: a lane's later platoon arrives after its earlier ones, so it is kept
    # only with them
    out.sort(key=lambda p: (p.free_s[0], p.movement))
    return out[:max_platoons]


def schedule_delay_s(
    order: list[PlannedPlatoon], conflicts: Mapping[str, frozenset[str]], model: CrossingModel
) -> float:
    """Total delay [vehicle-s] of the vehicles of `order` under the crossing-time model: a
    platoon's first vehicle crosses at its free arrival, after its lane's previous vehicle by a
    headway, and after every conflicting movement's last crossing by the clearance; the rest
    follow at their free arrival or a headway behind. Delays only grow as platoons are added."""
    return _Schedule(conflicts, model).extend_all(order)


class _Schedule:
    """A partial schedule of the crossing-time model, extended one platoon at a time."""

    def __init__(self, conflicts: Mapping[str, frozenset[str]], model: CrossingModel):
        self.conflicts, self.model = conflicts, model
        self.last_cross: dict[str, float] = {}  # movement -> its last vehicle's crossing time
        self.delay_s = 0.0

    def copy(self) -> _Schedule:
        s = _Schedule(self.conflicts, self.model)
        s.last_cross, s.delay_s = dict(self.last_cross), self.delay_s
        return s

    def extend(self, p: PlannedPlatoon) -> None:
        h, c = self.model.headway_s, self.model.clearance_s
        start = self.last_cross.get(p.movement, -math.inf) + h
        for m in self.conflicts[p.movement]:
            if m in self.last_cross:
                start = max(start, self.last_cross[m] + c)
        t = -math.inf
        for i, free in enumerate(p.free_s):
            t = max(free, start if i == 0 else t + h)
            self.delay_s += t - free
        self.last_cross[p.movement] = t

    def extend_all(self, order: list[PlannedPlatoon]) -> float:
        for p in order:
            self.extend(p)
        return self.delay_s


def best_orders(
    found: list[PlannedPlatoon], conflicts: Mapping[str, frozenset[str]], model: CrossingModel, k: int
) -> list[tuple[float, list[PlannedPlatoon]]]:
    """The `k` orders of `found` with the least total delay under the crossing-time model, best
    first, as (delay, order); each a different order of the conflicting platoons (orders that
    differ only by swapping platoons of movements that do not conflict schedule the same and are
    searched once). A lane's platoons keep their lane order. Depth-first branch and bound: a
    partial order's delay bounds every completion of it from below (delays only grow), so a branch
    is cut once it is no better than the k-th best complete order."""
    n = len(found)
    if k < 1 or n == 0:
        return []
    related = [[p.movement == q.movement or q.movement in conflicts[p.movement] for q in found] for p in found]
    ahead = [  # platoons of the same lane nearer the line (they pass first)
        {j for j in range(n) if found[j].movement == found[i].movement and found[j].free_s[0] < found[i].free_s[0]}
        for i in range(n)
    ]
    best: list[tuple[float, tuple[int, ...]]] = []
    keys: dict[tuple[int, ...], frozenset] = {}

    def bound() -> float:
        return best[-1][0] if len(best) >= k else math.inf

    def key(order: tuple[int, ...]) -> frozenset:
        return frozenset((i, j) for x, i in enumerate(order) for j in order[x + 1 :] if related[i][j])

    def search(prefix: list[int], placed: set[int], sched: _Schedule) -> None:
        if len(prefix) == n:
            order = tuple(prefix)
            keys[order] = key(order)
            if any(keys[o] == keys[order] for _, o in best):
                return  # the same order of the conflicting platoons, found through another interleaving
            best.append((sched.delay_s, order))
            best.sort()
            del best[k:]
            return
        for i in range(n):
            if i in placed or not ahead[i] <= placed:
                continue
            if prefix and not related[prefix[-1]][i] and i < prefix[-1]:
                continue  # the swap of two unrelated neighbours: searched the other way round
            nxt = sched.copy()
            nxt.extend(found[i])
            if nxt.delay_s >= bound():
                continue
            prefix.append(i)
            placed.add(i)
            search(prefix, placed, nxt)
            placed.discard(i)
            prefix.pop()

    search([], set(), _Schedule(conflicts, model))
    return [(d, [found[i] for i in order]) for d, order in best]


def as_plan(order: list[PlannedPlatoon]) -> Plan:
    return tuple((p.movement, p.vehicles) for p in order)


def precedence(plan: Plan, conflicts: Mapping[str, frozenset[str]]) -> frozenset[tuple[str, str]]:
    """What a plan decides: which of each pair of conflicting platoons passes first, as pairs of
    their lead vehicles (two plans with the same precedence execute the same)."""
    out = set()
    for i, (m, vs) in enumerate(plan):
        for m2, vs2 in plan[i + 1 :]:
            if m2 in conflicts[m]:
                out.add((vs[0], vs2[0]))
    return frozenset(out)


def _pending(vehicles: tuple[str, ...], snap: Snapshot) -> bool:
    """A platoon still has a vehicle short of the box."""
    for v in vehicles:
        st = snap.vehicles.get(v)
        if st is not None and st.inbound:
            return True
    return False


def plan_rank(plan: Plan) -> dict[str, int]:
    """Vehicle -> the position of its platoon in the plan."""
    return {v: i for i, (_, vs) in enumerate(plan) for v in vs}


def plan_actions(
    plan: Plan, acting: list[str], snap: Snapshot, conflicts: Mapping[str, frozenset[str]]
) -> dict[str, int]:
    """The actions that execute `plan`: Stop for an agent while a platoon earlier in the plan (or
    any planned platoon, for an agent the plan does not list) of a conflicting movement still has
    a vehicle short of the box; Go otherwise. The resolver still checks every Go; committed agents
    go on whatever they are given, released ones (env.max_hold_s) too."""
    if not plan:
        return dict.fromkeys(acting, GO)
    rank = plan_rank(plan)
    pending = [(i, m) for i, (m, vs) in enumerate(plan) if _pending(vs, snap)]
    out = {}
    for a in acting:
        r = rank.get(a, len(plan))
        m = snap.vehicles[a].movement
        foes = conflicts[m]
        out[a] = STOP if any(i < r and m2 in foes for i, m2 in pending) else GO
    return out


def plan_priority(plan: Plan, base: Priority) -> Priority:
    """The resolver's passing order under a plan: earlier platoons first, agents the plan does
    not list after them; `base` (the resolver's own key) within a rank."""
    if not plan:
        return base
    rank = plan_rank(plan)
    n = len(plan)
    return lambda a: (rank.get(a, n), *base(a))


def plan_pending(plan: Plan, snap: Snapshot) -> bool:
    """A plan still has a platoon to pass."""
    return any(_pending(vs, snap) for _, vs in plan)
