"""Stage `curves`: every training run's curves (mean agent reward, policy entropy, training
travel time per update) logged with DVCLive, DVC's own logger, from the training logs the
training stages keep in git (`data/logs/<cell>/s<seed>.csv`, written during training): one
DVCLive folder whose step is the update and whose metrics are named `<run>/<curve>`, so that
`dvc exp show` lists each run's final values and `dvc plots diff` draws each run's curves
across experiments. A stage of its own, so adding or changing it never re-runs a training."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

from hgrl.config import ConfigError
from hgrl.tables import TRAINING_COLUMNS, read_logs
from pipeline.common import run_stage

CURVES = {src: dst for src, dst in TRAINING_COLUMNS.items() if dst != "plateau"}


def log_curves(runs: dict[str, pd.DataFrame], out: Path) -> None:
    from dvclive import Live  # noqa: PLC0415  (start-up cost: DVCLive imports DVC)

    steps = max(len(log) for log in runs.values())
    with Live(dir=str(out), save_dvc_exp=False, dvcyaml=False, report=None) as live:
        for k in range(steps):
            for run, log in runs.items():
                if k >= len(log):
                    continue  # a run that ended earlier (at its plateau) leaves the later steps
                for src, name in CURVES.items():
                    value = float(log[src].iloc[k]) if src in log else math.nan
                    if math.isfinite(value):
                        live.log_metric(f"{run}/{name}", value)
            live.next_step()


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.curves` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.curves", description=__doc__)
    p.add_argument("--logs", type=Path, default=Path("data/logs"), help="folder of the cells' training logs")
    p.add_argument("--out", type=Path, default=Path("data/results/curves"))
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        runs = read_logs(args.logs)
        if not runs:
            raise ConfigError(f"--logs: no training logs in {args.logs}")
        log_curves(runs, args.out)
        print(f"wrote {args.out} ({len(runs)} runs)")

    return run_stage("curves", body)


if __name__ == "__main__":
    sys.exit(main())
