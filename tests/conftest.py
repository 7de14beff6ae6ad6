"""Shared fixtures: the project's params and tiny real scenarios built through hgrl.scenario."""

from __future__ import annotations

from pathlib import Path

import pytest

from hgrl import config, scenario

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
