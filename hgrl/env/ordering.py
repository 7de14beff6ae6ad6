"""The environment of HGRL (order): an agent's action is its priority level, not Stop/Go.

Every agent asks Go; the resolver admits the conflicting requests of a step in the order of the
levels, the highest first, and among equal levels in its own order (`resolver.order`). So the
policy chooses the passing order and nothing else: it cannot hold a lane, and the resolver's
invariant, the box's right of way and the watchdog are those of the Stop/Go environment. Why no
Stop head: what the resolver gains by its passing order alone (Resolver (best order) against
Resolver) is several times what Stop/Go HGRL gains over the resolver, and the order planner (its
search over orders) is the reference this row is paired with.
"""

from __future__ import annotations

import functools

from gymnasium import spaces

from hgrl.env.core import IntersectionEnv
from hgrl.env.resolver import Priority, resolve
from hgrl.env.state import GO, Snapshot


def level_priority(levels: dict[str, float], base: Priority) -> Priority:
    """The resolver's sort key under priority levels: the highest level first, `base` (the
    resolver's own order) among equal ones; an agent without a level is at level 0."""
    return lambda a: (-levels.get(a, 0), *base(a))


class OrderEnv(IntersectionEnv):
    """`IntersectionEnv` whose agents choose a priority level in [0, hgrl_order.levels): an
    integer (the action space's, as a training episode samples it) or a real number in
    [0, levels - 1] (a greedy policy's expected level, `hgrl.learn.order.OrderController`)."""

    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self._act_space = spaces.Discrete(self.cfg.hgrl_order.levels)
        self._levels: dict[str, float] = {}  # the current decision step's levels

    @functools.cache  # noqa: B019  (one space object per agent, as PettingZoo asks)
    def action_space(self, agent: str) -> spaces.Discrete:
        return self._act_space

    def priority(self, snap: Snapshot) -> Priority:
        """The resolver's order under the step's levels: the highest level first, the resolver's
        own order among equal ones."""
        return level_priority(self._levels, super().priority(snap))

    def execute(self, actions: dict[str, float], acting: list[str], snap: Snapshot):
        """Every agent's Go through the resolver in the order of its level; the count of
        decisions executed otherwise than under the resolver alone in its own order."""
        n = self._act_space.n
        for a in acting:
            if not 0 <= actions.get(a, 0) <= n - 1:
                raise ValueError(f"priority level of {a} must be in [0, {n - 1}], got {actions[a]}")
        self._levels = {a: float(actions.get(a, 0)) for a in acting}
        go = dict.fromkeys(acting, GO)
        executed, reasons, _ = super().execute(go, acting, snap)
        committed, entering = self.occupying(acting, snap)
        own = super().priority(snap)
        alone, _ = resolve(go, acting, snap, self.conflicts, self.movement_lane, committed, entering, own)
        return executed, reasons, sum(executed[a] != alone[a] for a in acting)
