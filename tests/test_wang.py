"""The Wang baseline: observation, reward, DQN target, Stop execution, the replay buffer, seeded
and resumed training."""

from __future__ import annotations

import io

import numpy as np
import pytest
import torch

from hgrl import checkpoint
from hgrl.baselines import wang
from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO, STOP
from hgrl.learn.dqn import PrioritizedReplay, ReplayBuffer, float16_if_same_actions


@pytest.fixture
def env(cfg, build, tmp_path):
    e = IntersectionEnv(cfg, build("I"), output_dir=tmp_path / "sumo")
    yield e
    e.close()


def test_rotation():
    assert wang.rotated(["a", "b", "c", "d"], "c") == ["c", "d", "a", "b"]


def test_observation_on_a_hand_made_snapshot(env, make_state, make_snapshot):
    # robot-vehicle queues within 100 m: N-L the ego and one more (accumulated waits 50, 30 s),
    # E-S four CAVs (300 s each: clipped to 200) and an HDV (not counted); in the box an S-S
    # vehicle three quarters along its lane and a right turner (not a keyword)
    def cav(movement, dist, acc_wait, **kw):
        return make_state(movement, dist)._replace(accumulated_waiting_s=acc_wait, **kw)

    vehicles = {
        "ego": cav("N-L", 2.0, 50.0),
        "n2": cav("N-L", 9.5, 30.0),
        **{f"e{k}": cav("E-S", 2.0 + 7.5 * k, 300.0) for k in range(4)},
        "hdv": cav("E-S", 40.0, 10.0, is_cav=False),
        "box": cav("S-S", 0.0, 0.0, in_box=True, inbound=False, box_progress=0.75),
        "r": cav("W-R", 0.0, 0.0, in_box=True, inbound=False, box_progress=0.2),
    }
    snap = make_snapshot(env, vehicles, {})
    obs = wang.observation(env, snap, "ego")
    order = ["N-L", "E-S", "E-L", "S-S", "S-L", "W-S", "W-L", "N-S"]  # rotated, right turns left out
    assert wang.keywords(env, "N-L") == order
    assert obs.shape == (8 * 12,) == (wang.obs_dim(8),)
    length, wait, cells = obs[:8], obs[8:16], obs[16:].reshape(8, 10)
    assert length[order.index("N-L")] == pytest.approx(0.5, abs=1e-5)
    assert length[order.index("E-S")] == pytest.approx(1.0, abs=1e-5) and length.sum() == pytest.approx(1.5, abs=1e-5)
    assert wait[0] == pytest.approx(40 / 200) and wait[order.index("E-S")] == 1.0
    assert cells.sum() == 1.0 and cells[order.index("S-S"), 7] == 1.0


def test_reward_by_hand(env, make_state, make_snapshot):
    ego = make_state("N-L", 2.0)._replace(accumulated_waiting_s=50.0)
    snap = make_snapshot(env, {"ego": ego}, {})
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
    # C51: per atom, the logits' mean over actions is the value stream; Q is each distribution's mean
    c51 = wang.DuelingQNetwork(6, (8,), num_atoms=5, v_min=-2.0, v_max=2.0)
    logits = c51.logits(obs)
    assert logits.shape == (5, 2, 5)
    assert torch.allclose(logits.mean(1), c51.value(c51.trunk(obs)), atol=1e-6)
    probs = torch.softmax(logits, -1)
    assert torch.allclose(c51(obs), (probs * torch.linspace(-2, 2, 5)).sum(-1))


def test_policy_ships_float16_only_where_no_greedy_action_changes():
    torch.manual_seed(0)
    net = wang.DuelingQNetwork(6, (16,), num_atoms=5, v_min=-2.0, v_max=2.0)
    state = {"model": net.state_dict(), "replay": {"obs": torch.randn(200, 6)}}
    shipped = float16_if_same_actions(wang.DuelingQNetwork(6, (16,), num_atoms=5, v_min=-2.0, v_max=2.0), state)
    assert all(v.dtype == torch.float16 for v in shipped.values())
    assert sum(v.numel() * v.element_size() for v in shipped.values()) * 2 == sum(
        v.numel() * v.element_size() for v in state["model"].values()
    )
    # a near tie that float16 rounds away: A(s, 1) = 1.0004 > A(s, 0) = 1.0 in float32, equal in float16
    tie = wang.DuelingQNetwork(6, (16,))
    with torch.no_grad():
        tie.advantage.weight.zero_()
        tie.advantage.bias.copy_(torch.tensor([1.0, 1.0004]))
    state = {"model": tie.state_dict(), "replay": {"obs": torch.randn(20, 6)}}
    assert tie(state["replay"]["obs"]).argmax(-1).eq(1).all()
    shipped = float16_if_same_actions(wang.DuelingQNetwork(6, (16,)), state)
    assert all(v.dtype == torch.float32 for v in shipped.values())
    assert all(torch.equal(shipped[k], state["model"][k]) for k in shipped)


def test_categorical_projection_by_hand():
    z = torch.tensor([-1.0, 0.0, 1.0])
    p = torch.tensor([[0.0, 1.0, 0.0], [0.2, 0.3, 0.5], [0.2, 0.3, 0.5]])
    m = wang.project(p, torch.tensor([0.5, 0.5, 0.0]), torch.tensor([0.0, 1.0, 0.0]), 0.9, z)
    # all mass at 0 -> 0.5: half to atom 0 and half to atom 1
    assert m[0].tolist() == pytest.approx([0.0, 0.5, 0.5])
    # terminal: every atom -> the reward 0.5, whatever p was
    assert m[1].tolist() == pytest.approx([0.0, 0.5, 0.5])
    # r = 0: -1 -> -0.9 (0.9 to atom -1, 0.1 to 0), 0 stays, 1 -> 0.9 (0.1 to 0, 0.9 to 1)
    assert m[2].tolist() == pytest.approx([0.18, 0.02 + 0.3 + 0.05, 0.45])
    assert m.sum(-1).tolist() == pytest.approx([1.0, 1.0, 1.0])


def test_prioritized_replay_samples_in_proportion_and_weights_by_hand():
    buf = PrioritizedReplay(4, 2, alpha=1.0, beta=0.5, eps=0.0)
    buf.add(_transitions(0, 3))
    assert buf.tree[1] == pytest.approx(3.0)  # new transitions at the largest priority (1)
    buf.update_priorities(np.array([0, 1, 2]), np.array([1.0, 0.0, 3.0]))
    idx, (obs, *_) = buf.sample(4000, torch.Generator().manual_seed(0))
    counts = np.bincount(idx, minlength=4)
    assert counts[1] == 0 and counts[3] == 0  # zero priority, and the empty slot, never drawn
    assert counts[2] / counts[0] == pytest.approx(3.0, rel=0.1)
    assert np.array_equal(obs[:, 0].numpy(), idx.astype(np.float32))  # rows of the drawn indices
    # weights (N P(i))^-beta over the largest one (that of the smallest positive priority... here 0)
    buf.update_priorities(np.array([1]), np.array([2.0]))  # priorities 1, 2, 3: P = 1/6, 2/6, 3/6
    w = buf.weights(np.array([0, 1, 2])).numpy()
    assert w.tolist() == pytest.approx([1.0, (1 / 2) ** 0.5, (1 / 3) ** 0.5], rel=1e-6)
    buf.add(_transitions(3, 1))
    assert buf.tree[buf.leaves + 3] == pytest.approx(3.0)  # the largest priority seen so far


@pytest.mark.parametrize("n", [0, 3, 5, 7, 12], ids=lambda n: f"{n}-added")
def test_prioritized_replay_state_round_trip(n):
    buf = PrioritizedReplay(5, 2, alpha=0.5, beta=0.4, eps=1e-6)
    buf.add(_transitions(0, n))
    if n:
        buf.update_priorities(np.arange(buf.size), np.arange(buf.size, dtype=float) + 0.5)
    stream = io.BytesIO()
    torch.save(buf.state_dict(), stream)
    stream.seek(0)
    copy = PrioritizedReplay(5, 2, alpha=0.5, beta=0.4, eps=1e-6)
    copy.load_state_dict(torch.load(stream, weights_only=True))
    _same_buffer(buf, copy)
    assert np.array_equal(buf.tree, copy.tree) and buf.max_priority == copy.max_priority
    if n:
        a, b = (x.sample(64, torch.Generator().manual_seed(7))[0] for x in (buf, copy))
        assert np.array_equal(a, b)


def test_stop_halts_at_the_stop_line(cfg, build, tmp_path):
    """Every agent always chooses Stop, without the hold bound: CAVs halt before the line and
    never enter the box."""
    cfg = cfg.replace("env", max_hold_s=0.0)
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

    tiny = cfg.replace("ppo", workers=0, episodes_per_update=1, horizon_s=40.0).replace(
        "wang", max_iterations=2, learning_starts=50, hidden=(32, 32)
    )
    a = train(tiny, "II", 1.0, "wang", 3, tmp_path / "a", scenario_dir=tmp_path / "scn", log=lambda s: None)
    b = train(tiny, "II", 1.0, "wang", 3, tmp_path / "b", scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert a["log"] == b["log"] and a["log"][-1]["charts/gradient_steps"] > 0
    assert all(torch.equal(a["learner"]["model"][k], b["learner"]["model"][k]) for k in a["learner"]["model"])
    assert a["meta"]["obs_dim"] == wang.obs_dim(4)  # the T: four straight and left movements
    # the policy file ships the weights in float16 where no buffered greedy action changes
    policy = checkpoint.load_policy(tmp_path / "a")
    expected = float16_if_same_actions(wang.DuelingQNetwork(a["meta"]["obs_dim"], (32, 32), num_atoms=51), a["learner"])
    assert all(torch.equal(policy["weights"][k], expected[k]) for k in expected)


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
        batches = [b.sample(64, torch.Generator().manual_seed(7))[1] for b in (buf, copy)]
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
    tiny = cfg.replace("ppo", workers=0, episodes_per_update=1, horizon_s=40.0).replace(
        "wang",
        max_iterations=2,
        hidden=(32, 32),
        buffer_size=300,
        learning_starts=50,
        batch_size=16,
        target_update=10,
    )
    straight, resumed, lines = train_resumed(tiny, "wang", "wang", seed=2)
    assert any("resuming after update 1 of at most 2" in s for s in lines)
    assert [s.split(" |")[0] for s in lines if s.startswith("update ")] == ["update 2/2"]  # only the second ran
    log = straight["log"]
    assert log[0]["charts/replay_size"] == 300 and log[0]["global_step"] > 300  # wrapped in update 1
    assert log[0]["global_step"] % 300 != 0  # ... and stopped mid-lap: the write position matters
    assert 0 < log[0]["charts/gradient_steps"] and log[0]["charts/gradient_steps"] % 10 != 0  # target != net
    assert log[1]["charts/gradient_steps"] > log[0]["charts/gradient_steps"]
    # the plateau test's probe: the share of the update's observations whose greedy action it changed
    assert all(0 < r["losses/greedy_change"] <= 1 for r in log)
    assert_same_state(resumed["log"], log)
    assert (resumed["iteration"], resumed["complete"]) == (2, True)
    assert_same_state(resumed["learner"], straight["learner"])  # model, target, optimizer, replay, updates
