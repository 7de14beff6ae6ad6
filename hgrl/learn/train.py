"""Train one shared policy of a learned method (its registry entry's learner) for one
intersection and CAV penetration rate, until its plateau (hgrl.learn.plateau) or its learner's
cap: resumable, one checkpoint and log row per update."""

from __future__ import annotations

import csv
import time
from importlib import metadata
from pathlib import Path

import numpy as np
import torch

from hgrl import __version__, checkpoint, scenario
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.learn import plateau
from hgrl.learn.jobs import episode_jobs
from hgrl.learn.registry import METHODS, TrainingEpisode, obs_dim_of
from hgrl.learn.rollout import RolloutWorkers
from hgrl.model import ModelDims


def versions() -> dict[str, str]:
    return {
        "hgrl": __version__,
        "torch": str(torch.__version__),
        # its installed version, read without importing it here: imported first, PyG would import
        # torch._dynamo (2.3 s of a training stage's start-up) that hgrl.model's import avoids
        "torch_geometric": metadata.version("torch_geometric"),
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
    """The config of a run, less what a resumed run may change: the list of the study's training
    seeds (a run is one of them), `train.stop_at_plateau` (whether to go on past the plateau:
    neither the updates nor the plateau flags depend on it) and the learners' caps (the run's own
    cap is compared on its own: PPO's learning rate is annealed over it, see `train`)."""
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in cfg_dict.items()}
    for section in d.values():
        if isinstance(section, dict):
            section.pop("max_iterations", None)
    d["train"].pop("seeds", None)
    d["train"].pop("stop_at_plateau", None)
    return d


def _policy(payload: dict, cfg: Config, method: str, dims: ModelDims) -> dict:
    """The policy file of a checkpoint payload: a complete run ships the weights its method
    chooses (`Method.ship`: Wang's in float16 where that changes no greedy action), an
    unfinished one (refused by evaluation) the learner's own."""
    weights = METHODS[method].ship(cfg, dims, payload["learner"]) if payload["complete"] else None
    return checkpoint.policy_of(payload, weights)


def training_config(cfg: Config, method: str, site: str | None = None) -> Config:
    """The params a run of `method` trains with: its registry entry's (`Method.configure`), the
    training drain (`ppo.drain_s`: an episode whose policy holds vehicles would otherwise run
    the whole evaluation drain), and without the hold bound unless `train.hold_bound` (the
    bound is then a shield of evaluation: trained with it, a policy learns to Stop and be
    released, see params.yaml); with `site`, the params narrowed to it (`Config.for_site`)."""
    cfg = METHODS[method].configure(cfg).replace("episode", drain_max_s=cfg.ppo.drain_s)
    cfg = cfg.for_site(site) if site is not None else cfg
    return cfg if cfg.train.hold_bound else cfg.replace("env", max_hold_s=0.0)


def train(
    cfg: Config,
    intersection: str,
    penetration: float,
    method: str,
    seed: int,
    out: Path,
    scenario_dir: str | Path = "data/scenarios",
    log=print,
    episode: TrainingEpisode | None = None,
    obs_dim: int | None = None,
) -> dict:
    """Train (or resume) into `out`; returns the final checkpoint payload. `intersection` is the
    run's site; another site than an intersection (a network, hgrl.network.learn) brings its
    training `episode` and its `obs_dim` (default: the method's on the intersection)."""
    cfg = training_config(cfg, method, intersection)
    out.mkdir(parents=True, exist_ok=True)
    ckpt_path = out / checkpoint.FILE
    obs_dim = obs_dim_of(cfg, method, intersection, scenario_dir) if obs_dim is None else obs_dim
    dims = ModelDims.from_config(cfg, obs_dim)
    torch.set_num_threads(cfg.ppo.torch_threads)
    learner = METHODS[method].learner(cfg, dims, seed)
    cap = learner.max_iterations
    # Wang's epsilon once decayed: it reaches its floor within train.min_updates (config.check_budgets)
    floor = learner.epsilon(max(cap, cfg.train.min_updates))
    meta = {
        "method": method,
        "intersection": intersection,
        "penetration": penetration,
        "seed": seed,
        "obs_dim": obs_dim,
        "iterations": cap,
        "config": cfg.to_dict(),
        "versions": versions(),
    }
    start_it, rows = 0, []
    if ckpt_path.exists():
        payload = checkpoint.load(ckpt_path)
        old = payload["meta"]
        for key in ("method", "intersection", "penetration", "seed", "obs_dim"):
            if old[key] != meta[key]:
                raise ConfigError(f"--out: {out} holds a run with {key}={old[key]!r}, not {meta[key]!r}")
        if _comparable(old["config"]) != _comparable(meta["config"]):
            raise ConfigError(f"--out: {out} holds a run trained with other params; use another --out or remove it")
        start_it, rows = payload["iteration"], list(payload["log"])
        reached = plateau.first_plateau(rows)
        at_plateau = cfg.train.stop_at_plateau and reached is not None
        # A run that stopped at its plateau is complete under any cap that would have let it run
        # that far: the cap did not end it. Any other run is the run of its own cap.
        if old["iterations"] != cap and not (at_plateau and start_it <= cap):
            raise ConfigError(
                f"--out: {out} holds a run of {learner.cap_key} {old['iterations']}, not {cap} (the schedules span "
                "the cap: another cap is another run); use another --out or remove it"
            )
        if at_plateau or start_it >= cap:
            how = f", at its plateau (update {reached})" if at_plateau else ""
            log(f"{out}: already trained ({start_it} updates{how})")
            if not payload["complete"]:  # trained past its plateau with stop_at_plateau off, asked now with it on
                payload = {**payload, "complete": True}
                checkpoint.save_atomic(ckpt_path, payload)
            _write_log(out / checkpoint.LOG_FILE, rows)
            checkpoint.save_atomic(out / checkpoint.POLICY_FILE, _policy(payload, cfg, method, dims))
            return payload
        learner.load_state_dict(payload["learner"])
        log(f"{out}: resuming after update {start_it} of at most {cap}")

    workers = RolloutWorkers(cfg, method, dims, intersection, penetration, episode)
    payload, session_s = {}, 0.0
    total_decisions = int(rows[-1]["global_step"]) if rows else 0
    total_episodes = int(rows[-1]["episodes"]) if rows else 0
    try:
        for it in range(start_it, cap):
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
                        for k in (
                            "demand_vph",
                            "travel_time_s",
                            "waiting_time_s",
                            "n_unfinished",
                            "override_rate",
                            "hold_releases",
                        )
                    },
                }
            )
            rows[-1].update(plateau.assess(rows[learner.judged_from :], cfg.train, learner.plateau_kind, floor))
            at_plateau = bool(rows[-1][plateau.FLAG])
            stop = it + 1 >= cap or (cfg.train.stop_at_plateau and at_plateau)
            payload = {
                "format": checkpoint.FORMAT,
                "meta": meta,
                "iteration": it + 1,
                "complete": stop,
                "learner": learner.state_dict(),
                "log": rows,  # no wall time: a retrained checkpoint is byte-identical to the first
            }
            _write_log(out / checkpoint.LOG_FILE, rows)
            checkpoint.save_atomic(ckpt_path, payload)
            checkpoint.save_atomic(out / checkpoint.POLICY_FILE, _policy(payload, cfg, method, dims))
            session_s += t2 - t0
            left = (cap - it - 1) * session_s / (it + 1 - start_it)  # at most: to the cap
            r = rows[-1]
            losses = " ".join(f"{k.split('/')[1]} {v:.3g}" for k, v in r.items() if k.startswith("losses/"))
            log(
                f"update {it + 1}/{cap} | episodes {total_episodes} | decisions {total_decisions} | "
                f"reward {r['charts/mean_reward']:.3f} | travel {r['train/travel_time_s']:.1f} s | {losses} | "
                f"rollout {t1 - t0:.1f} s update {t2 - t1:.1f} s | left at most {left / 60:.1f} min"
                + ((" | plateau: stopping" if stop else " | plateau") if at_plateau else "")
            )
            if stop:
                break
    finally:
        workers.close()
    return payload
