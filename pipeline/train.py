"""Stage `train_*`: the training runs of one cell, one per training seed (`train.seeds`), in one
process (PyTorch's import and the update's compilation are paid once per cell, not per seed).
Run s<seed> trains in <--state>/s<seed> (its resumable state: checkpoint.pt, with the optimizer
and any replay buffer; not a DVC output, not in git) and ships its policy as <--out>/s<seed>.pt
(the weights, kept in git) and its log as <--logs>/s<seed>.csv. An unfinished run of the same
params resumes (an interrupted `dvc repro` goes on where it stopped); a finished run, or one
of other params, trains again from the start. Training episodes build their networks and
seeded demand in a private temporary folder."""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

from hgrl import checkpoint, config
from hgrl.atomic import atomic_write
from hgrl.cli import train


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
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        seeds = config.load(args.params).train.seeds
    except config.ConfigError as err:
        print(f"error: stage train: {err}", file=sys.stderr)
        return 2
    common = ["--method", args.method, "--intersection", args.intersection, "--penetration", args.penetration]
    with tempfile.TemporaryDirectory(prefix="hgrl-train-") as tmp:
        for seed in seeds:
            run = args.state / f"s{seed}"
            _fresh_or_resumable(run)
            code = train.main(
                [*common, "--seed", str(seed), "--out", str(run), "--params", args.params, "--scenario-dir", tmp]
            )
            if code == 2 and run.exists():  # an unfinished run of other params: start this one afresh
                print(f"{run}: an unfinished run of other params; training from the start", flush=True)
                shutil.rmtree(run)
                code = train.main(
                    [*common, "--seed", str(seed), "--out", str(run), "--params", args.params, "--scenario-dir", tmp]
                )
            if code:
                return code
            _copy(run / checkpoint.POLICY_FILE, args.out / f"s{seed}.pt")
            _copy(run / checkpoint.LOG_FILE, args.logs / f"s{seed}.csv")
    return 0


if __name__ == "__main__":
    sys.exit(main())
