"""Stage `train_*`: one training run (checkpoint.pt + train_log.csv in --out). Training
episodes build their networks and seeded demand in a private temporary folder."""

from __future__ import annotations

import sys
import tempfile

from hgrl.cli import train


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    if "--scenario-dir" in argv:
        print("error: stage train: --scenario-dir is chosen by the stage", file=sys.stderr)
        return 2
    with tempfile.TemporaryDirectory(prefix="hgrl-train-") as tmp:
        return train.main([*argv, "--scenario-dir", tmp])


if __name__ == "__main__":
    sys.exit(main())
