"""Stage `record`: the evaluation episodes params.yaml's `record` section selects, replayed with
a rerun recording (.rrd) and an MCAP decision trace (.mcap) each. Every replayed episode's
metrics must equal its row from the evaluate stage: recording never changes an episode.

DVC keeps the output folder while the stage runs (`persist` in dvc.yaml), so the stage first
removes the recordings and traces already in it: the folder then holds the selected episodes'
files only.

The traces are committed in git (their bytes hold the network's probabilities to the last bit,
which depend on the CPU's kernels); the recordings are not. `--rrd-only` replays the same
episodes into recordings beside the committed traces and leaves the traces as they are: what a
fresh clone runs to open a recording."""

from __future__ import annotations

import argparse
import math
import sys
from pathlib import Path

import pandas as pd

from hgrl import config
from hgrl.cli.common import act_on_one_thread
from hgrl.config import ConfigError
from hgrl.controllers import make_controller, seed_episode
from hgrl.episode import run_episode
from hgrl.metrics import METRICS
from hgrl.recording.recorder import EpisodeRecorder
from hgrl.study import cell_name, run_name
from pipeline.common import run_stage


def _same(a: float, b: float) -> bool:
    return (math.isnan(a) and math.isnan(b)) or math.isclose(a, b, rel_tol=1e-9, abs_tol=1e-6)


def clear_recordings(out: Path, suffixes: tuple[str, ...] = (".rrd", ".mcap")) -> None:
    """Remove the recordings and traces (files of `suffixes`) and unfinished files of an earlier
    run from `out`."""
    if out.is_dir():
        for f in out.iterdir():
            if f.is_file() and (f.suffix in suffixes or f.name.endswith(".partial")):
                f.unlink()


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.record` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.record", description=__doc__)
    p.add_argument("--policies", type=Path, default=Path("data/policies"))
    p.add_argument("--eval", type=Path, default=Path("data/eval"))
    p.add_argument("--out", type=Path, default=Path("data/recordings"))
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default="data/scenarios")
    p.add_argument(
        "--rrd-only",
        action="store_true",
        help="write the rerun recordings only, beside the committed traces (which stay as they are)",
    )
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        cfg = config.load(args.params)
        r = cfg.record
        key = run_name(r.intersection, r.penetration, r.controller, r.train_seed)
        cell = cell_name(r.intersection, r.penetration, r.controller)
        rows_file = args.eval / f"{cell}.csv"
        if not rows_file.is_file():
            raise ConfigError(f"record: no evaluation rows {rows_file} (is the cell evaluated?)")
        rows = pd.read_csv(rows_file)
        if "train_seed" not in rows or not (rows["train_seed"] == r.train_seed).any():
            raise ConfigError(f"record.train_seed: no rows of training run {r.train_seed} in {rows_file}")
        rows = rows[rows["train_seed"] == r.train_seed]
        checkpoint = args.policies / cell / f"s{r.train_seed}.pt"
        controller = make_controller(cfg, r.controller, checkpoint, r.intersection, args.scenario_dir)
        act_on_one_thread()
        clear_recordings(args.out, (".rrd",) if args.rrd_only else (".rrd", ".mcap"))
        for seed in r.seeds:
            ref = rows[(rows["seed"] == seed) & (rows["demand_vph"] == r.demand_vph)]
            if len(ref) != 1:
                raise ConfigError(f"record.seeds: seed {seed} at {r.demand_vph:g} veh/h is not in {rows_file}")
            rrd, mcap = (args.out / f"{key}-d{r.demand_vph:g}-s{seed}.{ext}" for ext in ("rrd", "mcap"))
            trace = None if args.rrd_only else mcap
            recorder = EpisodeRecorder(cfg, rrd=rrd, mcap=trace, overwrite=True, checkpoint=checkpoint)
            seed_episode(controller, seed)  # the draws of its evaluation episode, if it samples
            row, _ = run_episode(
                cfg,
                controller,
                r.intersection,
                r.demand_vph,
                r.penetration,
                seed,
                scenario_dir=args.scenario_dir,
                observer=recorder,
            )
            for m in METRICS:
                want = float(ref.iloc[0][m])
                if not _same(float(row[m]), want):
                    raise RuntimeError(f"recorded episode differs from its evaluation: {m} {row[m]} != {want}")
            sizes = ", ".join(f"{f.name} {f.stat().st_size / 1e6:.1f} MB" for f in (rrd, trace) if f is not None)
            print(f"seed {seed}: travel {row['travel_time_s']:.1f} s, same metrics as evaluated; {sizes}", flush=True)

    return run_stage("record", body)


if __name__ == "__main__":
    sys.exit(main())
