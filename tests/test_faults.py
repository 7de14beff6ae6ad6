"""Faults of what the policy observes (noise, delay, loss) and HDV variability (params `faults`):
seeded and deterministic, visible to the policy only, and off by default."""

from __future__ import annotations

import numpy as np
import pytest

from hgrl import config
from hgrl.baselines import wang
from hgrl.config import ConfigError, FaultsConfig, Spread
from hgrl.env import faults, features
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, SPEED_LIMIT_MPS

pytestmark = pytest.mark.xdist_group("faults")  # one worker: the module's fault-free and faulted episodes, once

STEPS = 40  # decision steps per episode: enough for queues, other CAVs and lost messages


def _run(cfg, build, out_dir, penetration=1.0, seed=0, steps=STEPS):
    """Every agent always Go (the policy ignores what it observes, so the ground truth cannot
    depend on an observation fault): per step the observations, the graph input, the true
    snapshot and the rewards."""
    scn = build(intersection="I", demand=900, penetration=penetration, seed=seed)
    env = IntersectionEnv(cfg, scn, out_dir, read_every_step=True)  # the truth whole, as a faulted run reads it
    trace = []
    try:
        obs, _ = env.reset()
        for _ in range(steps):
            if env.done:
                break
            inp = env.graph_input()
            trace.append(
                {
                    "obs": {a: o.copy() for a, o in obs.items()},
                    "ids": inp.ids,
                    "nodes": inp.features.copy(),
                    "xy": inp.xy_m.copy(),
                    "agent": inp.agent.copy(),
                    "truth": env.snapshot,
                    "view": env.policy_snapshot(list(env.agents)),
                    "true_graph": features.graph_input(cfg, env.snapshot, env.inbound_lanes, list(env.agents)),
                    "history0": env._faults.history[0] if env._faults is not None else None,
                }
            )
            obs, rewards, _, _, _ = env.step(dict.fromkeys(env.agents, GO))
            trace[-1]["rewards"] = rewards
    finally:
        env.close()
    return trace


def _same_observations(a, b) -> bool:
    if len(a) != len(b):
        return False
    for x, y in zip(a, b, strict=True):
        if x["obs"].keys() != y["obs"].keys() or x["ids"] != y["ids"]:
            return False
        if not all(np.array_equal(x["obs"][k], y["obs"][k]) for k in x["obs"]):
            return False
        if not (np.array_equal(x["nodes"], y["nodes"]) and np.array_equal(x["xy"], y["xy"])):
            return False
    return True


def _same_truth(a, b) -> bool:
    return len(a) == len(b) and all(
        x["truth"].vehicles == y["truth"].vehicles and x["rewards"] == y["rewards"] for x, y in zip(a, b, strict=True)
    )


def _faulted(cfg, **changes):
    return cfg.replace("faults", **changes)


@pytest.fixture(scope="module")
def baseline(cfg, build, tmp_path_factory):
    return _run(cfg, build, tmp_path_factory.mktemp("base"))


@pytest.fixture(scope="module")
def faulted_runs(cfg, build, tmp_path_factory):
    """Two runs of each fault at one level, same seed."""
    levels = {
        "noise": {"position_noise_m": 1.0, "speed_noise_mps": 0.5},
        "delay": {"delay_steps": 2},
        "loss": {"loss_prob": 0.3},
    }
    return {
        name: [_run(_faulted(cfg, **ch), build, tmp_path_factory.mktemp(f"{name}{i}")) for i in range(2)]
        for name, ch in levels.items()
    }


def test_defaults_are_off_and_observe_the_true_snapshot(cfg, baseline):
    assert cfg.faults == FaultsConfig() and not cfg.faults.observation_faults and not cfg.faults.hdv_variability
    assert "faults" not in cfg.to_dict()  # checkpoints trained without faults keep their bytes
    assert len(baseline) == STEPS
    for step in baseline:
        assert step["history0"] is None  # no fault layer at all
        truth = step["truth"]
        for a, o in step["obs"].items():
            assert np.array_equal(o, features.observations(cfg, truth, list(truth.queue_veh), [a])[a])
        assert step["ids"] == step["true_graph"].ids
        assert np.array_equal(step["nodes"], step["true_graph"].features)


@pytest.mark.parametrize("fault", ["noise", "delay", "loss"])
def test_observation_fault_is_deterministic_and_leaves_the_ground_truth(fault, faulted_runs, baseline):
    one, two = faulted_runs[fault]
    assert _same_observations(one, two)  # same seed, same observations
    assert not _same_observations(one, baseline)  # the policy sees something else
    assert _same_truth(one, baseline)  # SUMO, the resolver and the reward do not


def assert_normal(errors, std: float) -> None:
    """`errors` are draws of N(0, std): their mean within 4 standard errors of 0 (std / sqrt(n)),
    their standard deviation within 4 standard errors of `std` (std / sqrt(2 (n - 1)) for a
    normal sample; a chance of about 1e-4 that a correct noise fails), and enough of them that
    this tolerance is tighter than 20 % of `std`."""
    x = np.asarray(errors, dtype=float)
    n = len(x)
    tol = 4.0 * std / np.sqrt(2.0 * (n - 1))
    assert tol < 0.2 * std, n
    assert abs(x.mean()) <= 4.0 * std / np.sqrt(n), (x.mean(), n)
    assert abs(x.std(ddof=1) - std) <= tol, (x.std(ddof=1), std, n)


def test_noise_perturbs_positions_and_speeds(cfg, faulted_runs):
    """Each ego observes its position + N(0, 1 m) per axis and its speed + N(0, 0.5 m/s) clipped at
    0: exactly the draw of the episode's noise stream at that time (seed 0, the vehicles in id
    order, one row of x, y, speed each), and the position errors spread as N(0, 1 m) within their
    sampling error."""
    run = faulted_runs["noise"][0]
    dxy, dv = [], []
    for step in run:
        truth = step["truth"]
        ids = sorted(truth.vehicles)
        seq = np.random.SeedSequence([0, faults.FAULTS_TAG, faults.NOISE_STREAM, round(truth.time_s * 1000)])
        draw = np.random.default_rng(seq).standard_normal((len(ids), 3))
        for a, o in step["obs"].items():
            st = truth.vehicles[a]
            nx, ny, nv = draw[ids.index(a)]
            seen = o[:3] * np.array([cfg.env.position_norm_m, cfg.env.position_norm_m, SPEED_LIMIT_MPS])
            assert seen == pytest.approx(
                [st.x_m + 1.0 * nx, st.y_m + 1.0 * ny, max(0.0, st.speed_mps + 0.5 * nv)], abs=1e-3
            )
            dxy += [seen[0] - st.x_m, seen[1] - st.y_m]
            dv.append(o[2] - features.ego_features(cfg, st)[2])
            assert np.array_equal(o[4:], features.lane_features(cfg, truth, list(truth.queue_veh)))
    assert_normal(dxy, 1.0)
    assert np.count_nonzero(dv) > 0.9 * len(dv)


def test_position_noise_moves_the_along_lane_readings_with_the_position(cfg, build, tmp_path, faulted_runs):
    """The error's component along the direction of travel shortens the distance to the line and
    advances the box progress: what Wang's observation is built from (presence in the control
    zone, occupancy of the box's cells) sees the position noise too."""
    run = faulted_runs["noise"][0]
    d_dist, in_box = [], 0
    for step in run:
        truth, view = step["truth"].vehicles, step["view"].vehicles
        assert view.keys() == truth.keys()
        for vid, seen in view.items():
            st = truth[vid]
            h = np.radians(st.heading_deg)
            along = (seen.x_m - st.x_m) * np.sin(h) + (seen.y_m - st.y_m) * np.cos(h)
            assert (seen.lane, seen.inbound, seen.in_box) == (st.lane, st.inbound, st.in_box)
            if st.inbound:
                assert seen.dist_m == pytest.approx(max(0.0, st.dist_m - along), abs=1e-9)
                if st.dist_m > 5.0:
                    d_dist.append(seen.dist_m - st.dist_m)
            elif st.in_box:
                assert 0.0 <= seen.box_progress <= 1.0
                in_box += seen.box_progress != st.box_progress
    assert_normal(d_dist, 1.0)  # the projection of N(0, I) m: N(0, 1 m)
    assert in_box > 0
    env = IntersectionEnv(cfg, build(intersection="I", demand=900, penetration=1.0, seed=0), tmp_path)
    try:
        env.reset()
        changed = 0
        for step in run:
            agents = sorted(step["obs"])
            changed += not np.array_equal(
                wang.observations(env, step["view"], agents), wang.observations(env, step["truth"], agents)
            )
    finally:
        env.close()
    assert changed > 0


def test_delay_shows_the_lanes_and_other_vehicles_as_they_were(cfg, faulted_runs):
    run = faulted_runs["delay"][0]
    n_sub = round(cfg.env.decision_interval_s / cfg.sumo.step_length_s)
    late = 0
    for step in run:
        old, truth = step["history0"], step["truth"]
        lanes = list(truth.queue_veh)
        assert truth.time_s - old.time_s <= 2 * n_sub * cfg.sumo.step_length_s + 1e-9
        for a, o in step["obs"].items():
            assert np.array_equal(o[:4], features.ego_features(cfg, truth.vehicles[a]))  # the ego is current
            assert np.array_equal(o[4:], features.lane_features(cfg, old, lanes))  # the lanes are 2 steps old
        for i, vid in enumerate(step["ids"]):
            if not step["agent"][i]:
                assert np.array_equal(step["nodes"][i, :4], features.ego_features(cfg, old.vehicles[vid]))
                late += old.vehicles[vid] != truth.vehicles.get(vid)
    assert late > 0


def test_loss_keeps_the_last_received_message(cfg, faulted_runs):
    run = faulted_runs["loss"][0]
    stale = 0
    for step in run:
        truth = step["truth"]
        for i, vid in enumerate(step["ids"]):
            row = step["nodes"][i, :4]
            if step["agent"][i]:
                assert np.array_equal(row, features.ego_features(cfg, truth.vehicles[vid]))  # own state: no loss
            elif not np.array_equal(row, features.ego_features(cfg, truth.vehicles[vid])):
                stale += 1
    assert stale > 0


def test_faults_draw_from_streams_of_their_own(cfg, build, tmp_path):
    """Loss on top of noise keeps the noise draws: the rows seen by both runs' egos agree."""
    noise = {"position_noise_m": 1.0}
    a = _run(_faulted(cfg, **noise), build, tmp_path / "a", steps=10)
    b = _run(_faulted(cfg, **noise, loss_prob=0.5), build, tmp_path / "b", steps=10)
    for x, y in zip(a, b, strict=True):
        assert all(np.array_equal(x["obs"][k], y["obs"][k]) for k in x["obs"])


# -- HDV variability ------------------------------------------------------------------------


def test_hdv_parameters_are_seeded_and_within_bounds(cfg):
    ids = [f"v{i}" for i in range(500)]
    f = cfg.faults
    one = faults.hdv_parameters(f, cfg.vehicles, 3, ids)
    assert one == faults.hdv_parameters(f, cfg.vehicles, 3, ids)
    assert one != faults.hdv_parameters(f, cfg.vehicles, 4, ids)
    vals = np.array(list(one.values()))
    for j, name in enumerate(faults.HDVParams._fields):
        s = getattr(f.hdv, name)
        assert s.low <= vals[:, j].min() and vals[:, j].max() <= s.high
    assert abs(vals[:, 0].mean() - cfg.vehicles.accel_mps2) < 0.05
    assert abs(vals[:, 4].mean() - f.hdv.sigma.mean) < 0.02


def _hdv_run(cfg, build, out_dir, steps=60):
    """Every agent Go; the parameters SUMO gives each HDV and CAV it has seen, and the trajectory."""
    env = IntersectionEnv(cfg, build(intersection="I", demand=900, penetration=0.5, seed=0), out_dir)
    seen, traj = {}, []
    try:
        env.reset()
        v = env.sim.vehicle
        for _ in range(steps):
            if env.done:
                break
            for vid in env.sim.vehicle.getIDList():
                seen.setdefault(vid, (v.getAccel(vid), v.getDecel(vid), v.getTau(vid), v.getSpeedFactor(vid)))
                assert v.getImperfection(vid) == -1.0  # SUMO's IDM has no sigma: see params.yaml
            traj.append(env.snapshot.vehicles)
            env.step(dict.fromkeys(env.agents, GO))
    finally:
        env.close()
    return seen, traj


def test_hdv_variability_sets_each_hdvs_parameters(cfg, build, tmp_path):
    varied = _faulted(cfg, hdv_variability=True)
    one, traj_one = _hdv_run(varied, build, tmp_path / "a")
    two, traj_two = _hdv_run(varied, build, tmp_path / "b")
    off, traj_off = _hdv_run(cfg, build, tmp_path / "c")
    assert one == two and traj_one == traj_two  # same seed, same parameters, same traffic
    assert traj_one != traj_off
    v = cfg.vehicles
    hdvs = [vid for vid in one if vid in off and off[vid][:3] == (v.accel_mps2, v.decel_mps2, v.tau_s)]
    hdvs = [vid for vid in hdvs if one[vid] != off[vid]]
    assert len(hdvs) >= 10
    assert len({one[vid] for vid in hdvs}) == len(hdvs)  # drawn per vehicle
    route = IntersectionEnv(varied, build(intersection="I", demand=900, penetration=0.5, seed=0), tmp_path / "d")
    route._start_faults()
    for vid in one:
        if vid in route._hdv_params:
            assert one[vid] == pytest.approx(tuple(route._hdv_params[vid])[:4])
        else:  # a CAV keeps the vType's values
            assert one[vid] == off[vid] == (v.accel_mps2, v.decel_mps2, v.tau_s, 1.0)


# -- validation -----------------------------------------------------------------------------


@pytest.mark.parametrize(
    "changes, key",
    [
        ({"position_noise_m": -0.1}, "faults.position_noise_m"),
        ({"speed_noise_mps": float("nan")}, "faults.speed_noise_mps"),
        ({"delay_steps": -1}, "faults.delay_steps"),
        ({"loss_prob": 1.0}, "faults.loss_prob"),
        ({"loss_prob": -0.2}, "faults.loss_prob"),
    ],
)
def test_bad_fault_values_are_refused(cfg, changes, key):
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        cfg.replace("faults", **changes)


@pytest.mark.parametrize(
    "name, spread, key",
    [
        ("accel_mps2", Spread(std=-1.0, low=1.0, high=2.0), "faults.hdv.accel_mps2.std"),
        ("tau_s", Spread(std=0.1, low=2.0, high=1.0), "faults.hdv.tau_s.low"),
        ("decel_mps2", Spread(std=0.1, low=0.0, high=5.0), "faults.hdv.decel_mps2.low"),
        ("sigma", Spread(std=0.1, low=0.0, high=1.0, mean=1.5), "faults.hdv.sigma.mean"),
        ("sigma", Spread(std=0.1, low=0.0, high=1.0), "faults.hdv.sigma.mean"),
    ],
)
def test_bad_hdv_spreads_are_refused(cfg, name, spread, key):
    hdv = cfg.faults.hdv.model_copy(update={name: spread})  # not validated: cfg.replace does that
    with pytest.raises(ConfigError, match=key.replace(".", r"\.")):
        cfg.replace("faults", hdv=hdv)


def test_unknown_fault_key_is_refused(cfg):
    data = cfg.to_dict()
    data["faults"] = {"loss_probability": 0.1}
    with pytest.raises(ConfigError, match=r"faults\.loss_probability: unknown key"):
        config.from_dict(data)
