"""The Wang baseline: observation, reward, DQN target, Stop execution, seeded training."""

from __future__ import annotations

import pytest
import torch

from hgrl.baselines import wang
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, STOP


@pytest.fixture
def env(cfg, build, tmp_path):
    e = IntersectionEnv(cfg, build("I"), output_dir=tmp_path / "sumo")
    yield e
    e.close()


def test_rotation():
    assert wang.rotated(["a", "b", "c", "d"], "c") == ["c", "d", "a", "b"]


def test_observation_on_a_hand_made_snapshot(env, make_state, make_snapshot):
    # ego N-L waits; queues: N-L 2 vehicles (wait 50 s), E-S 4 (wait 300 s, clipped to 200); S-S in the box
    vehicles = {
        "ego": make_state("N-L", 2.0),
        "box": make_state("S-S", 0.0, speed=5.0, in_box=True),
        "r": make_state("W-R", 0.0, speed=5.0, in_box=True),
    }
    snap = make_snapshot(env, vehicles, {"N-L": 50.0, "E-S": 300.0})
    snap.queue_veh[env.move_by_name["N-L"].lane_id] = 2
    snap.queue_veh[env.move_by_name["E-S"].lane_id] = 4
    obs = wang.observation(env, snap, "ego")
    order = ["N-L", "E-R", "E-S", "E-L", "S-R", "S-S", "S-L", "W-R", "W-S", "W-L", "N-R", "N-S"]
    assert obs.shape == (36,)
    queue, wait, occupied = obs[:12], obs[12:24], obs[24:]
    assert queue[order.index("N-L")] == 0.5 and queue[order.index("E-S")] == 1.0 and queue.sum() == 1.5
    assert wait[0] == pytest.approx(50 / 200) and wait[order.index("E-S")] == 1.0
    # S-S conflicts with N-L and is in the box; W-R is in the box but conflicts with nothing
    assert occupied.tolist() == [1.0 if m == "S-S" else 0.0 for m in order]


def test_reward_by_hand(env, make_state, make_snapshot):
    snap = make_snapshot(env, {"ego": make_state("N-L", 2.0)}, {"N-L": 50.0})
    assert wang.reward(env, snap, "ego", GO, False) == pytest.approx(0.25)
    assert wang.reward(env, snap, "ego", STOP, False) == pytest.approx(-0.25)
    assert wang.reward(env, snap, "ego", STOP, True) == pytest.approx(-1.25)


def test_double_q_target_by_hand():
    online = torch.nn.Linear(2, 2, bias=False)
    target = torch.nn.Linear(2, 2, bias=False)
    with torch.no_grad():
        online.weight.copy_(torch.tensor([[1.0, 0.0], [0.0, 2.0]]))  # argmax on s' = [1, 1] is action 1
        target.weight.copy_(torch.tensor([[5.0, 0.0], [0.0, 3.0]]))  # Q_target(s', 1) = 3, not max 5
    y = wang.double_q_target(
        online,
        target,
        torch.tensor([1.0, 1.0]),
        torch.tensor([[1.0, 1.0], [1.0, 1.0]]),
        torch.tensor([0.0, 1.0]),
        gamma=0.9,
    )
    assert y.tolist() == pytest.approx([1.0 + 0.9 * 3.0, 1.0])


def test_dueling_head_mean_zero_advantage():
    net = wang.DuelingQNetwork(6, (8,))
    obs = torch.randn(5, 6)
    q = net(obs)
    h = net.trunk(obs)
    assert torch.allclose(q.mean(-1, keepdim=True), net.value(h), atol=1e-6)


def test_stop_halts_at_the_stop_line(cfg, build, tmp_path):
    """Every agent always chooses Stop: CAVs halt before the line and never enter the box."""
    env = IntersectionEnv(cfg, build("I", demand=600, penetration=1.0, seed=3, horizon_s=60), tmp_path / "s")
    env.reset()
    halted = {}
    try:
        while not env.done and env.sim.time_s() < 60:
            env.step(dict.fromkeys(env.agents, STOP))
            for a in env.agents:
                st = env.snapshot.vehicles[a]
                assert st.inbound and st.dist_m >= 0
                if st.speed_mps < 0.1:
                    halted[a] = st.dist_m
        box_agents = [
            v for vid, v in env.snapshot.vehicles.items() if v.in_box and v.is_cav and v.movement in env.agent_movements
        ]
    finally:
        env.close()
    assert halted and box_agents == []
    first = min(halted.values())
    assert 0.0 <= first <= cfg.env.stop_gap_m + 1.0  # the queue head stands at the line


def test_wang_training_is_seeded(cfg, tmp_path):
    from hgrl.learn.train import train

    tiny = cfg.replace("ppo", workers=0, episodes_per_worker=1, horizon_s=40.0).replace(
        "wang", iterations=2, learning_starts=50, hidden=(32, 32)
    )
    a = train(tiny, "II", 1.0, "wang", 3, tmp_path / "a", scenario_dir=tmp_path / "scn", log=lambda s: None)
    b = train(tiny, "II", 1.0, "wang", 3, tmp_path / "b", scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert a["log"] == b["log"] and a["log"][-1]["charts/gradient_steps"] > 0
    assert all(torch.equal(a["learner"]["model"][k], b["learner"]["model"][k]) for k in a["learner"]["model"])
    assert a["meta"]["obs_dim"] == 3 * 6
