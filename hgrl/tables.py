"""Per-episode evaluation rows -> the paper's Tables 3, 4 and 6: per cell the interquartile mean
over training runs x evaluation seeds and its stratified bootstrap 95 % interval (hgrl.stats)."""

from __future__ import annotations

import math
from pathlib import Path

import pandas as pd

from hgrl.config import ConfigError
from hgrl.methods import CLAIRVOYANT, LABELS, LEARNED, VARIANTS
from hgrl.metrics import TABLE_METRICS, TRACKED_METRICS
from hgrl.stats import RUN, cell_stats, iqm, iqm_interval, score_frame, score_matrix
from hgrl.study import RUN_NAME, run_name

# Rows at every penetration rate: the resolver alone (the control) and the learned controllers.
AT_EVERY_RATE = ("resolver", "wang", "hgrl")
AT_FULL_PENETRATION = ("tl", "notl", "notl_allway", "yan", "yan_ppo", "hgrl_team")
# Rows at the rates their rows have, beside the rows of every rate: HGRL with HDV nodes at the
# rates it was trained for (params.yaml `hdv`), the planner at the cells of its `evaluate_planner`
# stages (a clairvoyant reference, methods.CLAIRVOYANT), HGRL taught by the planner at its cells
# (params.yaml `hgrl_planner`), the resolver under its best passing order at `best_order.penetrations`,
# the order planner at `order_planner.penetrations`, HGRL (order) at `hgrl_order.penetrations`.
AT_SOME_RATES = ("hgrl_hdv", "planner", "hgrl_planner", "resolver_best", "order_planner", "hgrl_order")
AT_A_RATE = (*AT_EVERY_RATE, *AT_SOME_RATES)
ABLATION = tuple(VARIANTS)  # paper Table 6 order: DRL, GNN, GRL, GRL_A, GRL_SAT, HGRL
# Rows of Tables 3 and 4, and the rows that belong to Table 6 only; any other controller with
# rows at the tables' cells is an error (a new method needs its place in the order above).
MAIN_ROWS = (*AT_A_RATE, *AT_FULL_PENETRATION)
ABLATION_ONLY = tuple(c for c in ABLATION if c not in MAIN_ROWS)
# The rows compared with the resolver alone in "What learning changed": the learned rows, and the
# planner (the resolver with a lookahead: what a Stop/Go policy over the resolver could gain).
LEARNED_ROWS = tuple(c for c in MAIN_ROWS if c in LEARNED)
VS_RESOLVER_ROWS = (*LEARNED_ROWS, *CLAIRVOYANT)
# The reference beside the resolver in "What learning changed": each learned row also minus the
# planner, paired by seed, at the cells the planner has rows in.
PLANNER = "planner"


def _cells(rows: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    return cell_stats(rows, keys, TABLE_METRICS, sort=True)


def _wide(cells: pd.DataFrame, row_keys: list[str], demands) -> pd.DataFrame:
    """One row per (controller, penetration), columns d<demand>_<metric>[_ci95]."""
    frames = []
    for d in demands:
        part = cells[cells["demand_vph"] == d].set_index(row_keys)
        cols = [c for m in TABLE_METRICS for c in (m, f"{m}_lo", f"{m}_hi")]
        frames.append(part[cols].add_prefix(f"d{d:g}_"))
    return pd.concat(frames, axis=1)


def _order(frame: pd.DataFrame, penetrations) -> pd.DataFrame:
    """Rows by penetration (the study's rates, and any other a row of AT_SOME_RATES has), the rows
    of a rate in AT_A_RATE order, then the rows at full penetration. A row with no place in that
    order is refused, not dropped."""
    rates = sorted(set(penetrations) | {p for c, p in frame.index if c in AT_SOME_RATES})
    order = [(c, p) for p in rates for c in AT_A_RATE] + [(c, 1.0) for c in AT_FULL_PENETRATION]
    unplaced = [k for k in frame.index if k not in set(order)]
    if unplaced:
        c, p = unplaced[0]
        raise ConfigError(
            f"tables: controller {c!r} at penetration {p:g} has rows but no place in Tables 3/4 "
            "(hgrl.tables.AT_EVERY_RATE / AT_SOME_RATES / AT_FULL_PENETRATION)"
        )
    present = [k for k in order if k in frame.index]
    out = frame.loc[present].reset_index()
    out.insert(0, "model", [LABELS[c] for c in out["controller"]])
    return out.drop(columns="controller")


def main_table(
    rows: pd.DataFrame, intersection: str, demands, penetrations, logs: dict[str, pd.DataFrame] | None = None
) -> pd.DataFrame:
    """Table 3 (Intersection I, every demand) or Table 4 (Intersection II at 900 veh/h); with
    the training `logs` (read_logs), a column `trained` saying how each learned row's runs ended
    (`trained`)."""
    sel = rows[(rows["intersection"] == intersection) & rows["demand_vph"].isin(demands)]
    sel = sel[~sel["controller"].isin(ABLATION_ONLY)]
    cells = _cells(sel, ["controller", "penetration", "demand_vph"])
    wide = _wide(cells, ["controller", "penetration"], demands)
    if logs is not None:
        wide.insert(0, TRAINED, [_trained_of(sel, logs, intersection, c, p) for c, p in wide.index])
    return _order(wide, penetrations)


def ablation_table(
    rows: pd.DataFrame, intersection: str = "I", demand: float = 900.0, logs: dict[str, pd.DataFrame] | None = None
) -> pd.DataFrame:
    """Table 6: the ablation variants at one cell, penetration 1.0 (with `logs`, the column
    `trained` as in main_table)."""
    sel = rows[
        (rows["intersection"] == intersection)
        & (rows["demand_vph"] == demand)
        & (rows["penetration"] == 1.0)
        & rows["controller"].isin(ABLATION)
    ]
    cells = _cells(sel, ["controller"]).set_index("controller")
    present = [c for c in ABLATION if c in cells.index]
    out = cells.loc[present].reset_index()
    if logs is not None:
        out.insert(1, TRAINED, [_trained_of(sel, logs, intersection, c, 1.0) for c in out["controller"]])
    out.insert(0, "model", [LABELS[c] for c in out["controller"]])
    return out.drop(columns="controller")


TRAINED = "trained"  # the tables' column of how a learned row's training runs ended


def trained(logs: list[pd.DataFrame]) -> str:
    """How a row's training runs ended, in seed order, from their logs: the update at which the
    plateau test first held (`plateau` column, hgrl.learn.plateau), or "cap N" for a run it
    never held in (N updates, the cap that ended it); then each run's final policy entropy
    (`losses/entropy`), or for a value-based learner, which has none, the share of greedy actions
    its last update changed (`losses/greedy_change`). E.g. "plateau 38/41/45, entropy
    0.04/0.05/0.04", "plateau 38/41/cap 80, entropy 0.04/0.05/0.20", "cap 10, entropy
    0.62/0.60/0.63"."""
    plateaus, caps = [], []
    for log in logs:
        reached = log.loc[log["plateau"] == 1, "iteration"] if "plateau" in log else pd.Series(dtype=int)
        plateaus.append(int(reached.iloc[0]) if len(reached) else None)
        caps.append(int(log["iteration"].iloc[-1]))
    if all(k is None for k in plateaus):
        text = "cap " + "/".join(dict.fromkeys(str(n) for n in caps))
    else:
        text = "plateau " + "/".join(
            str(k) if k is not None else f"cap {n}" for k, n in zip(plateaus, caps, strict=True)
        )
    for column, name in (("losses/entropy", "entropy"), ("losses/greedy_change", "greedy change")):
        if all(column in log for log in logs):
            return f"{text}, {name} " + "/".join(f"{float(log[column].iloc[-1]):.2f}" for log in logs)
    return text


def _trained_of(sel: pd.DataFrame, logs: dict[str, pd.DataFrame], intersection: str, controller: str, p: float) -> str:
    """`trained` of one learned row (its training runs: the rows' RUN values); "" for a row
    without training. A learned row whose log is missing is refused."""
    if controller not in LEARNED:
        return ""
    mine = sel[(sel["controller"] == controller) & (sel["penetration"] == p)]
    names = [run_name(intersection, p, controller, int(s)) for s in sorted(mine[RUN].dropna().unique())]
    missing = [n for n in names if n not in logs]
    if missing:
        raise ConfigError(
            f"--logs: no training log of {', '.join(missing)} (<cell>/s<seed>.csv), whose rows are tabled"
        )
    return trained([logs[n] for n in names])


def vs_resolver(rows: pd.DataFrame, intersection: str, demands, penetrations) -> pd.DataFrame:
    """What learning changed, per learned row of a main table and the planner's: the share of its
    decisions executed otherwise than the resolver alone would have (`resolver_diff_share`), and
    its travel time minus the resolver row's, paired by evaluation seed (same scenario); IQM over
    training runs x evaluation seeds with the stratified bootstrap interval (over the seeds for
    the planner, which has one run). Columns d<demand>_resolver_diff_share[_lo|_hi],
    d<demand>_travel_vs_resolver_s[_lo|_hi]; where the planner has rows at the cell, a learned
    row's travel time minus the planner's, paired the same way, d<demand>_travel_vs_planner_s[_lo|_hi]
    (NaN elsewhere)."""
    sel = rows[(rows["intersection"] == intersection) & rows["demand_vph"].isin(demands)]

    def per_seed(controller: str) -> pd.Series:  # travel time by (penetration, demand_vph, seed)
        mine = sel[sel["controller"] == controller]
        return mine.groupby(["penetration", "demand_vph", "seed"])["travel_time_s"].mean()

    resolver, planner = per_seed("resolver"), per_seed(PLANNER)
    planner_cells = set(planner.index.droplevel("seed"))
    names = ("resolver_diff_share", "travel_vs_resolver_s", "travel_vs_planner_s")
    out = []
    for c in VS_RESOLVER_ROWS:
        if c in AT_SOME_RATES:  # the rates its rows have
            rates = sorted(sel.loc[sel["controller"] == c, "penetration"].unique())
        else:
            rates = penetrations if c in AT_EVERY_RATE else (1.0,)
        for p in rates:
            rec = {"model": LABELS[c], "penetration": p}
            for d in demands:
                mine = sel[(sel["controller"] == c) & (sel["penetration"] == p) & (sel["demand_vph"] == d)]
                if mine.empty:
                    continue
                travel = score_frame(mine, "travel_time_s")
                matrices = {"resolver_diff_share": score_frame(mine, "resolver_diff_share")}
                references = {"resolver": resolver}
                if c != PLANNER and (p, d) in planner_cells:
                    references[PLANNER] = planner
                for ref, base in references.items():
                    matrices[f"travel_vs_{ref}_s"] = (
                        travel - base.reindex([(p, d, s) for s in travel.columns]).to_numpy()[None, :]
                    )
                for name, matrix in matrices.items():
                    col = f"d{d:g}_{name}"
                    # no column: a measure the row does not have (Yan drives without the resolver)
                    value = iqm_interval(matrix.to_numpy()) if matrix.size else (math.nan,) * 3
                    rec[col], rec[f"{col}_lo"], rec[f"{col}_hi"] = value
            if len(rec) > 2:
                out.append(rec)
    frame = pd.DataFrame(out)
    cols = [f"d{d:g}_{n}{b}" for d in demands for n in names for b in ("", "_lo", "_hi")]
    return frame[["model", "penetration", *(c for c in cols if c in frame)]] if out else frame


def to_markdown(frame: pd.DataFrame, digits: int = 1) -> str:
    """Cells as 'IQM [lo, hi]' (the 95 % interval); a cell whose interval is one point shows
    its value alone, a cell without a value '–'."""
    value_cols = [c for c in frame.columns if f"{c}_lo" in frame.columns and f"{c}_hi" in frame.columns]
    bounds = {f"{c}_{b}" for c in value_cols for b in ("lo", "hi")}
    head = [c for c in frame.columns if c not in value_cols and c not in bounds and c not in ("episodes", "runs")]
    lines = ["| " + " | ".join(head + value_cols) + " |", "|" + "---|" * (len(head) + len(value_cols))]
    for _, r in frame.iterrows():
        cells = [f"{r[c]:g}" if isinstance(r[c], float) else str(r[c]) for c in head]
        for c in value_cols:
            lo, hi = r[f"{c}_lo"], r[f"{c}_hi"]
            if pd.isna(r[c]):
                cells.append("–")
                continue
            one_point = pd.isna(lo) or (round(lo, digits) == round(hi, digits) == round(r[c], digits))
            cells.append(f"{r[c]:.{digits}f}" + ("" if one_point else f" [{lo:.{digits}f}, {hi:.{digits}f}]"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def metric_key(intersection: str, penetration: float, demand: float, controller: str, metric: str) -> str:
    """Flat metrics key, e.g. I_p1p0_d900_hgrl_travel_time_s."""
    return f"{intersection}_p{penetration:.1f}".replace(".", "p") + f"_d{demand:g}_{controller}_{metric}"


def flat_metrics(rows: pd.DataFrame) -> dict[str, float]:
    """The tables' value (IQM over runs x seeds) of every cell and tracked metric
    (metrics.TRACKED_METRICS), keyed by `metric_key`, sorted."""
    out = {}
    keys = ["intersection", "penetration", "demand_vph", "controller"]
    for (x, p, d, c), group in rows.groupby(keys, sort=True):
        for m in TRACKED_METRICS:
            out[metric_key(x, p, d, c, m)] = round(iqm(score_matrix(group, m)), 4)
    return dict(sorted(out.items()))


# Shown at penetration 1.0 beside the curves: the controllers that do not depend on the rate.
REFERENCES = ("tl", "notl", "notl_allway")


def penetration_curves(rows: pd.DataFrame, intersection: str, metric: str) -> pd.DataFrame:
    """Paper Figs. 5-7 as long-format data: one row per (model, demand, penetration) with the IQM
    over runs x seeds and its 95 % interval as the band (lo, hi); the rows at every rate, and the
    references (TL, NoTL) at penetration 1.0. Rows ordered by model, demand, penetration."""
    order = [*AT_EVERY_RATE, *REFERENCES]
    sel = rows[(rows["intersection"] == intersection) & rows["controller"].isin(order)]
    sel = sel[sel["controller"].isin(AT_EVERY_RATE) | (sel["penetration"] == 1.0)]
    cells = cell_stats(sel, ["controller", "demand_vph", "penetration"], [metric], sort=True)
    if cells.empty:
        return pd.DataFrame(columns=["penetration", "model", "demand", "demand_vph", "series", metric, "lo", "hi"])
    cells["rank"] = [order.index(c) for c in cells["controller"]]
    cells = cells.sort_values(["rank", "demand_vph", "penetration"], kind="stable").reset_index(drop=True)
    cells["model"] = [LABELS[c] for c in cells["controller"]]
    cells["demand"] = [f"{d:g} veh/h" for d in cells["demand_vph"]]
    cells["series"] = cells["model"] + ", " + cells["demand"]
    cells["lo"], cells["hi"] = cells[f"{metric}_lo"], cells[f"{metric}_hi"]
    return cells[["penetration", "model", "demand", "demand_vph", "series", metric, "lo", "hi"]]


TRAINING_COLUMNS = {
    "charts/mean_reward": "reward",
    "losses/entropy": "entropy",
    "losses/greedy_change": "greedy_change",  # DQN's settling: the share of greedy actions an update changed
    "train/travel_time_s": "travel_time_s",
    "train/n_unfinished": "unfinished",  # the training episodes' trips left unfinished (mean per episode)
    "plateau": "plateau",
}


def read_logs(logs_dir: Path) -> dict[str, pd.DataFrame]:
    """Every training run's log (<logs_dir>/<cell>/s<seed>.csv) by run name (<cell>-s<seed>);
    a misnamed file is refused."""
    runs = {f"{f.parent.name}-{f.stem}": pd.read_csv(f) for f in sorted(Path(logs_dir).glob("*/*.csv"))}
    stale = [name for name in runs if not RUN_NAME.fullmatch(name)]
    if stale:
        raise ConfigError(f"--logs: {', '.join(stale)} not <I>-p<rate>-<method>/s<seed>.csv (stale? remove them)")
    return runs


def training_curves(logs: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Every model's training log in long format: one row per (run, update) with the mean agent
    reward, the policy entropy, the training episodes' travel time and whether the run had
    reached its plateau (config.TrainConfig); runs named <intersection>-p<rate>-<method>-s<seed>."""
    frames = []
    for run, log in sorted(logs.items()):
        _, method, seed = run.rsplit("-", 2)
        part = pd.DataFrame({"iteration": log["iteration"], "run": run, "method": method, "train_seed": int(seed[1:])})
        for src, dst in TRAINING_COLUMNS.items():
            part[dst] = log[src] if src in log else float("nan")
        frames.append(part)
    if not frames:
        return pd.DataFrame(columns=["iteration", "run", "method", "train_seed", *TRAINING_COLUMNS.values()])
    return pd.concat(frames, ignore_index=True)


def return_curves(logs: dict[str, list[pd.DataFrame]]) -> pd.DataFrame:
    """Paper Fig. 8: mean agent reward per PPO update, one column per ablation variant, the mean
    over its training runs (a run that stopped at its plateau leaves the later updates)."""
    frames = [
        pd.concat([log.set_index("iteration")["charts/mean_reward"] for log in runs], axis=1)
        .mean(axis=1)
        .rename(LABELS[name])
        for name, runs in logs.items()
    ]
    return pd.concat(frames, axis=1).reset_index()
