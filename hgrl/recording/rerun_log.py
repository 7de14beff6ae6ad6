"""The rerun recording of one episode: the only module that imports rerun.

A ready layout (blueprint): the map (lane shapes, the box outline), the vehicles (CAV blue, HDV
black, labelled id and movement), the interaction graph on the map and as graph views (one
entity per edge type), the Top-K attention of the kept conflict edges, each agent's Go
probability, the decisions and the resolver's reasons as a log, the reward terms, per-lane
queues and waits and running metrics, all on the `sim_time` timeline (simulated seconds). Map y
points up (SUMO's y is negated for the viewer). Per-step data is buffered and sent as columns at
the end: one call per entity instead of one per step.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import sumolib

from hgrl.config import Config
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import Snapshot
from hgrl.scenario import JUNCTION_ID, Scenario

TIMELINE = "sim_time"
CAV_RGB = (30, 90, 230)
HDV_RGB = (0, 0, 0)
COOP_RGB = (40, 170, 80)
CONF_RGB = (220, 40, 40)
ATTN_RGB = (255, 140, 0)
LANE_RGB = (150, 150, 150)
BOX_RGB = (90, 90, 90)
ACTIONS = ("Stop", "Go")


def _flip(xy) -> np.ndarray:
    """SUMO (x, y up) -> viewer (x, y down)."""
    a = np.asarray(xy, dtype=np.float64).reshape(-1, 2).copy()
    a[:, 1] *= -1.0
    return a


def blueprint():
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


class RerunLog:
    """Writes one episode's recording to `path` (the caller renames it into place when complete)."""

    def __init__(self, path: Path, cfg: Config, env: IntersectionEnv, scn: Scenario, meta: dict[str, str]):
        self.lanes = sorted({m.lane_id for m in env.moves})
        self._series: dict[str, tuple[list[float], list[float]]] = {}
        self._texts: list[tuple[float, str, str]] = []
        self._map: dict[str, dict] = {}
        self._graphs: dict[str, dict[str, list]] = {}  # graph views, buffered per step like the map
        rid = f"{meta['controller']}-{scn.intersection}-d{scn.demand_vph:g}-p{scn.penetration:g}-s{scn.seed}"
        # Large batches: a few big chunks compress far better than one per step and entity.
        batching = rr.ChunkBatcherConfig(flush_tick=3600.0, flush_num_bytes=32 << 20)
        self.rec = rr.RecordingStream("hgrl", recording_id=rid, batcher_config=batching)
        self.rec.save(path, default_blueprint=blueprint())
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
                f"Source: `{cfg.env.conflict_source}`, {len(pairs)} pairs\n\n| movement | conflicts with |\n"
                f"|---|---|\n{table}",
                media_type="text/markdown",
            ),
            static=True,
        )
        info = "\n".join(f"| {k} | {v} |" for k, v in sorted(meta.items()))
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

    def finish(self, final: dict) -> None:
        """The result table, then every buffered column; flush and close the file."""
        text = "\n".join(f"| {k} | {v} |" for k, v in sorted(final.items()))
        self.rec.log(
            "/episode/result",
            rr.TextDocument("| metric | value |\n|---|---|\n" + text, media_type="text/markdown"),
            static=True,
        )
        self._send_columns()
        self.rec.flush()
        self.rec.disconnect()

    def discard(self) -> None:
        """Stop writing (the episode failed)."""
        self.rec.disconnect()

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

        for kind, g in self._graphs.items():
            self.rec.log(f"/graph/{kind}", rr.GraphEdges.from_fields(graph_type="directed"), static=True)
            nodes = rr.GraphNodes.columns(
                node_ids=g["ids"], labels=g["labels"], colors=np.asarray(g["colors"], dtype=np.uint8).reshape(-1, 3)
            )
            edges = rr.GraphEdges.columns(edges=np.asarray(g["edges"], dtype=str).reshape(-1, 2))
            self.rec.send_columns(
                f"/graph/{kind}",
                indexes=[rr.TimeColumn(TIMELINE, duration=g["times"])],
                columns=[*nodes.partition(g["n_nodes"]), *edges.partition(g["n_edges"])],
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

    def log_step(self, t: float, snap: Snapshot, decisions: list[dict], graph: dict, metrics: dict) -> None:
        """One decision step: map, graph, attention, decisions, reward terms, lanes, running metrics."""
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
            g = self._graphs.setdefault(
                kind, {k: [] for k in ("times", "n_nodes", "n_edges", "ids", "labels", "colors", "edges")}
            )
            g["times"].append(t)
            g["n_nodes"].append(len(nodes))
            g["n_edges"].append(len(edges))
            g["ids"] += [n["id"] for n in nodes]
            g["labels"] += [f"{n['id']} ({n['movement']})" for n in nodes]
            g["colors"] += [CAV_RGB if n["agent"] else LANE_RGB for n in nodes]
            g["edges"] += [(e["source"], e["target"]) for e in edges]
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
                + (" [released: held past env.max_hold_s]" if d.get("released") else "")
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
