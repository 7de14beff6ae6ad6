"""Evaluate a controller on scenario cells over several seeds: per-episode rows in cell order,
over several processes or Ray actors, and their summary (IQM and 95 % interval per cell,
hgrl.stats)."""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pandas as pd

from hgrl import config
from hgrl.config import Config, ConfigError
from hgrl.controllers import make_controller
from hgrl.episode import run_episode
from hgrl.methods import LEARNED
from hgrl.metrics import SUMMARY_METRICS
from hgrl.ray_pool import ActorPool
from hgrl.sim import worker_context
from hgrl.stats import RUN, cell_stats
from hgrl.study import Cell


def summarize(rows: pd.DataFrame) -> pd.DataFrame:
    """One row per (controller, intersection, demand, penetration) with IQM and interval per metric."""
    return cell_stats(rows, ["controller", "intersection", "demand_vph", "penetration"], SUMMARY_METRICS, sort=False)


_WORKER: dict = {}


def _init_worker(cfg_dict: dict, name: str, checkpoint_dir: Path | None, intersection: str, scenario_dir: str) -> None:
    if name in LEARNED:
        import torch  # noqa: PLC0415  (start-up cost: only a learned controller needs torch)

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


# A Ray actor's state is this module's `_WORKER` in its process.
def _actor_run(_state: None, cell: Cell) -> dict:
    return _run_cell(cell)


def evaluate_cells(
    cfg: Config,
    name: str,
    checkpoint_dir: Path | None,
    cells: list[Cell],
    scenario_dir: str | Path,
    workers: int,
    log=print,
) -> pd.DataFrame:
    """Per-episode rows of one controller on `cells`, in cell order, over `workers` processes or
    Ray actors (`cfg.runtime.backend`; each holds one libsumo). Episodes are independent and
    seeded, so the rows do not depend on how many workers ran them, nor where."""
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
    if cfg.runtime.backend == "ray":
        _evaluate_on_ray(cfg, cells, initargs, workers, record)
        return _finish(rows, checkpoint_dir)
    if workers == 1:
        for k, cell in enumerate(cells):
            record(k, _run_cell(cell))
        return _finish(rows, checkpoint_dir)
    ctx = worker_context()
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


def _evaluate_on_ray(cfg: Config, cells: list[Cell], initargs: tuple, workers: int, record) -> None:
    """Cell k on actor k % workers; each actor runs its cells in order, `record` as they finish."""
    pool = ActorPool(cfg.runtime, workers, _init_worker, initargs)
    try:
        refs = [pool.submit(k % workers, _actor_run, c) for k, c in enumerate(cells)]
        for k, row in pool.as_completed(refs):
            record(k, row)
    finally:
        pool.close()


def _log_row(log, k: int, n: int, name: str, intersection: str, row: dict) -> None:
    log(
        f"[{k}/{n}] {name} {intersection} d={row['demand_vph']:g} p={row['penetration']:g} "
        f"seed={row['seed']}: travel {row['travel_time_s']:.1f} s, waiting {row['waiting_time_s']:.1f} s, "
        f"unfinished {row['n_unfinished']}"
    )


def _finish(rows: list[dict], checkpoint_dir: Path | None) -> pd.DataFrame:
    table = pd.DataFrame(rows)
    if checkpoint_dir is not None:
        from hgrl import checkpoint  # noqa: PLC0415  (start-up cost: torch only for a learned controller)

        table["checkpoint"] = str(checkpoint_dir)
        table[RUN] = int(checkpoint.load_policy(checkpoint_dir)["meta"]["seed"])  # the training run (hgrl.stats)
    return table
