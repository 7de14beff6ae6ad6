"""Stage `train_*`: the training runs of one cell, one per training seed (`train.seeds`).
Run s<seed> trains in <--state>/s<seed> (its resumable state: checkpoint.pt, with the optimizer
and any replay buffer; not a DVC output, not in git) and ships its policy as <--out>/s<seed>.pt
(the weights, kept in git) and its log as <--logs>/s<seed>.csv. An unfinished run of the same
params resumes (an interrupted `dvc repro` goes on where it stopped); a finished run, or one
of other params, trains again from the start. Training episodes build their networks and
seeded demand in a private temporary folder.

Where the method's update runs on one thread (`ppo.torch_threads`, Yan's too, and
`wang.torch_threads`: 1) and a run may last `OVERLAP_FROM` updates or more, its seeds train at
once, one process each (`--jobs`), so that one seed's rollout fills the core another seed's
update leaves idle. Each run is the same, byte for byte, as that seed trained alone (a run's
results depend on its seed and params only; tests/test_pipeline.py checks it). Where the update
uses several threads, the runs are short, or the episodes run on Ray, the seeds train one after
another in this process, which pays PyTorch's import and compilation once."""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from hgrl import checkpoint, config
from hgrl.atomic import atomic_write

_PRINT = threading.Lock()


def _fresh_or_resumable(run: Path) -> None:
    """Keep `run` only if it holds an unfinished run (the training refuses one of other params)."""
    try:
        finished = checkpoint.load(run).get("complete", False)
    except checkpoint.CheckpointError:
        finished = True  # nothing usable to resume
    if finished and run.exists():
        shutil.rmtree(run)


def _copy(src: Path, dst: Path) -> None:
    atomic_write(dst, lambda tmp: shutil.copyfile(src, tmp))


def update_threads(cfg: config.Config, method: str) -> int:
    """The threads of `method`'s update."""
    return cfg.wang.torch_threads if method == "wang" else cfg.ppo.torch_threads  # Yan's too: ppo.torch_threads


# Below this cap, compiling the update in each seed's process costs more than the overlap saves
# (one update of a smoke run: three seeds at once 70 s, one after another 50 s).
OVERLAP_FROM = 20


def default_jobs(cfg: config.Config, method: str) -> int:
    """The seeds trained at once: all of them where the update leaves cores idle, else one."""
    cap = {"wang": cfg.wang.max_iterations, "yan": cfg.yan.max_iterations}.get(method, cfg.ppo.max_iterations)
    if cfg.runtime.backend != "local" or update_threads(cfg, method) > 1 or cap < OVERLAP_FROM:
        return 1
    return len(cfg.train.seeds)


def _in_process(argv: list[str]) -> int:
    from hgrl.cli import train  # noqa: PLC0415 (torch and PyG: only where the runs train in this process)

    return train.main(argv)


def run_module(argv: list[str], prefix: str, module: str = "hgrl.cli.train") -> int:
    """`python -m <module> argv`, its output lines printed with `prefix`."""
    proc = subprocess.Popen(
        [sys.executable, "-m", module, *argv],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        bufsize=1,
    )
    try:
        assert proc.stdout is not None
        for line in proc.stdout:
            with _PRINT:
                print(f"{prefix}{line}", end="", flush=True)
        return proc.wait()
    finally:
        if proc.poll() is None:  # this stage was interrupted: so is the run (it resumes)
            proc.terminate()
            proc.wait()


def _train_seed(args: argparse.Namespace, seed: int, scenario_dir: Path, separate: bool) -> int:
    argv = [
        *("--method", args.method, "--intersection", args.intersection, "--penetration", args.penetration),
        *("--seed", str(seed), "--params", args.params, "--scenario-dir", str(scenario_dir)),
    ]
    return train_seed(args, seed, argv, (lambda a: run_module(a, f"s{seed}: ")) if separate else _in_process)


def train_seed(args: argparse.Namespace, seed: int, argv: list[str], run_cli: Callable[[list[str]], int]) -> int:
    """One seed's run into <args.state>/s<seed> by `run_cli(argv + ["--out", run])` (a training
    command line's main, in this process or a subprocess), fresh or resumed; its policy file and
    log copied to <args.out> and <args.logs>."""
    run = args.state / f"s{seed}"
    _fresh_or_resumable(run)
    argv = [*argv, "--out", str(run)]
    train = lambda: run_cli(argv)  # noqa: E731
    code = train()
    if code == 2 and run.exists():  # an unfinished run of other params: start this one afresh
        print(f"{run}: an unfinished run of other params; training from the start", flush=True)
        shutil.rmtree(run)
        code = train()
    if code == 0:
        _copy(run / checkpoint.POLICY_FILE, args.out / f"s{seed}.pt")
        _copy(run / checkpoint.LOG_FILE, args.logs / f"s{seed}.csv")
    return code


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.train` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.train", description=__doc__)
    p.add_argument("--method", required=True)
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", required=True)
    p.add_argument("--out", type=Path, required=True, help="the cell's folder of policy files")
    p.add_argument("--logs", type=Path, required=True, help="the cell's folder of training logs")
    p.add_argument("--state", type=Path, required=True, help="the cell's folder of resumable training states")
    p.add_argument("--params", default="params.yaml")
    p.add_argument(
        "--jobs", type=int, default=None, help="seeds trained at once (default: all where the update is one thread)"
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config.load(args.params)
    except config.ConfigError as err:
        print(f"error: stage train: {err}", file=sys.stderr)
        return 2
    if args.jobs is not None and args.jobs < 1:
        print(f"error: stage train: --jobs must be >= 1, got {args.jobs}", file=sys.stderr)
        return 2
    seeds = cfg.train.seeds
    jobs = min(args.jobs or default_jobs(cfg, args.method), len(seeds))
    return train_seeds(seeds, jobs, lambda s, scenario_dir, separate: _train_seed(args, s, scenario_dir, separate))


def train_seeds(seeds, jobs: int, train_one: Callable[[int, Path, bool], int]) -> int:
    """`train_one(seed, scenario_dir, separate)` for every seed: one after another in this process
    (`jobs` 1), else `jobs` at once, each in its own process and scenario folder; the first failure's code."""
    with tempfile.TemporaryDirectory(prefix="hgrl-train-") as tmp:
        if jobs == 1:
            for seed in seeds:
                if code := train_one(seed, Path(tmp), False):
                    return code
            return 0
        with ThreadPoolExecutor(jobs) as pool:
            codes = list(pool.map(lambda s: train_one(s, Path(tmp) / f"s{s}", True), seeds))
    return next((c for c in codes if c), 0)


if __name__ == "__main__":
    sys.exit(main())
