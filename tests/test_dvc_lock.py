"""The committed dvc.lock files match the checkout: `dvc status` of every stage file finds no stage
out of date but the trainings that the faster learner (issue 51) left to the next full run, and
those only for the learner's own code. A stage re-locked by `dvc commit` on a changed file, or an
output edited by hand, fails here."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from fnmatch import fnmatch
from pathlib import Path

from hgrl import config
from pipeline import robustness

ROOT = Path(__file__).resolve().parent.parent
# Out of date on purpose until the study's next full run regenerates them: the compiled kernels of
# the learner sum in another order, so these trainings' committed logs do not repeat (docs/benchmarks.md).
TRAININGS = (
    "train_*",
    "pipeline/robustness-study/dvc.yaml:robustness_train@*",
    "pipeline/yan-study/dvc.yaml:train_yan_ppo@*",
    "pipeline/variants-study/dvc.yaml:train_*",
    "pipeline/order-study/dvc.yaml:train_*",
    "pipeline/network-study/dvc.yaml:network_train@*",
    "pipeline/network-study/dvc.yaml:network_train_wang@*",
)
LEARNER = {
    "hgrl/graph.py",
    "hgrl/model.py",
    "hgrl/learn/dqn.py",
    "hgrl/learn/ppo.py",
    "hgrl/learn/rollout.py",
    "hgrl/learn/split.py",
    "hgrl/learn/yan_ppo.py",
}


def test_every_stage_is_up_to_date_but_the_trainings_the_learner_changed():
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    done = subprocess.run(
        [sys.executable, "-m", "dvc", "status", "--json"], cwd=ROOT, env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    stale = json.loads(done.stdout)
    other = {s: why for s, why in stale.items() if not any(fnmatch(s, p) for p in TRAININGS)}
    assert other == {}
    for stage, why in stale.items():
        assert why == [{"changed deps": {f: "modified" for f in why[0]["changed deps"]}}], (stage, why)
        assert set(why[0]["changed deps"]) <= LEARNER, (stage, why)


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
