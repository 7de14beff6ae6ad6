"""Evaluate controllers on scenario cells over several seeds: per-episode rows and mean +- 95 % CI."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from hgrl import config
from hgrl.atomic import atomic_write
from hgrl.config import ConfigError
from hgrl.run import BASELINES, make_controller, run_episode
from hgrl.variants import LEARNED as METHODS

SUMMARY_METRICS = (
    "travel_time_s",
    "waiting_time_s",
    "fuel_ml",
    "depart_delay_s",
    "travel_time_incl_delay_s",
    "n_unfinished",
    "collisions",
    "emergency_brakes",
    "override_rate",
)


def mean_ci95(values) -> tuple[float, float]:
    """Mean and half-width of the Student-t 95 % confidence interval (nan for one value)."""
    x = np.asarray(values, dtype=float)
    x = x[~np.isnan(x)]
    if len(x) == 0:
        return math.nan, math.nan
    if len(x) == 1:
        return float(x[0]), math.nan
    return float(x.mean()), float(stats.t.ppf(0.975, len(x) - 1) * x.std(ddof=1) / math.sqrt(len(x)))


def summarize(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per (controller, intersection, demand, penetration) with mean and CI per metric."""
    keys = ["controller", "intersection", "demand_vph", "penetration"]
    out = []
    for cell, group in rows.groupby(keys, sort=False):
        rec = dict(zip(keys, cell, strict=True))
        rec["episodes"] = len(group)
        for m in SUMMARY_METRICS:
            rec[m], rec[f"{m}_ci95"] = mean_ci95(group[m])
        out.append(rec)
    return pd.DataFrame(out)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m hgrl.evaluate", description=__doc__)
    p.add_argument("--controllers", nargs="+", required=True, help=f"of {', '.join(BASELINES + tuple(METHODS))}")
    p.add_argument(
        "--checkpoint",
        type=Path,
        action="append",
        default=[],
        help="model folder of a learned controller (once per learned controller, in order)",
    )
    p.add_argument("--intersection", required=True)
    p.add_argument("--demands", type=float, nargs="+", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument("--seeds", type=int, nargs="+", required=True)
    p.add_argument("--out", type=Path, required=True, help="per-episode CSV")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/scenarios")
    args = p.parse_args(argv)
    try:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        for d in args.demands:
            config.check_demand(d, "--demands")
        learned = [c for c in args.controllers if c in METHODS]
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
                row, _ = run_episode(
                    cfg, controller, args.intersection, demand, args.penetration, seed, scenario_dir=args.scenario_dir
                )
                rows.append(row)
                print(
                    f"{controller.name:>8} d={demand:g} seed={seed}: travel {row['travel_time_s']:.1f} s, "
                    f"waiting {row['waiting_time_s']:.1f} s",
                    flush=True,
                )
    table = pd.DataFrame(rows)
    atomic_write(args.out, lambda tmp: table.to_csv(tmp, index=False))
    summary = summarize(table)
    with pd.option_context("display.width", 200, "display.max_columns", 30):
        cols = ["controller", "demand_vph"] + [
            c for m in ("travel_time_s", "waiting_time_s", "fuel_ml", "depart_delay_s") for c in (m, f"{m}_ci95")
        ]
        print(summary[cols].round(2).to_string(index=False))
    return 0


if __name__ == "__main__":
    sys.exit(main())
