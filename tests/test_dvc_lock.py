"""The committed dvc.lock files match the checkout: `dvc status` finds the default graph (dvc.yaml)
up to date, and in the stage groups only the stages that read what the study's re-run under the
plateau test of issue 54 changed (its learner and plateau code, its `train` and `ppo` params, the
default graph's policies, logs and evaluation rows), until the groups' own re-run. A stage
re-locked by `dvc commit` on a changed file, an output edited by hand, or a group stale for any
other reason fails here."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

from hgrl import config
from pipeline import robustness

ROOT = Path(__file__).resolve().parent.parent
# What the default graph's re-run changed, which the groups' stages read until their own re-run:
# the code of the learners and the plateau test, and their shared episode and SUMO start-up code ...
CHANGED_CODE = {
    "hgrl/config.py",
    "hgrl/env/core.py",
    "hgrl/episode.py",
    "hgrl/graph.py",
    "hgrl/model.py",
    "hgrl/sim.py",
    "hgrl/learn/dagger.py",
    "hgrl/learn/dqn.py",
    "hgrl/learn/plateau.py",
    "hgrl/learn/ppo.py",
    "hgrl/learn/reinforce.py",
    "hgrl/learn/rollout.py",
    "hgrl/learn/split.py",
    "hgrl/learn/yan_ppo.py",
    "hgrl/network/env.py",
    "hgrl/network/episode.py",
    "hgrl/network/learn.py",
    "pipeline/cap_study.py",
}
# Changed since, each shown results-preserving and re-locked by `dvc commit` wherever a stage was
# otherwise up to date: the interquartile mean computed without scipy.stats (tests/test_stats.py,
# bit for bit; every committed metrics file and table rewritten to the same bytes), and the PyG
# version in a training's metadata read without importing PyG first (the same string).
RESULTS_PRESERVING = {"hgrl/stats.py", "hgrl/learn/train.py"}
CHANGED_PARAMS = {"train", "ppo"}  # the plateau test's keys and PPO's cap
DEFAULT_OUTPUTS = ("data/policies", "data/logs", "data/eval")  # ... and the default graph's outputs they read


def _status() -> dict:
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "dvc", "status", "--json"], cwd=ROOT, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout)


def test_the_default_graph_is_up_to_date_and_a_group_waits_only_on_what_its_re_run_changed():
    stale = _status()
    assert sorted(s for s in stale if ":" not in s) == []  # every stage of dvc.yaml
    for stage, why in stale.items():
        assert len(why) == 1 and set(why[0]) == {"changed deps"}, (stage, why)
        for dep, change in why[0]["changed deps"].items():
            if dep == "params.yaml":
                assert set(change) <= CHANGED_PARAMS, (stage, change)
            else:
                assert change == "modified", (stage, dep, change)
                assert dep in CHANGED_CODE | RESULTS_PRESERVING or dep.startswith(DEFAULT_OUTPUTS), (stage, dep)
    # the rule stages the groups hold were re-locked by `dvc commit` (their rows do not change with
    # the learner: two of them re-ran to the same bytes); none of them is pending
    rules = ("network_rule@", "network_scenarios", "evaluate_planner@", "evaluate_order_planner@")
    assert [s for s in stale if s.split(":")[1].startswith(rules)] == []


def test_the_robustness_evaluations_read_only_the_policies_of_their_learned_controllers(monkeypatch):
    """Why a change to the rest of data/policies (a group's policies moved out of it) re-locks the
    robustness evaluations by `dvc commit`: their jobs read hgrl's and wang's policy files alone, so
    their rows cannot change with the others."""
    cfg = config.load(ROOT / "params.yaml")
    r = cfg.robustness
    allowed = {
        ROOT / "data/policies" / f"{r.intersection}-p{p}-{m}" / f"s{s}.pt"
        for p in r.penetrations
        for m in r.learned
        for s in cfg.train.seeds
    }
    read = set()
    # the jobs `evaluate` hands to its episodes (`_evaluate`), taken before any episode runs
    monkeypatch.setattr(robustness, "_evaluate", lambda groups, scn: groups)
    for fault in robustness.faults_of(cfg):
        for _, _, jobs in robustness.evaluate(cfg, fault, ROOT / "data/policies", "data/scenarios"):
            read |= {j.checkpoint for j in jobs if j.checkpoint is not None}
    assert read == allowed and all(f.is_file() for f in read)
