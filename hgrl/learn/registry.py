"""One entry per learned method: its network, learner, training episode, controller,
observation size and environment. Adding a method is adding an entry here (and its name to
`hgrl.methods`)."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Protocol

from torch import nn

from hgrl import conflicts, scenario
from hgrl.baselines.wang import WangController
from hgrl.baselines.wang import obs_dim as wang_obs_dim
from hgrl.baselines.yan import PolicyMLP, YanController, YanEnv
from hgrl.config import Config
from hgrl.env.core import IntersectionEnv
from hgrl.env.features import obs_dim
from hgrl.env.ordering import OrderEnv
from hgrl.episode import Controller
from hgrl.learn.dagger import DaggerLearner, run_dagger_episode
from hgrl.learn.dqn import DQNLearner, float16_if_same_actions, q_network, run_dqn_episode
from hgrl.learn.jobs import EpisodeJob
from hgrl.learn.order import OrderController, order_dims, order_params, run_order_episode
from hgrl.learn.ppo import GraphPolicyController, PPOLearner, run_ppo_episode
from hgrl.learn.reinforce import ReinforceLearner, run_reinforce_episode
from hgrl.learn.yan_ppo import YanActorCritic, YanPPOController, YanPPOLearner, run_yan_ppo_episode
from hgrl.methods import LEARNED, VARIANTS
from hgrl.model import ActorCritic, ModelDims


class Learner(Protocol):
    """The trainable side of a method: its network, update rule, cap and plateau rule. The
    training loop (hgrl.learn.train) ends a run at its plateau or its cap, whatever the learner:
    a new learner (a subclass of PPOLearner, say) gets the stopping logic by these attributes."""

    net: nn.Module
    max_iterations: int  # the cap: a run ends at its plateau or after this many updates
    cap_key: str  # the params key of the cap, e.g. "ppo.max_iterations" (named in errors)
    plateau_kind: str  # which plateau rule judges its log (hgrl.learn.plateau.RULES)
    judged_from: int  # the updates before this one (a warm-up of another kind: imitation) are not judged

    def epsilon(self, iteration: int) -> float:
        """Exploration rate of the update's episodes (0 for the policy-gradient learners),
        non-increasing, at its floor from some update within `train.min_updates` on."""
        ...

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        """One update from the update's episodes; the training-log entries."""
        ...

    def state_dict(self) -> dict[str, Any]: ...

    def load_state_dict(self, state: dict[str, Any]) -> None: ...


# A training episode: (cfg, net, intersection, penetration, job, scenario_dir) -> the learner's
# per-episode result (its samples, "metrics", "decisions", "rewards").
TrainingEpisode = Callable[[Config, nn.Module, str, float, EpisodeJob, Path], dict]


@dataclass(frozen=True)
class Method:
    name: str
    network: Callable[[Config, ModelDims], nn.Module]
    learner: Callable[[Config, ModelDims, int], Learner]  # (cfg, dims, seed)
    episode: TrainingEpisode
    controller: Callable[[nn.Module, Config], Controller]  # (trained net, the evaluation's params)
    obs_dim: Callable[[Config, Path], int]  # (cfg, unsignalized net file)
    env_class: type[IntersectionEnv]
    configure: Callable[[Config], Config] = lambda cfg: cfg  # the params the method trains with
    # (cfg, dims, learner state) -> the weights its policy file ships once the run is complete
    ship: Callable[[Config, ModelDims, dict], dict] = lambda cfg, dims, state: state["model"]


def _graph_obs_dim(cfg: Config, net_file: Path) -> int:
    """The node features: an agent's observation, and the node-type column with HDV nodes."""
    return obs_dim(len(scenario.movements(net_file))) + (1 if cfg.graph.hdv_nodes else 0)


def _wang_obs_dim(cfg: Config, net_file: Path) -> int:
    agent_moves = [m for m in scenario.movements(net_file) if m.turn != "R" or cfg.env.right_turn_agents]
    return wang_obs_dim(len(agent_moves))  # queue, wait and a box occupancy map per agent movement


def _yan_obs_dim(cfg: Config, net_file: Path) -> int:
    names = [m.name for m in scenario.movements(net_file)]
    cmap = conflicts.conflict_map(conflicts.relation(cfg.env.conflict_source, net_file), names)
    return 4 + 4 * max(len(v) for v in cmap.values())  # ego platoon + next platoon per crossing movement


def _variant(name: str) -> Method:
    return Method(
        name=name,
        network=lambda cfg, dims: ActorCritic(name, dims),
        learner=lambda cfg, dims, seed: PPOLearner(cfg, name, dims, seed),
        episode=run_ppo_episode,
        controller=lambda net, cfg: GraphPolicyController(net, cfg.eval.greedy),
        obs_dim=_graph_obs_dim,
        env_class=IntersectionEnv,
    )


def _extension(name: str, configure: Callable[[Config], Config]) -> Method:
    """HGRL trained with the params `configure` gives; its rows and files under `name`."""
    return Method(
        name=name,
        network=lambda cfg, dims: ActorCritic("hgrl", dims),
        learner=lambda cfg, dims, seed: PPOLearner(cfg, "hgrl", dims, seed),
        episode=run_ppo_episode,
        controller=lambda net, cfg: GraphPolicyController(net, cfg.eval.greedy, name=name),
        obs_dim=_graph_obs_dim,
        env_class=IntersectionEnv,
        configure=configure,
    )


METHODS: dict[str, Method] = {
    **{name: _variant(name) for name in VARIANTS},
    # Beyond the paper: HGRL's network and learner under other params (SPEC section 9).
    "hgrl_team": _extension("hgrl_team", lambda cfg: cfg.replace("reward", w_team=cfg.team.w_team)),
    "hgrl_hdv": _extension("hgrl_hdv", lambda cfg: cfg.replace("graph", hdv_nodes=True)),
    # HGRL's network taught by the lookahead planner (hgrl.learn.dagger), then PPO; it drives the
    # ordinary environment in evaluation (its imitation episodes run in the planner's).
    "hgrl_planner": Method(
        name="hgrl_planner",
        network=lambda cfg, dims: ActorCritic("hgrl", dims),
        learner=lambda cfg, dims, seed: DaggerLearner(cfg, dims, seed),
        episode=run_dagger_episode,
        controller=lambda net, cfg: GraphPolicyController(net, cfg.eval.greedy, name="hgrl_planner"),
        obs_dim=_graph_obs_dim,
        env_class=IntersectionEnv,
        configure=lambda cfg: cfg.replace("reward", w_team=cfg.team.w_team) if cfg.hgrl_planner.team_reward else cfg,
    ),
    # HGRL's network choosing each agent's priority level in the resolver's order (hgrl.learn.order).
    "hgrl_order": Method(
        name="hgrl_order",
        network=lambda cfg, dims: ActorCritic("hgrl", order_dims(cfg, dims)),
        learner=lambda cfg, dims, seed: PPOLearner(cfg, "hgrl", order_dims(cfg, dims), seed),
        episode=run_order_episode,
        controller=lambda net, cfg: OrderController(
            net, cfg.eval.greedy, name="hgrl_order", greedy_by=cfg.hgrl_order.greedy_by
        ),
        obs_dim=_graph_obs_dim,
        env_class=OrderEnv,
        configure=order_params,
    ),
    "wang": Method(
        name="wang",
        network=lambda cfg, dims: q_network(cfg, dims.obs_dim),
        learner=lambda cfg, dims, seed: DQNLearner(cfg, dims.obs_dim, seed),
        episode=run_dqn_episode,
        controller=lambda net, cfg: WangController(net),  # greedy in Q by construction
        ship=lambda cfg, dims, state: float16_if_same_actions(q_network(cfg, dims.obs_dim), state),
        obs_dim=_wang_obs_dim,
        env_class=IntersectionEnv,
    ),
    "yan": Method(
        name="yan",
        network=lambda cfg, dims: PolicyMLP(dims.obs_dim, tuple(cfg.yan.hidden), len(cfg.yan.accelerations)),
        learner=lambda cfg, dims, seed: ReinforceLearner(cfg, dims.obs_dim, seed),
        episode=run_reinforce_episode,
        controller=lambda net, cfg: YanController(net),
        obs_dim=_yan_obs_dim,
        env_class=YanEnv,
    ),
    # Beyond the paper: Yan's formulation trained by PPO with a critic (hgrl.learn.yan_ppo).
    "yan_ppo": Method(
        name="yan_ppo",
        network=lambda cfg, dims: YanActorCritic(dims.obs_dim, tuple(cfg.yan.hidden), len(cfg.yan.accelerations)),
        learner=lambda cfg, dims, seed: YanPPOLearner(cfg, dims.obs_dim, seed),
        episode=run_yan_ppo_episode,
        controller=lambda net, cfg: YanPPOController(net),
        obs_dim=_yan_obs_dim,
        env_class=YanEnv,
    ),
}
assert tuple(METHODS) == LEARNED, "hgrl.methods.LEARNED and the registry must list the same methods"


def obs_dim_of(cfg: Config, method: str, intersection: str, scenario_dir: str | Path) -> int:
    """Observation features of a method on an intersection (builds the network if needed)."""
    net = scenario.build_network(cfg, intersection, signalized=False, out_dir=Path(scenario_dir))
    entry = METHODS[method]
    return entry.obs_dim(entry.configure(cfg), net)
