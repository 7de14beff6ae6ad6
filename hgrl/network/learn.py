"""HGRL trained on a network: one shared policy sampled at every junction, its graphs batched per
step; each junction's graph of a step is one sample of the PPO update (`StepRecord`), so the
update, its minibatches and the plateau rule are the intersection's (hgrl.learn.ppo, train)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import torch

from hgrl.config import Config
from hgrl.env import features
from hgrl.env.reward import REWARD_TERMS
from hgrl.graph import build_graph, collate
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
            action, logp, _, value, _, _ = self.model.get_action_and_value(
                collate([g for _, _, g in graphs]), generator=self.generator
            )
        self._pending, start, out = [], 0, {}
        for j, vids, g in graphs:
            end = start + len(vids)
            names = [agent_id(a, j) for a in vids]
            self._pending.append(
                StepRecord(g, names, action[start:end].numpy(), logp[start:end].numpy(), value[start:end].numpy())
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


def run_network_ppo_episode(
    cfg: Config, model: ActorCritic, network: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One training episode on a network (`hgrl.learn.ppo.run_ppo_episode`'s result)."""
    collector = NetworkCollector(model, torch.Generator().manual_seed(job.sample_seed))
    row, _ = run_network_episode(
        cfg,
        collector,
        network,
        job.demand_vph,
        penetration,
        job.seed,
        horizon_s=cfg.ppo.horizon_s,
        scenario_dir=scenario_dir,
        ssm=False,
    )
    return episode_result(cfg, collector, row)


def junction_obs_dim(cfg: Config, network: str, scenario_dir: Path) -> int:
    """The node features of a network's graphs: a junction's observation (its inbound lanes; the
    same at every junction, `hgrl.network.scenario.check`), and the node-type column with HDV nodes."""
    net = network_scenario.build_network(cfg, network, scenario_dir)
    lanes = len(net.movements[net.junctions[0]])
    return features.obs_dim(lanes) + (1 if cfg.graph.hdv_nodes else 0)


def train_network(
    cfg: Config, network: str, penetration: float, seed: int, out: Path, scenario_dir: Path, log=print
) -> dict:
    """Train (or resume) HGRL on a network into `out` (`hgrl.learn.train.train`, its site the network)."""
    return train(
        cfg,
        network,
        penetration,
        "hgrl",
        seed,
        out,
        scenario_dir,
        log,
        episode=run_network_ppo_episode,
        obs_dim=junction_obs_dim(cfg.for_site(network), network, Path(scenario_dir)),
    )
