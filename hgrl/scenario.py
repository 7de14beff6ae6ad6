"""(intersection, demand, penetration, seed) -> SUMO network and route files, built with netconvert."""

from __future__ import annotations

import os
import re
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import numpy as np
import sumo
import sumolib

from hgrl.atomic import atomic_write
from hgrl.config import Config, check_demand, check_intersection, check_penetration

# Where one-off commands (hgrl.cli.run, train, evaluate, conflicts) build their scenarios by
# default: outside the `scenarios` stage's output (data/scenarios), so that `dvc status` stays
# clean after them; the stages pass their own folders.
ONE_OFF_DIR = "data/runs/scenarios"
SCENARIO_DIR = Path(__file__).resolve().parent.parent / "scenarios"
JUNCTION_ID = "C"
_TURN = {"r": "R", "s": "S", "l": "L"}


def sumo_binary(name: str) -> str:
    """Path of a SUMO tool shipped by the eclipse-sumo wheel (never a system SUMO)."""
    return os.path.join(sumo.SUMO_HOME, "bin", name)


@cache
def sumo_version() -> str:
    out = subprocess.run([sumo_binary("sumo"), "--version"], capture_output=True, text=True)
    first = out.stdout.splitlines()[0]  # "Eclipse SUMO sumo Version 1.28.0"
    return first.rsplit(" ", 1)[-1]


@dataclass(frozen=True)
class Movement:
    """One movement of the junction: the vehicles of `leg` turning `turn` (R, S, L)."""

    leg: str  # arrival leg: N, E, S, W
    turn: str
    in_edge: str
    in_lane: int  # the dedicated lane of the movement on in_edge
    out_edge: str
    link_index: int  # index of the junction link (request index in the net file)

    @property
    def name(self) -> str:
        return f"{self.leg}-{self.turn}"

    @property
    def lane_id(self) -> str:
        return f"{self.in_edge}_{self.in_lane}"


@dataclass(frozen=True)
class Scenario:
    intersection: str
    demand_vph: float
    penetration: float
    seed: int
    horizon_s: float
    signalized: bool
    net_file: Path
    route_file: Path

    def params(self) -> dict:
        return {
            "intersection": self.intersection,
            "demand_vph": self.demand_vph,
            "penetration": self.penetration,
            "seed": self.seed,
            "horizon_s": self.horizon_s,
            "signalized": self.signalized,
        }


def movements(net_file: str | Path) -> tuple[Movement, ...]:
    """The junction's movements, read from the generated network, ordered by link index."""
    return _movements(str(net_file))


@cache
def _movements(net_file: str) -> tuple[Movement, ...]:
    net = sumolib.net.readNet(net_file)
    node = net.getNode(JUNCTION_ID)
    found = []
    for conn in node.getConnections():
        in_edge = conn.getFrom().getID()
        found.append(
            Movement(
                leg=in_edge.split("_")[0],
                turn=_TURN[conn.getDirection()],
                in_edge=in_edge,
                in_lane=conn.getFromLane().getIndex(),
                out_edge=conn.getTo().getID(),
                link_index=node.getLinkIndex(conn),
            )
        )
    return tuple(sorted(found, key=lambda m: m.link_index))


_GENERATED_HEADER = re.compile(r"<!-- generated on .*?-->\n*", re.DOTALL)


def _write_xml(root: ET.Element, path: str) -> None:
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="UTF-8", xml_declaration=True)


def build_network(cfg: Config, intersection: str, signalized: bool, out_dir: Path) -> Path:
    """Run netconvert on the plain files of scenarios/<intersection>/; returns the net file."""
    check_intersection(intersection)
    src = SCENARIO_DIR / intersection
    kind = "tl" if signalized else cfg.scenario.junction_type  # one file per junction type
    net_file = Path(out_dir) / "nets" / f"{intersection}.{kind}.net.xml"
    args = [
        sumo_binary("netconvert"),
        "--edge-files",
        str(src / f"{intersection}.edg.xml"),
        "--connection-files",
        str(src / f"{intersection}.con.xml"),
        "--no-turnarounds",
        "true",
        "--default.lanewidth",
        "3.5",
        "--offset.disable-normalization",
        "true",  # keep the junction centre at (0, 0)
        "--no-warnings",
        "true",
    ]
    with tempfile.TemporaryDirectory() as tmp:
        nodes = ET.parse(src / f"{intersection}.nod.xml").getroot()
        for node in nodes.iter("node"):
            if node.get("id") == JUNCTION_ID:
                node.set("type", "traffic_light" if signalized else cfg.scenario.junction_type)
        nod = os.path.join(tmp, "nodes.nod.xml")
        _write_xml(nodes, nod)
        args += ["--node-files", nod]
        if signalized:
            plan = ET.parse(src / f"{intersection}.tll.xml").getroot()
            for phase in plan.iter("phase"):
                yellow = "y" in phase.get("state")
                phase.set("duration", str(cfg.tl.yellow_s if yellow else cfg.tl.green_s))
            tll = os.path.join(tmp, "plan.tll.xml")
            _write_xml(plan, tll)
            args += ["--tllogic-files", tll]

        def run(path: str) -> None:
            done = subprocess.run(args + ["--output-file", path], capture_output=True, text=True)
            if done.returncode != 0:
                raise RuntimeError(f"netconvert failed for {intersection}: {done.stderr.strip()}")
            # netconvert's header comment carries the wall-clock time; without it the net file
            # is a pure function of the source files and params (byte-identical on every build).
            text = Path(path).read_text()
            Path(path).write_text(_GENERATED_HEADER.sub("", text, count=1))

        # The temporary files by name and content (their folder is new on every call).
        named = tuple(os.path.relpath(a, tmp) if a.startswith(tmp) else a for a in args)
        inputs = (named, *(Path(f).read_bytes() for f in args if f.startswith(tmp)))
        key = (inputs, *(_stamp(src / f"{intersection}.{ext}.xml") for ext in ("edg", "con")))
        if _BUILT.get(net_file) == (key, _stamp(net_file)):
            return net_file  # built by this process from the same inputs, untouched since
        atomic_write(net_file, run)
        _BUILT[net_file] = (key, _stamp(net_file))
    return net_file


# net file -> (its inputs, its stamp) as this process last built it: a training worker plays many
# episodes of one network, and netconvert costs about 0.2 s a run (5 % of a training episode).
_BUILT: dict[Path, tuple] = {}


def _stamp(path: Path) -> tuple[int, int] | None:
    try:
        st = path.stat()
    except FileNotFoundError:
        return None
    return st.st_mtime_ns, st.st_size


def _lane_rates_vps(cfg: Config, moves: tuple[Movement, ...], demand_vph: float) -> dict[str, float]:
    """Arrival rate [veh/s] per movement: an entrance's demand split over its movements."""
    rates = {}
    for leg in sorted({m.leg for m in moves}):
        leg_moves = [m for m in moves if m.leg == leg]
        ratios = cfg.scenario.turning_ratios
        weights = [1.0 if ratios is None else ratios.get(m.turn, 0.0) for m in leg_moves]
        total = sum(weights)
        if total == 0:
            raise ValueError(f"scenario.turning_ratios give entrance {leg} no movement")
        for m, w in zip(leg_moves, weights, strict=True):
            rates[m.name] = demand_vph / 3600.0 * w / total
    return rates


def _vtype(cfg: Config, type_id: str, color: str) -> ET.Element:
    v = cfg.vehicles
    return ET.Element(
        "vType",
        {
            "id": type_id,
            "carFollowModel": "IDM",
            "accel": str(v.accel_mps2),
            "decel": str(v.decel_mps2),
            "emergencyDecel": str(v.emergency_decel_mps2),
            "maxSpeed": str(v.max_speed_mps),
            "length": str(v.length_m),
            "minGap": str(v.min_gap_m),
            "tau": str(v.tau_s),
            "speedFactor": "1",
            "speedDev": "0",
            "emissionClass": v.emission_class,
            # Lanes are dedicated per movement: vehicles depart on theirs and never need to change.
            "lcSpeedGain": "0",
            "lcKeepRight": "0",
            "color": color,
        },
    )


def demand(
    cfg: Config,
    moves: tuple[Movement, ...],
    demand_vph: float,
    penetration: float,
    seed: int,
    horizon_s: float,
) -> list[tuple[float, str, str]]:
    """Seeded demand: (depart_s, movement, 'cav' | 'hdv') sorted by departure.

    Arrivals per lane are Poisson (exponential headways). The CAV draw uses its own stream
    of the seed, one uniform per vehicle, so for one seed a higher penetration keeps the
    same arrivals and turns a superset of the vehicles into CAVs.
    """
    arrivals_seq, types_seq = np.random.SeedSequence(seed).spawn(2)
    arrivals_rng = np.random.default_rng(arrivals_seq)
    types_rng = np.random.default_rng(types_seq)
    rates = _lane_rates_vps(cfg, moves, demand_vph)
    trips = []
    for m in moves:
        rate = rates[m.name]
        if rate <= 0:
            continue
        t = arrivals_rng.exponential(1.0 / rate)
        while t < horizon_s:
            trips.append((round(float(t), 2), m.name))
            t += arrivals_rng.exponential(1.0 / rate)
    trips.sort()
    draws = types_rng.random(len(trips))
    return [(t, name, "cav" if u < penetration else "hdv") for (t, name), u in zip(trips, draws, strict=True)]


def build_routes(
    cfg: Config,
    net_file: Path,
    intersection: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    horizon_s: float,
    out_dir: Path,
) -> Path:
    moves = movements(net_file)
    by_name = {m.name: m for m in moves}
    root = ET.Element("routes")
    root.append(_vtype(cfg, "hdv", "yellow"))
    root.append(_vtype(cfg, "cav", "cyan"))
    for m in moves:
        root.append(ET.Element("route", {"id": m.name, "edges": f"{m.in_edge} {m.out_edge}"}))
    counts: dict[str, int] = {}
    for depart_s, name, vtype in demand(cfg, moves, demand_vph, penetration, seed, horizon_s):
        k = counts.get(name, 0)
        counts[name] = k + 1
        root.append(
            ET.Element(
                "vehicle",
                {
                    "id": f"{name}.{k}",
                    "type": vtype,
                    "route": name,
                    "depart": f"{depart_s:.2f}",
                    "departLane": str(by_name[name].in_lane),
                    "departPos": "base",
                    "departSpeed": "max",
                },
            )
        )
    name = f"{intersection}-d{demand_vph:g}-p{penetration:g}-s{seed}-h{horizon_s:g}.rou.xml"
    route_file = Path(out_dir) / "routes" / name
    atomic_write(route_file, lambda path: _write_xml(root, path))
    return route_file


def build(
    cfg: Config,
    intersection: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    signalized: bool = False,
    horizon_s: float | None = None,
    out_dir: str | Path = "data/scenarios",
) -> Scenario:
    """Network and seeded demand for one scenario cell."""
    check_intersection(intersection)
    check_demand(demand_vph)
    check_penetration(penetration)
    horizon_s = cfg.episode.horizon_s if horizon_s is None else horizon_s
    out_dir = Path(out_dir)
    net_file = build_network(cfg, intersection, signalized, out_dir)
    route_file = build_routes(cfg, net_file, intersection, demand_vph, penetration, seed, horizon_s, out_dir)
    return Scenario(intersection, demand_vph, penetration, seed, horizon_s, signalized, net_file, route_file)
