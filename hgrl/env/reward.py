"""The per-agent reward of eq. 4-7 as named terms, weighted from params.yaml's `reward`."""

from __future__ import annotations

from hgrl.config import RewardConfig
from hgrl.env.state import GO, SPEED_LIMIT_MPS

REWARD_TERMS = ("r_w", "r_v", "p_j", "p_c")


def reward_terms(
    rc: RewardConfig,
    w_lane: float,
    executed: int,
    overridden: bool,
    speed_mps: float,
    acc_mps2: float,
    prev_acc_mps2: float,
) -> dict[str, float]:
    """The named terms of eq. 4-7 for one agent and step (before weighting)."""
    return {
        "r_w": float(w_lane if executed == GO else -w_lane),  # eq. 5: +wait if Go, -wait if Stop
        "r_v": float(speed_mps / SPEED_LIMIT_MPS),  # eq. 6
        "p_j": float(abs(acc_mps2 - prev_acc_mps2) / rc.jerk_norm_mps2),  # eq. 7
        "p_c": float(rc.conflict_penalty if overridden else 0.0),  # Go into a conflict
    }


def total_reward(rc: RewardConfig, terms: dict[str, float]) -> float:
    """eq. 4: r = w_w r_w + w_v r_v + w_j p_j + p_c."""
    return float(rc.w_w * terms["r_w"] + rc.w_v * terms["r_v"] + rc.w_j * terms["p_j"] + terms["p_c"])
