"""Wang et al. (IJRR 2025): Stop/Go robot vehicles with a shared dueling double DQN.

Kept from the original (Wang, Li, Zhu, Pan, "Learning to control and coordinate mixed
traffic through robot vehicles at complex and unsignalized intersections"; their public
code, `DQN_run.py` / `Env.py`):
- robot vehicles (our CAVs) within 30 m of the stop line on straight and left movements are
  the agents; actions Stop/Go; an agent's trajectory ends when it enters the box;
- observation: per-movement queue lengths normalised by the largest, per-movement average
  waits clipped at 200 s and divided by 200, and the box occupancy of every movement that
  conflicts with the ego's; each block rotated so that the ego's movement comes first;
- reward: + the normalised wait of the ego's movement for Go, - for Stop, -1 when the
  conflict check overrides the action;
- the conflict check before execution: a Go becomes a (comfortable) stop while a
  conflicting movement occupies the box;
- one shared Q-network, MLP [512, 512, 512] with dueling heads, double-Q targets,
  experience replay of 50 000 transitions, Adam 5e-4, gamma 0.99, target sync every 500
  updates, epsilon-greedy from 1.0 to 0.02 (RLlib's defaults their script runs with).

Changed, and why:
- their RLlib run is distributional (51 atoms) with prioritized replay; we use expected-value
  dueling double DQN with uniform replay: simpler, and the issue asks for DQN with double Q
  and dueling heads;
- the resolver is ours (the same box check, plus the longest-wait rule when several
  conflicting agents choose Go in one step), so every controller is held to one execution
  check; overrides are counted the same way;
- their map is a real-world network with several junctions; here it is our Intersection I
  or II, and the budget is sized for a two-core machine (`wang` in params.yaml).
"""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, Snapshot
from hgrl.episode import BaseController

WAIT_CLIP_S = 200.0


def rotated(names: list[str], ego: str) -> list[str]:
    """The movement list, rotated so that the ego's movement comes first."""
    i = names.index(ego)
    return names[i:] + names[:i]


def observation(env: IntersectionEnv, snap: Snapshot, agent: str) -> np.ndarray:
    """[queue / max queue] + [min(wait, 200) / 200] + [box occupied by a conflicting movement],
    each over the movements in rotated order (3 x n_movements values)."""
    ego = snap.vehicles[agent].movement
    order = rotated([m.name for m in env.moves], ego)
    lanes = [env.move_by_name[m].lane_id for m in order]
    queue = np.array([snap.queue_veh[lane] for lane in lanes], dtype=np.float32)
    top = queue.max()
    queue = queue / top if top > 0 else queue
    wait = np.array([min(snap.queue_wait_s[lane], WAIT_CLIP_S) / WAIT_CLIP_S for lane in lanes], dtype=np.float32)
    in_box = {v.movement for v in snap.vehicles.values() if v.in_box}
    foes = env.conflicts[ego]
    occupied = np.array([1.0 if m in in_box and m in foes else 0.0 for m in order], dtype=np.float32)
    return np.concatenate([queue, wait, occupied])


def reward(env: IntersectionEnv, before: Snapshot, agent: str, executed: int, overridden: bool) -> float:
    ego = before.vehicles[agent].movement
    w = min(env.movement_wait_s(ego, before), WAIT_CLIP_S) / WAIT_CLIP_S
    return (w if executed == GO else -w) - (1.0 if overridden else 0.0)


class DuelingQNetwork(nn.Module):
    """Q(s, a) = V(s) + A(s, a) - mean_a A(s, a) over an MLP trunk."""

    def __init__(self, obs_dim: int, hidden: tuple[int, ...] = (512, 512, 512), n_actions: int = 2):
        super().__init__()
        layers, last = [], obs_dim
        for h in hidden:
            layers += [nn.Linear(last, h), nn.ReLU()]
            last = h
        self.trunk = nn.Sequential(*layers)
        self.value = nn.Linear(last, 1)
        self.advantage = nn.Linear(last, n_actions)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        h = self.trunk(obs)
        a = self.advantage(h)
        return self.value(h) + a - a.mean(-1, keepdim=True)


def double_q_target(
    online: nn.Module,
    target: nn.Module,
    reward: torch.Tensor,
    next_obs: torch.Tensor,
    done: torch.Tensor,
    gamma: float,
) -> torch.Tensor:
    """r + gamma (1 - done) Q_target(s', argmax_a Q_online(s', a))."""
    with torch.no_grad():
        best = online(next_obs).argmax(-1, keepdim=True)
        q_next = target(next_obs).gather(-1, best).squeeze(-1)
        return reward + gamma * (1.0 - done) * q_next


class WangCollector(BaseController):
    """Epsilon-greedy controller that records one transition per agent and step."""

    name = "wang"

    def __init__(self, net: DuelingQNetwork, epsilon: float, seed: int):
        self.net = net
        self.epsilon = epsilon
        self.rng = np.random.default_rng(seed)
        self.transitions: list[tuple[np.ndarray, int, float, np.ndarray, float]] = []
        self._pending: dict[str, tuple[np.ndarray, int]] = {}
        self._before: Snapshot | None = None
        self.rewards: list[float] = []

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        snap = env.snapshot
        agents = list(env.agents)
        obs = np.stack([observation(env, snap, a) for a in agents])
        with torch.no_grad():
            greedy = self.net(torch.from_numpy(obs)).argmax(-1).numpy()
        explore = self.rng.random(len(agents)) < self.epsilon
        random_actions = self.rng.integers(0, 2, len(agents))
        actions = np.where(explore, random_actions, greedy)
        self._pending = {a: (obs[i], int(actions[i])) for i, a in enumerate(agents)}
        self._before = snap
        return {a: int(actions[i]) for i, a in enumerate(agents)}

    def observe(self, env: IntersectionEnv, result) -> None:
        _, _, terminated, truncated, infos = result
        snap = env.snapshot
        for a, (obs, action) in self._pending.items():
            r = reward(env, self._before, a, infos[a]["executed"], infos[a]["override"] is not None)
            self.rewards.append(r)
            if a in snap.vehicles:
                next_obs = observation(env, snap, a)
            else:  # the agent has left the junction's neighbourhood: terminal anyway
                next_obs = np.zeros_like(obs)
            self.transitions.append((obs, action, r, next_obs, 1.0 if terminated[a] else 0.0))
        self._pending = {}


class WangController(BaseController):
    """The trained Q-network acting greedily."""

    name = "wang"

    def __init__(self, net: DuelingQNetwork):
        self.net = net.eval()

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        agents = list(env.agents)
        obs = np.stack([observation(env, env.snapshot, a) for a in agents])
        with torch.no_grad():
            actions = self.net(torch.from_numpy(obs)).argmax(-1).tolist()
        return dict(zip(agents, actions, strict=True))
