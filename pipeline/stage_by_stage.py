"""The study stage by stage: `python -m pipeline.stage_by_stage [--only PATTERN ...] [--commit]`
goes through the stages of dvc.yaml (or of the stage file given) in DVC's order, one `dvc repro
--single-item` each (DVC skips a stage that is up to date), and for every stage that ran
appends a time-stamped line to data/stage_times.tsv (stage, start and end in UTC, seconds, the
machine) and writes its output to data/stage_logs/<stage>.log. With --commit each stage's
outputs and lock entry are committed to git as soon as it ends, so a run that spans several
sittings (or a machine that is taken away) loses at most the stage under way: the next
call goes on with the stages still to run (a training stage resumes its seeds' checkpoints
where they are still on the machine). With --force every stage runs, up to date or not (the
study from nothing). Before each stage it prints where the run is: "stage k of N", the stage's
time in its latest line of data/stage_times.tsv, and the committed times of the stages still to
go through (an upper bound: DVC skips those that are up to date). Stops at the first stage that
fails."""

from __future__ import annotations

import argparse
import fnmatch
import os
import socket
import subprocess
import sys
import time
from datetime import UTC, datetime
from pathlib import Path

from hgrl.cli.scaleout import read_times, stage_log_name
from pipeline.first_look import stages_run

TIMES = Path("data/stage_times.tsv")
LOGS = Path("data/stage_logs")  # each stage's output, its latest run (hgrl/cli/scaleout.py reads the trainings')
HEADER = "stage\tstart_utc\tend_utc\tseconds\thost\n"


def _dvc(*args: str, capture: bool = False) -> subprocess.CompletedProcess:
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    return subprocess.run([sys.executable, "-m", "dvc", *args], env=env, text=True, capture_output=capture)


def in_order(target: str | None) -> list[str]:
    """Every stage of the graph, in the order `dvc repro` runs them."""
    done = _dvc("repro", "--dry", "--force", *([target] if target else []), capture=True)
    if done.returncode != 0:
        raise SystemExit(f"error: dvc repro --dry failed:\n{done.stderr}")
    return stages_run(done.stdout)


def repro(stage: str, force: bool = False) -> tuple[int, bool, str]:
    """`dvc repro --single-item [--force] stage`, its output passed through: (exit code, whether it ran, the output)."""
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    cmd = [sys.executable, "-m", "dvc", "repro", "--single-item", *(["--force"] if force else []), stage]
    ran, lines = False, []
    with subprocess.Popen(cmd, env=env, text=True, stdout=subprocess.PIPE, stderr=subprocess.STDOUT) as proc:
        for line in proc.stdout:
            print(line, end="", flush=True)
            lines.append(line)
            ran = ran or line.startswith("Running stage ")
    return proc.returncode, ran, "".join(lines)


def committed_times(path: Path = TIMES) -> dict[str, float]:
    """Each stage's seconds in its latest line of data/stage_times.tsv (none where it has no line)."""
    return read_times(path) if path.exists() else {}


def _clock(seconds: float) -> str:
    minutes = round(seconds / 60)
    return f"{minutes // 60} h {minutes % 60:02d} min" if minutes >= 60 else f"{minutes} min"


def progress(k: int, stages: list[str], times: dict[str, float]) -> str:
    """Where a run is before stage k (1-based) of `stages`: its committed time, and those of the stages from it on."""
    stage = stages[k - 1]
    last = f"{_clock(times[stage])} last time" if stage in times else "no committed time"
    ahead = stages[k - 1 :]
    known = [times[s] for s in ahead if s in times]
    left = f"at most {_clock(sum(known))} left by the committed times"
    if len(known) < len(ahead):
        left += f" ({len(ahead) - len(known)} of the {len(ahead)} stages without one)"
    return f"stage {k} of {len(stages)}: {stage} ({last}; {left})"


def _stamp() -> str:
    return datetime.now(UTC).strftime("%Y-%m-%dT%H:%M:%SZ")


def _commit(stage: str) -> None:
    locks = sorted(str(p) for p in Path("pipeline").glob("*/dvc.lock"))  # every stage group's lock file
    paths = [p for p in ("data", "dvc.lock", *locks) if Path(p).exists()]
    subprocess.run(["git", "add", "-A", *paths], check=True)
    staged = subprocess.run(["git", "diff", "--cached", "--quiet"])
    if staged.returncode != 0:
        subprocess.run(["git", "commit", "-q", "-m", f"Stage {stage}: its outputs and lock entry"], check=True)


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.stage_by_stage` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.stage_by_stage", description=__doc__)
    p.add_argument("target", nargs="?", help="a stage file (e.g. pipeline/robustness-study/dvc.yaml); default dvc.yaml")
    p.add_argument("--only", nargs="+", default=["*"], help="run only the stages matching these patterns")
    p.add_argument("--commit", action="store_true", help="commit each stage's outputs and lock entry to git")
    p.add_argument("--force", action="store_true", help="run every stage, up to date or not (the study from nothing)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    stages = [s for s in in_order(args.target) if any(fnmatch.fnmatch(s, pat) for pat in args.only)]
    print(f"{len(stages)} stages to go through: {' '.join(stages)}", flush=True)
    if not TIMES.exists():
        TIMES.parent.mkdir(parents=True, exist_ok=True)
        TIMES.write_text(HEADER)
    times = committed_times()
    for k, stage in enumerate(stages, 1):
        start, t0 = _stamp(), time.perf_counter()
        print(f"{start} {progress(k, stages, times)}", flush=True)
        code, ran, output = repro(stage, args.force)
        seconds = time.perf_counter() - t0
        if code == 0 and not ran:
            print(f"{stage}: up to date", flush=True)
            continue
        if code != 0:
            print(f"error: stage {stage} failed (exit {code}) after {seconds:.0f} s", file=sys.stderr)
            return code
        with TIMES.open("a") as f:
            f.write(f"{stage}\t{start}\t{_stamp()}\t{seconds:.0f}\t{socket.gethostname()}\n")
        print(f"{stage}: {_clock(seconds)} ({seconds:.0f} s)", flush=True)
        LOGS.mkdir(parents=True, exist_ok=True)
        (LOGS / stage_log_name(stage)).write_text(f"{start} {stage}\n{output}")
        if args.commit:
            _commit(stage)
    return 0


if __name__ == "__main__":
    sys.exit(main())
