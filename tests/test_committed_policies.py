"""The committed policies act as they did when their evaluation rows were written: an episode of a
committed HGRL policy, evaluated again by today's code, gives its committed row in
`data/eval/*.csv` exactly (every metric, every count). The rollout's acting path and the update's
batched path may change float sums (they are compiled); the one-graph path evaluation reads must
not, or every evaluation stage would need re-running."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from hgrl import config
from hgrl.evaluation import Job, evaluate_jobs
from hgrl.study import Cell

ROOT = Path(__file__).resolve().parent.parent

# (policy cell, train seed, demand veh/h, evaluation seed): full traffic and mixed traffic
EPISODES = [("I-p1.0-hgrl", 0, 600.0, 100), ("I-p0.7-hgrl", 1, 600.0, 101)]


@pytest.mark.parametrize(("cell", "train_seed", "demand", "seed"), EPISODES)
def test_a_committed_policy_repeats_its_committed_evaluation_row(cell, train_seed, demand, seed):
    committed = pd.read_csv(ROOT / "data" / "eval" / f"{cell}.csv")
    row = committed[(committed.train_seed == train_seed) & (committed.demand_vph == demand) & (committed.seed == seed)]
    assert len(row) == 1, "the committed CSV has the episode once"
    cfg = config.load(ROOT / "params.yaml")
    intersection, rest = cell.split("-", 1)
    penetration = float(rest.split("-")[0][1:])
    policy = ROOT / "data" / "policies" / cell / f"s{train_seed}.pt"
    job = Job(cfg, "hgrl", policy, Cell(intersection, demand, penetration, seed))
    rows = evaluate_jobs([job], ROOT / "data" / "scenarios", workers=1, log=lambda s: None)
    expected = row.iloc[0]
    metrics = [c for c in rows.columns if c in committed.columns and c not in ("checkpoint", "scale")]
    assert "travel_time_s" in metrics and "decisions" in metrics
    for column in metrics:
        ours, theirs = rows.iloc[0][column], expected[column]
        if isinstance(theirs, float) and pd.isna(theirs):
            assert pd.isna(ours), column
        elif isinstance(theirs, (int, float)) and not isinstance(theirs, bool):
            assert float(ours) == pytest.approx(float(theirs), rel=1e-12, abs=1e-12), column
        else:
            assert str(ours) == str(theirs), column
