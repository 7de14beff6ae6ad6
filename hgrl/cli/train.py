"""Train one shared policy of a learned method for one intersection and CAV penetration rate,
until its plateau or its learner's cap (params.yaml `train`, `ppo.max_iterations` and the like)."""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from hgrl import config, scenario
from hgrl.config import ConfigError
from hgrl.learn import plateau
from hgrl.learn.train import train
from hgrl.methods import LEARNED


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.train` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m hgrl.cli.train", description=__doc__)
    p.add_argument("--intersection", required=True)
    p.add_argument("--penetration", type=float, required=True)
    p.add_argument("--method", required=True, help=f"one of {', '.join(LEARNED)}")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--out", type=Path, required=True, help="run folder (checkpoint.pt, policy.pt, train_log.csv)")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default=scenario.ONE_OFF_DIR)
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        if args.method not in LEARNED:
            raise ConfigError(f"--method: unknown method {args.method!r} (one of {', '.join(LEARNED)})")
        if args.seed < 0:
            raise ConfigError(f"--seed: must be >= 0, got {args.seed}")
        config.check_method_penetration(args.method, args.penetration)
        if args.out.exists() and not args.out.is_dir():
            raise ConfigError(f"--out: {args.out} exists and is not a folder")
        cfg = config.load(args.params)
        start = time.perf_counter()
        payload = train(
            cfg,
            args.intersection,
            args.penetration,
            args.method,
            args.seed,
            args.out,
            args.scenario_dir,
            log=lambda s: print(s, flush=True),
        )
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    reached = plateau.first_plateau(payload["log"])
    ended = f"plateau at update {reached}" if reached is not None else "no plateau: ended at its cap"
    print(f"wrote {args.out} ({payload['iteration']} updates, {ended}, {time.perf_counter() - start:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
