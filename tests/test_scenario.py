"""Geometry of the generated networks, the signal plans, and the seeded demand."""

from __future__ import annotations

import math

import pytest
import sumolib

from hgrl import scenario


def _net(path):
    return sumolib.net.readNet(str(path), withPrograms=True)


def _box(net):
    shape = net.getNode(scenario.JUNCTION_ID).getShape()
    xs, ys = [p[0] for p in shape], [p[1] for p in shape]
    return max(xs) - min(xs), max(ys) - min(ys)


@pytest.mark.parametrize("intersection", ["I", "II"])
def test_approach_and_exit_lanes_are_100_m(build, intersection):
    net = _net(build(intersection).net_file)
    lengths = [lane.getLength() for e in net.getEdges(withInternal=False) for lane in e.getLanes()]
    assert lengths and all(abs(length - 100.0) < 0.05 for length in lengths)


def test_intersection_I_box_is_30_by_30(build):
    w, h = _box(_net(build("I").net_file))
    assert w == pytest.approx(30.0, abs=0.5) and h == pytest.approx(30.0, abs=0.5)


def test_intersection_II_box(build):
    # 30 m along the major road; the closed side of the T has no corner radius, so 22 m deep.
    w, h = _box(_net(build("II").net_file))
    assert w == pytest.approx(30.0, abs=0.5)
    assert h == pytest.approx(22.0, abs=0.5)


@pytest.mark.parametrize(
    ("intersection", "expected"),
    [
        ("I", {f"{leg}-{t}" for leg in "NESW" for t in "RSL"}),
        ("II", {"E-S", "E-L", "S-R", "S-L", "W-R", "W-S"}),
    ],
)
def test_one_dedicated_lane_per_movement(build, intersection, expected):
    net_file = build(intersection).net_file
    moves = scenario.movements(net_file)
    assert {m.name for m in moves} == expected
    # every inbound lane carries exactly one movement, and every movement its own exit lane
    assert len({m.lane_id for m in moves}) == len(moves)
    net = _net(net_file)
    node = net.getNode(scenario.JUNCTION_ID)
    to_lanes = [c.getToLane().getID() for c in node.getConnections()]
    assert len(set(to_lanes)) == len(to_lanes) == len(moves)
    turn_of_lane = {"I": {0: "R", 1: "S", 2: "L"}}
    if intersection == "I":
        assert all(turn_of_lane["I"][m.in_lane] == m.turn for m in moves)


@pytest.mark.parametrize(("intersection", "n_phases"), [("I", 4), ("II", 3)])
def test_signal_plan_serves_one_approach_per_phase(build, cfg, intersection, n_phases):
    net = _net(build(intersection, signalized=True).net_file)
    tls = net.getTLSSecure(scenario.JUNCTION_ID)
    phases = tls.getPrograms()["0"].getPhases()
    leg_of_link = {idx: inlane.getEdge().getID().split("_")[0] for inlane, _, idx in tls.getConnections()}
    greens = [p for p in phases if "G" in p.state]
    yellows = [p for p in phases if "y" in p.state]
    assert len(greens) == len(yellows) == n_phases
    assert all(p.duration == cfg.tl.green_s for p in greens)
    assert all(p.duration == cfg.tl.yellow_s for p in yellows)
    served = []
    for p in greens:
        legs = {leg_of_link[i] for i, s in enumerate(p.state) if s == "G"}
        assert len(legs) == 1  # one approach per phase, all of its movements
        assert sum(s == "G" for s in p.state) == sum(1 for leg in leg_of_link.values() if leg in legs)
        served += legs
    assert sorted(served) == sorted(set(leg_of_link.values()))


def test_same_seed_same_demand_other_seed_other_demand(cfg, build):
    moves = scenario.movements(build("I").net_file)
    a = scenario.demand(cfg, moves, 900, 0.6, seed=3, horizon_s=600)
    b = scenario.demand(cfg, moves, 900, 0.6, seed=3, horizon_s=600)
    c = scenario.demand(cfg, moves, 900, 0.6, seed=4, horizon_s=600)
    assert a == b
    assert a != c
    assert [t for t, _, _ in a] != [t for t, _, _ in c]


def test_poisson_arrivals_match_the_demand(cfg, build):
    moves = scenario.movements(build("I").net_file)
    horizon_s = 3600.0
    trips = scenario.demand(cfg, moves, 900, 1.0, seed=0, horizon_s=horizon_s)
    # 4 entrances x 900 veh/h over one hour: mean 3600, Poisson sd 60
    assert abs(len(trips) - 3600) < 4 * 60
    per_lane = {}
    for _, m, _ in trips:
        per_lane[m] = per_lane.get(m, 0) + 1
    assert all(abs(n - 300) < 4 * math.sqrt(300) for n in per_lane.values())


def test_penetration_draw(cfg, build):
    moves = scenario.movements(build("I").net_file)
    low = scenario.demand(cfg, moves, 1200, 0.5, seed=1, horizon_s=3600)
    high = scenario.demand(cfg, moves, 1200, 0.8, seed=1, horizon_s=3600)
    assert [(t, m) for t, m, _ in low] == [(t, m) for t, m, _ in high]  # same arrivals
    cav_low = {i for i, (_, _, k) in enumerate(low) if k == "cav"}
    cav_high = {i for i, (_, _, k) in enumerate(high) if k == "cav"}
    assert cav_low < cav_high  # a higher rate turns a superset into CAVs
    assert abs(len(cav_low) / len(low) - 0.5) < 0.03
    assert all(k == "hdv" for _, _, k in scenario.demand(cfg, moves, 900, 0.0, 1, 600))


def test_turning_ratios_split_each_entrance(cfg, build):
    moves = scenario.movements(build("I").net_file)
    skewed = cfg.replace("scenario", turning_ratios={"R": 0.0, "S": 3.0, "L": 1.0})
    trips = scenario.demand(skewed, moves, 1200, 1.0, seed=0, horizon_s=3600)
    turns = [m.split("-")[1] for _, m, _ in trips]
    assert "R" not in turns
    assert abs(turns.count("S") / len(turns) - 0.75) < 0.03


def test_route_file_holds_the_seeded_vehicles(cfg, build):
    scn = build("II", demand=900, penetration=0.5, seed=2, horizon_s=300)
    root = sumolib.xml.parse_fast(str(scn.route_file), "vehicle", ["id", "type", "depart", "departLane"])
    rows = list(root)
    moves = scenario.movements(scn.net_file)
    expected = scenario.demand(cfg, moves, 900, 0.5, 2, 300)
    assert [(float(r.depart), r.type) for r in rows] == [(t, k) for t, _, k in expected]


@pytest.mark.parametrize("junction_type", ["priority", "allway_stop"])
def test_junction_type_of_the_unsignalized_network(cfg, scenario_dir, junction_type):
    net_file = scenario.build_network(
        cfg.replace("scenario", junction_type=junction_type), "I", False, scenario_dir / junction_type
    )
    assert _net(net_file).getNode(scenario.JUNCTION_ID).getType() == junction_type
    tl_file = scenario.build_network(cfg, "I", True, scenario_dir / junction_type)
    assert _net(tl_file).getNode(scenario.JUNCTION_ID).getType() == "traffic_light"


def test_netconvert_runs_once_per_process_and_inputs(cfg, tmp_path):
    net_file = scenario.build_network(cfg, "I", True, tmp_path)
    built = net_file.read_bytes(), net_file.stat().st_mtime_ns
    scenario.build_network(cfg, "I", True, tmp_path)  # the same inputs: the file is not rewritten
    assert (net_file.read_bytes(), net_file.stat().st_mtime_ns) == built
    net_file.write_text("spoilt")  # touched since: built again, to the same bytes
    scenario.build_network(cfg, "I", True, tmp_path)
    assert net_file.read_bytes() == built[0]
    longer = cfg.replace("tl", green_s=cfg.tl.green_s + 5.0)  # another signal plan, the same file: built again
    scenario.build_network(longer, "I", True, tmp_path)
    phases = _net(net_file).getTLSSecure(scenario.JUNCTION_ID).getPrograms()["0"].getPhases()
    assert max(p.duration for p in phases) == cfg.tl.green_s + 5.0
