"""The default run's stage time on more cores, estimated from what the run measured on this one
(`python -m hgrl.cli.bench cores`). Nothing here runs a stage; it reads the committed run:
each stage's seconds (`data/stage_times.tsv`, its latest line), its output in
`data/stage_logs/` (a training's per-update rollout and update times, printed as it trained)
and its outputs named in dvc.lock (a training's logs, an evaluation's rows).

The model, per stage, on `cores` cores with the worker counts raised to match (`eval.workers`,
or Ray actors; results do not depend on them):
- a training stage trains its seeds at once, one process each, and an update's rollout is
  `ppo.episodes_per_update` episodes (2), so a run uses about three cores: with cores to spare
  the stage lasts as long as its slowest run alone, start + first update + each further update
  at the time an update took here while that run was the only one left (its "lone" updates).
  It is never shorter than the work it did here spread over the cores;
- an evaluation stage spreads its episodes over the cores: start + rounds of episodes, an
  episode taking what the stage's episodes took here on average (two at a time);
- every other stage (scenarios, tables, curves, record) runs as here.
DVC runs the stages one after another, so the sum over stages is the run's time."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

CORES_HERE = 2
_UPDATE = re.compile(r"^(?:s(\d+): )?update (\d+)/\d+ .*\| rollout ([\d.]+) s update ([\d.]+) s")
_WROTE = re.compile(r"^(?:s(\d+): )?wrote ")
_CELL = re.compile(r"([^/]+)-p[\d.]+-([^/]+)$")  # a training's logs folder: <intersection>-p<penetration>-<method>


@dataclass(frozen=True)
class StageTime:
    stage: str
    kind: str  # train | evaluate | other
    seconds: float  # measured here, on CORES_HERE cores
    group: str = ""  # a training's method and intersection (its lone update time is pooled over the group)
    updates: tuple[int, ...] = ()  # a training's updates per run
    first_update_s: float = math.nan  # a training's first update (start-up of its workers, compilation)
    lone_update_s: tuple[float, ...] = ()  # a training's updates timed while one run was left
    episodes: int = 0  # an evaluation's episodes


def stage_log_name(stage: str) -> str:
    """The file of a stage's output in data/stage_logs/ (a stage of another stage file: its name after the ':')."""
    return stage.rpartition(":")[2] + ".log"


def read_training_log(text: str) -> tuple[float, tuple[float, ...]]:
    """(the first update's mean time, the updates timed while one run was left) of a training stage's output."""
    seeds, finished, first, lone = set(), set(), [], []
    for line in text.splitlines():
        if m := _UPDATE.match(line):
            seed = int(m.group(1) or 0)
            seeds.add(seed)
            took = float(m.group(3)) + float(m.group(4))
            if m.group(2) == "1":
                first.append(took)
            elif len(seeds) - len(finished) == 1:
                lone.append(took)
        elif m := _WROTE.match(line):
            finished.add(int(m.group(1) or 0))
    return (sum(first) / len(first) if first else math.nan), tuple(lone)


def stage_times(root: Path, lock: dict, times: dict[str, float], prefix: str = "") -> list[StageTime]:
    """Every stage of `lock` timed in `times`, with what its estimate needs; `prefix` is how
    data/stage_times.tsv names the stages of another stage file (`pipeline/robustness-study/dvc.yaml:`)."""
    import pandas as pd  # noqa: PLC0415  (start-up cost: only this estimate reads tables)

    out = []
    for name, entry in lock.get("stages", {}).items():
        stage = prefix + name
        if stage not in times:
            continue
        cmd = entry.get("cmd", "")
        paths = [o["path"] for o in entry.get("outs", [])]
        if re.search(r" -m pipeline\.(train|robustness train|network train) ", cmd):
            logs = [root / p for p in paths if "/logs/" in p]
            runs = sorted(logs[0].glob("s*.csv"), key=lambda f: int(f.stem[1:])) if logs else []
            updates = tuple(int(pd.read_csv(f)["iteration"].iloc[-1]) for f in runs)
            log = root / "data/stage_logs" / stage_log_name(stage)
            first, lone = read_training_log(log.read_text()) if log.exists() else (math.nan, ())
            cell = _CELL.search(logs[0].name) if logs else None
            group = f"{cell.group(2)} {cell.group(1)}" if cell else stage
            out.append(StageTime(stage, "train", times[stage], group, updates, first, lone))
        elif re.search(r" -m pipeline\.(evaluate|robustness evaluate|robustness trained|network evaluate) ", cmd):
            rows = [root / p for p in paths if p.endswith(".csv")]
            episodes = sum(len(pd.read_csv(f)) for f in rows if f.exists())
            out.append(StageTime(stage, "evaluate", times[stage], episodes=episodes))
        else:
            out.append(StageTime(stage, "other", times[stage]))
    return out


def lone_update_times(stages: list[StageTime], at_least: int = 3) -> dict[str, float]:
    """A training group's time per update with one run left: the mean over its stages' lone updates."""
    pooled: dict[str, list[float]] = {}
    for s in stages:
        if s.kind == "train" and len(s.lone_update_s) >= 1:
            pooled.setdefault(s.group, []).extend(s.lone_update_s)
    return {g: sum(v) / len(v) for g, v in pooled.items() if len(v) >= at_least}


def estimate(s: StageTime, cores: int, lone: dict[str, float], start_s: float) -> float:
    """`s`'s wall time on `cores` cores by the model of this module."""
    spread = s.seconds * CORES_HERE / cores  # the work done here, over the cores
    start_s = min(start_s, s.seconds)  # a stage shorter than a worker's start-up started in less
    if s.kind == "train" and s.updates:
        per = lone.get(s.group, s.seconds / sum(s.updates))  # no lone update: the stage's own rate
        first = s.first_update_s if not math.isnan(s.first_update_s) else per
        return max(spread, start_s + first + (max(s.updates) - 1) * per)
    if s.kind == "evaluate" and s.episodes:
        episode = max(s.seconds - start_s, 0.0) / math.ceil(s.episodes / CORES_HERE)
        return max(spread, start_s + math.ceil(s.episodes / cores) * episode)
    return s.seconds


def read_times(tsv: Path) -> dict[str, float]:
    """Each stage's seconds in data/stage_times.tsv, its latest line (a stage run again replaces its earlier time)."""
    times = {}
    for line in tsv.read_text().splitlines()[1:]:
        stage, _start, _end, seconds, *_ = line.split("\t")
        times[stage] = float(seconds)
    return times
