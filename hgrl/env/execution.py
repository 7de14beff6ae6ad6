"""The execution level between the policy and SUMO (SPEC section 3): the conflict resolver's
inputs, the hold bound, the agents' speed commands, their release into the box and the box's
right of way. Not part of the learning objective: the policy chooses Stop/Go, this executes it."""

from __future__ import annotations

import functools
import math

from hgrl.env.order_plan import plan_actions, plan_priority
from hgrl.env.resolver import Priority, is_committed, is_entering, passing_order, resolve
from hgrl.env.state import GO, SPEED_LIMIT_MPS, STOP, Snapshot, VehicleState
from hgrl.sim import SPEED_MODE_DEFAULT, SPEED_MODE_GO, SPEED_MODE_STOP


class ExecutionLayer:
    """The execution methods of `hgrl.env.core.IntersectionEnv` (its `cfg`, `sim`, `state`,
    `conflicts`, `movement_lane` and `agent_movements`); `YanEnv` replaces the resolver and the
    speed command, the rest is shared."""

    # -- the conflict resolver ------------------------------------------------------------

    def resolve(
        self, actions: dict[str, int], acting: list[str], snap: Snapshot
    ) -> tuple[dict[str, int], dict[str, str | None]]:
        """Executed action and override reason per agent (`hgrl.env.resolver.resolve`)."""
        committed, entering = self.occupying(acting, snap)
        order = self.priority(snap)
        return resolve(actions, acting, snap, self.conflicts, self.movement_lane, committed, entering, order)

    def priority(self, snap: Snapshot) -> Priority:
        """The resolver's passing order at this snapshot: `resolver.order` (or the rule the order
        planner chose), under the order planner's plan while one is executed
        (`hgrl.env.order_plan.plan_priority`)."""
        r, s = self.cfg.resolver, self.state
        base = passing_order(s.order_rule or r.order, snap, self.movement_lane, s.zone_entry_s, r.platoon_m)
        return plan_priority(s.order_plan, base)

    def plan_actions(self) -> dict[str, int]:
        """The current agents' actions that execute the order planner's plan (every agent Go
        without one; `hgrl.env.order_plan.plan_actions`)."""
        return plan_actions(self.state.order_plan, list(self.state.agents), self.state.snapshot, self.conflicts)

    def execute(self, actions: dict[str, int], acting: list[str], snap: Snapshot):
        """(executed, reasons) of a decision step through the hold bound and the resolver, and
        the count of decisions executed otherwise than under the resolver alone."""
        chosen = actions
        committed, entering = self.occupying(acting, snap)
        actions = self._release_holds(actions, acting, snap)
        order = self.priority(snap)
        executed, reasons = resolve(
            actions, acting, snap, self.conflicts, self.movement_lane, committed, entering, order
        )
        for a in self.state.hold_released.intersection(acting):
            if chosen.get(a, STOP) == STOP:
                reasons[a] = None  # a refused release is the agent's own Stop, not an override
        if all(actions.get(a, STOP) == GO for a in acting):
            return executed, reasons, 0  # everyone Go: this *is* what the resolver alone executes
        alone, _ = resolve(
            dict.fromkeys(acting, GO), acting, snap, self.conflicts, self.movement_lane, committed, entering, order
        )
        return executed, reasons, sum(executed[a] != alone[a] for a in acting)

    def occupying(self, acting: list[str], snap: Snapshot) -> tuple[set[str], set[str]]:
        """What counts as in the box besides the vehicles inside it: the committed agents (Go
        earlier, can no longer stop) and the vehicles SUMO drives that are about to enter."""
        v, e = self.cfg.vehicles, self.cfg.env
        executed = self.state.executed
        agents = set(acting)
        committed = {
            a for a in acting if executed.get(a) == GO and is_committed(snap.vehicles[a], v.decel_mps2, e.stop_gap_m)
        }
        entering = {vid for vid, st in snap.vehicles.items() if vid not in agents and self._entering(st)}
        return committed, entering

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
        s = self.state
        for a in acting:
            if a in s.hold_released or actions.get(a, STOP) != STOP:
                continue
            if snap.vehicles[a].waiting_s >= bound and s.executed.get(a) == STOP:
                s.hold_released.add(a)
                s.counters.hold_releases += 1
        return {a: GO if a in s.hold_released else actions.get(a, STOP) for a in acting}

    def sumo_driven(self, st: VehicleState) -> bool:
        """HDVs, and CAVs of movements that are never agents (right turns by default). CAVs of
        agent movements still short of the zone become agents and can stop."""
        return not (st.is_cav and st.movement in self.agent_movements)

    def _entering(self, st: VehicleState) -> bool:
        """A vehicle SUMO drives that may be in the box before the next decision."""
        v, e = self.cfg.vehicles, self.cfg.env
        return (
            st.inbound
            and self.sumo_driven(st)
            and is_entering(st, v.decel_mps2, e.stop_gap_m, e.entry_lookahead_s, e.entry_ready_m)
        )

    # -- speed commands -------------------------------------------------------------------

    def _command(self, executed: dict[str, int]) -> None:
        """Speed commands of one simulation step for the agents still in the zone, each sent only
        when it differs from the last one sent (SUMO keeps a speed mode and a commanded speed
        until they are changed)."""
        s = self.state
        vehicles = s.snapshot.vehicles
        commanded = s.commanded
        fast = self.sim.fast
        released, go = s.released, self._go_command
        for a, action in executed.items():
            if a in released:
                continue
            st = vehicles.get(a)
            if st is None:
                continue
            last = commanded.get(a)
            if action == GO and last == go:
                continue  # a Go held: nothing to send (its command depends on nothing but the action)
            mode, speed = self._speed_command(action, st)
            last_mode, last_speed = (None, None) if last is None else last
            if mode != last_mode:
                fast.set_speed_mode(a, mode)
            if speed != last_speed:
                fast.set_speed(a, speed)
            commanded[a] = (mode, speed)

    _go_command = (SPEED_MODE_GO, SPEED_LIMIT_MPS)  # what `_speed_command` sends for a Go (None: it depends)

    def _speed_command(self, action: int, st: VehicleState) -> tuple[int, float]:
        """(speed mode, speed) of one agent for one simulation step: Go accelerates at a_max
        towards the speed limit (SUMO's safe speed still applies), Stop follows the IDM towards
        a standing virtual leader at the line."""
        if action == GO:
            return SPEED_MODE_GO, SPEED_LIMIT_MPS
        return SPEED_MODE_STOP, max(0.0, st.speed_mps + self._stop_acc(st) * self.cfg.sumo.step_length_s)

    def _set_speed_mode(self, vid: str, mode: int) -> None:
        """A speed mode sent outside `_command` (an agent's first, a restored episode's)."""
        self.sim.fast.set_speed_mode(vid, mode)
        self.state.commanded[vid] = (mode, self.state.commanded.get(vid, (None, None))[1])

    def _stop_acc(self, st: VehicleState) -> float:
        """IDM acceleration towards a standing virtual leader at the stop line."""
        a, tau, b2, jam, floor = self._idm
        v = st.speed_mps
        s_star = jam + v * tau + v**2 / b2
        acc = a * (1.0 - (v / SPEED_LIMIT_MPS) ** 4 - (s_star / max(st.dist_m, 0.01)) ** 2)
        return max(acc, floor)

    @functools.cached_property
    def _idm(self) -> tuple[float, float, float, float, float]:
        """The IDM's constants of `_stop_acc`: a_max, tau, 2 sqrt(a b), jam gap, -emergency decel."""
        v = self.cfg.vehicles
        return (
            v.accel_mps2,
            v.tau_s,
            2.0 * math.sqrt(v.accel_mps2 * v.decel_mps2),
            self.cfg.env.stop_gap_m,
            -v.emergency_decel_mps2,
        )

    # -- the box --------------------------------------------------------------------------

    def _release_entered(self, acting: list[str]) -> None:
        """Hand a CAV that has entered the box back to SUMO's car following."""
        s = self.state
        vehicles = s.snapshot.vehicles
        for a in acting:
            if a in s.released:
                continue
            st = vehicles.get(a)
            if st is not None and not self._in_zone(st):
                self.sim.fast.set_speed(a, -1.0)
                s.released.add(a)
                s.box_mode[a] = SPEED_MODE_GO  # as commanded in the zone
        self._box_right_of_way()

    def _box_right_of_way(self) -> None:
        """SUMO's junction checks for the released CAVs in the box: off while only CAVs can cross
        their path (the resolver already keeps conflicting CAVs apart, and a CAV that never waits
        for a foe cannot be part of a mutual wait), on while a vehicle SUMO drives of a conflicting
        movement is in the box or about to enter it, so that CAV and HDV yield by one rule."""
        box_mode = self.state.box_mode
        if not box_mode:
            return
        vehicles = self.state.snapshot.vehicles
        conflicts = self.conflicts
        watched = set().union(*(conflicts[vehicles[a].movement] for a in box_mode if a in vehicles))
        threats = {  # of the movements that can cross a released CAV's path
            st.movement
            for st in vehicles.values()
            if st.movement in watched and self.sumo_driven(st) and (st.in_box or self._entering(st))
        }
        for a in list(box_mode):
            st = vehicles.get(a)
            if st is None or not st.in_box:
                del box_mode[a]  # out of the box: no junction ahead
                continue
            mode = SPEED_MODE_DEFAULT if self.conflicts[st.movement] & threats else SPEED_MODE_GO
            if box_mode.get(a) != mode:
                self.sim.fast.set_speed_mode(a, mode)
                box_mode[a] = mode
