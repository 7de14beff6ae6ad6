"""Yan and Wu (ITSC 2021): every CAV picks an acceleration level; the original's policy gradient.

Checked against the original code (ZhongxiaYan/mixed_autonomy_intersections: intersection.py,
env.py, ut.py, exp.py). Kept:
- full CAV penetration only (other rates are refused);
- each controlled CAV chooses, every decision step, one of three accelerations
  (-3.5, 0, +1.5 m/s^2, `yan.accelerations`; intersection.py `step`), commanded with SUMO speed
  mode 1, safe speed only (their `SPEED_MODE.obey_safe_speed`), on its approach and in the box;
- platoons split at CAVs (intersection.py `build_platoon`): a platoon is a CAV and the HDVs
  behind it; the observation is the distance to the stop line and the speed of the head and
  the tail of the ego's platoon and of the next platoon on each crossing movement, normalised
  by 100 m (`max_dist`) and 13 m/s (`max_speed`), clipped to [0, 1] and mapped to [-1, 1]
  (intersection.py `observe`: `np.clip(obs, 0, 1) * (1 - low) + low`, `low = -1`);
- the global reward of a step, arrivals - 5 x collisions (`collision_coef`), centred by its
  running mean and divided by the running std of the discounted running return (env.py
  `NormEnv`, center_reward and norm_reward on);
- the whole-horizon discounted return of that reward credited to every controlled vehicle
  present at each step (intersection.py `on_rollout_end`), discounted as the original's 0.99 per
  0.5 s step: 0.99^2 = 0.98 per our 1 s decision step (`yan.gamma`), the same 50 s horizon;
- the learner, `PG` in ut.py: one gradient step per update on the whole batch, no critic, no
  baseline, no advantage normalisation, no entropy or KL term; RMSprop at 1e-3; the policy an
  MLP [64, 64] with tanh, orthogonal weights (last layer gain 0.01), zero biases (ut.py `FFN`).

Changed, and why:
- the original junctions have through movements only; here left and through CAVs are agents
  (right turns drive by SUMO as for every other controller), and "crossing movements" are those
  of the conflict relation in use (`env.conflict_source`), padded to the largest number of
  conflicting movements so every observation has one size; the original's extra "nearest
  vehicle behind an RL vehicle on the crossing lane" entry is left out;
- control ends when the CAV leaves the box (the original controls the whole road, which here is
  the exit lane with nothing left to decide); in the box the CAV sees no crossing platoon, as the
  original's vehicle past its last junction;
- episodes end when the measured vehicles have left (the original runs a fixed 1000 s horizon);
- the reward normaliser runs in the learner over the update's episodes in job order (the
  original keeps one per worker), so results do not depend on which worker ran an episode;
- there is no conflict resolver: the policy alone avoids collisions, and SUMO's safe speed (car
  following) still acts; collisions are counted, never removed;
- the budget (at most `yan.max_iterations` updates of ppo.episodes_per_update episodes, ending
  at the plateau test of hgrl.learn.plateau) is sized for two cores; the original ran 200
  iterations of 256 rollouts on 16 workers (its results/*/config.yaml).
"""

from __future__ import annotations

import numpy as np
import torch
from gymnasium import spaces
from torch import nn

from hgrl.env.core import IntersectionEnv
from hgrl.env.state import SPEED_LIMIT_MPS, Snapshot
from hgrl.episode import BaseController
from hgrl.sim import SPEED_MODE_SAFE_SPEED

DIST_NORM_M = 100.0
SPEED_NORM_MPS = 13.0


class YanEnv(IntersectionEnv):
    """Acceleration-level control of every CAV on its approach and in the box; no conflict resolver."""

    has_resolver = False

    def __init__(self, cfg, scn, output_dir, **kwargs):
        super().__init__(cfg, scn, output_dir, **kwargs)
        self.accelerations = tuple(cfg.yan.accelerations)
        self._act_space = spaces.Discrete(len(self.accelerations))
        self.max_foes = max(len(v) for v in self.conflicts.values())
        self.step_arrivals = 0
        self.step_collisions = 0

    def _in_zone(self, st) -> bool:
        return st.inbound or st.in_box  # the whole approach lane and the box, as the original

    def resolve(self, actions, acting, snap):
        return {a: int(actions.get(a, 1)) for a in acting}, dict.fromkeys(acting)

    def _begin_step(self) -> None:
        self.step_arrivals = 0
        self.step_collisions = 0

    def _after_sim_step(self) -> None:
        self.step_arrivals += self.sim.arrived_number()
        self.step_collisions += self.sim.collision_number()

    _go_command = None  # every level's speed depends on the current one

    def _speed_command(self, action: int, st) -> tuple[int, float]:
        """The chosen acceleration level for one simulation step, under SUMO's safe speed only."""
        v = st.speed_mps + self.accelerations[action] * self.cfg.sumo.step_length_s
        return SPEED_MODE_SAFE_SPEED, min(max(v, 0.0), SPEED_LIMIT_MPS)  # the original's obey_safe_speed


def platoons(is_cav: list[bool]) -> list[tuple[int, int]]:
    """(head, tail) index pairs of the platoons of a lane's vehicles sorted by distance to the
    line (head first): a platoon starts at each CAV and holds the HDVs behind it, as the
    original splits its platoons at RL vehicles (intersection.py, `build_platoon`); HDVs ahead
    of the first CAV form a platoon of their own."""
    starts = sorted({0} | {k for k, c in enumerate(is_cav) if c}) if is_cav else []
    return [(h, (starts[i + 1] if i + 1 < len(starts) else len(is_cav)) - 1) for i, h in enumerate(starts)]


NO_PLATOON = [1.0, 0.0, 1.0, 0.0]  # as far as the lane is long, standing


def observation(env: YanEnv, snap: Snapshot, agent: str) -> np.ndarray:
    """[ego platoon head d, v, tail d, v] + [next platoon head d, v, tail d, v] per crossing
    movement, distances to the stop line / 100 m, speeds / 13 m/s, clipped to [0, 1] and mapped
    to [-1, 1] as the original's. An agent already in the box has passed its line (distance 0)
    and, like the original's vehicle past its last junction, sees no crossing platoon."""
    return np.clip(_unit_observation(env, snap, agent), 0.0, 1.0) * 2.0 - 1.0


def _unit_observation(env: YanEnv, snap: Snapshot, agent: str) -> np.ndarray:
    """The observation before its mapping to [-1, 1]: each entry 0 at the line or standing."""
    by_lane: dict[str, list[tuple[float, float, str, bool]]] = {}
    for vid, st in snap.vehicles.items():
        if st.inbound:
            by_lane.setdefault(st.lane, []).append((st.dist_m, st.speed_mps, vid, st.is_cav))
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
    if not ego.inbound:
        v = ego.speed_mps / SPEED_NORM_MPS
        return np.array([0.0, v, 0.0, v] + NO_PLATOON * env.max_foes, dtype=np.float32)
    rows = by_lane[ego.lane]
    k = next(i for i, r in enumerate(rows) if r[2] == agent)
    head, tail = next((h, t) for h, t in platoons([r[3] for r in rows]) if h <= k <= t)
    out = feats(rows, head, tail)
    foes = sorted(env.conflicts[ego.movement])
    for m in foes:
        lane_rows = by_lane.get(env.move_by_name[m].lane_id, [])
        if lane_rows:
            h, t = platoons([r[3] for r in lane_rows])[0]
            out += feats(lane_rows, h, t)
        else:
            out += NO_PLATOON
    out += NO_PLATOON * (env.max_foes - len(foes))
    return np.array(out, dtype=np.float32)


def global_reward(env: YanEnv, arrivals: int, collisions: int) -> float:
    """The original's reward of a step: arrivals - w x collisions (intersection.py, `step`);
    centring and normalising happen in the learner, as the original's NormEnv does."""
    return float(arrivals - env.cfg.yan.collision_weight * collisions)


class PolicyMLP(nn.Module):
    """The original's FFN policy head: tanh layers, orthogonal weights (gain 1, the last 0.01),
    zero biases (ut.py, `FFN`)."""

    def __init__(self, obs_dim: int, hidden: tuple[int, ...] = (64, 64), n_actions: int = 3):
        super().__init__()
        layers, last = [], obs_dim
        for h in hidden:
            layers += [nn.Linear(last, h), nn.Tanh()]
            last = h
        layers.append(nn.Linear(last, n_actions))
        self.net = nn.Sequential(*layers)
        linears = [m for m in self.net if isinstance(m, nn.Linear)]
        for m in linears:
            nn.init.orthogonal_(m.weight, gain=0.01 if m is linears[-1] else 1.0)
            nn.init.zeros_(m.bias)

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
    """Samples the policy for every agent; records per decision step the agents' observations
    and actions and the step's global reward (the original's rollout: one reward per step, the
    controlled vehicles of that step)."""

    name = "yan"
    env_class = YanEnv

    def __init__(self, net: PolicyMLP, seed: int, greedy: bool = False):
        self.net = net
        self.generator = torch.Generator().manual_seed(seed)
        self.greedy = greedy
        self.steps: list[tuple[np.ndarray, np.ndarray, float]] = []  # (obs (A, d), actions (A,), reward)
        self._pending: tuple[np.ndarray, np.ndarray] | None = None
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
        self._pending = (obs, actions.numpy().astype(np.int64))
        return {a: int(actions[i]) for i, a in enumerate(agents)}

    def observe(self, env: YanEnv, result) -> None:
        r = global_reward(env, env.step_arrivals, env.step_collisions)
        self.rewards.append(r)
        obs, actions = self._pending
        self.steps.append((obs, actions, r))
        self._pending = None


class YanController(YanCollector):
    """The trained policy acting greedily."""

    def __init__(self, net: PolicyMLP):
        super().__init__(net.eval(), seed=0, greedy=True)
