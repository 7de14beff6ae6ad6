"""Networks of params.yaml `scenario.networks`: `show` builds one and prints its junctions, entrances
and conflicts; `train` trains HGRL on one (one policy acting at every junction)."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from hgrl import config
from hgrl.config import ConfigError
from hgrl.network import scenario as network_scenario


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.network` (tests/test_docs.py checks the documented commands with it)."""
    parser = argparse.ArgumentParser(prog="python -m hgrl.cli.network", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    show = sub.add_parser("show", help="build a network (one seed's demand) and print what it is made of")
    show.add_argument("--network", required=True, help="a name of scenario.networks")
    show.add_argument("--demand", type=float, default=None, help="veh/h per entrance (default: its first level)")
    show.add_argument("--penetration", type=float, default=1.0)
    show.add_argument("--seed", type=int, default=0)
    show.add_argument("--params", default="params.yaml")
    show.add_argument("--out-dir", default=network_scenario.ONE_OFF_DIR, help="where the network is built")
    train = sub.add_parser("train", help="train HGRL or Wang on a network (resumable, as python -m hgrl.cli.train)")
    train.add_argument(
        "--method", default="hgrl", choices=("hgrl", "wang"), help="what trains (one policy at every junction)"
    )
    train.add_argument("--network", required=True, help="a name of scenario.networks")
    train.add_argument("--penetration", type=float, required=True)
    train.add_argument("--seed", type=int, required=True)
    train.add_argument("--out", type=Path, required=True, help="run folder (checkpoint.pt, policy.pt, train_log.csv)")
    train.add_argument("--params", default="params.yaml")
    train.add_argument("--scenario-dir", default=network_scenario.ONE_OFF_DIR)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        cfg = config.load(args.params)
        spec = network_scenario.spec(cfg, args.network)
        if args.command == "train":
            return _train(cfg, args)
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


def _train(cfg: config.Config, args: argparse.Namespace) -> int:
    config.check_penetration(args.penetration, "--penetration")
    if args.seed < 0:
        raise ConfigError(f"--seed: must be >= 0, got {args.seed}")
    if args.out.exists() and not args.out.is_dir():
        raise ConfigError(f"--out: {args.out} exists and is not a folder")
    from hgrl.learn import plateau  # noqa: PLC0415  (torch and PyG: only where a network trains)
    from hgrl.network.learn import train_network  # noqa: PLC0415

    start = time.perf_counter()
    payload = train_network(
        cfg,
        args.network,
        args.penetration,
        args.seed,
        args.out,
        Path(args.scenario_dir),
        log=lambda s: print(s, flush=True),
        method=args.method,
    )
    reached = plateau.first_plateau(payload["log"])
    ended = f"plateau at update {reached}" if reached is not None else "no plateau: ended at its cap"
    print(f"wrote {args.out} ({payload['iteration']} updates, {ended}, {time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
