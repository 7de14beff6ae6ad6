"""The paper's published figures (data/paper) against ours: one verdict per claim of its Tables 3,
4 and 6, on orderings and relative gains only (the absolute values differ, see data/paper/README.md).

A claim is the ordering the paper prints in one cell for one metric: "HGRL < TL" where its HGRL
figure is below its TL figure ("HGRL > Wang" where it is above). Table 3 and 4: HGRL against
every model the paper prints in that cell. Table 6: the paper's ranking of the ablation variants
per metric, as its adjacent pairs (best < second, second < third, ...), so the ranking holds
exactly when every pair does. Ours per side: the cell's IQM and 95 % interval (as the tables);
the relative gain (reference - model) / reference with the 95 % interval of the two cells'
paired bootstrap (`paired_iqm_replicates`: seed by seed, over the training runs; a rule's
episode of a seed stands for every training run of a learned row it is compared with). Verdict on
the interval of the difference reference - model (the gain's sign, defined also where a
reference is 0): *holds* if it lies on the paper's side of 0, *does not hold* if on the other
side (or is the single point 0: the two rows equal on every run and seed), *undecided* if it
contains 0, *not comparable* where either row leaves trips unfinished, locks up or hits its drain
limit in the cell (a claim against a row that did not finish its trips is not a comparison).
Beside each verdict, the one after Holm's correction over its family (the paper's claims; the
lines beyond it), from each line's two-sided bootstrap p-value (its own draw of P_VALUE_SAMPLES
replicates, so that the smallest p-value a line can have, 2 / (replicates + 1), is below what
the correction asks of it). Lines beyond the paper (no paper figure): HGRL below the resolver
alone and below NoTL on the other junction type, in every cell
the paper prints HGRL in; and, the order study's own lines (`group_scorecard`, a Holm family of
their own), in every cell its rows have the planner in (a clairvoyant reference), the planner
below the resolver alone, HGRL below the planner, and HGRL taught by the
planner (`hgrl_planner`) below the resolver alone and below the planner where its rows exist;
the order planner below the resolver alone, below the resolver under the best order rule and below
the planner, and HGRL below the order planner; HGRL (order) below the resolver alone, the best order
rule and both planners; where both rows exist.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
from scipy import stats

from hgrl.config import ConfigError
from hgrl.methods import LABELS
from hgrl.stats import BOOTSTRAP_SAMPLES, BOOTSTRAP_SEED, iqm, iqm_interval, score_frame

# The paper's model names -> ours. Its NoTL is SUMO's unsignalized junction of
# `scenario.junction_type` (priority), our `notl`; `notl_allway` (all-way stop) is beyond it.
PAPER_MODELS = {
    "Ours": "hgrl",
    "TL": "tl",
    "NoTL": "notl",
    "Yan": "yan",
    "Wang": "wang",
    "DRL": "drl",
    "GNN": "gnn",
    "GRL": "grl",
    "GRL_A": "grl_a",
    "GRL_SAT": "grl_sat",
}
# The paper's metric names (column prefixes of Tables 3 and 4, row names of Table 6) -> ours.
PAPER_METRICS = {
    "tt": "travel_time_s",
    "wt": "waiting_time_s",
    "fuel": "fuel_ml",
    "travel_time": "travel_time_s",
    "waiting_time": "waiting_time_s",
}
METRIC_NAMES = {"travel_time_s": "travel time", "waiting_time_s": "waiting time", "fuel_ml": "fuel"}
# The cells of each table (data/paper/README.md): Table 3 every demand of Intersection I (in its
# column names), Table 4 Intersection II at 900 veh/h, Table 6 Intersection I, 900 veh/h, p 1.0.
TABLE3 = ("table3", "I")
TABLE4 = ("table4", "II", 900.0)
TABLE6 = ("table6", "I", 900.0, 1.0)
# Beyond the paper: HGRL against the resolver alone in every cell, and against NoTL on the
# all-way stop junction at penetration 1.0 (where it is evaluated).
BEYOND = (("resolver", None), ("notl_allway", 1.0))
# Beyond the paper, in every cell of Tables 3 and 4 our rows have the planner in: (model, reference);
# a line whose model has no rows there is not scored.
PLANNER_LINES = (
    ("planner", "resolver"),
    ("hgrl", "planner"),
    ("hgrl_planner", "resolver"),
    ("hgrl_planner", "planner"),
    ("order_planner", "resolver"),
    ("order_planner", "resolver_best"),
    ("order_planner", "planner"),
    ("hgrl", "order_planner"),
    ("hgrl_order", "resolver"),
    ("hgrl_order", "resolver_best"),
    ("hgrl_order", "planner"),
    ("hgrl_order", "order_planner"),
)
NOT_COMPARABLE = "not comparable"
VERDICTS = ("holds", "does not hold", "undecided", NOT_COMPARABLE)
DECIDED = ("holds", "does not hold")
UNFINISHED = "n_unfinished"  # measured vehicles that never left (IQM per episode)
# What makes a row unable to support a verdict in a cell, besides unfinished trips: an episode
# that locked up or hit its drain limit (its travel time is that of the vehicles that got through).
FAILED_EPISODES = {"locked_up": "locked up", "drain_limit_hit": "hit the drain limit"}
FAMILY_ALPHA = 0.05  # Holm's correction: the family-wise error rate of a family's decided verdicts
# The p-values' own draw, larger than the intervals' (BOOTSTRAP_SAMPLES): a bootstrap p-value is at
# least 2 / (samples + 1), and Holm's correction over a family of m lines needs the smallest below
# FAMILY_ALPHA / m (123 of the paper's claims: 0.0004; 2000 replicates resolve 0.001 at best).
P_VALUE_SAMPLES = 40_000
LONG = ["source", "intersection", "penetration", "demand_vph", "metric", "controller", "value"]


def _model(name: str, where: str) -> str:
    if name not in PAPER_MODELS:
        raise ConfigError(f"{where}: model {name!r} is not one of the paper's {sorted(PAPER_MODELS)}")
    return PAPER_MODELS[name]


def _metric(name: str, where: str) -> str:
    if name not in PAPER_METRICS:
        raise ConfigError(f"{where}: metric {name!r} is not one of {sorted(PAPER_METRICS)}")
    return PAPER_METRICS[name]


def _read(path: Path, index: list[str]) -> pd.DataFrame:
    if not path.is_file():
        raise ConfigError(f"--paper: {path} is missing")
    frame = pd.read_csv(path)
    missing = [c for c in index if c not in frame]
    if missing:
        raise ConfigError(f"{path}: no column {missing[0]!r}")
    values = frame.drop(columns=index)
    bad = values.apply(pd.to_numeric, errors="coerce").isna().any()
    if bad.any():
        raise ConfigError(f"{path}: column {bad[bad].index[0]!r} has a value that is missing or not a number")
    return frame


def read_paper(paper_dir: Path) -> pd.DataFrame:
    """The paper's Tables 3, 4 and 6 (data/paper) in long format, in our names: one row per
    (source, intersection, penetration, demand_vph, metric, controller) with the paper's value.
    A model, metric or column the mapping does not know is refused, naming it and the file."""
    paper_dir = Path(paper_dir)
    out = []
    name, x = TABLE3
    path = paper_dir / f"{name}.csv"
    frame = _read(path, ["cav_rate", "model"])
    for col in frame.columns[2:]:
        prefix, _, demand = col.rpartition("_")
        if not prefix or not demand.isdigit():
            raise ConfigError(f"{path}: column {col!r} is not <metric>_<demand>")
        metric = _metric(prefix, f"{path} column {col!r}")
        for _, r in frame.iterrows():
            c = _model(r["model"], str(path))
            out.append((name, x, float(r["cav_rate"]), float(demand), metric, c, float(r[col])))
    name, x, demand = TABLE4
    path = paper_dir / f"{name}.csv"
    frame = _read(path, ["cav_rate", "model"])
    for col in frame.columns[2:]:
        metric = _metric(col, f"{path} column {col!r}")
        for _, r in frame.iterrows():
            out.append((name, x, float(r["cav_rate"]), demand, metric, _model(r["model"], str(path)), float(r[col])))
    name, x, demand, p = TABLE6
    path = paper_dir / f"{name}.csv"
    frame = _read(path, ["metric"])
    models = {col: _model(col, f"{path} column") for col in frame.columns[1:]}
    for _, r in frame.iterrows():
        metric = _metric(r["metric"], str(path))
        for col, c in models.items():
            out.append((name, x, p, demand, metric, c, float(r[col])))
    paper = pd.DataFrame(out, columns=LONG)
    dup = paper.duplicated(LONG[:-1])
    if dup.any():
        raise ConfigError(f"--paper: {paper_dir}: a cell is given twice ({paper[dup].iloc[0].to_dict()})")
    return paper


def paired_iqm_replicates(a: np.ndarray, b: np.ndarray, samples: int = BOOTSTRAP_SAMPLES) -> np.ndarray:
    """Bootstrap replicates of the IQMs of two (runs, tasks) score matrices over the same tasks
    (the evaluation seeds: the same scenarios for both), drawn together so that a statistic of
    the pair (a difference, a relative gain) gets its percentile interval. Returns (samples, 2).

    As `stats.iqm_interval` (the same seed: the first side's replicates are the tables' draw): a side
    with two or more runs is resampled over its runs task by task (the two sides independently,
    the tasks fixed: the pair is compared seed by seed); a one-run side (a rule, which has one
    outcome per seed) stays as it is, since on fixed tasks it has no spread, and its IQM is over
    its row repeated for every run of the other side (`paired_iqms`). If neither side has
    two runs, the tasks are resampled, the same draw for both. The matrices must be complete (no
    NaN) and have the same number of tasks.
    """
    a, b = (np.asarray(m, dtype=float) for m in (a, b))
    if a.ndim != 2 or b.ndim != 2 or a.shape[1] != b.shape[1] or a.shape[1] == 0:
        raise ValueError(f"paired score matrices need the same tasks: shapes {a.shape} and {b.shape}")
    if np.isnan(a).any() or np.isnan(b).any():
        raise ValueError("paired score matrices must be complete (a NaN entry: a run lacks a seed)")

    def iqms(x: np.ndarray) -> np.ndarray:  # along the last axis, as stats.iqm (rliable's 25 % cut)
        return stats.trim_mean(x, 0.25, axis=-1)

    rng = np.random.default_rng(BOOTSTRAP_SEED)
    tasks = a.shape[1]
    if max(len(a), len(b)) < 2:
        idx = rng.integers(tasks, size=(samples, tasks))
        return np.stack([iqms(a[0][idx]), iqms(b[0][idx])], axis=1)
    out = []
    for m in (a, b):
        if len(m) < 2:
            out.append(np.full(samples, iqm(_as_runs(m, max(len(a), len(b))))))
        else:
            boot = m[rng.integers(len(m), size=(samples, len(m), tasks)), np.arange(tasks)]
            out.append(iqms(boot.reshape(samples, -1)))
    return np.stack(out, axis=1)


def _as_runs(m: np.ndarray, runs: int) -> np.ndarray:
    """A one-run side (a rule) against a side of `runs` training runs: its row once per run, so
    that both IQMs are over the same runs x seeds. (The IQM of a rule's three episodes is their
    mean, that of a learned row's nine the mean of the middle five: a learned row whose every
    episode equals the rule's would otherwise differ from it.)"""
    return np.repeat(m, runs, axis=0) if len(m) == 1 else m


def paired_iqms(a: np.ndarray, b: np.ndarray) -> tuple[float, float]:
    """The IQMs of two (runs, tasks) score matrices compared seed by seed, a one-run side
    repeated for every run of the other (`_as_runs`): the point that `paired_iqm_replicates`
    gives the interval of."""
    a, b = (np.asarray(m, dtype=float) for m in (a, b))
    runs = max(len(a), len(b))
    return iqm(_as_runs(a, runs)), iqm(_as_runs(b, runs))


@dataclass(frozen=True)
class Claim:
    """`model` below `reference` (direction +1) or above it (-1) in one cell and metric."""

    source: str  # table3 | table4 | table6 | beyond
    intersection: str
    penetration: float
    demand_vph: float
    metric: str
    model: str
    reference: str
    direction: int
    paper_model: float = math.nan
    paper_reference: float = math.nan


def _direction(model: float, reference: float, where: str) -> int:
    if model == reference:
        raise ConfigError(f"--paper: {where}: the paper's two figures are equal ({model:g}), no ordering to check")
    return 1 if model < reference else -1


def claims(paper: pd.DataFrame) -> list[Claim]:
    """Every claim of the paper's tables (`read_paper`) and the lines beyond them, in table order."""
    out = []
    keys = ["source", "intersection", "penetration", "demand_vph", "metric"]
    for cell, group in paper.groupby(keys, sort=False):
        values = dict(zip(group["controller"], group["value"], strict=True))
        where = " ".join(f"{k}={v}" for k, v in zip(keys, cell, strict=True))
        if cell[0] == TABLE6[0]:  # the ranking, as adjacent pairs
            ranked = sorted(values, key=values.get)
            pairs = list(zip(ranked, ranked[1:], strict=False))
        else:
            if "hgrl" not in values:
                raise ConfigError(f"--paper: {where}: no HGRL ('Ours') figure")
            pairs = [("hgrl", c) for c in values if c != "hgrl"]
        for a, b in pairs:
            d = _direction(values[a], values[b], f"{where} {a} vs {b}")
            out.append(Claim(*cell, a, b, d, values[a], values[b]))
    main = paper[(paper["source"] != TABLE6[0]) & (paper["controller"] == "hgrl")]
    for reference, rate in BEYOND:
        for _, r in main.iterrows():
            if rate is None or r["penetration"] == rate:
                out.append(Claim("beyond", *r[keys[1:]], "hgrl", reference, 1))
    return out


def planner_claims(rows: pd.DataFrame) -> list[Claim]:
    """The lines beyond the paper on the planner (PLANNER_LINES), per metric of the paper's Tables
    3 and 4 (METRIC_NAMES), in every cell of those tables (Intersection I, every demand; II at
    900 veh/h) our rows have the planner in; a line whose other row lacks the cell is not scored."""
    planner = rows[rows["controller"] == "planner"]
    in_tables = (planner["intersection"] == TABLE3[1]) | (
        (planner["intersection"] == TABLE4[1]) & (planner["demand_vph"] == TABLE4[2])
    )
    keys = ["intersection", "penetration", "demand_vph"]
    cells = planner.loc[in_tables, keys].drop_duplicates().sort_values(keys).itertuples(index=False)
    return [
        Claim("beyond", x, float(p), float(d), metric, model, reference, 1)
        for x, p, d in cells
        for model, reference in PLANNER_LINES
        for metric in METRIC_NAMES
    ]


def verdict(lo: float, hi: float, direction: int) -> str:
    """On the interval [lo, hi] of the difference reference - model: `direction` +1 claims it
    positive (the model below), -1 negative."""
    if math.isnan(lo) or math.isnan(hi):
        return "undecided"
    if lo == hi == 0.0:  # equal on every run and seed: no ordering
        return "does not hold"
    lo, hi = sorted((direction * lo, direction * hi))
    return "holds" if lo > 0 else "does not hold" if hi < 0 else "undecided"


def two_sided_p(differences: np.ndarray, lo: float, hi: float) -> float:
    """The two-sided bootstrap p-value of "the difference reference - model is 0": twice the
    smaller share of replicates on either side of 0 (each share counting the observed pair, as
    (k + 1) / (n + 1)); 0 where the two rows are equal on every run and seed (`verdict`'s "does
    not hold" with no sampling in it)."""
    d = np.asarray(differences, dtype=float)
    if lo == hi == 0.0:
        return 0.0
    n = len(d)
    below, above = (np.sum(d <= 0) + 1) / (n + 1), (np.sum(d >= 0) + 1) / (n + 1)
    return float(min(1.0, 2.0 * min(below, above)))


def holm(p_values: np.ndarray) -> np.ndarray:
    """Holm's step-down adjusted p-values of one family (Holm 1979): the k-th smallest times
    (m - k + 1), made monotone, at most 1. A verdict stays decided after the correction where its
    adjusted p-value is at most FAMILY_ALPHA."""
    p = np.asarray(p_values, dtype=float)
    order = np.argsort(p, kind="stable")
    m = len(p)
    adjusted = np.minimum(1.0, np.maximum.accumulate((m - np.arange(m)) * p[order]))
    out = np.empty(m)
    out[order] = adjusted
    return out


def with_holm(card: pd.DataFrame) -> pd.DataFrame:
    """The card with each line's Holm-adjusted p-value and verdict, over its family: the paper's
    claims one family, the lines beyond the paper another; the lines judged "not comparable" are
    in neither (no test was made). A verdict decided before the correction stays where its
    adjusted p-value is at most FAMILY_ALPHA and becomes "undecided" otherwise; so the corrected
    counts of decided verdicts never exceed the uncorrected ones."""
    card = card.copy()
    card["p_holm"] = math.nan
    card["verdict_holm"] = card["verdict"]
    if card.empty:
        return card
    for beyond in (False, True):
        family = (card["source"] == "beyond") == beyond
        tested = family & (card["verdict"] != NOT_COMPARABLE) & card["p_value"].notna()
        if tested.any():
            card.loc[tested, "p_holm"] = holm(card.loc[tested, "p_value"].to_numpy())
        lost = family & card["verdict"].isin(DECIDED) & ~(card["p_holm"] <= FAMILY_ALPHA)
        card.loc[lost, "verdict_holm"] = "undecided"
    return card


def _gain_pct(model, reference) -> np.ndarray:
    """(reference - model) / reference in %; NaN where the reference is 0."""
    model, reference = np.asarray(model, dtype=float), np.asarray(reference, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(reference != 0, 100.0 * (reference - model) / np.where(reference != 0, reference, 1), np.nan)


class Cells:
    """Our per-episode rows split once by (intersection, penetration, demand_vph, controller),
    each cell's runs x evaluation seeds table of a metric (`stats.score_frame`) computed once."""

    KEYS = ["intersection", "penetration", "demand_vph", "controller"]

    def __init__(self, rows: pd.DataFrame):
        self._groups = {k: g for k, g in rows.groupby(self.KEYS, sort=False)}
        self._frames: dict[tuple, pd.DataFrame] = {}

    def failures(self, intersection: str, penetration: float, demand_vph: float, controller: str) -> list[str]:
        """Why the row cannot support a verdict in the cell (none: it can): trips unfinished (IQM
        per episode > 0), episodes that locked up or hit the drain limit."""
        key = (intersection, penetration, demand_vph, controller)
        group = self._groups.get(key)
        if group is None:
            return []
        out = []
        if UNFINISHED in group:
            n = iqm(self.frame(*key, UNFINISHED).to_numpy())
            if n > 0:
                out.append(f"{n:g} trips unfinished")
        for column, what in FAILED_EPISODES.items():
            if column in group:
                k = int((group[column] > 0).sum())
                if k:
                    out.append(f"{what} in {k} of {len(group)} episodes")
        return out

    def frame(self, intersection: str, penetration: float, demand_vph: float, controller: str, metric: str):
        """The cell's score frame, or None if our rows do not have the cell."""
        key = (intersection, penetration, demand_vph, controller)
        if key not in self._groups:
            return None
        if (key, metric) not in self._frames:
            self._frames[key, metric] = score_frame(self._groups[key], metric)
        return self._frames[key, metric]


def score(claim: Claim, cells: Cells) -> dict | None:
    """One scorecard line: the paper's figures and gain, ours with 95 % intervals, the verdict;
    None if our rows lack either cell (a smaller study, e.g. `scale=smoke`)."""
    where = (claim.intersection, claim.penetration, claim.demand_vph)
    frames = [cells.frame(*where, c, claim.metric) for c in (claim.model, claim.reference)]
    if any(f is None or f.empty for f in frames):
        return None
    (m, m_lo, m_hi), (r, r_lo, r_hi) = (iqm_interval(f.to_numpy()) for f in frames)
    seeds = sorted(set(frames[0].columns) & set(frames[1].columns))
    a, b = (f[seeds].dropna(axis=1) for f in frames)  # seed by seed: the seeds both have in every run
    seeds = sorted(set(a.columns) & set(b.columns))
    gain, lo, hi, d_lo, d_hi = float(_gain_pct(m, r)), math.nan, math.nan, math.nan, math.nan
    if seeds:
        gain = float(_gain_pct(*paired_iqms(a[seeds].to_numpy(), b[seeds].to_numpy())))
        boot = paired_iqm_replicates(a[seeds].to_numpy(), b[seeds].to_numpy())
        # the verdict on the difference (reference - model), which is defined when the reference is 0
        d_lo, d_hi = (float(v) for v in np.percentile(boot[:, 1] - boot[:, 0], [2.5, 97.5]))
        gains = _gain_pct(boot[:, 0], boot[:, 1])
        if not np.isnan(gains).any():
            lo, hi = (float(v) for v in np.percentile(gains, [2.5, 97.5]))
        fine = paired_iqm_replicates(a[seeds].to_numpy(), b[seeds].to_numpy(), samples=P_VALUE_SAMPLES)
        p_value = two_sided_p(fine[:, 1] - fine[:, 0], d_lo, d_hi)
    else:
        p_value = math.nan
    sign = "<" if claim.direction > 0 else ">"
    # a row that keeps vehicles out has a low travel time for the few that cross: it cannot
    # support a verdict there, whatever its travel time
    failures = {c: cells.failures(*where, c) for c in (claim.model, claim.reference)}
    note = "; ".join(f"{LABELS[c]}: {', '.join(why)}" for c, why in failures.items() if why)
    judged = NOT_COMPARABLE if note else verdict(d_lo, d_hi, claim.direction)
    return {
        "source": claim.source,
        "intersection": claim.intersection,
        "penetration": claim.penetration,
        "demand_vph": claim.demand_vph,
        "metric": claim.metric,
        "claim": f"{LABELS[claim.model]} {sign} {LABELS[claim.reference]}",
        "model": claim.model,
        "reference": claim.reference,
        "paper_model": claim.paper_model,
        "paper_reference": claim.paper_reference,
        "paper_gain_pct": float(_gain_pct(claim.paper_model, claim.paper_reference)),
        "ours_model": m,
        "ours_model_lo": m_lo,
        "ours_model_hi": m_hi,
        "ours_reference": r,
        "ours_reference_lo": r_lo,
        "ours_reference_hi": r_hi,
        "gain_pct": gain,
        "gain_pct_lo": lo,
        "gain_pct_hi": hi,
        "difference_lo": d_lo,
        "difference_hi": d_hi,
        "p_value": p_value,
        "verdict": judged,
        "note": note,
    }


def scorecard(paper: pd.DataFrame, rows: pd.DataFrame) -> tuple[pd.DataFrame, int]:
    """Every claim (the paper's and the lines beyond it, `claims`) scored on our per-episode rows,
    and how many claims of the paper could not be scored (a cell not in our rows). The planners'
    lines are the order study's (`group_scorecard`)."""
    lines, missing, cells = [], 0, Cells(rows)
    for claim in claims(paper):
        line = score(claim, cells)
        if line is None:
            missing += claim.source != "beyond"
        else:
            lines.append(line)
    return with_holm(pd.DataFrame(lines)), missing


def counts(card: pd.DataFrame, column: str = "verdict") -> dict[str, int]:
    """Lines per verdict (`column` "verdict_holm": after Holm's correction)."""
    return {v: int((card[column] == v).sum()) if len(card) else 0 for v in VERDICTS}


SECTIONS = {
    "table3": "Table 3: HGRL against each model the paper prints, Intersection I",
    "table4": "Table 4: HGRL against each model the paper prints, Intersection II, 900 veh/h",
    "table6": "Table 6: the ablation ranking per metric as adjacent pairs, Intersection I, 900 veh/h, p 1.0",
    "beyond": "Beyond the paper: HGRL against the resolver alone and NoTL on the all-way stop junction",
}
# The order study's lines (pipeline/order-study, `group_scorecard`): one section of their own.
PLANNER_SECTIONS = {
    "beyond": "The planners and the learned orders: the planner (a clairvoyant reference) against the resolver "
    "alone, HGRL against the planner, HGRL taught by the planner against both; the order planner against the "
    "resolver, the best order rule and the planner, HGRL against the order planner, HGRL (order) against the "
    "resolver, the best order rule and both planners",
}


def _num(v: float, digits: int) -> str:
    return "–" if pd.isna(v) else f"{v:.{digits}f}"


def _ci(v: float, lo: float, hi: float, digits: int) -> str:
    if pd.isna(lo) or round(lo, digits) == round(hi, digits) == round(v, digits):
        return _num(v, digits)
    return f"{v:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _count_text(c: dict[str, int]) -> str:
    return " / ".join(f"{c[v]} {v}" for v in VERDICTS)


METHOD = (
    "The paper's figures are `data/paper/` (its Tables 3, 4 and 6 as printed); ours are this study's tables "
    "(`data/results/tables/`). The absolute values differ (their ratios per metric: docs/results.md), so only "
    "orderings and relative gains are compared. A claim is the ordering the paper prints in one cell for one metric "
    '("HGRL '
    '< TL": its HGRL figure below its TL figure; "HGRL > Wang" where it prints HGRL above): Tables 3 and 4, HGRL '
    "against every model the paper prints in that cell; Table 6, the paper's ranking of the ablation variants per"
    " metric as its adjacent pairs (best < second < ...), which all hold exactly when the ranking does. The "
    "paper's NoTL is our NoTL on the `priority` junction (`scenario.junction_type`). Ours: each row's IQM [95 % "
    "interval] as in the tables, and the relative gain (reference - model) / reference in % with the 95 % "
    "interval of a paired bootstrap (the two rows compared seed by seed, each learned row resampled over its "
    "training runs; against a learned row a rule's episode of each seed stands for every training run, so that "
    "both IQMs are over the same episodes: the gain is of these IQMs, and a learned row equal to the rule episode"
    " by episode gains exactly 0). Verdict on the interval of the difference: **holds** if it lies on the paper's"
    " side of 0, **does not hold** if on the other side (or is the single point 0: the two rows equal on every "
    "run and seed), **undecided** if it contains 0; **not comparable** where either row leaves trips "
    "unfinished (IQM per episode above 0), or has an episode that locked up or hit its drain limit: its travel "
    "time is then that of the vehicles that got through, whatever it is. After Holm's correction: each "
    f"comparable line's two-sided bootstrap p-value (from {P_VALUE_SAMPLES} replicates of its own), adjusted "
    "over its family (the paper's claims; the lines beyond the paper), a decided verdict kept where the "
    "adjusted value is at most 0.05. Beyond the paper (no "
    "paper figure; the claim is the first row"
    " below the second): HGRL against the resolver alone (every CAV Go, the same conflict resolver) and against "
    "NoTL on the `allway_stop` junction, in every cell the paper prints HGRL in (the order study's lines on the "
    "planners and learned orders: `data/results/order-study/scorecard.md`). Note: why a row is not comparable.\n"
)
PLANNER_METHOD = (
    "Scored as the reproduction scorecard's lines beyond the paper (`data/results/scorecard.md`: IQM [95 % "
    "interval], the relative gain with the interval of a paired bootstrap, the verdict on the interval of the "
    "difference, Holm's correction over this family of lines), on the order study's rows beside the default "
    "graph's: in every cell of Tables 3 and 4 the planner was evaluated in, the planner (the resolver with a "
    "lookahead that knows the future arrivals: a clairvoyant reference, not a deployable controller) against "
    "the resolver alone (Planner < Resolver), HGRL against the planner (HGRL < Planner), and HGRL taught by the "
    "planner (imitation of its decisions, then PPO; `hgrl_planner`) against the resolver alone and the planner, "
    "and the order planner (its search over the passing order of the platoons in view, also clairvoyant) against "
    "the resolver alone, the resolver under the best order rule (Planner (order) < Resolver (best order)) and the "
    "planner, and HGRL against it, and HGRL (order) (HGRL's network choosing each agent's priority level in the "
    "resolver's order) against the resolver alone, the best order rule and both planners, where both rows exist. "
    "Note: why a row is not comparable.\n"
)


def group_scorecard(rows: pd.DataFrame) -> pd.DataFrame:
    """The order study's lines (`planner_claims`) scored on its rows beside the default graph's,
    Holm's correction over them alone."""
    cells = Cells(rows)
    lines = [line for claim in planner_claims(rows) if (line := score(claim, cells)) is not None]
    return with_holm(pd.DataFrame(lines))


def to_markdown(card: pd.DataFrame, missing: int, caption: str, group: bool = False) -> str:
    """The scorecard as Markdown: the counts first (the paper's claims, then the lines beyond it),
    how it is scored, then one block per table; cells 'IQM [95 % interval]', gains in %. With
    `group`, the order study's lines (`group_scorecard`) alone."""
    paper = card[card["source"] != "beyond"] if len(card) else card
    beyond = card[card["source"] == "beyond"] if len(card) else card
    if group:
        head = [
            "# The order study's scorecard lines\n",
            f"**{_count_text(counts(beyond))}** ({len(beyond)} lines); after Holm's correction: "
            f"{_count_text(counts(beyond, 'verdict_holm'))}.\n",
        ]
    else:
        head = [
            "# Reproduction scorecard\n",
            f"**The paper's claims: {_count_text(counts(paper))}** ({len(paper)} claims"
            + (f"; {missing} not scored: their cells are not in this study" if missing else "")
            + f"); after Holm's correction over the comparable claims: {_count_text(counts(paper, 'verdict_holm'))}. "
            f"Beyond the paper: {_count_text(counts(beyond))} ({len(beyond)} lines); after Holm's correction: "
            f"{_count_text(counts(beyond, 'verdict_holm'))}.\n",
        ]
    text = [*head, caption, PLANNER_METHOD if group else METHOD]
    for source, title in (PLANNER_SECTIONS if group else SECTIONS).items():
        part = card[card["source"] == source] if len(card) else card
        if part.empty:
            continue
        text.append(f"\n## {title}\n\n{_count_text(counts(part))}.\n")
        head = (
            "| intersection | p | demand | metric | claim | paper | paper gain % | ours: model | ours: reference "
            "| our gain % | verdict | after Holm | note |"
        )
        text += [head, "|" + "---|" * (head.count("|") - 1)]
        for _, r in part.iterrows():
            paper_fig = "–" if pd.isna(r["paper_model"]) else f"{r['paper_model']:g} vs {r['paper_reference']:g}"
            cells = [
                r["intersection"],
                f"{r['penetration']:g}",
                f"{r['demand_vph']:g}",
                METRIC_NAMES.get(r["metric"], r["metric"]),
                r["claim"],
                paper_fig,
                _num(r["paper_gain_pct"], 1),
                _ci(r["ours_model"], r["ours_model_lo"], r["ours_model_hi"], 1),
                _ci(r["ours_reference"], r["ours_reference_lo"], r["ours_reference_hi"], 1),
                _ci(r["gain_pct"], r["gain_pct_lo"], r["gain_pct_hi"], 1),
                f"**{r['verdict']}**" if r["verdict"] == "does not hold" else r["verdict"],
                r["verdict_holm"],
                r["note"],
            ]
            text.append("| " + " | ".join(cells) + " |")
    return "\n".join(text) + "\n"
