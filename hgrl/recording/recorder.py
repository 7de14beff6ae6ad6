"""Every evaluation episode inspectable offline: a rerun recording and an MCAP decision trace.

`EpisodeRecorder` watches an episode through `run_episode(..., observer=...)` and never acts on
it. Per decision step it assembles the decisions (observation, Go probability, value, chosen and
executed action, the resolver's reason, reward and its terms), the interaction graph with the
kept attention, and running metrics, and hands them to the rerun recording (`rerun_log`) and the
MCAP trace (`trace_writer`); `trace_reader` reads a trace back. Both files carry the same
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
from hgrl.recording.rerun_log import RerunLog
from hgrl.recording.trace_writer import TraceWriter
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


def _num(x) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if np.isfinite(x) else None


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
        self.rerun: RerunLog | None = None
        self.trace: TraceWriter | None = None
        self._tmp: dict[Path, Path] = {}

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
        self.decisions = 0
        self.overrides = 0
        for path in (self.rrd, self.mcap):
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
                self._tmp[path] = path.with_name(f".{path.name}.partial")
        if self.mcap is not None:
            self.trace = TraceWriter(self._tmp[self.mcap], meta)
        if self.rrd is not None or self.connect is not None:
            path = None if self.rrd is None else self._tmp[self.rrd]
            self.rerun = RerunLog(path, self.cfg, env, scn, meta, connect=self.connect)
        self._prepare(env)

    def step(self, env: IntersectionEnv, result: StepResult, controller: Controller) -> None:
        obs, rewards, _, _, infos = result
        t = self._time
        acting = [a for a in self._agents if a in infos and "chosen" in infos[a]]
        last = controller.last
        go_prob, value = self._policy_outputs(last, acting)
        graph, edge_rows = self._graph(env, last)
        decisions = []
        for k, a in enumerate(acting):
            info = infos[a]
            self.decisions += 1
            self.overrides += info["override"] is not None
            decisions.append(
                {
                    "time_s": t,
                    "vehicle": a,
                    "movement": info["movement"] or self._inp_movement.get(a, ""),
                    "observation": [float(x) for x in self._obs[a]],
                    "go_prob": go_prob[k],
                    "value": value[k],
                    "action": int(info["chosen"]),
                    "executed": int(info["executed"]),
                    "override": info["override"],
                    "released": bool(info.get("released", False)),
                    "reward": float(rewards[a]),
                    "reward_terms": {n: float(v) for n, v in sorted(info["reward_terms"].items())},
                }
            )
        snap_before = self._snap
        metrics = self._metrics(t, snap_before, len(acting))
        if self.trace is not None:
            for d in decisions:
                self.trace.message("/decisions", t, d)
            self.trace.message("/graph", t, graph)
            self.trace.message("/metrics", t, metrics)
        if self.rerun is not None:
            self.rerun.log_step(t, snap_before, decisions, graph, metrics, edge_rows)
        self._prepare(env, obs)

    def end(self, row: dict) -> None:
        final = {k: (_num(v) if isinstance(v, float) else v) for k, v in row.items()}
        if self.trace is not None:
            metrics = self._metrics(self._time, self._snap, 0)
            metrics["result"] = final
            self.trace.message("/metrics", self._time, metrics)
            self.trace.close()
            self.trace = None
            os.replace(self._tmp.pop(self.mcap), self.mcap)
        if self.rerun is not None:
            self.rerun.finish(final)
            self.rerun = None
            if self.rrd is not None:
                os.replace(self._tmp.pop(self.rrd), self.rrd)

    def abort(self) -> None:
        """The episode failed: close the writers and remove the partial files."""
        if self.trace is not None:
            self.trace.discard()
            self.trace = None
        if self.rerun is not None:
            self.rerun.discard()
            self.rerun = None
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
        self._inp_movement = {} if self._inp is None else dict(zip(self._inp.ids, self._inp.movements, strict=True))

    def _policy_outputs(self, last: dict, acting: list[str]) -> tuple[list[float | None], list[float | None]]:
        """Each acting agent's own Go probability and critic value (None where the controller has
        none); the policy's outputs are in node order, the agents of the step first."""
        index = {a: i for i, a in enumerate(self._agents)}

        def per_agent(key: str) -> list[float | None]:
            out = last.get(key)
            if out is None or self._inp is None:
                return [None] * len(acting)
            flat = out.detach().numpy().astype(np.float64).reshape(-1)
            return [_num(flat[index[a]]) if index[a] < len(flat) else None for a in acting]

        return per_agent("go_prob"), per_agent("value")

    def _graph(self, env, last: dict) -> tuple[dict, dict[str, np.ndarray]]:
        """The step's graph as columns (hgrl/schemas/graph.json): nodes, and per relation its
        edges' sources, targets and values (conflict edges: also their Top-K attention); and per
        relation its (2, E) node-row index, which the rerun log draws from."""
        inp = self._inp
        empty = {"id": [], "movement": [], "x_m": [], "y_m": [], "agent": []}
        if inp is None:
            return {"time_s": self._time, "nodes": empty, "edges": {}}, {}
        arrays = last.get("graph")
        if arrays is None:
            arrays = build_graph(inp, env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=True).arrays()
        ids = np.asarray(inp.ids, dtype=object)
        xy = np.asarray(inp.xy_m, dtype=np.float64).reshape(-1, 2)
        nodes = {
            "id": list(inp.ids),
            "movement": list(inp.movements),
            "x_m": xy[:, 0].tolist(),
            "y_m": xy[:, 1].tolist(),
            "agent": np.asarray(inp.agent, dtype=bool).tolist(),
        }
        attention = {}
        if "attention_edges" in last:
            kept = last["attention_edges"].detach().numpy()
            alpha = last["attention"].detach().numpy().astype(np.float64)
            attention = dict(zip(zip(kept[0].tolist(), kept[1].tolist(), strict=True), alpha.tolist(), strict=True))
        edges, rows = {}, {}
        for rel in RELATIONS:
            if f"{rel}.edge_index" not in arrays:
                continue
            index = np.asarray(arrays[f"{rel}.edge_index"], dtype=np.int64).reshape(2, -1)
            values = arrays.get(f"{rel}.edge_attr")
            values = np.zeros((index.shape[1], 0)) if values is None else np.asarray(values, dtype=np.float64)
            if values.ndim == 1:
                values = values[:, None]
            columns = {
                "source": ids[index[0]].tolist(),
                "target": ids[index[1]].tolist(),
                "value": values.tolist(),
            }
            if rel == CONF:
                columns["attention"] = [
                    attention.get(e) for e in zip(index[0].tolist(), index[1].tolist(), strict=True)
                ]
            edges[rel], rows[rel] = columns, index
        return {"time_s": self._time, "nodes": nodes, "edges": edges}, rows

    def _metrics(self, t: float, snap, agents: int) -> dict:
        speeds = [st.speed_mps for st in snap.vehicles.values()]
        return {
            "time_s": t,
            "vehicles": len(snap.vehicles),
            "cavs": sum(st.is_cav for st in snap.vehicles.values()),
            "agents": agents,
            "decisions": self.decisions,
            "overrides": self.overrides,
            "mean_speed_mps": float(np.mean(speeds)) if speeds else 0.0,
            "queue_veh": {lane: int(snap.queue_veh.get(lane, 0)) for lane in self.lanes},
            "wait_s": {lane: float(snap.queue_wait_s.get(lane, 0.0)) for lane in self.lanes},
        }
