"""Shared-parameter PPO over variable agent sets: rollouts, per-agent GAE, the clipped update (eq. 16-17)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import torch

from hgrl.config import Config, PPOConfig
from hgrl.env.core import IntersectionEnv
from hgrl.env.reward import REWARD_TERMS
from hgrl.episode import BaseController, StepResult
from hgrl.graph import collate, graph_of, input_and_graph_of
from hgrl.learn.jobs import EpisodeJob, play
from hgrl.learn.split import Split, untimed
from hgrl.model import ActorCritic, ModelDims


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

    graph: dict[str, np.ndarray] | np.ndarray  # the step's graph in its sparse form (StepGraph.arrays);
    # Yan (PPO): its agents' observations
    agents: list[str]
    actions: np.ndarray
    logprobs: np.ndarray
    values: np.ndarray
    rewards: np.ndarray = field(default_factory=lambda: np.zeros(0))
    terminated: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))
    terms: np.ndarray = field(default_factory=lambda: np.zeros((0, len(REWARD_TERMS))))
    advantages: np.ndarray | None = None
    returns: np.ndarray | None = None
    greedy: np.ndarray | None = None  # per agent, the argmax action of the policy that acted (the rollout's)


class RolloutCollector(BaseController):
    """A controller that samples the policy and records every step for PPO."""

    def __init__(self, model: ActorCritic, generator: torch.Generator):
        self.name = model.method
        self.model = model
        self.generator = generator
        self.steps: list[StepRecord] = []
        self.bootstrap: dict[str, float] = {}  # agents cut by the episode end -> V(final obs)
        self._pending: StepRecord | None = None

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        data = graph_of(env, self.model.variant.heterogeneous, hdv_nodes=self.model.dims.hdv_nodes)
        action, logp, value, greedy = self.model.act(data, self.generator)
        agents = list(env.agents)  # node order: the agents come first, in env.agents order
        self._pending = StepRecord(
            data.arrays(), agents, action.numpy(), logp.numpy(), value.numpy(), greedy=greedy.numpy()
        )
        return dict(zip(agents, action.tolist(), strict=True))

    def observe(self, env: IntersectionEnv, result: StepResult) -> None:
        _, rewards, terminated, truncated, infos = result
        rec = self._pending
        rec.rewards = np.array([rewards[a] for a in rec.agents], dtype=np.float64)
        rec.terminated = np.array([terminated[a] for a in rec.agents], dtype=bool)
        rec.terms = np.array([[infos[a]["reward_terms"][k] for k in REWARD_TERMS] for a in rec.agents])
        self.steps.append(rec)
        cut = [a for a in rec.agents if truncated[a]]
        if cut:
            data = graph_of(env, self.model.variant.heterogeneous, agents=cut, hdv_nodes=self.model.dims.hdv_nodes)
            values = self.model.values(data)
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


class GraphPolicyController(BaseController):
    """A trained actor-critic acting greedily (or sampling) over each step's graph; `last` keeps
    the step's graph input and graph, Go probabilities, values and attention for recordings."""

    def __init__(self, model: ActorCritic, greedy: bool = True, seed: int = 0, name: str | None = None):
        self.name = name or model.method
        self.model = model.eval()
        self.greedy = greedy
        self.generator = torch.Generator().manual_seed(seed)
        self.last: dict = {}

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        inp, data = input_and_graph_of(env, self.model.variant.heterogeneous, hdv_nodes=self.model.dims.hdv_nodes)
        with torch.no_grad():
            action, _, _, value, probs, extras = self.model.get_action_and_value(
                data, generator=self.generator, greedy=self.greedy
            )
        self.last = {
            "input": inp,
            "graph": data.arrays(),
            "probs": probs,
            "go_prob": probs[:, 1],
            "value": value,
            **extras,
        }
        return dict(zip(env.agents, action.tolist(), strict=True))


def run_ppo_episode(
    cfg: Config,
    model: ActorCritic,
    intersection: str,
    penetration: float,
    job: EpisodeJob,
    scenario_dir: Path,
    collector_class: type[RolloutCollector] = RolloutCollector,
) -> dict:
    """One training episode sampled from the policy, with per-agent advantages (`collector_class`:
    the collector, and through it the environment, of the method)."""
    collector = collector_class(model, torch.Generator().manual_seed(job.sample_seed))
    return episode_result(cfg, collector, play(cfg, collector, intersection, penetration, job, scenario_dir))


def episode_result(cfg: Config, collector, row: dict) -> dict:
    """A training episode's result for the PPO update from its collector's steps (per-agent
    advantages added) and its metrics row."""
    returns = add_advantages(
        collector.steps, collector.bootstrap, cfg.ppo.gamma, cfg.ppo.gae_lambda, cfg.ppo.reward_scale
    )
    return {
        "steps": collector.steps,
        "agent_returns": returns,
        "metrics": row,
        "decisions": sum(len(s.agents) for s in collector.steps),
        "rewards": [x for s in collector.steps for x in s.rewards],
    }


class PPOLearner:
    """The actor-critic, its optimizer and the PPO update of one training run."""

    cap_key = "ppo.max_iterations"
    plateau_kind = "policy"  # hgrl.learn.plateau: return not rising, entropy dropped, greedy actions settled
    judged_from = 0  # every update is judged by the plateau test
    batch_of = staticmethod(collate)  # a minibatch's input from its steps' graphs (ppo_update)

    def __init__(self, cfg: Config, method: str, dims: ModelDims, seed: int):
        self.cfg, self.seed = cfg, seed
        torch.manual_seed(seed)
        self.net = ActorCritic(method, dims)
        self.optimizer = torch.optim.Adam(self.net.parameters(), lr=cfg.ppo.learning_rate, eps=1e-5, fused=True)
        self.max_iterations = cfg.ppo.max_iterations
        self.split: Split | None = None  # `bench train` times the update's sections with one
        # compiled once per run (the batched path, `ActorCritic.compile_update`); the first update pays
        # the compilation (inductor caches it on disk)
        self.forward = self.net
        if cfg.ppo.compile:
            self.net.compile_update()

    def epsilon(self, iteration: int) -> float:
        return 0.0

    def learning_rate(self, iteration: int) -> float:
        """The step of update `iteration` (0-based): annealed linearly over the cap from
        `learning_rate` towards `learning_rate x lr_final_frac`, so it never vanishes before the
        cap however late the plateau comes (annealed to 0, the last updates before the cap would
        barely move the policy and any flat curve there would pass for a plateau)."""
        p = self.cfg.ppo
        if not p.anneal_lr:
            return p.learning_rate
        return p.learning_rate * (1.0 - (1.0 - p.lr_final_frac) * iteration / p.max_iterations)

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        p = self.cfg.ppo
        lr = self.learning_rate(iteration)
        for group in self.optimizer.param_groups:
            group["lr"] = lr
        steps = [s for r in results for s in r["steps"]]
        generator = torch.Generator().manual_seed(self.seed * 1_000_003 + iteration)
        threads = torch.get_num_threads()
        torch.set_num_threads(p.torch_threads)  # compiled kernels sum in an order set by the thread count
        try:
            stats = ppo_update(self.net, self.optimizer, steps, p, generator, self.forward, self.batch_of, self.split)
        finally:
            torch.set_num_threads(threads)
        terms = np.concatenate([s.terms for s in steps]) if steps else np.zeros((0, len(REWARD_TERMS)))
        returns = [x for r in results for x in r["agent_returns"]]
        return {
            "charts/episodic_return": float(np.mean(returns)) if returns else float("nan"),
            **{
                f"reward/{k}": float(terms[:, i].mean()) if len(terms) else float("nan")
                for i, k in enumerate(REWARD_TERMS)
            },
            **stats,
            "charts/learning_rate": lr,
        }

    def state_dict(self) -> dict:
        return {"model": self.net.state_dict(), "optimizer": self.optimizer.state_dict()}

    def load_state_dict(self, state: dict) -> None:
        self.net.load_state_dict(state["model"])
        self.optimizer.load_state_dict(state["optimizer"])


def ppo_update(
    model: ActorCritic,
    optimizer: torch.optim.Optimizer,
    steps: list[StepRecord],
    cfg: PPOConfig,
    generator: torch.Generator,
    forward=None,
    batch_of=collate,
    split: Split | None = None,
) -> dict[str, float]:
    """Clipped-surrogate PPO epochs over minibatches of decision steps (all agents of a step
    stay together, so one batched graph forward serves them). `forward` is the model or its
    compiled form, (batch) -> (logits, values, extras); `batch_of` makes a minibatch's input of
    its steps' `graph` entries (a batched graph; Yan (PPO): its agents' observations stacked).
    `split` times its sections (collate, forward, backward, optimizer step)."""
    forward = model if forward is None else forward
    timed = split or untimed
    names = ("policy_loss", "value_loss", "entropy", "approx_kl", "clipfrac", "explained_variance")
    n = len(steps)
    if n == 0:  # no agent acted in the update's episodes: nothing to learn from
        return {f"losses/{k}": float("nan") for k in names}
    model.train()
    stats: dict[str, list[float]] = {k: [] for k in ("pg", "v", "ent", "kl", "clip")}
    mb_count = min(cfg.minibatches, n)
    graphs = [r.graph for r in steps]
    for _ in range(cfg.update_epochs):
        perm = torch.randperm(n, generator=generator).tolist()
        for mb in np.array_split(np.array(perm), mb_count):
            with timed("collate"):
                recs = [steps[i] for i in mb]
                batch = batch_of([graphs[i] for i in mb])
                actions = torch.as_tensor(np.concatenate([r.actions for r in recs]), dtype=torch.long)
                old_logp = torch.as_tensor(np.concatenate([r.logprobs for r in recs]), dtype=torch.float32)
                adv = torch.as_tensor(np.concatenate([r.advantages for r in recs]), dtype=torch.float32)
                ret = torch.as_tensor(np.concatenate([r.returns for r in recs]), dtype=torch.float32)
            with timed("forward"):
                logits, value, _ = forward(batch)
                dist = torch.distributions.Categorical(logits=logits)
                new_logp, entropy = dist.log_prob(actions), dist.entropy()
                logratio = new_logp - old_logp
                ratio = logratio.exp()
                with torch.no_grad():
                    approx_kl = ((ratio - 1) - logratio).mean()
                    clipfrac = ((ratio - 1.0).abs() > cfg.clip_coef).float().mean()
                if cfg.norm_adv and adv.numel() > 1:
                    adv = (adv - adv.mean()) / (adv.std() + 1e-8)
                clipped = torch.clamp(ratio, 1 - cfg.clip_coef, 1 + cfg.clip_coef)
                pg_loss = torch.max(-adv * ratio, -adv * clipped).mean()
                v_loss = 0.5 * ((value - ret) ** 2).mean()
                ent = entropy.mean()
                loss = pg_loss - cfg.ent_coef * ent + cfg.vf_coef * v_loss
            with timed("backward"):
                optimizer.zero_grad()
                loss.backward()
                torch.nn.utils.clip_grad_norm_(model.parameters(), cfg.max_grad_norm)
            with timed("optimizer step"):
                optimizer.step()
            for k, val in zip(stats, (pg_loss, v_loss, ent, approx_kl, clipfrac), strict=True):
                stats[k].append(float(val.detach()))
    values = np.concatenate([r.values for r in steps])
    returns = np.concatenate([r.returns for r in steps])
    var = np.var(returns)
    return {
        "losses/greedy_change": greedy_change(steps, forward, batch_of, mb_count),
        "losses/policy_loss": float(np.mean(stats["pg"])),
        "losses/value_loss": float(np.mean(stats["v"])),
        "losses/entropy": float(np.mean(stats["ent"])),
        "losses/approx_kl": float(np.mean(stats["kl"])),
        "losses/clipfrac": float(np.mean(stats["clip"])),
        "losses/explained_variance": float(1 - np.var(returns - values) / var) if var > 0 else float("nan"),
    }


def greedy_change(steps: list[StepRecord], forward, batch_of, chunks: int) -> float:
    """The share of the update's decisions whose greedy action (the argmax) the update changed:
    the rollout's policy (`StepRecord.greedy`) against the updated one, on the same steps (one
    forward pass in `chunks` batches). The plateau test's measure of a policy that has settled
    (hgrl/learn/plateau.py); nan where a record lacks its greedy action."""
    if not steps or any(r.greedy is None for r in steps):
        return float("nan")
    before = np.concatenate([r.greedy for r in steps])
    after = []
    for chunk in np.array_split(np.arange(len(steps)), chunks):  # with gradients: the compiled
        # update's graph as it was traced (no_grad would compile a second one)
        after.append(forward(batch_of([steps[i].graph for i in chunk]))[0].detach().argmax(-1).numpy())
    return float((np.concatenate(after) != before).mean())
