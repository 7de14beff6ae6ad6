"""HGRL trained on a network: one shared policy sampled at every junction, its graphs batched per
step; each junction's graph of a step is one sample of the PPO update (`StepRecord`), so the
update, its minibatches and the plateau rule are the intersection's (hgrl.learn.ppo, train).
Wang's DQN likewise: one Q-network at every junction, one transition per agent and step, each
junction's observation and reward as at one intersection (hgrl.baselines.wang)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from hgrl.baselines import wang
from hgrl.config import Config, ConfigError
from hgrl.env import features
from hgrl.env.reward import REWARD_TERMS
from hgrl.graph import build_graph, collate
from hgrl.learn import dqn
from hgrl.learn.jobs import EpisodeJob
from hgrl.learn.ppo import StepRecord, episode_result
from hgrl.learn.train import train
from hgrl.model import ActorCritic
from hgrl.network import scenario as network_scenario
from hgrl.network.env import NetworkEnv, agent_id, split_agent
from hgrl.network.episode import NetworkController, StepResult, run_network_episode


def _graphs(model: ActorCritic, env: NetworkEnv, agents: dict[str, list[str]] | None = None):
    """(junction, its agents, its graph's sparse form) of every junction with agents (or with the
    given `agents`: junction -> vehicle ids)."""
    rho, het, hdv = env.cfg.graph.rho_c_m, model.variant.heterogeneous, model.dims.hdv_nodes
    out = []
    for v in env.views:
        chosen = v.state.agents if agents is None else agents.get(v.id, [])
        if chosen:
            inp = v.graph_input(chosen, hdv)
            out.append((v.id, list(chosen), build_graph(inp, v.conflicts, rho, heterogeneous=het).arrays()))
    return out


class NetworkCollector(NetworkController):
    """Samples the policy at every junction and records each junction's step for PPO
    (`hgrl.learn.ppo.RolloutCollector` on a network)."""

    def __init__(self, model: ActorCritic, generator: torch.Generator):
        self.name = model.method
        self.model = model
        self.generator = generator
        self.steps: list[StepRecord] = []
        self.bootstrap: dict[str, float] = {}
        self._pending: list[StepRecord] = []

    def act(self, env: NetworkEnv) -> dict[str, int]:
        graphs = _graphs(self.model, env)
        if not graphs:
            self._pending = []
            return {}
        with torch.no_grad():
            action, logp, _, value, probs, _ = self.model.get_action_and_value(
                collate([g for _, _, g in graphs]), generator=self.generator
            )
            greedy = probs.argmax(-1)
        self._pending, start, out = [], 0, {}
        for j, vids, g in graphs:
            end = start + len(vids)
            names = [agent_id(a, j) for a in vids]
            self._pending.append(
                StepRecord(
                    g,
                    names,
                    action[start:end].numpy(),
                    logp[start:end].numpy(),
                    value[start:end].numpy(),
                    greedy=greedy[start:end].numpy(),
                )
            )
            out.update(zip(names, action[start:end].tolist(), strict=True))
            start = end
        return out

    def observe(self, env: NetworkEnv, result: StepResult) -> None:
        _, rewards, terminated, truncated, infos = result
        cut: dict[str, list[str]] = {}
        for rec in self._pending:
            rec.rewards = np.array([rewards[a] for a in rec.agents], dtype=np.float64)
            rec.terminated = np.array([terminated[a] for a in rec.agents], dtype=bool)
            rec.terms = np.array([[infos[a]["reward_terms"][k] for k in REWARD_TERMS] for a in rec.agents])
            self.steps.append(rec)
            for a in rec.agents:
                if truncated[a]:
                    vid, j = split_agent(a)
                    cut.setdefault(j, []).append(vid)
        if cut:
            graphs = _graphs(self.model, env, cut)
            with torch.no_grad():
                _, values, _ = self.model(collate([g for _, _, g in graphs]))
            names = [agent_id(a, j) for j, vids, _ in graphs for a in vids]
            self.bootstrap.update(zip(names, values.tolist(), strict=True))
        self._pending = []


def _play(
    cfg: Config, collector: NetworkController, network: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One training episode on a network with a recording controller (`hgrl.learn.jobs.play` on a
    network); its metrics row."""
    row, _ = run_network_episode(
        cfg,
        collector,
        network,
        job.demand_vph,
        penetration,
        job.seed,
        horizon_s=cfg.ppo.horizon_s,
        scenario_dir=scenario_dir,
        ssm=False,  # the safety measures are for evaluation; training needs its speed
    )
    return row


def run_network_ppo_episode(
    cfg: Config, model: ActorCritic, network: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One training episode on a network (`hgrl.learn.ppo.run_ppo_episode`'s result)."""
    collector = NetworkCollector(model, torch.Generator().manual_seed(job.sample_seed))
    row = _play(cfg, collector, network, penetration, job, scenario_dir)
    return episode_result(cfg, collector, row)


class NetworkWangCollector(NetworkController):
    """Wang's epsilon-greedy collector at every junction (`hgrl.baselines.wang.WangCollector` on
    a network): the exploration draws are made once per step over the agents of every junction,
    and a transition's next observation is its junction's after the step."""

    name = "wang"

    def __init__(self, net: wang.DuelingQNetwork, epsilon: float, seed: int):
        self.net = net
        self.epsilon = epsilon
        self.rng = np.random.default_rng(seed)
        self.transitions: list[tuple[np.ndarray, int, float, np.ndarray, float]] = []
        self.rewards: list[float] = []
        self._pending: list[tuple[object, object, dict[str, tuple[np.ndarray, int]]]] = []

    def act(self, env: NetworkEnv) -> dict[str, int]:
        views = [v for v in env.views if v.state.agents]
        if not views:
            self._pending = []
            return {}
        obs = [wang.observations(v, v.state.snapshot, list(v.state.agents)) for v in views]
        stacked = np.concatenate(obs)
        with torch.no_grad():
            greedy = self.net(torch.from_numpy(stacked)).argmax(-1).numpy()
        explore = self.rng.random(len(stacked)) < self.epsilon
        actions = np.where(explore, self.rng.integers(0, 2, len(stacked)), greedy)
        self._pending, out, start = [], {}, 0
        for v, o in zip(views, obs, strict=True):
            agents = list(v.state.agents)
            mine = actions[start : start + len(agents)]
            self._pending.append((v, v.state.snapshot, {a: (o[i], int(mine[i])) for i, a in enumerate(agents)}))
            out.update({agent_id(a, v.id): int(mine[i]) for i, a in enumerate(agents)})
            start += len(agents)
        return out

    def observe(self, env: NetworkEnv, result: StepResult) -> None:
        _, _, terminated, _, infos = result
        for v, before, pending in self._pending:
            seen = v.state.snapshot
            was, now = wang.movement_view(v, before), wang.movement_view(v, seen)
            for a, (obs, action) in pending.items():
                info = infos[agent_id(a, v.id)]
                r = wang.reward(v, before, a, info["executed"], info["override"] is not None, was)
                self.rewards.append(r)
                next_obs = wang.observation(v, seen, a, now) if a in seen.vehicles else np.zeros_like(obs)
                self.transitions.append((obs, action, r, next_obs, 1.0 if terminated[agent_id(a, v.id)] else 0.0))
        self._pending = []


def run_network_dqn_episode(
    cfg: Config, net: wang.DuelingQNetwork, network: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One training episode of Wang's DQN on a network (`hgrl.learn.dqn.run_dqn_episode`'s result)."""
    collector = NetworkWangCollector(net, job.epsilon, job.sample_seed)
    return dqn.episode_result(collector, _play(cfg, collector, network, penetration, job, scenario_dir))


TRAINED = {"hgrl": run_network_ppo_episode, "wang": run_network_dqn_episode}  # methods trained on a network


def junction_obs_dim(cfg: Config, network: str, scenario_dir: Path, method: str = "hgrl") -> int:
    """A junction's observation (the same at every junction, `hgrl.network.scenario.check`):
    HGRL's node features (its inbound lanes, and the node-type column with HDV nodes), or Wang's
    (a queue, a wait and a box occupancy map per agent movement)."""
    net = network_scenario.build_network(cfg, network, scenario_dir)
    moves = net.movements[net.junctions[0]]
    if method == "wang":
        return wang.obs_dim(sum(1 for m in moves if m.turn != "R" or cfg.env.right_turn_agents))
    return features.obs_dim(len(moves)) + (1 if cfg.graph.hdv_nodes else 0)


def train_network(
    cfg: Config,
    network: str,
    penetration: float,
    seed: int,
    out: Path,
    scenario_dir: Path,
    log=print,
    method: str = "hgrl",
) -> dict:
    """Train (or resume) `method` (of TRAINED) on a network into `out` (`hgrl.learn.train.train`,
    its site the network)."""
    if method not in TRAINED:
        raise ConfigError(f"--method: {method!r} is not trained on a network (one of {', '.join(TRAINED)})")
    return train(
        cfg,
        network,
        penetration,
        method,
        seed,
        out,
        scenario_dir,
        log,
        episode=TRAINED[method],
        obs_dim=junction_obs_dim(cfg.for_site(network), network, Path(scenario_dir), method),
    )
