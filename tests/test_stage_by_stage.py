"""pipeline.stage_by_stage on a scratch git + DVC project of two chained stages: each stage run
alone in DVC's order, time-stamped, its output kept, committed with its lock entry; a second call
runs nothing."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
IDENTITY = {k: "t" for k in ("GIT_AUTHOR_NAME", "GIT_COMMITTER_NAME")} | {
    k: "t@t" for k in ("GIT_AUTHOR_EMAIL", "GIT_COMMITTER_EMAIL")
}
ENV = {**os.environ, **IDENTITY, "DVC_NO_ANALYTICS": "1", "PYTHONPATH": str(ROOT)}
DVC_YAML = """\
stages:
  first:
    cmd: python -c "open('data/a.txt', 'w').write('a')"
    outs:
      - data/a.txt:
          cache: false
  second:
    cmd: python -c "open('data/b.txt', 'w').write(open('data/a.txt').read() + 'b')"
    deps: [data/a.txt]
    outs:
      - data/b.txt:
          cache: false
  third:
    cmd: python -c "open('data/c.txt', 'w').write('c')"
    outs:
      - data/c.txt:
          cache: false
"""


def run(cwd: Path, *args: str) -> subprocess.CompletedProcess:
    done = subprocess.run(args, cwd=cwd, env=ENV, capture_output=True, text=True)
    assert done.returncode == 0, f"{args}: {done.stdout}\n{done.stderr}"
    return done


def test_stages_run_one_by_one_in_order_each_committed(tmp_path):
    repo = tmp_path / "repo"
    (repo / "data").mkdir(parents=True)
    run(repo, "git", "init", "-q")
    run(repo, sys.executable, "-m", "dvc", "init", "-q")
    (repo / "dvc.yaml").write_text(DVC_YAML)
    run(repo, "git", "add", "-A")
    run(repo, "git", "commit", "-q", "-m", "pipeline")
    study = (sys.executable, "-m", "pipeline.stage_by_stage")
    run(repo, *study, "--only", "first", "second", "--commit")
    assert (repo / "data" / "b.txt").read_text() == "ab" and not (repo / "data" / "c.txt").exists()  # --only
    lines = (repo / "data" / "stage_times.tsv").read_text().splitlines()
    assert lines[0].split("\t") == ["stage", "start_utc", "end_utc", "seconds", "host"]
    assert [line.split("\t")[0] for line in lines[1:]] == ["first", "second"]  # DVC's order
    output = (repo / "data" / "stage_logs" / "second.log").read_text().splitlines()  # the stage's own output
    assert output[0] == f"{lines[2].split(chr(9))[1]} second" and "Running stage 'second':" in output
    assert sorted(p.name for p in (repo / "data" / "stage_logs").iterdir()) == ["first.log", "second.log"]
    log = run(repo, "git", "log", "--format=%s").stdout.splitlines()
    assert log == ["Stage second: its outputs and lock entry", "Stage first: its outputs and lock entry", "pipeline"]
    assert run(repo, "git", "status", "--porcelain").stdout == ""  # each stage committed with its outputs
    status = run(repo, sys.executable, "-m", "dvc", "status", "first", "second").stdout
    assert "changed" not in status and "modified" not in status
    again = run(repo, *study, "--only", "first", "second")  # nothing of them left to run
    assert (
        "Running stage" not in again.stdout and len((repo / "data" / "stage_times.tsv").read_text().splitlines()) == 3
    )
    assert "stage 2 of 2: second (0 min last time; at most 0 min left by the committed times)" in again.stdout
    assert "second: up to date" in again.stdout
    third = run(repo, *study, "--only", "thi*")
    assert third.stdout.startswith("1 stages to go through: third")
    assert (
        "stage 1 of 1: third (no committed time; at most 0 min left by the committed times (1 of the 1" in third.stdout
    )
    assert (repo / "data" / "c.txt").read_text() == "c"
    forced = run(repo, *study, "--only", "first", "--force")  # up to date, and run again
    assert "Running stage 'first'" in forced.stdout
    assert [line.split("\t")[0] for line in (repo / "data" / "stage_times.tsv").read_text().splitlines()[1:]] == [
        "first",
        "second",
        "third",
        "first",
    ]


def test_progress_counts_the_stages_and_sums_the_committed_times_still_ahead(tmp_path):
    from pipeline.stage_by_stage import committed_times, progress

    tsv = tmp_path / "stage_times.tsv"
    tsv.write_text(
        "stage\tstart_utc\tend_utc\tseconds\thost\n"
        "a\t-\t-\t600\th\nb\t-\t-\t9000\th\nb\t-\t-\t3000\th\n"  # b's latest line counts
    )
    times = committed_times(tsv)
    assert times == {"a": 600.0, "b": 3000.0}
    stages = ["a", "b", "c"]
    assert progress(1, stages, times) == (
        "stage 1 of 3: a (10 min last time; at most 1 h 00 min left by the committed times"
        " (1 of the 3 stages without one))"
    )
    assert progress(2, stages, times).startswith("stage 2 of 3: b (50 min last time; at most 50 min left")
    assert progress(3, stages, times) == (
        "stage 3 of 3: c (no committed time; at most 0 min left by the committed times (1 of the 1 stages without one))"
    )
    assert committed_times(tmp_path / "none.tsv") == {}
