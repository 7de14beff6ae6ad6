"""The table of a stage group beyond the paper (pipeline/yan-study/dvc.yaml, ...): the group's
rows beside the default graph's rows they are judged against, at the group's cells, as Tables 3
and 4 show them (the interquartile mean and 95 % interval per cell, the `trained` column), and
what each learned row changed against the resolver alone, paired by evaluation seed
(`hgrl.tables.vs_resolver`).

`python -m pipeline.beyond --title T --rows <the group's CSVs> --reference-rows <the default
graph's CSVs, or data/eval> [--references C ...] --logs <the learned rows' cell folders of
training logs, or data/logs> --out OUT` writes
OUT/<intersection>.csv, OUT/<intersection>_vs_resolver.csv, OUT/table.md, OUT/metrics.json
(the group's rows' flat metrics, for `dvc metrics diff`) and OUT/training_<method>.png (the
training curves of the group's learned rows, as the tables stage draws every method's); with
--scorecard, OUT/scorecard.csv and OUT/scorecard.md (the order study's lines). Named
files keep a stage's dependencies to its cells; a folder (data/eval) serves a group whose cells
the default graph may not have evaluated every reference at (the references are then absent)."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import pandas as pd

from hgrl import config, scorecard, tables
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.methods import LEARNED
from pipeline.common import run_stage
from pipeline.tables import caption, method_training_figures, read_rows, unfinished_note

VS_RESOLVER_TEXT = (
    "\n### What learning changed\n\nPer learned row: the share of its decisions executed otherwise than the "
    "resolver alone (every CAV Go) would have executed them in the same state, and its travel time minus the "
    "resolver row's (s), paired by evaluation seed; IQM [95 % interval]. A negative travel difference whose "
    "interval excludes 0 is a gain learning made over the rule.\n\n"
)


def read_files(paths: list[Path], option: str) -> pd.DataFrame:
    """Per-episode rows of the named CSVs, or of every CSV of a named folder (each must exist)."""
    missing = [str(f) for f in paths if not f.exists()]
    if missing:
        raise ConfigError(f"{option}: {', '.join(missing)} missing (run the stages that write them first)")
    # a folder as the tables stage reads one (its learned rows must name their training run)
    return pd.concat([read_rows(p) if p.is_dir() else pd.read_csv(p) for p in paths], ignore_index=True)


def read_log_folders(folders: list[Path]) -> dict[str, pd.DataFrame]:
    """The training logs by run name: of a cell folder (<cell>/s<seed>.csv), or of every cell folder
    of a folder of them (data/logs)."""
    logs: dict[str, pd.DataFrame] = {}
    for folder in folders:
        if not folder.is_dir():
            raise ConfigError(f"--logs: {folder} is not a folder of training logs")
        cells = [folder] if any(folder.glob("s*.csv")) else sorted(p for p in folder.iterdir() if p.is_dir())
        logs.update({f"{c.name}-{f.stem}": pd.read_csv(f) for c in cells for f in sorted(c.glob("s*.csv"))})
    return logs


def build(
    cfg: Config,
    title: str,
    mine: pd.DataFrame,
    references: pd.DataFrame,
    logs: dict[str, pd.DataFrame],
    out: Path,
    card: bool = False,
) -> None:
    """The group's tables: at each intersection its rows have, its rows and the references' at the
    same penetrations and demands; with `card`, the order study's scorecard lines on them
    (`hgrl.scorecard.group_scorecard`)."""
    cells = mine[["intersection", "penetration"]].drop_duplicates()
    refs = references.merge(cells, on=["intersection", "penetration"])
    rows = pd.concat([mine, refs], ignore_index=True)
    text = caption(cfg, title, rows, logs)
    for x in sorted(mine["intersection"].unique()):
        demands = sorted(mine.loc[mine["intersection"] == x, "demand_vph"].unique())
        rates = sorted(mine.loc[mine["intersection"] == x, "penetration"].unique())
        frame = tables.main_table(rows, x, demands, rates, logs)
        effect = tables.vs_resolver(rows, x, demands, rates)
        _write(out / f"{x}.csv", lambda tmp, f=frame: f.to_csv(tmp, index=False, float_format="%.4f"))
        text += f"\n## Intersection {x}\n\n" + tables.to_markdown(frame) + unfinished_note(frame)
        if not effect.empty:
            _write(out / f"{x}_vs_resolver.csv", lambda tmp, f=effect: f.to_csv(tmp, index=False, float_format="%.4f"))
            text += VS_RESOLVER_TEXT + tables.to_markdown(effect, digits=2)
    _write(out / "table.md", lambda tmp: Path(tmp).write_text(text))
    if card:
        lines = scorecard.group_scorecard(rows)
        _write(out / "scorecard.csv", lambda tmp: lines.to_csv(tmp, index=False, float_format="%.4f"))
        note = (
            f"Training runs: seeds {', '.join(str(s) for s in cfg.train.seeds)}; evaluation seeds "
            f"{', '.join(str(s) for s in cfg.eval.seeds)}; {len(rows)} episodes in all. Every line is also in "
            f"`{out / 'scorecard.csv'}`.\n"
        )
        md = scorecard.to_markdown(lines, 0, note, group=True)
        _write(out / "scorecard.md", lambda tmp: Path(tmp).write_text(md))
        print(f"scorecard: {scorecard.counts(lines)} ({len(lines)} lines)", flush=True)
    learned = set(mine["controller"]) & set(LEARNED)
    if learned and logs:
        curves = tables.training_curves(logs)
        method_training_figures(out, curves[curves["method"].isin(learned)])
    metrics = {"scale": cfg.scale, **tables.flat_metrics(mine)}
    _write(out / "metrics.json", lambda tmp: Path(tmp).write_text(json.dumps(metrics, indent=1) + "\n"))
    print(f"wrote {out} ({len(mine)} rows of the group, {len(refs)} of the default graph)", flush=True)


def _write(path: Path, write) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, write)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pipeline.beyond", description=__doc__)
    p.add_argument("--title", required=True)
    p.add_argument("--rows", type=Path, nargs="+", required=True, help="the group's per-episode CSVs")
    p.add_argument(
        "--reference-rows", type=Path, nargs="+", required=True, help="the default graph's CSVs (or their folder)"
    )
    p.add_argument("--references", nargs="*", default=None, help="only these controllers' reference rows")
    p.add_argument(
        "--logs", type=Path, nargs="*", default=[], help="the learned rows' log folders (cells, or data/logs)"
    )
    p.add_argument("--scorecard", action="store_true", help="the order study's scorecard lines too")
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--params", default="params.yaml")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        cfg = config.load(args.params)
        mine = read_files(args.rows, "--rows")
        references = read_files(args.reference_rows, "--reference-rows")
        if args.references is not None:
            references = references[references["controller"].isin(args.references)]
        build(cfg, args.title, mine, references, read_log_folders(args.logs), args.out, args.scorecard)

    return run_stage("beyond", body)


if __name__ == "__main__":
    sys.exit(main())
