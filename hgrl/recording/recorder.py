"""Every evaluation episode inspectable offline: a rerun recording and an MCAP decision trace.

`EpisodeRecorder` watches an episode through `run_episode(..., observer=...)` and never acts on
it. Per decision step it assembles the decisions (observation, Go probability, value, chosen and
executed action, the resolver's reason, reward and its terms), the interaction graph with the
kept attention, and running metrics, and hands them to the writer process (`writer`), which
encodes the rerun recording (`rerun_log`) and the MCAP trace (`trace_writer`) beside the
episode; `trace_reader` reads a trace back. Both files carry the same
metadata: controller, checkpoint, scenario parameters, seed, versions. They are written beside
their target and renamed into place when the episode ends, so a path only ever holds a complete
file; a failed episode leaves nothing behind.
"""

from __future__ import annotations

import contextlib
import os
import socket
import urllib.parse
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np

from hgrl import __version__
from hgrl.config import Config, ConfigError
from hgrl.env.core import IntersectionEnv
from hgrl.episode import Controller, StepResult
from hgrl.graph import CONF, RELATIONS, build_graph
from hgrl.recording.steps import Nodes, RawStep, num
from hgrl.recording.writer import WriterProcess, WriterSpec
from hgrl.scenario import Scenario, sumo_version


def check_output(path: Path | None, suffix: str, overwrite: bool, key: str) -> None:
    """A clear error before the episode runs if `path` cannot be written."""
    if path is None:
        return
    if path.suffix != suffix:
        raise ConfigError(f"{key}: {path} must end in {suffix}")
    if path.is_dir():
        raise ConfigError(f"{key}: {path} is a directory")
    if path.exists() and not overwrite:
        raise ConfigError(f"{key}: {path} exists (pass --overwrite to replace it)")
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir() or not os.access(parent, os.W_OK):
        raise ConfigError(f"{key}: {parent} is not a writable folder")


def versions() -> dict[str, str]:
    out = {"hgrl": __version__, "sumo": sumo_version()}
    for dist in ("rerun-sdk", "mcap", "torch", "torch-geometric"):
        try:
            out[dist] = importlib_metadata.version(dist)
        except importlib_metadata.PackageNotFoundError:
            pass
    return out


def check_listening(url: str) -> None:
    """A clear error before the episode if nothing listens at a rerun URL (the rerun SDK would
    otherwise wait for the server for good when the recording is flushed)."""
    parts = urllib.parse.urlsplit(url)
    if parts.scheme not in ("rerun", "rerun+http", "rerun+https") or parts.hostname is None:
        raise ConfigError(f"--connect: {url!r} is not a rerun URL (such as rerun+http://127.0.0.1:9876/proxy)")
    port = parts.port or 9876
    try:
        socket.create_connection((parts.hostname, port), timeout=2.0).close()
    except OSError as err:
        raise ConfigError(
            f"--connect: nothing listens at {parts.hostname}:{port} ({err.strerror or err}); start a viewer "
            "(`rerun`) or a server (`rerun --serve-web` or `rerun --serve-grpc`) first"
        ) from None


class EpisodeRecorder:
    """Observer of one episode writing the rerun recording and/or the MCAP trace."""

    def __init__(
        self,
        cfg: Config,
        rrd: Path | None = None,
        mcap: Path | None = None,
        overwrite: bool = False,
        checkpoint: Path | None = None,
        connect: str | None = None,
    ):
        if rrd is None and mcap is None and connect is None:
            raise ConfigError("--record / --trace / --connect: give at least one output")
        if connect is not None:
            check_listening(connect)
        rrd = None if rrd is None else Path(rrd)
        mcap = None if mcap is None else Path(mcap)
        check_output(rrd, ".rrd", overwrite, "--record")
        check_output(mcap, ".mcap", overwrite, "--trace")
        if rrd is not None and mcap is not None and rrd.resolve() == mcap.resolve():
            raise ConfigError("--record / --trace: must be different files")
        self.cfg, self.rrd, self.mcap, self.checkpoint, self.connect = cfg, rrd, mcap, checkpoint, connect
        self._tmp: dict[Path, Path] = {}
        # Started now: the writer's imports run while the episode builds its scenario and warms up.
        self.writer: WriterProcess | None = WriterProcess()

    # -- episode hooks -------------------------------------------------------------------

    def begin(self, env: IntersectionEnv, controller: Controller, scn: Scenario) -> None:
        meta = {
            "controller": controller.name,
            "checkpoint": "" if self.checkpoint is None else str(self.checkpoint),
            **{k: str(v) for k, v in scn.params().items()},
            "conflict_source": self.cfg.env.conflict_source,
            "step_length_s": str(self.cfg.sumo.step_length_s),
            "decision_interval_s": str(self.cfg.env.decision_interval_s),
            **{f"version.{k}": v for k, v in versions().items()},
        }
        self.lanes = sorted({m.lane_id for m in env.moves})
        for path in (self.rrd, self.mcap):
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
                self._tmp[path] = path.with_name(f".{path.name}.partial")
        spec = WriterSpec(
            cfg=self.cfg,
            scn=scn,
            meta=meta,
            lanes=self.lanes,
            conflicts={m: sorted(foes) for m, foes in env.conflicts.items()},
            relations=RELATIONS,
            conflict_relation=CONF,
            rrd=None if self.rrd is None else self._tmp[self.rrd],
            mcap=None if self.mcap is None else self._tmp[self.mcap],
            connect=self.connect,
        )
        if self.writer is None:  # a second episode of the same recorder
            self.writer = WriterProcess()
        self.writer.open(spec)
        self._prepare(env)

    def step(self, env: IntersectionEnv, result: StepResult, controller: Controller) -> None:
        """Hand the step to the writer as references and arrays: the messages are built there."""
        _, rewards, _, _, infos = result
        acting = [a for a in self._agents if a in infos and "chosen" in infos[a]]
        last = controller.last
        if "input" in last and self._inp is not None:  # the policy's own nodes (with HDV nodes, more)
            self._inp = last["input"]
        arrays = last.get("graph")
        if arrays is None and self._inp is not None:
            arrays = build_graph(self._inp, env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=True).arrays()
        attention = None
        if "attention_edges" in last:
            attention = (last["attention_edges"].detach().numpy(), last["attention"].detach().numpy())
        raw = RawStep(
            time_s=self._time,
            agents=self._agents,
            acting=acting,
            infos={a: {k: infos[a].get(k) for k in _INFO_KEYS} for a in acting},
            rewards={a: float(rewards[a]) for a in acting},
            observations={a: self._obs[a] for a in acting},
            go_prob=_array(last.get("go_prob")),
            value=_array(last.get("value")),
            nodes=None if self._inp is None else self._nodes(self._inp),
            arrays={} if arrays is None else {k: v for k, v in arrays.items() if k.endswith(_EDGE_KEYS)},
            attention=attention,
            **self._state(self._snap),
        )
        self.writer.step(raw)
        self._prepare(env, result[0])

    def end(self, row: dict) -> None:
        final = {k: (num(v) if isinstance(v, float) else v) for k, v in row.items()}
        writer, self.writer = self.writer, None
        last = RawStep(self._time, [], [], {}, {}, {}, None, None, None, {}, None, **self._state(self._snap))
        try:
            writer.finish(final, last)
        except BaseException:
            self._remove_partials()
            raise
        for path in (self.mcap, self.rrd):
            if path is not None:
                os.replace(self._tmp.pop(path), path)

    def abort(self) -> None:
        """The episode failed: stop the writer and remove the partial files."""
        if self.writer is not None:
            self.writer.discard()
            self.writer = None
        self._remove_partials()

    def _remove_partials(self) -> None:
        for tmp in self._tmp.values():
            with contextlib.suppress(FileNotFoundError):
                tmp.unlink()
        self._tmp.clear()

    # -- state of the step about to be decided ----------------------------------------------

    def _prepare(self, env, obs: dict | None = None) -> None:
        """Remember what the next decision is made on: time, agents, observations, graph input.
        After a step the observations are those the step returned (the agents' next ones)."""
        self._time = float(env.snapshot.time_s)
        self._snap = env.snapshot
        self._agents = list(env.agents)
        if obs is None:
            obs = env.observations(self._agents) if self._agents else {}
        self._obs = obs
        self._inp = env.graph_input() if self._agents else None

    def _nodes(self, inp) -> Nodes:
        """The graph input's nodes, the HDVs among them marked (with graph.hdv_nodes)."""
        vehicles = self._snap.vehicles
        hdv = np.array([v in vehicles and not vehicles[v].is_cav for v in inp.ids], dtype=bool)
        return Nodes(inp.ids, inp.movements, inp.xy_m, inp.agent, hdv)

    @staticmethod
    def _state(snap) -> dict:
        """What the metrics and the map need of a snapshot: every vehicle, the lanes' queues."""
        states = list(snap.vehicles.values())
        xy = np.array([(st.x_m, st.y_m) for st in states], dtype=np.float64).reshape(-1, 2)
        speeds = np.array([st.speed_mps for st in states], dtype=np.float64)
        return {
            "vehicles": (list(snap.vehicles), xy, [st.is_cav for st in states], speeds),
            "queue_veh": dict(snap.queue_veh),
            "queue_wait_s": dict(snap.queue_wait_s),
        }


_EDGE_KEYS = (".edge_index", ".edge_attr")  # what the trace's graph message holds of the graph
_INFO_KEYS = ("movement", "chosen", "executed", "override", "released", "reward_terms")


def _array(out) -> np.ndarray | None:
    """A policy output (torch tensor) as numpy, for the writer (which has no torch)."""
    return None if out is None else out.detach().numpy()
