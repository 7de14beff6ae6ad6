"""Wang et al. (IJRR 2025): Stop/Go robot vehicles with a shared dueling double DQN.

Kept from the original (Wang, Li, Zhu, Pan, "Learning to control and coordinate mixed
traffic through robot vehicles at complex and unsignalized intersections"; their public
code, `DQN_run.py` / `Env.py`):
- robot vehicles (our CAVs) within 30 m of the stop line on straight and left movements are
  the agents; actions Stop/Go; an agent's trajectory ends when it enters the box;
- observation (`Env.py`, `step`/`_update_obs`): over the straight and left movements, rotated
  so that the ego's comes first, the number of robot vehicles within 100 m of the line
  (`control_zone_length`) over the largest such queue (+1e-5), their mean cumulative wait
  clipped at 200 s and divided by 200 (`max_wait_time`, `norm_value`), and each movement's
  occupancy map of the box, 10 cells along its internal lane (`inner_lane_occmap`): 12
  values per movement (96 on a four-leg junction, their `n_obs`);
- reward (`reward_compute`, its `wait_only` mode): + the ego movement's normalised
  robot-vehicle wait for Go, - for Stop, -1 more when the conflict check overrides the action;
- the conflict check before execution: a Go becomes a (comfortable) stop while a
  conflicting movement occupies the box;
- one shared Q-network, MLP [512, 512, 512] with dueling heads, double-Q targets, as their
  `DQN_run.py` configures RLlib's DQN: distributional over 51 atoms on [-10, 10] (RLlib's
  support defaults) and prioritized replay (alpha 0.5, RLlib's beta 0.4, capacity 50 000),
  Adam 5e-4, gamma 0.99, target sync every 500 updates, epsilon-greedy from 1.0 to 0.02
  (`wang` in params.yaml; `num_atoms: 1` and `prioritized_replay_alpha: 0` give the
  expected-value DQN with uniform replay).

Changed, and why:
- RLlib trains on batches of 32 with its own replay ratio; we take one gradient step of 64
  per 32 new transitions (`batch_size`, `train_every`), sized for the budget here;
- the resolver is ours (the same box check, plus the longest-wait rule when several
  conflicting agents choose Go in one step), so every controller is held to one execution
  check; overrides are counted the same way;
- their map is a real-world network with several junctions; here it is our Intersection I
  or II, and the budget is sized for a two-core machine (`wang` in params.yaml);
- the cumulative wait is SUMO's accumulated waiting time (its 100 s memory), where theirs
  counts the steps a vehicle has waited since it appeared; a left turn's path through the box
  can span two internal lanes, and its map cell is its position along the current one.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import torch
from torch import nn

from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, Snapshot
from hgrl.episode import BaseController

WAIT_CLIP_S = 200.0  # the original's max_wait_time
CONTROL_ZONE_M = 100.0  # the original's control_zone_length: the robot vehicles a movement's queue counts
BOX_CELLS = 10  # cells of each movement's occupancy map in the box
EPSILON = 1e-5  # the original's, guarding the queue normalisation


def rotated(names: list[str], ego: str) -> list[str]:
    """The movement list, rotated so that the ego's movement comes first."""
    i = names.index(ego)
    return names[i:] + names[:i]


def keywords(env: IntersectionEnv, ego: str) -> list[str]:
    """The movements the observation covers, the ego's first: the agents' movements (the
    original's straight and left keywords of every approach), in the junction's order rotated."""
    return [m for m in rotated([m.name for m in env.moves], ego) if m in env.agent_movements]


@dataclass(frozen=True)
class MovementView:
    """What the original observes of each movement at one snapshot, before the ego's rotation:
    its robot vehicles (CAVs) within 100 m of the stop line, their normalised mean accumulated
    wait, and its occupancy map of the box. Computed once per snapshot for all its agents."""

    queue: dict[str, int]
    wait: dict[str, float]  # min(mean accumulated wait, 200 s) / 200
    cells: dict[str, np.ndarray]  # (BOX_CELLS,) 1 where a vehicle of the movement is


def movement_view(env: IntersectionEnv, snap: Snapshot) -> MovementView:
    waits: dict[str, list[float]] = {}
    cells = {m: np.zeros(BOX_CELLS, dtype=np.float32) for m in env.agent_movements}
    for st in snap.vehicles.values():
        if st.is_cav and st.inbound and st.dist_m <= CONTROL_ZONE_M:
            waits.setdefault(st.movement, []).append(st.accumulated_waiting_s)
        elif st.in_box and st.movement in cells:
            cells[st.movement][min(int(BOX_CELLS * st.box_progress), BOX_CELLS - 1)] = 1.0
    return MovementView(
        queue={m: len(w) for m, w in waits.items()},
        wait={m: min(max(sum(w) / len(w), 0.0), WAIT_CLIP_S) / WAIT_CLIP_S for m, w in waits.items()},
        cells=cells,
    )


def observation(env: IntersectionEnv, snap: Snapshot, agent: str, view: MovementView | None = None) -> np.ndarray:
    """The original's observation over the movements of `keywords` (K of them): the length of
    each movement's robot-vehicle queue over the longest, their mean accumulated wait clipped at
    200 s and divided by 200, and each movement's occupancy map of the box (10 cells along its
    internal lane: 1 where a vehicle of that movement is); 12 K values. `view`: the snapshot's
    `movement_view`, when several agents of one step are observed."""
    view = movement_view(env, snap) if view is None else view
    order = keywords(env, snap.vehicles[agent].movement)
    length = np.array([view.queue.get(m, 0) for m in order], dtype=np.float32)
    length = length / (length.max() + EPSILON)
    wait = np.array([view.wait.get(m, 0.0) for m in order], dtype=np.float32)
    return np.concatenate([length, wait, *(view.cells[m] for m in order)])


def observations(env: IntersectionEnv, snap: Snapshot, agents: list[str]) -> np.ndarray:
    """(len(agents), 12 K): every agent's observation of one snapshot."""
    view = movement_view(env, snap)
    return np.stack([observation(env, snap, a, view) for a in agents])


def obs_dim(n_keywords: int) -> int:
    return (2 + BOX_CELLS) * n_keywords


def reward(
    env: IntersectionEnv,
    before: Snapshot,
    agent: str,
    executed: int,
    overridden: bool,
    view: MovementView | None = None,
) -> float:
    """The original's `reward_compute` (its `wait_only` mode): + the ego movement's normalised
    robot-vehicle wait for Go, - for Stop, and -1 more when the conflict check overrode it."""
    view = movement_view(env, before) if view is None else view
    w = view.wait.get(before.vehicles[agent].movement, 0.0)
    return (w if executed == GO else -w) - (1.0 if overridden else 0.0)


class DuelingQNetwork(nn.Module):
    """Dueling heads over an MLP trunk. With one atom, Q(s, a) = V(s) + A(s, a) - mean_a A(s, a);
    with `num_atoms` > 1 (C51) the same combination per atom gives the logits of each action's
    return distribution over the fixed support [v_min, v_max] (as RLlib's distributional dueling
    head), and Q is its mean."""

    def __init__(
        self,
        obs_dim: int,
        hidden: tuple[int, ...] = (512, 512, 512),
        n_actions: int = 2,
        num_atoms: int = 1,
        v_min: float = -10.0,
        v_max: float = 10.0,
    ):
        super().__init__()
        layers, last = [], obs_dim
        for h in hidden:
            layers += [nn.Linear(last, h), nn.ReLU()]
            last = h
        self.trunk = nn.Sequential(*layers)
        self.n_actions, self.num_atoms = n_actions, num_atoms
        self.value = nn.Linear(last, num_atoms)
        self.advantage = nn.Linear(last, n_actions * num_atoms)
        self.register_buffer("support", torch.linspace(v_min, v_max, num_atoms), persistent=False)

    def logits(self, obs: torch.Tensor) -> torch.Tensor:
        """(B, actions, atoms): per atom V + A - mean_a A."""
        h = self.trunk(obs)
        a = self.advantage(h).view(-1, self.n_actions, self.num_atoms)
        return self.value(h).unsqueeze(1) + a - a.mean(1, keepdim=True)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        """Q values (B, actions)."""
        logits = self.logits(obs)
        if self.num_atoms == 1:
            return logits.squeeze(-1)
        return (torch.softmax(logits, -1) * self.support).sum(-1)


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


def categorical_target(
    online: DuelingQNetwork,
    target: DuelingQNetwork,
    reward: torch.Tensor,
    next_obs: torch.Tensor,
    done: torch.Tensor,
    gamma: float,
) -> torch.Tensor:
    """The C51 target (B, atoms): the target network's return distribution of the online
    network's greedy next action (double Q), shifted by r + gamma (1 - done) z and projected
    back onto the support (Bellemare et al., 2017)."""
    with torch.no_grad():
        best = online(next_obs).argmax(-1)
        p = torch.softmax(target.logits(next_obs), -1)[torch.arange(len(best)), best]  # (B, atoms)
        return project(p, reward, done, gamma, target.support)


def project(p: torch.Tensor, reward: torch.Tensor, done: torch.Tensor, gamma: float, z: torch.Tensor) -> torch.Tensor:
    """The distribution p (B, atoms) over support z moved to r + gamma (1 - done) z, clipped to
    [z_0, z_-1], and each shifted atom's mass split between its two neighbouring atoms."""
    v_min, v_max, n = float(z[0]), float(z[-1]), z.numel()
    tz = (reward[:, None] + gamma * (1.0 - done[:, None]) * z[None, :]).clamp(v_min, v_max)
    b = (tz - v_min) / ((v_max - v_min) / (n - 1))
    lo, hi = b.floor().long(), b.ceil().long()
    same = (lo == hi).to(p.dtype)  # b on an atom: all its mass there
    m = torch.zeros_like(p)
    m.scatter_add_(1, lo, p * (hi.to(p.dtype) - b + same))
    m.scatter_add_(1, hi, p * (b - lo.to(p.dtype)))
    return m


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
        snap = env.snapshot  # the truth, for the reward
        agents = list(env.agents)
        obs = observations(env, env.policy_snapshot(agents), agents)  # what the policy sees (faults)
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
        seen = env.policy_snapshot(list(self._pending))
        before, after = movement_view(env, self._before), movement_view(env, seen)
        for a, (obs, action) in self._pending.items():
            r = reward(env, self._before, a, infos[a]["executed"], infos[a]["override"] is not None, before)
            self.rewards.append(r)
            if a in snap.vehicles:
                next_obs = observation(env, seen, a, after)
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
        obs = observations(env, env.policy_snapshot(agents), agents)
        with torch.no_grad():
            actions = self.net(torch.from_numpy(obs)).argmax(-1).tolist()
        return dict(zip(agents, actions, strict=True))
