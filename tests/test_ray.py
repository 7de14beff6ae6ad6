"""The Ray backend (`runtime.backend: ray`) on a local instance of 2 CPUs: the same training log,
weights and evaluation rows as the local backend, more actors than CPUs, a bad backend refused."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest
import ray
import torch
import yaml

from hgrl import checkpoint, config
from hgrl.evaluation import evaluate_cells
from hgrl.learn.train import train
from hgrl.ray_pool import ActorPool
from hgrl.study import Cell

pytestmark = pytest.mark.xdist_group("ray")  # one worker: the module's local runs and Ray instance, once

CELLS = [
    Cell("I", 600.0, 0.5, 100),
    Cell("I", 900.0, 0.5, 101),
    Cell("I", 600.0, 1.0, 102),
    Cell("I", 900.0, 1.0, 100),
]


def quiet(_: str) -> None:
    pass


@pytest.fixture(scope="module")
def tiny(cfg) -> config.Config:
    """One update of two 40 s episodes on two workers, uncompiled (the backend changes only where
    the episodes run); episodes of 60 s for the evaluations."""
    cfg = cfg.replace("episode", horizon_s=60.0, warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace("scenario", demand_vph={"I": (600.0, 900.0), "II": (900.0,)})
    return cfg.replace(
        "ppo",
        max_iterations=1,
        workers=2,
        episodes_per_update=2,
        horizon_s=40.0,
        update_epochs=2,
        minibatches=2,
        compile=False,
    )


def on_ray(cfg: config.Config) -> config.Config:
    return cfg.replace("runtime", backend="ray")


@pytest.fixture(scope="module")
def local_run(tiny, tmp_path_factory) -> Path:
    """The local backend's training, before Ray starts in this process."""
    out = tmp_path_factory.mktemp("local") / "I-p1.0-hgrl-s0"
    train(tiny, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path_factory.mktemp("scn"), log=quiet)
    return out


@pytest.fixture(scope="module")
def local_rows(tiny, local_run, tmp_path_factory) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The local backend's rows: the resolver on four cells, the trained policy on two."""
    scn = tmp_path_factory.mktemp("eval-local")
    resolver = evaluate_cells(tiny, "resolver", None, CELLS, scn, workers=2, log=quiet)
    policy = evaluate_cells(tiny, "hgrl", local_run, CELLS[:2], scn, workers=2, log=quiet)
    return resolver, policy


@pytest.fixture(scope="module")
def ray_instance(local_run, local_rows):
    """One local Ray instance of 2 CPUs for the file, started after the local runs."""
    ray.init(num_cpus=2, include_dashboard=False)
    yield
    ray.shutdown()


@pytest.fixture
def pools(monkeypatch) -> list[int]:
    """The sizes of the actor pools started (the episodes did run on Ray)."""
    sizes, start = [], ActorPool.__init__

    def spy(self, runtime, n, setup, args):
        sizes.append(n)
        start(self, runtime, n, setup, args)

    monkeypatch.setattr(ActorPool, "__init__", spy)
    return sizes


def test_training_on_ray_gives_the_local_log_and_weights(tiny, local_run, ray_instance, pools, tmp_path):
    out = tmp_path / "I-p1.0-hgrl-s0"
    train(on_ray(tiny), "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=quiet)
    assert pools == [2]
    local_log = (local_run / checkpoint.LOG_FILE).read_bytes()
    assert (out / checkpoint.LOG_FILE).read_bytes() == local_log
    assert len(pd.read_csv(local_run / checkpoint.LOG_FILE)) == 1  # one update of episodes_per_update episodes
    mine, theirs = checkpoint.load_policy(out), checkpoint.load_policy(local_run)
    assert mine["meta"] == theirs["meta"]  # the runtime section is no part of a run's config
    assert mine["weights"].keys() == theirs["weights"].keys()
    for name, w in theirs["weights"].items():
        assert torch.equal(mine["weights"][name], w), name


def test_evaluation_on_ray_gives_the_local_rows_with_more_actors_than_cpus(
    tiny, local_run, local_rows, ray_instance, pools, tmp_path
):
    resolver, policy = local_rows
    # three actors on two CPUs: each takes a share of the CPUs (a setting, not a code change)
    on = evaluate_cells(on_ray(tiny), "resolver", None, CELLS, tmp_path, workers=3, log=quiet)
    pd.testing.assert_frame_equal(on, resolver)
    on = evaluate_cells(on_ray(tiny), "hgrl", local_run, CELLS[:2], tmp_path, workers=2, log=quiet)
    pd.testing.assert_frame_equal(on, policy)
    assert pools == [3, 2]
    assert list(on.seed) == [c.seed for c in CELLS[:2]]  # in cell order


def test_a_bad_backend_is_refused_naming_the_key(cfg, tmp_path):
    data = {**cfg.to_dict(), "runtime": {"backend": "spark"}}
    with pytest.raises(config.ConfigError, match=r"runtime\.backend: must be one of local, ray, got 'spark'"):
        config.from_dict(data)
    params = tmp_path / "params.yaml"
    params.write_text(yaml.safe_dump({**data, "runtime": {"backend": "ray", "ray_address": " "}}))
    with pytest.raises(config.ConfigError, match=r"params\.yaml: runtime\.ray_address"):
        config.load(params)
