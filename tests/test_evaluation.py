"""Evaluation over processes: the rows do not depend on the number of workers."""

from __future__ import annotations

from pathlib import Path

import pandas as pd
import pytest

from hgrl.config import ConfigError
from hgrl.evaluation import evaluate_cells
from hgrl.study import Cell

ROOT = Path(__file__).resolve().parent.parent
CELLS = [
    Cell("I", 600.0, 0.5, 100),
    Cell("I", 900.0, 0.5, 101),
    Cell("I", 600.0, 1.0, 102),
    Cell("I", 900.0, 1.0, 100),
]


def test_rows_do_not_depend_on_the_number_of_workers(cfg, tmp_path):
    """The resolver alone on four cells, in this process and over two (a pool worker runs cells 1
    and 3 and builds their scenarios itself, from the replaced config, in its own folder)."""
    short = cfg.replace("episode", horizon_s=60.0, warmup_s=10.0, drain_max_s=60.0)
    one = evaluate_cells(short, "resolver", None, CELLS, tmp_path / "one", workers=1, log=lambda s: None)
    two = evaluate_cells(short, "resolver", None, CELLS, tmp_path / "two", workers=2, log=lambda s: None)
    pd.testing.assert_frame_equal(one, two)
    got = list(zip(one.intersection, one.demand_vph, one.penetration, one.seed, strict=True))
    assert got == [(c.intersection, c.demand_vph, c.penetration, c.seed) for c in CELLS]  # in cell order
    assert (one.controller == "resolver").all() and (one.horizon_s == 60.0).all()
    assert (one.decisions > 0).all() and one.travel_time_s.nunique() == len(CELLS)  # real, distinct episodes


def test_a_sampling_policy_draws_the_same_episode_whatever_ran_before_it(cfg, tmp_path):
    """HGRL with `eval.greedy: false` (the committed run-0 policy of Intersection I at 0.5): each
    episode samples from its own seed, so one process, two workers and the cells in reverse order
    give the same rows; the samples differ from the greedy actions."""
    policy = ROOT / "data/policies/I-p0.5-hgrl/s0.pt"
    short = cfg.replace("episode", horizon_s=60.0, warmup_s=10.0, drain_max_s=60.0)
    sampled = short.replace("eval", greedy=False)
    quiet = {"log": lambda s: None}
    one = evaluate_cells(sampled, "hgrl", policy, CELLS, tmp_path / "one", workers=1, **quiet)
    two = evaluate_cells(sampled, "hgrl", policy, CELLS, tmp_path / "two", workers=2, **quiet)
    back = evaluate_cells(sampled, "hgrl", policy, CELLS[::-1], tmp_path / "back", workers=1, **quiet)
    pd.testing.assert_frame_equal(one, two)
    pd.testing.assert_frame_equal(one, back[::-1].reset_index(drop=True))
    greedy = evaluate_cells(short, "hgrl", policy, CELLS, tmp_path / "greedy", workers=1, **quiet)
    assert (one.resolver_diff_share != greedy.resolver_diff_share).any()  # sampling changes decisions


def test_cells_of_two_intersections_are_refused(cfg, tmp_path):
    cells = [Cell("I", 600.0, 1.0, 100), Cell("II", 900.0, 1.0, 100)]
    with pytest.raises(ConfigError, match=r"one intersection per evaluation, got \['I', 'II'\]"):
        evaluate_cells(cfg, "notl", None, cells, tmp_path, workers=1, log=lambda s: None)
    assert not any(tmp_path.iterdir())  # refused before any scenario was built
