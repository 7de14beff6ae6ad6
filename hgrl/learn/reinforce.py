"""The Yan baseline's learner, as the original trains it: policy gradient (their `PG`: PPO with
one gradient step, no critic, no KL or entropy term) on the whole-horizon return of the centred,
normalised global reward, credited to every controlled vehicle present at each step."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import torch

from hgrl.baselines.yan import PolicyMLP, YanCollector, discounted_returns
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob, play


class RunningStats:
    """Streaming mean and variance (the original's ut.py `RunningStats`, after J. D. Cook)."""

    def __init__(self, n: int = 0, mean: float = 0.0, nstd: float = 0.0):
        self.n, self.mean, self._nstd = n, mean, nstd

    def update(self, x: float) -> None:
        self.n += 1
        if self.n == 1:
            self.mean = x
        else:
            old = self.mean
            self.mean = old + (x - old) / self.n
            self._nstd += (x - old) * (x - self.mean)

    @property
    def std(self) -> float:
        var = self._nstd / (self.n - 1) if self.n > 1 else self.mean**2
        return math.sqrt(var)

    def state(self) -> list[float]:
        return [self.n, self.mean, self._nstd]


def run_reinforce_episode(
    cfg: Config, net: PolicyMLP, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One sampled episode: the observations and actions of every step's agents, the raw global
    reward of each step and how many agents acted in it."""
    collector = YanCollector(net, job.sample_seed)
    row = play(cfg, collector, intersection, penetration, job, scenario_dir)
    steps = collector.steps
    return {
        "obs": np.concatenate([o for o, _, _ in steps]) if steps else np.zeros((0, 1), np.float32),
        "actions": np.concatenate([a for _, a, _ in steps]) if steps else np.zeros(0, np.int64),
        "step_rewards": np.array([r for _, _, r in steps], dtype=np.float64),
        "step_agents": np.array([len(a) for _, a, _ in steps], dtype=np.int64),
        "metrics": row,
        "decisions": int(sum(len(a) for _, a, _ in steps)),
        "rewards": collector.rewards,
    }


class ReinforceLearner:
    """The policy, RMSprop, and the reward normaliser of the original's NormEnv (centre by the
    running mean reward, divide by the running std of the discounted running return). The
    normaliser runs here over the update's episodes in job order, not in each worker, so a run
    does not depend on which worker played which episode."""

    cap_key = "yan.max_iterations"
    plateau_kind = "policy"  # hgrl.learn.plateau: return not rising, entropy dropped, greedy actions settled
    judged_from = 0  # every update is judged by the plateau test

    def __init__(self, cfg: Config, obs_dim: int, seed: int):
        self.cfg, self.seed = cfg, seed
        torch.manual_seed(seed)
        y = cfg.yan
        self.net = PolicyMLP(obs_dim, tuple(y.hidden), len(y.accelerations))
        self.optimizer = torch.optim.RMSprop(self.net.parameters(), lr=y.learning_rate)
        self.max_iterations = y.max_iterations
        self.reward_stats = RunningStats()
        self.return_stats = RunningStats()
        self.running_return = 0.0

    def epsilon(self, iteration: int) -> float:
        return 0.0

    def normalise(self, reward: float) -> float:
        """NormEnv.norm_reward with center_reward and norm_reward on (env.py)."""
        self.reward_stats.update(reward)
        centred = reward - self.reward_stats.mean
        self.running_return = self.running_return * self.cfg.yan.gamma + centred
        self.return_stats.update(self.running_return)
        return centred / (self.return_stats.std + 1e-8)

    def credited_returns(self, results: list[dict]) -> np.ndarray:
        """Per decision (step-major, agents in step order): the discounted return, from its step
        to the end of its episode, of the normalised global reward; episodes in job order."""
        returns = [np.zeros(0)]
        for r in results:
            normalised = np.array([self.normalise(float(x)) for x in r["step_rewards"]])
            returns.append(np.repeat(discounted_returns(normalised, self.cfg.yan.gamma), r["step_agents"]))
        return np.concatenate(returns)

    def _batch(self, results: list[dict]) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Observations, actions and credited returns of an update's decisions (the normaliser
        advances over its episodes)."""
        credited = self.credited_returns(results)
        obs = torch.from_numpy(np.concatenate([r["obs"] for r in results if r["decisions"]]))
        actions = torch.from_numpy(np.concatenate([r["actions"] for r in results]))
        return obs, actions, torch.as_tensor(credited, dtype=torch.float32)

    def _loss(self, obs, actions, ret) -> tuple[torch.Tensor, torch.Tensor]:
        """The original's PG loss (log-probability x return, no baseline) and the entropy."""
        dist = torch.distributions.Categorical(logits=self.net(obs))
        entropy = dist.entropy().mean()
        return -(dist.log_prob(actions) * ret).mean() - self.cfg.yan.ent_coef * entropy, entropy

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        y = self.cfg.yan
        if not any(r["decisions"] for r in results):  # no agent acted: nothing to learn from
            self.credited_returns(results)
            nan = float("nan")
            return {"losses/policy_loss": nan, "losses/entropy": nan, "charts/mean_return": nan}
        obs, actions, ret = self._batch(results)
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + iteration)
        perm = torch.randperm(len(actions), generator=generator)
        losses, entropies = [], []
        self.net.train()
        with torch.no_grad():  # the rollout's greedy actions (the policy before this update)
            greedy = self.net(obs).argmax(-1)
        for mb in torch.chunk(perm, y.minibatches):
            loss, entropy = self._loss(obs[mb], actions[mb], ret[mb])
            self.optimizer.zero_grad()
            loss.backward()
            self.optimizer.step()
            losses.append(float(loss.detach()))
            entropies.append(float(entropy.detach()))
        with torch.no_grad():
            changed = float((self.net(obs).argmax(-1) != greedy).float().mean())
        return {
            "losses/policy_loss": float(np.mean(losses)),
            "losses/entropy": float(np.mean(entropies)),
            "losses/greedy_change": changed,  # the plateau test's: the share of greedy actions the update changed
            "charts/mean_return": float(ret.mean()),
            "charts/reward_mean": self.reward_stats.mean,
            "charts/return_std": self.return_stats.std,
        }

    def gradient(self, results: list[dict]) -> np.ndarray:
        """The gradient an update on `results` would step along (the whole batch, flattened),
        from a copy of the normaliser: the learner itself is left as it was (`bench pg-noise`)."""
        saved = [
            RunningStats(*self.reward_stats.state()),
            RunningStats(*self.return_stats.state()),
            self.running_return,
        ]
        try:
            obs, actions, ret = self._batch(results)
            self.net.zero_grad()
            self._loss(obs, actions, ret)[0].backward()
            return torch.cat([p.grad.flatten() for p in self.net.parameters()]).numpy().copy()
        finally:
            self.reward_stats, self.return_stats, self.running_return = saved
            self.net.zero_grad()

    def state_dict(self) -> dict:
        return {
            "model": self.net.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "normaliser": [*self.reward_stats.state(), *self.return_stats.state(), self.running_return],
        }

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
        n = state["normaliser"]
        self.reward_stats = RunningStats(int(n[0]), n[1], n[2])
        self.return_stats = RunningStats(int(n[3]), n[4], n[5])
        self.running_return = n[6]
