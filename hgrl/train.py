"""Train one shared policy (PPO for HGRL and its variants, DQN for Wang) for one intersection and rate."""

from __future__ import annotations

import argparse
import csv
import sys
import time
from pathlib import Path

import numpy as np
import torch
import torch_geometric

from hgrl import __version__, checkpoint, config, scenario
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.model import ModelDims
from hgrl.rollout import EpisodeJob, RolloutWorkers
from hgrl.variants import LEARNED

# Training episodes use scenario seeds far from the evaluation seeds (0-9999).
TRAIN_SEED_BASE = 1_000_000


def episode_jobs(cfg: Config, intersection: str, seed: int, iteration: int, epsilon: float = 0.0) -> list[EpisodeJob]:
    """The episodes of one update: a pure function of (seed, iteration), so a resumed run
    replays exactly what an uninterrupted one would. The demand level of each episode is drawn
    from the intersection's demand set (SPEC section 6)."""
    n = max(cfg.ppo.workers, 1) * cfg.ppo.episodes_per_worker
    levels = cfg.scenario.demand_vph[intersection]
    jobs = []
    for k in range(n):
        rng = np.random.default_rng([seed, iteration, k])
        jobs.append(
            EpisodeJob(
                seed=TRAIN_SEED_BASE + seed * 100_000 + iteration * n + k,
                demand_vph=float(levels[rng.integers(len(levels))]),
                sample_seed=int(rng.integers(2**31)),
                epsilon=epsilon,
            )
        )
    return jobs


def model_dims(cfg: Config, obs_dim: int) -> ModelDims:
    m = cfg.model
    return ModelDims(obs_dim, m.hidden_dim, m.attention_dim, m.fc_dim, m.top_k, m.gat_heads)


def obs_dim_of(cfg: Config, intersection: str, scenario_dir: str | Path, method: str = "hgrl") -> int:
    """Observation features of a method on an intersection."""
    net = scenario.build_network(cfg, intersection, signalized=False, out_dir=scenario_dir)
    n_moves = len(scenario.movements(net))
    if method == "yan":
        from hgrl import conflicts  # noqa: PLC0415

        names = [m.name for m in scenario.movements(net)]
        cmap = conflicts.conflict_map(conflicts.relation(cfg.env.conflict_source, net), names)
        return 4 + 4 * max(len(v) for v in cmap.values())
    return 3 * n_moves if method == "wang" else 4 + 2 * n_moves


def check_method_penetration(method: str, penetration: float, key: str = "--penetration") -> None:
    if method == "yan" and penetration != 1.0:
        raise ConfigError(
            f"{key}: the Yan baseline controls every vehicle and needs penetration 1.0, got {penetration}"
        )


def make_learner(cfg: Config, method: str, dims: ModelDims, seed: int):
    if method == "wang":
        from hgrl.dqn import DQNLearner  # noqa: PLC0415

        return DQNLearner(cfg, dims.obs_dim, seed)
    if method == "yan":
        from hgrl.pg import PGLearner  # noqa: PLC0415

        return PGLearner(cfg, dims.obs_dim, seed)
    from hgrl.ppo import PPOLearner  # noqa: PLC0415

    return PPOLearner(cfg, method, dims, seed)


def versions() -> dict[str, str]:
    return {
        "hgrl": __version__,
        "torch": str(torch.__version__),
        "torch_geometric": str(torch_geometric.__version__),
        "sumo": scenario.sumo_version(),
    }


def _write_log(path: Path, rows: list[dict]) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "w", newline="") as f:
            if rows:
                writer = csv.DictWriter(f, fieldnames=list(rows[0]))
                writer.writeheader()
                writer.writerows(rows)

    atomic_write(path, write)


def _comparable(cfg_dict: dict) -> dict:
    """The config of a run, less the budget (a finished run may be extended)."""
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in cfg_dict.items()}
    d["ppo"].pop("iterations", None)
    d["wang"].pop("iterations", None)
    d["yan"].pop("iterations", None)
    return d


def train(
    cfg: Config,
    intersection: str,
    penetration: float,
    method: str,
    seed: int,
    out: Path,
    scenario_dir: str | Path = "data/scenarios",
    log=print,
) -> dict:
    """Train (or resume) into `out`; returns the final checkpoint payload."""
    out.mkdir(parents=True, exist_ok=True)
    ckpt_path = out / checkpoint.FILE
    obs_dim = obs_dim_of(cfg, intersection, scenario_dir, method)
    dims = model_dims(cfg, obs_dim)
    torch.set_num_threads(cfg.ppo.torch_threads)
    learner = make_learner(cfg, method, dims, seed)
    budget = learner.iterations
    meta = {
        "method": method,
        "intersection": intersection,
        "penetration": penetration,
        "seed": seed,
        "obs_dim": obs_dim,
        "iterations": budget,
        "config": cfg.to_dict(),
        "versions": versions(),
    }
    start_it, rows, wall_s = 0, [], 0.0
    if ckpt_path.exists():
        payload = checkpoint.load(ckpt_path)
        old = payload["meta"]
        for key in ("method", "intersection", "penetration", "seed", "obs_dim"):
            if old[key] != meta[key]:
                raise ConfigError(f"--out: {out} holds a run with {key}={old[key]!r}, not {meta[key]!r}")
        if _comparable(old["config"]) != _comparable(meta["config"]):
            raise ConfigError(f"--out: {out} holds a run trained with other params; use another --out or remove it")
        learner.load_state_dict(payload["learner"])
        start_it, rows, wall_s = payload["iteration"], list(payload["log"]), payload["wall_s"]
        if start_it >= budget:
            log(f"{out}: already trained ({start_it} updates)")
            _write_log(out / checkpoint.LOG_FILE, rows)
            return payload
        log(f"{out}: resuming after update {start_it} of {budget}")

    workers = RolloutWorkers(cfg, method, dims, intersection, penetration)
    payload, session_s = {}, 0.0
    total_decisions = int(rows[-1]["global_step"]) if rows else 0
    total_episodes = int(rows[-1]["episodes"]) if rows else 0
    try:
        for it in range(start_it, budget):
            t0 = time.perf_counter()
            results = workers.run(learner.net, episode_jobs(cfg, intersection, seed, it, learner.epsilon(it)))
            t1 = time.perf_counter()
            stats = learner.update(results, it)
            t2 = time.perf_counter()
            total_decisions += sum(r["decisions"] for r in results)
            total_episodes += len(results)
            rewards = [x for r in results for x in r["rewards"]]
            episodes = [r["metrics"] for r in results]
            rows.append(
                {
                    "iteration": it + 1,
                    "global_step": total_decisions,
                    "episodes": total_episodes,
                    "charts/mean_reward": float(np.mean(rewards)) if rewards else float("nan"),
                    **stats,
                    **{
                        f"train/{k}": float(np.mean([m[k] for m in episodes]))
                        for k in ("demand_vph", "travel_time_s", "waiting_time_s", "override_rate")
                    },
                }
            )
            wall_s += t2 - t0
            payload = {
                "format": checkpoint.FORMAT,
                "meta": meta,
                "iteration": it + 1,
                "complete": it + 1 >= budget,
                "learner": learner.state_dict(),
                "log": rows,
                "wall_s": wall_s,
            }
            _write_log(out / checkpoint.LOG_FILE, rows)
            checkpoint.save_atomic(ckpt_path, payload)
            session_s += t2 - t0
            left = (budget - it - 1) * session_s / (it + 1 - start_it)
            r = rows[-1]
            losses = " ".join(f"{k.split('/')[1]} {v:.3g}" for k, v in r.items() if k.startswith("losses/"))
            log(
                f"update {it + 1}/{budget} | episodes {total_episodes} | decisions {total_decisions} | "
                f"reward {r['charts/mean_reward']:.3f} | travel {r['train/travel_time_s']:.1f} s | {losses} | "
                f"rollout {t1 - t0:.1f} s update {t2 - t1:.1f} s | left {left / 60:.1f} min"
            )
    finally:
        workers.close()
    return payload


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m hgrl.train", description=__doc__)
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument("--method", required=True, help=f"one of {', '.join(LEARNED)}")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out", type=Path, required=True, help="model folder (checkpoint + training log)")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/scenarios")
    args = p.parse_args(argv)
    try:
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        if args.method not in LEARNED:
            raise ConfigError(f"--method: unknown method {args.method!r} (one of {', '.join(LEARNED)})")
        if args.seed < 0:
            raise ConfigError(f"--seed: must be >= 0, got {args.seed}")
        check_method_penetration(args.method, args.penetration)
        if args.out.exists() and not args.out.is_dir():
            raise ConfigError(f"--out: {args.out} exists and is not a folder")
        cfg = config.load(args.params)
        start = time.perf_counter()
        payload = train(
            cfg,
            args.intersection,
            args.penetration,
            args.method,
            args.seed,
            args.out,
            args.scenario_dir,
            log=lambda s: print(s, flush=True),
        )
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"wrote {args.out} ({payload['iteration']} updates, {time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
