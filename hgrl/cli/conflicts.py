"""Print the movement conflict relations of an intersection (paper table, derived) and where they differ."""

from __future__ import annotations

import argparse
import sys

from hgrl import config, scenario
from hgrl.config import ConfigError, check_intersection
from hgrl.conflicts import derived_relation, differences, format_relation, pair_name, paper_relation
from hgrl.scenario import movements


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.conflicts` (tests/test_docs.py checks the documented commands with it)."""
    parser = argparse.ArgumentParser(
        prog="python -m hgrl.cli.conflicts",
        description="Print the movement conflict relations of an intersection and their differences.",
    )
    parser.add_argument("--intersection", required=True)
    parser.add_argument("--params", default="params.yaml")
    parser.add_argument("--out-dir", default=scenario.ONE_OFF_DIR, help="where the network is built")
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        check_intersection(args.intersection, "--intersection")
        cfg = config.load(args.params)
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    net_file = scenario.build_network(cfg, args.intersection, signalized=False, out_dir=args.out_dir)
    names = [m.name for m in movements(net_file)]
    derived = derived_relation(net_file)
    print(f"Intersection {args.intersection}: movements {', '.join(names)}")
    print(f"\nDerived from the junction foes of {net_file} ({len(derived)} pairs):")
    print(format_relation(derived, names))
    if args.intersection == "I":
        paper = paper_relation()
        print(f"\nPaper Table 1, used symmetrically ({len(paper)} pairs):")
        print(format_relation(paper, names))
        only_paper, only_derived = differences(paper, derived)
        print(f"\nIn the paper table only ({len(only_paper)}):")
        for p in sorted(only_paper, key=pair_name):
            print(f"  {pair_name(p)}")
        print(f"\nIn the derived relation only ({len(only_derived)}):")
        for p in sorted(only_derived, key=pair_name):
            print(f"  {pair_name(p)}")
    else:
        print("\nThe paper gives no conflict table for this intersection.")
    return 0


if __name__ == "__main__":
    sys.exit(main())
