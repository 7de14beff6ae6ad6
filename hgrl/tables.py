"""Per-episode evaluation rows -> the paper's Tables 3, 4 and 6 with mean and 95 % CI per cell."""

from __future__ import annotations

import pandas as pd

from hgrl.methods import LABELS, VARIANTS
from hgrl.metrics import TABLE_METRICS, TRACKED_METRICS
from hgrl.stats import cell_stats, mean_ci95

# Rows at every penetration rate: the resolver alone (the control) and the learned controllers.
AT_EVERY_RATE = ("resolver", "wang", "hgrl")
AT_FULL_PENETRATION = ("tl", "notl", "notl_allway", "yan")
ABLATION = tuple(VARIANTS)  # paper Table 6 order: DRL, GNN, GRL, GRL_A, GRL_SAT, HGRL


def _cells(rows: pd.DataFrame, keys: list[str]) -> pd.DataFrame:
    return cell_stats(rows, keys, TABLE_METRICS, sort=True)


def _wide(cells: pd.DataFrame, row_keys: list[str], demands) -> pd.DataFrame:
    """One row per (controller, penetration), columns d<demand>_<metric>[_ci95]."""
    frames = []
    for d in demands:
        part = cells[cells["demand_vph"] == d].set_index(row_keys)
        cols = [c for m in TABLE_METRICS for c in (m, f"{m}_ci95")]
        frames.append(part[cols].add_prefix(f"d{d:g}_"))
    return pd.concat(frames, axis=1)


def _order(frame: pd.DataFrame, penetrations) -> pd.DataFrame:
    order = [(c, p) for p in penetrations for c in AT_EVERY_RATE] + [(c, 1.0) for c in AT_FULL_PENETRATION]
    present = [k for k in order if k in frame.index]
    out = frame.loc[present].reset_index()
    out.insert(0, "model", [LABELS[c] for c in out["controller"]])
    return out.drop(columns="controller")


def main_table(rows: pd.DataFrame, intersection: str, demands, penetrations) -> pd.DataFrame:
    """Table 3 (Intersection I, every demand) or Table 4 (Intersection II at 900 veh/h)."""
    sel = rows[(rows["intersection"] == intersection) & rows["demand_vph"].isin(demands)]
    sel = sel[sel["controller"].isin(AT_EVERY_RATE) | (sel["penetration"] == 1.0)]
    cells = _cells(sel, ["controller", "penetration", "demand_vph"])
    return _order(_wide(cells, ["controller", "penetration"], demands), penetrations)


def ablation_table(rows: pd.DataFrame, intersection: str = "I", demand: float = 900.0) -> pd.DataFrame:
    """Table 6: the ablation variants at one cell, penetration 1.0."""
    sel = rows[
        (rows["intersection"] == intersection)
        & (rows["demand_vph"] == demand)
        & (rows["penetration"] == 1.0)
        & rows["controller"].isin(ABLATION)
    ]
    cells = _cells(sel, ["controller"]).set_index("controller")
    present = [c for c in ABLATION if c in cells.index]
    out = cells.loc[present].reset_index()
    out.insert(0, "model", [LABELS[c] for c in out["controller"]])
    return out.drop(columns="controller")


def vs_resolver(rows: pd.DataFrame, intersection: str, demands, penetrations) -> pd.DataFrame:
    """What learning changed, per learned row of a main table: the share of its decisions executed
    otherwise than the resolver alone would have (`resolver_diff_share`), and its travel time
    minus the resolver row's, paired by evaluation seed (same scenario), mean and 95 % CI.
    Columns d<demand>_resolver_diff_share[_ci95], d<demand>_travel_vs_resolver_s[_ci95]."""
    sel = rows[(rows["intersection"] == intersection) & rows["demand_vph"].isin(demands)]
    keys = ["penetration", "demand_vph", "seed"]
    base = sel[sel["controller"] == "resolver"].set_index(keys)["travel_time_s"]
    out = []
    for c in (c for c in AT_EVERY_RATE if c != "resolver"):
        for p in penetrations:
            rec = {"model": LABELS[c], "penetration": p}
            for d in demands:
                mine = sel[(sel["controller"] == c) & (sel["penetration"] == p) & (sel["demand_vph"] == d)]
                if mine.empty:
                    continue
                paired = mine.set_index(keys)["travel_time_s"] - base
                col = f"d{d:g}_"
                rec[col + "resolver_diff_share"], rec[col + "resolver_diff_share_ci95"] = mean_ci95(
                    mine["resolver_diff_share"]
                )
                rec[col + "travel_vs_resolver_s"], rec[col + "travel_vs_resolver_s_ci95"] = mean_ci95(
                    paired.reindex(mine.set_index(keys).index)
                )
            if len(rec) > 2:
                out.append(rec)
    return pd.DataFrame(out)


def to_markdown(frame: pd.DataFrame, digits: int = 1) -> str:
    """Cells as 'mean ± ci'; a cell of one episode shows its mean alone."""
    value_cols = [c for c in frame.columns if not c.endswith("_ci95") and f"{c}_ci95" in frame.columns]
    head = [c for c in frame.columns if c not in value_cols and not c.endswith("_ci95") and c != "episodes"]
    lines = ["| " + " | ".join(head + value_cols) + " |", "|" + "---|" * (len(head) + len(value_cols))]
    for _, r in frame.iterrows():
        cells = [f"{r[c]:g}" if isinstance(r[c], float) else str(r[c]) for c in head]
        for c in value_cols:
            ci = r[f"{c}_ci95"]
            cells.append(f"{r[c]:.{digits}f}" + ("" if pd.isna(ci) else f" ± {ci:.{digits}f}"))
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def metric_key(intersection: str, penetration: float, demand: float, controller: str, metric: str) -> str:
    """Flat metrics key, e.g. I_p1p0_d900_hgrl_travel_time_s."""
    return f"{intersection}_p{penetration:.1f}".replace(".", "p") + f"_d{demand:g}_{controller}_{metric}"


def flat_metrics(rows: pd.DataFrame) -> dict[str, float]:
    """Mean of every cell and tracked metric (metrics.TRACKED_METRICS), keyed by `metric_key`, sorted."""
    out = {}
    keys = ["intersection", "penetration", "demand_vph", "controller"]
    for (x, p, d, c), group in rows.groupby(keys, sort=True):
        for m in TRACKED_METRICS:
            out[metric_key(x, p, d, c, m)] = round(float(group[m].mean()), 4)
    return dict(sorted(out.items()))


# Shown at penetration 1.0 beside the curves: the controllers that do not depend on the rate.
REFERENCES = ("tl", "notl", "notl_allway")


def penetration_curves(rows: pd.DataFrame, intersection: str, metric: str) -> pd.DataFrame:
    """Paper Figs. 5-7 as long-format data: one row per (model, demand, penetration) with the mean
    over seeds, its 95 % CI half-width and the band (lo, hi); the rows at every rate, and the
    references (TL, NoTL) at penetration 1.0. Rows ordered by model, demand, penetration."""
    order = [*AT_EVERY_RATE, *REFERENCES]
    sel = rows[(rows["intersection"] == intersection) & rows["controller"].isin(order)]
    sel = sel[sel["controller"].isin(AT_EVERY_RATE) | (sel["penetration"] == 1.0)]
    cells = cell_stats(sel, ["controller", "demand_vph", "penetration"], [metric], sort=True)
    if cells.empty:
        return pd.DataFrame(columns=["penetration", "model", "demand", "series", metric, f"{metric}_ci95", "lo", "hi"])
    cells["rank"] = [order.index(c) for c in cells["controller"]]
    cells = cells.sort_values(["rank", "demand_vph", "penetration"], kind="stable").reset_index(drop=True)
    cells["model"] = [LABELS[c] for c in cells["controller"]]
    cells["demand"] = [f"{d:g} veh/h" for d in cells["demand_vph"]]
    cells["series"] = cells["model"] + ", " + cells["demand"]
    half = cells[f"{metric}_ci95"].fillna(0.0)
    cells["lo"], cells["hi"] = cells[metric] - half, cells[metric] + half
    return cells[["penetration", "model", "demand", "demand_vph", "series", metric, f"{metric}_ci95", "lo", "hi"]]


TRAINING_COLUMNS = {"charts/mean_reward": "reward", "losses/entropy": "entropy", "train/travel_time_s": "travel_time_s"}


def training_curves(logs: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Every model's training log in long format: one row per (run, update) with the mean agent
    reward, the policy entropy and the training episodes' travel time; runs named
    <intersection>-p<rate>-<method>."""
    frames = []
    for run, log in sorted(logs.items()):
        part = pd.DataFrame({"iteration": log["iteration"], "run": run, "method": run.rsplit("-", 1)[1]})
        for src, dst in TRAINING_COLUMNS.items():
            part[dst] = log[src] if src in log else float("nan")
        frames.append(part)
    return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame(columns=["iteration", "run", "method"])


def return_curves(logs: dict[str, pd.DataFrame]) -> pd.DataFrame:
    """Paper Fig. 8: mean agent reward per PPO update, one column per ablation variant."""
    frames = [log.set_index("iteration")["charts/mean_reward"].rename(LABELS[name]) for name, log in logs.items()]
    return pd.concat(frames, axis=1).reset_index()
