"""Shared fixtures: the project's params and tiny real scenarios built through hgrl.scenario."""

from __future__ import annotations

from pathlib import Path

import pytest

from hgrl import config, scenario
from hgrl.env.state import Snapshot, VehicleState

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="session")
def cfg() -> config.Config:
    """params.yaml with a short episode: 120 s of demand, 10 s warm-up, at most 120 s drain."""
    base = config.load(ROOT / "params.yaml")
    return base.replace("episode", horizon_s=120.0, warmup_s=10.0, drain_max_s=120.0)


@pytest.fixture(scope="session")
def scenario_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("scenarios")


@pytest.fixture(scope="session")
def build(cfg, scenario_dir):
    def _build(intersection="I", demand=900.0, penetration=1.0, seed=0, signalized=False, horizon_s=None):
        return scenario.build(
            cfg,
            intersection,
            demand,
            penetration,
            seed,
            signalized=signalized,
            horizon_s=horizon_s,
            out_dir=scenario_dir,
        )

    return _build


@pytest.fixture
def make_state():
    """A hand-made CAV state: on its movement's inbound lane `dist_m` before the line, or in the box."""

    def _make(movement, dist_m, speed=0.0, waiting=0.0, in_box=False, acc=0.0) -> VehicleState:
        return VehicleState(
            movement=movement,
            is_cav=True,
            x_m=0.0,
            y_m=0.0,
            speed_mps=speed,
            acc_mps2=acc,
            lane="" if in_box else f"{movement[0]}_in_x",
            dist_m=dist_m,
            waiting_s=waiting,
            in_box=in_box,
            inbound=not in_box,
        )

    return _make


@pytest.fixture
def make_snapshot():
    """A hand-made snapshot of `env`'s junction: `waits` gives movement -> (one queued vehicle, its wait)."""

    def _make(env, vehicles, waits) -> Snapshot:
        queue = dict.fromkeys(env.inbound_lanes, 0)
        wait = dict.fromkeys(env.inbound_lanes, 0.0)
        for m, w in waits.items():
            lane = env.move_by_name[m].lane_id
            queue[lane], wait[lane] = 1, w
        return Snapshot(0.0, vehicles, queue, wait)

    return _make
