"""Stages `robustness_*` (beyond the paper): the models trained without faults, evaluated under
each fault of `faults` alone at each of its levels (`robustness` in params.yaml); HGRL also
trained under one fault level; the table and one figure per fault.

  evaluate --fault <name>   every level of one fault (`none`: the fault-free rows of the same
                            cells; `hdv_variability`: every controller, the rules included)
  train --penetration <p>   HGRL trained under `robustness.train_fault` = `train_level`
  trained --penetration <p> that model at level 0 and every level of its fault
  table                     data/results/robustness: table.csv / table.md and figures/<fault>.png
"""

from __future__ import annotations

import argparse
import sys
import tempfile
from pathlib import Path

import pandas as pd
import yaml

from hgrl import config
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.evaluation import Job, evaluate_jobs
from hgrl.methods import LABELS
from hgrl.stats import cell_stats
from hgrl.study import Cell, cell_name
from hgrl.tables import to_markdown as cells_markdown
from pipeline import train as train_stage
from pipeline.common import run_stage

NONE = "none"  # the fault-free level of every fault
HDV = "hdv_variability"
TRAINED = "hgrl_robust"  # the name of HGRL trained under the study's fault, in rows and folders
METRICS = ("travel_time_s", "waiting_time_s", "n_unfinished", "min_ttc_s", "ttc_p5_s", "min_pet_s", "ttc_conflicts")


def faults_of(cfg: Config) -> list[str]:
    """Every fault the study evaluates, in order, `none` first."""
    return [NONE, *cfg.robustness.faults]


def _levels(cfg: Config, fault: str) -> tuple[float, ...]:
    if fault == NONE:
        return (0.0,)
    if fault == HDV:
        return (1.0,)
    return cfg.robustness.levels[fault]


def _cells(cfg: Config, penetration: float) -> list[Cell]:
    r = cfg.robustness
    return [Cell(r.intersection, r.demand_vph, penetration, s) for s in cfg.eval.seeds]


def _jobs(cfg: Config, fault: str, level: float, controller: str, folder: Path | None, penetration: float) -> list[Job]:
    """The episodes of one controller (each training run of a learned one) under one fault level."""
    faulted = cfg if fault == NONE else cfg.replace("faults", **cfg.robustness.fault(fault, level))
    runs = [None] if folder is None else [folder / f"s{s}.pt" for s in cfg.train.seeds]
    return [Job(faulted, controller, run, cell) for run in runs for cell in _cells(cfg, penetration)]


def _evaluate(groups: list[tuple[str, float, list[Job]]], scn: str) -> pd.DataFrame:
    """Rows of every (fault, level, jobs) group, in one pool of evaluation workers."""
    jobs = [j for _, _, group in groups for j in group]
    rows = evaluate_jobs(jobs, scn, jobs[0].cfg.eval.workers, log=lambda s: print(s, flush=True))
    rows["fault"] = [f for f, _, group in groups for _ in group]
    rows["level"] = [v for _, v, group in groups for _ in group]
    return rows


def evaluate(cfg: Config, fault: str, policies: Path, scn: str) -> pd.DataFrame:
    """Rows of every controller the fault concerns, at every level of it and every penetration
    of the study: the learned ones always (they observe), the rules under HDV variability and
    fault-free (the truth drives them: an observation fault cannot touch them)."""
    if fault not in faults_of(cfg):
        raise ConfigError(f"--fault: {fault!r} is not a fault of the study (one of {', '.join(faults_of(cfg))})")
    r = cfg.robustness
    controllers = [*r.learned, *(r.rules if fault in (NONE, HDV) else ())]
    groups = []
    for p in r.penetrations:
        for level in _levels(cfg, fault):
            for c in controllers:
                folder = policies / cell_name(r.intersection, p, c) if c in r.learned else None
                groups.append((fault, level, _jobs(cfg, fault, level, c, folder, p)))
    return _evaluate(groups, scn)


def trained(cfg: Config, folder: Path, penetration: float, scn: str) -> pd.DataFrame:
    """HGRL trained under the study's fault, fault-free and at every level of that fault."""
    r = cfg.robustness
    groups = [(NONE, 0.0, _jobs(cfg, NONE, 0.0, "hgrl", folder, penetration))]
    groups += [
        (r.train_fault, v, _jobs(cfg, r.train_fault, v, "hgrl", folder, penetration)) for v in r.levels[r.train_fault]
    ]
    rows = _evaluate(groups, scn)
    rows["controller"] = TRAINED
    return rows


def train_params(cfg: Config, params: str | Path) -> dict:
    """params.yaml with the study's training fault set: what the faulted HGRL trains with."""
    data = yaml.safe_load(Path(params).read_text())
    r = cfg.robustness
    data.setdefault("faults", {}).update(r.fault(r.train_fault, r.train_level))
    config.from_dict(config.apply_scale(dict(data)))  # validated before any training
    return data


def table(rows: pd.DataFrame) -> pd.DataFrame:
    """Per (fault, level, controller, penetration): IQM and 95 % interval of each metric over
    training runs x evaluation seeds (hgrl.stats)."""
    return cell_stats(rows, ["fault", "level", "controller", "penetration"], METRICS, sort=True)


def to_markdown(cells: pd.DataFrame, cfg: Config) -> str:
    r = cfg.robustness
    out = cells.copy()
    out.insert(2, "model", [_label(c) for c in out["controller"]])
    out = out.drop(columns="controller")
    head = (
        f"# Robustness: Intersection {r.intersection}, {r.demand_vph:g} veh/h\n\n"
        "The models trained without faults, evaluated under one fault at a time (`faults` in params.yaml; "
        f"level 0: none). {_label(TRAINED)} was trained under {r.train_fault} = {r.train_level:g}. Faults "
        "of what the policy observes do not reach the rules (the truth drives them): their rows are at "
        "level 0 and under HDV variability only. Each cell: IQM over training runs x evaluation seeds "
        f"{', '.join(str(s) for s in cfg.eval.seeds)} [95 % stratified bootstrap interval]; times in s.\n\n"
    )
    return head + cells_markdown(out, digits=2)


def _label(controller: str) -> str:
    return "HGRL (trained with the fault)" if controller == TRAINED else LABELS[controller]


def _figure(path: Path, cells: pd.DataFrame, fault: str) -> None:
    """Travel time and minimum TTC against the fault's level, one colour per model, one line
    style per penetration, 95 % bands; level 0 is the fault-free row."""
    import matplotlib  # noqa: PLC0415  (start-up cost: figures only in the table stage)

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    sel = cells[cells["fault"].isin([NONE, fault])]
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), constrained_layout=True)
    colours = plt.get_cmap("tab10")
    models = sorted(sel["controller"].unique(), key=str)
    styles = ["-", "--", ":", "-."]
    for ax, metric, label in zip(
        axes, ("travel_time_s", "min_ttc_s"), ("travel time [s]", "minimum TTC [s]"), strict=True
    ):
        for k, c in enumerate(models):
            for j, p in enumerate(sorted(sel["penetration"].unique(), reverse=True)):
                part = sel[(sel["controller"] == c) & (sel["penetration"] == p)].sort_values("level")
                if len(part) < 2:
                    continue
                x = part["level"].to_numpy(float)
                ax.plot(x, part[metric], styles[j % 4], marker="o", color=colours(k), label=f"{_label(c)}, p {p:g}")
                ax.fill_between(x, part[f"{metric}_lo"], part[f"{metric}_hi"], color=colours(k), alpha=0.15)
        ax.set_xlabel(f"{fault} (0: no fault)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"Robustness to {fault}")
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda tmp: fig.savefig(tmp, dpi=110, format="png", metadata={"Software": None}))
    plt.close(fig)


def build(cfg: Config, robustness_dir: Path, out: Path) -> pd.DataFrame:
    files = sorted(robustness_dir.glob("*.csv"))
    if not files:
        raise ConfigError(f"--robustness: no rows in {robustness_dir}")
    rows = pd.concat([pd.read_csv(f) for f in files], ignore_index=True)
    cells = table(rows)
    atomic_write(out / "table.csv", lambda tmp: cells.to_csv(tmp, index=False))
    atomic_write(out / "table.md", lambda tmp: Path(tmp).write_text(to_markdown(cells, cfg)))
    for fault in faults_of(cfg)[1:]:
        _figure(out / "figures" / f"{fault}.png", cells, fault)
    return cells


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.robustness` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.robustness", description=__doc__)
    sub = p.add_subparsers(dest="what", required=True)
    e = sub.add_parser("evaluate")
    e.add_argument("--fault", required=True)
    e.add_argument("--policies", type=Path, default=Path("data/policies"))
    t = sub.add_parser("train")
    t.add_argument("--penetration", required=True)
    t.add_argument("--logs", type=Path, required=True)
    t.add_argument("--state", type=Path, required=True)
    d = sub.add_parser("trained")
    d.add_argument("--penetration", type=float, required=True)
    d.add_argument("--checkpoint", type=Path, required=True)
    b = sub.add_parser("table")
    b.add_argument("--robustness", type=Path, required=True)
    for q in (e, t, d, b):
        q.add_argument("--out", type=Path, required=True)
        q.add_argument("--params", default="params.yaml")
        q.add_argument("--scenario-dir", default="data/scenarios")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def write(rows: pd.DataFrame) -> None:
        rows["scale"] = cfg.scale
        atomic_write(args.out, lambda tmp: rows.to_csv(tmp, index=False))
        print(f"wrote {args.out} ({len(rows)} episodes)")

    cfg: Config | None = None

    def body() -> None:
        nonlocal cfg
        cfg = config.load(args.params)
        if args.what == "evaluate":
            write(evaluate(cfg, args.fault, args.policies, args.scenario_dir))
        elif args.what == "trained":
            write(trained(cfg, args.checkpoint, args.penetration, args.scenario_dir))
        elif args.what == "table":
            cells = build(cfg, args.robustness, args.out)
            print(f"wrote {args.out} ({len(cells)} cells)")

    if args.what == "train":
        try:
            cfg = config.load(args.params)
            data = train_params(cfg, args.params)
        except ConfigError as err:
            print(f"error: stage robustness: {err}", file=sys.stderr)
            return 2
        with tempfile.TemporaryDirectory(prefix="hgrl-robust-") as tmp:
            params = Path(tmp) / "params.yaml"
            params.write_text(yaml.safe_dump(data, sort_keys=False))
            return train_stage.main(
                [
                    "--method",
                    "hgrl",
                    "--intersection",
                    cfg.robustness.intersection,
                    "--penetration",
                    args.penetration,
                    "--out",
                    str(args.out),
                    "--logs",
                    str(args.logs),
                    "--state",
                    str(args.state),
                    "--params",
                    str(params),
                ]
            )
    return run_stage("robustness", body)


if __name__ == "__main__":
    sys.exit(main())
