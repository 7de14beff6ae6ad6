"""Typed, frozen configuration loaded from params.yaml; user mistakes raise ConfigError naming the key.

Every section is a frozen pydantic model: its fields give each key's type and range, its
validators the rules between keys. YAML type mistakes are refused, not coerced: a string or a
bool is never a number, a float never an integer; an integer is read as a float where a float is
asked (`demand_vph: 900` is 900.0), and a list is held as a tuple. A mistake raises ConfigError
naming the dotted key (`env.control_zone_m: must be in (0, 100], got 130.0`).

Where the values live: in params.yaml, and only there. The models declare no default for a
parameter (an unset `scale` is `default`, an unset Spread `mean` the vehicles.* value: what
absence means): a key params.yaml leaves out is an error (`env.max_hold_s: missing key`), never
a value from the code. params.yaml is what the user edits, what `dvc exp run -S` changes and what
each stage's `params:` list hashes (`dvc params diff` reads it), so it is the one place a value
can be written and be seen; a second copy in the code is a value free to drift from it, and
unseen by DVC (six had drifted: ppo.horizon_s, wang.max_iterations, wang.torch_threads,
train.plateau_action_tol, eval.seeds, planner.penetrations).

What the code does hold is the checkpoint layout, which is not the user's to choose. A run's
config as written in its checkpoint (`Config.to_dict`) leaves out `runtime`, and each key beyond
the paper while it is at the paper's setting (`faults` off, `graph.hdv_nodes` off, the `hdv`
cells, `planner`, `order_planner`, `hgrl_order`, `hgrl_planner`), so that the checkpoints of the
paper's setting keep their bytes. Those keys carry that setting as their model default: it is
what their absence means (a checkpoint, or a params file written from one, reads back to the same Config) and what
`to_dict` compares with. It is fixed by the checkpoints already written, not by params.yaml,
which may set these keys to anything (its planner.penetrations is not the layout's). The keys
that an earlier layout lacked are filled by `from_dict` from ADDED, next to RENAMED and RETIRED.
"""

import math
import re
from pathlib import Path
from typing import Annotated, Any, Literal, TypeVar

import yaml
from pydantic import AfterValidator, BaseModel, ConfigDict, Field, Strict, ValidationError, model_validator
from pydantic.fields import FieldInfo

from hgrl.methods import FULL_PENETRATION_ONLY, LEARNED, RULE_BASED, VARIANTS

INTERSECTIONS = ("I", "II")
# One vehicle per second per entrance: more than SUMO can insert on an approach, and a bound on
# the demand file's size.
MAX_DEMAND_VPH = 3600.0
CONFLICT_SOURCES = ("paper", "derived")
# The conflict resolver's passing order among conflicting Go requests of one step (hgrl.env.resolver):
# the paper's longest mean queue wait first, first come first served (entry into the control zone),
# the longest queue, the largest platoon within resolver.platoon_m of the line, the nearest agent.
RESOLVER_ORDERS = ("longest_wait", "fcfs", "longest_queue", "largest_platoon", "nearest")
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
# The planner's candidate joint actions (hgrl.env.planning): the resolver's own, and each
# granted movement held back in turn while a conflicting movement has CAVs at its line.
PLANNER_CANDIDATES = ("resolver", "hold_each")
# The faults of `faults` a robustness study may set to levels, and the switch of HDV variability.
ROBUSTNESS_FAULTS = ("position_noise_m", "speed_noise_mps", "delay_steps", "loss_prob")
HDV_VARIABILITY = "hdv_variability"
NETWORK_NAME = re.compile(r"[A-Za-z0-9_-]+")


class ConfigError(ValueError):
    """A parameter or argument given by the user is wrong; the message names it."""


def _require(ok: bool, key: str, message: str) -> None:
    if not ok:
        raise ConfigError(f"{key}: {message}")


class _Invalid(ValueError):
    """A validator's finding about `key`, a key below the one validated (the error's location)."""

    def __init__(self, key: str, message: str):
        super().__init__(message)
        self.key = key


# -- the value types the sections share --------------------------------------------------------


def _intersection(name: str) -> str:
    if name not in INTERSECTIONS:
        raise ValueError(f"unknown intersection {name!r} (one of {', '.join(INTERSECTIONS)})")
    return name


def _demand(value: float) -> float:
    if not (math.isfinite(value) and 0 < value <= MAX_DEMAND_VPH):
        raise ValueError(f"demand must be in (0, {MAX_DEMAND_VPH:g}] veh/h per entrance, got {value}")
    return value


def _penetration(value: float) -> float:
    if not 0.0 <= value <= 1.0:
        raise ValueError(f"penetration must be in [0, 1], got {value}")
    return value


def _no_repeats(values: tuple) -> tuple:
    if len(set(values)) != len(values):
        raise ValueError(f"must not repeat an entry, got {list(values)}")
    return values


_T = TypeVar("_T")
ListOf = Annotated[tuple[_T, ...], Strict(False)]  # a YAML list, held as a tuple (its items strict)
Intersection = Annotated[str, AfterValidator(_intersection)]
Demand = Annotated[float, AfterValidator(_demand)]
Penetration = Annotated[float, AfterValidator(_penetration)]
Seeds = Annotated[ListOf[Annotated[int, Field(ge=0)]], Field(min_length=1), AfterValidator(_no_repeats)]
LayerSizes = Annotated[ListOf[Annotated[int, Field(ge=1)]], Field(min_length=1)]
Fraction = Annotated[float, Field(ge=0, le=1)]


class _Section(BaseModel):
    # strict: no coercion but int -> float; revalidate_instances: a section or Spread handed to
    # `Config.replace` is checked again, as a mapping would be. A field's `description` is why
    # its range is what it is, quoted in the error (`must be >= 0 (0: no bound), got -1.0`).
    model_config = ConfigDict(frozen=True, extra="forbid", strict=True, revalidate_instances="always")


# -- the sections -------------------------------------------------------------------------------


class SumoConfig(_Section):
    step_length_s: float = Field(gt=0, le=1)
    emergency_brake_threshold: float = Field(gt=0, le=1)


def _network_name(name: str) -> str:
    if not NETWORK_NAME.fullmatch(name):
        raise ValueError(f"a network's name is letters, digits, '_' and '-' (it names its files), got {name!r}")
    return name


TurningRatios = dict[Literal[*TURNS], Annotated[float, Field(ge=0)]]


class NetworkConfig(_Section):
    """One network of unsignalized junctions (beyond the paper: pipeline/network-study, hgrl.network).

    `layout: grid` builds `rows` x `cols` Intersection-I junctions `link_m` apart (a corridor is
    one row), with a boundary entrance on every side that has no neighbour; `layout: file` reads
    a user's SUMO network, its controlled `junctions` and its `entrances` listed. Each boundary
    entrance carries each of `demand_vph` in turn; a vehicle turns at every junction it meets by
    `turning_ratios` (renormalised over the turns that do not lead back to a junction it passed).
    The keys of the other layout are absent (None)."""

    layout: Literal["grid", "file"]
    demand_vph: Annotated[ListOf[Demand], Field(min_length=1), AfterValidator(_no_repeats)]
    turning_ratios: TurningRatios
    rows: Annotated[int, Field(ge=1, le=9)] | None = None
    cols: Annotated[int, Field(ge=1, le=26)] | None = None  # columns are lettered A-Z
    link_m: Annotated[float, Field(gt=0)] | None = None  # between junction centres
    net_file: str | None = None
    junctions: Annotated[ListOf[str], Field(min_length=1), AfterValidator(_no_repeats)] | None = None
    entrances: Annotated[ListOf[str], Field(min_length=1), AfterValidator(_no_repeats)] | None = None

    @model_validator(mode="after")
    def _keys_of_its_layout(self):
        own = ("rows", "cols", "link_m") if self.layout == "grid" else ("net_file", "junctions", "entrances")
        other = ("net_file", "junctions", "entrances") if self.layout == "grid" else ("rows", "cols", "link_m")
        for key in own:
            if getattr(self, key) is None:
                raise _Invalid(key, f"missing key (layout {self.layout})")
        for key in other:
            if getattr(self, key) is not None:
                raise _Invalid(key, f"not a key of layout {self.layout} (its keys: {', '.join(own)})")
        if not sum(self.turning_ratios.values()) > 0:
            raise _Invalid("turning_ratios", "sum is 0")
        return self

    @property
    def n_junctions(self) -> int:
        return self.rows * self.cols if self.layout == "grid" else len(self.junctions)


class ScenarioConfig(_Section):
    intersections: ListOf[Intersection]
    demand_vph: dict[Intersection, Annotated[ListOf[Demand], Field(min_length=1)]]
    penetrations: ListOf[Penetration]
    turning_ratios: dict[Literal[*TURNS], Annotated[float, Field(ge=0)]] | None
    junction_type: Literal[*JUNCTION_TYPES]
    # beyond the paper: no network (its absence), else name -> network (hgrl.network)
    networks: dict[Annotated[str, AfterValidator(_network_name)], NetworkConfig] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _every_intersection_has_demand(self):
        for name in self.intersections:
            if name not in self.demand_vph:
                raise _Invalid("demand_vph", f"missing intersection {name}")
        if self.turning_ratios is not None and not sum(self.turning_ratios.values()) > 0:
            raise _Invalid("turning_ratios", "sum is 0")
        return self


class VehiclesConfig(_Section):
    accel_mps2: float = Field(gt=0)
    decel_mps2: float = Field(gt=0)
    emergency_decel_mps2: float
    max_speed_mps: float = Field(gt=0)
    length_m: float = Field(gt=0)
    min_gap_m: float = Field(ge=0)
    tau_s: float = Field(gt=0)
    emission_class: str

    @model_validator(mode="after")
    def _emergency_decel(self):
        if not self.emergency_decel_mps2 >= self.decel_mps2:
            raise _Invalid("emergency_decel_mps2", f"must be >= decel_mps2 ({self.decel_mps2})")
        return self


class EnvConfig(_Section):
    control_zone_m: float = Field(gt=0, le=100)
    decision_interval_s: float = Field(gt=0)
    right_turn_agents: bool
    conflict_source: Literal[*CONFLICT_SOURCES]
    stop_gap_m: float = Field(ge=0)
    entry_ready_m: float = Field(ge=0)
    entry_lookahead_s: float = Field(ge=0)
    waiting_norm_s: float = Field(gt=0)
    queue_norm_veh: float = Field(gt=0)
    position_norm_m: float = Field(gt=0)
    max_hold_s: float = Field(ge=0, description="0: no bound")


class ResolverConfig(_Section):
    """The conflict resolver's passing order (beyond the paper; the paper's is `longest_wait`).
    Its defaults are the checkpoint layout (module docstring)."""

    order: Literal[*RESOLVER_ORDERS] = "longest_wait"
    platoon_m: float = Field(50.0, gt=0)  # largest_platoon: vehicles of the lane within this of its line


class BestOrderConfig(_Section):
    """The row Resolver (best order) (beyond the paper): at these penetrations of every
    intersection, the resolver alone under the passing order that did best on training scenario
    seeds (the first `episodes_per_seed` training episodes of each training seed; never an
    evaluation seed). Its defaults are the checkpoint layout (module docstring)."""

    penetrations: ListOf[Penetration] = Field((0.7, 1.0), min_length=1)
    episodes_per_seed: int = Field(2, ge=1)


class RewardConfig(_Section):
    w_w: float
    w_v: float
    w_j: float
    jerk_norm_mps2: float = Field(gt=0)
    conflict_penalty: float = Field(le=0)
    w_team: float = Field(ge=0)  # beyond the paper: weight of the conflicting queues' waiting (0: off)


class GraphConfig(_Section):
    rho_c_m: float = Field(gt=0)
    node_range_m: float = Field(gt=0)
    # Beyond the paper: the HDVs of the same range as a second node type (the `hgrl_hdv` variant)
    hdv_nodes: bool = False  # the checkpoint layout (module docstring)


class EpisodeConfig(_Section):
    horizon_s: float = Field(gt=0)
    warmup_s: float = Field(ge=0)
    drain_max_s: float = Field(ge=0)
    lockup_s: float = Field(gt=0)

    @model_validator(mode="after")
    def _warmup_within_horizon(self):
        if not self.warmup_s < self.horizon_s:
            raise _Invalid("warmup_s", f"must be in [0, horizon_s = {self.horizon_s:g}), got {self.warmup_s:g}")
        return self


class SafetyConfig(_Section):
    """Surrogate safety measures of evaluation episodes (SUMO's ssm device, hgrl.metrics)."""

    range_m: float = Field(gt=0)
    ttc_log_s: float = Field(gt=0)
    pet_log_s: float = Field(gt=0)
    ttc_conflict_s: float
    pet_conflict_s: float

    @model_validator(mode="after")
    def _conflicts_are_logged(self):
        for m in ("ttc", "pet"):
            log, conflict = getattr(self, f"{m}_log_s"), getattr(self, f"{m}_conflict_s")
            if not 0 < conflict <= log:
                raise _Invalid(
                    f"{m}_conflict_s",
                    f"must be in (0, {m}_log_s = {log}]: SUMO logs no encounter above {m}_log_s, got {conflict}",
                )
        return self


class TLConfig(_Section):
    green_s: float = Field(gt=0)
    yellow_s: float = Field(ge=0)


class ModelConfig(_Section):
    hidden_dim: int = Field(ge=1)  # H-GAT output (H in R^{N x 128})
    attention_dim: int = Field(ge=1)  # Top-K attention output and pooled z
    fc_dim: int = Field(ge=1)  # policy network FC layer
    top_k: int = Field(ge=1)  # conflict neighbours kept per node
    gat_heads: int = Field(ge=1)

    @model_validator(mode="after")
    def _heads_divide(self):
        if self.hidden_dim % self.gat_heads:
            raise _Invalid("gat_heads", f"must divide hidden_dim ({self.hidden_dim}), got {self.gat_heads}")
        return self


class PPOConfig(_Section):
    max_iterations: int = Field(ge=1)  # the cap: a run ends at its plateau (train) or after this many updates
    workers: int = Field(ge=0)  # rollout subprocesses or Ray actors, one libsumo each (0: in the training process)
    episodes_per_update: int = Field(ge=1)  # the algorithm's batch; workers only say how many run at once
    horizon_s: float = Field(gt=0)  # demand horizon of a training episode
    drain_s: float = Field(ge=0)  # a training episode ends at most this long after its horizon (agents left: truncated)
    learning_rate: float = Field(gt=0)
    anneal_lr: bool  # linearly over max_iterations, to learning_rate x lr_final_frac
    lr_final_frac: float = Field(gt=0, le=1, description="0 would stop learning before the cap")
    gamma: Fraction
    gae_lambda: Fraction
    clip_coef: float = Field(ge=0)
    ent_coef: float = Field(ge=0)
    vf_coef: float = Field(ge=0)
    max_grad_norm: float = Field(ge=0)
    update_epochs: int = Field(ge=1)
    minibatches: int = Field(ge=1)
    norm_adv: bool
    reward_scale: float = Field(gt=0)  # rewards are multiplied by this for the critic and GAE (logs stay unscaled)
    torch_threads: int = Field(ge=1)  # threads of the update
    compile: bool  # the update's forward and backward compiled by torch.compile (inductor)

    @model_validator(mode="after")
    def _compiled_on_one_thread(self):
        if self.compile and self.torch_threads > 1:
            raise _Invalid(
                "compile", "needs torch_threads 1 (compiled kernels with more threads sum in a run-dependent order)"
            )
        return self


class WangConfig(_Section):
    """The Wang baseline's dueling double DQN, distributional (C51) with prioritized replay as the
    original's RLlib run; rollouts use ppo.workers, episodes_per_update, horizon_s."""

    max_iterations: int = Field(ge=1)  # the cap (as ppo.max_iterations)
    hidden: LayerSizes
    learning_rate: float = Field(gt=0)
    gamma: Fraction
    buffer_size: int = Field(ge=1)
    batch_size: int = Field(ge=1)
    learning_starts: int = Field(ge=0)
    train_every: int = Field(ge=1)  # one gradient step per this many new transitions
    target_update: int = Field(ge=1)  # gradient steps between target-network syncs
    epsilon_start: Fraction
    epsilon_end: Fraction
    epsilon_updates: int = Field(ge=1)  # epsilon decays linearly to epsilon_end over this many updates
    max_grad_norm: float
    num_atoms: int = Field(ge=1)  # distributional (C51) return atoms; 1 = expected-value DQN
    v_min: float  # the atoms' support [v_min, v_max]
    v_max: float
    prioritized_replay_alpha: float = Field(ge=0)  # 0 = uniform replay
    prioritized_replay_beta: Fraction  # importance-sampling exponent
    prioritized_replay_eps: float = Field(gt=0)  # added to every priority
    torch_threads: int = Field(ge=1)  # threads of the (eager) update; its sums do not depend on the run

    @model_validator(mode="after")
    def _support(self):
        if not self.v_max > self.v_min:
            raise _Invalid("v_max", f"must be > v_min ({self.v_min}), got {self.v_max}")
        return self


class YanConfig(_Section):
    """The Yan baseline's policy gradient; rollouts use ppo.workers, episodes_per_update, horizon_s."""

    max_iterations: int = Field(ge=1)  # the cap (as ppo.max_iterations)
    hidden: LayerSizes
    accelerations: ListOf[float] = Field(min_length=2)  # the levels [m/s^2]
    learning_rate: float = Field(gt=0)
    gamma: Fraction
    ent_coef: float = Field(ge=0)
    minibatches: int = Field(ge=1)
    collision_weight: float


class TeamConfig(_Section):
    """The `hgrl_team` variant (SPEC section 9): HGRL trained with reward.w_team set to `w_team`,
    at penetration 1.0 on every intersection of the study."""

    w_team: float = Field(gt=0, description="the variant is the cooperative reward")


def _with_hdvs(pen: float) -> float:
    if pen >= 1.0:
        raise ValueError(f"{pen:g}: at 1.0 there is no HDV to be a node")
    return pen


class HdvConfig(_Section):
    """The `hgrl_hdv` variant (beyond the paper): HGRL trained with graph.hdv_nodes on, at these
    penetrations of `intersection` (where there are HDVs to see), on its every demand. Its
    defaults are the checkpoint layout (module docstring)."""

    intersection: Intersection = "I"
    penetrations: ListOf[Annotated[Penetration, AfterValidator(_with_hdvs)]] = Field((0.5, 0.7), min_length=1)


class TrainConfig(_Section):
    """The training runs of every learned cell, and when a run has converged (its plateau,
    hgrl.learn.plateau): after `min_updates` updates, the return no longer rising (the 95 %
    interval of its fitted change over the last third of the run, at least `plateau_window`
    updates, not above 0), the policy moved from its start (PPO and policy gradient: the entropy
    at least `plateau_min_entropy_drop` below its first window's; DQN: the greedy action changed
    on at least `plateau_min_moved` of a fixed probe set) and its greedy actions settled: the
    share an update changed at most `plateau_policy_action_tol` (PPO, policy gradient) or
    `plateau_action_tol` (DQN) on average over the last `plateau_window` updates (DQN also:
    epsilon at its floor, the TD loss's slope not significant
    or its fitted change within `plateau_loss_tol` of its mean). A run ends there
    (`stop_at_plateau`) or at its learner's cap.
    """

    seeds: Seeds  # training seeds of every learned cell (one model each)
    min_updates: int = Field(ge=1)  # no plateau before this many updates
    plateau_window: int = Field(ge=4, description="a slope beside the demand covariate needs n - 3 >= 1 dof")
    plateau_min_entropy_drop: float = Field(ge=0, allow_inf_nan=False)  # [nats] below the first window: moved
    plateau_min_moved: float = Field(ge=0, le=1, allow_inf_nan=False)  # DQN: probe share of greedy actions changed
    plateau_loss_tol: float = Field(ge=0, allow_inf_nan=False)  # a TD-loss change this small (of its mean) is flat
    plateau_policy_action_tol: float = Field(ge=0, le=1, allow_inf_nan=False)  # PPO, PG: mean greedy change, at most
    plateau_action_tol: float = Field(ge=0, le=1, allow_inf_nan=False)  # DQN: mean share of greedy actions changed
    stop_at_plateau: bool  # end a run at its plateau (else train to the cap)
    hold_bound: bool  # training episodes with env.max_hold_s too (else it applies to evaluation only)


class EvalConfig(_Section):
    greedy: bool  # learned policies act by argmax in evaluation
    seeds: Seeds  # scenario seeds of every evaluated cell
    workers: int = Field(ge=1)  # episodes run in this many processes at once (one libsumo each)


def _with_resolver(candidates: tuple[str, ...]) -> tuple[str, ...]:
    if "resolver" not in candidates:
        raise ValueError(f"must include 'resolver' (always a candidate), got {list(candidates)}")
    return candidates


class PlannerConfig(_Section):
    """The lookahead planner over the resolver (`planner`; a clairvoyant reference, not a
    controller one could deploy: its lookahead knows the route file's future arrivals). Its
    defaults are the checkpoint layout (module docstring)."""

    horizon_s: float = Field(20.0, gt=0, allow_inf_nan=False)  # simulated ahead per candidate [s]
    candidates: Annotated[
        ListOf[Literal[*PLANNER_CANDIDATES]],
        Field(min_length=1),
        AfterValidator(_no_repeats),
        AfterValidator(_with_resolver),
    ] = PLANNER_CANDIDATES
    # branch when a conflicting movement has a CAV this close to its line [m]
    waiting_m: float = Field(30.0, gt=0, le=100, description="the approach length")
    # Movements the planner may hold back, per intersection; null: every agent movement.
    movements: dict[Intersection, Annotated[ListOf[str], Field(min_length=1)]] | None = None
    # The rates its evaluate_planner stages run at, on every intersection of `scenario` (its row in Tables 3 and 4).
    penetrations: ListOf[Penetration] = Field((1.0,), min_length=1)


class OrderPlannerConfig(_Section):
    """The order planner (`order_planner`, beyond the paper; a clairvoyant reference): it searches
    the passing order of the platoons in view by branch and bound over a crossing-time model and
    checks the best orders, and the cell's best order rule, in the lookahead (hgrl.env.order_plan,
    hgrl.baselines.order_planner). Its defaults are the checkpoint layout (module docstring)."""

    # each candidate order simulated this far ahead [s]: long enough to see the order's cost
    horizon_s: float = Field(120.0, ge=10, allow_inf_nan=False, description="an order's cost shows over tens of s")
    # orders of the crossing-time model checked in the lookahead besides the rule's own; 0: the rule alone
    top_k: int = Field(3, ge=0, le=24)
    # each other passing order rule (resolver.order's) checked in the lookahead too
    rules: bool = True
    # the branching limit: platoons ordered (the first to arrive); the rest pass after them
    max_platoons: int = Field(6, ge=1, le=10, description="10! orders bound the search")
    platoon_gap_s: float = Field(3.0, gt=0)  # a lane's next arrival later than this starts a new platoon [s]
    headway_s: float = Field(2.0, gt=0)  # the model's saturation headway at the line [s]
    clearance_s: float = Field(2.0, ge=0)  # the model's time between conflicting platoons [s]
    # re-plan at a decision step when the plan has passed or a platoon in view is not in it, at
    # most this often [s]; and at the latest after replan_max_s
    replan_s: float = Field(2.0, ge=0)
    replan_max_s: float = Field(10.0, gt=0)
    # its evaluate_order_planner stages: these rates on every intersection of `scenario`, on the order
    # select_order chose for the cell (they must be rates of best_order.penetrations)
    penetrations: ListOf[Penetration] = Field((1.0, 0.7), min_length=1)

    @model_validator(mode="after")
    def _replan_within(self):
        if self.replan_s > self.replan_max_s:
            raise _Invalid("replan_s", f"must be <= replan_max_s ({self.replan_max_s:g}), got {self.replan_s:g}")
        return self


class HgrlOrderConfig(_Section):
    """The `hgrl_order` method (beyond the paper): HGRL's network with a head that gives each agent
    a priority level in place of Stop/Go; every agent asks Go and the resolver admits the requests
    in the order of the levels, its own order among equal ones (hgrl.env.ordering). Trained by PPO
    (`ppo`) at these penetrations of every intersection. Its defaults are the checkpoint layout
    (module docstring)."""

    levels: int = Field(3, ge=2, le=8, description="a level per rank of a step's few conflicting requests")
    team_reward: bool = True  # trained with reward.w_team = team.w_team (the cost it puts on the others)
    penetrations: ListOf[Penetration] = Field((1.0, 0.7), min_length=1)
    greedy_by: Literal["score", "level"] = "score"  # evaluation (eval.greedy): the expected level or the most probable


class HgrlPlannerConfig(_Section):
    """The `hgrl_planner` method (beyond the paper): HGRL's network taught by the lookahead planner
    (`planner`) with DAgger for `imitation_updates` updates, then trained by PPO (`ppo`) from
    there; at every (intersection, penetration) of `intersections` x `penetrations`. Its
    defaults are the checkpoint layout (module docstring)."""

    intersections: ListOf[Intersection] = Field(("II",), min_length=1)  # each of `scenario.intersections`,
    penetrations: ListOf[Penetration] = Field((1.0,), min_length=1)  # at each rate of `planner.penetrations`
    imitation_updates: int = Field(3, ge=1)  # DAgger updates before the PPO updates
    planner_updates: int = Field(1, ge=0)  # of them, the first this many have the planner act (beta 1)
    imitation_epochs: int = Field(4, ge=1)  # passes over the aggregated dataset per imitation update
    imitation_minibatches: int = Field(16, ge=1)  # minibatches of decision steps per pass
    learning_rate: float = Field(3.0e-4, gt=0)  # of the imitation updates (the PPO updates: ppo.learning_rate)
    stop_weight: float = Field(1.0, gt=0, allow_inf_nan=False)  # weight of a Stop label (1: plain cross-entropy)
    team_reward: bool = False  # the whole run with reward.w_team = team.w_team, as hgrl_team

    @model_validator(mode="after")
    def _planner_updates_within(self):
        if self.planner_updates > self.imitation_updates:
            raise _Invalid(
                "planner_updates",
                f"must be in [0, imitation_updates = {self.imitation_updates}], got {self.planner_updates}",
            )
        return self


class AblationConfig(_Section):
    """The cell of the ablation study (paper Table 6) and the variants trained for it."""

    intersection: Intersection
    penetration: Penetration
    demand_vph: Demand
    methods: ListOf[Literal[*VARIANTS]]


def _observing(method: str) -> str:
    if method not in ("hgrl", "wang"):
        raise ValueError(f"must be hgrl or wang, got {method!r}")
    return method


class RobustnessConfig(_Section):
    """The robustness study (beyond the paper): models trained without faults, evaluated under
    each fault alone at each of its levels; HGRL also trained under one fault level."""

    intersection: Intersection
    demand_vph: Demand
    penetrations: ListOf[Penetration]
    learned: ListOf[Annotated[str, AfterValidator(_observing)]]  # they observe: evaluated under every fault
    rules: ListOf[Literal[*RULE_BASED]]  # driven by the truth: under HDV variability only
    faults: ListOf[str]  # one stage each: a fault of `levels`, or hdv_variability
    levels: dict[str, Annotated[ListOf[Annotated[float, Field(gt=0)]], Field(min_length=1)]]
    train_fault: str  # HGRL also trained under this fault,
    train_level: float  # at this level

    def fault(self, name: str, level: float) -> dict[str, Any]:
        """The `faults` keys of one level of one fault."""
        if name == HDV_VARIABILITY:
            return {HDV_VARIABILITY: bool(level)}
        return {name: int(level) if name == "delay_steps" else float(level)}

    @model_validator(mode="after")
    def _levels_of_each_fault(self):
        for name, levels in self.levels.items():
            if name not in ROBUSTNESS_FAULTS:
                raise _Invalid("levels", f"unknown fault {name!r} (one of {', '.join(ROBUSTNESS_FAULTS)})")
            if name == "delay_steps" and not all(v.is_integer() for v in levels):
                raise _Invalid(f"levels.{name}", f"must be whole steps, got {list(levels)}")
            if name == "loss_prob" and not all(v < 1 for v in levels):
                raise _Invalid(f"levels.{name}", f"must be probabilities < 1, got {list(levels)}")
        for name in self.faults:
            if name != HDV_VARIABILITY and name not in self.levels:
                raise _Invalid("faults", f"{name!r} has no levels (robustness.levels) and is not {HDV_VARIABILITY}")
        if self.train_fault not in self.levels:
            raise _Invalid("train_fault", f"must be one of levels ({', '.join(self.levels)}), got {self.train_fault!r}")
        if self.train_level not in self.levels[self.train_fault]:
            raise _Invalid(
                "train_level",
                f"must be one of levels.{self.train_fault} {list(self.levels[self.train_fault])}, "
                f"got {self.train_level}",
            )
        return self


# The rules of the network study (hgrl.network.episode): TL without and with a green wave, NoTL, the
# resolver alone; and the learned methods it may use unchanged at every junction of a network
# (trained on network_study.zero_shot_from). HGRL trained on the network is a row of every study.
NETWORK_RULES = ("tl", "tl_wave", "notl", "resolver")
ZERO_SHOT = ("hgrl", "wang")


class NetworkStudyConfig(_Section):
    """The network study (beyond the paper; pipeline/network-study, docs/network.md). Its
    absence is no study; a run's config never holds it (`Config.for_site`)."""

    networks: ListOf[str] = ()  # names of scenario.networks
    penetrations: ListOf[Penetration] = ()  # of scenario.penetrations: the rows' CAV penetration rates
    rules: ListOf[Literal[*NETWORK_RULES]] = ()
    zero_shot: ListOf[Literal[*ZERO_SHOT]] = ()  # rows `<method>_zero_shot`
    zero_shot_from: Intersection = "I"  # the policies the zero-shot rows take (their penetration's)
    recording: str | None = None  # the network whose first cell's HGRL episode is recorded


class RecordConfig(_Section):
    """The evaluation episodes written as rerun recordings and MCAP traces (stage `record`)."""

    controller: Literal[*LEARNED]
    intersection: Intersection
    penetration: Penetration
    demand_vph: Demand
    seeds: ListOf[Annotated[int, Field(ge=0)]]
    train_seed: int  # the training run whose model is recorded (one of train.seeds)


def _address(address: str) -> str:
    if not address.strip():
        raise ValueError("must be null (start a local Ray instance) or a cluster address")
    return address


class RuntimeConfig(_Section):
    """Where the episodes of training and evaluation run, not what they compute: the same seeds
    and worker counts give the same results on every backend. No run's checkpoint holds it, so
    its defaults are the checkpoint layout (module docstring)."""

    backend: Literal[*BACKENDS] = "local"  # local: subprocesses of this machine | ray: one Ray actor per simulation
    # ray: None starts a local instance; else an existing cluster's address
    ray_address: Annotated[str, AfterValidator(_address)] | None = None


class Spread(_Section):
    """A truncated normal: N(mean, std) redrawn until it falls in [low, high]; `mean` null = the
    matching `vehicles` value. A plain value: its rules are checked where it is used (HDVSpreadConfig)."""

    std: float
    low: float
    high: float
    mean: float | None = None  # params.yaml leaves it out for the vehicles.* value


def _spread(positive: bool = False, centred: bool = False, unit: bool = False) -> AfterValidator:
    """The rules of a Spread field: a std >= 0 and low <= high, with the mean (when given)
    between them; if `positive`, low > 0; if `centred`, a mean given; if `unit`, within [0, 1]."""

    def check(s: Spread) -> Spread:
        if not (math.isfinite(s.std) and s.std >= 0):
            raise _Invalid("std", f"must be >= 0, got {s.std}")
        if not s.low <= s.high:
            raise _Invalid("low", f"must be <= high ({s.high}), got {s.low}")
        if s.mean is not None and not s.low <= s.mean <= s.high:
            raise _Invalid("mean", f"must be in [low, high] = [{s.low}, {s.high}], got {s.mean}")
        if positive and not s.low > 0:
            raise _Invalid("low", f"must be > 0, got {s.low}")
        if centred and s.mean is None:
            raise _Invalid("mean", "must be given (no vehicles.* value)")
        if unit and not (0 <= s.low and s.high <= 1):
            raise ValueError(f"low and high must be in [0, 1], got [{s.low}, {s.high}]")
        return s

    return AfterValidator(check)


class HDVSpreadConfig(_Section):
    """Per-HDV car-following parameters (`faults.hdv_variability`), drawn once per vehicle; the
    defaults are the checkpoint layout (module docstring)."""

    accel_mps2: Annotated[Spread, _spread(positive=True)] = Spread(std=0.3, low=1.5, high=3.5)
    decel_mps2: Annotated[Spread, _spread(positive=True)] = Spread(std=0.5, low=3.0, high=6.0)
    tau_s: Annotated[Spread, _spread(positive=True)] = Spread(std=0.2, low=0.5, high=2.0)
    speed_factor: Annotated[Spread, _spread(positive=True, centred=True)] = Spread(std=0.1, low=0.8, high=1.2, mean=1.0)
    sigma: Annotated[Spread, _spread(centred=True, unit=True)] = Spread(std=0.1, low=0.0, high=1.0, mean=0.5)


class FaultsConfig(_Section):
    """Sensing and V2X faults of what the policy observes, and HDV variability (beyond the paper;
    all off by default, the checkpoint layout: the paper's setting)."""

    position_noise_m: float = Field(0.0, ge=0, allow_inf_nan=False, description="a std")  # on observed x, y
    speed_noise_mps: float = Field(0.0, ge=0, allow_inf_nan=False, description="a std")  # on observed speeds
    # the V2X part of the observation is this many decision intervals old
    delay_steps: int = Field(0, ge=0, description="decision steps")
    # probability that a vehicle's V2X message is lost at a decision step
    loss_prob: float = Field(0.0, ge=0, lt=1, description="a probability")
    hdv_variability: bool = False  # per-HDV IDM parameters and sigma drawn from `hdv`
    hdv: HDVSpreadConfig = Field(default_factory=HDVSpreadConfig)

    @property
    def observation_faults(self) -> bool:
        """Any fault of what the policy observes is on."""
        return bool(self.position_noise_m or self.speed_noise_mps or self.delay_steps or self.loss_prob)


class Config(_Section):
    sumo: SumoConfig
    scenario: ScenarioConfig
    vehicles: VehiclesConfig
    env: EnvConfig
    reward: RewardConfig
    graph: GraphConfig
    episode: EpisodeConfig
    safety: SafetyConfig
    tl: TLConfig
    model: ModelConfig
    ppo: PPOConfig
    wang: WangConfig
    yan: YanConfig
    team: TeamConfig
    hdv: HdvConfig = Field(default_factory=HdvConfig)
    resolver: ResolverConfig = Field(default_factory=ResolverConfig)
    best_order: BestOrderConfig = Field(default_factory=BestOrderConfig)
    train: TrainConfig
    eval: EvalConfig
    ablation: AblationConfig
    record: RecordConfig
    robustness: RobustnessConfig
    runtime: RuntimeConfig = Field(default_factory=RuntimeConfig)
    faults: FaultsConfig = Field(default_factory=FaultsConfig)
    planner: PlannerConfig = Field(default_factory=PlannerConfig)
    order_planner: OrderPlannerConfig = Field(default_factory=OrderPlannerConfig)
    hgrl_order: HgrlOrderConfig = Field(default_factory=HgrlOrderConfig)
    hgrl_planner: HgrlPlannerConfig = Field(default_factory=HgrlPlannerConfig)
    network_study: NetworkStudyConfig = Field(default_factory=NetworkStudyConfig)
    # default | quick | smoke (params.yaml's section of that name applied by `load`); unset: default
    scale: Literal[*SCALES] = "default"

    @model_validator(mode="after")
    def _sections_agree(self):
        if self.record.train_seed not in self.train.seeds:
            raise _Invalid(
                "record.train_seed",
                f"must be one of train.seeds {list(self.train.seeds)}, got {self.record.train_seed}",
            )
        episode_s = self.episode.horizon_s + self.episode.drain_max_s
        if self.planner.horizon_s > episode_s:
            raise _Invalid(
                "planner.horizon_s",
                f"must not exceed the episode (episode.horizon_s + episode.drain_max_s = {episode_s:g} s), "
                f"got {self.planner.horizon_s:g}",
            )
        for pen in self.planner.penetrations:  # its stages evaluate on the scenarios stage's files
            if pen not in self.scenario.penetrations:
                raise _Invalid(
                    "planner.penetrations",
                    f"{pen:g} is not one of scenario.penetrations {list(self.scenario.penetrations)}",
                )
        o = self.order_planner  # its horizon against the episode: where it runs (hgrl.baselines.order_planner)
        for pen in o.penetrations:  # its stages run on the order select_order chose for the cell
            if pen not in self.best_order.penetrations:
                raise _Invalid(
                    "order_planner.penetrations",
                    f"{pen:g} is not one of best_order.penetrations {list(self.best_order.penetrations)}",
                )
            if pen not in self.scenario.penetrations:
                raise _Invalid(
                    "order_planner.penetrations",
                    f"{pen:g} is not one of scenario.penetrations {list(self.scenario.penetrations)}",
                )
        for pen in self.hgrl_order.penetrations:  # its stages train and evaluate on the scenarios stage's files
            if pen not in self.scenario.penetrations:
                raise _Invalid(
                    "hgrl_order.penetrations",
                    f"{pen:g} is not one of scenario.penetrations {list(self.scenario.penetrations)}",
                )
        study = self.network_study
        for name in study.networks:
            if name not in self.scenario.networks:
                known = ", ".join(self.scenario.networks) or "none"
                raise _Invalid("network_study.networks", f"{name!r} is not one of scenario.networks ({known})")
        for pen in study.penetrations:
            if pen not in self.scenario.penetrations:
                raise _Invalid(
                    "network_study.penetrations",
                    f"{pen:g} is not one of scenario.penetrations {list(self.scenario.penetrations)}",
                )
        if study.recording is not None and study.recording not in study.networks:
            raise _Invalid("network_study.recording", f"{study.recording!r} is not one of network_study.networks")
        taught = self.hgrl_planner
        for name in taught.intersections:
            if name not in self.scenario.intersections:
                raise _Invalid(
                    "hgrl_planner.intersections",
                    f"{name} is not one of scenario.intersections ({', '.join(self.scenario.intersections)})",
                )
        for pen in taught.penetrations:
            if pen not in self.planner.penetrations:
                raise _Invalid(
                    "hgrl_planner.penetrations",
                    f"{pen:g} is not one of planner.penetrations {list(self.planner.penetrations)} "
                    "(its rows are paired with the planner's)",
                )
        return self

    def demand_levels(self, site: str) -> tuple[float, ...]:
        """The demand levels [veh/h per entrance] of an intersection or of a network of
        scenario.networks (a training run's site, hgrl.learn.jobs)."""
        if site in self.scenario.networks:
            return self.scenario.networks[site].demand_vph
        return self.scenario.demand_vph[site]

    def for_site(self, site: str) -> "Config":
        """The params of a run on `site`: scenario.networks narrowed to the site's own network
        (none for an intersection), so that a run's config (its checkpoint's) holds what it ran
        on and nothing else (an intersection's run keeps the paper layout's bytes)."""
        nets = self.scenario.networks
        return self.with_networks({site: nets[site]} if site in nets else {})

    def with_networks(self, networks: dict[str, "NetworkConfig"]) -> "Config":
        """A copy with these scenario.networks and no network study (a run holds none)."""
        data = {**dict(self), "network_study": NetworkStudyConfig()}
        return _validated({**data, "scenario": {**dict(self.scenario), "networks": networks}})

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

    def replace(self, section: str, **changes: Any) -> "Config":
        """A copy with some keys of one section changed (validated)."""
        return _validated({**dict(self), section: {**dict(getattr(self, section)), **changes}})

    def to_dict(self) -> dict[str, Any]:
        """The params of a run as plain data (a checkpoint's `meta.config`), less `runtime`: where
        the episodes ran changes nothing they compute, so a run trained on Ray resumes locally and
        its checkpoint is the same bytes; less what was added beyond the paper while it is at
        its default (`faults` all off, `graph.hdv_nodes` off, the `hdv` cells, `planner` and
        `hgrl_planner`, no `scenario.networks`, no `network_study`): the checkpoints of the
        paper's setting keep their bytes (a training run's params are narrowed to its site first,
        `for_site`, so an intersection's run holds no network and no study)."""
        d = _plain(self.model_dump())
        d.pop("runtime")
        if self.network_study == NetworkStudyConfig():
            d.pop("network_study")
        if not self.scenario.networks:
            d["scenario"].pop("networks")
        if self.faults == FaultsConfig():
            d.pop("faults")
        if not self.graph.hdv_nodes:
            d["graph"].pop("hdv_nodes")
        if self.hdv == HdvConfig():
            d.pop("hdv")
        if self.planner == PlannerConfig():
            d.pop("planner")
        if self.order_planner == OrderPlannerConfig():
            d.pop("order_planner")
        if self.hgrl_order == HgrlOrderConfig():
            d.pop("hgrl_order")
        if self.hgrl_planner == HgrlPlannerConfig():
            d.pop("hgrl_planner")
        return d


def _checked(rule: Any, value: Any, key: str) -> Any:
    try:
        return rule(value)
    except ValueError as err:
        raise ConfigError(f"{key}: {err}") from None


def check_intersection(name: str, key: str = "intersection") -> str:
    return _checked(_intersection, name, key)


def check_demand(value: float, key: str = "demand") -> float:
    return _checked(_demand, value, key)


def check_penetration(value: float, key: str = "penetration") -> float:
    return _checked(_penetration, value, key)


def check_method_penetration(method: str, penetration: float, key: str = "--penetration") -> None:
    """A method that controls every vehicle runs at full CAV penetration only."""
    _require(
        method not in FULL_PENETRATION_ONLY or penetration == 1.0,
        key,
        f"the {method} method controls every vehicle and needs penetration 1.0, got {penetration}",
    )


def _plain(value: Any) -> Any:
    """Lists for tuples, and a string object of its own for every string value: validation hands
    back one object for every occurrence of a `Literal`'s value, and pickle writes a repeated
    object as a reference, so a checkpoint's bytes would depend on it (they are those of the
    values as read from YAML, one object each)."""
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, tuple | list):
        return [_plain(v) for v in value]
    if isinstance(value, str):
        return value.encode().decode()
    return value


# -- pydantic's errors as ConfigError ----------------------------------------------------------

_TYPES = {
    "float_type": "a number",
    "int_type": "an integer",
    "bool_type": "true or false",
    "string_type": "a string",
    "tuple_type": "a list",
    "list_type": "a list",
    "dict_type": "a mapping",
    "model_type": "a mapping",
}
_BOUNDS = ("greater_than", "greater_than_equal", "less_than", "less_than_equal", "finite_number")


def _field(path: list[str]) -> tuple[type[BaseModel] | None, FieldInfo | None]:
    """The model at `path` below Config and the field that is its last key (None where the path
    leaves the models: an item of a list or a mapping)."""
    model: Any = Config
    info = None
    for name in path:
        if not (isinstance(model, type) and issubclass(model, BaseModel)) or name not in model.model_fields:
            return None, None
        info = model.model_fields[name]
        model = info.annotation
    return (model if isinstance(model, type) and issubclass(model, BaseModel) else None), info


def _range(info: FieldInfo | None, ctx: dict[str, Any]) -> str:
    """A field's bounds as `> 0`, `in (0, 1]`, ..., from its constraints (an item's: its error's)."""
    bounds = {}  # gt, ge, lt, le: the field's constraints (annotated_types.Gt, ...), else its error's
    for m in info.metadata if info is not None else ():
        bounds.update({name: getattr(m, name) for name in ("gt", "ge", "lt", "le") if hasattr(m, name)})
    bounds = bounds or {name: ctx[name] for name in ("gt", "ge", "lt", "le") if name in ctx}
    lo = ("(", bounds["gt"]) if "gt" in bounds else ("[", bounds["ge"]) if "ge" in bounds else None
    hi = (")", bounds["lt"]) if "lt" in bounds else ("]", bounds["le"]) if "le" in bounds else None
    if lo is not None and hi is not None:
        return f"in {lo[0]}{lo[1]:g}, {hi[1]:g}{hi[0]}"
    if lo is not None:
        return f"{'>' if lo[0] == '(' else '>='} {lo[1]:g}"
    if hi is not None:
        return f"{'<' if hi[0] == ')' else '<='} {hi[1]:g}"
    return "a finite number"


def _config_error(err: ValidationError) -> ConfigError:
    """The first error of a validation as a ConfigError naming its dotted key (a list's items
    and a mapping's keys are named by the message's `got`, as they are in params.yaml)."""
    e = err.errors(include_url=False)[0]
    kind, loc, ctx, value = e["type"], list(e["loc"]), e.get("ctx") or {}, e.get("input")
    if loc and loc[-1] == "[key]":
        loc = loc[:-2]
    path = [p for p in loc if isinstance(p, str)]
    if kind == "extra_forbidden" and loc and not isinstance(loc[-1], str):  # a key YAML read as a number
        path.append(str(loc[-1]))
    if kind in _TYPES:
        message = f"must be {_TYPES[kind]}, got {value!r}"
    elif kind == "extra_forbidden":
        model, _ = _field(path[:-1])
        known = sorted(model.model_fields) if model is not None else []
        message = f"unknown key (known: {', '.join(known)})"
    elif kind == "missing":
        message = "missing key"
    elif kind == "literal_error":  # pydantic's "'a', 'b' or 'c'"
        options = ctx["expected"].replace("'", "").replace(" or ", ", ")
        message = f"must be one of {options}, got {value!r}"
    elif kind in _BOUNDS:
        _, info = _field(path) if all(isinstance(p, str) for p in loc) else (None, None)
        why = f" ({info.description})" if info is not None and info.description else ""
        message = f"must be {_range(info, ctx)}{why}, got {value!r}"
    elif kind == "too_short":
        n = ctx["min_length"]
        message = "must not be empty" if n == 1 else f"must list at least {n}, got {value!r}"
    elif kind == "value_error":
        cause = ctx["error"]
        if isinstance(cause, _Invalid):
            path += cause.key.split(".")
        message = str(cause)
    else:
        message = e["msg"]
    return ConfigError(f"{'.'.join(path) or 'params'}: {message}")


def _validated(data: Any) -> Config:
    try:
        return Config.model_validate(data)
    except ValidationError as err:
        raise _config_error(err) from None


# Keys of an earlier params layout a checkpoint may hold: renamed (read under their new name) and
# retired (their meaning is gone; dropped on reading); and the keys that layout lacked, read with
# these values. A policy file trained before the budget became a cap still loads for evaluation;
# its run cannot be resumed (hgrl.learn.train).
RENAMED = {
    "ppo.iterations": "ppo.max_iterations",
    "wang.iterations": "wang.max_iterations",
    "yan.iterations": "yan.max_iterations",
}
RETIRED = (
    "wang.epsilon_fraction",
    "train.plateau_return_tol",
    "train.plateau_return_band",
    "train.plateau_entropy_tol",
)
ADDED = {
    "ppo.lr_final_frac": 0.1,
    "wang.epsilon_updates": 10,
    "train.min_updates": 20,
    "train.plateau_min_entropy_drop": 0.1,
    "train.plateau_min_moved": 0.05,
    "train.plateau_policy_action_tol": 0.02,
}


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
    for new, value in ADDED.items():
        section, key = new.split(".")
        if isinstance(data.get(section), dict):
            data[section].setdefault(key, value)
    return data


def from_dict(data: dict[str, Any]) -> Config:
    """A validated Config from the plain dict of `Config.to_dict` (e.g. read from a checkpoint;
    one of an earlier layout is read with its renamed keys, without its retired ones)."""
    return _validated(_current_layout(data) if isinstance(data, dict) else data)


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
        config = _validated(apply_scale(data))
        config.check_budgets()
    except ConfigError as err:
        raise ConfigError(f"{path}: {err}") from None
    for scale in SCALED:  # every scale's budgets are checked whatever the scale, so a bad one never waits for its day
        if isinstance(data, dict) and data.get("scale", "default") != scale and data.get(scale):
            try:
                _validated(apply_scale({**data, "scale": scale})).check_budgets()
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
