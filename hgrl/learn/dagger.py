"""`hgrl_planner`: HGRL's network taught by the lookahead planner with DAgger (Ross, Gordon and
Bagnell, 2011), then trained by PPO from there.

The first `hgrl_planner.imitation_updates` updates imitate. Each decision step of their training
episodes runs in `PlannerEnv` (its lookahead in a second libsumo process) and is labelled, agent
by agent, with the joint action the planner would execute from that true state
(`hgrl.baselines.planner.choose`: a lookahead where there is something to branch on, else the
resolver's own action, every agent Go). The action executed is the planner's in the first
`hgrl_planner.planner_updates` updates (DAgger's beta = 1) and the student's, sampled from its
policy, after (beta = 0). The labelled steps are aggregated over the imitation updates (the DAgger
dataset, part of the learner's state, so a resumed run replays exactly), and each imitation
update trains on the whole of it: the actor by cross-entropy of its logits to the labels, the
critic by the squared error to the observed discounted returns, over minibatches and epochs with
PPO's optimizer, so PPO starts from the student with a fitted critic.

The updates after are `PPOLearner`'s own, on episodes in `IntersectionEnv`, counted from 0 (its
learning-rate schedule, cap `ppo.max_iterations` and plateau test apply to them unchanged). The phase of an episode is
read from its job's update (`EpisodeJob.iteration`), so jobs stay a pure function of (seed,
update).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from hgrl.baselines.planner import choose, holdable_movements
from hgrl.config import Config, ConfigError, HgrlPlannerConfig, PPOConfig
from hgrl.env.lookahead import PlannerEnv
from hgrl.env.reward import REWARD_TERMS
from hgrl.env.state import STOP
from hgrl.graph import collate
from hgrl.learn.jobs import EpisodeJob, play
from hgrl.learn.ppo import PPOLearner, RolloutCollector, add_advantages, run_ppo_episode
from hgrl.model import ActorCritic, ModelDims

# The columns of a PPO update's log entry (`PPOLearner.update`), in its order: an imitation
# update's entry has them too (NaN where PPO's quantity has no meaning there) and a PPO update's
# has the imitation columns as NaN, so every row of a training log has the same columns.
PPO_COLUMNS = (
    "charts/episodic_return",
    *(f"reward/{k}" for k in REWARD_TERMS),
    "losses/policy_loss",
    "losses/value_loss",
    "losses/entropy",
    "losses/approx_kl",
    "losses/clipfrac",
    "losses/explained_variance",
    "losses/greedy_change",
    "charts/learning_rate",
)
IMITATION_COLUMNS = (
    "losses/imitation_loss",  # the cross-entropy to the labels, mean over the update's minibatches
    "imitation/agreement",  # share of the update's labelled decisions whose greedy student action is the label
    "imitation/stop_agreement",  # the same over the Stop labels only (the planner's holds)
    "imitation/stop_labels",  # share of the update's labels that are Stop
    "imitation/branched",  # decision steps the planner simulated ahead in the update's episodes
    "imitation/candidates",  # candidates it simulated (one fresh SUMO each, planner.horizon_s ahead)
    "imitation/holds",  # branched steps whose best candidate holds a movement back
    "imitation/planner_acts",  # 1: the planner's actions were executed (beta = 1), 0: the student's
    "imitation/dataset_steps",  # decision steps in the aggregated dataset after the update
)


@dataclass(frozen=True, eq=False)
class LabelledStep:
    """One decision step of an imitation episode, as the DAgger dataset keeps it (agents in node order)."""

    graph: dict[str, np.ndarray]  # the step's graph in its sparse form (StepGraph.arrays)
    labels: np.ndarray  # (A,) int64: the planner's action per agent
    returns: np.ndarray  # (A,) float64: each agent's discounted return from the step, x ppo.reward_scale


class ImitationCollector(RolloutCollector):
    """Samples and records the student as `RolloutCollector` does, and labels each step with the
    planner's joint action from the same state; executes the planner's action (`planner_acts`)
    or the student's."""

    env_class = PlannerEnv

    def __init__(
        self, model: ActorCritic, generator: torch.Generator, holdable: frozenset[str] | None, planner_acts: bool
    ):
        super().__init__(model, generator)
        self.holdable, self.planner_acts = holdable, planner_acts
        self.labels: list[np.ndarray] = []  # per step, parallel to `steps`
        self.branched = self.candidates = self.holds = 0

    def act(self, env: PlannerEnv) -> dict[str, int]:
        student = super().act(env)
        candidates, k = choose(env, self.holdable)
        if len(candidates) > 1:
            self.branched += 1
            self.candidates += len(candidates)
            self.holds += int(k != 0)
        planner = candidates[k]
        labels = np.array([planner[a] for a in self._pending.agents], dtype=np.int64)
        self.labels.append(labels)
        if not self.planner_acts:
            return student
        if len(candidates) > 1:
            env.record_choice(k)  # the row's planner columns count what was executed
        self._pending.actions = labels
        return planner


def run_dagger_episode(
    cfg: Config, model: ActorCritic, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """One training episode of `hgrl_planner`: PPO's (`run_ppo_episode`) after the imitation
    updates; in them, the labelled steps (`ImitationCollector`) with each agent's observed
    discounted return (GAE with lambda 1, bootstrapped where the episode cut the agent)."""
    h = cfg.hgrl_planner
    if job.iteration >= h.imitation_updates:
        return run_ppo_episode(cfg, model, intersection, penetration, job, scenario_dir)
    collector = ImitationCollector(
        model,
        torch.Generator().manual_seed(job.sample_seed),
        holdable_movements(cfg, intersection, scenario_dir),
        planner_acts=job.iteration < h.planner_updates,
    )
    row = play(cfg, collector, intersection, penetration, job, scenario_dir)
    p = cfg.ppo
    returns = add_advantages(collector.steps, collector.bootstrap, p.gamma, 1.0, p.reward_scale)
    steps = [
        LabelledStep(s.graph, labels, s.returns) for s, labels in zip(collector.steps, collector.labels, strict=True)
    ]
    terms = [s.terms for s in collector.steps]
    return {
        "steps": steps,
        "terms": np.concatenate(terms) if terms else np.zeros((0, len(REWARD_TERMS))),
        "agent_returns": returns,
        "metrics": row,
        "decisions": sum(len(s.agents) for s in collector.steps),
        "rewards": [x for s in collector.steps for x in s.rewards],
        "branched": collector.branched,
        "candidates": collector.candidates,
        "holds": collector.holds,
    }


def _weighted_cross_entropy(logits: torch.Tensor, labels: torch.Tensor, stop_weight: float) -> torch.Tensor:
    """Mean cross-entropy of (A, 2) logits to (A,) labels, a Stop label counting `stop_weight`."""
    nll = -torch.log_softmax(logits, dim=-1).gather(1, labels[:, None]).squeeze(1)
    weight = torch.where(labels == STOP, stop_weight, 1.0).to(nll.dtype)
    return (weight * nll).sum() / weight.sum()


def _concat(steps: list[LabelledStep], name: str, dtype: torch.dtype) -> torch.Tensor:
    return torch.as_tensor(np.concatenate([getattr(s, name) for s in steps]), dtype=dtype)


def imitation_scores(model: ActorCritic, steps: list[LabelledStep], stop_weight: float) -> dict[str, float]:
    """The model on labelled steps, without learning: its imitation loss (the weighted
    cross-entropy), the share of decisions whose greedy action is the label (over all labels and
    over the Stop labels), and how much of the returns' variance its critic explains."""
    if not steps:
        return dict.fromkeys(("imitation_loss", "agreement", "stop_agreement", "explained_variance"), math.nan)
    logits, values = [], []
    with torch.no_grad():
        for k in range(0, len(steps), 256):  # batched graphs of at most 256 steps
            out, value, _ = model(collate([s.graph for s in steps[k : k + 256]]))
            logits.append(out)
            values.append(value)
    logits, value = torch.cat(logits), torch.cat(values).double()
    labels, returns = _concat(steps, "labels", torch.long), _concat(steps, "returns", torch.float64)
    hit = logits.argmax(-1) == labels
    stop = labels == STOP
    var = float(returns.var(unbiased=False))
    return {
        "imitation_loss": float(_weighted_cross_entropy(logits, labels, stop_weight)),
        "agreement": float(hit.double().mean()),
        "stop_agreement": float(hit[stop].double().mean()) if stop.any() else math.nan,
        "explained_variance": float(1 - (returns - value).var(unbiased=False) / var) if var > 0 else math.nan,
    }


def imitation_update(
    model: ActorCritic,
    optimizer: torch.optim.Optimizer,
    steps: list[LabelledStep],
    h: HgrlPlannerConfig,
    p: PPOConfig,
    generator: torch.Generator,
    forward=None,
) -> dict[str, float]:
    """`h.imitation_epochs` passes over the labelled steps in `h.imitation_minibatches`
    minibatches (a step's agents stay together, as in `ppo_update`): loss = the weighted
    cross-entropy of the policy's logits to the labels + `p.vf_coef` x the critic's squared error
    to the returns, gradients clipped at `p.max_grad_norm`. Means over the minibatches."""
    forward = model if forward is None else forward
    if not steps:
        return dict.fromkeys(("imitation_loss", "value_loss", "entropy"), math.nan)
    model.train()
    stats: dict[str, list[float]] = {"imitation_loss": [], "value_loss": [], "entropy": []}
    for _ in range(h.imitation_epochs):
        perm = torch.randperm(len(steps), generator=generator).tolist()
        for mb in np.array_split(np.array(perm), min(h.imitation_minibatches, len(steps))):
            recs = [steps[i] for i in mb]
            logits, value, _ = forward(collate([r.graph for r in recs]))
            labels = _concat(recs, "labels", torch.long)
            ce = _weighted_cross_entropy(logits, labels, h.stop_weight)
            v_loss = 0.5 * ((value - _concat(recs, "returns", torch.float32)) ** 2).mean()
            entropy = torch.distributions.Categorical(logits=logits).entropy().mean()
            optimizer.zero_grad()
            (ce + p.vf_coef * v_loss).backward()
            torch.nn.utils.clip_grad_norm_(model.parameters(), p.max_grad_norm)
            optimizer.step()
            for k, v in zip(stats, (ce, v_loss, entropy), strict=True):
                stats[k].append(float(v.detach()))
    return {k: float(np.mean(v)) for k, v in stats.items()}


def pack(steps: list[LabelledStep]) -> dict[str, torch.Tensor]:
    """The dataset as a few flat tensors (a checkpoint of thousands of small tensors would be
    thousands of archive records): per array, the concatenation and each step's shape."""
    if not steps:
        return {}
    out = {"labels": _concat(steps, "labels", torch.long), "returns": _concat(steps, "returns", torch.float64)}
    out["agents"] = torch.tensor([len(s.labels) for s in steps], dtype=torch.long)
    for key in steps[0].graph:
        arrays = [s.graph[key] for s in steps]
        out[f"graph/{key}"] = torch.from_numpy(np.concatenate([a.reshape(-1) for a in arrays]))
        out[f"shape/{key}"] = torch.tensor([a.shape for a in arrays], dtype=torch.long)
    return out


def unpack(packed: dict[str, torch.Tensor]) -> list[LabelledStep]:
    """`pack`'s inverse: the same arrays, dtypes and shapes."""
    if not packed:
        return []
    agents = packed["agents"].tolist()
    cuts = np.cumsum(agents)[:-1]
    labels = np.split(packed["labels"].numpy(), cuts)
    returns = np.split(packed["returns"].numpy(), cuts)
    graphs: list[dict[str, np.ndarray]] = [{} for _ in agents]
    for name in packed:
        if not name.startswith("graph/"):
            continue
        key = name.removeprefix("graph/")
        shapes = packed[f"shape/{key}"].tolist()
        flat = np.split(packed[name].numpy(), np.cumsum([math.prod(s) for s in shapes])[:-1])
        for g, a, shape in zip(graphs, flat, shapes, strict=True):
            g[key] = a.reshape(shape)
    return [LabelledStep(g, a, r) for g, a, r in zip(graphs, labels, returns, strict=True)]


class DaggerLearner(PPOLearner):
    """HGRL's actor-critic and PPO's optimizer: `hgrl_planner.imitation_updates` DAgger updates
    on the aggregated dataset, then `PPOLearner`'s updates (module docstring)."""

    def __init__(self, cfg: Config, dims: ModelDims, seed: int):
        # what the planner would refuse at the first episode, refused before any: a worker's
        # error would end the training with the worker's traceback, not this message
        if cfg.faults.observation_faults or cfg.faults.hdv_variability:
            raise ConfigError("faults: hgrl_planner is taught by the planner, which runs on the true state only")
        moves = cfg.planner.movements
        for x in cfg.hgrl_planner.intersections:
            if moves is not None and x not in moves:
                raise ConfigError(f"planner.movements: no movements for intersection {x}, where hgrl_planner is taught")
        super().__init__(cfg, "hgrl", dims, seed)
        self.imitation_updates = cfg.hgrl_planner.imitation_updates
        self.max_iterations += self.imitation_updates  # the PPO cap after them
        self.judged_from = self.imitation_updates  # the plateau test judges the PPO updates only
        self.dataset: list[LabelledStep] = []

    def update(self, results: list[dict], iteration: int) -> dict[str, float]:
        if iteration < self.imitation_updates:
            return self._imitate(results, iteration)
        stats = super().update(results, iteration - self.imitation_updates)
        unknown = [k for k in stats if k not in PPO_COLUMNS]
        if unknown:  # the log's columns are its first row's: an imitation row must have them
            raise RuntimeError(f"hgrl.learn.dagger.PPO_COLUMNS lacks PPO's log entries {unknown}")
        return {**dict.fromkeys(PPO_COLUMNS, math.nan), **stats, **dict.fromkeys(IMITATION_COLUMNS, math.nan)}

    def _imitate(self, results: list[dict], iteration: int) -> dict[str, float]:
        h, p = self.cfg.hgrl_planner, self.cfg.ppo
        new = [s for r in results for s in r["steps"]]
        threads = torch.get_num_threads()
        torch.set_num_threads(p.torch_threads)  # compiled kernels sum in an order set by the thread count
        try:
            before = imitation_scores(self.net, new, h.stop_weight)  # the student that visited them
            self.dataset.extend(new)
            for group in self.optimizer.param_groups:
                group["lr"] = h.learning_rate
            # seeded apart from the PPO updates' draws (PPOLearner.update: seed * 1_000_003 + update)
            generator = torch.Generator().manual_seed(self.seed * 1_000_003 + 500_000 + iteration)
            stats = imitation_update(self.net, self.optimizer, self.dataset, h, p, generator, forward=self.forward)
            after = imitation_scores(self.net, self.dataset, h.stop_weight)
        finally:
            torch.set_num_threads(threads)
        terms = np.concatenate([r["terms"] for r in results]) if results else np.zeros((0, len(REWARD_TERMS)))
        returns = [x for r in results for x in r["agent_returns"]]
        labels = np.concatenate([s.labels for s in new]) if new else np.zeros(0, dtype=np.int64)
        row = dict.fromkeys(PPO_COLUMNS, math.nan)
        row.update(
            {
                "charts/episodic_return": float(np.mean(returns)) if returns else math.nan,
                **{
                    f"reward/{k}": float(terms[:, i].mean()) if len(terms) else math.nan
                    for i, k in enumerate(REWARD_TERMS)
                },
                "losses/value_loss": stats["value_loss"],
                "losses/entropy": stats["entropy"],
                "losses/explained_variance": after["explained_variance"],
                "charts/learning_rate": h.learning_rate,
                "losses/imitation_loss": stats["imitation_loss"],
                "imitation/agreement": before["agreement"],
                "imitation/stop_agreement": before["stop_agreement"],
                "imitation/stop_labels": float((labels == STOP).mean()) if len(labels) else math.nan,
                "imitation/branched": sum(r["branched"] for r in results),
                "imitation/candidates": sum(r["candidates"] for r in results),
                "imitation/holds": sum(r["holds"] for r in results),
                "imitation/planner_acts": int(iteration < h.planner_updates),
                "imitation/dataset_steps": len(self.dataset),
            }
        )
        return row

    def state_dict(self) -> dict:
        return {**super().state_dict(), "dataset": pack(self.dataset)}

    def load_state_dict(self, state: dict) -> None:
        super().load_state_dict(state)
        self.dataset = unpack(state["dataset"])
