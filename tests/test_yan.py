"""The Yan baseline: platoons, observation, reward, acceleration execution, returns, full penetration,
the PettingZoo API, seeded and resumed training."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from pettingzoo.test import parallel_api_test

from hgrl.baselines import yan
from hgrl.config import ConfigError


@pytest.fixture
def env(cfg, build, tmp_path):
    e = yan.YanEnv(cfg, build("I"), output_dir=tmp_path / "sumo")
    yield e
    e.close()


def test_platoons_split_at_cavs():
    # head first: CAV, HDV, CAV, HDV -> two platoons of a CAV and the HDV behind it
    assert yan.platoons([True, False, True, False]) == [(0, 1), (2, 3)]
    # HDVs ahead of the first CAV form a platoon of their own
    assert yan.platoons([False, False, True]) == [(0, 1), (2, 2)]
    assert yan.platoons([True]) == [(0, 0)] and yan.platoons([]) == []


def test_observation_on_a_hand_made_snapshot(env, make_state, make_snapshot):
    def on_lane(movement, dist, speed, lane, cav=True):
        return make_state(movement, dist, speed=speed)._replace(lane=lane, inbound=True, is_cav=cav)

    ns, es, ws = (env.move_by_name[m].lane_id for m in ("N-S", "E-S", "W-S"))
    vehicles = {
        "a": on_lane("N-S", 2.0, 0.0, ns),
        "b": on_lane("N-S", 9.0, 1.3, ns, cav=False),  # behind a: a's platoon
        "c": on_lane("N-S", 40.0, 13.0, ns),  # a CAV starts a new platoon
        "d": on_lane("N-S", 50.0, 13.0, ns, cav=False),
        "e": on_lane("E-S", 20.0, 6.5, es),
        "h": on_lane("W-S", 5.0, 0.0, ws, cav=False),  # HDV ahead of the lane's first CAV
        "g": on_lane("W-S", 30.0, 13.0, ws),
        "x": make_state("S-L", 0.0, speed=6.5, in_box=True),
    }
    snap = make_snapshot(env, vehicles, {})
    obs = yan.observation(env, snap, "a")
    assert obs.shape == (4 + 4 * env.max_foes,)
    assert obs[:4].tolist() == pytest.approx([-0.96, -1.0, -0.82, -0.8])  # ego platoon: a (head) .. b (tail)
    foes = sorted(env.conflicts["N-S"])  # E-S, S-L, W-L, W-S
    i = 4 + 4 * foes.index("E-S")
    assert obs[i : i + 4].tolist() == pytest.approx([-0.6, 0.0, -0.6, 0.0])
    j = 4 + 4 * foes.index("W-S")
    assert obs[j : j + 4].tolist() == pytest.approx([-0.9, -1.0, -0.9, -1.0])  # the HDV's own platoon
    k = 4 + 4 * foes.index("W-L")
    assert obs[k : k + 4].tolist() == [1.0, -1.0, 1.0, -1.0]  # nobody on W-L
    assert yan.observation(env, snap, "c")[:4].tolist() == pytest.approx([-0.2, 1.0, 0.0, 1.0])
    # in the box: past the line, no crossing platoon
    assert yan.observation(env, snap, "x").tolist() == pytest.approx([-1, 0, -1, 0] + [1, -1, 1, -1] * env.max_foes)
    # as the original's: each entry clipped to [0, 1] before its mapping (15.6 m/s is 1.2 of 13 m/s)
    fast = make_snapshot(env, vehicles | {"c": on_lane("N-S", 40.0, 15.6, ns)}, {})
    assert yan.observation(env, fast, "c")[:4].tolist() == pytest.approx([-0.2, 1.0, 0.0, 1.0])


def test_global_reward_by_hand(env):
    # the original's reward of a step: arrivals - 5 x collisions
    assert yan.global_reward(env, 3, 0) == pytest.approx(3.0)
    assert yan.global_reward(env, 3, 1) == pytest.approx(-2.0)


def test_rewards_are_normalised_and_credited_as_the_original_does(cfg):
    from hgrl.learn.reinforce import ReinforceLearner

    learner = ReinforceLearner(cfg, 24, seed=0)
    # two steps with 2 and 1 agents, raw rewards 2 and 0
    credited = learner.credited_returns([{"step_rewards": np.array([2.0, 0.0]), "step_agents": np.array([2, 1])}])
    # by hand (NormEnv): r1 = 2: mean 2, centred 0, running return 0, std of {0} = 0 -> 0 / 1e-8 = 0
    # r2 = 0: mean 1, centred -1, running return gamma * 0 - 1 = -1, std of {0, -1} = 0.7071 -> -1.4142
    r1, r2 = 0.0, -1.0 / np.std([0.0, -1.0], ddof=1)
    g1 = r1 + cfg.yan.gamma * r2
    assert credited.tolist() == pytest.approx([g1, g1, r2], rel=1e-6)  # every agent of a step: that step's return


def test_the_gradient_is_the_updates_and_leaves_the_learner_as_it_was(cfg):
    """`bench pg-noise` measures the gradient an update steps along: one update from a fresh
    learner moves every parameter by RMSprop's first step, lr / sqrt(1 - alpha) = 0.01 against the
    sign of that gradient, whatever the batch (so a noisy batch moves the policy as far as a clear
    one); computing it changes neither the network nor the normaliser."""
    import torch

    from hgrl.learn.reinforce import ReinforceLearner

    rng = np.random.default_rng(0)
    n = 40
    batch = [
        {
            "obs": rng.uniform(-1, 1, (n, 24)).astype(np.float32),
            "actions": rng.integers(0, 3, n),
            "step_rewards": rng.poisson(1.0, 10).astype(float),
            "step_agents": np.full(10, 4),
            "decisions": n,
        }
    ]
    learner = ReinforceLearner(cfg.replace("yan", minibatches=1), 24, seed=0)
    before = torch.cat([p.detach().flatten() for p in learner.net.parameters()]).numpy().copy()
    g = learner.gradient(batch)
    assert learner.reward_stats.n == 0 and learner.running_return == 0.0  # the normaliser as it was
    assert np.array_equal(before, torch.cat([p.detach().flatten() for p in learner.net.parameters()]).numpy())
    assert np.array_equal(g, learner.gradient(batch))
    learner.update(batch, 0)
    after = torch.cat([p.detach().flatten() for p in learner.net.parameters()]).numpy()
    clear = np.abs(g) > 1e-5  # RMSprop's eps (1e-8) is then at most 1 % of sqrt(v) = 0.1 |g|
    assert clear.mean() > 0.5
    assert (after - before)[clear] == pytest.approx(-0.01 * np.sign(g[clear]), rel=1.01e-2)


def test_discounted_returns():
    assert yan.discounted_returns(np.array([1.0, 0.0, 2.0]), 0.5).tolist() == [1.5, 1.0, 2.0]


def test_acceleration_level_is_applied(cfg, build, tmp_path):
    env = yan.YanEnv(cfg, build("I", demand=600, penetration=1.0, seed=4, horizon_s=60), tmp_path / "s")
    env.reset()
    checked = 0
    try:
        for _ in range(30):
            if env.done:
                break
            before = {a: env.snapshot.vehicles[a].speed_mps for a in env.agents}
            actions = dict.fromkeys(env.agents, 0)  # -3.5 m/s^2
            env.step(actions)
            for a, v0 in before.items():
                st = env.snapshot.vehicles.get(a)
                if st is not None and st.inbound and v0 > 4.0:
                    assert st.speed_mps == pytest.approx(v0 - 3.5, abs=0.05)  # 2 x 0.5 s at -3.5
                    checked += 1
    finally:
        env.close()
    assert checked > 0
    assert env.action_space("x").n == 3


def test_yan_needs_full_penetration(cfg, tmp_path):
    from hgrl.config import check_method_penetration

    with pytest.raises(ConfigError, match="needs penetration 1.0"):
        check_method_penetration("yan", 0.8)
    with pytest.raises(ConfigError, match="needs penetration 1.0"):
        check_method_penetration("yan_ppo", 0.8)
    check_method_penetration("yan", 1.0)
    check_method_penetration("hgrl", 0.8)


def test_yan_training_is_seeded(cfg, tmp_path):
    from hgrl.learn.train import train

    tiny = cfg.replace("ppo", workers=0, episodes_per_update=1, horizon_s=40.0).replace("yan", max_iterations=2)
    a = train(tiny, "I", 1.0, "yan", 1, tmp_path / "a", scenario_dir=tmp_path / "scn", log=lambda s: None)
    b = train(tiny, "I", 1.0, "yan", 1, tmp_path / "b", scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert a["log"] == b["log"] and a["log"][-1]["global_step"] > 0
    assert a["meta"]["obs_dim"] == 4 + 4 * 5  # E-L conflicts with five movements in the paper table, used symmetrically


def test_yan_training_resumes_exactly(cfg, train_resumed, assert_same_state):
    """1 update, then a resume to 2, gives the run of 2 updates straight through: the same log,
    weights and Adam state (its moments and step count)."""
    tiny = cfg.replace("ppo", workers=0, episodes_per_update=1, horizon_s=40.0).replace("yan", max_iterations=2)
    straight, resumed, lines = train_resumed(tiny, "yan", "yan", seed=1)
    assert any("resuming after update 1 of at most 2" in s for s in lines)
    assert [s.split(" |")[0] for s in lines if s.startswith("update ")] == ["update 2/2"]  # only the second ran
    assert_same_state(resumed["log"], straight["log"])
    assert len(straight["log"]) == 2
    assert (resumed["iteration"], resumed["complete"]) == (2, True)
    assert_same_state(resumed["learner"], straight["learner"])
    steps = {int(s["step"]) for s in straight["learner"]["optimizer"]["state"].values()}
    assert steps == {2 * tiny.yan.minibatches}  # Adam went on counting across the resume


@pytest.mark.filterwarnings("error")  # the API test reports most mistakes as warnings
def test_parallel_api(cfg, build, tmp_path):
    env = yan.YanEnv(cfg, build("I", demand=600, penetration=1.0, seed=1), output_dir=tmp_path / "sumo")
    env.action_space("any").seed(0)  # one space object for all agents: the test's random actions are seeded
    try:
        parallel_api_test(env, num_cycles=300)
    finally:
        env.close()


def test_yan_ppo_trains_with_a_critic_on_the_centred_global_reward_and_evaluates(cfg, tmp_path):
    """Yan (PPO): two real updates of one 40 s episode. The log carries PPO's losses (a critic:
    value loss and explained variance) and the plateau test's columns; a second run of the seed
    is the same run; its policy file drives an evaluation episode whose row is `yan_ppo`'s. One
    episode's rewards, as credited, are its global step rewards centred by their mean."""
    import torch

    from hgrl.controllers import make_controller
    from hgrl.episode import run_episode
    from hgrl.learn import plateau, yan_ppo
    from hgrl.learn.jobs import episode_jobs
    from hgrl.learn.train import train, training_config

    tiny = cfg.replace("ppo", workers=0, episodes_per_update=1, horizon_s=40.0, max_iterations=2)
    tiny = tiny.replace("train", min_updates=2)
    a = train(tiny, "I", 1.0, "yan_ppo", 1, tmp_path / "a", scenario_dir=tmp_path / "scn", log=lambda s: None)
    b = train(tiny, "I", 1.0, "yan_ppo", 1, tmp_path / "b", scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert a["log"] == b["log"] and len(a["log"]) == 2 and a["complete"]
    last = a["log"][-1]
    assert np.isfinite(last["losses/value_loss"]) and np.isfinite(last["losses/entropy"])
    assert last["losses/entropy"] < np.log(3) + 1e-6 and set(plateau.COLUMNS[plateau.POLICY]) <= set(last)
    assert a["meta"]["obs_dim"] == 4 + 4 * 5
    # the episode's credited rewards: its global step rewards less their mean
    net = yan_ppo.YanActorCritic(24, tuple(cfg.yan.hidden), 3)
    job = episode_jobs(tiny, "I", 1, 0)[0]
    ep = yan_ppo.run_yan_ppo_episode(training_config(tiny, "yan_ppo"), net, "I", 1.0, job, tmp_path / "scn")
    mean = np.mean(ep["rewards"])
    assert ep["decisions"] > 0 and np.ptp(ep["rewards"]) > 0
    for rec, r in zip(ep["steps"], ep["rewards"], strict=True):
        assert rec.rewards.tolist() == pytest.approx([r - mean] * len(rec.agents))
        assert rec.graph.shape == (len(rec.agents), 24) and rec.advantages is not None
    # the policy file's actor drives an evaluation episode, its rows named yan_ppo
    controller = make_controller(cfg, "yan_ppo", tmp_path / "a", "I", tmp_path / "scn")
    assert controller.name == "yan_ppo" and isinstance(controller.net, yan_ppo.YanActorCritic)
    row, _ = run_episode(cfg, controller, "I", 600, 1.0, 100, horizon_s=40, scenario_dir=tmp_path / "scn")
    assert row["controller"] == "yan_ppo" and row["decisions"] > 0
    assert not torch.equal(controller.net.actor.net[0].weight, net.actor.net[0].weight)  # the trained weights


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--batch", "0"], "--batch: must be at least 1, got 0"),
        (["--pairs", "0"], "--pairs: must be at least 1, got 0"),
        (["--halves", "0"], "--halves must be at least 1"),
    ],
)
def test_the_gradient_benchmark_refuses_a_bad_batch_before_it_plays(args, message, capsys):
    from hgrl.cli import bench

    params = str(Path(__file__).resolve().parent.parent / "params.yaml")
    assert bench.main(["pg-noise", "--params", params, *args]) == 2
    assert message in capsys.readouterr().err
