"""Build a network of params.yaml `scenario.networks` and print its junctions, entrances and conflicts."""

from __future__ import annotations

import argparse
import sys

from hgrl import config
from hgrl.config import ConfigError
from hgrl.network import scenario as network_scenario


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.network` (tests/test_docs.py checks the documented commands with it)."""
    parser = argparse.ArgumentParser(
        prog="python -m hgrl.cli.network",
        description="Build a network of scenario.networks (one seed's demand) and print what it is made of.",
    )
    parser.add_argument("--network", required=True, help="a name of scenario.networks")
    parser.add_argument("--demand", type=float, default=None, help="veh/h per entrance (default: its first level)")
    parser.add_argument("--penetration", type=float, default=1.0)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--params", default="params.yaml")
    parser.add_argument("--out-dir", default=network_scenario.ONE_OFF_DIR, help="where the network is built")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config.load(args.params)
        spec = network_scenario.spec(cfg, args.network)
        demand = spec.demand_vph[0] if args.demand is None else args.demand
        scn, net = network_scenario.build(cfg, args.network, demand, args.penetration, args.seed, out_dir=args.out_dir)
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    maps = network_scenario.conflict_maps(cfg, net)
    print(f"Network {net.name}: {len(net.junctions)} junctions ({', '.join(net.junctions)}), {net.net_file}")
    print(f"Entrances ({len(net.entrances)}, {demand:g} veh/h each): {', '.join(net.entrances)}")
    for j in net.junctions:
        pairs = sum(len(v) for v in maps[j].values()) // 2
        names = ", ".join(m.name for m in net.movements[j])
        print(
            f"  {j}: {len(net.movements[j])} movements ({names}); {pairs} conflicting pairs ({cfg.env.conflict_source})"
        )
    routes = network_scenario.route_file_routes(scn.route_file)
    crossed = [len(r) - 1 for r in routes.values()]
    mean = sum(crossed) / max(len(crossed), 1)
    print(f"Demand: {scn.route_file} ({len(routes)} vehicles; junctions per trip: mean {mean:.2f}, max {max(crossed)})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
