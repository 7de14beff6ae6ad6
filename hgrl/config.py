"""Typed, frozen configuration loaded from params.yaml; user mistakes raise ConfigError naming the key."""

from __future__ import annotations

import dataclasses
import math
import types
import typing
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from hgrl.methods import FULL_PENETRATION_ONLY, LEARNED, RULE_BASED, VARIANTS

INTERSECTIONS = ("I", "II")
# One vehicle per second per entrance: more than SUMO can insert on an approach, and a bound on
# the demand file's size.
MAX_DEMAND_VPH = 3600.0
CONFLICT_SOURCES = ("paper", "derived")
TURNS = ("R", "S", "L")
# SUMO junction types offered for the unsignalized junction (right_before_left deadlocks at
# high demand with --time-to-teleport -1).
JUNCTION_TYPES = ("priority", "allway_stop")
# `scale: quick` or `scale: smoke` applies the section of that name of params.yaml on top of the
# rest: quick, a short budget for a small machine (models not converged); smoke, tiny budgets for a
# first look at the whole pipeline. `default` is the study's protocol (every run to its plateau).
SCALES = ("default", "quick", "smoke")
SCALED = ("quick", "smoke")  # the scales with a section of overrides
# Where the episodes of training and evaluation run (params.yaml `runtime`).
BACKENDS = ("local", "ray")


class ConfigError(ValueError):
    """A parameter or argument given by the user is wrong; the message names it."""


def _require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(f"{key}: {message}")


@dataclass(frozen=True)
class SumoConfig:
    step_length_s: float = 0.5
    emergency_brake_threshold: float = 0.5

    def validate(self, key: str) -> None:
        _require(0 < self.step_length_s <= 1.0, f"{key}.step_length_s", "must be in (0, 1]")
        _require(
            0 < self.emergency_brake_threshold <= 1.0,
            f"{key}.emergency_brake_threshold",
            "must be in (0, 1]",
        )


@dataclass(frozen=True)
class ScenarioConfig:
    intersections: tuple[str, ...] = INTERSECTIONS
    demand_vph: dict[str, tuple[float, ...]] = field(
        default_factory=lambda: {"I": (600.0, 900.0, 1200.0), "II": (900.0,)}
    )
    penetrations: tuple[float, ...] = (0.5, 0.6, 0.7, 0.8, 0.9, 1.0)
    turning_ratios: dict[str, float] | None = None
    junction_type: str = "priority"

    def validate(self, key: str) -> None:
        _require(
            self.junction_type in JUNCTION_TYPES,
            f"{key}.junction_type",
            f"must be one of {', '.join(JUNCTION_TYPES)}, got {self.junction_type!r}",
        )
        for name in self.intersections:
            check_intersection(name, f"{key}.intersections")
        for name, levels in self.demand_vph.items():
            check_intersection(name, f"{key}.demand_vph")
            _require(len(levels) > 0, f"{key}.demand_vph.{name}", "needs at least one level")
            for level in levels:
                check_demand(level, f"{key}.demand_vph.{name}")
        for name in self.intersections:
            _require(name in self.demand_vph, f"{key}.demand_vph", f"missing intersection {name}")
        for p in self.penetrations:
            check_penetration(p, f"{key}.penetrations")
        if self.turning_ratios is not None:
            for turn, ratio in self.turning_ratios.items():
                _require(turn in TURNS, f"{key}.turning_ratios", f"unknown turn {turn!r} (R, S, L)")
                _require(ratio >= 0, f"{key}.turning_ratios.{turn}", "must be >= 0")
            _require(sum(self.turning_ratios.values()) > 0, f"{key}.turning_ratios", "sum is 0")


@dataclass(frozen=True)
class VehiclesConfig:
    accel_mps2: float = 2.6
    decel_mps2: float = 4.5
    emergency_decel_mps2: float = 9.0
    max_speed_mps: float = 15.0
    length_m: float = 5.0
    min_gap_m: float = 2.5
    tau_s: float = 1.0
    emission_class: str = "HBEFA4/PC_petrol_Euro-4"

    def validate(self, key: str) -> None:
        for name in ("accel_mps2", "decel_mps2", "max_speed_mps", "length_m", "tau_s"):
            _require(getattr(self, name) > 0, f"{key}.{name}", "must be > 0")
        _require(self.min_gap_m >= 0, f"{key}.min_gap_m", "must be >= 0")
        _require(
            self.emergency_decel_mps2 >= self.decel_mps2,
            f"{key}.emergency_decel_mps2",
            "must be >= decel_mps2",
        )


@dataclass(frozen=True)
class EnvConfig:
    control_zone_m: float = 30.0
    decision_interval_s: float = 1.0
    right_turn_agents: bool = False
    conflict_source: str = "paper"
    stop_gap_m: float = 0.5
    entry_ready_m: float = 3.0
    entry_lookahead_s: float = 1.0
    waiting_norm_s: float = 60.0
    queue_norm_veh: float = 13.0
    position_norm_m: float = 130.0
    max_hold_s: float = 10.0

    def validate(self, key: str) -> None:
        _require(self.max_hold_s >= 0, f"{key}.max_hold_s", "must be >= 0 (0: no bound)")
        _require(0 < self.control_zone_m <= 100, f"{key}.control_zone_m", "must be in (0, 100]")
        _require(self.decision_interval_s > 0, f"{key}.decision_interval_s", "must be > 0")
        _require(self.entry_ready_m >= 0, f"{key}.entry_ready_m", "must be >= 0")
        _require(self.entry_lookahead_s >= 0, f"{key}.entry_lookahead_s", "must be >= 0")
        _require(
            self.conflict_source in CONFLICT_SOURCES,
            f"{key}.conflict_source",
            f"must be one of {', '.join(CONFLICT_SOURCES)}, got {self.conflict_source!r}",
        )
        _require(self.stop_gap_m >= 0, f"{key}.stop_gap_m", "must be >= 0")
        for name in ("waiting_norm_s", "queue_norm_veh", "position_norm_m"):
            _require(getattr(self, name) > 0, f"{key}.{name}", "must be > 0")


@dataclass(frozen=True)
class RewardConfig:
    w_w: float = 1.0
    w_v: float = 0.3
    w_j: float = -1.0
    jerk_norm_mps2: float = 7.1
    conflict_penalty: float = -1.0
    w_team: float = 0.0  # beyond the paper: weight of the conflicting queues' waiting (0: off)

    def validate(self, key: str) -> None:
        _require(self.jerk_norm_mps2 > 0, f"{key}.jerk_norm_mps2", "must be > 0")
        _require(self.w_team >= 0, f"{key}.w_team", "must be >= 0")
        _require(self.conflict_penalty <= 0, f"{key}.conflict_penalty", "must be <= 0")


@dataclass(frozen=True)
class GraphConfig:
    rho_c_m: float = 50.0
    node_range_m: float = 30.0
    # Beyond the paper: the HDVs of the same range as a second node type (the `hgrl_hdv` variant)
    hdv_nodes: bool = False

    def validate(self, key: str) -> None:
        _require(self.rho_c_m > 0, f"{key}.rho_c_m", "must be > 0")
        _require(self.node_range_m > 0, f"{key}.node_range_m", "must be > 0")


@dataclass(frozen=True)
class EpisodeConfig:
    horizon_s: float = 600.0
    warmup_s: float = 60.0
    drain_max_s: float = 600.0
    lockup_s: float = 120.0

    def validate(self, key: str) -> None:
        _require(self.horizon_s > 0, f"{key}.horizon_s", "must be > 0")
        _require(0 <= self.warmup_s < self.horizon_s, f"{key}.warmup_s", "must be in [0, horizon_s)")
        _require(self.drain_max_s >= 0, f"{key}.drain_max_s", "must be >= 0")
        _require(self.lockup_s > 0, f"{key}.lockup_s", "must be > 0")


@dataclass(frozen=True)
class SafetyConfig:
    """Surrogate safety measures of evaluation episodes (SUMO's ssm device, hgrl.metrics)."""

    range_m: float = 50.0
    ttc_log_s: float = 3.0
    pet_log_s: float = 2.0
    ttc_conflict_s: float = 1.5
    pet_conflict_s: float = 1.0

    def validate(self, key: str) -> None:
        _require(self.range_m > 0, f"{key}.range_m", "must be > 0")
        for m in ("ttc", "pet"):
            log, conflict = getattr(self, f"{m}_log_s"), getattr(self, f"{m}_conflict_s")
            _require(log > 0, f"{key}.{m}_log_s", "must be > 0")
            _require(
                0 < conflict <= log,
                f"{key}.{m}_conflict_s",
                f"must be in (0, {m}_log_s = {log}]: SUMO logs no encounter above {m}_log_s",
            )


@dataclass(frozen=True)
class TLConfig:
    green_s: float = 30.0
    yellow_s: float = 3.0

    def validate(self, key: str) -> None:
        _require(self.green_s > 0, f"{key}.green_s", "must be > 0")
        _require(self.yellow_s >= 0, f"{key}.yellow_s", "must be >= 0")


@dataclass(frozen=True)
class ModelConfig:
    hidden_dim: int = 128  # H-GAT output (H in R^{N x 128})
    attention_dim: int = 32  # Top-K attention output and pooled z
    fc_dim: int = 64  # policy network FC layer
    top_k: int = 4  # conflict neighbours kept per node
    gat_heads: int = 1

    def validate(self, key: str) -> None:
        for name in ("hidden_dim", "attention_dim", "fc_dim", "top_k", "gat_heads"):
            _require(getattr(self, name) >= 1, f"{key}.{name}", "must be >= 1")
        _require(self.hidden_dim % self.gat_heads == 0, f"{key}.gat_heads", "must divide hidden_dim")


@dataclass(frozen=True)
class PPOConfig:
    max_iterations: int = 80  # the cap: a run ends at its plateau (train) or after this many updates
    workers: int = 2  # rollout subprocesses or Ray actors, one libsumo each (0: in the training process)
    episodes_per_update: int = 2  # the algorithm's batch; workers only say how many run at once
    horizon_s: float = 600.0  # demand horizon of a training episode
    drain_s: float = 120.0  # a training episode ends at most this long after its horizon (agents left: truncated)
    learning_rate: float = 3.0e-4
    anneal_lr: bool = True  # linearly over max_iterations, to learning_rate x lr_final_frac
    lr_final_frac: float = 0.1  # > 0: the step never vanishes before the cap
    gamma: float = 0.99
    gae_lambda: float = 0.95
    clip_coef: float = 0.2
    ent_coef: float = 0.01
    vf_coef: float = 0.5
    max_grad_norm: float = 0.5
    update_epochs: int = 4
    minibatches: int = 16
    norm_adv: bool = True
    reward_scale: float = 0.1  # rewards are multiplied by this for the critic and GAE (logs stay unscaled)
    torch_threads: int = 1  # threads of the update
    compile: bool = True  # the update's forward and backward compiled by torch.compile (inductor)

    def validate(self, key: str) -> None:
        for name in ("max_iterations", "episodes_per_update", "update_epochs", "minibatches", "torch_threads"):
            _require(getattr(self, name) >= 1, f"{key}.{name}", "must be >= 1")
        _require(self.workers >= 0, f"{key}.workers", "must be >= 0")
        _require(
            0 < self.lr_final_frac <= 1,
            f"{key}.lr_final_frac",
            f"must be in (0, 1] (0 would stop learning before the cap), got {self.lr_final_frac}",
        )
        _require(self.horizon_s > 0, f"{key}.horizon_s", "must be > 0")
        _require(self.drain_s >= 0, f"{key}.drain_s", "must be >= 0")
        _require(self.learning_rate > 0, f"{key}.learning_rate", "must be > 0")
        _require(self.reward_scale > 0, f"{key}.reward_scale", "must be > 0")
        _require(
            not (self.compile and self.torch_threads > 1),
            f"{key}.compile",
            "needs torch_threads 1 (compiled kernels with more threads sum in a run-dependent order)",
        )
        for name in ("gamma", "gae_lambda"):
            _require(0 <= getattr(self, name) <= 1, f"{key}.{name}", "must be in [0, 1]")
        for name in ("clip_coef", "ent_coef", "vf_coef", "max_grad_norm"):
            _require(getattr(self, name) >= 0, f"{key}.{name}", "must be >= 0")


@dataclass(frozen=True)
class WangConfig:
    """The Wang baseline's dueling double DQN, distributional (C51) with prioritized replay as the
    original's RLlib run; rollouts use ppo.workers, episodes_per_update, horizon_s."""

    max_iterations: int = 80  # the cap (as ppo.max_iterations)
    hidden: tuple[int, ...] = (512, 512, 512)
    learning_rate: float = 5.0e-4
    gamma: float = 0.99
    buffer_size: int = 50_000
    batch_size: int = 64
    learning_starts: int = 1000
    train_every: int = 32  # one gradient step per this many new transitions
    target_update: int = 500  # gradient steps between target-network syncs
    epsilon_start: float = 1.0
    epsilon_end: float = 0.02
    epsilon_updates: int = 10  # epsilon decays linearly to epsilon_end over this many updates (<= train.min_updates)
    max_grad_norm: float = 10.0
    num_atoms: int = 51  # distributional (C51) return atoms; 1 = expected-value DQN
    v_min: float = -10.0  # the atoms' support [v_min, v_max] (RLlib's defaults)
    v_max: float = 10.0
    prioritized_replay_alpha: float = 0.5  # 0 = uniform replay
    prioritized_replay_beta: float = 0.4  # importance-sampling exponent
    prioritized_replay_eps: float = 1.0e-6  # added to every priority
    torch_threads: int = 2  # threads of the (eager) update; its sums do not depend on the run

    def validate(self, key: str) -> None:
        _require(self.num_atoms >= 1, f"{key}.num_atoms", "must be >= 1")
        _require(self.v_max > self.v_min, f"{key}.v_max", "must be > v_min")
        _require(self.prioritized_replay_alpha >= 0, f"{key}.prioritized_replay_alpha", "must be >= 0")
        _require(0 <= self.prioritized_replay_beta <= 1, f"{key}.prioritized_replay_beta", "must be in [0, 1]")
        _require(self.prioritized_replay_eps > 0, f"{key}.prioritized_replay_eps", "must be > 0")
        for name in (
            "max_iterations",
            "epsilon_updates",
            "buffer_size",
            "batch_size",
            "train_every",
            "target_update",
            "torch_threads",
        ):
            _require(getattr(self, name) >= 1, f"{key}.{name}", "must be >= 1")
        _require(len(self.hidden) >= 1 and min(self.hidden) >= 1, f"{key}.hidden", "needs positive layer sizes")
        _require(self.learning_rate > 0, f"{key}.learning_rate", "must be > 0")
        for name in ("gamma", "epsilon_start", "epsilon_end"):
            _require(0 <= getattr(self, name) <= 1, f"{key}.{name}", "must be in [0, 1]")
        _require(self.learning_starts >= 0, f"{key}.learning_starts", "must be >= 0")


@dataclass(frozen=True)
class YanConfig:
    """The Yan baseline's policy gradient; rollouts use ppo.workers, episodes_per_update, horizon_s."""

    max_iterations: int = 60  # the cap (as ppo.max_iterations)
    hidden: tuple[int, ...] = (64, 64)
    accelerations: tuple[float, ...] = (-3.5, 0.0, 1.5)  # [m/s^2]
    learning_rate: float = 1.0e-3
    gamma: float = 0.99
    ent_coef: float = 0.0
    minibatches: int = 1
    collision_weight: float = 5.0

    def validate(self, key: str) -> None:
        _require(self.max_iterations >= 1, f"{key}.max_iterations", "must be >= 1")
        _require(self.minibatches >= 1, f"{key}.minibatches", "must be >= 1")
        _require(len(self.hidden) >= 1 and min(self.hidden) >= 1, f"{key}.hidden", "needs positive layer sizes")
        _require(len(self.accelerations) >= 2, f"{key}.accelerations", "needs at least two levels")
        _require(self.learning_rate > 0, f"{key}.learning_rate", "must be > 0")
        _require(0 <= self.gamma <= 1, f"{key}.gamma", "must be in [0, 1]")
        _require(self.ent_coef >= 0, f"{key}.ent_coef", "must be >= 0")


@dataclass(frozen=True)
class TeamConfig:
    """The `hgrl_team` variant (SPEC section 9): HGRL trained with reward.w_team set to `w_team`,
    at penetration 1.0 on every intersection of the study."""

    w_team: float = 1.0

    def validate(self, key: str) -> None:
        _require(self.w_team > 0, f"{key}.w_team", "must be > 0 (the variant is the cooperative reward)")


@dataclass(frozen=True)
class HdvConfig:
    """The `hgrl_hdv` variant (beyond the paper): HGRL trained with graph.hdv_nodes on, at these
    penetrations of `intersection` (where there are HDVs to see), on its every demand."""

    intersection: str = "I"
    penetrations: tuple[float, ...] = (0.5, 0.7)

    def validate(self, key: str) -> None:
        check_intersection(self.intersection, f"{key}.intersection")
        _require(len(self.penetrations) >= 1, f"{key}.penetrations", "needs at least one rate")
        for pen in self.penetrations:
            check_penetration(pen, f"{key}.penetrations")
            _require(pen < 1.0, f"{key}.penetrations", f"{pen:g}: at 1.0 there is no HDV to be a node")


@dataclass(frozen=True)
class TrainConfig:
    """The training runs of every learned cell, and when a run has converged (its plateau,
    hgrl.learn.plateau): after `min_updates` updates, over the last `plateau_window` updates, the
    return's least-squares slope is not significantly positive (its 95 % interval reaches 0),
    and the policy has settled by its learner's rule: PPO and policy gradient, the entropy's slope
    not significantly negative or its fitted change within `plateau_entropy_tol` nats; DQN,
    epsilon at its floor, the TD loss's slope not significant or its fitted change within
    `plateau_loss_tol` of its mean, and the share of greedy actions an update changed at most
    `plateau_action_tol` on average. A run ends there (`stop_at_plateau`) or at its learner's cap.
    """

    seeds: tuple[int, ...] = (0, 1, 2)  # training seeds of every learned cell (one model each)
    min_updates: int = 20  # no plateau before this many updates
    plateau_window: int = 10  # updates whose trends the test reads
    plateau_entropy_tol: float = 0.02  # [nats] an entropy change over the window this small is settled
    plateau_loss_tol: float = 0.1  # a TD-loss change over the window this small (relative to its mean) is flat
    plateau_action_tol: float = 0.02  # mean share of greedy actions an update changed, at most
    stop_at_plateau: bool = True  # end a run at its plateau (else train to the cap)
    hold_bound: bool = False  # training episodes with env.max_hold_s too (else it applies to evaluation only)

    def validate(self, key: str) -> None:
        _require(len(self.seeds) > 0, f"{key}.seeds", "must list at least one seed")
        _require(all(s >= 0 for s in self.seeds), f"{key}.seeds", f"must be >= 0, got {list(self.seeds)}")
        _require(len(set(self.seeds)) == len(self.seeds), f"{key}.seeds", "must not repeat a seed")
        _require(self.min_updates >= 1, f"{key}.min_updates", f"must be >= 1, got {self.min_updates}")
        _require(
            self.plateau_window >= 3,
            f"{key}.plateau_window",
            f"must be >= 3 (a slope's interval needs n - 2 >= 1 degrees of freedom), got {self.plateau_window}",
        )
        for name in ("plateau_entropy_tol", "plateau_loss_tol", "plateau_action_tol"):
            value = getattr(self, name)
            _require(math.isfinite(value) and value >= 0, f"{key}.{name}", f"must be >= 0, got {value}")


@dataclass(frozen=True)
class EvalConfig:
    greedy: bool = True  # learned policies act by argmax in evaluation
    seeds: tuple[int, ...] = (100, 101, 102, 103, 104)  # scenario seeds of every evaluated cell
    workers: int = 2  # episodes run in this many processes at once (one libsumo each)

    def validate(self, key: str) -> None:
        _require(len(self.seeds) > 0, f"{key}.seeds", "must list at least one seed")
        _require(all(s >= 0 for s in self.seeds), f"{key}.seeds", f"must be >= 0, got {list(self.seeds)}")
        _require(len(set(self.seeds)) == len(self.seeds), f"{key}.seeds", "must not repeat a seed")
        _require(self.workers >= 1, f"{key}.workers", f"must be >= 1, got {self.workers}")


# The planner's candidate joint actions (hgrl.env.planning): the resolver's own, and each
# granted movement held back in turn while a conflicting movement has CAVs at its line.
PLANNER_CANDIDATES = ("resolver", "hold_each")


@dataclass(frozen=True)
class PlannerConfig:
    """The lookahead planner over the resolver (`planner`; a clairvoyant reference, not a
    controller one could deploy: its lookahead knows the route file's future arrivals)."""

    horizon_s: float = 20.0  # simulated ahead per candidate [s]
    candidates: tuple[str, ...] = PLANNER_CANDIDATES
    waiting_m: float = 30.0  # branch when a conflicting movement has a CAV this close to its line [m]
    # Movements the planner may hold back, per intersection; null: every agent movement.
    movements: dict[str, tuple[str, ...]] | None = None
    # The rates its evaluate_planner stages run at, on every intersection of `scenario` (its row in Tables 3 and 4).
    penetrations: tuple[float, ...] = (1.0,)

    def validate(self, key: str) -> None:
        _require(math.isfinite(self.horizon_s) and self.horizon_s > 0, f"{key}.horizon_s", "must be > 0")
        _require(len(self.penetrations) >= 1, f"{key}.penetrations", "needs at least one rate")
        for pen in self.penetrations:
            check_penetration(pen, f"{key}.penetrations")
        _require(len(self.candidates) > 0, f"{key}.candidates", "empty candidate set")
        for c in self.candidates:
            _require(
                c in PLANNER_CANDIDATES, f"{key}.candidates", f"unknown {c!r} (of {', '.join(PLANNER_CANDIDATES)})"
            )
        _require("resolver" in self.candidates, f"{key}.candidates", "must include 'resolver' (always a candidate)")
        _require(len(set(self.candidates)) == len(self.candidates), f"{key}.candidates", "must not repeat")
        _require(0 < self.waiting_m <= 100.0, f"{key}.waiting_m", "must be in (0, 100] (the approach length)")
        for name, moves in (self.movements or {}).items():
            check_intersection(name, f"{key}.movements")
            _require(len(moves) > 0, f"{key}.movements.{name}", "must list at least one movement")


@dataclass(frozen=True)
class HgrlPlannerConfig:
    """The `hgrl_planner` method (beyond the paper): HGRL's network taught by the lookahead planner
    (`planner`) with DAgger for `imitation_updates` updates, then trained by PPO (`ppo`) from
    there; at every (intersection, penetration) of `intersections` x `penetrations`."""

    intersections: tuple[str, ...] = ("II",)  # its cells: each of `scenario.intersections`,
    penetrations: tuple[float, ...] = (1.0,)  # at each rate of `planner.penetrations` (its planner row)
    imitation_updates: int = 3  # DAgger updates before the PPO updates (to the plateau, ppo.max_iterations at most)
    planner_updates: int = 1  # of them, the first this many have the planner act (DAgger's beta 1), then the student
    imitation_epochs: int = 4  # passes over the aggregated dataset per imitation update
    imitation_minibatches: int = 16  # minibatches of decision steps per pass
    learning_rate: float = 3.0e-4  # of the imitation updates (the PPO updates: ppo.learning_rate)
    stop_weight: float = 1.0  # weight of a Stop label in the cross-entropy (1: plain cross-entropy)
    team_reward: bool = False  # the whole run with reward.w_team = team.w_team, as hgrl_team

    def validate(self, key: str) -> None:
        _require(len(self.intersections) >= 1, f"{key}.intersections", "needs at least one intersection")
        for name in self.intersections:
            check_intersection(name, f"{key}.intersections")
        _require(len(self.penetrations) >= 1, f"{key}.penetrations", "needs at least one rate")
        for pen in self.penetrations:
            check_penetration(pen, f"{key}.penetrations")
        _require(self.imitation_updates >= 1, f"{key}.imitation_updates", f"must be >= 1, got {self.imitation_updates}")
        _require(
            0 <= self.planner_updates <= self.imitation_updates,
            f"{key}.planner_updates",
            f"must be in [0, imitation_updates = {self.imitation_updates}], got {self.planner_updates}",
        )
        for name in ("imitation_epochs", "imitation_minibatches"):
            _require(getattr(self, name) >= 1, f"{key}.{name}", f"must be >= 1, got {getattr(self, name)}")
        _require(self.learning_rate > 0, f"{key}.learning_rate", "must be > 0")
        _require(math.isfinite(self.stop_weight) and self.stop_weight > 0, f"{key}.stop_weight", "must be > 0")


@dataclass(frozen=True)
class AblationConfig:
    """The cell of the ablation study (paper Table 6) and the variants trained for it."""

    intersection: str = "I"
    penetration: float = 1.0
    demand_vph: float = 900.0
    methods: tuple[str, ...] = ("drl", "gnn", "grl", "grl_a", "grl_sat")

    def validate(self, key: str) -> None:
        check_intersection(self.intersection, f"{key}.intersection")
        check_penetration(self.penetration, f"{key}.penetration")
        check_demand(self.demand_vph, f"{key}.demand_vph")
        for m in self.methods:
            _require(m in VARIANTS, f"{key}.methods", f"unknown variant {m!r} (one of {', '.join(VARIANTS)})")


# The faults of `faults` a robustness study may set to levels, and the switch of HDV variability.
ROBUSTNESS_FAULTS = ("position_noise_m", "speed_noise_mps", "delay_steps", "loss_prob")
HDV_VARIABILITY = "hdv_variability"


@dataclass(frozen=True)
class RobustnessConfig:
    """The robustness study (beyond the paper): models trained without faults, evaluated under
    each fault alone at each of its levels; HGRL also trained under one fault level."""

    intersection: str = "I"
    demand_vph: float = 900.0
    penetrations: tuple[float, ...] = (1.0, 0.7)
    learned: tuple[str, ...] = ("hgrl", "wang")  # they observe: evaluated under every fault
    rules: tuple[str, ...] = ("resolver", "tl", "notl")  # driven by the truth: under HDV variability only
    faults: tuple[str, ...] = (*ROBUSTNESS_FAULTS, HDV_VARIABILITY)  # one stage each
    levels: dict[str, tuple[float, ...]] = field(
        default_factory=lambda: {
            "position_noise_m": (1.0, 3.0),
            "speed_noise_mps": (1.0, 3.0),
            "delay_steps": (1.0, 3.0),
            "loss_prob": (0.2, 0.5),
        }
    )
    train_fault: str = "loss_prob"  # HGRL also trained under this fault,
    train_level: float = 0.5  # at this level

    def fault(self, name: str, level: float) -> dict[str, Any]:
        """The `faults` keys of one level of one fault."""
        if name == HDV_VARIABILITY:
            return {HDV_VARIABILITY: bool(level)}
        return {name: int(level) if name == "delay_steps" else float(level)}

    def validate(self, key: str) -> None:
        check_intersection(self.intersection, f"{key}.intersection")
        check_demand(self.demand_vph, f"{key}.demand_vph")
        for p in self.penetrations:
            check_penetration(p, f"{key}.penetrations")
        for m in self.learned:
            _require(m in ("hgrl", "wang"), f"{key}.learned", f"must be hgrl or wang, got {m!r}")
        for m in self.rules:
            _require(m in RULE_BASED, f"{key}.rules", f"not a rule: {m!r}")
        for name in self.faults:
            _require(
                name == HDV_VARIABILITY or name in self.levels,
                f"{key}.faults",
                f"{name!r} has no levels (robustness.levels) and is not {HDV_VARIABILITY}",
            )
        for name, levels in self.levels.items():
            _require(
                name in ROBUSTNESS_FAULTS,
                f"{key}.levels",
                f"unknown fault {name!r} (one of {', '.join(ROBUSTNESS_FAULTS)})",
            )
            _require(len(levels) > 0 and all(v > 0 for v in levels), f"{key}.levels.{name}", "must be levels > 0")
            if name == "delay_steps":
                _require(all(float(v).is_integer() for v in levels), f"{key}.levels.{name}", "must be whole steps")
            if name == "loss_prob":
                _require(all(v < 1 for v in levels), f"{key}.levels.{name}", "must be probabilities < 1")
        _require(
            self.train_fault in self.levels,
            f"{key}.train_fault",
            f"must be one of levels ({', '.join(self.levels)}), got {self.train_fault!r}",
        )
        _require(
            self.train_level in self.levels[self.train_fault],
            f"{key}.train_level",
            f"must be one of levels.{self.train_fault} {list(self.levels[self.train_fault])}, got {self.train_level}",
        )


@dataclass(frozen=True)
class RecordConfig:
    """The evaluation episodes written as rerun recordings and MCAP traces (stage `record`)."""

    controller: str = "hgrl"
    intersection: str = "I"
    penetration: float = 1.0
    demand_vph: float = 900.0
    seeds: tuple[int, ...] = (100,)
    train_seed: int = 0  # the training run whose model is recorded

    def validate(self, key: str) -> None:
        _require(
            self.controller in LEARNED, f"{key}.controller", f"must be a learned controller ({', '.join(LEARNED)})"
        )
        check_intersection(self.intersection, f"{key}.intersection")
        check_penetration(self.penetration, f"{key}.penetration")
        check_demand(self.demand_vph, f"{key}.demand_vph")
        _require(all(s >= 0 for s in self.seeds), f"{key}.seeds", f"must be >= 0, got {list(self.seeds)}")


@dataclass(frozen=True)
class RuntimeConfig:
    """Where the episodes of training and evaluation run, not what they compute: the same seeds
    and worker counts give the same results on every backend."""

    backend: str = "local"  # local: subprocesses of this machine | ray: one Ray actor per simulation
    ray_address: str | None = None  # ray: None starts a local instance; else an existing cluster's address

    def validate(self, key: str) -> None:
        _require(
            self.backend in BACKENDS,
            f"{key}.backend",
            f"must be one of {', '.join(BACKENDS)}, got {self.backend!r}",
        )
        _require(
            self.ray_address is None or self.ray_address.strip() != "",
            f"{key}.ray_address",
            "must be null (start a local Ray instance) or a cluster address",
        )


@dataclass(frozen=True)
class Spread:
    """A truncated normal: N(mean, std) redrawn until it falls in [low, high]; `mean` null = the
    matching `vehicles` value."""

    std: float = 0.0
    low: float = 0.0
    high: float = 0.0
    mean: float | None = None

    def validate(self, key: str) -> None:
        _require(math.isfinite(self.std) and self.std >= 0, f"{key}.std", f"must be >= 0, got {self.std}")
        _require(self.low <= self.high, f"{key}.low", f"must be <= high ({self.high}), got {self.low}")
        if self.mean is not None:
            _require(
                self.low <= self.mean <= self.high,
                f"{key}.mean",
                f"must be in [low, high] = [{self.low}, {self.high}], got {self.mean}",
            )


@dataclass(frozen=True)
class HDVSpreadConfig:
    """Per-HDV car-following parameters (`faults.hdv_variability`), drawn once per vehicle."""

    accel_mps2: Spread = field(default_factory=lambda: Spread(std=0.3, low=1.5, high=3.5))
    decel_mps2: Spread = field(default_factory=lambda: Spread(std=0.5, low=3.0, high=6.0))
    tau_s: Spread = field(default_factory=lambda: Spread(std=0.2, low=0.5, high=2.0))
    speed_factor: Spread = field(default_factory=lambda: Spread(std=0.1, low=0.8, high=1.2, mean=1.0))
    sigma: Spread = field(default_factory=lambda: Spread(std=0.1, low=0.0, high=1.0, mean=0.5))

    def validate(self, key: str) -> None:
        for f in dataclasses.fields(self):
            getattr(self, f.name).validate(f"{key}.{f.name}")
        for name in ("accel_mps2", "decel_mps2", "tau_s", "speed_factor"):
            _require(getattr(self, name).low > 0, f"{key}.{name}.low", "must be > 0")
        for name in ("speed_factor", "sigma"):
            _require(getattr(self, name).mean is not None, f"{key}.{name}.mean", "must be given (no vehicles.* value)")
        _require(0 <= self.sigma.low and self.sigma.high <= 1, f"{key}.sigma", "low and high must be in [0, 1]")


@dataclass(frozen=True)
class FaultsConfig:
    """Sensing and V2X faults of what the policy observes, and HDV variability (beyond the paper;
    all off by default: the paper's setting)."""

    position_noise_m: float = 0.0  # std of Gaussian noise on observed x, y
    speed_noise_mps: float = 0.0  # std of Gaussian noise on observed speeds
    delay_steps: int = 0  # the V2X part of the observation is this many decision intervals old
    loss_prob: float = 0.0  # probability that a vehicle's V2X message is lost at a decision step
    hdv_variability: bool = False  # per-HDV IDM parameters and sigma drawn from `hdv`
    hdv: HDVSpreadConfig = field(default_factory=HDVSpreadConfig)

    def validate(self, key: str) -> None:
        for name in ("position_noise_m", "speed_noise_mps"):
            v = getattr(self, name)
            _require(math.isfinite(v) and v >= 0, f"{key}.{name}", f"must be a std >= 0, got {v}")
        _require(self.delay_steps >= 0, f"{key}.delay_steps", f"must be >= 0 decision steps, got {self.delay_steps}")
        _require(
            0.0 <= self.loss_prob < 1.0, f"{key}.loss_prob", f"must be a probability in [0, 1), got {self.loss_prob}"
        )
        self.hdv.validate(f"{key}.hdv")

    @property
    def observation_faults(self) -> bool:
        """Any fault of what the policy observes is on."""
        return bool(self.position_noise_m or self.speed_noise_mps or self.delay_steps or self.loss_prob)


@dataclass(frozen=True)
class Config:
    sumo: SumoConfig = field(default_factory=SumoConfig)
    scenario: ScenarioConfig = field(default_factory=ScenarioConfig)
    vehicles: VehiclesConfig = field(default_factory=VehiclesConfig)
    env: EnvConfig = field(default_factory=EnvConfig)
    reward: RewardConfig = field(default_factory=RewardConfig)
    graph: GraphConfig = field(default_factory=GraphConfig)
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    safety: SafetyConfig = field(default_factory=SafetyConfig)
    tl: TLConfig = field(default_factory=TLConfig)
    model: ModelConfig = field(default_factory=ModelConfig)
    ppo: PPOConfig = field(default_factory=PPOConfig)
    wang: WangConfig = field(default_factory=WangConfig)
    yan: YanConfig = field(default_factory=YanConfig)
    team: TeamConfig = field(default_factory=TeamConfig)
    hdv: HdvConfig = field(default_factory=HdvConfig)
    train: TrainConfig = field(default_factory=TrainConfig)
    eval: EvalConfig = field(default_factory=EvalConfig)
    ablation: AblationConfig = field(default_factory=AblationConfig)
    record: RecordConfig = field(default_factory=RecordConfig)
    robustness: RobustnessConfig = field(default_factory=RobustnessConfig)
    runtime: RuntimeConfig = field(default_factory=RuntimeConfig)
    faults: FaultsConfig = field(default_factory=FaultsConfig)
    planner: PlannerConfig = field(default_factory=PlannerConfig)
    hgrl_planner: HgrlPlannerConfig = field(default_factory=HgrlPlannerConfig)
    scale: str = "default"  # default | quick | smoke (params.yaml's section of that name applied by `load`)

    def validate(self, key: str = "") -> None:
        for f in dataclasses.fields(self):
            if f.name != "scale":
                getattr(self, f.name).validate(f.name)
        _require(self.scale in SCALES, "scale", f"must be one of {', '.join(SCALES)}, got {self.scale!r}")
        _require(
            self.record.train_seed in self.train.seeds,
            "record.train_seed",
            f"must be one of train.seeds {list(self.train.seeds)}, got {self.record.train_seed}",
        )
        episode_s = self.episode.horizon_s + self.episode.drain_max_s
        _require(
            self.planner.horizon_s <= episode_s,
            "planner.horizon_s",
            f"must not exceed the episode (episode.horizon_s + episode.drain_max_s = {episode_s:g} s), "
            f"got {self.planner.horizon_s:g}",
        )
        for pen in self.planner.penetrations:  # its stages evaluate on the scenarios stage's files
            _require(
                pen in self.scenario.penetrations,
                "planner.penetrations",
                f"{pen:g} is not one of scenario.penetrations {list(self.scenario.penetrations)}",
            )
        taught = self.hgrl_planner
        for name in taught.intersections:
            _require(
                name in self.scenario.intersections,
                "hgrl_planner.intersections",
                f"{name} is not one of scenario.intersections ({', '.join(self.scenario.intersections)})",
            )
        for pen in taught.penetrations:
            _require(
                pen in self.planner.penetrations,
                "hgrl_planner.penetrations",
                f"{pen:g} is not one of planner.penetrations {list(self.planner.penetrations)} "
                "(its rows are paired with the planner's)",
            )

    def caps(self) -> dict[str, int]:
        """Every learner's cap on its updates, by its params key."""
        return {f"{s}.max_iterations": getattr(self, s).max_iterations for s in ("ppo", "wang", "yan")}

    def check_budgets(self) -> None:
        """The learners' caps and Wang's exploration schedule against the plateau test: a cap
        below `train.min_updates` could never reach a plateau, an epsilon still decaying at
        `train.min_updates` would hold it back. Checked where params.yaml is read (`load`); a
        run of a shorter cap (a test's, a checkpoint's) simply ends at its cap."""
        m = self.train.min_updates
        for key, cap in self.caps().items():
            _require(cap >= m, key, f"must be >= train.min_updates ({m}), got {cap}: no run could reach its plateau")
        _require(
            self.wang.epsilon_updates <= m,
            "wang.epsilon_updates",
            f"must be <= train.min_updates ({m}), got {self.wang.epsilon_updates}: epsilon would still decay",
        )

    def replace(self, section: str, **changes: Any) -> Config:
        """A copy with some keys of one section changed (validated)."""
        new = dataclasses.replace(self, **{section: dataclasses.replace(getattr(self, section), **changes)})
        new.validate()
        return new

    def to_dict(self) -> dict[str, Any]:
        """The params of a run as plain data (a checkpoint's `meta.config`), less `runtime`: where
        the episodes ran changes nothing they compute, so a run trained on Ray resumes locally and
        its checkpoint is the same bytes; less what was added beyond the paper while it is at
        its default (`faults` all off, `graph.hdv_nodes` off, the `hdv` cells, `planner` and
        `hgrl_planner`): the checkpoints of the paper's setting keep their bytes."""
        d = _plain(dataclasses.asdict(self))
        d.pop("runtime")
        if self.faults == FaultsConfig():
            d.pop("faults")
        if not self.graph.hdv_nodes:
            d["graph"].pop("hdv_nodes")
        if self.hdv == HdvConfig():
            d.pop("hdv")
        if self.planner == PlannerConfig():
            d.pop("planner")
        if self.hgrl_planner == HgrlPlannerConfig():
            d.pop("hgrl_planner")
        return d


def check_intersection(name: str, key: str = "intersection") -> str:
    _require(name in INTERSECTIONS, key, f"unknown intersection {name!r} (one of {', '.join(INTERSECTIONS)})")
    return name


def check_demand(value: float, key: str = "demand") -> float:
    _require(
        math.isfinite(value) and 0 < value <= MAX_DEMAND_VPH,
        key,
        f"demand must be in (0, {MAX_DEMAND_VPH:g}] veh/h per entrance, got {value}",
    )
    return value


def check_penetration(value: float, key: str = "penetration") -> float:
    _require(0.0 <= value <= 1.0, key, f"penetration must be in [0, 1], got {value}")
    return value


def check_method_penetration(method: str, penetration: float, key: str = "--penetration") -> None:
    """A method that controls every vehicle runs at full CAV penetration only."""
    _require(
        method not in FULL_PENETRATION_ONLY or penetration == 1.0,
        key,
        f"the {method} method controls every vehicle and needs penetration 1.0, got {penetration}",
    )


def _plain(value: Any) -> Any:
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    return value


def _convert(value: Any, hint: Any, key: str) -> Any:
    """Convert a YAML value to the annotated type, or raise ConfigError naming the key."""
    origin = typing.get_origin(hint)
    args = typing.get_args(hint)
    if origin in (typing.Union, types.UnionType):
        if value is None and type(None) in args:
            return None
        (inner,) = [a for a in args if a is not type(None)]
        return _convert(value, inner, key)
    if dataclasses.is_dataclass(hint):
        return _build(hint, value, key)
    if origin is tuple:
        _require(isinstance(value, list), key, f"must be a list, got {value!r}")
        return tuple(_convert(v, args[0], f"{key}[{i}]") for i, v in enumerate(value))
    if origin is dict:
        _require(isinstance(value, dict), key, f"must be a mapping, got {value!r}")
        return {str(k): _convert(v, args[1], f"{key}.{k}") for k, v in value.items()}
    if hint is bool:
        _require(isinstance(value, bool), key, f"must be true or false, got {value!r}")
        return value
    if hint is int:
        ok = isinstance(value, int) and not isinstance(value, bool)
        _require(ok, key, f"must be an integer, got {value!r}")
        return value
    if hint is float:
        ok = isinstance(value, int | float) and not isinstance(value, bool)
        _require(ok, key, f"must be a number, got {value!r}")
        return float(value)
    if hint is str:
        _require(isinstance(value, str), key, f"must be a string, got {value!r}")
        return value
    raise TypeError(f"unsupported config type {hint} at {key}")


def _build(cls: type, data: Any, key: str) -> Any:
    _require(isinstance(data, dict), key or "params", f"must be a mapping, got {data!r}")
    hints = typing.get_type_hints(cls)
    names = {f.name for f in dataclasses.fields(cls)}
    for k in data:
        where = f"{key}.{k}" if key else str(k)
        _require(k in names, where, f"unknown key (known: {', '.join(sorted(names))})")
    kwargs = {k: _convert(v, hints[k], f"{key}.{k}" if key else k) for k, v in data.items()}
    return cls(**kwargs)


# Keys of an earlier params layout a checkpoint may hold: renamed (read under their new name) and
# retired (their meaning is gone; dropped on reading). A policy file trained before the budget
# became a cap still loads for evaluation; its run cannot be resumed (hgrl.learn.train).
RENAMED = {
    "ppo.iterations": "ppo.max_iterations",
    "wang.iterations": "wang.max_iterations",
    "yan.iterations": "yan.max_iterations",
}
RETIRED = ("wang.epsilon_fraction", "train.plateau_return_tol")


def _current_layout(data: dict[str, Any]) -> dict[str, Any]:
    data = {k: dict(v) if isinstance(v, dict) else v for k, v in data.items()}
    for old, new in RENAMED.items():
        (section, key), (_, new_key) = old.split("."), new.split(".")
        if isinstance(data.get(section), dict) and key in data[section] and new_key not in data[section]:
            data[section][new_key] = data[section].pop(key)
    for old in RETIRED:
        section, key = old.split(".")
        if isinstance(data.get(section), dict):
            data[section].pop(key, None)
    return data


def from_dict(data: dict[str, Any]) -> Config:
    """A validated Config from the plain dict of `Config.to_dict` (e.g. read from a checkpoint;
    one of an earlier layout is read with its renamed keys, without its retired ones)."""
    config = _build(Config, _current_layout(data), "")
    config.validate()
    return config


def load(path: str | Path = "params.yaml") -> Config:
    """Load params.yaml into a validated Config."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"params file not found: {path}")
    try:
        data = yaml.safe_load(path.read_text()) or {}
    except yaml.YAMLError as err:
        raise ConfigError(f"{path}: not valid YAML ({err})") from None
    try:
        config = _build(Config, apply_scale(data), "")
        config.validate()
        config.check_budgets()
    except ConfigError as err:
        raise ConfigError(f"{path}: {err}") from None
    for scale in SCALED:  # every scale's budgets are checked whatever the scale, so a bad one never waits for its day
        if isinstance(data, dict) and data.get("scale", "default") != scale and data.get(scale):
            try:
                other = _build(Config, apply_scale({**data, "scale": scale}), "")
                other.validate()
                other.check_budgets()
            except ConfigError as err:
                raise ConfigError(f"{path}: with scale {scale}: {err}") from None
    return config


def apply_scale(data: dict[str, Any]) -> dict[str, Any]:
    """params.yaml's data with the overrides of its `scale` (the `quick` or `smoke` section)
    merged in, and without the sections of the scales (each checked to be a mapping)."""
    _require(isinstance(data, dict), "params", f"must be a mapping, got {data!r}")
    data = dict(data)
    sections = {}
    for name in SCALED:
        overrides = data.pop(name, None)
        overrides = {} if overrides is None else overrides
        _require(isinstance(overrides, dict), name, f"must be a mapping of sections, got {overrides!r}")
        sections[name] = overrides
    scale = data.get("scale", "default")
    _require(scale in SCALES, "scale", f"must be one of {', '.join(SCALES)}, got {scale!r}")
    for section, changes in sections.get(scale, {}).items():
        _require(isinstance(changes, dict), f"{scale}.{section}", f"must be a mapping, got {changes!r}")
        base = data.get(section) or {}
        _require(isinstance(base, dict), str(section), f"must be a mapping, got {base!r}")
        data[section] = {**base, **changes}
    return data
