"""Dueling double DQN for the shared policy of the Wang baseline: distributional (C51) with
proportional prioritized replay as the original's RLlib run, or expected-value with uniform
replay (`wang.num_atoms: 1`, `wang.prioritized_replay_alpha: 0`)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import torch
from torch import nn

from hgrl.baselines.wang import DuelingQNetwork, WangCollector, categorical_target, double_q_target
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob, play
from hgrl.learn.split import Split, untimed

PROBE_STATES = 4096  # at most this many of the first update's observations probe whether the policy moved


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

    def sample(self, batch: int, generator: torch.Generator) -> tuple[np.ndarray, tuple[torch.Tensor, ...]]:
        """Uniform: (indices, (obs, action, reward, next_obs, done))."""
        idx = torch.randint(self.size, (batch,), generator=generator).numpy()
        return idx, self._take(idx)

    def _take(self, idx: np.ndarray) -> tuple[torch.Tensor, ...]:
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


class PrioritizedReplay(ReplayBuffer):
    """Proportional prioritized replay (Schaul et al., 2016) as RLlib's: P(i) = p_i^alpha / sum,
    new transitions at the largest priority so far, importance weights (N P(i))^-beta divided
    by their largest possible value; a sum tree over the ring buffer makes sampling O(log N)."""

    def __init__(self, capacity: int, obs_dim: int, alpha: float, beta: float, eps: float):
        super().__init__(capacity, obs_dim)
        self.alpha, self.beta, self.eps = alpha, beta, eps
        self.leaves = 1 << max(0, (capacity - 1).bit_length())
        self.tree = np.zeros(2 * self.leaves, dtype=np.float64)  # tree[1] = total; leaves at [leaves:]
        self.max_priority = 1.0

    def add(self, transitions) -> None:
        start = self.pos
        transitions = list(transitions)
        super().add(transitions)
        idx = (start + np.arange(len(transitions))) % self.capacity
        self._set(idx, np.full(len(idx), self.max_priority**self.alpha))

    def _set(self, idx: np.ndarray, values: np.ndarray) -> None:
        if len(idx) == 0:
            return
        node = idx + self.leaves
        self.tree[node] = values  # a repeated index: its last value, as numpy assigns
        # the ancestors, level by level (every leaf is at the same depth); a repeated node gets the
        # same sum twice, so no np.unique is needed
        node = node // 2
        while node[0] >= 1:
            self.tree[node] = self.tree[2 * node] + self.tree[2 * node + 1]
            if node[0] == 1:
                break
            node //= 2

    def sample(self, batch: int, generator: torch.Generator) -> tuple[np.ndarray, tuple[torch.Tensor, ...]]:
        """Indices drawn in proportion to priority, and the transitions."""
        mass = torch.rand(batch, generator=generator, dtype=torch.float64).numpy() * self.tree[1]
        node = np.ones(batch, dtype=np.int64)
        while node[0] < self.leaves:  # descend: left if the mass fits there, else right with the rest
            left = 2 * node
            go_right = mass >= self.tree[left]
            mass = np.where(go_right, mass - self.tree[left], mass)
            node = np.where(go_right, left + 1, left)
        idx = np.minimum(node - self.leaves, self.size - 1)  # float round-off past the last leaf
        return idx, self._take(idx)

    def weights(self, idx: np.ndarray) -> torch.Tensor:
        """Importance-sampling weights of sampled indices, normalised by the largest possible."""
        p = self.tree[idx + self.leaves] / self.tree[1]
        p_min = self.tree[self.leaves : self.leaves + self.size].min() / self.tree[1]
        w = (self.size * p) ** -self.beta / (self.size * p_min) ** -self.beta
        return torch.from_numpy(w.astype(np.float32))

    def update_priorities(self, idx: np.ndarray, priorities: np.ndarray) -> None:
        p = np.abs(priorities) + self.eps
        self._set(idx, p**self.alpha)
        self.max_priority = max(self.max_priority, float(p.max()))

    def state_dict(self) -> dict:
        return {
            **super().state_dict(),
            "priorities": torch.from_numpy(self.tree[self.leaves : self.leaves + self.size].copy()),
            "max_priority": self.max_priority,
        }

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.tree[:] = 0.0
        self._set(np.arange(self.size), state["priorities"].numpy())
        self.max_priority = state["max_priority"]


def q_network(cfg: Config, obs_dim: int) -> DuelingQNetwork:
    w = cfg.wang
    return DuelingQNetwork(obs_dim, tuple(w.hidden), num_atoms=w.num_atoms, v_min=w.v_min, v_max=w.v_max)


def float16_if_same_actions(net: DuelingQNetwork, state: dict) -> dict:
    """The online network's weights as Wang's policy file ships them: in float16 (half the bytes
    of its 512-wide MLP, which every full run adds to git) when the network rounded to them takes
    the same greedy action as the float32 one on every observation of the replay buffer, else
    the float32 weights unchanged. Evaluation loads either into float32 parameters."""
    weights = state["model"]
    half = {k: v.half() if v.is_floating_point() else v for k, v in weights.items()}
    obs = state["replay"]["obs"]
    if len(obs) == 0:
        return weights
    net.load_state_dict(weights)
    net.eval()
    with torch.no_grad():
        full = net(obs).argmax(-1)
        net.load_state_dict(half)  # copied into the float32 parameters: the float16 values, as evaluation has them
        rounded = net(obs).argmax(-1)
    return half if bool(torch.equal(full, rounded)) else weights


def run_dqn_episode(
    cfg: Config, net: DuelingQNetwork, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    collector = WangCollector(net, job.epsilon, job.sample_seed)
    return episode_result(collector, play(cfg, collector, intersection, penetration, job, scenario_dir))


def episode_result(collector, row: dict) -> dict:
    """A training episode's result for the DQN learner: its collector's transitions (one per
    agent and decision step) and rewards, and its metrics row."""
    return {
        "transitions": collector.transitions,
        "metrics": row,
        "decisions": len(collector.transitions),
        "rewards": collector.rewards,
    }


class DQNLearner:
    """Online and target Q-networks, the replay buffer and the update schedule of one run."""

    cap_key = "wang.max_iterations"
    # hgrl.learn.plateau: the return flat, epsilon at its floor, the TD loss and the greedy actions settled
    plateau_kind = "value"
    judged_from = 0  # every update is judged by the plateau test

    def __init__(self, cfg: Config, obs_dim: int, seed: int):
        self.cfg, self.seed = cfg, seed
        w = cfg.wang
        torch.manual_seed(seed)
        self.net = q_network(cfg, obs_dim)
        self.target = q_network(cfg, obs_dim)
        self.target.load_state_dict(self.net.state_dict())
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=w.learning_rate, fused=True)
        if w.prioritized_replay_alpha > 0:
            a, b, e = w.prioritized_replay_alpha, w.prioritized_replay_beta, w.prioritized_replay_eps
            self.replay: ReplayBuffer = PrioritizedReplay(w.buffer_size, obs_dim, a, b, e)
        else:
            self.replay = ReplayBuffer(w.buffer_size, obs_dim)
        self.updates = 0
        self.max_iterations = w.max_iterations
        self.split: Split | None = None  # `bench train` times the update's sections with one
        # the plateau test's probe of whether the policy moved: the first update's observations
        # and the initial network's greedy actions on them (hgrl.learn.plateau)
        self.probe: torch.Tensor | None = None
        self.probe_start: torch.Tensor | None = None

    def epsilon(self, iteration: int) -> float:
        """Linear decay from epsilon_start to epsilon_end over the first `wang.epsilon_updates`
        updates, whatever the cap: at its floor from update epsilon_updates + 1 on."""
        w = self.cfg.wang
        frac = min(1.0, iteration / w.epsilon_updates)
        return w.epsilon_start + frac * (w.epsilon_end - w.epsilon_start)

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        threads = torch.get_num_threads()
        torch.set_num_threads(self.cfg.wang.torch_threads)  # the rollout workers idle meanwhile
        try:
            return self._update(results, iteration)
        finally:
            torch.set_num_threads(threads)

    def _update(self, results: list[dict], iteration: int) -> dict[str, float]:
        w = self.cfg.wang
        new = [t for r in results for t in r["transitions"]]
        self.replay.add(new)
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + iteration)
        losses, qs = [], []
        n_updates = len(new) // w.train_every if self.replay.size >= w.learning_starts else 0
        probe = torch.from_numpy(np.array([t[0] for t in new], dtype=np.float32)) if new else None
        greedy_before = self._greedy(probe) if new else None
        if self.probe is None and new:  # the network has taken no gradient step yet
            self.probe, self.probe_start = probe[:PROBE_STATES], greedy_before[:PROBE_STATES]
        self.net.train()
        prioritized = isinstance(self.replay, PrioritizedReplay)
        timed = self.split or untimed
        for _ in range(n_updates):
            with timed("replay sample"):
                idx, (obs, action, reward, next_obs, done) = self.replay.sample(w.batch_size, generator)
            with timed("target"):
                if w.num_atoms > 1:
                    target = categorical_target(self.net, self.target, reward, next_obs, done, w.gamma)
                else:
                    target = double_q_target(self.net, self.target, reward, next_obs, done, w.gamma)
            with timed("forward"):
                if w.num_atoms > 1:  # cross-entropy to the projected target distribution
                    logp = torch.log_softmax(self.net.logits(obs), -1)[torch.arange(len(action)), action]
                    per_sample = -(target * logp).sum(-1)
                    q = (logp.exp() * self.net.support).sum(-1)
                else:
                    q = self.net(obs).gather(-1, action.unsqueeze(-1)).squeeze(-1)
                    per_sample = nn.functional.smooth_l1_loss(q, target, reduction="none")
            with timed("replay sample"):
                weight = self.replay.weights(idx) if prioritized else torch.ones_like(per_sample)
                loss = (weight * per_sample).mean()
                if prioritized:  # the sample's loss is its new priority (RLlib's td_error for C51)
                    self.replay.update_priorities(idx, per_sample.detach().numpy().astype(np.float64))
            with timed("backward"):
                self.optimizer.zero_grad()
                loss.backward()
                nn.utils.clip_grad_norm_(self.net.parameters(), w.max_grad_norm)
            with timed("optimizer step"):
                self.optimizer.step()
            self.updates += 1
            if self.updates % w.target_update == 0:
                self.target.load_state_dict(self.net.state_dict())
            losses.append(float(loss.detach()))
            qs.append(float(q.detach().mean()))
        changed = float((self._greedy(probe) != greedy_before).float().mean()) if new else float("nan")
        moved = math.nan
        if self.probe is not None:  # against the initial network, on the same states every update
            moved = float((self._greedy(self.probe) != self.probe_start).float().mean())
        return {
            "losses/td_loss": float(np.mean(losses)) if losses else float("nan"),
            "losses/q_values": float(np.mean(qs)) if qs else float("nan"),
            "losses/greedy_change": changed,
            "losses/greedy_moved": moved,
            "charts/epsilon": self.epsilon(iteration),
            "charts/gradient_steps": self.updates,
            "charts/replay_size": self.replay.size,
        }

    def _greedy(self, obs: torch.Tensor) -> torch.Tensor:
        """The online network's argmax actions on `obs` (the plateau test's probe: an update's
        own observations, before and after its gradient steps)."""
        with torch.no_grad():
            return self.net(obs).argmax(-1)

    def state_dict(self) -> dict:
        return {
            "model": self.net.state_dict(),
            "target": self.target.state_dict(),
            "optimizer": self.optimizer.state_dict(),
            "replay": self.replay.state_dict(),
            "updates": self.updates,
            "probe": self.probe,
            "probe_start": self.probe_start,
        }

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["model"])
        self.target.load_state_dict(state["target"])
        self.optimizer.load_state_dict(state["optimizer"])
        self.replay.load_state_dict(state["replay"])
        self.updates = state["updates"]
        self.probe, self.probe_start = state.get("probe"), state.get("probe_start")
