"""Another training seed is another run, for every learner: its log and its weights differ from
the first seed's (a learner that ignored its seed would collapse the study's three runs per cell
into one, and every interval over them to a point). One update of one short episode each."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
import torch

from hgrl import checkpoint, config
from hgrl.learn.jobs import episode_jobs
from hgrl.learn.registry import METHODS, obs_dim_of
from hgrl.learn.train import train, training_config
from hgrl.model import ModelDims

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def one_update() -> config.Config:
    cfg = config.load(ROOT / "params.yaml")
    cfg = cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace("scenario", demand_vph={"I": (900.0,), "II": (900.0,)})
    cfg = cfg.replace("ppo", max_iterations=1, workers=0, episodes_per_update=1, horizon_s=40.0, compile=False)
    cfg = cfg.replace("wang", max_iterations=1, learning_starts=50, epsilon_updates=1)
    cfg = cfg.replace("yan", max_iterations=1).replace("train", min_updates=1)
    return cfg


@pytest.mark.parametrize("method", ["hgrl", "wang", "yan", "yan_ppo"])
def test_another_seed_gives_another_log_and_other_weights(one_update, method, tmp_path_factory):
    scenarios = tmp_path_factory.mktemp("scn")
    runs = {}
    for seed in (0, 1):
        out = tmp_path_factory.mktemp(f"{method}-s{seed}")
        train(one_update, "I", 1.0, method, seed, out, scenario_dir=scenarios, log=lambda s: None)
        runs[seed] = (pd.read_csv(out / checkpoint.LOG_FILE), checkpoint.load(out)["learner"]["model"])
    (log0, w0), (log1, w1) = runs[0], runs[1]
    assert list(log0.columns) == list(log1.columns) and len(log0) == len(log1) == 1
    assert not log0.equals(log1)
    assert log0["charts/mean_reward"].iloc[0] != log1["charts/mean_reward"].iloc[0]  # other episodes
    assert w0.keys() == w1.keys()
    assert all(not torch.equal(w0[k], w1[k]) for k in w0 if w0[k].dtype.is_floating_point)  # every weight
    # and apart from the episodes: the initial weights, and the update's episodes, each depend on the seed
    cfg = training_config(one_update, method, "I")
    dims = ModelDims.from_config(cfg, obs_dim_of(cfg, method, "I", scenarios))
    start = [METHODS[method].learner(cfg, dims, seed).state_dict()["model"] for seed in (0, 1)]
    same = [k for k in start[0] if torch.equal(start[0][k], start[1][k]) and start[0][k].dim() > 1]
    assert same == []  # every weight matrix drawn from the seed (biases may start at 0)
    jobs = [episode_jobs(cfg, "I", seed, 0)[0] for seed in (0, 1)]
    assert jobs[0].seed != jobs[1].seed and jobs[0].sample_seed != jobs[1].sample_seed
