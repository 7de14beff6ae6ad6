"""The network study's stages (pipeline/network-study/dvc.yaml; params.yaml `network_study`):

- `scenarios`: every study network (unsignalized, and fixed-time without and with a green wave)
  and the demand file of every evaluated (network, demand, penetration, seed), with Intersection
  I's network that the zero-shot rows' policy files are checked against;
- `train`: HGRL trained on one network at one penetration, one run per training seed (as the
  default study's `pipeline.train`: resumable states in --state, policy files in --out, logs in --logs);
- `evaluate`: one row of the study on one network, every cell, as per-episode rows (CSV);
- `record`: one HGRL episode of network_study.recording as a rerun recording (every junction's
  graph on the network map) and its metrics beside it (`.json`, the part in git and the lock entry);
- `table`: data/results/network/network.md (IQM, intervals, paired differences to the resolver),
  the figure and the tracked metrics.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

import pandas as pd

from hgrl import config, scenario
from hgrl.atomic import atomic_write
from hgrl.config import ConfigError
from hgrl.network import scenario as network_scenario
from pipeline import train as trainer
from pipeline.common import run_stage

ROWS_DIR = Path("data/network/rows")


def scenarios(cfg: config.Config, out: Path) -> None:
    study = cfg.network_study
    scenario.build_network(cfg, study.zero_shot_from, False, out)
    for name in study.networks:
        print(network_scenario.build_network(cfg, name, out).net_file, flush=True)
        if "tl" in study.rules:
            print(network_scenario.build_network(cfg, name, out, signalized=True).net_file, flush=True)
        if "tl_wave" in study.rules:
            print(network_scenario.build_network(cfg, name, out, signalized=True, green_wave=True).net_file, flush=True)
        n = 0
        for d in cfg.scenario.networks[name].demand_vph:
            for p in study.penetrations:
                for s in cfg.eval.seeds:
                    network_scenario.build(cfg, name, d, p, s, out_dir=out)
                    n += 1
        print(f"{name}: {n} demand files", flush=True)


def _network_cli(argv: list[str]) -> int:
    from hgrl.cli import network  # noqa: PLC0415  (torch and PyG: only where the runs train in this process)

    return network.main(argv)


def train(cfg: config.Config, args: argparse.Namespace) -> int:
    """The cell's runs, as `pipeline.train` runs a default cell's (its seeds at once where the
    update is one thread)."""
    if args.network not in cfg.network_study.networks:
        raise ConfigError(f"--network: {args.network!r} is not one of network_study.networks")
    if args.penetration not in cfg.network_study.penetrations:
        raise ConfigError(f"--penetration: {args.penetration:g} is not one of network_study.penetrations")

    def one(seed: int, scenario_dir: Path, separate: bool) -> int:
        argv = ["train", "--network", args.network, "--penetration", str(args.penetration), "--seed", str(seed)]
        argv += ["--method", args.method, "--params", args.params, "--scenario-dir", str(scenario_dir)]
        cli = (lambda a: trainer.run_module(a, f"s{seed}: ", "hgrl.cli.network")) if separate else _network_cli
        return trainer.train_seed(args, seed, argv, cli)

    jobs = trainer.default_jobs(cfg, args.method)
    return trainer.train_seeds(cfg.train.seeds, min(jobs, len(cfg.train.seeds)), one)


def evaluate(cfg: config.Config, args: argparse.Namespace) -> None:
    from hgrl.network import study  # noqa: PLC0415  (torch loads only where a row is evaluated)

    if args.network not in cfg.network_study.networks:
        raise ConfigError(f"--network: {args.network!r} is not one of network_study.networks")
    rows = study.study_rows(cfg)
    if args.row not in rows:
        raise ConfigError(f"--row: {args.row!r} is not a row of network_study ({', '.join(rows)})")
    pens = cfg.network_study.penetrations if args.penetration is None else (args.penetration,)
    if any(p not in cfg.network_study.penetrations for p in pens):
        raise ConfigError(f"--penetration: {args.penetration:g} is not one of network_study.penetrations")
    jobs = study.jobs_of(cfg, args.network, args.row, args.policies, args.zero_shot_policies, pens)
    frame = study.evaluate(jobs, args.scenarios, cfg.eval.workers)
    atomic_write(args.out, lambda tmp: frame.to_csv(tmp, index=False))
    print(f"wrote {args.out} ({len(frame)} episodes)")


def record(cfg: config.Config, args: argparse.Namespace) -> None:
    """One HGRL episode of network_study.recording (its first demand and penetration, the first
    evaluation seed, the policy of record.train_seed) as a rerun recording, and the episode's
    metadata and row as JSON beside it (the part a clone finds in git: its bytes repeat)."""
    from hgrl.controllers import seed_episode  # noqa: PLC0415
    from hgrl.network import study  # noqa: PLC0415
    from hgrl.network.episode import run_network_episode  # noqa: PLC0415
    from hgrl.recording.network_log import NetworkRecorder  # noqa: PLC0415

    name = cfg.network_study.recording
    if name is None:
        raise ConfigError("network_study.recording: no network to record (null)")
    d, p, s = cfg.scenario.networks[name].demand_vph[0], cfg.network_study.penetrations[0], cfg.eval.seeds[0]
    t = cfg.record.train_seed
    job = study.NetworkJob(cfg, "hgrl", name, d, p, s, args.policies / f"{name}-p{p}-hgrl" / f"s{t}.pt", name, t)
    controller = study.controller_of(job, args.scenarios)
    seed_episode(controller, s)
    for f in args.out.glob("*") if args.out.is_dir() else ():  # persist: an earlier run's files go
        if f.suffix in (".rrd", ".json"):
            f.unlink()
    out = args.out / f"{name}-hgrl-d{d:g}-p{p:g}-s{s}.rrd"
    meta = {"controller": "hgrl", "network": name, "demand_vph": f"{d:g}", "penetration": f"{p:g}", "seed": str(s)}
    row, _ = run_network_episode(
        cfg, controller, name, d, p, s, scenario_dir=args.scenarios, observer=NetworkRecorder(out, meta)
    )
    summary = out.with_suffix(".json")  # what the lock entry covers (the .rrd's bytes differ from run to run)
    text = json.dumps({**meta, "row": row}, indent=1, sort_keys=True, default=float) + "\n"
    atomic_write(summary, lambda tmp: Path(tmp).write_text(text))
    print(f"wrote {out} and {summary} (travel {row['travel_time_s']:.1f} s, {row['decisions']} decisions)")


def table(cfg: config.Config, args: argparse.Namespace) -> None:
    from hgrl.network import study  # noqa: PLC0415

    files = sorted(args.rows.glob("*.csv"))
    if not files:
        raise ConfigError(f"--rows: no rows in {args.rows}")
    rows = pd.concat([pd.read_csv(f) for f in files], ignore_index=True)
    cells = study.network_table(rows, study.study_rows(cfg))
    atomic_write(args.out, lambda tmp: Path(tmp).write_text(study.to_markdown(cells) + "\n"))
    metrics = {
        f"{c.network}/d{c.demand_vph:g}/p{c.penetration:g}/{c.controller}/{m}": float(c[m])
        for _, c in cells.iterrows()
        for m in study.NETWORK_METRICS
        if math.isfinite(c[m])
    }
    atomic_write(args.metrics, lambda tmp: Path(tmp).write_text(json.dumps(metrics, indent=1, sort_keys=True) + "\n"))
    figure(cells, args.figure)
    print(f"wrote {args.out}, {args.metrics}, {args.figure}")


def figure(cells: pd.DataFrame, out: Path) -> None:
    """Travel time per row, one panel per network and demand, with the 95 % intervals."""
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    from hgrl.network.study import LABELS  # noqa: PLC0415

    panels = list(cells.groupby(["network", "demand_vph", "penetration"], sort=False))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2 * len(panels), 3.8), squeeze=False)
    for ax, ((network, d, p), group) in zip(axes[0], panels, strict=True):
        y = group["travel_time_s"].to_numpy()
        err = [y - group["travel_time_s_lo"].to_numpy(), group["travel_time_s_hi"].to_numpy() - y]
        names = [LABELS.get(c, c) for c in group["controller"]]
        ax.barh(range(len(y)), y, xerr=err, color="#4a7fb5", capsize=3)
        ax.set_yticks(range(len(y)), names, fontsize=8)
        ax.invert_yaxis()
        ax.set_xlabel("travel time [s]")
        ax.set_title(f"{network}, {d:g} veh/h, p {p:g}", fontsize=9)
    fig.tight_layout()

    def write(tmp: str) -> None:
        fig.savefig(tmp, format="png", dpi=110, metadata={"Software": None})

    atomic_write(out, write)
    plt.close(fig)


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.network` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.network", description=__doc__)
    p.add_argument("--params", default="params.yaml")
    sub = p.add_subparsers(dest="command", required=True)
    s = sub.add_parser("scenarios")
    s.add_argument("--out", type=Path, default=Path("data/network/scenarios"))
    r = sub.add_parser("train")
    r.add_argument("--network", required=True)
    r.add_argument("--penetration", type=float, required=True)
    r.add_argument("--method", default="hgrl", choices=("hgrl", "wang"), help="what trains on the network")
    r.add_argument("--out", type=Path, required=True, help="the cell's folder of policy files")
    r.add_argument("--logs", type=Path, required=True, help="the cell's folder of training logs")
    r.add_argument("--state", type=Path, required=True, help="the cell's folder of resumable training states")
    e = sub.add_parser("evaluate")
    e.add_argument("--network", required=True)
    e.add_argument("--row", required=True)
    e.add_argument("--penetration", type=float, default=None, help="one of network_study.penetrations (default: all)")
    e.add_argument("--scenarios", type=Path, default=Path("data/network/scenarios"))
    e.add_argument("--policies", type=Path, default=Path("data/network/policies"), help="the networks' own")
    e.add_argument("--zero-shot-policies", type=Path, default=Path("data/policies"), help="the default study's")
    e.add_argument("--out", type=Path, required=True)
    c = sub.add_parser("record")
    c.add_argument("--scenarios", type=Path, default=Path("data/network/scenarios"))
    c.add_argument("--policies", type=Path, default=Path("data/network/policies"))
    c.add_argument("--out", type=Path, default=Path("data/network/recordings"))
    t = sub.add_parser("table")
    t.add_argument("--rows", type=Path, default=ROWS_DIR)
    t.add_argument("--out", type=Path, default=Path("data/results/network/network.md"))
    t.add_argument("--figure", type=Path, default=Path("data/results/network/network.png"))
    t.add_argument("--metrics", type=Path, default=Path("data/results/network/metrics.json"))
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    code = 0

    def body() -> None:
        nonlocal code
        cfg = config.load(args.params)
        if args.command == "scenarios":
            scenarios(cfg, args.out)
        elif args.command == "train":
            code = train(cfg, args)
        elif args.command == "evaluate":
            evaluate(cfg, args)
        elif args.command == "record":
            record(cfg, args)
        else:
            table(cfg, args)

    return run_stage(f"network {args.command}", body) or code


if __name__ == "__main__":
    sys.exit(main())
