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

ROOT = Path(__file__).resolve().parent.parent
# Out of date on purpose until the study's next full run regenerates them: the compiled kernels of
# the learner sum in another order, so these trainings' committed logs do not repeat (docs/benchmarks.md).
TRAININGS = (
    "train_*",
    "pipeline/robustness-study/dvc.yaml:robustness_train@*",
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
