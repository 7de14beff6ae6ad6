"""Training episodes in worker subprocesses, one libsumo each, for every learned method."""

from __future__ import annotations

import tempfile
from pathlib import Path

import torch
from torch import nn

from hgrl import config as config_mod
from hgrl.config import Config
from hgrl.learn.jobs import EpisodeJob
from hgrl.learn.registry import METHODS
from hgrl.model import ModelDims
from hgrl.sim import worker_context


def _network(cfg: Config, method: str, dims: ModelDims) -> nn.Module:
    net = METHODS[method].network(cfg, dims)
    net.eval()
    return net


def _worker(conn, cfg_dict: dict, method: str, dims: ModelDims, intersection: str, penetration: float) -> None:
    torch.set_num_threads(1)
    cfg = config_mod.from_dict(cfg_dict)
    net = _network(cfg, method, dims)
    episode = METHODS[method].episode
    with tempfile.TemporaryDirectory() as tmp:
        while True:
            msg = conn.recv()
            if msg is None:
                return
            state, jobs = msg
            net.load_state_dict(state)
            conn.send([episode(cfg, net, intersection, penetration, j, Path(tmp)) for j in jobs])


class RolloutWorkers:
    """Episodes in worker subprocesses (libsumo holds one simulation per process), or in this
    process with `workers=0`. Results come back in job order, whatever finishes first."""

    def __init__(self, cfg: Config, method: str, dims: ModelDims, intersection: str, penetration: float):
        self.cfg, self.method, self.dims = cfg, method, dims
        self.intersection, self.penetration = intersection, penetration
        self.n = cfg.ppo.workers
        self.conns, self.procs = [], []
        self._tmp = tempfile.TemporaryDirectory()
        ctx = worker_context()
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
            local = _network(self.cfg, self.method, self.dims)
            local.load_state_dict(model.state_dict())
            episode = METHODS[self.method].episode
            tmp = Path(self._tmp.name)
            return [episode(self.cfg, local, self.intersection, self.penetration, j, tmp) for j in jobs]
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
