"""Benchmarks that print figures: `python -m hgrl.bench env`."""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

from hgrl import config, scenario
from hgrl.config import ConfigError
from hgrl.env import GO, IntersectionEnv
from hgrl.sim import Simulation, SumoOutputs, sumo_args


def bench_env(cfg: config.Config, intersection: str, demand: float, penetration: float, seed: int) -> dict:
    """Raw libsumo stepping vs the environment (observations, rewards, resolver, all-Go policy),
    on the same scenario and for the same simulated time."""
    with tempfile.TemporaryDirectory() as tmp:
        scn = scenario.build(cfg, intersection, demand, penetration, seed, out_dir=Path(tmp) / "scn")

        env = IntersectionEnv(cfg, scn, output_dir=Path(tmp) / "env")
        start = time.perf_counter()
        env.reset()
        decisions = env_steps = 0
        while not env.done:
            decisions += len(env.agents)
            env.step(dict.fromkeys(env.agents, GO))
            env_steps += 1
        env_wall = time.perf_counter() - start
        sim_end_s = env.sim.time_s()
        env.close()

        out = SumoOutputs(*(Path(tmp) / "raw" / n for n in ("trip.xml", "coll.xml", "stat.xml")))
        out.tripinfo.parent.mkdir()
        raw = Simulation(sumo_args(scn, cfg.sumo.step_length_s, cfg.sumo.emergency_brake_threshold, out))
        step = raw.step
        n_steps = round(sim_end_s / cfg.sumo.step_length_s)
        start = time.perf_counter()
        for _ in range(n_steps):
            step()
        raw_wall = time.perf_counter() - start
        raw.close()

    sim_steps = n_steps
    return {
        "scenario": f"{intersection} {demand:g} veh/h p={penetration:g} seed={seed}",
        "simulated_s": sim_end_s,
        "sim_steps": sim_steps,
        "raw_steps_per_s": sim_steps / raw_wall,
        "env_sim_steps_per_s": sim_steps / env_wall,
        "env_steps_per_s": env_steps / env_wall,
        "decisions_per_s": decisions / env_wall,
        "ratio_env_to_raw": (sim_steps / env_wall) / (sim_steps / raw_wall),
        "raw_sim_s_per_wall_s": sim_end_s / raw_wall,
        "env_sim_s_per_wall_s": sim_end_s / env_wall,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m hgrl.bench", description=__doc__)
    sub = p.add_subparsers(dest="what", required=True)
    e = sub.add_parser("env", help="libsumo vs environment steps per second")
    e.add_argument("--intersection", default="I")
    e.add_argument("--demand", type=float, default=900.0)
    e.add_argument("--penetration", type=float, default=1.0)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--params", default="params.yaml")
    args = p.parse_args(argv)
    try:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        config.check_demand(args.demand, "--demand")
        config.check_penetration(args.penetration, "--penetration")
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    r = bench_env(cfg, args.intersection, args.demand, args.penetration, args.seed)
    print(f"scenario: {r['scenario']}, {r['simulated_s']:.0f} simulated s, {r['sim_steps']} SUMO steps")
    for label, key in (("raw libsumo         ", "raw"), ("environment (all Go)", "env")):
        steps = r["raw_steps_per_s"] if key == "raw" else r["env_sim_steps_per_s"]
        print(f"  {label} {steps:9.0f} steps/s  {r[f'{key}_sim_s_per_wall_s']:7.0f} sim s/wall s")
    print(f"    env steps/s {r['env_steps_per_s']:.0f}, decisions/s {r['decisions_per_s']:.0f}")
    print(f"  ratio env/raw        {r['ratio_env_to_raw']:.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
