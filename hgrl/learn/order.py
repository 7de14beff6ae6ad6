"""HGRL (order), beyond the paper: HGRL's network whose head gives each agent a priority level
(`hgrl_order.levels` logits in place of Stop/Go), trained by PPO; the resolver admits the agents'
Go requests in the order of their levels (`hgrl.env.ordering.OrderEnv`).

The distribution over orders is a categorical level per agent, sampled independently: a
discretised score, so that PPO's per-agent likelihood ratio, its entropy and the plateau rule
are the Stop/Go policy's, and one agent's level is its own action credited with its own reward.
Trained with the team reward (`hgrl_order.team_reward`, reward.w_team = team.w_team): under the
paper's reward alone an agent gains by going first whoever waits, so every agent would learn the
highest level and the order would be the resolver's own.
"""

from __future__ import annotations

import dataclasses
import functools

import torch

from hgrl.config import Config
from hgrl.env.ordering import OrderEnv
from hgrl.learn.ppo import GraphPolicyController, RolloutCollector, run_ppo_episode
from hgrl.model import ModelDims


def order_dims(cfg: Config, dims: ModelDims) -> ModelDims:
    """HGRL's dimensions with one output per priority level."""
    return dataclasses.replace(dims, actions=cfg.hgrl_order.levels)


def order_params(cfg: Config) -> Config:
    """The params HGRL (order) trains with."""
    return cfg.replace("reward", w_team=cfg.team.w_team) if cfg.hgrl_order.team_reward else cfg


class OrderCollector(RolloutCollector):
    """PPO's rollout collector in the environment of priority levels."""

    env_class = OrderEnv


class OrderController(GraphPolicyController):
    """The trained network giving each agent its priority: greedy, by `hgrl_order.greedy_by`,
    the agent's expected level under the policy (`score`: a real number, so two agents tie only
    where the policy cannot tell them apart) or its most probable level (`level`); else a level
    sampled from the policy."""

    env_class = OrderEnv

    def __init__(self, *args, greedy_by: str = "score", **kwargs):
        super().__init__(*args, **kwargs)
        self.greedy_by = greedy_by

    def act(self, env: OrderEnv) -> dict[str, float]:
        actions = super().act(env)
        probs = self.last.pop("probs")
        self.last["go_prob"] = None  # every agent asks Go: its priority is the action
        if not (self.greedy and self.greedy_by == "score"):
            return actions
        score = probs @ torch.arange(probs.shape[1], dtype=probs.dtype)
        return dict(zip(env.agents, score.tolist(), strict=True))


run_order_episode = functools.partial(run_ppo_episode, collector_class=OrderCollector)
