"""Dueling double DQN with uniform experience replay, for the shared policy of the Wang baseline."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch
from torch import nn

from hgrl.baselines.wang import DuelingQNetwork, WangCollector, double_q_target
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob, play


class ReplayBuffer:
    """A ring buffer of (obs, action, reward, next_obs, done) in numpy arrays."""

    def __init__(self, capacity: int, obs_dim: int):
        self.obs = np.zeros((capacity, obs_dim), dtype=np.float32)
        self.next_obs = np.zeros((capacity, obs_dim), dtype=np.float32)
        self.action = np.zeros(capacity, dtype=np.int64)
        self.reward = np.zeros(capacity, dtype=np.float32)
        self.done = np.zeros(capacity, dtype=np.float32)
        self.capacity, self.pos, self.size = capacity, 0, 0

    def add(self, transitions) -> None:
        for obs, action, reward, next_obs, done in transitions:
            i = self.pos
            self.obs[i], self.action[i], self.reward[i], self.next_obs[i], self.done[i] = (
                obs,
                action,
                reward,
                next_obs,
                done,
            )
            self.pos = (i + 1) % self.capacity
            self.size = min(self.size + 1, self.capacity)

    def sample(self, batch: int, generator: torch.Generator) -> tuple[torch.Tensor, ...]:
        idx = torch.randint(self.size, (batch,), generator=generator).numpy()
        return tuple(torch.from_numpy(a[idx]) for a in (self.obs, self.action, self.reward, self.next_obs, self.done))

    def state_dict(self) -> dict:
        arrays = {
            k: torch.from_numpy(getattr(self, k)[: self.size].copy())
            for k in ("obs", "next_obs", "action", "reward", "done")
        }
        return {**arrays, "pos": self.pos, "size": self.size}

    def load_state_dict(self, state: dict) -> None:
        n = state["size"]
        for k in ("obs", "next_obs", "action", "reward", "done"):
            getattr(self, k)[:n] = state[k].numpy()
        self.pos, self.size = state["pos"], n


def run_dqn_episode(
    cfg: Config, net: DuelingQNetwork, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    collector = WangCollector(net, job.epsilon, job.sample_seed)
    row = play(cfg, collector, intersection, penetration, job, scenario_dir)
    return {
        "transitions": collector.transitions,
        "metrics": row,
        "decisions": len(collector.transitions),
        "rewards": collector.rewards,
    }


class DQNLearner:
    """Online and target Q-networks, the replay buffer and the update schedule of one run."""

    def __init__(self, cfg: Config, obs_dim: int, seed: int):
        self.cfg, self.seed = cfg, seed
        w = cfg.wang
        torch.manual_seed(seed)
        self.net = DuelingQNetwork(obs_dim, tuple(w.hidden))
        self.target = DuelingQNetwork(obs_dim, tuple(w.hidden))
        self.target.load_state_dict(self.net.state_dict())
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=w.learning_rate)
        self.replay = ReplayBuffer(w.buffer_size, obs_dim)
        self.updates = 0
        self.iterations = w.iterations

    def epsilon(self, iteration: int) -> float:
        """Linear decay from epsilon_start to epsilon_end over the first epsilon_fraction of the budget."""
        w = self.cfg.wang
        span = max(1.0, w.epsilon_fraction * w.iterations)
        frac = min(1.0, iteration / span)
        return w.epsilon_start + frac * (w.epsilon_end - w.epsilon_start)

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        w = self.cfg.wang
        new = [t for r in results for t in r["transitions"]]
        self.replay.add(new)
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + iteration)
        losses, qs = [], []
        n_updates = len(new) // w.train_every if self.replay.size >= w.learning_starts else 0
        self.net.train()
        for _ in range(n_updates):
            obs, action, reward, next_obs, done = self.replay.sample(w.batch_size, generator)
            target = double_q_target(self.net, self.target, reward, next_obs, done, w.gamma)
            q = self.net(obs).gather(-1, action.unsqueeze(-1)).squeeze(-1)
            loss = nn.functional.smooth_l1_loss(q, target)
            self.optimizer.zero_grad()
            loss.backward()
            nn.utils.clip_grad_norm_(self.net.parameters(), w.max_grad_norm)
            self.optimizer.step()
            self.updates += 1
            if self.updates % w.target_update == 0:
                self.target.load_state_dict(self.net.state_dict())
            losses.append(float(loss.detach()))
            qs.append(float(q.detach().mean()))
        return {
            "losses/td_loss": float(np.mean(losses)) if losses else float("nan"),
            "losses/q_values": float(np.mean(qs)) if qs else float("nan"),
            "charts/epsilon": self.epsilon(iteration),
            "charts/gradient_steps": self.updates,
            "charts/replay_size": self.replay.size,
        }

    def state_dict(self) -> dict:
        return {
            "model": self.net.state_dict(),
            "target": self.target.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "replay": self.replay.state_dict(),
            "updates": self.updates,
        }

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["model"])
        self.target.load_state_dict(state["target"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.replay.load_state_dict(state["replay"])
        self.updates = state["updates"]
