"""Run one evaluation episode of a controller and write its metrics as JSON."""

from __future__ import annotations

import argparse
import json
import os
import sys
import tempfile
import time
from pathlib import Path

from hgrl import __version__, config, metrics, scenario
from hgrl.atomic import atomic_write
from hgrl.baselines import CONTROLLERS, Controller
from hgrl.config import Config, ConfigError
from hgrl.env import IntersectionEnv
from hgrl.variants import LEARNED as METHODS

BASELINES = ("tl", "notl")


def run_episode(
    cfg: Config,
    controller: Controller,
    intersection: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    horizon_s: float | None = None,
    scenario_dir: str | Path = "data/scenarios",
    sumo_dir: str | Path | None = None,
    observer=None,
) -> tuple[dict, metrics.pd.DataFrame]:
    """One episode; returns (result row, per-vehicle table).

    `observer` (e.g. `hgrl.recording.EpisodeRecorder`) sees the episode without acting on it:
    `begin(env, controller, scenario)` after the reset, `step(env, result, controller)` after every
    decision step, `end(row)` with the metrics row."""
    scn = scenario.build(
        cfg,
        intersection,
        demand_vph,
        penetration,
        seed,
        signalized=controller.signalized,
        horizon_s=horizon_s,
        out_dir=scenario_dir,
    )
    with tempfile.TemporaryDirectory() as tmp:
        out_dir = Path(sumo_dir) if sumo_dir is not None else Path(tmp)
        env_class = getattr(controller, "env_class", IntersectionEnv)
        env = env_class(cfg, scn, output_dir=out_dir, control=controller.controls_cavs)
        try:
            env.reset()
            if observer is not None:
                observer.begin(env, controller, scn)
            observe = getattr(controller, "observe", None)
            while not env.done:
                result = env.step(controller.act(env))
                if observe is not None:
                    observe(env, result)
                if observer is not None:
                    observer.step(env, result, controller)
        finally:
            env.close()
        stats = metrics.read_statistics(env.outputs.statistics)
        vehicles = metrics.vehicle_table(scn.route_file, env.outputs.tripinfo, stats["sim_end_s"])
        row = metrics.episode_metrics(vehicles, cfg.episode.warmup_s, scn.horizon_s)
        row.update(
            collisions=metrics.count_collisions(env.outputs.collisions),
            emergency_brakes=stats["emergency_brakes"],
            teleports=stats["teleports"],
            overrides=env.counters.overrides,
            decisions=env.counters.decisions,
            override_rate=env.counters.overrides / env.counters.decisions if env.counters.decisions else 0.0,
            sim_end_s=stats["sim_end_s"],
        )
    row.update(
        controller=controller.name,
        intersection=intersection,
        demand_vph=demand_vph,
        penetration=penetration,
        seed=seed,
        horizon_s=scn.horizon_s,
        warmup_s=cfg.episode.warmup_s,
        drain_max_s=cfg.episode.drain_max_s,
        step_length_s=cfg.sumo.step_length_s,
        conflict_source=cfg.env.conflict_source,
        sumo_version=scenario.sumo_version(),
        hgrl_version=__version__,
    )
    if observer is not None:
        observer.end(row)
    return row, vehicles


def make_controller(
    cfg: Config, name: str, checkpoint_dir: Path | None, intersection: str, scenario_dir: str | Path
) -> Controller:
    """A baseline by name, or a learned controller from its checkpoint, checked against the scenario."""
    if name in METHODS:
        from hgrl.policy import LearnedController  # noqa: PLC0415  (torch only for learned ones)
        from hgrl.train import obs_dim_of  # noqa: PLC0415

        controller = LearnedController(checkpoint_dir, greedy=cfg.eval.greedy)
        controller.check(name, intersection, obs_dim_of(cfg, intersection, scenario_dir, name))
        return controller
    return CONTROLLERS[name]()


def write_json_atomic(path: Path, data: dict) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "w") as f:
            json.dump(data, f, indent=2, sort_keys=True)
            f.write("\n")

    atomic_write(path, write)


def check_output_path(path: Path, key: str = "--out") -> None:
    if path.is_dir():
        raise ConfigError(f"{key}: {path} is a directory")
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not os.access(parent, os.W_OK):
        raise ConfigError(f"{key}: {path.parent} is not writable")


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    names = BASELINES + tuple(METHODS)
    p = argparse.ArgumentParser(prog="python -m hgrl.run", description=__doc__)
    p.add_argument("--controller", required=True, help=f"one of {', '.join(names)}")
    p.add_argument("--checkpoint", type=Path, default=None, help="model folder of a learned controller")
    p.add_argument("--intersection", required=True, help="I or II")
    p.add_argument("--demand", type=float, required=True, help="veh/h per entrance")
    p.add_argument("--penetration", type=float, required=True, help="CAV share in [0, 1]")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--horizon-s", type=float, default=None, help="default: episode.horizon_s")
    p.add_argument("--out", type=Path, required=True, help="metrics JSON to write")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/scenarios")
    p.add_argument("--record", type=Path, default=None, help="rerun recording (.rrd) of the episode to write")
    p.add_argument("--trace", type=Path, default=None, help="MCAP decision trace (.mcap) of the episode to write")
    p.add_argument("--overwrite", action="store_true", help="replace existing --record / --trace files")
    return p.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    names = BASELINES + tuple(METHODS)
    try:
        if args.controller not in names:
            raise ConfigError(f"--controller: unknown controller {args.controller!r} (one of {', '.join(names)})")
        if args.controller in METHODS and args.checkpoint is None:
            raise ConfigError(f"--checkpoint: required for the learned controller {args.controller!r}")
        config.check_intersection(args.intersection, "--intersection")
        config.check_demand(args.demand, "--demand")
        config.check_penetration(args.penetration, "--penetration")
        if args.seed < 0:
            raise ConfigError(f"--seed: must be >= 0, got {args.seed}")
        cfg = config.load(args.params)
        if args.horizon_s is not None and args.horizon_s <= cfg.episode.warmup_s:
            raise ConfigError(f"--horizon-s: must be > episode.warmup_s ({cfg.episode.warmup_s}), got {args.horizon_s}")
        check_output_path(args.out)
        if args.controller == "yan":
            from hgrl.train import check_method_penetration  # noqa: PLC0415

            check_method_penetration("yan", args.penetration)
        controller = make_controller(cfg, args.controller, args.checkpoint, args.intersection, args.scenario_dir)
        observer = None
        if args.record is not None or args.trace is not None:
            from hgrl import recording  # noqa: PLC0415  (rerun and mcap only when recording)

            observer = recording.EpisodeRecorder(
                cfg, rrd=args.record, mcap=args.trace, overwrite=args.overwrite, checkpoint=args.checkpoint
            )
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    start = time.perf_counter()
    row, _ = run_episode(
        cfg,
        controller,
        args.intersection,
        args.demand,
        args.penetration,
        args.seed,
        args.horizon_s,
        args.scenario_dir,
        observer=observer,
    )
    if args.checkpoint is not None:
        row["checkpoint"] = str(args.checkpoint)
    write_json_atomic(args.out, row)
    wall = time.perf_counter() - start
    keys = (
        "travel_time_s",
        "waiting_time_s",
        "fuel_ml",
        "depart_delay_s",
        "n_vehicles",
        "n_unfinished",
        "collisions",
        "emergency_brakes",
        "teleports",
        "overrides",
    )
    for k in keys:
        v = row[k]
        print(f"{k:>18}: {v:.2f}" if isinstance(v, float) else f"{k:>18}: {v}")
    print(f"wrote {args.out} ({wall:.1f} s wall)")
    for path in (args.record, args.trace):
        if path is not None:
            print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
