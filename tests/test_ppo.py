"""GAE against closed-form values, per-agent trajectories, the reward scale, the PPO update."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from hgrl.learn.ppo import StepRecord, add_advantages, compute_gae


def test_gae_terminated_trajectory_closed_form():
    r = np.array([1.0, 0.0, 2.0])
    v = np.array([0.5, 1.0, 1.5])
    g, lam = 0.9, 0.8
    adv, ret = compute_gae(r, v, last_value=99.0, terminated=True, gamma=g, lam=lam)
    d2 = 2.0 - 1.5  # the last value is ignored: nothing follows the box entry
    d1 = 0.0 + g * 1.5 - 1.0
    d0 = 1.0 + g * 1.0 - 0.5
    expected = [d0 + g * lam * (d1 + g * lam * d2), d1 + g * lam * d2, d2]
    assert adv == pytest.approx(expected)
    assert ret == pytest.approx(np.array(expected) + v)


def test_gae_cut_trajectory_bootstraps():
    adv, ret = compute_gae(np.array([1.0]), np.array([2.0]), last_value=3.0, terminated=False, gamma=0.5, lam=1.0)
    assert adv == pytest.approx([1.0 + 0.5 * 3.0 - 2.0])
    assert ret == pytest.approx([1.0 + 0.5 * 3.0])


def test_lambda_one_gives_discounted_returns():
    r = np.array([1.0, 2.0, 3.0, 4.0])
    v = np.array([0.3, -0.2, 0.9, 0.1])
    _, ret = compute_gae(r, v, 0.0, True, gamma=0.9, lam=1.0)
    assert ret == pytest.approx([1 + 0.9 * 2 + 0.81 * 3 + 0.729 * 4, 2 + 0.9 * 3 + 0.81 * 4, 3 + 0.9 * 4, 4])


def _step(agents, rewards, values, terminated):
    return StepRecord(
        graph=None,
        agents=agents,
        actions=np.zeros(len(agents), dtype=np.int64),
        logprobs=np.zeros(len(agents)),
        values=np.array(values, dtype=float),
        rewards=np.array(rewards, dtype=float),
        terminated=np.array(terminated),
        terms=np.zeros((len(agents), 4)),
    )


def test_advantages_follow_each_agent_through_the_steps():
    # a: steps 0-2, enters the box at step 2; b: steps 1-2, cut by the episode end
    steps = [
        _step(["a"], [1.0], [0.0], [False]),
        _step(["a", "b"], [1.0, 5.0], [0.0, 0.0], [False, False]),
        _step(["b", "a"], [6.0, 1.0], [0.0, 0.0], [False, True]),
    ]
    returns = add_advantages(steps, bootstrap={"b": 10.0}, gamma=1.0, lam=1.0)
    assert sorted(returns) == [3.0, 11.0]
    assert steps[0].returns.tolist() == [3.0]
    assert steps[1].returns.tolist() == [2.0, 5.0 + 6.0 + 10.0]
    assert steps[2].returns.tolist() == [6.0 + 10.0, 1.0]
    assert steps[2].advantages.tolist() == [16.0, 1.0]


def test_advantages_use_scaled_rewards_and_report_unscaled_returns():
    # a: steps 0-2, enters the box at step 2; b: steps 1-2, cut by the episode end (V = 10 on the
    # critic's scale, so the bootstrap is not scaled again)
    steps = [
        _step(["a"], [1.0], [0.5], [False]),
        _step(["a", "b"], [0.0, 4.0], [1.0, 2.0], [False, False]),
        _step(["b", "a"], [6.0, 2.0], [3.0, 1.5], [False, True]),
    ]
    g, lam, c = 0.9, 0.8, 0.1
    returns = add_advantages(steps, bootstrap={"b": 10.0}, gamma=g, lam=lam, reward_scale=c)
    assert returns == pytest.approx([1.0 + 0.0 + 2.0, 4.0 + 6.0])  # unscaled sums, in order of appearance
    a2 = 0.2 - 1.5
    a1 = 0.0 + g * 1.5 - 1.0
    a0 = 0.1 + g * 1.0 - 0.5
    adv_a = [a0 + g * lam * (a1 + g * lam * a2), a1 + g * lam * a2, a2]
    b1 = 0.6 + g * 10.0 - 3.0
    b0 = 0.4 + g * 3.0 - 2.0
    adv_b = [b0 + g * lam * b1, b1]
    assert steps[0].advantages.tolist() == pytest.approx([adv_a[0]])
    assert steps[1].advantages.tolist() == pytest.approx([adv_a[1], adv_b[0]])
    assert steps[2].advantages.tolist() == pytest.approx([adv_b[1], adv_a[2]])
    assert steps[0].returns.tolist() == pytest.approx([adv_a[0] + 0.5])
    assert steps[1].returns.tolist() == pytest.approx([adv_a[1] + 1.0, adv_b[0] + 2.0])
    assert steps[2].returns.tolist() == pytest.approx([adv_b[1] + 3.0, adv_a[2] + 1.5])
    assert steps[1].rewards.tolist() == [0.0, 4.0]  # the records keep the unscaled rewards (logged as is)


def test_update_moves_the_policy_towards_positive_advantages(cfg, random_graphs):
    from hgrl.learn.ppo import ppo_update
    from hgrl.model import ActorCritic, ModelDims

    torch.manual_seed(0)
    model = ActorCritic("hgrl", ModelDims(28))
    graphs = random_graphs([6] * 16, True)
    steps = []
    for g in graphs:
        with torch.no_grad():
            logits, value, _ = model(g)
        n = logits.size(0)
        go = torch.ones(n, dtype=torch.long)
        logp = torch.distributions.Categorical(logits=logits).log_prob(go)
        steps.append(
            StepRecord(
                g.arrays(),
                [str(i) for i in range(n)],
                go.numpy(),
                logp.numpy(),
                value.numpy(),
                advantages=np.ones(n),
                returns=value.numpy() + 1.0,
            )
        )
    before = torch.softmax(model(graphs[0])[0], -1)[:, 1].mean()
    stats = ppo_update(
        model,
        torch.optim.Adam(model.parameters(), lr=1e-3),
        steps,
        cfg.replace("ppo", update_epochs=4, minibatches=4, norm_adv=False).ppo,
        torch.Generator().manual_seed(0),
    )
    after = torch.softmax(model(graphs[0])[0], -1)[:, 1].mean()
    assert after > before  # Go had positive advantage everywhere
    assert stats["losses/approx_kl"] > 0 and 0 <= stats["losses/clipfrac"] <= 1


def test_the_compiled_update_is_reproducible_and_matches_the_eager_one(cfg, random_graphs):
    from hgrl.learn.ppo import PPOLearner
    from hgrl.model import ModelDims

    graphs = random_graphs([3, 8, 14, 21, 5, 11] * 3, True, seed=5)
    rng = np.random.default_rng(0)
    steps = []
    for g in graphs:
        n = int(g.agent.sum())
        steps.append(
            StepRecord(
                g.arrays(),
                [str(i) for i in range(n)],
                rng.integers(0, 2, n),
                np.log(np.full(n, 0.5, np.float32)),
                np.zeros(n, np.float32),
                advantages=rng.normal(size=n),
                returns=rng.normal(size=n),
                greedy=rng.integers(0, 2, n),  # what the rollout's policy would have played greedily
            )
        )
    result = {"steps": steps, "agent_returns": [0.0], "metrics": {}, "decisions": 0, "rewards": []}
    runs = {}
    for name, compiled in (("compiled", True), ("again", True), ("eager", False)):
        learner = PPOLearner(cfg.replace("ppo", compile=compiled), "hgrl", ModelDims(28), seed=0)
        stats = learner.update([result], 0)
        runs[name] = (stats, torch.cat([p.detach().flatten() for p in learner.net.parameters()]))
    losses = [{k: v for k, v in runs[r][0].items() if k.startswith("losses/")} for r in ("compiled", "again")]
    assert losses[0] == losses[1] and len(losses[0]) == 7
    # the greedy change: the updated policy's argmax, graph by graph, against the records' greedy
    with torch.no_grad():
        after = np.concatenate([learner.net(g)[0].argmax(-1).numpy() for g in graphs])
    before = np.concatenate([r.greedy for r in steps])
    assert runs["eager"][0]["losses/greedy_change"] == pytest.approx(float((after != before).mean()))
    assert 0.2 < runs["eager"][0]["losses/greedy_change"] < 0.8  # random records: about half differ
    assert torch.equal(runs["compiled"][1], runs["again"][1])  # bit for bit
    assert torch.allclose(runs["compiled"][1], runs["eager"][1], atol=1e-5)
    untrained = PPOLearner(cfg.replace("ppo", compile=False), "hgrl", ModelDims(28), seed=0).net.parameters()
    assert not torch.equal(runs["compiled"][1], torch.cat([p.detach().flatten() for p in untrained]))  # it learned


def test_an_update_without_decisions_changes_nothing(cfg):
    from hgrl.learn.ppo import PPOLearner
    from hgrl.learn.reinforce import ReinforceLearner
    from hgrl.model import ModelDims

    empty = {"steps": [], "agent_returns": [], "metrics": {}, "decisions": 0, "rewards": []}
    ppo = PPOLearner(cfg, "hgrl", ModelDims(28), seed=0)
    before = {k: v.clone() for k, v in ppo.net.state_dict().items()}
    stats = ppo.update([empty, empty], 0)
    assert np.isnan(stats["losses/policy_loss"]) and np.isnan(stats["charts/episodic_return"])
    assert all(torch.equal(before[k], v) for k, v in ppo.net.state_dict().items())

    pg = ReinforceLearner(cfg, 24, seed=0)
    before = {k: v.clone() for k, v in pg.net.state_dict().items()}
    nothing = {
        "obs": np.zeros((0, 1), np.float32),
        "actions": np.zeros(0, np.int64),
        "step_rewards": np.zeros(0),
        "step_agents": np.zeros(0, np.int64),
    }
    stats = pg.update([{**nothing, "decisions": 0}], 0)
    assert np.isnan(stats["losses/policy_loss"])
    assert all(torch.equal(before[k], v) for k, v in pg.net.state_dict().items())
