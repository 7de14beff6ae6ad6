"""The episodes of one training update, as pure functions of (seed, iteration)."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from hgrl.config import Config
from hgrl.episode import Controller, run_episode

# Training episodes use scenario seeds far from the evaluation seeds (0-9999).
TRAIN_SEED_BASE = 1_000_000


@dataclass(frozen=True)
class EpisodeJob:
    seed: int  # scenario seed: SUMO, arrivals and the CAV draw
    demand_vph: float
    sample_seed: int  # the policy's action sampling / exploration
    epsilon: float = 0.0  # exploration rate of the value-based learners
    iteration: int = 0  # the update it belongs to (a learner with phases, hgrl.learn.dagger, reads it)


def episode_jobs(cfg: Config, intersection: str, seed: int, iteration: int, epsilon: float = 0.0) -> list[EpisodeJob]:
    """The episodes of one update: a pure function of (seed, iteration), so a resumed run
    replays exactly what an uninterrupted one would. The demand level of each episode is drawn
    from the intersection's demand set (SPEC section 6), or the network's (hgrl.network)."""
    n = cfg.ppo.episodes_per_update  # not the worker count: adding workers changes no result
    levels = cfg.demand_levels(intersection)
    jobs = []
    for k in range(n):
        rng = np.random.default_rng([seed, iteration, k])
        jobs.append(
            EpisodeJob(
                seed=TRAIN_SEED_BASE + seed * 100_000 + iteration * n + k,
                demand_vph=float(levels[rng.integers(len(levels))]),
                sample_seed=int(rng.integers(2**31)),
                epsilon=epsilon,
                iteration=iteration,
            )
        )
    return jobs


def play(
    cfg: Config, collector: Controller, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path
) -> dict:
    """Run one training episode (horizon ppo.horizon_s) with a recording controller; its metrics row."""
    row, _ = run_episode(
        cfg,
        collector,
        intersection,
        job.demand_vph,
        penetration,
        job.seed,
        horizon_s=cfg.ppo.horizon_s,
        scenario_dir=scenario_dir,
        ssm=False,  # the safety measures are for evaluation; training needs its speed
    )
    return row
