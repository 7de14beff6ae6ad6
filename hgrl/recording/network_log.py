"""The rerun recording of one network episode (hgrl.network): the network map (every lane, every
junction's box), the vehicles (HDV black, CAV blue, the step's agents by what was executed: Go
green, Stop red, overridden orange), every junction's interaction graph on the map (cooperative
and conflict edges, one layer per junction and relation), the decisions as a log and, per
junction, its agents and box standstill over time, on the `sim_time` timeline. Map y points up
(SUMO's y is negated for the viewer). Written to a temporary file, renamed into place when the
episode ends; an aborted episode leaves nothing."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import rerun as rr
import rerun.blueprint as rrb
import sumolib

from hgrl.graph import build_graph
from hgrl.network.env import agent_id
from hgrl.recording.rerun_log import (
    BOX_RGB,
    CAV_RGB,
    CONF_RGB,
    COOP_RGB,
    GO_RGB,
    HDV_RGB,
    LANE_RGB,
    MAP_MARGIN_M,
    OVERRIDE_RGB,
    STOP_RGB,
    TIMELINE,
    _flip,
)


def network_blueprint(bounds, junctions: list[str]) -> rrb.Blueprint:
    """The map fitted to the network, each junction's conflict edges shown and its cooperative
    edges a hidden layer; the decision log; the agents and box standstill of every junction."""
    (x0, y0), (x1, y1) = bounds
    hidden = {f"/map/graph/{j}/cooperative": rrb.EntityBehavior(visible=False) for j in junctions}
    return rrb.Blueprint(
        rrb.Horizontal(
            rrb.Vertical(
                rrb.Spatial2DView(
                    origin="/map",
                    name="Network (vehicles: decision of the step; each junction's graph)",
                    visual_bounds=rrb.VisualBounds2D(x_range=(x0, x1), y_range=(y0, y1)),
                    overrides=hidden,
                ),
                rrb.TextLogView(origin="/decisions", name="Decisions"),
                row_shares=[3, 1],
            ),
            rrb.Vertical(
                rrb.TimeSeriesView(origin="/junctions/agents", name="Agents per junction"),
                rrb.TimeSeriesView(origin="/junctions/standstill_s", name="Box standstill per junction [s]"),
                rrb.TextDocumentView(origin="/episode", name="Episode"),
            ),
            column_shares=[3, 2],
        ),
        rrb.TimePanel(state="collapsed", timeline=TIMELINE, play_state="paused"),
        collapse_panels=True,
    )


def _rgb(is_cav: bool, info: dict | None) -> tuple[int, int, int]:
    if info is None or "executed" not in info:
        return CAV_RGB if is_cav else HDV_RGB
    if info.get("override"):
        return OVERRIDE_RGB
    return GO_RGB if info["executed"] else STOP_RGB


class NetworkRecorder:
    """An observer of `hgrl.network.episode.run_network_episode` writing one `.rrd`."""

    def __init__(self, path: Path, meta: dict[str, str]):
        self.path = Path(path)
        self.tmp = self.path.with_name(f".{self.path.name}.partial")
        self.meta = meta
        self.rec: rr.RecordingStream | None = None

    def begin(self, env, controller, scn) -> None:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        rid = f"{controller.name}-{scn.network}-d{scn.demand_vph:g}-p{scn.penetration:g}-s{scn.seed}"
        self.rec = rec = rr.RecordingStream("hgrl-network", recording_id=rid)
        net = sumolib.net.readNet(str(scn.net_file), withInternal=False)
        (x0, y0, x1, y1), m = net.getBoundary(), MAP_MARGIN_M
        junctions = [v.id for v in env.views]
        rec.save(self.tmp, default_blueprint=network_blueprint(((x0 - m, -y1 - m), (x1 + m, -y0 + m)), junctions))
        strips = [_flip(lane.getShape()) for edge in net.getEdges() for lane in edge.getLanes()]
        rec.log("/map/lanes", rr.LineStrips2D(strips, colors=LANE_RGB, radii=0.15, draw_order=0.0), static=True)
        for j in junctions:
            shape = list(net.getNode(j).getShape())
            rec.log(
                f"/map/boxes/{j}", rr.LineStrips2D([_flip(shape + shape[:1])], colors=BOX_RGB, radii=0.3), static=True
            )
            (cx, cy) = net.getNode(j).getCoord()
            rec.log(f"/map/labels/{j}", rr.Points2D([[cx, -cy]], labels=[j], radii=0.1, show_labels=True), static=True)
        info = "\n".join(f"| {k} | {v} |" for k, v in sorted({**self.meta, "junctions": len(junctions)}.items()))
        self._episode = f"## Network episode\n\n| key | value |\n|---|---|\n{info}\n"
        rec.log("/episode", rr.TextDocument(self._episode + "\n(running)", media_type="text/markdown"), static=True)
        self._log_state(env, {})

    def step(self, env, result, controller) -> None:
        self._log_state(env, result[4])

    def _log_state(self, env, infos: dict) -> None:
        rec = self.rec
        rec.set_time(TIMELINE, duration=float(env.time_s))
        seen: dict[str, tuple[np.ndarray, tuple[int, int, int]]] = {}
        lines = []
        for v in env.views:
            cx, cy = v.centre
            for vid, st in v.state.snapshot.vehicles.items():
                info = infos.get(agent_id(vid, v.id))
                if vid not in seen or info is not None:
                    seen[vid] = (np.array([st.x_m + cx, st.y_m + cy]), _rgb(st.is_cav, info))
                if info is not None and "executed" in info:
                    how = f" ({info['override']})" if info.get("override") else ""
                    lines.append(f"{v.id} {vid} {st.movement}: {'Go' if info['executed'] else 'Stop'}{how}")
            rec.log(f"/junctions/agents/{v.id}", rr.Scalars(len(v.state.agents)))
            rec.log(f"/junctions/standstill_s/{v.id}", rr.Scalars(v.standstill_s))
            self._log_graph(env, v)
        if seen:
            ids = sorted(seen)
            xy = np.array([seen[i][0] for i in ids])
            colors = np.array([seen[i][1] for i in ids], dtype=np.uint8)
            rec.log("/map/vehicles", rr.Points2D(_flip(xy), colors=colors, radii=1.2, draw_order=10.0))
        else:
            rec.log("/map/vehicles", rr.Clear(recursive=False))
        if lines:
            rec.log("/decisions", rr.TextLog("\n".join(lines), level="INFO"))

    def _log_graph(self, env, v) -> None:
        """The junction's interaction graph of its current agents, on the map."""
        rec, cx, cy = self.rec, *v.centre
        if not v.state.agents:
            for kind in ("cooperative", "conflict"):
                rec.log(f"/map/graph/{v.id}/{kind}", rr.Clear(recursive=False))
            return
        inp = v.graph_input()
        g = build_graph(inp, v.conflicts, env.cfg.graph.rho_c_m)
        xy = _flip(np.asarray(inp.xy_m, dtype=np.float64).reshape(-1, 2) + (cx, cy))
        for kind, mask, rgb in (("cooperative", g.coop, COOP_RGB), ("conflict", g.conf, CONF_RGB)):
            tgt, src = np.nonzero(mask)
            strips = np.stack([xy[src], xy[tgt]], axis=1) if len(src) else np.zeros((0, 2, 2))
            rec.log(f"/map/graph/{v.id}/{kind}", rr.LineStrips2D(strips, colors=rgb, radii=0.2, draw_order=5.0))

    def end(self, row: dict) -> None:
        text = "\n".join(f"| {k} | {v} |" for k, v in sorted(row.items()) if "." not in k)
        self.rec.log(
            "/episode",
            rr.TextDocument(
                f"{self._episode}\n## Result\n\n| metric | value |\n|---|---|\n{text}\n", media_type="text/markdown"
            ),
            static=True,
        )
        self.rec.flush()
        self.rec.disconnect()
        os.replace(self.tmp, self.path)

    def abort(self) -> None:
        if self.rec is not None:
            self.rec.disconnect()
        self.tmp.unlink(missing_ok=True)
