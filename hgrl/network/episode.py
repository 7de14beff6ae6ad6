"""One episode of a controller on one network cell, and its result row: the system metrics of the
network (travel time, delay, stops per vehicle, throughput, unfinished trips, collisions), the
surrogate safety measures, and the watchdog and safety columns of every junction.

The controllers of a network's rows: TL (Intersection I's fixed-time plan at every junction, with
or without a green-wave offset along W-E), NoTL (SUMO's priority junctions), the resolver alone
(every agent Go) and a graph policy (`NetworkPolicy`: one policy acting at every junction, its
graphs batched per step) trained on the network or on Intersection I (zero-shot)."""

from __future__ import annotations

import math
import tempfile
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from hgrl import __version__, metrics
from hgrl.config import Config
from hgrl.env.state import GO
from hgrl.episode import drive
from hgrl.network import scenario as network_scenario
from hgrl.network.env import NetworkEnv, agent_id

StepResult = tuple[dict, dict, dict, dict, dict]

# Per junction, `<junction>.<column>`: where the network's trouble is.
JUNCTION_COLUMNS = ("decisions", "overrides", "deadlock_s", "locked_up", "collisions", "ttc_conflicts", "pet_conflicts")


class NetworkController:
    """What acts on a network (`hgrl.episode.Controller` for `NetworkEnv`)."""

    name = "base"
    signalized = False
    green_wave = False
    controls_cavs = True
    last: dict[str, Any] = {}

    def act(self, env: NetworkEnv) -> dict[str, int]:
        raise NotImplementedError

    def observe(self, env: NetworkEnv, result: StepResult) -> None:
        return None


class NetworkTL(NetworkController):
    name = "tl"
    signalized = True
    controls_cavs = False

    def act(self, env: NetworkEnv) -> dict[str, int]:
        return {}


class NetworkTLWave(NetworkTL):
    """TL with each junction's plan offset by a link's travel time along W-E (a green wave)."""

    name = "tl_wave"
    green_wave = True


class NetworkNoTL(NetworkController):
    name = "notl"
    controls_cavs = False

    def act(self, env: NetworkEnv) -> dict[str, int]:
        return {}


class NetworkResolver(NetworkController):
    """Every agent of every junction Go: each junction's resolver alone orders its box."""

    name = "resolver"

    def act(self, env: NetworkEnv) -> dict[str, int]:
        return dict.fromkeys(env.agents, GO)


NETWORK_RULES = {c.name: c for c in (NetworkTL, NetworkTLWave, NetworkNoTL, NetworkResolver)}


class NetworkPolicy(NetworkController):
    """A graph policy (HGRL's actor-critic) acting at every junction: each junction's graph is
    the paper's, and the graphs of one step are one batch through the network (`hgrl.graph.collate`)."""

    def __init__(self, model, name: str, greedy: bool = True, seed: int = 0):
        import torch  # noqa: PLC0415  (torch loads only for a learned controller)

        self.name = name
        self.model = model.eval()
        self.greedy = greedy
        self.generator = torch.Generator().manual_seed(seed)
        self.last: dict = {}

    def act(self, env: NetworkEnv) -> dict[str, int]:
        import torch  # noqa: PLC0415

        from hgrl.graph import build_graph, collate  # noqa: PLC0415

        inputs = env.graph_inputs(self.model.dims.hdv_nodes)
        if not inputs:
            return {}
        rho, het = env.cfg.graph.rho_c_m, self.model.variant.heterogeneous
        graphs = [build_graph(inp, v.conflicts, rho, heterogeneous=het).arrays() for v, inp in inputs]
        with torch.no_grad():
            action, _, _, value, probs, _ = self.model.get_action_and_value(
                collate(graphs), generator=self.generator, greedy=self.greedy
            )
        names = [agent_id(a, v.id) for v, _ in inputs for a in v.state.agents]
        self.last = {"junctions": [v.id for v, _ in inputs], "go_prob": probs[:, 1], "value": value}
        return dict(zip(names, action.tolist(), strict=True))


def run_network_episode(
    cfg: Config,
    controller: NetworkController,
    network: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    horizon_s: float | None = None,
    scenario_dir: str | Path = network_scenario.ONE_OFF_DIR,
    sumo_dir: str | Path | None = None,
    ssm: bool = True,
    observer=None,
) -> tuple[dict, pd.DataFrame]:
    """One episode; returns (result row, per-vehicle table). `observer`: as `hgrl.episode.Observer`
    (begin, step, end, abort) on the network environment (hgrl.recording.network_log)."""
    scn, net = network_scenario.build(
        cfg,
        network,
        demand_vph,
        penetration,
        seed,
        signalized=controller.signalized,
        green_wave=controller.green_wave,
        horizon_s=horizon_s,
        out_dir=scenario_dir,
    )
    try:
        with tempfile.TemporaryDirectory() as tmp:
            out_dir = Path(sumo_dir) if sumo_dir is not None else Path(tmp)
            env = NetworkEnv(cfg, scn, net, out_dir, control=controller.controls_cavs, ssm=ssm)
            drive(env, controller, scn, observer)
            row, vehicles = episode_row(cfg, scn, env, controller.name)
        if observer is not None:
            observer.end(row)
    except BaseException:
        if observer is not None:
            observer.abort()
        raise
    return row, vehicles


def episode_row(cfg: Config, scn, env: NetworkEnv, controller: str) -> tuple[dict, pd.DataFrame]:
    """The result row of a closed network episode and its per-vehicle table (SUMO's outputs)."""
    stats = metrics.read_statistics(env.outputs.statistics)
    vehicles = metrics.vehicle_table(scn.route_file, env.outputs.tripinfo, stats["sim_end_s"])
    stops = _stops(env.outputs.tripinfo)
    vehicles["stops"] = vehicles["vehicle"].map(stops)
    warmup, horizon = cfg.episode.warmup_s, scn.horizon_s
    row = metrics.episode_metrics(vehicles, warmup, horizon)
    w = vehicles[(vehicles["scheduled_s"] >= warmup) & (vehicles["scheduled_s"] < horizon)]
    counters = env.counters()
    collisions = _collisions(env)
    row.update(
        delay_s=row["time_loss_s"],
        stops_per_vehicle=float(w.loc[w["inserted"], "stops"].mean()) if w["inserted"].any() else math.nan,
        # trips completed while the demand runs (after the warm-up), per hour: what the network passes
        throughput_vph=(
            float(vehicles["arrival_s"].between(warmup, horizon, inclusive="left").sum())
            / ((horizon - warmup) / 3600.0)
            if horizon > warmup
            else math.nan
        ),
        collisions=sum(collisions.values()),
        emergency_brakes=stats["emergency_brakes"],
        teleports=stats["teleports"],
        overrides=counters["overrides"],
        decisions=counters["decisions"],
        override_rate=counters["overrides"] / counters["decisions"] if counters["decisions"] else 0.0,
        hold_releases=counters["hold_releases"],
        deadlock_s=counters["deadlock_s"],
        locked_up=counters["locked_up"],
        drain_limit_hit=counters["drain_limit_hit"],
        sim_end_s=stats["sim_end_s"],
    )
    per_junction = {j: dict.fromkeys(JUNCTION_COLUMNS, 0) for j in env.network.junctions}
    for v in env.views:
        c = v.state.counters
        per_junction[v.id].update(
            decisions=c.decisions, overrides=c.overrides, deadlock_s=c.deadlock_s, locked_up=int(c.locked_up)
        )
    for j, n in collisions.items():
        if j in per_junction:
            per_junction[j]["collisions"] = n
    if env.outputs.ssm is not None:
        s = cfg.safety
        encounters = _read_ssm_where(env.outputs.ssm)
        row.update(
            metrics.safety_metrics(
                encounters[["ego", "foe", "ttc_s", "pet_s"]],
                vehicles,
                warmup,
                horizon,
                caps_s=(s.ttc_log_s, s.pet_log_s),
                conflict_s=(s.ttc_conflict_s, s.pet_conflict_s),
            )
        )
        junction_of = _nearest_junction(env, encounters)
        for name, below in (("ttc", s.ttc_conflict_s), ("pet", s.pet_conflict_s)):
            hit = encounters[encounters[f"{name}_s"] < below]
            for j, group in hit.groupby(junction_of.loc[hit.index]):
                if j in per_junction:
                    pairs = group[["ego", "foe"]].apply(lambda r: "|".join(sorted(r)), axis=1)
                    per_junction[j][f"{name}_conflicts"] = int(pairs.nunique())
    for j, cols in per_junction.items():
        row.update({f"{j}.{k}": v for k, v in cols.items()})
    row.update(
        controller=controller,
        network=scn.network,
        junctions=len(env.network.junctions),
        demand_vph=scn.demand_vph,
        penetration=scn.penetration,
        seed=scn.seed,
        horizon_s=scn.horizon_s,
        warmup_s=warmup,
        drain_max_s=cfg.episode.drain_max_s,
        step_length_s=cfg.sumo.step_length_s,
        conflict_source=cfg.env.conflict_source,
        junction_type=("traffic_light" if scn.signalized else cfg.scenario.junction_type),
        green_wave=int(scn.green_wave),
        hgrl_version=__version__,
    )
    return row, vehicles


def _stops(tripinfo_file: Path) -> dict[str, int]:
    """vehicle -> how often it stopped (SUMO's waitingCount)."""
    return {t.get("id"): int(t.get("waitingCount")) for t in ET.parse(tripinfo_file).getroot().iter("tripinfo")}


def _collisions(env: NetworkEnv) -> dict[str, int]:
    """Distinct colliding pairs by junction: the junction whose box or inbound lane it was on
    (`-` elsewhere: on a stub's exit)."""
    lanes = {lane: v.id for v in env.views for lane in v.inbound_lanes}
    out: dict[str, set] = {}
    for c in ET.parse(env.outputs.collisions).getroot().iter("collision"):
        lane = c.get("lane", "")
        j = lanes.get(lane) or next((v.id for v in env.views if lane.startswith(v.box_prefix)), "-")
        out.setdefault(j, set()).add(frozenset((c.get("collider"), c.get("victim"))))
    return {j: len(p) for j, p in out.items()}


def _read_ssm_where(ssm_file: Path) -> pd.DataFrame:
    """`hgrl.metrics.read_ssm` with where each encounter's minimum TTC (else its PET) happened."""
    rows = []
    for c in ET.parse(ssm_file).getroot().iter("conflict"):
        ttc, pet = c.find("minTTC"), c.find("PET")
        where = ttc if ttc is not None and ttc.get("position") not in (None, "NA") else pet
        pos = where.get("position") if where is not None else None
        x, y = (float(p) for p in pos.split(",")) if pos not in (None, "NA") else (math.nan, math.nan)
        rows.append(
            {
                "ego": c.get("ego"),
                "foe": c.get("foe"),
                "ttc_s": float(ttc.get("value")) if ttc is not None else math.nan,
                "pet_s": float(pet.get("value")) if pet is not None else math.nan,
                "x_m": x,
                "y_m": y,
            }
        )
    return pd.DataFrame(rows, columns=["ego", "foe", "ttc_s", "pet_s", "x_m", "y_m"])


def _nearest_junction(env: NetworkEnv, encounters: pd.DataFrame) -> pd.Series:
    """The junction nearest each encounter's position."""
    if encounters.empty:
        return pd.Series(dtype=object)
    ids = [v.id for v in env.views]
    centres = np.array([v.centre for v in env.views])
    xy = encounters[["x_m", "y_m"]].to_numpy(float)
    d = ((xy[:, None, :] - centres[None, :, :]) ** 2).sum(-1)
    nearest = np.where(np.isnan(d).all(axis=1), -1, np.nanargmin(np.nan_to_num(d, nan=np.inf), axis=1))
    return pd.Series([ids[k] if k >= 0 else "-" for k in nearest], index=encounters.index)
