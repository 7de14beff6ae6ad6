"""Stage `train_*`: the training runs of one cell, one per training seed (`train.seeds`), in one
process (PyTorch's import and the update's compilation are paid once per cell, not per seed):
run s<seed> into <--out>/s<seed> (checkpoint.pt + train_log.csv), its log copied to
<--logs>/s<seed>.csv (kept in git). Training episodes build their networks and seeded demand
in a private temporary folder."""

from __future__ import annotations

import argparse
import shutil
import sys
import tempfile
from pathlib import Path

from hgrl import checkpoint, config
from hgrl.atomic import atomic_write
from hgrl.cli import train


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m pipeline.train", description=__doc__)
    p.add_argument("--method", required=True)
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", required=True)
    p.add_argument("--out", type=Path, required=True, help="the cell's model folder")
    p.add_argument("--logs", type=Path, required=True, help="the cell's folder of training logs")
    p.add_argument("--params", default="params.yaml")
    args = p.parse_args(argv)
    try:
        seeds = config.load(args.params).train.seeds
    except config.ConfigError as err:
        print(f"error: stage train: {err}", file=sys.stderr)
        return 2
    common = ["--method", args.method, "--intersection", args.intersection, "--penetration", args.penetration]
    with tempfile.TemporaryDirectory(prefix="hgrl-train-") as tmp:
        for seed in seeds:
            run = args.out / f"s{seed}"
            code = train.main(
                [*common, "--seed", str(seed), "--out", str(run), "--params", args.params, "--scenario-dir", tmp]
            )
            if code:
                return code
            log = run / checkpoint.LOG_FILE
            atomic_write(args.logs / f"s{seed}.csv", lambda dst, src=log: shutil.copyfile(src, dst))
    return 0


if __name__ == "__main__":
    sys.exit(main())
