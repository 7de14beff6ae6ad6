"""Stage `select_order`: the passing order of the row Resolver (best order) at one cell, chosen on
training scenario seeds only. The resolver alone runs every order of `resolver.order`
(`hgrl.config.RESOLVER_ORDERS`) on the same episodes, the first `best_order.episodes_per_seed`
training episodes of each seed of `train.seeds` (their scenario seeds and demand draws, each for
the evaluation's horizon and drain); the order with the fewest unfinished trips, then the lowest
mean travel time, is chosen (ties: the earlier order of that list, the paper's first). Writes the
choice and every order's figures as JSON, for `pipeline.evaluate --order`."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from hgrl import config
from hgrl.atomic import atomic_write
from hgrl.config import RESOLVER_ORDERS, Config
from hgrl.evaluation import Job, evaluate_jobs
from hgrl.learn.jobs import episode_jobs
from hgrl.study import Cell
from pipeline.common import run_stage


def selection_cells(cfg: Config, intersection: str, penetration: float) -> list[Cell]:
    """The training scenario seeds the order is chosen on (never an evaluation seed)."""
    n = cfg.best_order.episodes_per_seed
    drawn = cfg.replace("ppo", episodes_per_update=n)
    jobs = [j for s in cfg.train.seeds for j in episode_jobs(drawn, intersection, s, 0)]
    return [Cell(intersection, j.demand_vph, penetration, j.seed) for j in jobs]


def select_order(cfg: Config, intersection: str, penetration: float, scenario_dir: str | Path, log=print) -> dict:
    """Every order's mean unfinished trips and travel time on the selection episodes, and the
    chosen order."""
    cells = selection_cells(cfg, intersection, penetration)
    jobs = [Job(cfg.replace("resolver", order=o), "resolver", None, c) for o in RESOLVER_ORDERS for c in cells]
    rows = evaluate_jobs(jobs, scenario_dir, cfg.eval.workers, log=log)
    rows["order"] = [j.cfg.resolver.order for j in jobs]
    means = rows.groupby("order", sort=False)[["n_unfinished", "travel_time_s"]].mean()
    ranked = sorted(RESOLVER_ORDERS, key=lambda o: (means.loc[o, "n_unfinished"], means.loc[o, "travel_time_s"]))
    return {
        "intersection": intersection,
        "penetration": penetration,
        "order": ranked[0],
        "seeds": sorted({c.seed for c in cells}),
        "episodes": len(cells),
        "orders": {o: {k: float(v) for k, v in means.loc[o].items()} for o in RESOLVER_ORDERS},
    }


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.select_order` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.select_order", description=__doc__)
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument("--out", type=Path, required=True, help="the choice, as JSON")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/runs/select", help="the training seeds' scenarios (scratch)")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        log = lambda s: print(s, flush=True)  # noqa: E731
        chosen = select_order(cfg, args.intersection, args.penetration, args.scenario_dir, log=log)
        atomic_write(args.out, lambda tmp: Path(tmp).write_text(json.dumps(chosen, indent=1) + "\n"))
        table = pd.DataFrame(chosen["orders"]).T.round(2)
        print(f"{table.to_string()}\nchosen: {chosen['order']}\nwrote {args.out}")

    return run_stage("select_order", body)


if __name__ == "__main__":
    sys.exit(main())
