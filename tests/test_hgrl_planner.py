"""`hgrl_planner` (HGRL taught by the lookahead planner, `hgrl.learn.dagger`) on a short real
scenario: its labels are what the planner executes from the state, an imitation update lowers
the imitation loss on its dataset, a short imitation-then-PPO run is deterministic and resumes
exactly (dataset included), and bad params exit 2 naming the key."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch
import yaml

from hgrl import checkpoint, config
from hgrl.baselines.planner import Planner
from hgrl.cli import train as train_cli
from hgrl.controllers import make_controller
from hgrl.episode import run_episode
from hgrl.learn.dagger import (
    IMITATION_COLUMNS,
    PPO_COLUMNS,
    DaggerLearner,
    ImitationCollector,
    imitation_scores,
    pack,
    run_dagger_episode,
    unpack,
)
from hgrl.learn.jobs import episode_jobs, play
from hgrl.learn.registry import METHODS, obs_dim_of
from hgrl.learn.train import train, training_config
from hgrl.metrics import PLANNER_METRICS
from hgrl.model import ActorCritic, ModelDims

pytestmark = pytest.mark.xdist_group("hgrl_planner")  # one worker: the module's episodes, once

X = "II"  # the intersection hgrl_planner is taught at (params.yaml hgrl_planner.intersections)
HORIZON_S = 40.0  # demand of the short training episodes [s]


class _Interrupted(Exception):
    pass


@pytest.fixture(scope="module")
def tiny(cfg) -> config.Config:
    """Two imitation updates (the planner acts in the first) and one PPO update of one 40 s
    episode each, a 10 s lookahead; episodes in this process."""
    tiny = cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0)
    tiny = tiny.replace(
        "ppo",
        max_iterations=1,
        workers=0,
        episodes_per_update=1,
        horizon_s=HORIZON_S,
        update_epochs=2,
        minibatches=2,
        compile=False,
    )
    tiny = tiny.replace("planner", horizon_s=10.0).replace("train", min_updates=1).replace("wang", epsilon_updates=1)
    return tiny.replace("hgrl_planner", imitation_updates=2, planner_updates=1, imitation_minibatches=4)


@pytest.fixture(scope="module")
def taught(tiny, tmp_path_factory) -> tuple[config.Config, ModelDims, Path]:
    """The params a run trains with, its network's sizes, and a scenario folder."""
    scn = tmp_path_factory.mktemp("scn")
    cfg = training_config(tiny, "hgrl_planner")
    return cfg, ModelDims.from_config(cfg, obs_dim_of(cfg, "hgrl_planner", X, scn)), scn


@pytest.fixture(scope="module")
def planner_episode(taught):
    """The first imitation update's episode (the planner acts) and its job."""
    cfg, dims, scn = taught
    torch.manual_seed(0)
    job = episode_jobs(cfg, X, 0, 0)[0]
    return job, run_dagger_episode(cfg, ActorCritic("hgrl", dims), X, 1.0, job, scn)


class _Checked(ImitationCollector):
    """Also asks the planner's own controller at every step, from the same state, what it executes."""

    def __init__(self, *args, planner: Planner, **kwargs):
        super().__init__(*args, **kwargs)
        self.planner = planner
        self.pairs: list[tuple[dict[str, int], dict[str, int], dict[str, int]]] = []  # label, planner, executed

    def act(self, env):
        executed = super().act(env)
        label = dict(zip(self._pending.agents, self.labels[-1].tolist(), strict=True))
        self.pairs.append((label, self.planner.act(env), executed))
        return executed


def test_the_label_of_a_step_is_what_the_planner_executes_from_its_state(taught):
    """In a student-acting imitation episode (DAgger's states: those the student visits)."""
    cfg, dims, scn = taught
    torch.manual_seed(1)
    job = episode_jobs(cfg, X, 0, 1)[0]
    assert job.iteration == 1 >= cfg.hgrl_planner.planner_updates  # the student acts
    collector = _Checked(
        ActorCritic("hgrl", dims),
        torch.Generator().manual_seed(job.sample_seed),
        None,
        planner_acts=False,
        planner=Planner(cfg, X, scn),
    )
    play(cfg, collector, X, 1.0, job, scn)
    assert collector.pairs and len(collector.pairs) == len(collector.steps)
    for label, planner, _ in collector.pairs:
        assert label == planner
    assert collector.branched > 0  # labels from the lookahead, not only the resolver's every-agent Go
    assert any(executed != label for label, _, executed in collector.pairs)  # the student's own states
    assert [s.actions.tolist() for s in collector.steps] == [list(e.values()) for _, _, e in collector.pairs]


def test_with_the_planner_acting_the_episode_is_the_planners(taught, planner_episode):
    cfg, _, scn = taught
    job, result = planner_episode
    planner_row, _ = run_episode(cfg, Planner(cfg, X, scn), X, job.demand_vph, 1.0, job.seed, HORIZON_S, scn, ssm=False)
    row = result["metrics"]
    assert {k: v for k, v in row.items() if k != "controller"} == {
        k: v for k, v in planner_row.items() if k != "controller"
    }
    assert result["branched"] == row["planner_branches"] > 0 and result["holds"] == row["planner_changed"]
    assert result["candidates"] >= 2 * result["branched"]
    assert set(PLANNER_METRICS) <= set(row)
    labels = np.concatenate([s.labels for s in result["steps"]])
    assert len(labels) == result["decisions"] == row["decisions"]


def test_an_imitation_update_lowers_the_imitation_loss_on_its_dataset(taught, planner_episode):
    cfg, dims, _ = taught
    _, result = planner_episode
    learner = DaggerLearner(cfg, dims, 0)
    w = cfg.hgrl_planner.stop_weight
    before = imitation_scores(learner.net, result["steps"], w)
    stats = learner.update([result], 0)
    after = imitation_scores(learner.net, learner.dataset, w)
    assert after["imitation_loss"] < before["imitation_loss"]
    assert list(stats) == [*PPO_COLUMNS, *IMITATION_COLUMNS]  # every row of the log has these columns
    assert stats["imitation/agreement"] == pytest.approx(before["agreement"])  # the student that visited them
    assert 0.0 <= stats["imitation/agreement"] <= 1.0 and math.isnan(stats["losses/policy_loss"])
    assert stats["imitation/branched"] == result["branched"] and stats["imitation/planner_acts"] == 1
    assert stats["imitation/dataset_steps"] == len(result["steps"]) == len(learner.dataset)
    # the dataset is part of the learner's state: a fresh learner loaded from it has the same
    fresh = DaggerLearner(cfg, dims, 1)
    fresh.load_state_dict(learner.state_dict())
    assert len(fresh.dataset) == len(learner.dataset)
    for a, b in zip(fresh.dataset, unpack(pack(learner.dataset)), strict=True):
        assert a.graph.keys() == b.graph.keys()
        for k in a.graph:
            assert a.graph[k].dtype == b.graph[k].dtype and np.array_equal(a.graph[k], b.graph[k])
        assert np.array_equal(a.labels, b.labels) and np.array_equal(a.returns, b.returns)
    for a, b in zip(fresh.dataset, learner.dataset, strict=True):
        assert all(np.array_equal(a.graph[k], b.graph[k]) for k in b.graph) and np.array_equal(a.labels, b.labels)
    assert all(torch.equal(v, learner.net.state_dict()[k]) for k, v in fresh.net.state_dict().items())


def test_a_short_run_is_deterministic_and_resumes_exactly(tiny, tmp_path, assert_same_state):
    """Run A straight through (its episodes in a worker process, whose lookahead is a process of
    its own); run B, of the same seed in this process, stopped after its first update (an error
    right after the checkpoint is written) and run again: B resumes with the DAgger dataset of
    its first update and ends as A, log byte for byte, weights, optimizer and dataset equal."""
    scn = tmp_path / "scn"
    a = tmp_path / "a"
    train(tiny.replace("ppo", workers=1), X, 1.0, "hgrl_planner", 0, a, scn, log=lambda s: None)
    b = tmp_path / "b"

    def stop_after_first(line: str) -> None:
        if line.startswith("update 1/"):
            raise _Interrupted

    with pytest.raises(_Interrupted):
        train(tiny, X, 1.0, "hgrl_planner", 0, b, scn, log=stop_after_first)
    partial = checkpoint.load(b)
    assert (partial["iteration"], partial["complete"]) == (1, False)
    assert len(unpack(partial["learner"]["dataset"])) > 0
    lines: list[str] = []
    train(tiny, X, 1.0, "hgrl_planner", 0, b, scn, log=lines.append)
    assert lines[0] == f"{b}: resuming after update 1 of at most 3"
    assert (a / checkpoint.LOG_FILE).read_bytes() == (b / checkpoint.LOG_FILE).read_bytes()
    straight, resumed = checkpoint.load(a), checkpoint.load(b)
    assert_same_state(straight["learner"], resumed["learner"])  # weights, optimizer, DAgger dataset
    assert straight["meta"]["config"]["ppo"].pop("workers") == 1  # the one difference of the two runs
    resumed["meta"]["config"]["ppo"].pop("workers")
    assert_same_state(straight["meta"], resumed["meta"])
    log = pd.read_csv(a / checkpoint.LOG_FILE)
    assert list(log["iteration"]) == [1, 2, 3]
    assert list(log["imitation/planner_acts"].iloc[:2]) == [1, 0] and log["imitation/planner_acts"].isna().iloc[2]
    assert (log["imitation/branched"].iloc[:2] > 0).all() and log["losses/imitation_loss"].iloc[:2].notna().all()
    assert log["losses/policy_loss"].isna().iloc[:2].all() and log["losses/policy_loss"].notna().iloc[2]
    assert log["imitation/dataset_steps"].iloc[1] > log["imitation/dataset_steps"].iloc[0]  # aggregated
    assert log["charts/mean_reward"].notna().all() and log["losses/entropy"].notna().all()
    # the trained policy drives the ordinary environment, its rows under its own name
    controller = make_controller(tiny, "hgrl_planner", a, X, scn)
    assert controller.name == "hgrl_planner" and controller.env_class is METHODS["hgrl_planner"].env_class
    row, _ = run_episode(tiny, controller, X, 900, 1.0, 100, HORIZON_S, scn, ssm=False)
    assert row["controller"] == "hgrl_planner" and row["decisions"] > 0 and "planner_branches" not in row


def test_the_ppo_phase_runs_ppos_episodes(taught):
    """After the imitation updates an episode is PPO's: no lookahead, no labels."""
    cfg, dims, scn = taught
    job = episode_jobs(cfg, X, 0, cfg.hgrl_planner.imitation_updates)[0]
    result = run_dagger_episode(cfg, ActorCritic("hgrl", dims), X, 1.0, job, scn)
    assert "branched" not in result and "planner_branches" not in result["metrics"]
    assert all(not hasattr(s, "labels") and len(s.advantages) == len(s.agents) for s in result["steps"])


def _exit_code(tiny, tmp_path, capsys, changes: dict, key: str) -> None:
    data = tiny.to_dict()
    for dotted, value in changes.items():
        section, name = dotted.split(".")
        data.setdefault(section, {})[name] = value
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump(data))
    args = ["--intersection", X, "--penetration", "1.0", "--method", "hgrl_planner", "--seed", "0"]
    code = train_cli.main(
        [*args, "--out", str(tmp_path / "run"), "--params", str(params), "--scenario-dir", str(tmp_path)]
    )
    err = capsys.readouterr().err
    assert code == 2 and f"{key}:" in err and err.count("\n") == 1 and "Traceback" not in err, err
    assert not (tmp_path / "run" / checkpoint.FILE).exists()


@pytest.mark.parametrize(
    "changes, key",
    [
        ({"hgrl_planner.imitation_updates": 0}, "hgrl_planner.imitation_updates"),
        ({"hgrl_planner.planner_updates": 3}, "hgrl_planner.planner_updates"),
        ({"hgrl_planner.imitation_epochs": 0}, "hgrl_planner.imitation_epochs"),
        ({"hgrl_planner.stop_weight": 0.0}, "hgrl_planner.stop_weight"),
        ({"hgrl_planner.intersections": []}, "hgrl_planner.intersections"),
        ({"scenario.intersections": ["I"]}, "hgrl_planner.intersections"),
        ({"hgrl_planner.penetrations": [0.5]}, "hgrl_planner.penetrations"),
        ({"planner.movements": {"I": ["N-L"]}}, "planner.movements"),
        ({"hgrl_planner.epochs": 2}, "hgrl_planner.epochs"),  # an unknown key
        ({"faults.loss_prob": 0.5}, "faults"),  # the planner teaches on the true state only
    ],
)
def test_bad_params_exit_2_naming_the_key(tiny, tmp_path, capsys, changes, key):
    _exit_code(tiny, tmp_path, capsys, changes, key)


def test_the_method_is_hgrls_network_with_the_team_reward_as_an_option(tiny):
    entry = METHODS["hgrl_planner"]
    assert entry.configure(tiny) == tiny  # team_reward off: the paper's reward
    team = entry.configure(tiny.replace("hgrl_planner", team_reward=True))
    assert team.reward.w_team == tiny.team.w_team > 0
    dims = ModelDims.from_config(tiny, 16)
    assert entry.network(tiny, dims).variant == ActorCritic("hgrl", dims).variant
