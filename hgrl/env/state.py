"""What the environment knows of the traffic at one time: vehicle states and lane queues."""

from __future__ import annotations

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
    queue_veh: dict[str, int]  # inbound lane -> halting vehicles
    queue_wait_s: dict[str, float]  # inbound lane -> mean waiting time of the halting vehicles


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
