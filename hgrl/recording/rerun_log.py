"""The rerun recording of one episode: the only module that imports rerun.

A ready layout (`blueprint`): the map (lane shapes, the box outline), the vehicles (HDV black,
CAV blue, the agents of the step by what was executed: Go green, Stop red, overridden orange,
released purple; labelled with id, action and P(Go)), the interaction graph on the map (one
layer per edge type) and as a graph view at the vehicles' map positions, the Top-K attention
of the kept conflict edges, a table of the step's agents (P(Go), chosen, executed, why), the
decisions and the resolver's reasons as a log, the reward terms, per-lane queues and waits and
running metrics grouped by scale, all on the `sim_time` timeline (simulated seconds). Map y
points up (SUMO's y is negated for the viewer). Per-step data is buffered and sent as columns,
one call per entity for many steps instead of one per step. It runs in the recording's writer
process (`writer`), so it takes plain data: no environment, no snapshot.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import sumolib

from hgrl.config import Config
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


GRAPH_KINDS = ("cooperative", "conflict", "interacts")  # "interacts": the homogeneous graph (GNN ablation)
GO_RGB = (30, 160, 60)  # an agent's executed Go
STOP_RGB = (200, 30, 30)  # an agent's executed Stop, its own choice
OVERRIDE_RGB = (255, 140, 0)  # the resolver turned the agent's Go into a Stop
RELEASE_RGB = (150, 60, 200)  # the hold bound executed a Go for an agent held past env.max_hold_s
MAP_MARGIN_M = 5.0
# The graph view draws one scene unit per screen point and, in rerun 0.41, does not apply the
# blueprint's visual bounds: graph nodes sit at (map position - junction centre) x GRAPH_SCALE,
# so the approaches' last node_range_m metres fill the view (checked with hgrl.cli.shots).
GRAPH_SCALE = 4.0
# To a file, the buffered steps are sent every FILE_BATCH_STEPS steps (and at the end): the
# columns are encoded while the episode runs, and the last batch is short.
FILE_BATCH_STEPS = 150


Bounds = tuple[tuple[float, float], tuple[float, float]]  # ((x0, y0), (x1, y1)), viewer coordinates


def blueprint(bounds: Bounds, graph_bounds: Bounds | None = None) -> rrb.Blueprint:
    """The default layout. Left: the map, fitted to the network (`bounds`, viewer coordinates),
    with the attention edges shown and the cooperative and conflict edges as layers hidden by
    default (the eye icon in the blueprint panel shows them), and the decision log. Middle:
    the interaction graph at the vehicles' map positions, and the agents of the current step.
    Right: time series, each of quantities on one scale, then the episode and the conflict
    relation, one document per view. `graph_bounds`: the graph view's extent in its scene units
    (default `bounds`). The time panel starts collapsed and paused at the start of the episode."""
    (x0, y0), (x1, y1) = bounds
    (gx0, gy0), (gx1, gy1) = graph_bounds or bounds
    hidden = {f"/map/graph/{k}": rrb.EntityBehavior(visible=False) for k in GRAPH_KINDS}
    legend = rrb.PlotLegend(corner=rrb.Corner2D.RightTop)
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(
                    origin="/map",
                    name="Intersection (vehicles: decision of the step; layers in the blueprint panel)",
                    visual_bounds=rrb.VisualBounds2D(x_range=(x0, x1), y_range=(y0, y1)),
                    overrides=hidden,
                ),
                rrb.TextLogView(origin="/decisions", name="Decisions"),
                row_shares=[3, 1],
            ),
            rrb.Vertical(
                rrb.GraphView(
                    origin="/graph",
                    name="Interaction graph (map positions; cooperative edges hidden)",
                    visual_bounds=rrb.VisualBounds2D(x_range=(gx0, gx1), y_range=(gy0, gy1)),
                    overrides={"/graph/cooperative": rrb.EntityBehavior(visible=False)},
                ),
                rrb.TextDocumentView(origin="/agents", name="Agents of this step"),
                row_shares=[3, 2],
            ),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/reward", name="Reward terms (mean over agents)", plot_legend=legend),
                rrb.TimeSeriesView(origin="/metrics/counts", name="Vehicles, CAVs, agents", plot_legend=legend),
                rrb.TimeSeriesView(origin="/metrics/speed", name="Mean speed [m/s]", plot_legend=legend),
                rrb.TimeSeriesView(
                    origin="/metrics/cumulative", name="Decisions, overrides (cumulative)", plot_legend=legend
                ),
                rrb.TimeSeriesView(origin="/lanes", name="Queues [veh] and waits [s] per lane", plot_legend=legend),
                rrb.Tabs(
                    rrb.TextDocumentView(origin="/episode", name="Episode"),
                    rrb.TextDocumentView(origin="/conflicts", name="Conflict relation"),
                ),
            ),
            column_shares=[3, 2, 2],
        ),
        rrb.TimePanel(state="collapsed", timeline=TIMELINE, play_state="paused"),
        collapse_panels=True,
    )


class RerunLog:
    """Writes one episode's recording to `path` (the caller renames it into place when complete)
    and/or streams it live to the rerun viewer or gRPC server at `connect` (a
    `rerun+http://host:port/proxy` URL): live, every step is sent as it is decided; to a file
    alone, steps are buffered and sent as columns every FILE_BATCH_STEPS steps (fewer, larger
    chunks). `lanes`: the approach lanes; `conflicts`: each movement's conflicting movements."""

    def __init__(
        self,
        path: Path | None,
        cfg: Config,
        scn: Scenario,
        meta: dict[str, str],
        lanes: list[str],
        conflicts: dict[str, list[str]],
        connect: str | None = None,
    ):
        self.lanes = list(lanes)
        self._series: dict[str, tuple[list[float], list[float]]] = {}
        self._texts: list[tuple[float, str, str]] = []
        self._map: dict[str, dict] = {}
        self._graphs: dict[str, dict[str, list]] = {}  # graph views, buffered per step like the map
        rid = f"{meta['controller']}-{scn.intersection}-d{scn.demand_vph:g}-p{scn.penetration:g}-s{scn.seed}"
        self._live = connect is not None
        # To a file: large batches (a few big chunks compress far better than one per step and
        # entity); live: rerun's default batching, so that the viewer follows the episode.
        batching = None if self._live else rr.ChunkBatcherConfig(flush_tick=3600.0, flush_num_bytes=32 << 20)
        self.rec = rr.RecordingStream("hgrl", recording_id=rid, batcher_config=batching)
        net = sumolib.net.readNet(str(scn.net_file), withInternal=False)
        (x0, y0, x1, y1), m = net.getBoundary(), MAP_MARGIN_M
        self._centre = net.getNode(JUNCTION_ID).getCoord()
        r = (cfg.graph.node_range_m + 20.0) * GRAPH_SCALE  # graph nodes: within node_range_m of the line, or in the box
        layout = blueprint(((x0 - m, -y1 - m), (x1 + m, -y0 + m)), ((-r, -r), (r, r)))
        if not self._live:
            self.rec.save(path, default_blueprint=layout)
        else:
            sinks = [rr.GrpcSink(connect)] + ([] if path is None else [rr.FileSink(path)])
            self.rec.set_sinks(*sinks)
            self.rec.send_blueprint(layout, make_active=True, make_default=True)
        rec = self.rec
        strips = [_flip(lane.getShape()) for edge in net.getEdges() for lane in edge.getLanes()]
        rec.log("/map/lanes", rr.LineStrips2D(strips, colors=LANE_RGB, radii=0.15, draw_order=0.0), static=True)
        box = list(net.getNode(JUNCTION_ID).getShape())
        rec.log("/map/box", rr.LineStrips2D([_flip(box + box[:1])], colors=BOX_RGB, radii=0.3), static=True)
        pairs = sorted({tuple(sorted((a, b))) for a, foes in conflicts.items() for b in foes})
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
        self._episode = f"## Episode\n\n| key | value |\n|---|---|\n{info}\n"
        rec.log("/episode", rr.TextDocument(self._episode + "\n(running)", media_type="text/markdown"), static=True)
        rec.log("/map/vehicles", rr.Points2D.from_fields(radii=1.2, draw_order=10.0), static=True)
        for kind, rgb in zip(GRAPH_KINDS, (COOP_RGB, CONF_RGB, COOP_RGB), strict=True):
            rec.log(
                f"/map/graph/{kind}", rr.LineStrips2D.from_fields(colors=rgb, radii=0.2, draw_order=5.0), static=True
            )
        rec.log("/map/graph/attention", rr.LineStrips2D.from_fields(colors=ATTN_RGB, draw_order=6.0), static=True)
        for kind in GRAPH_KINDS:
            rec.log(f"/graph/{kind}", rr.GraphEdges.from_fields(graph_type="directed"), static=True)
            # nodes as dots at their map positions (labels on hover: a few dozen overlap otherwise)
            rec.log(f"/graph/{kind}", rr.GraphNodes.from_fields(show_labels=False, radii=5.0), static=True)
        for lane in self.lanes:
            rec.log(f"/lanes/{lane}/queue_veh", rr.SeriesLines(names=f"{lane} queue [veh]"), static=True)
            rec.log(f"/lanes/{lane}/wait_s", rr.SeriesLines(names=f"{lane} wait [s]"), static=True)
        self._agents_times: list[float] = []
        self._agents_texts: list[str] = []
        self._steps = 0

    def finish(self, final: dict) -> None:
        """The episode document with its result (one document), then every buffered column;
        flush and close the file."""
        text = "\n".join(f"| {k} | {v} |" for k, v in sorted(final.items()))
        self.rec.log(
            "/episode",
            rr.TextDocument(
                f"{self._episode}\n## Result\n\n| metric | value |\n|---|---|\n{text}\n", media_type="text/markdown"
            ),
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
        batch["times"].append(t)
        batch["lengths"].append(len(next(iter(fields.values()))))
        for k, v in fields.items():
            batch["fields"][k].append(v)

    def _send_columns(self) -> None:
        """Time series, the decision log and the map entities, buffered per step, sent as
        columns: one call per entity instead of one per step."""
        for entity, batch in self._map.items():
            fields = {k: [x for step in v for x in step] for k, v in batch["fields"].items() if k not in _ARRAYS}
            arrays = {k: np.concatenate(v).astype(np.float32) for k, v in batch["fields"].items() if k in _ARRAYS}
            if "colors" in fields:
                fields["colors"] = np.asarray(fields["colors"], dtype=np.uint8).reshape(-1, 3)
            if "positions" in arrays:
                columns = rr.Points2D.columns(positions=arrays["positions"].reshape(-1, 2), **fields)
            else:
                columns = rr.LineStrips2D.columns(strips=arrays["strips"].reshape(-1, 2, 2), **fields)
            self.rec.send_columns(
                entity,
                indexes=[_time_column(batch["times"])],
                columns=columns.partition(batch["lengths"]),
            )

        for kind, g in self._graphs.items():
            nodes = rr.GraphNodes.columns(
                node_ids=g["ids"],
                labels=g["labels"],
                colors=np.asarray(g["colors"], dtype=np.uint8).reshape(-1, 3),
                positions=np.concatenate(g["positions"]).astype(np.float32).reshape(-1, 2),
            )
            edges = rr.GraphEdges.columns(edges=np.asarray(g["edges"], dtype=str).reshape(-1, 2))
            self.rec.send_columns(
                f"/graph/{kind}",
                indexes=[_time_column(g["times"])],
                columns=[*nodes.partition(g["n_nodes"]), *edges.partition(g["n_edges"])],
            )

        for entity, (times, values) in self._series.items():
            self.rec.send_columns(entity, indexes=[_time_column(times)], columns=rr.Scalars.columns(scalars=values))
        if self._agents_times:
            self.rec.send_columns(
                "/agents",
                indexes=[_time_column(self._agents_times)],
                columns=rr.TextDocument.columns(
                    text=self._agents_texts, media_type=["text/markdown"] * len(self._agents_texts)
                ),
            )
        if self._texts:
            times, texts, levels = zip(*self._texts, strict=True)
            self.rec.send_columns(
                "/decisions",
                indexes=[_time_column(times)],
                columns=rr.TextLog.columns(text=list(texts), level=list(levels)),
            )

    def log_step(
        self,
        t: float,
        vehicles: tuple[list[str], np.ndarray, list[bool], np.ndarray],
        decisions: list[dict],
        graph: dict,
        metrics: dict,
        edge_rows: dict[str, np.ndarray],
    ) -> None:
        """One decision step: map, graph, attention, decisions, reward terms, lanes, running
        metrics. `vehicles`: every vehicle's id, SUMO position (n, 2), CAV flag, speed; `graph` is
        the step's trace message; `edge_rows` its edges per relation as (2, E) rows of its node
        columns."""
        decided = {d["vehicle"]: d for d in decisions}
        ids, xy_m, is_cav, _ = vehicles
        self._rows(
            "/map/vehicles",
            t,
            positions=_flip(xy_m),
            colors=[_vehicle_rgb(cav, decided.get(v)) for v, cav in zip(ids, is_cav, strict=True)],
            labels=[_vehicle_label(v, decided[v]) if v in decided else "" for v in ids],  # agents only: fewer overlaps
        )
        nodes, by_type = graph["nodes"], graph["edges"]  # columns (hgrl/schemas/graph.json)
        xy = np.column_stack([nodes["x_m"], nodes["y_m"]]).reshape(-1, 2)
        pos = _flip(xy)
        (cx, cy), k = self._centre, GRAPH_SCALE
        scene = _flip((xy - (cx, cy)) * k)
        n_nodes = len(nodes["id"])
        colors = [
            _vehicle_rgb(True, decided.get(v)) if agent else HDV_RGB if hdv else LANE_RGB
            for v, agent, hdv in zip(nodes["id"], nodes["agent"], nodes["hdv"], strict=True)
        ]
        for kind in GRAPH_KINDS:
            if kind == "interacts" and kind not in by_type:
                continue  # only the homogeneous graph of the GNN ablation has this type
            edges = by_type.get(kind, {"source": [], "target": []})
            src, dst = edge_rows.get(kind, np.zeros((2, 0), dtype=np.int64))
            self._rows(f"/map/graph/{kind}", t, strips=_segments(pos, src, dst))
            g = self._graphs.setdefault(
                kind, {k: [] for k in ("times", "n_nodes", "n_edges", "ids", "labels", "colors", "positions", "edges")}
            )
            g["times"].append(t)
            g["n_nodes"].append(n_nodes)
            g["n_edges"].append(len(src))
            g["ids"] += nodes["id"]
            g["labels"] += nodes["id"]
            g["colors"] += colors
            g["positions"].append(scene)
            g["edges"] += zip(edges["source"], edges["target"], strict=True)
        attention = by_type.get("conflict", {}).get("attention", [])
        kept = [i for i, w in enumerate(attention) if w is not None]
        weights = [attention[i] for i in kept]
        src, dst = edge_rows.get("conflict", np.zeros((2, 0), dtype=np.int64))[:, kept]
        self._rows(
            "/map/graph/attention",
            t,
            strips=_segments(pos, src, dst),
            radii=[0.1 + 0.6 * w for w in weights],
            labels=[f"{w:.2f}" for w in weights],
        )
        terms: dict[str, list[float]] = {}
        table = ["| agent | movement | P(Go) | chose | executed | why |", "|---|---|---|---|---|---|"]
        for d in decisions:
            for name, v in d["reward_terms"].items():
                terms.setdefault(name, []).append(v)
            why = d["override"] or ("released" if d.get("released") else "")
            prob = "" if d["go_prob"] is None else f"{d['go_prob']:.2f}"
            chose, executed = ACTIONS[d["action"]], ACTIONS[d["executed"]]
            table.append(f"| {d['vehicle']} | {d['movement']} | {prob} | {chose} | {executed} | {why} |")
            line = (
                f"t={t:.1f} s {d['vehicle']} ({d['movement']}): "
                + ("" if d["go_prob"] is None else f"P(Go)={d['go_prob']:.2f} ")
                + f"chose {ACTIONS[d['action']]}, executed {ACTIONS[d['executed']]}"
                + ("" if d["override"] is None else f" [resolver: {d['override']}]")
                + (" [released: held past env.max_hold_s]" if d.get("released") else "")
                + f", reward {d['reward']:.3f}"
            )
            self._texts.append((t, line, "WARN" if d["override"] else "INFO"))
        self._agents_times.append(t)
        self._agents_texts.append(f"t = {t:.1f} s, {len(decisions)} agents\n\n" + "\n".join(table))
        for name, values in terms.items():
            self._scalar(f"/reward/{name}", t, float(np.mean(values)))
        for lane in self.lanes:
            self._scalar(f"/lanes/{lane}/queue_veh", t, metrics["queue_veh"][lane])
            self._scalar(f"/lanes/{lane}/wait_s", t, metrics["wait_s"][lane])
        for k in ("vehicles", "cavs", "agents"):
            self._scalar(f"/metrics/counts/{k}", t, float(metrics[k]))
        self._scalar("/metrics/speed/mean_speed_mps", t, float(metrics["mean_speed_mps"]))
        for k in ("decisions", "overrides"):
            self._scalar(f"/metrics/cumulative/{k}", t, float(metrics[k]))
        self._steps += 1
        if self._live or self._steps % FILE_BATCH_STEPS == 0:  # live: every step as it is decided
            self._send_columns()
            self._clear()

    def _clear(self) -> None:
        for buffer in (self._series, self._map, self._graphs):
            buffer.clear()
        for rows in (self._texts, self._agents_times, self._agents_texts):
            rows.clear()


_ARRAYS = ("positions", "strips")  # per-step numpy arrays of the map entities, concatenated when sent


def _time_column(times_s) -> rr.TimeColumn:
    """Simulated times [s] as a `sim_time` column of whole nanoseconds (rounded, as `set_time`)."""
    ns = np.round(np.asarray(times_s, dtype=np.float64) * 1e9).astype(np.int64)
    return rr.TimeColumn(TIMELINE, duration=ns.astype("timedelta64[ns]"))


def _vehicle_rgb(is_cav: bool, decision: dict | None) -> tuple[int, int, int]:
    """HDV black, CAV blue; an agent of the step by what was executed and why."""
    if decision is None:
        return CAV_RGB if is_cav else HDV_RGB
    if decision["override"] is not None:
        return OVERRIDE_RGB
    if decision.get("released") and decision["action"] != decision["executed"]:
        return RELEASE_RGB
    return GO_RGB if decision["executed"] == 1 else STOP_RGB


def _vehicle_label(vehicle: str, decision: dict) -> str:
    prob = "" if decision["go_prob"] is None else f" {decision['go_prob']:.2f}"
    return f"{vehicle} {ACTIONS[decision['executed']]}{prob}"


def _segments(pos: np.ndarray, src: np.ndarray, dst: np.ndarray) -> np.ndarray:
    """Edges (node rows `src` -> `dst` of `pos`) as an (E, 2, 2) array of line segments: rerun's
    fast path for many strips."""
    return np.stack([pos[src], pos[dst]], axis=1).astype(np.float32).reshape(-1, 2, 2)
