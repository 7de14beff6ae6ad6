"""Train one shared policy of a learned method (its registry entry's learner) for one
intersection and CAV penetration rate: resumable, one checkpoint and log row per update."""

from __future__ import annotations

import csv
import time
from pathlib import Path

import numpy as np
import torch
import torch_geometric

from hgrl import __version__, checkpoint, scenario
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError, TrainConfig
from hgrl.learn.jobs import episode_jobs
from hgrl.learn.registry import METHODS, obs_dim_of
from hgrl.learn.rollout import RolloutWorkers
from hgrl.model import ModelDims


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
    """The config of a run, less the budget and its stopping rule (a finished run may be
    extended) and the list of the study's training seeds (a run is one of them)."""
    d = {k: dict(v) if isinstance(v, dict) else v for k, v in cfg_dict.items()}
    d["ppo"].pop("iterations", None)
    d["wang"].pop("iterations", None)
    d["yan"].pop("iterations", None)
    d.pop("train", None)
    return d


def plateaued(rows: list[dict], cfg: TrainConfig, exploring: bool = False) -> bool:
    """Whether the run has reached its plateau (see config.TrainConfig): between its last two
    windows of updates, the mean reward per decision (the training curve's return) moved by no
    more than `plateau_return_tol` of its magnitude or than the windows' noise (twice the
    standard error of the difference of their means: training episodes draw their demand level,
    so the curve is noisy), and the mean policy entropy by no more than `plateau_entropy_tol`
    nats. Never while a value-based learner is still `exploring`."""
    w = cfg.plateau_window
    if exploring or len(rows) < 2 * w:
        return False
    returns = np.array([r["charts/mean_reward"] for r in rows[-2 * w :]], dtype=float)
    before, after = returns[:w], returns[w:]
    if not np.isfinite(returns).all():
        return False
    noise = 2.0 * np.sqrt((before.var(ddof=1) + after.var(ddof=1)) / w) if w > 1 else 0.0
    if abs(after.mean() - before.mean()) > max(cfg.plateau_return_tol * abs(before.mean()), noise):
        return False
    if "losses/entropy" not in rows[-1]:
        return True
    entropy = np.array([r["losses/entropy"] for r in rows[-2 * w :]], dtype=float)
    return bool(abs(entropy[w:].mean() - entropy[:w].mean()) <= cfg.plateau_entropy_tol)


def training_config(cfg: Config, method: str) -> Config:
    """The params a run of `method` trains with: its registry entry's (`Method.configure`), the
    training drain (`ppo.drain_s`: an episode whose policy holds vehicles would otherwise run
    the whole evaluation drain), and without the hold bound unless `train.hold_bound` (the
    bound is then a shield of evaluation: trained with it, a policy learns to Stop and be
    released, see params.yaml)."""
    cfg = METHODS[method].configure(cfg).replace("episode", drain_max_s=cfg.ppo.drain_s)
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
) -> dict:
    """Train (or resume) into `out`; returns the final checkpoint payload."""
    cfg = training_config(cfg, method)
    out.mkdir(parents=True, exist_ok=True)
    ckpt_path = out / checkpoint.FILE
    obs_dim = obs_dim_of(cfg, method, intersection, scenario_dir)
    dims = ModelDims.from_config(cfg, obs_dim)
    torch.set_num_threads(cfg.ppo.torch_threads)
    learner = METHODS[method].learner(cfg, dims, seed)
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
    start_it, rows = 0, []
    if ckpt_path.exists():
        payload = checkpoint.load(ckpt_path)
        old = payload["meta"]
        for key in ("method", "intersection", "penetration", "seed", "obs_dim"):
            if old[key] != meta[key]:
                raise ConfigError(f"--out: {out} holds a run with {key}={old[key]!r}, not {meta[key]!r}")
        if _comparable(old["config"]) != _comparable(meta["config"]):
            raise ConfigError(f"--out: {out} holds a run trained with other params; use another --out or remove it")
        learner.load_state_dict(payload["learner"])
        start_it, rows = payload["iteration"], list(payload["log"])
        if start_it >= budget or (cfg.train.stop_at_plateau and rows and rows[-1].get("plateau")):
            log(f"{out}: already trained ({start_it} updates)")
            _write_log(out / checkpoint.LOG_FILE, rows)
            checkpoint.save_atomic(out / checkpoint.POLICY_FILE, checkpoint.policy_of(payload))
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
                        for k in ("demand_vph", "travel_time_s", "waiting_time_s", "override_rate", "hold_releases")
                    },
                }
            )
            exploring = learner.epsilon(it) > learner.epsilon(budget - 1)
            rows[-1]["plateau"] = int(plateaued(rows, cfg.train, exploring))
            stop = it + 1 >= budget or (cfg.train.stop_at_plateau and bool(rows[-1]["plateau"]))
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
            checkpoint.save_atomic(out / checkpoint.POLICY_FILE, checkpoint.policy_of(payload))
            session_s += t2 - t0
            left = (budget - it - 1) * session_s / (it + 1 - start_it)
            r = rows[-1]
            losses = " ".join(f"{k.split('/')[1]} {v:.3g}" for k, v in r.items() if k.startswith("losses/"))
            log(
                f"update {it + 1}/{budget} | episodes {total_episodes} | decisions {total_decisions} | "
                f"reward {r['charts/mean_reward']:.3f} | travel {r['train/travel_time_s']:.1f} s | {losses} | "
                f"rollout {t1 - t0:.1f} s update {t2 - t1:.1f} s | left {left / 60:.1f} min"
                + (" | plateau: stopping" if stop and it + 1 < budget else "")
            )
            if stop:
                break
    finally:
        workers.close()
    return payload
