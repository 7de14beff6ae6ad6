"""Training episodes in worker subprocesses, one libsumo each, for every learned method."""

from __future__ import annotations

import multiprocessing as mp
import tempfile
from dataclasses import dataclass
from pathlib import Path

import torch
from torch import nn

from hgrl import config as config_mod
from hgrl.config import Config
from hgrl.model import ActorCritic, ModelDims


@dataclass(frozen=True)
class EpisodeJob:
    seed: int  # scenario seed: SUMO, arrivals and the CAV draw
    demand_vph: float
    sample_seed: int  # the policy's action sampling / exploration
    epsilon: float = 0.0  # exploration rate of the value-based learners


def play(cfg: Config, collector, intersection: str, penetration: float, job: EpisodeJob, scenario_dir: Path) -> dict:
    """Run one training episode (horizon ppo.horizon_s) with a recording controller; its metrics row."""
    from hgrl.run import run_episode  # noqa: PLC0415  (run imports the controllers)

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
    return row


def build_network(cfg: Config, method: str, dims: ModelDims) -> nn.Module:
    if method == "wang":
        from hgrl.baselines.wang import DuelingQNetwork  # noqa: PLC0415

        return DuelingQNetwork(dims.obs_dim, tuple(cfg.wang.hidden))
    if method == "yan":
        from hgrl.baselines.yan import PolicyMLP  # noqa: PLC0415

        return PolicyMLP(dims.obs_dim, tuple(cfg.yan.hidden), len(cfg.yan.accelerations))
    return ActorCritic(method, dims)


def run_training_episode(
    cfg: Config,
    net: nn.Module,
    method: str,
    intersection: str,
    penetration: float,
    job: EpisodeJob,
    scenario_dir: Path,
) -> dict:
    if method == "wang":
        from hgrl.dqn import run_dqn_episode  # noqa: PLC0415

        return run_dqn_episode(cfg, net, intersection, penetration, job, scenario_dir)
    if method == "yan":
        from hgrl.pg import run_pg_episode  # noqa: PLC0415

        return run_pg_episode(cfg, net, intersection, penetration, job, scenario_dir)
    from hgrl.ppo import run_ppo_episode  # noqa: PLC0415

    return run_ppo_episode(cfg, net, intersection, penetration, job, scenario_dir)


def _worker(conn, cfg_dict: dict, method: str, dims: ModelDims, intersection: str, penetration: float) -> None:
    torch.set_num_threads(1)
    cfg = config_mod.from_dict(cfg_dict)
    net = build_network(cfg, method, dims)
    net.eval()
    with tempfile.TemporaryDirectory() as tmp:
        while True:
            msg = conn.recv()
            if msg is None:
                return
            state, jobs = msg
            net.load_state_dict(state)
            conn.send([run_training_episode(cfg, net, method, intersection, penetration, j, Path(tmp)) for j in jobs])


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

    def run(self, model: nn.Module, jobs: list[EpisodeJob]) -> list[dict]:
        if self.n == 0:
            local = build_network(self.cfg, self.method, self.dims)
            local.load_state_dict(model.state_dict())
            local.eval()
            return [
                run_training_episode(
                    self.cfg, local, self.method, self.intersection, self.penetration, j, Path(self._tmp.name)
                )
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
