"""What the environment knows of the traffic at one time: vehicle states and lane queues."""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from typing import NamedTuple

STOP, GO = 0, 1
HALTING_SPEED_MPS = 0.1  # SUMO's threshold for "halting" and for waiting time
LANE_LENGTH_M = 100.0
SPEED_LIMIT_MPS = 13.89


class VehicleState(NamedTuple):
    """One vehicle near the junction at one simulation step."""

    movement: str  # route id = movement name, e.g. "N-L"
    is_cav: bool
    x_m: float  # relative to the junction centre
    y_m: float
    speed_mps: float
    acc_mps2: float
    lane: str
    dist_m: float  # distance from the front bumper to the stop line (inbound lanes), else 0
    waiting_s: float
    in_box: bool
    inbound: bool  # on an inbound lane of the junction
    accumulated_waiting_s: float = 0.0  # SUMO's waiting time summed over the last 100 s
    box_progress: float = 0.0  # in the box: position / length of its internal lane, in [0, 1]
    heading_deg: float = 0.0  # direction of travel, SUMO's angle: degrees clockwise from north (+y)


@dataclass
class Snapshot:
    """Traffic around the junction at one time: what observations, rewards and graphs are built from."""

    time_s: float
    vehicles: dict[str, VehicleState]
    # inbound lane -> halting vehicles, and their mean waiting time; None in a snapshot of a step
    # that is not a decision step (hgrl.env.reader: its decision variables are not read either)
    queue_veh: dict[str, int] | None
    queue_wait_s: dict[str, float] | None


@dataclass
class StepCounters:
    """What an episode counts as it runs."""

    decisions: int = 0
    overrides: int = 0
    overrides_by_reason: dict[str, int] = field(default_factory=dict)
    resolver_diff: int = 0  # decisions executed otherwise than under the resolver alone
    hold_releases: int = 0  # agents released after standing env.max_hold_s under their own Stop
    deadlock_s: float = 0.0  # time with vehicles in the box and none of them moving
    locked_up: bool = False  # the box stood still for episode.lockup_s: the episode was ended
    drain_limit_hit: bool = False  # the episode ended at the drain limit with vehicles left


@dataclass
class EpisodeState:
    """Everything the environment keeps in Python about the running episode, in one object:
    `reset` starts a new one, the planner's lookahead exports it whole and restores it in its
    second process (hgrl.env.lookahead), so a field added here travels with it."""

    snapshot: Snapshot | None = None  # the latest step's (at a decision step, whole)
    counters: StepCounters = field(default_factory=StepCounters)
    done: bool = False
    end_s: float = 0.0  # the drain limit: demand horizon + episode.drain_max_s
    agents: list[str] = field(default_factory=list)
    finished: set[str] = field(default_factory=set)  # agents whose trajectory has ended
    executed: dict[str, int] = field(default_factory=dict)  # agent -> action executed in its last step
    last_acc: dict[str, float] = field(default_factory=dict)  # agent -> acceleration at its last reward
    released: set[str] = field(default_factory=set)  # agents handed back to car following in the box
    hold_released: set[str] = field(default_factory=set)  # past env.max_hold_s: their Stops execute as Go
    zone_entry_s: dict[str, float] = field(default_factory=dict)  # agent -> when it entered the control zone
    standstill_s: float = 0.0  # current run of steps with a standing, occupied box
    box_mode: dict[str, int] = field(default_factory=dict)  # released CAV still in the box -> its speed mode
    # agent -> (speed mode, speed) last sent to SUMO (None: not sent), so a command is sent only when
    # it changes; SUMO keeps both until changed (its state files do not: a restored episode resends)
    commanded: dict[str, tuple[int | None, float | None]] = field(default_factory=dict)
    # the order planner's choice being executed (hgrl.env.order_plan): a passing order of platoons
    # (() none) under a passing order rule (None: resolver.order)
    order_plan: tuple[tuple[str, tuple[str, ...]], ...] = ()
    order_rule: str | None = None

    def copy(self) -> EpisodeState:
        return copy.deepcopy(self)
