"""The estimate of the run's stage time on more cores (hgrl/cli/scaleout.py): a training stage's
output read for its lone updates, the model per stage kind, and the committed run read whole."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from hgrl.cli import scaleout
from hgrl.cli.scaleout import StageTime

ROOT = Path(__file__).resolve().parent.parent

STAGE_OUTPUT = """\
2026-12-21T21:33:09Z train_wang@I-0.8
Running stage 'train_wang@I-0.8':
s1: update 1/50 | episodes 2 | decisions 14406 | reward -0.553 | rollout 12.8 s update 14.0 s | left at most 21.8 min
s0: update 1/50 | episodes 2 | decisions 14996 | reward -0.544 | rollout 11.9 s update 15.7 s | left at most 22.5 min
s2: update 1/50 | episodes 2 | decisions 16058 | reward -0.558 | rollout 11.9 s update 17.0 s | left at most 23.6 min
s0: update 2/50 | episodes 4 | rollout 9.0 s update 6.0 s | left at most 20.0 min
s0: wrote data/runs/train/I-p0.8-wang/s0 (2 updates, plateau at update 2, 60 s)
s1: update 2/50 | episodes 4 | rollout 8.0 s update 6.0 s | left at most 20.0 min
s1: wrote data/runs/train/I-p0.8-wang/s1 (2 updates, plateau at update 2, 61 s)
s2: update 2/50 | episodes 4 | rollout 2.5 s update 4.0 s | left at most 20.0 min
s2: update 3/50 | episodes 6 | rollout 2.0 s update 3.5 s | left at most 20.0 min
s2: wrote data/runs/train/I-p0.8-wang/s2 (3 updates, plateau at update 3, 70 s)
"""


def test_a_training_stages_output_gives_its_first_and_its_lone_updates():
    first, lone = scaleout.read_training_log(STAGE_OUTPUT)
    assert first == pytest.approx((26.8 + 27.6 + 28.9) / 3)
    assert lone == pytest.approx((6.5, 5.5))  # s2's updates after s0 and s1 wrote their runs
    # one run trained alone: every update after the first is lone
    alone = "update 1/5 | rollout 3.0 s update 9.0 s |\nupdate 2/5 | rollout 2.0 s update 2.0 s |\n"
    assert scaleout.read_training_log(alone) == (12.0, (4.0,))
    assert scaleout.stage_log_name("pipeline/robustness-study/dvc.yaml:robustness_train@1.0") == (
        "robustness_train@1.0.log"
    )


def test_the_model_gives_the_measured_time_on_two_cores_and_the_slowest_run_alone_on_many():
    train = StageTime("train_wang@I-0.8", "train", 900.0, "wang I", (30, 40, 50), 25.0, (5.0,) * 10)
    lone = scaleout.lone_update_times([train])
    assert lone == {"wang I": 5.0}
    assert scaleout.estimate(train, 64, lone, 15.0) == pytest.approx(15 + 25 + 49 * 5.0)  # the slowest run alone
    assert scaleout.estimate(train, 2, lone, 15.0) == 900.0  # never below the work done here, spread
    assert scaleout.estimate(train, 4, lone, 15.0) == 450.0
    # a group without lone updates: the stage's own rate per run-update
    assert scaleout.estimate(train, 64, {}, 15.0) == pytest.approx(15 + 25 + 49 * 900 / 120)
    ev = StageTime("evaluate_hgrl@I-1.0", "evaluate", 155.0, episodes=27)
    episode = (155 - 15) / 14  # two at a time here
    assert scaleout.estimate(ev, 2, {}, 15.0) == pytest.approx(155.0)
    assert scaleout.estimate(ev, 16, {}, 15.0) == pytest.approx(15 + 2 * episode)
    assert scaleout.estimate(ev, 64, {}, 15.0) == pytest.approx(15 + episode)
    other = StageTime("tables", "other", 240.0)
    assert scaleout.estimate(other, 64, {}, 15.0) == 240.0


def test_the_committed_run_is_read_stage_by_stage():
    lock = yaml.safe_load((ROOT / "dvc.lock").read_text())
    times = scaleout.read_times(ROOT / "data/stage_times.tsv")
    stages = {s.stage: s for s in scaleout.stage_times(ROOT, lock, times)}
    assert stages and set(stages) <= set(times) & set(lock["stages"])
    hgrl = stages["train_hgrl@I-1.0"]
    assert hgrl.kind == "train" and hgrl.group == "hgrl I" and len(hgrl.updates) == 3
    assert all(u >= 20 for u in hgrl.updates) and not math.isnan(hgrl.first_update_s)
    resolver = stages["evaluate_resolver@I-1.0"]
    assert resolver.kind == "evaluate" and resolver.episodes == 9  # three demands x three evaluation seeds
    for s in stages.values():  # more cores never take longer
        assert scaleout.estimate(s, 64, {}, 15.0) <= scaleout.estimate(s, 16, {}, 15.0) <= s.seconds + 1e-9


def test_the_network_study_is_read_with_its_stage_file_prefix():
    lock = yaml.safe_load((ROOT / "pipeline/network-study/dvc.lock").read_text())
    times = scaleout.read_times(ROOT / "data/stage_times.tsv")
    prefix = "pipeline/network-study/dvc.yaml:"
    stages = {s.stage: s for s in scaleout.stage_times(ROOT, lock, times, prefix)}
    train = stages[prefix + "network_train@grid-1.0"]
    assert train.kind == "train" and train.group == "hgrl grid" and len(train.updates) == 3
    rule = stages[prefix + "network_rule@grid-resolver"]
    assert rule.kind == "evaluate" and rule.episodes == 6  # two demands x three evaluation seeds
    assert stages[prefix + "network_table"].kind == "other"


def test_the_convergence_benchmark_times_the_stage_groups_trainings():
    from hgrl.cli.bench import bench_convergence

    lock = ROOT / "pipeline/network-study/dvc.lock"
    rows = {r["stage"]: r for r in bench_convergence(ROOT, [lock], ROOT / "data/stage_times.tsv")}
    assert set(rows) == {f"network_train{m}@{n}-1.0" for m in ("", "_wang") for n in ("corridor", "grid")}
    times = scaleout.read_times(ROOT / "data/stage_times.tsv")
    for stage, r in rows.items():  # the seconds of its own line in data/stage_times.tsv
        assert r["seconds"] == int(times["pipeline/network-study/dvc.yaml:" + stage])
