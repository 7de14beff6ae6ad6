"""Stage `tables`: Tables 3, 4 and 6 (CSV + Markdown, IQM and 95 % interval per cell), the
reproduction scorecard against the paper's figures (data/paper), the flat metrics JSON, the plot
data (DVC plots) and the same plots as PNG figures."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import pandas as pd

from hgrl import config, scorecard, tables
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.methods import LEARNED
from hgrl.metrics import METRICS, PLOTTED_METRICS, SAFETY_METRICS
from hgrl.stats import RUN
from hgrl.study import cell_name
from pipeline.common import run_stage


def read_rows(eval_dir: Path) -> pd.DataFrame:
    """Every per-episode CSV in `eval_dir`; a learned controller's rows must name their training
    run (`train_seed`): rows of an earlier single-seed layout are refused, not mixed in."""
    files = sorted(eval_dir.glob("*.csv"))
    if not files:
        raise ConfigError(f"--eval: no per-episode CSV files in {eval_dir}")
    frames = []
    for f in files:
        rows = pd.read_csv(f)
        learned = rows["controller"].isin(LEARNED)
        if learned.any() and (RUN not in rows or rows.loc[learned, RUN].isna().any()):
            raise ConfigError(f"--eval: {f} has learned-controller rows without `{RUN}` (a stale file? remove it)")
        frames.append(rows)
    return pd.concat(frames, ignore_index=True)


def _write_text(path: Path, text: str) -> None:
    atomic_write(path, lambda tmp: Path(tmp).write_text(text))


def _write_csv(path: Path, frame: pd.DataFrame) -> None:
    atomic_write(path, lambda tmp: frame.to_csv(tmp, index=False, float_format="%.4f"))


def _scale_note(cfg: Config, logs: dict[str, pd.DataFrame]) -> str:
    """What a table's title says of a scale whose models are not the study's converged ones
    (empty at the default scale): quick, with the most updates any run had (from its log)."""
    if cfg.scale == "smoke":
        return "smoke scale: tiny budgets, not results"
    if cfg.scale == "quick":
        most = max((int(log["iteration"].iloc[-1]) for log in logs.values() if len(log)), default=0)
        return f"quick scale: at most {most} updates per run, not converged"
    return ""


def caption(cfg: Config, title: str, rows: pd.DataFrame, logs: dict[str, pd.DataFrame]) -> str:
    seeds = ", ".join(str(s) for s in cfg.eval.seeds)
    note = _scale_note(cfg, logs)
    scale = {
        "smoke": "**Scale: smoke** (tiny budgets: these numbers only show that the pipeline runs; they are not "
        "results)",
        "quick": "**Scale: quick** (a short training budget for a small machine: the learned rows come from "
        "models that have not converged, see their `trained` column)",
    }.get(cfg.scale, "Scale: default (every learned run trained to its plateau or its cap, see the `trained` column)")
    title = f"{title} ({note})" if note else title
    return (
        f"# {title}\n\n{scale}. Each cell: the interquartile mean (IQM) over training runs (seeds "
        f"{', '.join(str(s) for s in cfg.train.seeds)}) x evaluation seeds {seeds}, and in brackets its 95 % "
        "stratified bootstrap interval over the training runs (rliable's method; for a rule or the planner, which "
        "have no training run, over the evaluation seeds). Travel and waiting time in s, fuel in mL, over every "
        "vehicle of the measured window; "
        "depart delay (s, the insertion backlog) and unfinished trips (vehicles of the window that never "
        "left) show where a low travel time comes from keeping vehicles out. "
        f"{len(rows)} episodes in all. `trained`, per learned row and training run in seed order: the update at "
        "which its plateau test first held, or `cap N` where the cap ended it after N updates; then each run's "
        "final policy entropy (nats; Wang: the share of greedy actions its last update changed).\n\n"
    )


def order_note(rows: pd.DataFrame, intersection: str) -> str:
    """A line under a table naming the passing order Resolver (best order) ran under at each rate
    (chosen on training seeds by the stage `select_order`); empty without its rows."""
    mine = rows[(rows["controller"] == "resolver_best") & (rows["intersection"] == intersection)]
    if mine.empty or "resolver_order" not in mine:
        return ""
    chosen = mine.groupby("penetration")["resolver_order"].first()
    at = "; ".join(f"p {p:g}: `{o}`" for p, o in chosen.items())
    return (
        f"\n**Resolver (best order)**, the passing order chosen on training scenario seeds (stage `select_order`, "
        f"`resolver.order`): {at}.\n"
    )


def unfinished_note(frame: pd.DataFrame) -> str:
    """A line under a table naming the rows that leave trips unfinished (IQM per episode above 0 at
    some demand), with their counts: their travel time is read with these (a trip that never
    ended counts up to the episode's end); empty where every row finishes its trips."""
    columns = [c for c in frame.columns if c == "n_unfinished" or c.endswith("_n_unfinished")]
    marked = []
    for _, row in frame.iterrows():
        counts = [(c.removesuffix("n_unfinished")[1:-1], row[c]) for c in columns if row[c] > 0]  # (demand or "", n)
        if counts:
            at = ", ".join(f"{n:g} at {d} veh/h" if d else f"{n:g}" for d, n in counts)
            where = f" at p {row['penetration']:g}" if "penetration" in frame else ""
            marked.append(f"{row['model']}{where} ({at})")
    if not marked:
        return ""
    return (
        f"\n**Rows that leave trips unfinished** (IQM per episode): {'; '.join(marked)}. Read their travel "
        "and waiting times with these counts: a trip that never ended counts up to the episode's end.\n"
    )


def _split_safety(frame: pd.DataFrame) -> tuple[pd.DataFrame, pd.DataFrame | None]:
    """A table's columns without and with the surrogate safety measures (one Markdown block each;
    the CSV keeps them together)."""
    is_safety = [
        any(c.endswith(m) or c.endswith(f"{m}_lo") or c.endswith(f"{m}_hi") for m in SAFETY_METRICS)
        for c in frame.columns
    ]
    head = [c for c in frame.columns if c in ("model", "penetration")]
    safety_cols = [c for c, s in zip(frame.columns, is_safety, strict=True) if s]
    general = frame[[c for c, s in zip(frame.columns, is_safety, strict=True) if not s]]
    return general, (frame[head + safety_cols] if safety_cols else None)


def _safety_caption(cfg: Config) -> str:
    s = cfg.safety
    return (
        "\n## Surrogate safety\n\nSUMO's ssm device on every vehicle (range "
        f"{s.range_m:g} m). Per measured vehicle its minimum time-to-collision (TTC) and post-encroachment "
        f"time (PET) over its encounters; a vehicle with no encounter below {s.ttc_log_s:g} s TTC / "
        f"{s.pet_log_s:g} s PET counts as that cap. min_*: the episode's minimum, *_p5: its 5th percentile "
        f"over the measured vehicles (s). Conflicts: vehicle pairs whose TTC fell below {s.ttc_conflict_s:g} s "
        f"or PET below {s.pet_conflict_s:g} s. IQM [95 % interval] as above.\n\n"
    )


def _save_png(fig, path: Path, top_in: float = 0.0) -> None:
    """Lay out (keeping `top_in` inches at the top for the figure's title), write atomically (no
    software tag: the bytes depend on the data only), close."""
    fig.tight_layout(rect=(0, 0, 1, 1 - top_in / fig.get_figheight()))
    atomic_write(path, lambda tmp: fig.savefig(tmp, format="png", metadata={"Software": None}))
    plt.close(fig)


def _figure(path: Path, curves: pd.DataFrame, ylabel: str, title: str, xlabel: str, marker: str | None) -> None:
    fig, ax = plt.subplots(figsize=(6, 4), dpi=100)
    x = curves.columns[0]
    for col in curves.columns[1:]:
        ax.plot(curves[x], curves[col], marker=marker, label=col)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    _save_png(fig, path)


REFERENCE_MARKERS = ("s", "D", "^", "v")


def _colours(models: list[str]) -> dict[str, tuple]:
    cmap = plt.get_cmap("tab10")
    return {m: cmap(i % 10) for i, m in enumerate(models)}


def _penetration_figure(path: Path, curves: pd.DataFrame, metric: str, title: str) -> None:
    """Metric vs penetration, one panel per demand (veh/h per entrance, ascending; shared y
    axis): one colour per model, its IQM over training runs x evaluation seeds as a line and the
    95 % bootstrap interval as a band; the references (TL, NoTL) as marks with interval bars at
    p = 1.0, side by side."""
    demands = sorted(curves["demand_vph"].unique()) or [None]
    fig, axes = plt.subplots(1, len(demands), figsize=(2.2 + 3.6 * len(demands), 4.2), dpi=100, sharey=True)
    axes = [axes] if len(demands) == 1 else list(axes)
    models = list(dict.fromkeys(curves["model"]))
    colours = _colours(models)
    references = [m for m in models if m in {tables.LABELS[c] for c in tables.REFERENCES}]
    for ax, d in zip(axes, demands, strict=True):
        panel = curves[curves["demand_vph"] == d]
        for model in models:
            line = panel[panel["model"] == model]
            if line.empty:
                continue
            if model in references:
                k = references.index(model)
                ax.errorbar(
                    line["penetration"] + 0.015 * (k - (len(references) - 1) / 2),
                    line[metric],
                    yerr=[(line[metric] - line["lo"]).fillna(0.0), (line["hi"] - line[metric]).fillna(0.0)],
                    fmt=REFERENCE_MARKERS[k % len(REFERENCE_MARKERS)],
                    color=colours[model],
                    ms=5,
                    capsize=2,
                    label=model,
                )
                continue
            ax.plot(line["penetration"], line[metric], "-", marker="o", ms=3, color=colours[model], label=model)
            ax.fill_between(line["penetration"], line["lo"], line["hi"], color=colours[model], alpha=0.15, lw=0)
        ax.set_title(f"{d:g} veh/h per entrance" if d is not None else "", fontsize=9)
        ax.set_xlabel("CAV penetration rate")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel(f"{METRICS[metric].label}, IQM")
    handles, labels = axes[0].get_legend_handles_labels()
    for ax in axes[1:]:  # a model absent from the first panel still gets its entry
        for h, lab in zip(*ax.get_legend_handles_labels(), strict=True):
            if lab not in labels:
                handles.append(h)
                labels.append(lab)
    axes[-1].legend(handles, labels, fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0), frameon=False)
    fig.suptitle(
        f"{title}: {METRICS[metric].label.split(' [')[0]} vs CAV penetration\n(IQM over training runs x evaluation "
        "seeds, 95 % bootstrap interval)",
        fontsize=10,
    )
    _save_png(fig, path)


def _training_figure(path: Path, curves: pd.DataFrame) -> None:
    """Every model's training: mean agent reward, policy entropy and the training episodes'
    travel time per update; one row of plots per intersection, one colour per method, one line
    per cell (the mean over its training seeds) with the spread over the seeds (min to max) as a
    band; a dot where a run reached its plateau."""
    curves = curves.assign(
        cell=curves["run"].str.rsplit("-", n=1).str[0], intersection=curves["run"].str.split("-").str[0]
    )
    intersections = sorted(curves["intersection"].unique())
    fig, axes = plt.subplots(len(intersections), 3, figsize=(13, 3.6 * len(intersections)), dpi=100, squeeze=False)
    methods = list(dict.fromkeys(curves["method"]))
    colours = _colours(methods)
    columns = (
        ("reward", "mean agent reward"),
        ("entropy", "policy entropy"),
        ("travel_time_s", "training travel time [s]"),
    )
    for row, x in zip(axes, intersections, strict=True):
        part_x = curves[curves["intersection"] == x]
        for ax, (col, label) in zip(row, columns, strict=True):
            shown = set()
            for _, cell in part_x.groupby("cell", sort=True):
                method = cell["method"].iloc[0]
                colour = colours[method]
                by_update = cell.groupby("iteration")[col]
                mean = by_update.mean()
                ax.plot(
                    mean.index,
                    mean.to_numpy(),
                    color=colour,
                    alpha=0.8,
                    lw=1,
                    label=None if method in shown else tables.LABELS.get(method, method),
                )
                shown.add(method)
                if cell["train_seed"].nunique() > 1:
                    ax.fill_between(mean.index, by_update.min(), by_update.max(), color=colour, alpha=0.12, lw=0)
                for _, run in cell.groupby("run"):
                    reached = run[run["plateau"] == 1]
                    if not reached.empty:  # where the run reached its plateau (config.TrainConfig)
                        ax.plot(reached["iteration"].iloc[:1], reached[col].iloc[:1], "o", color=colour, ms=3)
            ax.set_xlabel("update")
            ax.set_ylabel(label)
            ax.set_title(f"Intersection {x}", fontsize=9)
            ax.grid(alpha=0.3)
        row[0].legend(fontsize=7)
    fig.suptitle(
        "Training of every model (line: one cell, the mean over its training seeds; band: min to max over "
        "the seeds; dot: a run's plateau)",
        fontsize=10,
    )
    _save_png(fig, path)


def run_ends(cell: pd.DataFrame) -> dict[int, tuple[int, bool]]:
    """Per training seed of one cell's curves: (the update its run ended at, whether its plateau
    test held there); a run without a plateau ended at its cap, its last update."""
    ends = {}
    for seed, run in cell.groupby("train_seed"):
        reached = run.loc[run["plateau"] == 1, "iteration"]
        ends[int(seed)] = (int(reached.iloc[0]), True) if not reached.empty else (int(run["iteration"].iloc[-1]), False)
    return ends


def method_training_figures(folder: Path, curves: pd.DataFrame) -> list[Path]:
    """One figure per learned method, `training_<method>.png`: a row per cell it was trained at,
    its curves in the columns (mean agent reward; the policy's settling: entropy, or for DQN the
    share of greedy actions an update changed; the training episodes' travel time; their trips
    left unfinished, where the logs have them), a line per
    training seed, a dot where a run's plateau test first held and a cross where its cap ended it.
    A row's title gives each run's end, as the tables' `trained` column does."""
    curves = curves.assign(cell=curves["run"].str.rsplit("-", n=1).str[0])
    seeds = sorted(curves["train_seed"].unique())
    colours = {s: plt.get_cmap("tab10")(i % 10) for i, s in enumerate(seeds)}
    written = []
    order = sorted(curves["method"].unique(), key=lambda m: (LEARNED.index(m) if m in LEARNED else len(LEARNED), m))
    for method in order:
        part = curves[curves["method"] == method]
        cells = sorted(part["cell"].unique(), key=lambda c: (c.split("-")[0], c))
        settle = ("greedy_change", "greedy actions changed") if part["entropy"].isna().all() else ("entropy", "entropy")
        columns = (("reward", "mean agent reward"), settle, ("travel_time_s", "training travel time [s]"))
        if part["unfinished"].notna().any():  # logged from the verdicts issue on: a row that strands trips
            columns += (("unfinished", "trips unfinished per episode"),)
        width = 11 * len(columns) / 3
        fig, axes = plt.subplots(
            len(cells), len(columns), figsize=(width, 0.6 + 2.0 * len(cells)), dpi=72, squeeze=False
        )
        for row, cell in zip(axes, cells, strict=True):
            of_cell = part[part["cell"] == cell]
            ends = run_ends(of_cell)
            for seed, run in of_cell.groupby("train_seed"):
                at, reached = ends[seed]
                end = run[run["iteration"] == at]
                for ax, (col, _) in zip(row, columns, strict=True):
                    ax.plot(run["iteration"], run[col], color=colours[seed], lw=1, label=f"seed {seed}")
                    ax.plot(end["iteration"], end[col], "o" if reached else "x", color=colours[seed], ms=6)
            for ax, (_, label) in zip(row, columns, strict=True):
                ax.set_ylabel(label, fontsize=8)
                ax.grid(alpha=0.3)
            text = " / ".join(f"{at}" if reached else f"cap {at}" for at, reached in ends.values())
            row[1].set_title(f"{cell}: plateau at {text}", fontsize=9)
        for ax in axes[-1]:
            ax.set_xlabel("update")
        axes[0][0].legend(fontsize=7)
        label = tables.LABELS.get(method, method)
        fig.suptitle(f"Training of {label}, every cell (dot: plateau; cross: the cap ended the run)", fontsize=10)
        path = folder / f"training_{method}.png"
        _save_png(fig, path, top_in=0.4)
        written.append(path)
    return written


def _scorecard(cfg: Config, rows: pd.DataFrame, paper_dir: Path, out: Path, logs: dict[str, pd.DataFrame]) -> None:
    card, missing = scorecard.scorecard(scorecard.read_paper(paper_dir), rows)
    _write_csv(out / "scorecard.csv", card)
    note = _scale_note(cfg, logs)
    scale = f"**{note[0].upper()}{note[1:]}.** " if note else ""
    caption = (
        f"{scale}Training runs: seeds {', '.join(str(s) for s in cfg.train.seeds)}; evaluation seeds "
        f"{', '.join(str(s) for s in cfg.eval.seeds)}; {len(rows)} episodes in all. Every line is also in "
        "`data/results/scorecard.csv`.\n"
    )
    _write_text(out / "scorecard.md", scorecard.to_markdown(card, missing, caption))
    print(f"scorecard: {scorecard.counts(card)} ({len(card)} lines)", flush=True)


def build(cfg: Config, rows: pd.DataFrame, logs_dir: Path, out: Path, paper_dir: Path) -> None:
    a = cfg.ablation
    runs = tables.read_logs(logs_dir)
    specs = []
    for name, x in (("table3", "I"), ("table4", "II")):
        if x in cfg.scenario.intersections:
            demands = cfg.scenario.demand_vph[x]
            frame = tables.main_table(rows, x, demands, cfg.scenario.penetrations, runs)
            effect = tables.vs_resolver(rows, x, demands, cfg.scenario.penetrations)
            specs.append((name, x, f"Table {name[-1]}: Intersection {x}", frame, effect))
    if a.methods:
        frame = tables.ablation_table(rows, a.intersection, a.demand_vph, runs)
        specs.append(
            (
                "table6",
                None,
                f"Table 6: ablation ({a.intersection}, {a.demand_vph:g} veh/h, p {a.penetration})",
                frame,
                None,
            )
        )
    for name, x, title, frame, effect in specs:
        _write_csv(out / "tables" / f"{name}.csv", frame)
        general, safety = _split_safety(frame)
        text = caption(cfg, title, rows, runs) + tables.to_markdown(general) + unfinished_note(frame)
        if x is not None:
            text += order_note(rows, x)
        if safety is not None:
            text += _safety_caption(cfg) + tables.to_markdown(safety, digits=2)
        if effect is not None and not effect.empty:
            _write_csv(out / "tables" / f"{name}_vs_resolver.csv", effect)
            text += (
                "\n## What learning changed\n\nPer learned row, and the planner's: the share of its decisions "
                "executed otherwise than the resolver alone (every CAV Go) would have executed them in the same "
                "state, and its travel time minus the resolver row's (s), paired by evaluation seed; IQM [95 % "
                "interval] as above. A negative travel difference whose interval excludes 0 is a gain learning "
                "made over the rule. The planner (the resolver with a lookahead that knows the future arrivals: "
                "a clairvoyant reference, not a deployable controller; docs/planner.md) is shown at the cells it "
                "was evaluated at: its difference is what a Stop/Go policy over the resolver could gain with "
                "that foresight. At those cells each learned row also has its travel time minus the planner's "
                "(`travel_vs_planner_s`, paired the same way; – elsewhere); HGRL (planner-taught) is HGRL's network "
                "trained first to imitate the planner's decisions, then by PPO.\n\n"
                + tables.to_markdown(effect, digits=2)
            )
        _write_text(out / "tables" / f"{name}.md", text)
        print(f"{name}: {len(frame)} rows", flush=True)
    _scorecard(cfg, rows, paper_dir, out, runs)
    metrics = {"scale": cfg.scale, **tables.flat_metrics(rows)}
    _write_text(out / "metrics.json", json.dumps(metrics, indent=1) + "\n")
    for x in cfg.scenario.intersections:
        for m in PLOTTED_METRICS:
            curves = tables.penetration_curves(rows, x, m)
            _write_csv(out / "plots" / f"{x}_{m}.csv", curves)
            _penetration_figure(out / "figures" / f"{x}_{m}.png", curves, m, f"Intersection {x}")
    if runs:
        training = tables.training_curves(runs)
        _write_csv(out / "plots" / "training.csv", training)
        _training_figure(out / "figures" / "training.png", training)
        method_training_figures(out / "figures", training)
    logs: dict[str, list[pd.DataFrame]] = {}
    for method in (*a.methods, "hgrl") if a.methods else ():
        for seed in cfg.train.seeds:
            log_file = logs_dir / cell_name(a.intersection, a.penetration, method) / f"s{seed}.csv"
            if not log_file.is_file():
                raise ConfigError(f"--logs: training log {log_file} is missing")
            logs.setdefault(method, []).append(pd.read_csv(log_file))
    if logs:
        returns = tables.return_curves(logs)
        _write_csv(out / "plots" / "ablation_returns.csv", returns)
        title = "Training (ablation)"
        _figure(out / "figures" / "ablation_returns.png", returns, "mean agent reward", title, "PPO update", None)
    print(f"wrote {out} ({len(metrics) - 1} metrics)")


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.tables` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.tables", description=__doc__)
    p.add_argument("--eval", type=Path, default=Path("data/eval"), help="folder of per-episode CSV files")
    p.add_argument("--logs", type=Path, default=Path("data/logs"), help="folder of the cells' training logs")
    p.add_argument("--paper", type=Path, default=Path("data/paper"), help="folder of the paper's published tables")
    p.add_argument("--out", type=Path, default=Path("data/results"))
    p.add_argument("--params", default="params.yaml")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)

    def body() -> None:
        cfg = config.load(args.params)
        build(cfg, read_rows(args.eval), args.logs, args.out, args.paper)

    return run_stage("tables", body)


if __name__ == "__main__":
    sys.exit(main())
