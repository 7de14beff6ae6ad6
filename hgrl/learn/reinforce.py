"""REINFORCE with a batch-mean baseline for the shared policy of the Yan baseline."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from hgrl.baselines.yan import PolicyMLP, YanCollector, discounted_returns
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob, play


def run_reinforce_episode(
    cfg: Config, net: PolicyMLP, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    collector = YanCollector(net, job.sample_seed)
    row = play(cfg, collector, intersection, penetration, job, scenario_dir)
    obs, actions, returns = [], [], []
    for steps in collector.trajectories.values():
        rewards = np.array([r for _, _, r in steps])
        returns.append(discounted_returns(rewards, cfg.yan.gamma))
        obs += [o for o, _, _ in steps]
        actions += [a for _, a, _ in steps]
    return {
        "obs": np.stack(obs) if obs else np.zeros((0, 1), np.float32),
        "actions": np.array(actions, dtype=np.int64),
        "returns": np.concatenate(returns) if returns else np.zeros(0),
        "metrics": row,
        "decisions": len(actions),
        "rewards": collector.rewards,
    }


class ReinforceLearner:
    def __init__(self, cfg: Config, obs_dim: int, seed: int):
        self.cfg, self.seed = cfg, seed
        torch.manual_seed(seed)
        y = cfg.yan
        self.net = PolicyMLP(obs_dim, tuple(y.hidden), len(y.accelerations))
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=y.learning_rate)
        self.iterations = y.iterations

    def epsilon(self, iteration: int) -> float:
        return 0.0

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        y = self.cfg.yan
        if not any(r["decisions"] for r in results):  # no agent acted: nothing to learn from
            nan = float("nan")
            return {"losses/policy_loss": nan, "losses/entropy": nan, "charts/mean_return": nan}
        obs = torch.from_numpy(np.concatenate([r["obs"] for r in results if r["decisions"]]))
        actions = torch.from_numpy(np.concatenate([r["actions"] for r in results]))
        returns = torch.as_tensor(np.concatenate([r["returns"] for r in results]), dtype=torch.float32)
        adv = (returns - returns.mean()) / (returns.std() + 1e-8)  # batch-mean baseline
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + iteration)
        perm = torch.randperm(len(actions), generator=generator)
        losses, entropies = [], []
        self.net.train()
        for mb in torch.chunk(perm, y.minibatches):
            dist = torch.distributions.Categorical(logits=self.net(obs[mb]))
            entropy = dist.entropy().mean()
            loss = -(dist.log_prob(actions[mb]) * adv[mb]).mean() - y.ent_coef * entropy
            self.optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(self.net.parameters(), 0.5)
            self.optimizer.step()
            losses.append(float(loss.detach()))
            entropies.append(float(entropy.detach()))
        return {
            "losses/policy_loss": float(np.mean(losses)),
            "losses/entropy": float(np.mean(entropies)),
            "charts/mean_return": float(returns.mean()),
        }

    def state_dict(self) -> dict:
        return {"model": self.net.state_dict(), "optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])
