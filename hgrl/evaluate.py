"""Evaluate controllers on scenario cells over several seeds: per-episode rows and mean +- 95 % CI."""

from __future__ import annotations

import argparse
import math
import multiprocessing as mp
import sys
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from hgrl import config
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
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


@dataclass(frozen=True)
class Cell:
    """One evaluation episode: a controller on (intersection, demand, penetration, seed)."""

    intersection: str
    demand_vph: float
    penetration: float
    seed: int


def study_cells(cfg: Config, controller: str, intersection: str, penetration: float) -> list[Cell]:
    """The episodes the reproduction evaluates for one controller (SPEC section 8): a main model
    (HGRL, Wang) on every demand of its intersection at its rate, a baseline (TL, NoTL, Yan) on
    every demand at penetration 1.0, an ablation variant at the ablation cell only."""
    config.check_intersection(intersection, "--intersection")
    config.check_penetration(penetration, "--penetration")
    if controller in cfg.ablation.methods:
        a = cfg.ablation
        if (intersection, penetration) != (a.intersection, a.penetration):
            raise ConfigError(
                f"--intersection/--penetration: the ablation variant {controller!r} is evaluated at "
                f"{a.intersection}, p {a.penetration:g} (ablation.*), not {intersection}, p {penetration:g}"
            )
        demands: tuple[float, ...] = (a.demand_vph,)
    else:
        if intersection not in cfg.scenario.demand_vph:
            raise ConfigError(f"scenario.demand_vph: no demand levels for intersection {intersection!r}")
        demands = cfg.scenario.demand_vph[intersection]
    return [Cell(intersection, d, penetration, s) for d in demands for s in cfg.eval.seeds]


def all_study_cells(cfg: Config) -> list[Cell]:
    """Every (intersection, demand, penetration, seed) that some evaluation of the study runs."""
    cells = []
    for x in cfg.scenario.intersections:
        for p in sorted(set(cfg.scenario.penetrations) | {1.0}):
            cells += study_cells(cfg, "hgrl", x, p)
    a = cfg.ablation
    if a.methods:
        cells += study_cells(cfg, a.methods[0], a.intersection, a.penetration)
    return sorted(set(cells), key=lambda c: (c.intersection, c.demand_vph, c.penetration, c.seed))


_WORKER: dict = {}


def _init_worker(cfg_dict: dict, name: str, checkpoint_dir: Path | None, intersection: str, scenario_dir: str) -> None:
    import torch  # noqa: PLC0415

    torch.set_num_threads(1)
    cfg = config.from_dict(cfg_dict)
    _WORKER.update(
        cfg=cfg,
        controller=make_controller(cfg, name, checkpoint_dir, intersection, scenario_dir),
        scenario_dir=scenario_dir,
    )


def _run_cell(cell: Cell) -> dict:
    row, _ = run_episode(
        _WORKER["cfg"],
        _WORKER["controller"],
        cell.intersection,
        cell.demand_vph,
        cell.penetration,
        cell.seed,
        scenario_dir=_WORKER["scenario_dir"],
    )
    return row


def evaluate_cells(
    cfg: Config,
    name: str,
    checkpoint_dir: Path | None,
    cells: list[Cell],
    scenario_dir: str | Path,
    workers: int,
    log=print,
) -> pd.DataFrame:
    """Per-episode rows of one controller on `cells`, in cell order, over `workers` processes
    (each holds one libsumo). Episodes are independent and seeded, so the rows do not depend on
    how many workers ran them."""
    intersections = {c.intersection for c in cells}
    if len(intersections) != 1:
        raise ConfigError(f"cells: one intersection per evaluation, got {sorted(intersections)}")
    (intersection,) = intersections
    initargs = (cfg.to_dict(), name, checkpoint_dir, intersection, str(scenario_dir))
    # This process runs every `workers`-th episode itself; a pool of `workers - 1` processes
    # runs the rest at the same time (its start-up overlaps this process's first episodes).
    workers = max(1, min(workers, len(cells)))
    rows: list[dict | None] = [None] * len(cells)
    done = 0

    def record(k: int, row: dict) -> None:
        nonlocal done
        rows[k] = row
        done += 1
        _log_row(log, done, len(cells), name, intersection, row)

    _init_worker(*initargs)  # a bad checkpoint fails here, before any worker starts
    if workers == 1:
        for k, cell in enumerate(cells):
            record(k, _run_cell(cell))
        return _finish(rows, checkpoint_dir)
    ctx = mp.get_context("spawn")
    with ProcessPoolExecutor(workers - 1, mp_context=ctx, initializer=_init_worker, initargs=initargs) as pool:
        futures = {k: pool.submit(_run_cell, c) for k, c in enumerate(cells) if k % workers != 0}
        for k in range(0, len(cells), workers):
            record(k, _run_cell(cells[k]))
            for j, f in list(futures.items()):
                if f.done():
                    record(j, futures.pop(j).result())
        for j, f in futures.items():
            record(j, f.result())
    return _finish(rows, checkpoint_dir)


def _log_row(log, k: int, n: int, name: str, intersection: str, row: dict) -> None:
    log(
        f"[{k}/{n}] {name} {intersection} d={row['demand_vph']:g} p={row['penetration']:g} "
        f"seed={row['seed']}: travel {row['travel_time_s']:.1f} s, waiting {row['waiting_time_s']:.1f} s, "
        f"unfinished {row['n_unfinished']}"
    )


def _finish(rows: list[dict], checkpoint_dir: Path | None) -> pd.DataFrame:
    table = pd.DataFrame(rows)
    if checkpoint_dir is not None:
        table["checkpoint"] = str(checkpoint_dir)
    return table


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
