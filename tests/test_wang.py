"""The Wang baseline: observation, reward, DQN target, Stop execution, the replay buffer, seeded
and resumed training."""

from __future__ import annotations

import io

import numpy as np
import pytest
import torch

from hgrl.baselines import wang
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, STOP
from hgrl.learn.dqn import ReplayBuffer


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


def _transitions(first: int, n: int, obs_dim: int = 2):
    """n distinguishable transitions numbered first, first + 1, ...: obs [k, k], next_obs [-k, -k]."""
    return [
        ([float(k)] * obs_dim, k % 2, 0.5 * k, [-float(k)] * obs_dim, float(k % 3 == 0))
        for k in range(first, first + n)
    ]


def _round_trip(buffer: ReplayBuffer) -> ReplayBuffer:
    """A fresh buffer loaded from `buffer`'s state dict, read back as a checkpoint is."""
    stream = io.BytesIO()
    torch.save(buffer.state_dict(), stream)
    stream.seek(0)
    fresh = ReplayBuffer(buffer.capacity, buffer.obs.shape[1])
    fresh.load_state_dict(torch.load(stream, weights_only=True))
    return fresh


def _same_buffer(a: ReplayBuffer, b: ReplayBuffer) -> None:
    assert (a.pos, a.size) == (b.pos, b.size)
    for k in ("obs", "next_obs", "action", "reward", "done"):
        assert np.array_equal(getattr(a, k), getattr(b, k)), k


def test_replay_buffer_wraps_around_overwriting_the_oldest():
    buf = ReplayBuffer(5, 2)
    buf.add(_transitions(0, 3))
    assert (buf.pos, buf.size) == (3, 3)
    buf.add(_transitions(3, 4))  # 7 transitions in 5 slots: 5 and 6 overwrite 0 and 1
    assert (buf.pos, buf.size) == (2, 5)
    assert buf.obs[:, 0].tolist() == [5, 6, 2, 3, 4]
    assert buf.next_obs[:, 1].tolist() == [-5, -6, -2, -3, -4]
    assert buf.action.tolist() == [1, 0, 0, 1, 0]
    assert buf.reward.tolist() == [2.5, 3.0, 1.0, 1.5, 2.0]
    assert buf.done.tolist() == [0.0, 1.0, 0.0, 1.0, 0.0]
    buf.add(_transitions(7, 5))  # exactly one more lap: every slot rewritten, pos back where it was
    assert (buf.pos, buf.size) == (2, 5)
    assert buf.obs[:, 0].tolist() == [10, 11, 7, 8, 9]


@pytest.mark.parametrize("n", [0, 3, 5, 7, 12], ids=lambda n: f"{n}-added")
def test_replay_buffer_state_round_trip(n):
    """Empty, part-filled, exactly full and wrapped buffers: the loaded copy holds the same rows,
    position and size, samples the same batches and goes on filling the same slots."""
    buf = ReplayBuffer(5, 2)
    buf.add(_transitions(0, n))
    copy = _round_trip(buf)
    _same_buffer(buf, copy)
    if n:
        batches = [b.sample(64, torch.Generator().manual_seed(7)) for b in (buf, copy)]
        for x, y in zip(*batches, strict=True):
            assert torch.equal(x, y)
        assert set(batches[0][0][:, 0].tolist()) <= set(buf.obs[: buf.size, 0].tolist())  # filled rows only
    buf.add(_transitions(100, 3))
    copy.add(_transitions(100, 3))
    _same_buffer(buf, copy)


def test_wang_training_resumes_exactly(cfg, train_resumed, assert_same_state):
    """1 update, then a resume to 2, gives the run of 2 updates straight through. The replay
    buffer (300) wraps within the first update and the target network syncs within it too (every
    10 gradient steps), so both are checkpointed mid-cycle."""
    tiny = cfg.replace("ppo", workers=0, episodes_per_worker=1, horizon_s=40.0).replace(
        "wang",
        iterations=2,
        hidden=(32, 32),
        buffer_size=300,
        learning_starts=50,
        batch_size=16,
        target_update=10,
    )
    straight, resumed, lines = train_resumed(tiny, "wang", "wang", seed=2)
    assert any("resuming after update 1 of 2" in s for s in lines)
    assert [s.split(" |")[0] for s in lines if s.startswith("update ")] == ["update 2/2"]  # only the second ran
    log = straight["log"]
    assert log[0]["charts/replay_size"] == 300 and log[0]["global_step"] > 300  # wrapped in update 1
    assert log[0]["global_step"] % 300 != 0  # ... and stopped mid-lap: the write position matters
    assert 0 < log[0]["charts/gradient_steps"] and log[0]["charts/gradient_steps"] % 10 != 0  # target != net
    assert log[1]["charts/gradient_steps"] > log[0]["charts/gradient_steps"]
    assert resumed["log"] == log
    assert (resumed["iteration"], resumed["complete"]) == (2, True)
    assert_same_state(resumed["learner"], straight["learner"])  # model, target, optimizer, replay, updates
