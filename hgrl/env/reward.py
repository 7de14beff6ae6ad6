"""The per-agent reward of eq. 4-7 as named terms, weighted from params.yaml's `reward`, and the
cooperative term beyond the paper (SPEC section 9), weight `reward.w_team` (0: off)."""

from __future__ import annotations

from collections.abc import Mapping

from hgrl.config import Config, RewardConfig
from hgrl.env.state import GO, SPEED_LIMIT_MPS, Snapshot, VehicleState

REWARD_TERMS = ("r_w", "r_v", "p_j", "p_c", "r_team")


def reward_terms(
    rc: RewardConfig,
    w_lane: float,
    executed: int,
    overridden: bool,
    speed_mps: float,
    acc_mps2: float,
    prev_acc_mps2: float,
    team_wait: float = 0.0,
) -> dict[str, float]:
    """The named terms of eq. 4-7 for one agent and step (before weighting); `team_wait` is the
    mean normalised queue wait of the movements conflicting with the agent's, after the step."""
    return {
        "r_w": float(w_lane if executed == GO else -w_lane),  # eq. 5: +wait if Go, -wait if Stop
        "r_v": float(speed_mps / SPEED_LIMIT_MPS),  # eq. 6
        "p_j": float(abs(acc_mps2 - prev_acc_mps2) / rc.jerk_norm_mps2),  # eq. 7
        "p_c": float(rc.conflict_penalty if overridden else 0.0),  # Go into a conflict
        "r_team": -float(team_wait),  # the waiting the agent's conflicting queues bear
    }


def total_reward(rc: RewardConfig, terms: dict[str, float]) -> float:
    """eq. 4: r = w_w r_w + w_v r_v + w_j p_j + p_c, plus w_team r_team."""
    r = rc.w_w * terms["r_w"] + rc.w_v * terms["r_v"] + rc.w_j * terms["p_j"] + terms["p_c"]
    return float(r + rc.w_team * terms["r_team"])


def agent_reward(
    cfg: Config,
    crossing_lanes: Mapping[str, tuple[str, ...]],
    movement_lane: Mapping[str, str],
    st0: VehicleState,
    st1: VehicleState,
    executed: int,
    overridden: bool,
    before: Snapshot,
    after: Snapshot,
    prev_acc_mps2: float,
) -> tuple[float, dict[str, float]]:
    """One agent's reward of one decision step, from its state at the decision (`st0`, in
    `before`) and at the end of the step (`st1`, in `after`): r_w takes the sign of the executed
    action and the agent's lane wait at the decision; r_v and the jerk term use the state at the
    end of the step, the team term the conflicting movements' waits then (`crossing_lanes`:
    movement -> the inbound lanes of its conflicting movements, `CrossingLanes`)."""
    norm = cfg.env.waiting_norm_s
    w_lane = min(before.queue_wait_s[movement_lane[st0.movement]] / norm, 1.0)
    crossing = crossing_lanes[st0.movement]
    wait = after.queue_wait_s
    team = sum(min(wait[lane] / norm, 1.0) for lane in crossing) / len(crossing) if crossing else 0.0
    terms = reward_terms(cfg.reward, w_lane, executed, overridden, st1.speed_mps, st1.acc_mps2, prev_acc_mps2, team)
    return total_reward(cfg.reward, terms), terms


class CrossingLanes(dict):
    """movement -> the inbound lanes of its conflicting movements, in the sorted order of the
    movements (a set: the team term sums in one order, whatever the hash seed); each movement's
    worked out at its first reward."""

    def __init__(self, conflicts: Mapping[str, frozenset[str]], movement_lane: Mapping[str, str]):
        super().__init__()
        self.conflicts, self.movement_lane = conflicts, movement_lane

    def __missing__(self, movement: str) -> tuple[str, ...]:
        lanes = self[movement] = tuple(self.movement_lane[m] for m in sorted(self.conflicts.get(movement, ())))
        return lanes
