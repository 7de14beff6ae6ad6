"""Yan (PPO), beyond the paper: Yan's problem as we built it (its observation, its three
accelerations, its global reward, no conflict resolver; `hgrl.baselines.yan`) trained by our PPO
with a critic instead of the original's one policy-gradient step per update. What this machine's
budget can get out of Yan's formulation, beside the original's learner (method `yan`).

- The actor is Yan's policy MLP (its initialisation); the critic an MLP of the same hidden sizes
  on the same observation (orthogonal weights, gain 1).
- The reward of a step is Yan's global reward (arrivals - `yan.collision_weight` x collisions),
  centred by the episode's mean step reward and credited to every agent controlled at that step;
  an agent's trajectory ends when it leaves the box. Centred, a step's reward is 0 on average,
  so an agent gains nothing by staying under control longer (uncentred, each step under control
  would add the arrivals of that step to its return). The original centres by a running mean and
  credits the whole-horizon return; with a critic the trajectory's own steps suffice.
- Discount `yan.gamma` (the original's 50 s horizon), GAE `ppo.gae_lambda`; the clipped update,
  its epochs, minibatches, learning rate, cap and plateau test are PPO's (`ppo.*`, `train.*`).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from hgrl.baselines.yan import PolicyMLP, YanController, YanEnv, global_reward, observation
from hgrl.config import Config
from hgrl.episode import BaseController
from hgrl.learn.jobs import EpisodeJob, play
from hgrl.learn.ppo import PPOLearner, StepRecord, add_advantages


class YanActorCritic(nn.Module):
    """Yan's policy MLP (`forward`: the logits, as `YanController` reads them) and a critic."""

    def __init__(self, obs_dim: int, hidden: tuple[int, ...], n_actions: int):
        super().__init__()
        self.actor = PolicyMLP(obs_dim, hidden, n_actions)
        self.critic = PolicyMLP(obs_dim, hidden, 1)
        nn.init.orthogonal_(self.critic.net[-1].weight, gain=1.0)  # a value head: not the policy's small last gain

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.actor(obs)

    def evaluate(self, obs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, None]:
        """(logits, values, None): the form `ppo_update` steps along."""
        return self.actor(obs), self.critic(obs).squeeze(-1), None


def _batch_of(observations: list[np.ndarray]) -> torch.Tensor:
    return torch.from_numpy(np.concatenate(observations))


class YanPPOCollector(BaseController):
    """Samples the actor for every agent and records each step for PPO: the agents'
    observations (a `StepRecord`'s `graph`), actions, log-probabilities, values, and the step's
    global reward for each of them."""

    name = "yan_ppo"
    env_class = YanEnv

    def __init__(self, net: YanActorCritic, seed: int):
        self.net = net
        self.generator = torch.Generator().manual_seed(seed)
        self.steps: list[StepRecord] = []
        self.step_rewards: list[float] = []
        self.bootstrap: dict[str, float] = {}  # agents cut by the episode's end -> V(final obs)
        self._pending: StepRecord | None = None

    def act(self, env: YanEnv) -> dict[str, int]:
        agents = list(env.agents)
        obs = np.stack([observation(env, env.snapshot, a) for a in agents])
        with torch.no_grad():
            logits, values, _ = self.net.evaluate(torch.from_numpy(obs))
            dist = torch.distributions.Categorical(logits=logits)
            actions = torch.multinomial(dist.probs, 1, generator=self.generator).squeeze(-1)
            logp = dist.log_prob(actions)
        self._pending = StepRecord(
            obs, agents, actions.numpy(), logp.numpy(), values.numpy(), greedy=logits.argmax(-1).numpy()
        )
        return {a: int(actions[i]) for i, a in enumerate(agents)}

    def observe(self, env: YanEnv, result) -> None:
        _, _, terminated, truncated, _ = result
        rec = self._pending
        r = global_reward(env, env.step_arrivals, env.step_collisions)
        self.step_rewards.append(r)
        rec.rewards = np.full(len(rec.agents), r)
        rec.terminated = np.array([bool(terminated[a]) for a in rec.agents])
        self.steps.append(rec)
        cut = [a for a in rec.agents if truncated[a] and a in env.snapshot.vehicles]
        if cut:
            obs = np.stack([observation(env, env.snapshot, a) for a in cut])
            with torch.no_grad():
                values = self.net.evaluate(torch.from_numpy(obs))[1]
            self.bootstrap.update(zip(cut, values.tolist(), strict=True))
        self._pending = None


def run_yan_ppo_episode(
    cfg: Config, net: YanActorCritic, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One sampled episode with per-agent advantages of the centred global reward."""
    collector = YanPPOCollector(net, job.sample_seed)
    row = play(cfg, collector, intersection, penetration, job, scenario_dir)
    mean = float(np.mean(collector.step_rewards)) if collector.step_rewards else 0.0
    for rec in collector.steps:
        rec.rewards = rec.rewards - mean
    returns = add_advantages(collector.steps, collector.bootstrap, cfg.yan.gamma, cfg.ppo.gae_lambda)
    return {
        "steps": collector.steps,
        "agent_returns": returns,
        "metrics": row,
        "decisions": sum(len(s.agents) for s in collector.steps),
        "rewards": collector.step_rewards,
    }


class YanPPOLearner(PPOLearner):
    """PPO's optimizer, schedule, cap and update on Yan's actor-critic (no graph, no compile)."""

    batch_of = staticmethod(_batch_of)

    def __init__(self, cfg: Config, obs_dim: int, seed: int):
        self.cfg, self.seed = cfg, seed
        torch.manual_seed(seed)
        y = cfg.yan
        self.net = YanActorCritic(obs_dim, tuple(y.hidden), len(y.accelerations))
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=cfg.ppo.learning_rate, eps=1e-5, fused=True)
        self.max_iterations = cfg.ppo.max_iterations
        self.forward = self.net.evaluate
        self.split = None

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        """PPO's update; without HGRL's reward terms, which Yan's global reward does not have."""
        return {k: v for k, v in super().update(results, iteration).items() if not k.startswith("reward/")}


class YanPPOController(YanController):
    """The trained actor acting greedily; its rows are `yan_ppo`'s."""

    name = "yan_ppo"
