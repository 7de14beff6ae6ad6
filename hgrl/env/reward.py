"""The per-agent reward of eq. 4-7 as named terms, weighted from params.yaml's `reward`, and the
cooperative term beyond the paper (SPEC section 9), weight `reward.w_team` (0: off)."""

from __future__ import annotations

from hgrl.config import RewardConfig
from hgrl.env.state import GO, SPEED_LIMIT_MPS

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
