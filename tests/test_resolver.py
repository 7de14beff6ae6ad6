"""The execution level: the resolver's invariant on random snapshots, the resolver alone draining
mixed traffic, conflicting movements never together in the box, and the lock-up watchdog."""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from hgrl.baselines.rules import ResolverOnly
from hgrl.config import RESOLVER_ORDERS, ConfigError
from hgrl.conflicts import conflict_map, paper_relation
from hgrl.env.core import IntersectionEnv
from hgrl.env.resolver import BOX_OCCUPIED, COMMITTED, YIELD_PRIORITY, is_entering, passing_order, resolve
from hgrl.env.state import GO, STOP, Snapshot, VehicleState
from hgrl.episode import run_episode

MOVES = [f"{leg}-{t}" for leg in "NESW" for t in "RSL"]
CMAP = conflict_map(paper_relation(), MOVES)
LANE = {m: f"{m}_lane" for m in MOVES}


def _vehicle(rng, movement: str, in_box: bool, is_cav: bool) -> VehicleState:
    return VehicleState(
        movement=movement,
        is_cav=is_cav,
        x_m=0.0,
        y_m=0.0,
        speed_mps=float(rng.uniform(0, 14)),
        acc_mps2=0.0,
        lane=":C_0_0" if in_box else LANE[movement],
        dist_m=0.0 if in_box else float(rng.uniform(0, 30)),
        waiting_s=0.0,
        in_box=in_box,
        inbound=not in_box,
    )


def random_step(rng, box_share: float = 0.2, cav_share: float = 0.8):
    """A random decision step: (snapshot, acting agents, committed agents, entering vehicles)."""
    n = int(rng.integers(2, 14))
    vehicles = {
        f"v{k}": _vehicle(rng, str(rng.choice(MOVES)), bool(rng.random() < box_share), bool(rng.random() < cav_share))
        for k in range(n)
    }
    inbound = [v for v, st in vehicles.items() if st.inbound]
    acting = [v for v in inbound if vehicles[v].is_cav]
    committed = {a for a in acting if rng.random() < 0.2}
    entering = {v for v in inbound if v not in acting and rng.random() < 0.3}
    waits = {LANE[m]: float(rng.uniform(0, 60)) for m in MOVES}
    return Snapshot(0.0, vehicles, dict.fromkeys(waits, 1), waits), acting, committed, entering


def granted_safely(executed, snap, acting, committed, entering) -> list[str]:
    """The agents admitted beyond the committed ones, asserted to satisfy the resolver's invariant:
    nothing conflicting in, committed to or entering the box, no two conflicting together, every
    committed agent on. Returned for the caller's own checks."""
    vehicles = snap.vehicles
    blocking = {st.movement for st in vehicles.values() if st.in_box} | {
        vehicles[v].movement for v in committed | entering
    }
    granted = [a for a in acting if executed[a] == GO and a not in committed]
    for a in granted:
        assert not CMAP[vehicles[a].movement] & blocking
    for a, b in itertools.combinations(granted, 2):
        assert vehicles[b].movement not in CMAP[vehicles[a].movement]
    assert all(executed[a] == GO for a in committed)
    return granted


def order_key(order: str, snap: Snapshot, entries: dict[str, float], platoon_m: float):
    """The passing order's sort key as docs/execution.md states it, written out here apart from
    `passing_order` (the first of an order goes first; ties: nearer the line, then the id)."""
    vehicles = snap.vehicles

    def lane(a):
        return LANE[vehicles[a].movement]

    near = {}
    for st in vehicles.values():
        if st.inbound and st.dist_m <= platoon_m:
            near[st.lane] = near.get(st.lane, 0) + 1
    first = {
        "longest_wait": lambda a: (-snap.queue_wait_s[lane(a)],),
        "fcfs": lambda a: (entries[a],),
        "longest_queue": lambda a: (-snap.queue_veh[lane(a)], -snap.queue_wait_s[lane(a)]),
        "largest_platoon": lambda a: (-near.get(lane(a), 0), -snap.queue_wait_s[lane(a)]),
        "nearest": lambda a: (),
    }[order]
    return lambda a: (*first(a), vehicles[a].dist_m, a)


def held_for_cause(actions, executed, reasons, snap, committed, entering, key) -> dict[str, int]:
    """Every Go the resolver held (an agent not committed that chose Go and was executed Stop) has
    its stated reason true in the snapshot, recomputed from the vehicles' places and movements and
    the conflict relation: `box_occupied` exactly when a vehicle of a conflicting movement is in
    the box, committed or entering; else `yield_priority`, and an agent of a conflicting movement
    that goes before it by `key` was granted Go in the same step. Returns the count per reason."""
    vehicles = snap.vehicles
    granted = [a for a in actions if executed[a] == GO and a not in committed]
    count = {BOX_OCCUPIED: 0, YIELD_PRIORITY: 0}
    for a, chosen in actions.items():
        if chosen != GO or a in committed or executed[a] != STOP:
            continue
        foes = CMAP[vehicles[a].movement]
        in_box = [
            v for v, st in vehicles.items() if st.movement in foes and (st.in_box or v in committed or v in entering)
        ]
        first = [b for b in granted if vehicles[b].movement in foes and key(b) < key(a)]
        assert reasons[a] == (BOX_OCCUPIED if in_box else YIELD_PRIORITY), (a, reasons[a], in_box, first)
        if not in_box:
            assert first, (a, "held for a conflicting Go, but none was granted before it")
        count[reasons[a]] += 1
    return count


@pytest.mark.parametrize("order", RESOLVER_ORDERS)
def test_resolver_invariant_on_random_snapshots(order):
    """Whatever the passing order: nothing conflicting is admitted, committed agents go on, and
    every Go held has its reason true in the snapshot (`held_for_cause`)."""
    rng = np.random.default_rng(0)
    granted_total = overridden_total = 0
    held = {BOX_OCCUPIED: 0, YIELD_PRIORITY: 0}
    for _ in range(2000):
        n = int(rng.integers(1, 14))
        vehicles = {
            f"v{k}": _vehicle(rng, str(rng.choice(MOVES)), bool(rng.random() < 0.25), bool(rng.random() < 0.6))
            for k in range(n)
        }
        inbound = [v for v, st in vehicles.items() if st.inbound]
        acting = [v for v in inbound if vehicles[v].is_cav]
        committed = {a for a in acting if rng.random() < 0.2}
        entering = {v for v in inbound if v not in acting and rng.random() < 0.4}
        actions = {a: int(rng.integers(0, 2)) for a in acting}
        waits = {LANE[m]: float(rng.uniform(0, 100)) for m in MOVES}
        queues = {lane: int(rng.integers(0, 6)) for lane in waits}
        snap = Snapshot(0.0, vehicles, queues, waits)
        entries = {a: float(rng.uniform(0, 50)) for a in acting}
        executed, reasons = resolve(
            actions, acting, snap, CMAP, LANE, committed, entering, passing_order(order, snap, LANE, entries, 50.0)
        )

        blocking = {st.movement for st in vehicles.values() if st.in_box}
        blocking |= {vehicles[v].movement for v in committed | entering}
        granted = [a for a in acting if executed[a] == GO and a not in committed]
        for a in granted:
            # 1. nothing of a conflicting movement is in, committed to, or entering the box
            assert not CMAP[vehicles[a].movement] & blocking, (a, vehicles, committed, entering)
        for a, b in itertools.combinations(granted, 2):
            # 2. no two movements granted in one step conflict
            assert vehicles[b].movement not in CMAP[vehicles[a].movement]
        for a in acting:
            if a in committed:  # it cannot stop any more: Go, and its Stop an override of its own
                assert executed[a] == GO and reasons[a] == (COMMITTED if actions[a] == STOP else None)
            elif actions[a] == STOP:
                assert executed[a] == STOP and reasons[a] is None  # any other Stop is never turned into Go
            else:
                assert (executed[a] == STOP) == (reasons[a] in (BOX_OCCUPIED, YIELD_PRIORITY))
        key = order_key(order, snap, entries, 50.0)
        for reason, count in held_for_cause(actions, executed, reasons, snap, committed, entering, key).items():
            held[reason] += count
        granted_total += len(granted)
        overridden_total += sum(r is not None for r in reasons.values())
    assert granted_total > 1000 and overridden_total > 1000  # both outcomes were exercised
    assert min(held.values()) > 30, held  # and both reasons for a held Go


def test_each_passing_order_by_hand():
    """Two conflicting CAVs ask for Go at once: a (N-S) has the longer lane wait, the longer queue
    and entered the zone first; b (E-S) is nearer its line with four vehicles of its lane within
    50 m. Each order admits the one it ranks first and holds the other (yield_priority); the
    paper's order is resolve's own."""

    def at(movement, dist):
        return VehicleState(movement, True, 0.0, 0.0, 5.0, 0.0, LANE[movement], dist, 0.0, False, True)

    assert "E-S" in CMAP["N-S"]
    vehicles = {"a": at("N-S", 20.0), "b": at("E-S", 5.0)}
    vehicles |= {f"h{k}": at("E-S", 10.0 + 10 * k)._replace(is_cav=False) for k in range(3)}
    waits = {lane: 0.0 for lane in LANE.values()} | {LANE["N-S"]: 10.0, LANE["E-S"]: 5.0}
    queues = {lane: 0 for lane in LANE.values()} | {LANE["N-S"]: 3, LANE["E-S"]: 1}
    snap = Snapshot(30.0, vehicles, queues, waits)
    entries = {"a": 2.0, "b": 5.0}
    first = {}
    for order in RESOLVER_ORDERS:
        executed, reasons = resolve(
            {"a": GO, "b": GO},
            ["a", "b"],
            snap,
            CMAP,
            LANE,
            set(),
            set(),
            passing_order(order, snap, LANE, entries, 50.0),
        )
        (admitted,) = [a for a in ("a", "b") if executed[a] == GO]
        held = "b" if admitted == "a" else "a"
        assert reasons[held] == YIELD_PRIORITY and reasons[admitted] is None
        first[order] = admitted
    assert first == {"longest_wait": "a", "fcfs": "a", "longest_queue": "a", "largest_platoon": "b", "nearest": "b"}
    paper, _ = resolve({"a": GO, "b": GO}, ["a", "b"], snap, CMAP, LANE, set(), set())
    assert paper["a"] == GO and paper["b"] == STOP
    with pytest.raises(ValueError, match="unknown passing order 'random'"):
        passing_order("random", snap, LANE, entries, 50.0)


def test_entering_by_hand():
    def at(dist_m, speed_mps):
        return VehicleState("N-S", False, 0.0, 0.0, speed_mps, 0.0, "N_in_1", dist_m, 0.0, False, True)

    # (decel 4.5 m/s^2, jam gap 0.5 m, 1 s ahead, ready within 3 m)
    assert is_entering(at(2.0, 0.0), 4.5, 0.5, 1.0, 3.0)  # standing ready at the line
    assert not is_entering(at(10.0, 0.0), 4.5, 0.5, 1.0, 3.0)  # standing in the queue
    # 20 m out at 13.89 m/s: 6.1 m left after 1 s, 21.4 m needed to stop
    assert is_entering(at(20.0, 13.89), 4.5, 0.5, 1.0, 3.0)
    # 60 m out at 10 m/s: 50 m left after 1 s, 11.1 m needed
    assert not is_entering(at(60.0, 10.0), 4.5, 0.5, 1.0, 3.0)


@pytest.mark.parametrize("intersection", ["I", "II"])
@pytest.mark.parametrize("penetration", [0.5, 0.6])
def test_the_resolver_alone_drains_mixed_traffic(cfg, scenario_dir, intersection, penetration):
    for seed in (100, 101, 102):
        row, _ = run_episode(cfg, ResolverOnly(), intersection, 1200, penetration, seed, scenario_dir=scenario_dir)
        cell = f"{intersection} p={penetration} seed={seed}"
        assert row["decisions"] > 0, cell
        assert row["n_unfinished"] == 0, cell
        assert row["collisions"] == 0, cell
        assert row["locked_up"] == 0 and row["drain_limit_hit"] == 0, cell


class _CheckedEnv(IntersectionEnv):
    """Checks after every SUMO step that no two vehicles of conflicting movements share the box."""

    violations: list = []
    box_movements: set = set()

    def _sim_step(self, decision: bool = False) -> None:
        super()._sim_step(decision)
        box = sorted({v.movement for v in self.snapshot.vehicles.values() if v.in_box})
        type(self).box_movements |= set(box)
        type(self).violations += [(a, b) for a, b in itertools.combinations(box, 2) if b in self.conflicts[a]]


class _CheckedResolver(ResolverOnly):
    env_class = _CheckedEnv


@pytest.mark.parametrize(("intersection", "source"), [("I", "paper"), ("I", "derived"), ("II", "derived")])
def test_conflicting_movements_never_share_the_box_when_every_vehicle_is_a_cav(cfg, scenario_dir, intersection, source):
    _CheckedEnv.violations, _CheckedEnv.box_movements = [], set()
    c = cfg.replace("env", conflict_source=source)
    row, _ = run_episode(c, _CheckedResolver(), intersection, 1200, 1.0, 0, horizon_s=300, scenario_dir=scenario_dir)
    assert _CheckedEnv.violations == []
    assert row["overrides"] > 0 and len(_CheckedEnv.box_movements) >= 4  # the resolver acted; the box was used


class _FreezeTheBox(ResolverOnly):
    """From t = 40 s every vehicle inside the box is held at standstill through TraCI: a box that
    cannot move, as in a gridlock."""

    def act(self, env):
        if env.snapshot.time_s >= 40.0:
            for vid, st in env.snapshot.vehicles.items():
                if st.in_box:
                    env.sim.vehicle.setSpeed(vid, 0.0)
        return super().act(env)


def test_a_box_that_stops_moving_ends_the_episode_flagged(cfg, scenario_dir):
    c = cfg.replace("episode", lockup_s=20.0)
    row, _ = run_episode(c, _FreezeTheBox(), "I", 900, 1.0, 3, scenario_dir=scenario_dir)
    assert row["locked_up"] == 1
    assert row["deadlock_s"] >= 20.0
    assert row["sim_end_s"] < c.episode.horizon_s  # ended by the watchdog, long before the drain limit
    assert row["drain_limit_hit"] == 0 and row["n_unfinished"] > 0


def test_an_uncontrolled_episode_reports_the_watchdog_too(cfg, scenario_dir):
    from hgrl.baselines.rules import Unsignalized

    row, _ = run_episode(cfg, Unsignalized(), "I", 600, 1.0, 0, scenario_dir=scenario_dir)
    assert row["decisions"] == 0 and row["locked_up"] == 0 and row["drain_limit_hit"] == 0
    assert row["n_unfinished"] == 0 and row["sim_end_s"] < cfg.episode.horizon_s + cfg.episode.drain_max_s


class _AlwaysStop(ResolverOnly):
    def act(self, env):
        return dict.fromkeys(env.agents, STOP)


def test_the_share_of_decisions_that_differ_from_the_resolver_alone(cfg, scenario_dir):
    alone, _ = run_episode(cfg, ResolverOnly(), "I", 900, 1.0, 0, horizon_s=60, scenario_dir=scenario_dir)
    assert alone["resolver_diff_share"] == 0.0 and alone["decisions"] > 0
    # holding everyone until the drain limit: every decision the resolver alone would have let go differs
    c = cfg.replace("episode", drain_max_s=30.0)
    stop, _ = run_episode(c, _AlwaysStop(), "I", 900, 1.0, 0, horizon_s=60, scenario_dir=scenario_dir)
    assert 0.0 < stop["resolver_diff_share"] < 1.0 and stop["overrides"] == 0


def test_a_passing_order_changes_the_episode_and_the_papers_is_the_default(cfg, build, scenario_dir, tmp_path):
    """The resolver alone at I, 1200 veh/h: the default params are the paper's order; nearest
    first admits other agents and gives another episode; either way nothing collides and every
    agent's entry into the control zone is kept (fcfs reads it)."""
    assert cfg.resolver.order == "longest_wait"
    rows = {}
    for order in ("longest_wait", "nearest", "fcfs"):
        c = cfg.replace("resolver", order=order)
        rows[order], _ = run_episode(c, ResolverOnly(), "I", 1200, 1.0, 0, horizon_s=90, scenario_dir=scenario_dir)
        assert rows[order]["collisions"] == 0 and rows[order]["decisions"] > 0
    assert rows["nearest"]["travel_time_s"] != rows["longest_wait"]["travel_time_s"]
    assert rows["fcfs"]["travel_time_s"] != rows["longest_wait"]["travel_time_s"]
    env = IntersectionEnv(
        cfg.replace("resolver", order="fcfs"), build("I", 1200, horizon_s=90), output_dir=tmp_path / "o"
    )
    try:
        env.reset()
        for _ in range(20):
            env.step(dict.fromkeys(env.agents, GO))
        entries = env.state.zone_entry_s
        assert entries and all(0.0 <= t <= env.snapshot.time_s for t in entries.values())
    finally:
        env.close()


def test_the_best_order_is_chosen_on_training_seeds_only(cfg, tmp_path):
    """select_order runs the resolver under every order on the first training episodes of each
    training seed (never an evaluation seed) and picks the fewest unfinished trips, then the
    lowest travel time; its file sets the order of an evaluation of resolver_best, and only of it."""
    import json

    from hgrl.learn.jobs import TRAIN_SEED_BASE
    from hgrl.study import read_order
    from pipeline import evaluate
    from pipeline.select_order import select_order, selection_cells

    small = cfg.replace("episode", horizon_s=60.0, drain_max_s=60.0).replace("train", seeds=(0, 1))
    small = small.replace("best_order", episodes_per_seed=1).replace("eval", workers=1)
    cells = selection_cells(small, "II", 1.0)
    assert len(cells) == 2 and all(c.seed >= TRAIN_SEED_BASE and c.seed not in small.eval.seeds for c in cells)
    chosen = select_order(small, "II", 1.0, tmp_path / "scn", log=lambda s: None)
    assert set(chosen["orders"]) == set(RESOLVER_ORDERS) and chosen["seeds"] == sorted(c.seed for c in cells)
    best = min(
        RESOLVER_ORDERS, key=lambda o: (chosen["orders"][o]["n_unfinished"], chosen["orders"][o]["travel_time_s"])
    )
    assert chosen["order"] == best
    path = tmp_path / "II-p1.0.json"
    path.write_text(json.dumps(chosen))
    assert read_order(path) == best
    path.write_text(json.dumps({**chosen, "order": "random"}))
    with pytest.raises(ConfigError, match="names the order 'random'"):
        read_order(path)
    # --order is for resolver_best alone: refused for another controller, with exit 2 and one line
    assert (
        evaluate.main(
            [
                "--controller",
                "resolver",
                "--intersection",
                "II",
                "--penetration",
                "1.0",
                "--order",
                str(path),
                "--out",
                str(tmp_path / "x.csv"),
            ]
        )
        == 2
    )
