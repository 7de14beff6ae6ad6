"""Stage `scenarios`: the networks (fixed-time, and unsignalized with each junction type) and the demand file of every
evaluated (intersection, demand, penetration, seed). Training episodes draw their own seeded
demand at run time (seeds >= 1e6), from the same code and parameters."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from hgrl import config, scenario
from hgrl.config import JUNCTION_TYPES
from hgrl.study import all_study_cells
from pipeline.common import run_stage


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.scenarios` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.scenarios", description=__doc__)
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--out", type=Path, default=Path("data/scenarios"))
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        cfg = config.load(args.params)
        for x in cfg.scenario.intersections:
            print(scenario.build_network(cfg, x, True, args.out), flush=True)
            for junction_type in JUNCTION_TYPES:  # the CAV controllers' junction, and both NoTL rows
                net = scenario.build_network(cfg.replace("scenario", junction_type=junction_type), x, False, args.out)
                print(net, flush=True)
        cells = all_study_cells(cfg)
        for k, c in enumerate(cells):
            net = args.out / "nets" / f"{c.intersection}.{cfg.scenario.junction_type}.net.xml"
            scenario.build_routes(
                cfg, net, c.intersection, c.demand_vph, c.penetration, c.seed, cfg.episode.horizon_s, args.out
            )
            if (k + 1) % 20 == 0 or k + 1 == len(cells):
                print(f"demand files: {k + 1}/{len(cells)}", flush=True)

    return run_stage("scenarios", body)


if __name__ == "__main__":
    sys.exit(main())
