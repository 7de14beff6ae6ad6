"""The lookahead planner's candidate joint actions and its choice among them: pure functions of one
snapshot, as the resolver is (`hgrl.env.resolver`); the lookahead that scores them is
`hgrl.env.lookahead`."""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence

from hgrl.env.resolver import Priority, resolve
from hgrl.env.state import GO, STOP, Snapshot


def candidates(
    acting: list[str],
    snap: Snapshot,
    conflicts: Mapping[str, frozenset[str]],
    movement_lane: Mapping[str, str],
    committed: set[str],
    entering: set[str],
    kinds: Sequence[str],
    waiting_m: float,
    holdable: Collection[str] | None = None,
    released: Collection[str] = frozenset(),
    priority: Priority | None = None,
) -> list[dict[str, int]]:
    """The joint actions the planner compares at one decision step, the resolver's own first.

    The resolver's action is every agent Go (`resolve` then orders the box). With "hold_each" in
    `kinds`, a further candidate per movement the resolver grants this step (an agent of it
    executed Go that is not in `committed`), in name order, while a movement conflicting with it
    has a CAV within `waiting_m` of its line that is not granted: the same joint action with that
    movement's agents at Stop. Only movements in `holdable` (None: any) are held back; committed
    agents (they can no longer stop) and `released` ones (past env.max_hold_s: their Stops
    execute as Go) are never held.

    Invariant (tested on random snapshots): the first candidate is every agent Go; every other
    one differs from it only by Stops of one granted movement's agents; no two candidates
    execute the same action through `resolve` (a hold that changes nothing is dropped), so a
    single candidate means there is nothing to branch on. Every candidate still goes through
    the resolver when executed, so none can admit conflicting movements together.
    """
    go = dict.fromkeys(acting, GO)
    out = [go]
    if "hold_each" not in kinds:
        return out

    def executed(actions: dict[str, int]) -> tuple:
        done, _ = resolve(actions, acting, snap, conflicts, movement_lane, committed, entering, priority)
        return tuple(sorted(done.items()))

    base = dict(executed(go))
    granted = sorted({snap.vehicles[a].movement for a in acting if base[a] == GO and a not in committed})
    waiting = {
        st.movement
        for vid, st in snap.vehicles.items()
        if st.is_cav and st.inbound and st.dist_m <= waiting_m and base.get(vid) != GO
    }
    seen = {tuple(sorted(base.items()))}
    for m in granted:
        if (holdable is not None and m not in holdable) or not conflicts[m] & waiting:
            continue
        held = {
            a: STOP if snap.vehicles[a].movement == m and a not in committed and a not in released else GO
            for a in acting
        }
        key = executed(held)
        if key not in seen:
            seen.add(key)
            out.append(held)
    return out


def best(scores: Sequence[float]) -> int:
    """The candidate to execute: the lowest score, ties to the earlier candidate (the resolver's
    own action is the first, so the planner departs from it only for a strictly better score)."""
    if not scores:
        raise ValueError("best: no scores")
    return min(range(len(scores)), key=lambda k: (scores[k], k))
