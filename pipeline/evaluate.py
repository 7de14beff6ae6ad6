"""Stage `evaluate_*`: one controller on every cell the study evaluates it on (all evaluation
seeds), episodes spread over `eval.workers` processes; per-episode rows as CSV. A learned
controller is evaluated once per training run of its cell (<--checkpoint>/s<seed>.pt for every
seed of `train.seeds`), its rows tagged with `train_seed`. With --metrics, the cell's metrics
(the tables' value of every tracked metric at each of its demands, keyed as metrics.json) as
JSON: a DVC metrics file, so that `dvc metrics diff` shows one cell's change without the tables."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from hgrl import config
from hgrl.atomic import atomic_write
from hgrl.config import ConfigError
from hgrl.evaluation import Job, evaluate_jobs
from hgrl.methods import CONTROLLERS, LEARNED
from hgrl.study import read_order, study_cells
from hgrl.tables import flat_metrics
from pipeline.common import run_stage

# The controllers run under the passing order select_order chose for their cell.
ORDERED = ("resolver_best", "order_planner")


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.evaluate` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.evaluate", description=__doc__)
    p.add_argument("--controller", required=True, help=f"one of {', '.join(CONTROLLERS)}")
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument(
        "--checkpoint",
        type=Path,
        default=None,
        help="the cell's folder of policy files (s<seed>.pt) of a learned controller",
    )
    p.add_argument(
        "--order",
        type=Path,
        default=None,
        help="resolver_best, order_planner: the select_order file of its cell (its passing order)",
    )
    p.add_argument("--out", type=Path, required=True, help="per-episode CSV")
    p.add_argument("--metrics", type=Path, default=None, help="the cell's metrics JSON (a DVC metrics file)")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/scenarios")
    return p


def write_cell_metrics(rows, path: Path) -> None:
    """The cell's metrics JSON: `tables.flat_metrics` of its rows (the tables' IQM over runs x seeds)."""
    text = json.dumps(flat_metrics(rows), indent=1) + "\n"
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        if args.controller not in CONTROLLERS:
            raise ConfigError(f"--controller: unknown controller {args.controller!r}")
        if (args.controller in LEARNED) != (args.checkpoint is not None):
            raise ConfigError("--checkpoint: given for, and only for, a learned controller")
        if (args.controller in ORDERED) != (args.order is not None):
            raise ConfigError(f"--order: given for, and only for, the controllers {', '.join(ORDERED)}")
        cfg = config.load(args.params)
        if args.order is not None:
            cfg = cfg.replace("resolver", order=read_order(args.order))
        cells = study_cells(cfg, args.controller, args.intersection, args.penetration)
        runs = [None] if args.checkpoint is None else [args.checkpoint / f"s{s}.pt" for s in cfg.train.seeds]
        jobs = [Job(cfg, args.controller, run, cell) for run in runs for cell in cells]
        rows = evaluate_jobs(jobs, args.scenario_dir, cfg.eval.workers, log=lambda s: print(s, flush=True))
        rows["scale"] = cfg.scale
        if args.order is not None:
            rows["resolver_order"] = cfg.resolver.order  # the passing order chosen for the cell
        atomic_write(args.out, lambda tmp: rows.to_csv(tmp, index=False))
        print(f"wrote {args.out} ({len(rows)} episodes)")
        if args.metrics is not None:
            write_cell_metrics(rows, args.metrics)
            print(f"wrote {args.metrics}")

    return run_stage("evaluate", body)


if __name__ == "__main__":
    sys.exit(main())
