"""Yan and Wu (ITSC 2021): every CAV on the approaches picks an acceleration level; policy gradient.

Kept from the original ("Reinforcement learning for mixed autonomy intersections"):
- full CAV penetration only (other rates are refused);
- each controlled CAV chooses, every decision step, one of three accelerations
  (-3.5, 0, +1.5 m/s^2, `yan.accelerations`);
- platoon-based observation: distance to the junction and speed of the head and the tail of
  the ego's platoon, and of the head and tail of the next platoon on each crossing movement,
  normalised by 100 m and 13 m/s; a platoon is a run of vehicles on a lane with gaps below
  `yan.platoon_gap_m`;
- global reward: (arrivals - 5 x collisions) per decision step, normalised by the expected
  arrivals per step of the scenario's demand, the same for every agent;
- policy gradient with a shared MLP [64, 64] (tanh).

Changed, and why:
- the original junctions have through movements only; here left and through CAVs are
  agents (right turns drive by SUMO as for every other controller), and "crossing
  movements" are those of the conflict relation in use (`env.conflict_source`), padded to
  the largest number of conflicting movements so every observation has one size;
- control runs on the 100 m approach lanes up to box entry, where the CAV is handed to SUMO
  with junction right of way off (the original controls the whole road);
- there is no conflict resolver: the policy alone avoids collisions, and SUMO's safe
  speed (car following) still acts; collisions are counted, never removed;
- REINFORCE uses a batch-mean baseline with normalised advantages and a small entropy
  bonus (the original has no critic; the issue allows a documented baseline).
"""

from __future__ import annotations

import numpy as np
import torch
from gymnasium import spaces
from torch import nn

from hgrl.env.core import IntersectionEnv
from hgrl.env.state import SPEED_LIMIT_MPS, Snapshot
from hgrl.episode import BaseController
from hgrl.sim import SPEED_MODE_GO

DIST_NORM_M = 100.0
SPEED_NORM_MPS = 13.0


class YanEnv(IntersectionEnv):
    """Acceleration-level control of every CAV on the approaches; no conflict resolver."""

    has_resolver = False

    def __init__(self, cfg, scn, output_dir, control: bool = True):
        super().__init__(cfg, scn, output_dir, control)
        self.accelerations = tuple(cfg.yan.accelerations)
        self._act_space = spaces.Discrete(len(self.accelerations))
        self.max_foes = max(len(v) for v in self.conflicts.values())
        self.step_arrivals = 0
        self.step_collisions = 0

    def _in_zone(self, st) -> bool:
        return st.inbound  # the whole approach lane, up to box entry

    def resolve(self, actions, acting, snap):
        return {a: int(actions.get(a, 1)) for a in acting}, dict.fromkeys(acting)

    def _begin_step(self) -> None:
        self.step_arrivals = 0
        self.step_collisions = 0

    def _after_sim_step(self) -> None:
        self.step_arrivals += self.sim.arrived_number()
        self.step_collisions += self.sim.collision_number()

    def _command(self, executed: dict[str, int]) -> None:
        dt = self.cfg.sumo.step_length_s
        for a, level in executed.items():
            if a in self._released:
                continue
            st = self.snapshot.vehicles.get(a)
            if st is None:
                continue
            self.sim.vehicle.setSpeedMode(a, SPEED_MODE_GO)
            v = st.speed_mps + self.accelerations[level] * dt
            self.sim.vehicle.setSpeed(a, min(max(v, 0.0), SPEED_LIMIT_MPS))


def platoons(dists_m: list[float], length_m: float, gap_m: float) -> list[tuple[int, int]]:
    """(head, tail) index pairs of the platoons of a lane's vehicles sorted by distance to the
    line (head first): a new platoon starts where the bumper-to-bumper gap exceeds gap_m."""
    out, start = [], 0
    for k in range(1, len(dists_m)):
        if dists_m[k] - dists_m[k - 1] - length_m > gap_m:
            out.append((start, k - 1))
            start = k
    if dists_m:
        out.append((start, len(dists_m) - 1))
    return out


def observation(env: YanEnv, snap: Snapshot, agent: str) -> np.ndarray:
    """[ego platoon head d, v, tail d, v] + [next platoon head d, v, tail d, v] per crossing movement."""
    cfg = env.cfg
    by_lane: dict[str, list[tuple[float, float, str]]] = {}
    for vid, st in snap.vehicles.items():
        if st.inbound:
            by_lane.setdefault(st.lane, []).append((st.dist_m, st.speed_mps, vid))
    for rows in by_lane.values():
        rows.sort()

    def feats(rows, head: int, tail: int) -> list[float]:
        return [
            rows[head][0] / DIST_NORM_M,
            rows[head][1] / SPEED_NORM_MPS,
            rows[tail][0] / DIST_NORM_M,
            rows[tail][1] / SPEED_NORM_MPS,
        ]

    ego = snap.vehicles[agent]
    rows = by_lane[ego.lane]
    k = next(i for i, r in enumerate(rows) if r[2] == agent)
    groups = platoons([r[0] for r in rows], cfg.vehicles.length_m, cfg.yan.platoon_gap_m)
    head, tail = next((h, t) for h, t in groups if h <= k <= t)
    out = feats(rows, head, tail)
    foes = sorted(env.conflicts[ego.movement])
    for m in foes:
        lane_rows = by_lane.get(env.move_by_name[m].lane_id, [])
        if lane_rows:
            h, t = platoons([r[0] for r in lane_rows], cfg.vehicles.length_m, cfg.yan.platoon_gap_m)[0]
            out += feats(lane_rows, h, t)
        else:
            out += [1.0, 0.0, 1.0, 0.0]  # no platoon: as far as the lane is long, standing
    out += [1.0, 0.0, 1.0, 0.0] * (env.max_foes - len(foes))
    return np.array(out, dtype=np.float32)


def global_reward(env: YanEnv, arrivals: int, collisions: int) -> float:
    """(arrivals - w x collisions) per decision step over the expected arrivals per step."""
    legs = len({m.leg for m in env.moves})
    expected = env.scn.demand_vph * legs / 3600.0 * env.cfg.env.decision_interval_s
    return (arrivals - env.cfg.yan.collision_weight * collisions) / expected


class PolicyMLP(nn.Module):
    def __init__(self, obs_dim: int, hidden: tuple[int, ...] = (64, 64), n_actions: int = 3):
        super().__init__()
        layers, last = [], obs_dim
        for h in hidden:
            layers += [nn.Linear(last, h), nn.Tanh()]
            last = h
        layers.append(nn.Linear(last, n_actions))
        self.net = nn.Sequential(*layers)

    def forward(self, obs: torch.Tensor) -> torch.Tensor:
        return self.net(obs)


def discounted_returns(rewards: np.ndarray, gamma: float) -> np.ndarray:
    out = np.zeros(len(rewards))
    running = 0.0
    for t in reversed(range(len(rewards))):
        running = rewards[t] + gamma * running
        out[t] = running
    return out


class YanCollector(BaseController):
    """Samples the policy for every agent and records (obs, action, global reward) per agent."""

    name = "yan"
    env_class = YanEnv

    def __init__(self, net: PolicyMLP, seed: int, greedy: bool = False):
        self.net = net
        self.generator = torch.Generator().manual_seed(seed)
        self.greedy = greedy
        self.trajectories: dict[str, list[tuple[np.ndarray, int, float]]] = {}
        self._pending: dict[str, tuple[np.ndarray, int]] = {}
        self.rewards: list[float] = []

    def act(self, env: YanEnv) -> dict[str, int]:
        agents = list(env.agents)
        obs = np.stack([observation(env, env.snapshot, a) for a in agents])
        with torch.no_grad():
            logits = self.net(torch.from_numpy(obs))
        if self.greedy:
            actions = logits.argmax(-1)
        else:
            actions = torch.multinomial(torch.softmax(logits, -1), 1, generator=self.generator).squeeze(-1)
        self._pending = {a: (obs[i], int(actions[i])) for i, a in enumerate(agents)}
        return {a: int(actions[i]) for i, a in enumerate(agents)}

    def observe(self, env: YanEnv, result) -> None:
        r = global_reward(env, env.step_arrivals, env.step_collisions)
        self.rewards.append(r)
        for a, (obs, action) in self._pending.items():
            self.trajectories.setdefault(a, []).append((obs, action, r))
        self._pending = {}


class YanController(YanCollector):
    """The trained policy acting greedily."""

    def __init__(self, net: PolicyMLP):
        super().__init__(net.eval(), seed=0, greedy=True)
