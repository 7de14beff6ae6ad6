"""(network, demand, penetration, seed) -> SUMO network and route files (params.yaml `scenario.networks`).

A grid network is built from the plain files of Intersection I: every junction is I's junction
(three lanes per approach, one per movement: 0 right, 1 through, 2 left; W-E the major road),
`link_m` from centre to centre, with I's 115 m stubs (100 m approach and exit lanes) on every
side without a neighbour. Junctions are named by column letter and row digit (A0, B0, ... along
W-E; row 0 the northmost); edges `<from>-<to>`, a stub node `<junction><side>` (A0W). A file
network is the user's SUMO network, its junctions and boundary entrances listed.

Demand: Poisson arrivals on every boundary entrance at the demand level; each vehicle's route is a
walk through the network, drawn at the departure: at every listed junction it turns by
`turning_ratios` (over the turns the junction has, less those that lead back to a junction it
passed), elsewhere it follows the one way on; it ends where the network ends. The CAV draw is
one uniform per vehicle from a stream of its own, as at one intersection (hgrl.scenario.demand).
"""

from __future__ import annotations

import math
import os
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
import sumolib

from hgrl import conflicts
from hgrl import scenario as single
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError, NetworkConfig, check_demand, check_penetration
from hgrl.scenario import Movement

ONE_OFF_DIR = "data/runs/network-scenarios"  # one-off commands' default (hgrl.scenario.ONE_OFF_DIR)
STUB_M = 115.0  # centre to a boundary stub's end: I's 100 m lanes once netconvert cuts them
SIDES = ("N", "E", "S", "W")
_STEP = {"N": (0, -1), "E": (1, 0), "S": (0, 1), "W": (-1, 0)}  # (column, row) towards the side
# a vehicle arriving from `leg` turning right, going straight, turning left leaves towards:
_EXIT_SIDE = {
    "N": {"R": "W", "S": "S", "L": "E"},
    "E": {"R": "N", "S": "W", "L": "S"},
    "S": {"R": "E", "S": "N", "L": "W"},
    "W": {"R": "S", "S": "E", "L": "N"},
}
_LANE = {"R": 0, "S": 1, "L": 2}  # I's dedicated lane of each turn
_TURN = {"r": "R", "R": "R", "s": "S", "l": "L", "L": "L"}  # sumolib's directions (R, L: partly)


@dataclass(frozen=True)
class Network:
    """A built network: its file, its controlled junctions and their movements, its entrances."""

    name: str
    net_file: Path
    junctions: tuple[str, ...]
    movements: dict[str, tuple[Movement, ...]]  # junction -> its movements, by link index
    entrances: tuple[str, ...]  # boundary entrance edges

    def movement_of(self, junction: str, in_edge: str, out_edge: str) -> str | None:
        for m in self.movements[junction]:
            if m.in_edge == in_edge and m.out_edge == out_edge:
                return m.name
        return None


@dataclass(frozen=True)
class NetworkScenario:
    """One cell of a network: what `hgrl.sim.sumo_args` and the network environment read."""

    network: str
    demand_vph: float
    penetration: float
    seed: int
    horizon_s: float
    signalized: bool
    green_wave: bool
    net_file: Path
    route_file: Path

    def params(self) -> dict:
        return {
            "network": self.network,
            "demand_vph": self.demand_vph,
            "penetration": self.penetration,
            "seed": self.seed,
            "horizon_s": self.horizon_s,
            "signalized": self.signalized,
            "green_wave": self.green_wave,
        }


def spec(cfg: Config, name: str) -> NetworkConfig:
    nets = cfg.scenario.networks
    if name not in nets:
        known = ", ".join(nets) or "none"
        raise ConfigError(f"network: unknown network {name!r} (scenario.networks: {known})")
    return nets[name]


def junction_name(col: int, row: int) -> str:
    return f"{chr(ord('A') + col)}{row}"


# -- the grid's plain files --------------------------------------------------------------------


def _grid_plain(spec: NetworkConfig, cfg: Config, signalized: bool, green_wave: bool, tmp: str) -> list[str]:
    """netconvert's arguments for the plain files of a grid, written into `tmp`."""
    link = spec.link_m
    kind = "traffic_light" if signalized else cfg.scenario.junction_type
    nodes, edges, cons = ET.Element("nodes"), ET.Element("edges"), ET.Element("connections")
    exists = {(c, r) for c in range(spec.cols) for r in range(spec.rows)}

    def toward(c: int, r: int, side: str) -> str:
        dc, dr = _STEP[side]
        return junction_name(c + dc, r + dr) if (c + dc, r + dr) in exists else f"{junction_name(c, r)}{side}"

    for c, r in sorted(exists):
        j = junction_name(c, r)
        x, y = c * link, -r * link
        nodes.append(ET.Element("node", {"id": j, "x": f"{x:g}", "y": f"{y:g}", "type": kind, "radius": "4.5"}))
        for side in SIDES:
            dc, dr = _STEP[side]
            other = toward(c, r, side)
            priority = "2" if side in "EW" else "1"  # W-E is the major road, as at Intersection I
            if (c + dc, r + dr) not in exists:  # a boundary stub, its entrance and its exit
                sx, sy = x + dc * STUB_M, y - dr * STUB_M
                nodes.append(ET.Element("node", {"id": other, "x": f"{sx:g}", "y": f"{sy:g}", "type": "dead_end"}))
                edges.append(_edge(f"{other}-{j}", other, j, priority))
            edges.append(_edge(f"{j}-{other}", j, other, priority))  # the link to a neighbour: its own entrance
        for leg in SIDES:
            src = toward(c, r, leg)
            for turn, side in _EXIT_SIDE[leg].items():
                lane = str(_LANE[turn])
                dst = toward(c, r, side)
                cons.append(
                    ET.Element(
                        "connection", {"from": f"{src}-{j}", "to": f"{j}-{dst}", "fromLane": lane, "toLane": lane}
                    )
                )
    files = {"nod": nodes, "edg": edges, "con": cons}
    args = []
    if signalized:
        files["tll"] = _signal_plans(spec, cfg, green_wave)
        args += ["--tllogic-files", os.path.join(tmp, "plan.tll.xml")]
    for ext, root in files.items():
        path = os.path.join(tmp, "plan.tll.xml" if ext == "tll" else f"grid.{ext}.xml")
        single._write_xml(root, path)
    return args + [
        "--node-files",
        os.path.join(tmp, "grid.nod.xml"),
        "--edge-files",
        os.path.join(tmp, "grid.edg.xml"),
        "--connection-files",
        os.path.join(tmp, "grid.con.xml"),
    ]


def _edge(eid: str, frm: str, to: str, priority: str) -> ET.Element:
    attrs = {"id": eid, "from": frm, "to": to, "numLanes": "3", "speed": "13.89", "priority": priority}
    return ET.Element("edge", attrs)


def _signal_plans(spec: NetworkConfig, cfg: Config, green_wave: bool) -> ET.Element:
    """Intersection I's fixed-time plan at every junction (tl.green_s, tl.yellow_s); with
    `green_wave`, each junction's plan offset along W-E by the travel time of a link at the speed
    limit, so that a platoon released eastwards meets the next green (the link indices of the grid's
    junctions are I's: the plan's states apply unchanged)."""
    plan = ET.parse(single.SCENARIO_DIR / "I" / "I.tll.xml").getroot()
    logic = plan.find("tlLogic")
    for phase in logic.iter("phase"):
        yellow = "y" in phase.get("state")
        phase.set("duration", str(cfg.tl.yellow_s if yellow else cfg.tl.green_s))
    cycle = sum(float(p.get("duration")) for p in logic.iter("phase"))
    out = ET.Element("tlLogics")
    for c in range(spec.cols):
        for r in range(spec.rows):
            one = ET.fromstring(ET.tostring(logic))
            one.set("id", junction_name(c, r))
            # SUMO runs a plan of offset o at cycle time t - o (measured: tests/test_network.py), so
            # junction c, offset by c link times, turns W-green c link times after junction A.
            t_link = spec.link_m / 13.89
            one.set("offset", f"{(c * t_link) % cycle:.2f}" if green_wave else "0")
            out.append(one)
    return out


# -- building --------------------------------------------------------------------------------


def build_network(
    cfg: Config, name: str, out_dir: str | Path, signalized: bool = False, green_wave: bool = False
) -> Network:
    """The network `name` of scenario.networks: built with netconvert (a grid) or read (a file),
    checked (hgrl.network.scenario.check) and its junctions' movements read."""
    s = spec(cfg, name)
    key = f"scenario.networks.{name}"
    if green_wave and not signalized:
        raise ConfigError(f"{key}: a green wave needs the signalized network")
    if s.layout == "file":
        if signalized:
            raise ConfigError(f"{key}: layout file: the signal plans are the user's network's (no TL rows built)")
        net_file = Path(s.net_file)
        if not net_file.is_file():
            raise ConfigError(f"{key}.net_file: no such file: {net_file}")
        junctions = tuple(s.junctions)
    else:
        kind = ("tl-wave" if green_wave else "tl") if signalized else cfg.scenario.junction_type
        net_file = Path(out_dir) / "nets" / f"{name}.{kind}.net.xml"
        with tempfile.TemporaryDirectory() as tmp:
            args = [
                single.sumo_binary("netconvert"),
                *_grid_plain(s, cfg, signalized, green_wave, tmp),
                "--no-turnarounds",
                "true",
                "--default.lanewidth",
                "3.5",
                "--offset.disable-normalization",
                "true",
                "--no-warnings",
                "true",
            ]

            def run(path: str) -> None:
                done = subprocess.run(args + ["--output-file", path], capture_output=True, text=True)
                if done.returncode != 0:
                    raise RuntimeError(f"netconvert failed for network {name}: {done.stderr.strip()}")
                text = Path(path).read_text()
                Path(path).write_text(single._GENERATED_HEADER.sub("", text, count=1))

            # netconvert once per process and inputs (every episode and policy load builds its
            # network), unless the file was touched since; the key holds the plain files' bytes,
            # not their temporary paths, which differ on every call
            plain = [f for f in args if f.startswith(tmp)]
            inputs = (*(a.replace(tmp, "") for a in args), *(Path(f).read_bytes() for f in plain))
            if single._BUILT.get(net_file) != (inputs, single._stamp(net_file)):
                atomic_write(net_file, run)
                single._BUILT[net_file] = (inputs, single._stamp(net_file))
        junctions = tuple(junction_name(c, r) for r in range(s.rows) for c in range(s.cols))
    return check(cfg, name, net_file, junctions)


def check(cfg: Config, name: str, net_file: Path, junctions: tuple[str, ...]) -> Network:
    """The network's junctions, movements and entrances, or ConfigError naming the key at fault:
    a listed junction the network lacks or whose movements never conflict, a movement without a
    lane of its own, a link between junctions shorter than the control zone, an entrance that is
    not on the network's boundary."""
    s = spec(cfg, name)
    key = f"scenario.networks.{name}"
    net = read_net(str(net_file))
    node_ids = {n.getID() for n in net.getNodes()}
    moves = {}
    for j in junctions:
        if j not in node_ids:
            raise ConfigError(f"{key}.junctions: no junction {j!r} in {net_file}")
        moves[j] = junction_movements(net, j, key)
        node = net.getNode(j)
        if not any(node.areFoes(a.link_index, b.link_index) for a in moves[j] for b in moves[j] if a != b):
            raise ConfigError(f"{key}.junctions: junction {j!r} has no conflicting movements (nothing to control)")
    widths = {j: len(moves[j]) for j in junctions}
    if len(set(widths.values())) > 1:
        raise ConfigError(
            f"{key}.junctions: one policy acts at every junction, so each needs as many movements; got "
            + ", ".join(f"{j} {n}" for j, n in widths.items())
        )
    listed = set(junctions)
    zone = cfg.env.control_zone_m
    for j in junctions:
        for edge in net.getNode(j).getIncoming():
            if edge.getFromNode().getID() in listed and edge.getLength() < zone:
                where = f"{key}.link_m" if s.layout == "grid" else f"{key}.junctions"
                raise ConfigError(
                    f"{where}: the link {edge.getID()} is {edge.getLength():.1f} m, shorter than the control zone "
                    f"(env.control_zone_m = {zone:g} m)"
                )
    if s.layout == "grid":
        entrances = tuple(e.getID() for e in net.getEdges() if not e.getIncoming())
    else:
        edge_ids = {e.getID() for e in net.getEdges()}
        for e in s.entrances:
            if e not in edge_ids:
                raise ConfigError(f"{key}.entrances: no edge {e!r} in {net_file}")
            if net.getEdge(e).getIncoming():
                raise ConfigError(f"{key}.entrances: edge {e!r} is not a boundary entrance (vehicles drive onto it)")
        entrances = tuple(s.entrances)
    return Network(name, Path(net_file), junctions, moves, tuple(sorted(entrances)))


@cache
def read_net(net_file: str):
    return sumolib.net.readNet(net_file, withFoes=True, withPrograms=True)


def junction_movements(net, junction: str, key: str = "junction") -> tuple[Movement, ...]:
    """A junction's movements, by link index: the leg is the side the in-edge arrives from (its
    last segment's heading), the turn SUMO's direction of the connection. Each movement must have
    one lane of its own, as the environment's agents, queues and resolver assume."""
    node = net.getNode(junction)
    found = []
    for conn in node.getConnections():
        direction = conn.getDirection()
        if direction not in _TURN:  # a turnaround
            continue
        in_edge = conn.getFrom()
        (x0, y0), (x1, y1) = in_edge.getShape()[-2:]
        heading = math.degrees(math.atan2(x1 - x0, y1 - y0)) % 360  # clockwise from north
        leg = SIDES[int(((heading + 180) % 360 + 45) // 90) % 4]  # where the vehicles come from
        found.append(
            Movement(
                leg=leg,
                turn=_TURN[direction],
                in_edge=in_edge.getID(),
                in_lane=conn.getFromLane().getIndex(),
                out_edge=conn.getTo().getID(),
                link_index=node.getLinkIndex(conn),
            )
        )
    by_name: dict[str, Movement] = {}
    for m in found:
        if m.name in by_name and by_name[m.name].in_edge != m.in_edge:
            raise ConfigError(f"{key}.junctions: junction {junction!r} has two approaches from {m.leg}")
        if m.name in by_name:
            raise ConfigError(
                f"{key}.junctions: junction {junction!r}: movement {m.name} uses lanes {by_name[m.name].lane_id} and "
                f"{m.lane_id}; the environment needs one lane per movement"
            )
        by_name[m.name] = m
    lanes: dict[str, str] = {}
    for m in found:
        if m.lane_id in lanes:
            raise ConfigError(
                f"{key}.junctions: junction {junction!r}: lane {m.lane_id} serves {lanes[m.lane_id]} and {m.name}; "
                "the environment needs one lane per movement"
            )
        lanes[m.lane_id] = m.name
    return tuple(sorted(found, key=lambda m: m.link_index))


# -- demand ----------------------------------------------------------------------------------


def walk(network: Network, ratios: dict[str, float], entrance: str, rng: np.random.Generator) -> tuple[str, ...]:
    """One vehicle's route from `entrance` (module docstring): the edges it drives."""
    net = read_net(str(network.net_file))
    listed = set(network.junctions)
    edges = [entrance]
    passed: set[str] = set()
    while True:
        node = net.getEdge(edges[-1]).getToNode()
        j = node.getID()
        if j in listed:
            passed.add(j)
            options = [
                m
                for m in network.movements[j]
                if m.in_edge == edges[-1] and net.getEdge(m.out_edge).getToNode().getID() not in passed
            ]
            weights = np.array([ratios.get(m.turn, 0.0) for m in options])
            if not options or weights.sum() <= 0:
                options = [m for m in network.movements[j] if m.in_edge == edges[-1]]  # every way on leads back
                weights = np.array([ratios.get(m.turn, 0.0) for m in options])
            if weights.sum() <= 0:
                raise ConfigError(
                    f"scenario.networks.{network.name}.turning_ratios: give the vehicles on {edges[-1]} no turn "
                    f"at junction {j}"
                )
            edges.append(options[int(rng.choice(len(options), p=weights / weights.sum()))].out_edge)
            continue
        ways = sorted({c.getTo().getID() for c in net.getEdge(edges[-1]).getOutgoing()})
        if not ways:
            return tuple(edges)
        if len(ways) > 1:
            raise ConfigError(
                f"scenario.networks.{network.name}.junctions: node {j} branches ({', '.join(ways)}) and is not listed"
            )
        edges.append(ways[0])


def demand(
    cfg: Config, network: Network, demand_vph: float, penetration: float, seed: int, horizon_s: float
) -> list[tuple[float, str, tuple[str, ...], str]]:
    """Seeded demand: (depart_s, entrance, route edges, 'cav' | 'hdv') sorted by departure and
    entrance. Arrivals, routes and types draw from streams of their own, so one seed at a higher
    penetration keeps the arrivals and routes and turns a superset of the vehicles into CAVs."""
    arrivals_seq, routes_seq, types_seq = np.random.SeedSequence(seed).spawn(3)
    arrivals_rng = np.random.default_rng(arrivals_seq)
    routes_rng = np.random.default_rng(routes_seq)
    types_rng = np.random.default_rng(types_seq)
    rate = demand_vph / 3600.0
    ratios = spec(cfg, network.name).turning_ratios
    arrivals = []
    for entrance in network.entrances:
        t = arrivals_rng.exponential(1.0 / rate)
        while t < horizon_s:
            arrivals.append((round(float(t), 2), entrance))
            t += arrivals_rng.exponential(1.0 / rate)
    arrivals.sort()
    routes = [walk(network, ratios, entrance, routes_rng) for _, entrance in arrivals]
    draws = types_rng.random(len(arrivals))
    return [
        (t, entrance, route, "cav" if u < penetration else "hdv")
        for (t, entrance), route, u in zip(arrivals, routes, draws, strict=True)
    ]


def route_id(network: Network, edges: tuple[str, ...]) -> str:
    """A route's name: its entrance and the turns it takes at the listed junctions (A0W-A0:SSL)."""
    turns = []
    for a, b in zip(edges, edges[1:], strict=False):
        for j in network.junctions:
            name = network.movement_of(j, a, b)
            if name is not None:
                turns.append(name.split("-")[1])
                break
    return f"{edges[0]}:{''.join(turns)}"


def build_routes(
    cfg: Config, network: Network, demand_vph: float, penetration: float, seed: int, horizon_s: float, out_dir: Path
) -> Path:
    root = ET.Element("routes")
    root.append(single._vtype(cfg, "hdv", "yellow"))
    root.append(single._vtype(cfg, "cav", "cyan"))
    first_lane = {m.in_edge + ">" + m.out_edge: m.in_lane for ms in network.movements.values() for m in ms}
    trips = demand(cfg, network, demand_vph, penetration, seed, horizon_s)
    ids = [route_id(network, edges) for _, _, edges, _ in trips]  # once per trip
    routes: dict[str, tuple[str, ...]] = {}
    for rid, (_, _, edges, _) in zip(ids, trips, strict=True):
        routes.setdefault(rid, edges)
    for rid in sorted(routes):
        root.append(ET.Element("route", {"id": rid, "edges": " ".join(routes[rid])}))
    counts: dict[str, int] = {}
    for rid, (depart_s, entrance, edges, vtype) in zip(ids, trips, strict=True):
        k = counts.get(entrance, 0)
        counts[entrance] = k + 1
        lane = first_lane.get(f"{edges[0]}>{edges[1]}", 0) if len(edges) > 1 else 0
        root.append(
            ET.Element(
                "vehicle",
                {
                    "id": f"{entrance}.{k}",
                    "type": vtype,
                    "route": rid,
                    "depart": f"{depart_s:.2f}",
                    "departLane": str(lane),
                    "departPos": "base",
                    "departSpeed": "max",
                },
            )
        )
    name = f"{network.name}-d{demand_vph:g}-p{penetration:g}-s{seed}-h{horizon_s:g}.rou.xml"
    route_file = Path(out_dir) / "routes" / name
    atomic_write(route_file, lambda path: single._write_xml(root, path))
    return route_file


def build(
    cfg: Config,
    name: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    signalized: bool = False,
    green_wave: bool = False,
    horizon_s: float | None = None,
    out_dir: str | Path = ONE_OFF_DIR,
) -> tuple[NetworkScenario, Network]:
    """Network and seeded demand for one cell of a network."""
    check_demand(demand_vph)
    check_penetration(penetration)
    horizon_s = cfg.episode.horizon_s if horizon_s is None else horizon_s
    out_dir = Path(out_dir)
    network = build_network(cfg, name, out_dir, signalized, green_wave)
    # the routes do not depend on the signals: drawn on the unsignalized network's movements (the same)
    route_file = build_routes(cfg, network, demand_vph, penetration, seed, horizon_s, out_dir)
    scn = NetworkScenario(
        name, demand_vph, penetration, seed, horizon_s, signalized, green_wave, network.net_file, route_file
    )
    return scn, network


def conflict_maps(cfg: Config, network: Network) -> dict[str, dict[str, frozenset[str]]]:
    """junction -> (movement -> the movements it conflicts with), by env.conflict_source: the
    paper's table (every grid junction is Intersection I), or derived from the junction's foes
    in the network as `hgrl.conflicts.derived_relation` derives them at one intersection."""
    net = read_net(str(network.net_file))
    out = {}
    for j in network.junctions:
        moves = network.movements[j]
        names = [m.name for m in moves]
        if cfg.env.conflict_source == "paper":
            rel = conflicts.paper_relation()
        else:
            node = net.getNode(j)
            rel = frozenset(
                frozenset((a.name, b.name))
                for a in moves
                for b in moves
                if a.link_index < b.link_index and node.areFoes(a.link_index, b.link_index)
            )
        out[j] = conflicts.conflict_map(rel, names)
    return out


def route_file_routes(route_file: Path) -> dict[str, tuple[str, ...]]:
    """vehicle id -> the edges of its route, from a route file of `build_routes`."""
    root = ET.parse(route_file).getroot()
    edges = {r.get("id"): tuple(r.get("edges").split()) for r in root.iter("route")}
    return {v.get("id"): edges[v.get("route")] for v in root.iter("vehicle")}


def route_file_vehicles(network: Network, route_file: Path) -> dict[str, tuple[bool, dict[str, str]]]:
    """vehicle id -> (is a CAV, junction -> its movement there) for every vehicle of a route file:
    what the network environment knows of each vehicle from the start (hgrl.env.reader's static
    part, per junction)."""
    root = ET.parse(route_file).getroot()
    by_route = {}
    for r in root.iter("route"):
        edges = r.get("edges").split()
        moves = {}
        for a, b in zip(edges, edges[1:], strict=False):
            for j in network.junctions:
                name = network.movement_of(j, a, b)
                if name is not None:
                    moves[j] = name
        by_route[r.get("id")] = moves
    return {v.get("id"): (v.get("type") == "cav", by_route[v.get("route")]) for v in root.iter("vehicle")}
