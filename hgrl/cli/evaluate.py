"""Evaluate controllers on one intersection and penetration over demands and seeds: a per-episode
CSV and the summary (IQM and 95 % bootstrap interval per cell) printed."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

import pandas as pd

from hgrl import config, scenario
from hgrl.atomic import atomic_write
from hgrl.config import ConfigError
from hgrl.controllers import make_controller
from hgrl.env.lookahead import LookaheadFailed
from hgrl.episode import run_episode
from hgrl.evaluation import summarize
from hgrl.methods import CONTROLLERS, LEARNED
from hgrl.metrics import SUMMARY_METRICS, TABLE_METRICS


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.evaluate` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m hgrl.cli.evaluate", description=__doc__)
    p.add_argument("--controllers", nargs="+", required=True, help=f"of {', '.join(CONTROLLERS)}")
    p.add_argument(
        "--checkpoint",
        type=Path,
        action="append",
        default=[],
        help="policy file or run folder of a learned controller (once per learned controller, in order)",
    )
    p.add_argument("--intersection", required=True)
    p.add_argument("--demands", type=float, nargs="+", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument("--seeds", type=int, nargs="+", required=True)
    p.add_argument("--out", type=Path, required=True, help="per-episode CSV")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default=scenario.ONE_OFF_DIR)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        for d in args.demands:
            config.check_demand(d, "--demands")
        learned = [c for c in args.controllers if c in LEARNED]
        if len(learned) != len(args.checkpoint):
            raise ConfigError(f"--checkpoint: {len(learned)} learned controllers need as many --checkpoint folders")
        folders = dict(zip(learned, args.checkpoint, strict=True))
        controllers = [
            make_controller(cfg, name, folders.get(name), args.intersection, args.scenario_dir)
            for name in args.controllers
        ]
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    rows = []
    for controller in controllers:
        for demand in args.demands:
            for seed in args.seeds:
                try:
                    row, _ = run_episode(
                        cfg,
                        controller,
                        args.intersection,
                        demand,
                        args.penetration,
                        seed,
                        scenario_dir=args.scenario_dir,
                    )
                except (ConfigError, LookaheadFailed) as err:  # no CSV: no partial rows
                    print(f"error: {err}", file=sys.stderr)
                    return 2 if isinstance(err, ConfigError) else 1
                rows.append(row)
                print(
                    f"{controller.name:>9} d={demand:g} seed={seed}: travel {row['travel_time_s']:.1f} s, "
                    f"waiting {row['waiting_time_s']:.1f} s",
                    flush=True,
                )
    table = pd.DataFrame(rows)
    atomic_write(args.out, lambda tmp: table.to_csv(tmp, index=False))
    summary = summarize(table)
    with pd.option_context("display.width", 200, "display.max_columns", 30):
        print("interquartile mean over seeds:")
        print(summary[["controller", "demand_vph", *SUMMARY_METRICS]].round(2).to_string(index=False))
        print("95 % bootstrap intervals of the table metrics:")
        print(
            summary[["controller", "demand_vph", *(f"{m}_{b}" for m in TABLE_METRICS for b in ("lo", "hi"))]]
            .round(2)
            .to_string(index=False)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
