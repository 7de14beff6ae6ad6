"""Shared-parameter PPO over variable agent sets: rollouts, per-agent GAE, the clipped update (eq. 16-17)."""

from __future__ import annotations

import multiprocessing as mp
import tempfile
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch
from torch_geometric.data import Batch, HeteroData

from hgrl import config as config_mod
from hgrl.config import Config, PPOConfig
from hgrl.env import IntersectionEnv
from hgrl.graph import build_graph, from_arrays, to_arrays
from hgrl.model import ActorCritic, ModelDims

REWARD_TERMS = ("r_w", "r_v", "p_j", "p_c")


def compute_gae(
    rewards: np.ndarray,
    values: np.ndarray,
    last_value: float,
    terminated: bool,
    gamma: float,
    lam: float,
) -> tuple[np.ndarray, np.ndarray]:
    """GAE of one agent trajectory (advantages, returns).

    The trajectory ends when the agent enters the box (`terminated`: nothing follows, the
    next value is 0) or when the episode is cut (`last_value` = V of its final observation).
    """
    n = len(rewards)
    adv = np.zeros(n, dtype=np.float64)
    next_value = 0.0 if terminated else float(last_value)
    running = 0.0
    for t in reversed(range(n)):
        delta = rewards[t] + gamma * next_value - values[t]
        running = delta + gamma * lam * running
        adv[t] = running
        next_value = values[t]
    return adv, adv + np.asarray(values, dtype=np.float64)


@dataclass
class StepRecord:
    """One decision step of one episode: the graph and, per agent (node order), what happened."""

    graph: dict[str, np.ndarray]  # hgrl.graph.to_arrays of the step's graph
    agents: list[str]
    actions: np.ndarray
    logprobs: np.ndarray
    values: np.ndarray
    rewards: np.ndarray = field(default_factory=lambda: np.zeros(0))
    terminated: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    terms: np.ndarray = field(default_factory=lambda: np.zeros((0, len(REWARD_TERMS))))
    advantages: np.ndarray | None = None
    returns: np.ndarray | None = None


def graph_of(env: IntersectionEnv, heterogeneous: bool, agents: list[str] | None = None) -> HeteroData:
    inp = env.graph_input(agents)
    return build_graph(inp, env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=heterogeneous)


class RolloutCollector:
    """A controller that samples the policy and records every step for PPO."""

    signalized = False
    controls_cavs = True

    def __init__(self, model: ActorCritic, generator: torch.Generator):
        self.name = model.method
        self.model = model
        self.generator = generator
        self.steps: list[StepRecord] = []
        self.bootstrap: dict[str, float] = {}  # agents cut by the episode end -> V(final obs)
        self._pending: StepRecord | None = None

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        data = graph_of(env, self.model.variant.heterogeneous)
        with torch.no_grad():
            action, logp, _, value, _, _ = self.model.get_action_and_value(
                Batch.from_data_list([data]), generator=self.generator
            )
        agents = list(env.agents)  # node order: the agents come first, in env.agents order
        self._pending = StepRecord(to_arrays(data), agents, action.numpy(), logp.numpy(), value.numpy())
        return dict(zip(agents, action.tolist(), strict=True))

    def observe(self, env: IntersectionEnv, result) -> None:
        _, rewards, terminated, truncated, infos = result
        rec = self._pending
        rec.rewards = np.array([rewards[a] for a in rec.agents], dtype=np.float64)
        rec.terminated = np.array([terminated[a] for a in rec.agents], dtype=bool)
        rec.terms = np.array([[infos[a]["reward_terms"][k] for k in REWARD_TERMS] for a in rec.agents])
        self.steps.append(rec)
        cut = [a for a in rec.agents if truncated[a]]
        if cut:
            data = graph_of(env, self.model.variant.heterogeneous, agents=cut)
            with torch.no_grad():
                _, values, _ = self.model(Batch.from_data_list([data]))
            self.bootstrap.update(zip(cut, values.tolist(), strict=True))


def add_advantages(
    steps: list[StepRecord], bootstrap: dict[str, float], gamma: float, lam: float, reward_scale: float = 1.0
) -> list[float]:
    """Per-agent GAE over the steps of one episode on rewards x reward_scale (the critic's scale);
    returns each agent trajectory's unscaled return."""
    where: dict[str, list[tuple[int, int]]] = {}
    for i, rec in enumerate(steps):
        rec.advantages = np.zeros(len(rec.agents))
        rec.returns = np.zeros(len(rec.agents))
        for j, a in enumerate(rec.agents):
            where.setdefault(a, []).append((i, j))
    episode_returns = []
    for agent, places in where.items():
        rewards = np.array([steps[i].rewards[j] for i, j in places])
        values = np.array([steps[i].values[j] for i, j in places], dtype=np.float64)
        i_last, j_last = places[-1]
        terminated = bool(steps[i_last].terminated[j_last])
        adv, ret = compute_gae(rewards * reward_scale, values, bootstrap.get(agent, 0.0), terminated, gamma, lam)
        for (i, j), a_, r_ in zip(places, adv, ret, strict=True):
            steps[i].advantages[j] = a_
            steps[i].returns[j] = r_
        episode_returns.append(float(rewards.sum()))
    return episode_returns


@dataclass(frozen=True)
class EpisodeJob:
    seed: int  # scenario seed: SUMO, arrivals and the CAV draw
    demand_vph: float
    sample_seed: int  # the policy's action sampling


def run_training_episode(
    cfg: Config,
    model: ActorCritic,
    intersection: str,
    penetration: float,
    job: EpisodeJob,
    scenario_dir: Path,
) -> dict:
    from hgrl.run import run_episode  # noqa: PLC0415  (run imports the controllers, which import ppo)

    collector = RolloutCollector(model, torch.Generator().manual_seed(job.sample_seed))
    row, _ = run_episode(
        cfg,
        collector,
        intersection,
        job.demand_vph,
        penetration,
        job.seed,
        horizon_s=cfg.ppo.horizon_s,
        scenario_dir=scenario_dir,
    )
    returns = add_advantages(
        collector.steps, collector.bootstrap, cfg.ppo.gamma, cfg.ppo.gae_lambda, cfg.ppo.reward_scale
    )
    return {"steps": collector.steps, "agent_returns": returns, "metrics": row}


def _worker(conn, cfg_dict: dict, method: str, dims: ModelDims, intersection: str, penetration: float) -> None:
    torch.set_num_threads(1)
    cfg = config_mod.from_dict(cfg_dict)
    model = ActorCritic(method, dims)
    model.eval()
    with tempfile.TemporaryDirectory() as tmp:
        while True:
            msg = conn.recv()
            if msg is None:
                return
            state, jobs = msg
            model.load_state_dict(state)
            conn.send([run_training_episode(cfg, model, intersection, penetration, j, Path(tmp)) for j in jobs])


class RolloutWorkers:
    """Episodes in worker subprocesses (libsumo holds one simulation per process), or in this
    process with `workers=0`. Results come back in job order, whatever finishes first."""

    def __init__(self, cfg: Config, method: str, dims: ModelDims, intersection: str, penetration: float):
        self.cfg, self.method, self.dims = cfg, method, dims
        self.intersection, self.penetration = intersection, penetration
        self.n = cfg.ppo.workers
        self.conns, self.procs = [], []
        self._tmp = tempfile.TemporaryDirectory()
        ctx = mp.get_context("spawn")
        for _ in range(self.n):
            parent, child = ctx.Pipe()
            p = ctx.Process(
                target=_worker,
                args=(child, cfg.to_dict(), method, dims, intersection, penetration),
                daemon=True,
            )
            p.start()
            self.conns.append(parent)
            self.procs.append(p)

    def run(self, model: ActorCritic, jobs: list[EpisodeJob]) -> list[dict]:
        if self.n == 0:
            local = ActorCritic(self.method, self.dims)
            local.load_state_dict(model.state_dict())
            local.eval()
            return [
                run_training_episode(self.cfg, local, self.intersection, self.penetration, j, Path(self._tmp.name))
                for j in jobs
            ]
        state = {k: v.detach().clone() for k, v in model.state_dict().items()}
        shares = [jobs[w :: self.n] for w in range(self.n)]
        for conn, share in zip(self.conns, shares, strict=True):
            conn.send((state, share))
        results = []
        for w, conn in enumerate(self.conns):
            try:
                results.append(conn.recv())
            except (EOFError, ConnectionResetError):
                raise RuntimeError(
                    f"rollout worker {w} died (exit code {self.procs[w].exitcode}); see its error above"
                ) from None
        ordered: list[dict | None] = [None] * len(jobs)
        for w, res in enumerate(results):
            for k, r in enumerate(res):
                ordered[w + k * self.n] = r
        return ordered

    def close(self) -> None:
        for conn in self.conns:
            try:
                conn.send(None)
            except (BrokenPipeError, OSError):
                pass
        for p in self.procs:
            p.join(timeout=10)
            if p.is_alive():
                p.terminate()
        self.conns, self.procs = [], []
        self._tmp.cleanup()


def ppo_update(
    model: ActorCritic,
    optimizer: torch.optim.Optimizer,
    steps: list[StepRecord],
    cfg: PPOConfig,
    generator: torch.Generator,
) -> dict[str, float]:
    """Clipped-surrogate PPO epochs over minibatches of decision steps (all agents of a step
    stay together, so one batched graph forward serves them)."""
    model.train()
    n = len(steps)
    stats: dict[str, list[float]] = {k: [] for k in ("pg", "v", "ent", "kl", "clip")}
    mb_count = min(cfg.minibatches, n)
    for _ in range(cfg.update_epochs):
        perm = torch.randperm(n, generator=generator).tolist()
        for mb in np.array_split(np.array(perm), mb_count):
            recs = [steps[i] for i in mb]
            batch = Batch.from_data_list([from_arrays(r.graph) for r in recs])
            actions = torch.as_tensor(np.concatenate([r.actions for r in recs]), dtype=torch.long)
            old_logp = torch.as_tensor(np.concatenate([r.logprobs for r in recs]), dtype=torch.float32)
            adv = torch.as_tensor(np.concatenate([r.advantages for r in recs]), dtype=torch.float32)
            ret = torch.as_tensor(np.concatenate([r.returns for r in recs]), dtype=torch.float32)
            _, new_logp, entropy, value, _, _ = model.get_action_and_value(batch, action=actions)
            logratio = new_logp - old_logp
            ratio = logratio.exp()
            with torch.no_grad():
                approx_kl = ((ratio - 1) - logratio).mean()
                clipfrac = ((ratio - 1.0).abs() > cfg.clip_coef).float().mean()
            if cfg.norm_adv and adv.numel() > 1:
                adv = (adv - adv.mean()) / (adv.std() + 1e-8)
            pg_loss = torch.max(-adv * ratio, -adv * torch.clamp(ratio, 1 - cfg.clip_coef, 1 + cfg.clip_coef)).mean()
            v_loss = 0.5 * ((value - ret) ** 2).mean()
            ent = entropy.mean()
            loss = pg_loss - cfg.ent_coef * ent + cfg.vf_coef * v_loss
            optimizer.zero_grad()
            loss.backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
            optimizer.step()
            for k, val in zip(stats, (pg_loss, v_loss, ent, approx_kl, clipfrac), strict=True):
                stats[k].append(float(val.detach()))
    values = np.concatenate([r.values for r in steps])
    returns = np.concatenate([r.returns for r in steps])
    var = np.var(returns)
    return {
        "losses/policy_loss": float(np.mean(stats["pg"])),
        "losses/value_loss": float(np.mean(stats["v"])),
        "losses/entropy": float(np.mean(stats["ent"])),
        "losses/approx_kl": float(np.mean(stats["kl"])),
        "losses/clipfrac": float(np.mean(stats["clip"])),
        "losses/explained_variance": float(1 - np.var(returns - values) / var) if var > 0 else float("nan"),
    }
