"""Evaluate a controller on scenario cells over several seeds: per-episode rows in cell order,
over several processes or Ray actors, and their summary (IQM and 95 % interval per cell,
hgrl.stats)."""

from __future__ import annotations

from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from hgrl.config import Config, ConfigError
from hgrl.controllers import make_controller, seed_episode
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


@dataclass(frozen=True)
class Job:
    """One evaluation episode: a controller (a learned one from its policy file) on a cell,
    under its own params (the robustness study evaluates one model under many fault levels)."""

    cfg: Config
    controller: str
    checkpoint: Path | None
    cell: Cell


_WORKER: dict = {}


def _init_worker(scenario_dir: str, learned: bool) -> None:
    if learned:
        import torch  # noqa: PLC0415  (start-up cost: only a learned controller needs torch)

        torch.set_num_threads(1)
    _WORKER.clear()
    _WORKER.update(scenario_dir=scenario_dir, controllers={})


def _controller(job: Job):
    """The job's controller, loaded once per process (a policy file per training run)."""
    key = (job.controller, job.checkpoint)
    loaded = _WORKER["controllers"]
    if key not in loaded:
        loaded[key] = make_controller(
            job.cfg, job.controller, job.checkpoint, job.cell.intersection, _WORKER["scenario_dir"]
        )
    return loaded[key]


def _run_job(job: Job) -> dict:
    c = job.cell
    controller = _controller(job)
    seed_episode(controller, c.seed)
    row, _ = run_episode(
        job.cfg,
        controller,
        c.intersection,
        c.demand_vph,
        c.penetration,
        c.seed,
        scenario_dir=_WORKER["scenario_dir"],
    )
    return row


# A Ray actor's state is this module's `_WORKER` in its process.
def _actor_run(_state: None, job: Job) -> dict:
    return _run_job(job)


def evaluate_cells(
    cfg: Config,
    name: str,
    checkpoint_dir: Path | None,
    cells: list[Cell],
    scenario_dir: str | Path,
    workers: int,
    log=print,
) -> pd.DataFrame:
    """Per-episode rows of one controller on `cells`, in cell order (`evaluate_jobs`)."""
    return evaluate_jobs([Job(cfg, name, checkpoint_dir, c) for c in cells], scenario_dir, workers, log)


def evaluate_jobs(jobs: list[Job], scenario_dir: str | Path, workers: int, log=print) -> pd.DataFrame:
    """Per-episode rows of `jobs`, in job order, over `workers` processes or Ray actors
    (`runtime.backend` of the first job's params; each holds one libsumo and loads each policy
    once). Episodes are independent and seeded, so the rows do not depend on how many workers
    ran them, nor where; one pool serves every job, so its start-up is paid once."""
    if not jobs:
        raise ConfigError("evaluate: no episodes to run")
    intersections = {j.cell.intersection for j in jobs}
    if len(intersections) != 1:
        raise ConfigError(f"cells: one intersection per evaluation, got {sorted(intersections)}")
    runtime = jobs[0].cfg.runtime
    learned = any(j.controller in LEARNED for j in jobs)
    initargs = (str(scenario_dir), learned)
    # This process runs every `workers`-th episode itself; a pool of `workers - 1` processes
    # runs the rest at the same time (its start-up overlaps this process's first episodes).
    workers = max(1, min(workers, len(jobs)))
    rows: list[dict | None] = [None] * len(jobs)
    done = 0

    def record(k: int, row: dict) -> None:
        nonlocal done
        rows[k] = row
        done += 1
        _log_row(log, done, len(jobs), jobs[k].controller, jobs[k].cell.intersection, row)

    _init_worker(*initargs)
    for job in {(j.controller, j.checkpoint): j for j in jobs}.values():
        _controller(job)  # a bad checkpoint fails here, before any worker starts
    if runtime.backend == "ray":
        _evaluate_on_ray(runtime, jobs, initargs, workers, record)
        return _finish(rows, jobs)
    if workers == 1:
        for k, job in enumerate(jobs):
            record(k, _run_job(job))
        return _finish(rows, jobs)
    ctx = worker_context()
    with ProcessPoolExecutor(workers - 1, mp_context=ctx, initializer=_init_worker, initargs=initargs) as pool:
        futures = {k: pool.submit(_run_job, j) for k, j in enumerate(jobs) if k % workers != 0}
        for k in range(0, len(jobs), workers):
            record(k, _run_job(jobs[k]))
            for j, f in list(futures.items()):
                if f.done():
                    record(j, futures.pop(j).result())
        for j, f in futures.items():
            record(j, f.result())
    return _finish(rows, jobs)


def _evaluate_on_ray(runtime, jobs: list[Job], initargs: tuple, workers: int, record) -> None:
    """Job k on actor k % workers; each actor runs its jobs in order, `record` as they finish."""
    pool = ActorPool(runtime, workers, _init_worker, initargs)
    try:
        refs = [pool.submit(k % workers, _actor_run, j) for k, j in enumerate(jobs)]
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


def _finish(rows: list[dict], jobs: list[Job]) -> pd.DataFrame:
    """The rows as a table; a learned controller's rows name their policy file and training run."""
    table = pd.DataFrame(rows)
    files = [j.checkpoint for j in jobs]
    if any(f is not None for f in files):
        from hgrl import checkpoint  # noqa: PLC0415  (start-up cost: torch only for a learned controller)

        seeds = {f: int(checkpoint.load_policy(f)["meta"]["seed"]) for f in set(files) if f is not None}
        table["checkpoint"] = [None if f is None else str(f) for f in files]
        table[RUN] = [seeds.get(f) for f in files]  # the training run (hgrl.stats)
    return table
