"""Training episodes in worker subprocesses or Ray actors (`runtime.backend`), one libsumo
each, for every learned method."""

from __future__ import annotations

import shutil
import tempfile
from pathlib import Path

import torch
from torch import nn

from hgrl import config as config_mod
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob
from hgrl.learn.registry import METHODS, TrainingEpisode
from hgrl.model import ActorCritic, ModelDims
from hgrl.ray_pool import ActorPool
from hgrl.sim import worker_context


def _network(cfg: Config, method: str, dims: ModelDims) -> nn.Module:
    """The method's network for acting in training episodes; with `ppo.compile` an actor-critic's
    one-graph acting path is compiled (at its first step, in the process that steps; a network's
    junctions, acting as one batch, stay on the eager batched path)."""
    net = METHODS[method].network(cfg, dims)
    net.eval()
    if cfg.ppo.compile and isinstance(net, ActorCritic):
        net.compile_acting()
    return net


def _worker(conn, cfg_dict: dict, method: str, dims: ModelDims, intersection: str, penetration: float, episode) -> None:
    torch.set_num_threads(1)
    cfg = config_mod.from_dict(cfg_dict)
    net = _network(cfg, method, dims)
    episode = episode or METHODS[method].episode
    with tempfile.TemporaryDirectory() as tmp:
        while True:
            msg = conn.recv()
            if msg is None:
                return
            state, jobs = msg
            net.load_state_dict(state)
            conn.send([episode(cfg, net, intersection, penetration, j, Path(tmp)) for j in jobs])


# The Ray actor's side of `_worker`: its state is (cfg, network, episode, ...) built once, and each
# call loads the weights and runs its share of the jobs.
def _actor_setup(cfg_dict: dict, method: str, dims: ModelDims, intersection: str, penetration: float, episode) -> tuple:
    torch.set_num_threads(1)
    cfg = config_mod.from_dict(cfg_dict)
    episode = episode or METHODS[method].episode
    return cfg, _network(cfg, method, dims), episode, intersection, penetration, tempfile.mkdtemp()


def _actor_run(state: tuple, weights: dict, jobs: list[EpisodeJob]) -> list[dict]:
    cfg, net, episode, intersection, penetration, tmp = state
    net.load_state_dict(weights)
    return [episode(cfg, net, intersection, penetration, j, Path(tmp)) for j in jobs]


def _actor_teardown(state: tuple) -> None:
    shutil.rmtree(state[-1], ignore_errors=True)


class RolloutWorkers:
    """Episodes in worker subprocesses or Ray actors (libsumo holds one simulation per process),
    or in this process with `workers=0`. Worker w runs `jobs[w::workers]` on either backend;
    results come back in job order, whatever finishes first. `episode`: the training episode of
    another site than an intersection (None: the method's, `Method.episode`)."""

    def __init__(
        self,
        cfg: Config,
        method: str,
        dims: ModelDims,
        intersection: str,
        penetration: float,
        episode: TrainingEpisode | None = None,
    ):
        self.cfg, self.method, self.dims = cfg, method, dims
        self.intersection, self.penetration = intersection, penetration
        self.episode = episode or METHODS[method].episode
        self.n = cfg.ppo.workers
        self.conns, self.procs = [], []
        self._tmp = tempfile.TemporaryDirectory()
        self.pool = None
        if cfg.runtime.backend == "ray" and self.n > 0:
            args = (cfg.to_dict(), method, dims, intersection, penetration, episode)
            self.pool = ActorPool(cfg.runtime, self.n, _actor_setup, args)
            return
        ctx = worker_context()
        for _ in range(self.n):
            parent, child = ctx.Pipe()
            # Not daemonic: a worker may start a process of its own (the planner's lookahead in
            # hgrl_planner's imitation episodes); `close` ends the workers.
            p = ctx.Process(
                target=_worker,
                args=(child, cfg.to_dict(), method, dims, intersection, penetration, episode),
                daemon=False,
            )
            p.start()
            self.conns.append(parent)
            self.procs.append(p)

    def run(self, model: nn.Module, jobs: list[EpisodeJob]) -> list[dict]:
        if self.n == 0:
            local = _network(self.cfg, self.method, self.dims)
            local.load_state_dict(model.state_dict())
            episode = self.episode
            tmp = Path(self._tmp.name)
            return [episode(self.cfg, local, self.intersection, self.penetration, j, tmp) for j in jobs]
        state = {k: v.detach().clone() for k, v in model.state_dict().items()}
        shares = [jobs[w :: self.n] for w in range(self.n)]
        if self.pool is not None:
            weights = self.pool.put(state)
            results = self.pool.get([self.pool.submit(w, _actor_run, weights, s) for w, s in enumerate(shares)])
            return self._in_job_order(results, len(jobs))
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
        return self._in_job_order(results, len(jobs))

    def _in_job_order(self, results: list[list[dict]], n_jobs: int) -> list[dict]:
        ordered: list[dict | None] = [None] * n_jobs
        for w, res in enumerate(results):
            for k, r in enumerate(res):
                ordered[w + k * self.n] = r
        return ordered

    def close(self) -> None:
        if self.pool is not None:
            self.pool.close(_actor_teardown)
            self.pool = None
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
