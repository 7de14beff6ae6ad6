"""Run one evaluation episode of a controller and write its metrics as JSON."""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path

from hgrl import config, scenario
from hgrl.cli.common import act_on_one_thread, check_output_path, free_port, start_rerun, write_json_atomic
from hgrl.config import ConfigError
from hgrl.controllers import make_controller
from hgrl.episode import run_episode
from hgrl.methods import CONTROLLERS
from hgrl.metrics import METRICS, PLANNER_METRICS


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.run` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m hgrl.cli.run", description=__doc__)
    p.add_argument("--controller", required=True, help=f"one of {', '.join(CONTROLLERS)}")
    p.add_argument(
        "--checkpoint",
        type=Path,
        default=None,
        help="a learned controller's policy file, or its run folder (policy.pt)",
    )
    p.add_argument("--intersection", required=True, help="I or II")
    p.add_argument("--demand", type=float, required=True, help="veh/h per entrance")
    p.add_argument("--penetration", type=float, required=True, help="CAV share in [0, 1]")
    p.add_argument("--seed", type=int, required=True)
    p.add_argument("--horizon-s", type=float, default=None, help="default: episode.horizon_s")
    p.add_argument("--out", type=Path, required=True, help="metrics JSON to write")
    p.add_argument("--params", default="params.yaml")
    p.add_argument("--scenario-dir", default=scenario.ONE_OFF_DIR)
    p.add_argument("--record", type=Path, default=None, help="rerun recording (.rrd) of the episode to write")
    p.add_argument("--trace", type=Path, default=None, help="MCAP decision trace (.mcap) of the episode to write")
    p.add_argument(
        "--connect",
        default=None,
        metavar="URL",
        help="stream the recording live, step by step, to a rerun viewer or server "
        "(`rerun` or `rerun --serve-web` listen on rerun+http://127.0.0.1:9876/proxy)",
    )
    p.add_argument(
        "--spawn",
        action="store_true",
        help="start a rerun viewer and stream the recording to it live (needs a display)",
    )
    p.add_argument(
        "--gui",
        action="store_true",
        help="run the episode in sumo-gui through TraCI to watch it (needs a display; the metrics are the same)",
    )
    p.add_argument("--overwrite", action="store_true", help="replace existing --record / --trace files")
    return p


def spawn_viewer() -> str:
    """Start a rerun viewer on a free port of this machine (it stays open after the episode);
    the URL that streams to it."""
    port = free_port()
    viewer = start_rerun(["--port", str(port), "--memory-limit", "75%"], port)
    url = f"rerun+http://127.0.0.1:{port}/proxy"
    print(f"rerun viewer (pid {viewer.pid}) listening at {url}", flush=True)
    return url


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        if args.controller not in CONTROLLERS:
            raise ConfigError(f"--controller: unknown controller {args.controller!r} (one of {', '.join(CONTROLLERS)})")
        config.check_intersection(args.intersection, "--intersection")
        config.check_demand(args.demand, "--demand")
        config.check_penetration(args.penetration, "--penetration")
        config.check_method_penetration(args.controller, args.penetration)
        if args.seed < 0:
            raise ConfigError(f"--seed: must be >= 0, got {args.seed}")
        cfg = config.load(args.params)
        if args.horizon_s is not None and args.horizon_s <= cfg.episode.warmup_s:
            raise ConfigError(f"--horizon-s: must be > episode.warmup_s ({cfg.episode.warmup_s}), got {args.horizon_s}")
        check_output_path(args.out)
        if (args.gui or args.spawn) and not (os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
            flag = "--gui" if args.gui else "--spawn"
            raise ConfigError(
                f"{flag}: needs a display and DISPLAY is unset (on a headless machine: xvfb-run -a python -m "
                "hgrl.cli.run ...; for the recording, `--connect` to `rerun --serve-web` and a browser)"
            )
        if args.spawn and args.connect is not None:
            raise ConfigError("--spawn / --connect: give one (--spawn starts a viewer and connects to it)")
        controller = make_controller(cfg, args.controller, args.checkpoint, args.intersection, args.scenario_dir)
        act_on_one_thread()
        if args.spawn:
            args.connect = spawn_viewer()
        observer = None
        if args.record is not None or args.trace is not None or args.connect is not None:
            # Lazy for start-up cost: rerun and mcap load only when recording.
            from hgrl.recording.recorder import EpisodeRecorder  # noqa: PLC0415

            observer = EpisodeRecorder(
                cfg,
                rrd=args.record,
                mcap=args.trace,
                overwrite=args.overwrite,
                checkpoint=args.checkpoint,
                connect=args.connect,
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
        gui=args.gui,
    )
    if args.checkpoint is not None:
        row["checkpoint"] = str(args.checkpoint)
    write_json_atomic(args.out, row)
    wall = time.perf_counter() - start
    for k in (*METRICS, *(m for m in PLANNER_METRICS if m in row)):
        v = row[k]
        print(f"{k:>24}: {v:.2f}" if isinstance(v, float) else f"{k:>24}: {v}")
    print(f"wrote {args.out} ({wall:.1f} s wall)")
    for path in (args.record, args.trace):
        if path is not None:
            print(f"wrote {path} ({path.stat().st_size / 1e6:.2f} MB)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
