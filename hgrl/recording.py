"""Every evaluation episode inspectable offline: a rerun recording and an MCAP decision trace.

`EpisodeRecorder` watches an episode through `run_episode(..., observer=...)` and never acts
on it. It writes

- a rerun recording (.rrd) with a ready layout: the map (lane shapes, the box outline), the
  vehicles (CAV blue, HDV black, labelled id and movement), the interaction graph on the map
  and as graph views (one entity per edge type), the Top-K attention of the kept conflict
  edges, each agent's Go probability, the decisions and the resolver's reasons as a log, the
  reward terms, per-lane queues and waits, and running metrics, all on the `sim_time`
  timeline (simulated seconds). Map y points up (SUMO's y is negated for the viewer).
- an MCAP trace (.mcap) with JSON-schema channels /decisions, /graph and /metrics (schemas in
  `hgrl/schemas/`), log times = simulated time; byte-identical for the same seed.

Both carry the same metadata: controller, checkpoint, scenario parameters, seed, versions.
Files are written beside their target and renamed into place when the episode ends, so a
path only ever holds a complete file. `read_trace` turns a trace into a DataFrame.
"""

from __future__ import annotations

import json
import os
from importlib import metadata as importlib_metadata
from pathlib import Path

import numpy as np
import pandas as pd

from hgrl import __version__
from hgrl.config import Config, ConfigError

SCHEMA_DIR = Path(__file__).with_name("schemas")
CHANNELS = {"/decisions": "decision", "/graph": "graph", "/metrics": "metrics"}
TIMELINE = "sim_time"
CAV_RGB = (30, 90, 230)
HDV_RGB = (0, 0, 0)
COOP_RGB = (40, 170, 80)
CONF_RGB = (220, 40, 40)
ATTN_RGB = (255, 140, 0)
LANE_RGB = (150, 150, 150)
BOX_RGB = (90, 90, 90)
ACTIONS = ("Stop", "Go")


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
    from hgrl.scenario import sumo_version  # noqa: PLC0415

    out = {"hgrl": __version__, "sumo": sumo_version()}
    for dist in ("rerun-sdk", "mcap", "torch", "torch-geometric"):
        try:
            out[dist] = importlib_metadata.version(dist)
        except importlib_metadata.PackageNotFoundError:
            pass
    return out


def _schema(name: str) -> bytes:
    return (SCHEMA_DIR / f"{name}.json").read_bytes()


def _json(data: dict) -> bytes:
    return json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=False).encode()


def _num(x) -> float | None:
    if x is None:
        return None
    x = float(x)
    return x if np.isfinite(x) else None


def _flip(xy) -> np.ndarray:
    """SUMO (x, y up) -> viewer (x, y down)."""
    a = np.asarray(xy, dtype=np.float64).reshape(-1, 2).copy()
    a[:, 1] *= -1.0
    return a


def blueprint():
    import rerun.blueprint as rrb  # noqa: PLC0415

    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(origin="/map", name="Intersection"),
                rrb.TextLogView(origin="/decisions", name="Decisions"),
                row_shares=[3, 1],
            ),
            rrb.Vertical(
                rrb.GraphView(origin="/graph", name="Interaction graph"),
                rrb.TimeSeriesView(origin="/agents", name="Go probability per agent"),
                rrb.TimeSeriesView(origin="/reward", name="Reward terms (mean over agents)"),
                rrb.TimeSeriesView(origin="/lanes", name="Queues and waits per lane"),
                rrb.TimeSeriesView(origin="/metrics", name="Running metrics"),
            ),
            rrb.Vertical(
                rrb.TextDocumentView(origin="/episode", name="Episode"),
                rrb.TextDocumentView(origin="/conflicts", name="Conflict relation"),
            ),
            column_shares=[3, 2, 1],
        ),
        collapse_panels=True,
    )


class EpisodeRecorder:
    """Observer of one episode writing the rerun recording and/or the MCAP trace."""

    def __init__(
        self,
        cfg: Config,
        rrd: Path | None = None,
        mcap: Path | None = None,
        overwrite: bool = False,
        checkpoint: Path | None = None,
    ):
        if rrd is None and mcap is None:
            raise ConfigError("--record / --trace: give at least one output")
        rrd = None if rrd is None else Path(rrd)
        mcap = None if mcap is None else Path(mcap)
        check_output(rrd, ".rrd", overwrite, "--record")
        check_output(mcap, ".mcap", overwrite, "--trace")
        if rrd is not None and mcap is not None and rrd.resolve() == mcap.resolve():
            raise ConfigError("--record / --trace: must be different files")
        self.cfg, self.rrd, self.mcap, self.checkpoint = cfg, rrd, mcap, checkpoint
        self.rec = None
        self.writer = None
        self._series: dict[str, tuple[list[float], list[float]]] = {}
        self._texts: list[tuple[float, str, str]] = []
        self._map: dict[str, dict] = {}
        self._tmp: dict[Path, Path] = {}

    # -- episode hooks -------------------------------------------------------------------

    def begin(self, env, controller, scn) -> None:
        self.meta = {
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
        self.seq = 0
        for path in (self.rrd, self.mcap):
            if path is not None:
                path.parent.mkdir(parents=True, exist_ok=True)
                self._tmp[path] = path.with_name(f".{path.name}.partial")
        if self.mcap is not None:
            self._open_mcap()
        if self.rrd is not None:
            self._open_rrd(env, scn)
        self._prepare(env)

    def step(self, env, result, controller) -> None:
        obs, rewards, _, _, infos = result
        t = self._time
        acting = [a for a in self._agents if a in infos and "chosen" in infos[a]]
        last = getattr(controller, "last", None) or {}
        go_prob, value = self._policy_outputs(last, acting)
        graph = self._graph(env, last)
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
                    "value": value,
                    "action": int(info["chosen"]),
                    "executed": int(info["executed"]),
                    "override": info["override"],
                    "reward": float(rewards[a]),
                    "reward_terms": {n: float(v) for n, v in sorted(info["reward_terms"].items())},
                }
            )
        snap_before = self._snap
        metrics = self._metrics(t, snap_before, len(acting))
        if self.writer is not None:
            for d in decisions:
                self._message("/decisions", t, d)
            self._message("/graph", t, graph)
            self._message("/metrics", t, metrics)
        if self.rec is not None:
            self._log_step(t, snap_before, decisions, graph, metrics)
        self._prepare(env, obs)

    def end(self, row: dict) -> None:
        final = {k: (_num(v) if isinstance(v, float) else v) for k, v in row.items()}
        if self.writer is not None:
            metrics = self._metrics(self._time, self._snap, 0)
            metrics["result"] = final
            self._message("/metrics", self._time, metrics)
            self.writer.finish()
            self._mcap_file.close()
            os.replace(self._tmp[self.mcap], self.mcap)
        if self.rec is not None:
            import rerun as rr  # noqa: PLC0415

            text = "\n".join(f"| {k} | {v} |" for k, v in sorted(final.items()))
            self.rec.log(
                "/episode/result",
                rr.TextDocument("| metric | value |\n|---|---|\n" + text, media_type="text/markdown"),
                static=True,
            )
            self._send_columns()
            self.rec.flush()
            self.rec.disconnect()
            os.replace(self._tmp[self.rrd], self.rrd)

    # -- state of the step about to be decided ----------------------------------------------

    def _prepare(self, env, obs: dict | None = None) -> None:
        """Remember what the next decision is made on: time, agents, observations, graph input.
        After a step the observations are those the step returned (the agents' next ones)."""
        self._time = float(env.snapshot.time_s)
        self._snap = env.snapshot
        self._agents = list(env.agents)
        if obs is None:
            obs = env._observations(self._agents) if self._agents else {}
        self._obs = obs
        self._inp = env.graph_input() if self._agents else None
        self._inp_movement = {} if self._inp is None else dict(zip(self._inp.ids, self._inp.movements, strict=True))

    def _policy_outputs(self, last: dict, acting: list[str]) -> tuple[list[float | None], float | None]:
        probs = last.get("go_prob")
        if probs is None or self._inp is None:
            return [None] * len(acting), None
        probs = probs.detach().numpy().astype(np.float64).reshape(-1)
        index = {a: i for i, a in enumerate(self._agents)}
        value = last.get("value")
        value = None if value is None else _num(value.detach().numpy().reshape(-1)[0])
        return [_num(probs[index[a]]) if index[a] < len(probs) else None for a in acting], value

    def _graph(self, env, last: dict) -> dict:
        inp = self._inp
        if inp is None:
            return {"time_s": self._time, "nodes": [], "edges": []}
        from hgrl.graph import CONF, COOP, HOMO, build_graph  # noqa: PLC0415

        data = last.get("graph")
        if data is None:
            data = build_graph(inp, env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=True)
        ids = inp.ids
        attention = {}
        if "attention_edges" in last:
            kept = last["attention_edges"].detach().numpy()
            alpha = last["attention"].detach().numpy()
            attention = {(int(s), int(d)): float(w) for s, d, w in zip(kept[0], kept[1], alpha, strict=True)}
        nodes = [
            {"id": v, "movement": m, "x_m": float(x), "y_m": float(y), "agent": bool(ag)}
            for v, m, (x, y), ag in zip(ids, inp.movements, inp.xy_m, inp.agent, strict=True)
        ]
        edges = []
        for rel in (COOP, CONF, HOMO):
            if rel not in data.edge_types:
                continue
            index = data[rel].edge_index.numpy()
            values = data[rel].edge_attr.numpy() if "edge_attr" in data[rel] else np.zeros((index.shape[1], 0))
            for (s, d), val in zip(index.T, values, strict=True):
                edges.append(
                    {
                        "type": rel[1],
                        "source": ids[s],
                        "target": ids[d],
                        "value": [float(x) for x in val],
                        "attention": attention.get((int(s), int(d))) if rel == CONF else None,
                    }
                )
        return {"time_s": self._time, "nodes": nodes, "edges": edges}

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

    # -- MCAP ------------------------------------------------------------------------------

    def _open_mcap(self) -> None:
        from mcap.writer import CompressionType, Writer  # noqa: PLC0415

        self._mcap_file = open(self._tmp[self.mcap], "wb")  # noqa: SIM115  (closed in end())
        self.writer = Writer(self._mcap_file, compression=CompressionType.ZSTD)
        self.writer.start(profile="", library=f"hgrl {__version__}")
        self.channels = {}
        for topic, schema in CHANNELS.items():
            sid = self.writer.register_schema(name=f"hgrl.{schema}", encoding="jsonschema", data=_schema(schema))
            self.channels[topic] = self.writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        self.writer.add_metadata("episode", dict(sorted(self.meta.items())))

    def _message(self, topic: str, t: float, data: dict) -> None:
        ns = round(t * 1e9)
        self.writer.add_message(self.channels[topic], log_time=ns, data=_json(data), publish_time=ns, sequence=self.seq)
        self.seq += 1

    # -- rerun -----------------------------------------------------------------------------

    def _open_rrd(self, env, scn) -> None:
        import rerun as rr  # noqa: PLC0415
        import sumolib  # noqa: PLC0415

        from hgrl.scenario import JUNCTION_ID  # noqa: PLC0415

        rid = f"{self.meta['controller']}-{scn.intersection}-d{scn.demand_vph:g}-p{scn.penetration:g}-s{scn.seed}"
        # Large batches: a few big chunks compress far better than one per step and entity.
        batching = rr.ChunkBatcherConfig(flush_tick=3600.0, flush_num_bytes=32 << 20)
        self.rec = rr.RecordingStream("hgrl", recording_id=rid, batcher_config=batching)
        self.rec.save(self._tmp[self.rrd], default_blueprint=blueprint())
        rec = self.rec
        net = sumolib.net.readNet(str(scn.net_file), withInternal=False)
        strips = [_flip(lane.getShape()) for edge in net.getEdges() for lane in edge.getLanes()]
        rec.log("/map/lanes", rr.LineStrips2D(strips, colors=LANE_RGB, radii=0.15, draw_order=0.0), static=True)
        box = list(net.getNode(JUNCTION_ID).getShape())
        rec.log("/map/box", rr.LineStrips2D([_flip(box + box[:1])], colors=BOX_RGB, radii=0.3), static=True)
        pairs = sorted({tuple(sorted((a, b))) for a, foes in env.conflicts.items() for b in foes})
        table = "\n".join(f"| {a} | {b} |" for a, b in pairs)
        rec.log(
            "/conflicts",
            rr.TextDocument(
                f"Source: `{self.cfg.env.conflict_source}`, {len(pairs)} pairs\n\n| movement | conflicts with |\n"
                f"|---|---|\n{table}",
                media_type="text/markdown",
            ),
            static=True,
        )
        info = "\n".join(f"| {k} | {v} |" for k, v in sorted(self.meta.items()))
        rec.log(
            "/episode", rr.TextDocument(f"| key | value |\n|---|---|\n{info}", media_type="text/markdown"), static=True
        )
        rec.log("/map/vehicles", rr.Points2D.from_fields(radii=1.2, draw_order=10.0), static=True)
        for kind, rgb in (("cooperative", COOP_RGB), ("conflict", CONF_RGB), ("interacts", COOP_RGB)):
            rec.log(
                f"/map/graph/{kind}", rr.LineStrips2D.from_fields(colors=rgb, radii=0.2, draw_order=5.0), static=True
            )
        rec.log("/map/graph/attention", rr.LineStrips2D.from_fields(colors=ATTN_RGB, draw_order=6.0), static=True)
        for lane in self.lanes:
            rec.log(f"/lanes/{lane}/queue_veh", rr.SeriesLines(names=f"{lane} queue [veh]"), static=True)
            rec.log(f"/lanes/{lane}/wait_s", rr.SeriesLines(names=f"{lane} wait [s]"), static=True)

    def _scalar(self, entity: str, t: float, value: float) -> None:
        times, values = self._series.setdefault(entity, ([], []))
        times.append(t)
        values.append(value)

    def _rows(self, entity: str, t: float, **fields) -> None:
        """One step's instances of a map entity (points or strips), buffered for `_send_columns`."""
        batch = self._map.setdefault(entity, {"times": [], "lengths": [], "fields": {k: [] for k in fields}})
        n = len(next(iter(fields.values())))
        batch["times"].append(t)
        batch["lengths"].append(n)
        for k, v in fields.items():
            batch["fields"][k].extend(list(v))

    def _send_columns(self) -> None:
        """Time series, the decision log and the map entities, buffered per step, sent as
        columns: one call per entity instead of one per step."""
        import rerun as rr  # noqa: PLC0415

        for entity, batch in self._map.items():
            fields = batch["fields"]
            if "positions" in fields:
                fields = {**fields, "positions": np.asarray(fields["positions"], dtype=np.float32).reshape(-1, 2)}
                columns = rr.Points2D.columns(**fields)
            else:
                fields = {**fields, "strips": np.asarray(fields["strips"], dtype=np.float32).reshape(-1, 2, 2)}
                columns = rr.LineStrips2D.columns(**fields)
            self.rec.send_columns(
                entity,
                indexes=[rr.TimeColumn(TIMELINE, duration=batch["times"])],
                columns=columns.partition(batch["lengths"]),
            )

        for entity, (times, values) in self._series.items():
            self.rec.send_columns(
                entity, indexes=[rr.TimeColumn(TIMELINE, duration=times)], columns=rr.Scalars.columns(scalars=values)
            )
        if self._texts:
            times, texts, levels = zip(*self._texts, strict=True)
            self.rec.send_columns(
                "/decisions",
                indexes=[rr.TimeColumn(TIMELINE, duration=list(times))],
                columns=rr.TextLog.columns(text=list(texts), level=list(levels)),
            )

    def _log_step(self, t: float, snap, decisions: list[dict], graph: dict, metrics: dict) -> None:
        import rerun as rr  # noqa: PLC0415

        rec = self.rec
        rec.set_time(TIMELINE, duration=t)
        ids = sorted(snap.vehicles)
        states = [snap.vehicles[v] for v in ids]
        self._rows(
            "/map/vehicles",
            t,
            positions=_flip([(s.x_m, s.y_m) for s in states]),
            colors=[CAV_RGB if s.is_cav else HDV_RGB for s in states],
            labels=[f"{v} ({s.movement})" for v, s in zip(ids, states, strict=True)],
        )
        pos = {n["id"]: (n["x_m"], -n["y_m"]) for n in graph["nodes"]}
        by_type: dict[str, list[dict]] = {}
        for e in graph["edges"]:
            by_type.setdefault(e["type"], []).append(e)
        nodes = graph["nodes"]
        for kind in ("cooperative", "conflict", "interacts"):
            if kind == "interacts" and kind not in by_type:
                continue  # only the homogeneous graph of the GNN ablation has this type
            edges = by_type.get(kind, [])
            self._rows(f"/map/graph/{kind}", t, strips=_segments(edges, pos))
            rec.log(
                f"/graph/{kind}",
                rr.GraphNodes(
                    [n["id"] for n in nodes],
                    labels=[f"{n['id']} ({n['movement']})" for n in nodes],
                    colors=[CAV_RGB if n["agent"] else LANE_RGB for n in nodes],
                ),
                rr.GraphEdges(
                    np.array([(e["source"], e["target"]) for e in edges], dtype=str).reshape(-1, 2),
                    graph_type="directed",
                ),
            )
        kept = [e for e in by_type.get("conflict", []) if e["attention"] is not None]
        self._rows(
            "/map/graph/attention",
            t,
            strips=_segments(kept, pos),
            radii=[0.1 + 0.6 * e["attention"] for e in kept],
            labels=[f"{e['attention']:.2f}" for e in kept],
        )
        terms: dict[str, list[float]] = {}
        for d in decisions:
            if d["go_prob"] is not None:
                self._scalar(f"/agents/{d['vehicle']}/go_prob", t, d["go_prob"])
            for name, v in d["reward_terms"].items():
                terms.setdefault(name, []).append(v)
            line = (
                f"t={t:.1f} s {d['vehicle']} ({d['movement']}): "
                + ("" if d["go_prob"] is None else f"P(Go)={d['go_prob']:.2f} ")
                + f"chose {ACTIONS[d['action']]}, executed {ACTIONS[d['executed']]}"
                + ("" if d["override"] is None else f" [resolver: {d['override']}]")
                + f", reward {d['reward']:.3f}"
            )
            self._texts.append((t, line, "WARN" if d["override"] else "INFO"))
        for name, values in terms.items():
            self._scalar(f"/reward/{name}", t, float(np.mean(values)))
        for lane in self.lanes:
            self._scalar(f"/lanes/{lane}/queue_veh", t, metrics["queue_veh"][lane])
            self._scalar(f"/lanes/{lane}/wait_s", t, metrics["wait_s"][lane])
        for k in ("vehicles", "cavs", "agents", "decisions", "overrides", "mean_speed_mps"):
            self._scalar(f"/metrics/{k}", t, float(metrics[k]))


def _segments(edges: list[dict], pos: dict[str, tuple[float, float]]) -> np.ndarray:
    """Edges as an (E, 2, 2) array of line segments: rerun's fast path for many strips."""
    return np.array([(pos[e["source"]], pos[e["target"]]) for e in edges], dtype=np.float32).reshape(-1, 2, 2)


def read_trace(path: str | Path) -> pd.DataFrame:
    """An MCAP trace as one row per (time, agent) decision: time_s, vehicle, movement, go_prob,
    value, action, executed, override, reward, one `r_*`/`p_*` column per reward term, and the
    observation as a list in `observation`."""
    from mcap.reader import make_reader  # noqa: PLC0415

    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"trace: {path} does not exist")
    rows = []
    with open(path, "rb") as f:
        for _, _, message in make_reader(f).iter_messages(topics=["/decisions"]):
            d = json.loads(message.data)
            terms = d.pop("reward_terms")
            rows.append({**d, **terms})
    columns = ["time_s", "vehicle", "movement", "go_prob", "value", "action", "executed", "override", "reward"]
    frame = pd.DataFrame(rows)
    if frame.empty:
        return pd.DataFrame(columns=columns + ["observation"])
    rest = [c for c in frame.columns if c not in columns]
    return frame[columns + rest]


def trace_metadata(path: str | Path) -> dict[str, str]:
    """The `episode` metadata record of an MCAP trace."""
    from mcap.reader import make_reader  # noqa: PLC0415

    with open(path, "rb") as f:
        for record in make_reader(f).iter_metadata():
            if record.name == "episode":
                return dict(record.metadata)
    return {}
