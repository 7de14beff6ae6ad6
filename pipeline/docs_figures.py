"""The figures the README and docs quote from the committed results, written from the data:
`python -m pipeline.docs_figures` rewrites every marked figure of README.md and docs/*.md from
data/ (the scorecard, the tables, the per-episode rows, the network study's table and training logs,
data/stage_times.tsv); `--check` changes
nothing and lists every figure whose text differs from the data (exit 1), naming its file, line
and both texts. tests/test_docs_figures.py runs the check, so a quoted figure cannot drift.

A figure is marked in the Markdown as `<!-- fig NAME -->text<!-- /fig -->` (the comments do not
render); the text may span lines (a table). NAME is a key of FIGURES, or a stage figure over the
stages whose name matches a glob, by their latest lines of data/stage_times.tsv: `time:GLOB`
(their summed time, `1 h 54 min`), `seconds:GLOB` (`6883 s`), `count:GLOB` (`23`), `range:GLOB`
(the shortest and longest stage, `177-242 s`); a stage of a group is named
`pipeline/<group>/dvc.yaml:<stage>`. After a re-run of the study, run this module and commit the
pages with the results."""

from __future__ import annotations

import argparse
import fnmatch
import functools
import re
import sys
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from hgrl.cli.scaleout import read_times
from hgrl.methods import LABELS
from hgrl.stats import iqm

ROOT = Path(__file__).resolve().parent.parent
PAGES = ("README.md", "docs/*.md")
MARK = re.compile(r"<!-- fig (?P<name>\S+) -->(?P<text>.*?)<!-- /fig -->", re.DOTALL)
GROUPS = {
    "robustness": "pipeline/robustness-study/dvc.yaml",
    "network": "pipeline/network-study/dvc.yaml",
    "yan": "pipeline/yan-study/dvc.yaml",
    "cap": "pipeline/cap-study/dvc.yaml",
    "variants": "pipeline/variants-study/dvc.yaml",
    "order": "pipeline/order-study/dvc.yaml",
}
# The stage groups whose rows sit beside the default graph's at its cells (pipeline/beyond.py): their
# per-episode rows data/<group>/eval/*.csv, their tables data/results/<group>/[<part>/]<intersection>.csv.
ROW_GROUPS = ("yan-study", "variants-study", "order-study")
SEEDS = ["seed"]


class Data:
    """The committed results under `root`, each file read once."""

    def __init__(self, root: Path = ROOT):
        self.root = root
        self._tables: dict[str, pd.DataFrame] = {}

    @functools.cached_property
    def card(self) -> pd.DataFrame:
        """The scorecard's lines, data/results/scorecard.csv, and those of the groups beside it (their own
        Holm family each)."""
        files = [self.root / "data/results/scorecard.csv"]
        files += [f for g in ROW_GROUPS if (f := self.root / f"data/results/{g}/scorecard.csv").is_file()]
        return pd.concat([pd.read_csv(f) for f in files], ignore_index=True)

    @functools.cached_property
    def stage_seconds(self) -> dict[str, float]:
        """Each stage's seconds in its latest line of data/stage_times.tsv."""
        return read_times(self.root / "data/stage_times.tsv")

    def table(self, name: str) -> pd.DataFrame:
        """A table of data/results/tables; Tables 3 and 4 (and their `_vs_resolver` parts) with the rows of
        the groups beside them (ROW_GROUPS: their own rows, not the default graph's they repeat)."""
        if name not in self._tables:
            self._tables[name] = self._table(name)
        return self._tables[name].copy()

    def _table(self, name: str) -> pd.DataFrame:
        t = pd.read_csv(self.root / f"data/results/tables/{name}.csv")
        main, _, part = name.partition("_")
        if main not in ("table3", "table4"):
            return t
        x = "I" if main == "table3" else "II"
        name = f"{x}{'_' + part if part else ''}.csv"
        files = [
            f
            for g in ROW_GROUPS
            for pattern in (name, f"*/{name}")
            for f in sorted((self.root / f"data/results/{g}").glob(pattern))
        ]
        for f in files:  # a group's own rows: those whose (model, penetration) the table lacks
            e = pd.read_csv(f)
            have = pd.MultiIndex.from_frame(t[["model", "penetration"]])
            t = pd.concat([t, e[~pd.MultiIndex.from_frame(e[["model", "penetration"]]).isin(have)]], ignore_index=True)
        return t

    def rows(self, cell: str) -> pd.DataFrame:
        """A cell's per-episode rows, from data/eval or a group's beside it (ROW_GROUPS)."""
        for folder in ("data/eval", *(f"data/{g}/eval" for g in ROW_GROUPS)):
            if (f := self.root / folder / f"{cell}.csv").is_file():
                return pd.read_csv(f)
        raise FileNotFoundError(f"no per-episode rows of {cell} in data/eval or data/<group>/eval")

    @functools.cached_property
    def episodes(self) -> pd.DataFrame:
        """Every per-episode row of the default graph (data/eval/*.csv) and of the groups beside it (ROW_GROUPS)."""
        files = sorted((self.root / "data/eval").glob("*.csv"))
        files += [f for g in ROW_GROUPS for f in sorted((self.root / f"data/{g}/eval").glob("*.csv"))]
        return pd.concat([pd.read_csv(f) for f in files], ignore_index=True)

    @functools.cached_property
    def network(self) -> pd.DataFrame:
        """data/results/network/network.md's tables as one frame of strings, with the network and demand of each."""
        out, network, demand = [], None, None
        for line in (self.root / "data/results/network/network.md").read_text().splitlines():
            if m := re.match(r"## (\w+), (\d+) veh/h", line):
                network, demand, head = m[1], int(m[2]), None
            elif line.startswith("| ") and network:
                cells = [c.strip() for c in line.strip("|").split("|")]
                if head is None:
                    head = cells
                else:
                    out.append({"network": network, "demand": demand, **dict(zip(head, cells, strict=True))})
        return pd.DataFrame(out)

    @functools.cached_property
    def network_rows(self) -> pd.DataFrame:
        """Every per-episode row of the network study, data/network/rows/*.csv."""
        return pd.concat(
            [pd.read_csv(f) for f in sorted((self.root / "data/network/rows").glob("*.csv"))], ignore_index=True
        )

    @functools.cached_property
    def network_logs(self) -> dict[str, list[pd.DataFrame]]:
        """The network trainings' logs per run folder (`grid-p1.0-hgrl`), seed order."""
        logs = self.root / "data/network/logs"
        return {
            p.name: [pd.read_csv(f) for f in sorted(p.glob("s*.csv"))] for p in sorted(logs.iterdir()) if p.is_dir()
        }

    @functools.cached_property
    def robustness(self) -> pd.DataFrame:
        """The robustness study's table, data/results/robustness/table.csv."""
        return pd.read_csv(self.root / "data/results/robustness/table.csv")

    def updates(self, logs: str) -> list[int]:
        """The updates of each training run (seed order) of a log folder, e.g. `data/network/logs/grid-p1.0-hgrl`."""
        return [len(pd.read_csv(f)) for f in sorted((self.root / logs).glob("s*.csv"))]


def clock(seconds: float) -> str:
    """A duration as the docs write it: `8 h 42 min` (whole minutes, truncated), `84 s` below two minutes."""
    if seconds < 120:
        return f"{seconds:.0f} s"
    minutes = int(seconds // 60)
    return f"{minutes // 60} h {minutes % 60} min" if minutes >= 60 else f"{minutes} min"


def _group(d: Data, group: str | None) -> dict[str, float]:
    if group is None:
        return {s: t for s, t in d.stage_seconds.items() if ":" not in s}
    prefix = GROUPS[group] + ":"
    return {s: t for s, t in d.stage_seconds.items() if s.startswith(prefix)}


def stages(d: Data, group: str | None = None) -> str:
    times = _group(d, group)
    return f"{len(times)} stages, {clock(sum(times.values()))}"


def trainings(d: Data) -> str:
    times = {s: t for s, t in _group(d, None).items() if s.startswith("train_")}
    return f"{len(times)} training stages {clock(sum(times.values()))}"


VERDICTS = ("holds", "does not hold", "undecided", "not comparable")


def _counts(lines: pd.DataFrame, column: str) -> str:
    n = lines[column].value_counts()
    return " / ".join(f"{int(n.get(v, 0))} {v}" for v in VERDICTS)


def paper_counts(d: Data) -> str:
    paper = d.card[d.card["source"] != "beyond"]
    return (
        f"{_counts(paper, 'verdict')} of {len(paper)} claims; after Holm's correction {_counts(paper, 'verdict_holm')}"
    )


def _claims(d: Data, references: tuple[str, ...]) -> pd.DataFrame:
    card = d.card
    return card[(card["source"] != "beyond") & card["reference"].isin(references) & (card["model"] == "hgrl")]


def _cell(r) -> str:
    metric = r.metric.removesuffix("_s").replace("_", " ")
    return f"{r.intersection}, p {r.penetration:.1f}, {r.demand_vph:.0f} veh/h, {metric}"


def tl_notl(d: Data) -> str:
    """How many of the paper's claims against TL and NoTL hold (every metric): `23 of 24`."""
    lines = _claims(d, ("tl", "notl"))
    return f"{int((lines['verdict'] == 'holds').sum())} of {len(lines)}"


def tl_notl_others(d: Data) -> str:
    """The paper's claims against TL and NoTL that do not hold, each with its cell and gain."""
    lines = _claims(d, ("tl", "notl"))
    others = lines[lines["verdict"] != "holds"]
    return (
        "; ".join(
            f"{_cell(r)}, {r.claim}: {r.verdict}, {r.gain_pct:.1f} % [{r.gain_pct_lo:.1f}, {r.gain_pct_hi:.1f}]"
            for r in others.itertuples()
        )
        or "none"
    )


def _beyond(d: Data, claim: str, metric: str = "travel_time_s") -> pd.DataFrame:
    card = d.card
    return card[(card["source"] == "beyond") & (card["claim"] == claim) & (card["metric"] == metric)]


def versus(d: Data, claim: str) -> str:
    """A line beyond the paper across its cells (travel time): `holds in 4 of 24 cells, does not in 12`."""
    lines = _beyond(d, claim)
    n = lines["verdict"].value_counts()
    text = f"holds in {int(n.get('holds', 0))} of {len(lines)} cells, does not in {int(n.get('does not hold', 0))}"
    if n.get("not comparable", 0):
        text += f", not comparable in {int(n['not comparable'])}"
    return text


def paired_vs_resolver(d: Data, model: str) -> str:
    """`table*_vs_resolver.csv`'s paired travel-time difference (model - resolver, s) over its cells:
    where its interval is below 0 (faster) and above 0 (slower)."""
    diffs = []
    for name in ("table3_vs_resolver", "table4_vs_resolver"):
        t = d.table(name)
        t = t[t["model"] == model]
        for c in [c for c in t.columns if c.endswith("_travel_vs_resolver_s")]:
            for v, lo, hi in zip(t[c], t[c + "_lo"], t[c + "_hi"], strict=True):
                if pd.notna(v):
                    diffs.append((v, lo, hi))
    faster = [-v for v, lo, hi in diffs if hi < 0]
    slower = [v for v, lo, hi in diffs if lo > 0]
    text = f"faster in {len(faster)} of {len(diffs)} cells" + (f" (by {_span(faster)})" if faster else "")
    return text + f", slower in {len(slower)}" + (f" (by {_span(slower)})" if slower else "")


def _span(values, unit: str = " s", fmt: str = "{:.1f}") -> str:
    lo, hi = fmt.format(min(values)), fmt.format(max(values))
    return f"{lo}{unit}" if lo == hi else f"{lo}-{hi}{unit}"


def wang_below_one(d: Data, intersection: str) -> str:
    """The claims HGRL < Wang below p 1.0 at one intersection (travel time): the cells that hold, and after Holm."""
    card = d.card
    lines = card[
        (card["source"] != "beyond")
        & (card["reference"] == "wang")
        & (card["intersection"] == intersection)
        & (card["penetration"] < 1)
        & (card["metric"] == "travel_time_s")
    ]

    def cells(column: str) -> str:
        held = lines[lines[column] == "holds"]
        return ", ".join(f"p {r.penetration:.1f} / {r.demand_vph:.0f}" for r in held.itertuples()) or "none"

    return f"holds at {cells('verdict')} of {len(lines)} cells (after Holm: {cells('verdict_holm')})"


def _row(r) -> str:
    return (
        f"| {r.intersection}, p {r.penetration:.1f}: {r.claim.replace('<', 'below')} | {r.paper_gain_pct:.1f} % | "
        f"{r.gain_pct:.1f} % [{r.gain_pct_lo:.1f}, {r.gain_pct_hi:.1f}] | {r.verdict} |"
    )


# The README's rows at p 1.0: Intersection I against TL and Wang; II against Wang.
HEADLINE = {"I": ("tl", "wang"), "II": ("wang",)}


def findings(d: Data) -> str:
    """The README's headline table: the paper's claims on travel time at 900 veh/h against TL and Wang. It
    opens with a blank line and ends on its last row, so that the closing mark sits in that row."""
    card = d.card
    at = card[card["source"].isin(["table3", "table4"]) & (card["demand_vph"] == 900)]
    at = at[(at["metric"] == "travel_time_s") & (at["model"] == "hgrl")]
    lines = [
        "",
        "",
        "| claim (travel time, 900 veh/h) | paper's gain | our gain [95 %] | verdict |",
        "|---|---|---|---|",
    ]
    for x, references in HEADLINE.items():
        full = at[(at["intersection"] == x) & (at["penetration"] == 1.0)]
        for ref in references:
            for r in full[full["reference"] == ref].itertuples():
                lines.append(_row(r))
        below = at[(at["intersection"] == x) & (at["penetration"] < 1) & (at["reference"] == "wang")]
        if len(below):
            verdicts = "; ".join(
                f"{v} at {', '.join(f'{p:.1f}' for p in g['penetration'])}" for v, g in below.groupby("verdict")
            )
            lines.append(
                f"| {x}, p 0.5-0.9: HGRL below Wang | {below['paper_gain_pct'].min():.1f} to "
                f"{below['paper_gain_pct'].max():.1f} % | {below['gain_pct'].min():.1f} to "
                f"{below['gain_pct'].max():.1f} % | {verdicts} |"
            )
    return "\n".join(lines)


def order_planner(d: Data) -> str:
    """The order planner against the resolver, episode by episode on the same seeds (travel time)."""
    gains, cells = [], []
    folders = ("data/eval", *(f"data/{g}/eval" for g in ROW_GROUPS))
    for path in sorted(f for folder in folders for f in (d.root / folder).glob("*-order_planner.csv")):
        cell = path.stem.removesuffix("-order_planner")
        planner, resolver = d.rows(f"{cell}-order_planner"), d.rows(f"{cell}-resolver")
        keys = ["demand_vph", "seed"]
        both = planner.merge(resolver, on=keys, suffixes=("", "_resolver"))
        both["gain"] = both["travel_time_s_resolver"] - both["travel_time_s"]
        gains.append(both)
        for _, g in both.groupby("demand_vph"):
            cells.append(
                (cell, iqm(g["gain"].to_numpy()), iqm(g["gain"].to_numpy() / g["travel_time_s_resolver"].to_numpy()))
            )
    episodes = pd.concat(gains)
    faster = int((episodes["gain"] > 0).sum())
    full = [c for c in cells if "-p1.0" in c[0]]
    part = [c for c in cells if "-p1.0" not in c[0]]

    def span(cs, pct=False):
        s = f"{min(c[1] for c in cs):.1f}-{max(c[1] for c in cs):.1f} s"
        return s + (f" ({100 * min(c[2] for c in cs):.0f}-{100 * max(c[2] for c in cs):.0f} %)" if pct else "")

    return (
        f"faster than the resolver in {faster} of its {len(episodes)} episodes, by {span(full)} per cell "
        f"at p 1.0 and {span(part, pct=True)} at p 0.7 (the IQM of the paired differences)"
    )


# docs/results.md's headline: (table, penetration, demand) per column, and its rows.
HEADLINE_COLUMNS = (
    ("table3", 1.0, 600),
    ("table3", 1.0, 900),
    ("table3", 1.0, 1200),
    ("table3", 0.5, 900),
    ("table3", 0.7, 900),
    ("table4", 1.0, 900),
    ("table4", 0.5, 900),
)
HEADLINE_ROWS = {
    "Resolver": "Resolver (every CAV Go)",
    "Resolver (best order)": "Resolver (best order)",
    "Planner": "Planner (clairvoyant)",
    "Planner (order)": "Planner (order, clairvoyant)",
    "HGRL": "HGRL",
    "HGRL (order)": "HGRL (order)",
    "HGRL + team reward": "HGRL + team reward",
    "HGRL (planner-taught)": "HGRL (planner-taught)",
    "Wang": "Wang",
    "TL": "TL",
    "NoTL (priority)": "NoTL (priority)",
    "NoTL (all-way stop)": "NoTL (all-way stop)",
    "Yan": "Yan",
    "Yan (PPO)": "Yan (PPO)",
}


def _value(v: float, lo: float, hi: float) -> str:
    """A cell as the tables print it: `30.4 [28.9, 31.5]`, a bare number where the interval has no width."""
    one_point = pd.isna(lo) or (round(lo, 1) == round(hi, 1) == round(v, 1))
    return f"{v:.1f}" + ("" if one_point else f" [{lo:.1f}, {hi:.1f}]")


def headline_table(d: Data) -> str:
    """Travel time of every row at the headline's cells, from table3.csv and table4.csv (a blank line,
    then the table, ending on its last row)."""
    head = [
        f"{'I' if t == 'table3' else 'II'}, p {p:.1f}" + (f", {dm}" if t == "table3" else "")
        for t, p, dm in HEADLINE_COLUMNS
    ]
    lines = ["", "", "| model | " + " | ".join(head) + " |", "|---" * (len(head) + 1) + "|"]
    for model, label in HEADLINE_ROWS.items():
        cells = []
        for t, p, dm in HEADLINE_COLUMNS:
            tab = d.table(t)
            r = tab[(tab["model"] == model) & (tab["penetration"] == p)]
            c = f"d{dm}_travel_time_s"
            cells.append(
                ""
                if r.empty or pd.isna(r[c].iloc[0])
                else _value(r[c].iloc[0], r[c + "_lo"].iloc[0], r[c + "_hi"].iloc[0])
            )
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


# ---- the learned rows' training, read from the tables' `trained` column ("plateau 33/cap 60/31, entropy ...")


def _runs(d: Data, model: str, penetrations: str = "all") -> list[tuple[str, float]]:
    """(how it ended: `cap N` or `plateau`, its last entropy or greedy change) per training run of a row of
    Tables 3, 4 and 6, at `penetrations` "all", "full" (p 1.0) or "below" (p < 1.0)."""
    out = []
    for name in ("table3", "table4", "table6"):
        t = d.table(name)
        if "penetration" in t:
            keep = {"all": t["penetration"] > 0, "full": t["penetration"] == 1, "below": t["penetration"] < 1}
            t = t[keep[penetrations]]
        elif out or penetrations == "below":
            break  # Table 6 (p 1.0) only for a row Tables 3 and 4 do not have: HGRL's row there is its main run
        for trained in t.loc[t["model"] == model, "trained"].dropna():
            stops, _, last = trained.partition(", ")
            values = [float(v) for v in last.rsplit(" ", 1)[1].split("/")]
            ends = (
                [stops] * len(values)
                if stops.startswith("cap ")
                else [e if e.startswith("cap ") else "plateau" for e in stops.removeprefix("plateau ").split("/")]
            )
            out += list(zip(ends, values, strict=True))
    return out


def entropy_span(d: Data, model: str, penetrations: str = "all") -> str:
    """The range of a row's entropy (or greedy change) at the last update over its runs: `0.04-0.12`."""
    return _span([v for _, v in _runs(d, model, penetrations)], "", "{:.2f}")


def capped(d: Data, model: str, penetrations: str = "all") -> str:
    """How many of a row's runs the cap ended: `25 of 30 runs end at the cap of 60 updates`."""
    runs = _runs(d, model, penetrations)
    caps = sorted({e for e, _ in runs if e != "plateau"})
    n = sum(e != "plateau" for e, _ in runs)
    return f"{n} of {len(runs)} runs end at the cap" + (f" of {caps[0].split()[1]} updates" if len(caps) == 1 else "")


def left_uniform(d: Data, model: str, below: float = 1.0) -> str:
    """Yan's runs whose entropy left the uniform policy (below `below` nats): `0.67-0.89 ... in 5 of 6 runs`."""
    values = [v for _, v in _runs(d, model)]
    left = [v for v in values if v < below]
    return f"{_span(left, '', '{:.2f}')} at its last update in {len(left)} of {len(values)} runs"


# ---- "What learning changed" (table*_vs_resolver.csv) and the per-episode rows


def _vs(d: Data, model: str, penetration: float | None = None):
    """(table, penetration, demand, travel minus the resolver's, lo, hi, share, the resolver's travel) per cell."""
    for name in ("table3", "table4"):
        t, ref = d.table(f"{name}_vs_resolver"), d.table(name)
        for r in t[t["model"] == model].itertuples(index=False):
            if penetration is not None and r.penetration != penetration:
                continue
            res = ref[(ref["model"] == "Resolver") & (ref["penetration"] == r.penetration)].iloc[0]
            row = r._asdict()
            for c in [c for c in t.columns if c.endswith("_travel_vs_resolver_s")]:
                dm = c.split("_")[0]
                if pd.notna(row[c]):
                    yield (
                        name,
                        r.penetration,
                        int(dm[1:]),
                        row[c],
                        row[c + "_lo"],
                        row[c + "_hi"],
                        row[f"{dm}_resolver_diff_share"],
                        res[f"{dm}_travel_time_s"],
                    )


def share_span(d: Data, model: str, table: str | None = None, fmt: str = "{:.1f}") -> str:
    """The range of a row's `resolver_diff_share` (IQM per cell) in `table` (or both): `0.1-4.6 %`."""
    return _span([100 * c[6] for c in _vs(d, model) if table in (None, c[0])], " %", fmt)


def episode_share(d: Data, controller: str) -> str:
    """The range of a controller's `resolver_diff_share` over its episodes: `0.4-4.6 %`."""
    return _span(100 * d.episodes.loc[d.episodes["controller"] == controller, "resolver_diff_share"], " %")


def vs_value(d: Data, model: str, table: str, column: str) -> str:
    """One cell of "What learning changed", signed with its interval: `+0.06 s [-0.46, +0.13]`."""
    t = d.table(f"{table}_vs_resolver")
    r = t[t["model"] == model].iloc[0]
    return f"{r[column]:+.2f} s [{r[column + '_lo']:+.2f}, {r[column + '_hi']:+.2f}]"


def gains(d: Data, model: str, penetration: float | None = None, pct: bool = False) -> str:
    """A row's gains over the resolver where its interval is below 0: `0.8-2.1 s` (`, 2-4.5 %`)."""
    won = [(-c[3], -100 * c[3] / c[7]) for c in _vs(d, model, penetration) if c[5] < 0]
    text = _span([g for g, _ in won])
    return text + (f", {_span([p for _, p in won], ' %', '{:.2g}')} of the travel time" if pct else "")


def most_gain(d: Data, model: str) -> str:
    """A row's largest gain over the resolver where its interval is below 0: `2.1 s (4.5 %)`."""
    won = [(-c[3], -100 * c[3] / c[7]) for c in _vs(d, model) if c[5] < 0]
    g, pct = max(won)
    return f"{g:.1f} s ({pct:.1f} %)"


def team_within(d: Data) -> str:
    """The largest travel-time difference between HGRL + team reward and HGRL in any cell: `0.9 s`."""
    diffs = []
    for name in ("table3", "table4"):
        t = d.table(name)
        team = t[t["model"] == "HGRL + team reward"]
        for r in team.itertuples(index=False):
            base = t[(t["model"] == "HGRL") & (t["penetration"] == r.penetration)].iloc[0]
            diffs += [abs(getattr(r, c) - base[c]) for c in t.columns if c.endswith("_travel_time_s")]
    return f"{max(diffs):.1f} s"


def _planner_cell(v: float, lo: float, hi: float) -> str:
    text = f"{v:+.2f} [{lo:+.2f}, {hi:+.2f}]"
    return f"**{text}**" if hi < 0 else text


def planner_table(d: Data) -> str:
    """planner.md's table: the Planner's travel time minus the resolver's per cell, in bold where it wins."""
    lines = ["", "", "| cell | 600 veh/h | 900 veh/h | 1200 veh/h |", "|---|---|---|---|"]
    cells = list(_vs(d, "Planner"))
    for name in ("table3", "table4"):
        for p in sorted({c[1] for c in cells if c[0] == name}, reverse=True):
            at = {c[2]: _planner_cell(*c[3:6]) for c in cells if c[0] == name and c[1] == p}
            x = "I" if name == "table3" else "II"
            lines.append(f"| {x}, p {p:.1f} | " + " | ".join(at.get(dm, "") for dm in (600, 900, 1200)) + " |")
    return "\n".join(lines).replace("|  |", "| |").replace("|  |", "| |")


ORDER_ROWS = ("resolver_best", "planner", "order_planner")


def order_planner_table(d: Data) -> str:
    """planner.md's table: per cell the resolver's mean travel time and each row's minus it, paired by
    evaluation seed: mean [min, max] over the seeds, the order planner in bold."""
    e = d.episodes
    lines = [
        "",
        "",
        "| cell | demand | Resolver [s] | Resolver (best order) | hold planner | Planner (order) |",
        "|---|---|---|---|---|---|",
    ]
    cells = e[e["controller"] == "order_planner"][["intersection", "penetration", "demand_vph"]].drop_duplicates()
    cells = cells.sort_values(["intersection", "penetration", "demand_vph"], ascending=[True, False, True])
    for x, p, dm in cells.itertuples(index=False):
        at = e[(e["intersection"] == x) & (e["penetration"] == p) & (e["demand_vph"] == dm)]
        res = at[at["controller"] == "resolver"].set_index("seed")["travel_time_s"]
        row = [f"{x}, p {p:.1f}", f"{dm:.0f} veh/h", f"{res.mean():.2f}"]
        for c in ORDER_ROWS:
            diff = at[at["controller"] == c].set_index("seed")["travel_time_s"] - res
            text = f"{diff.mean():+.2f} [{diff.min():+.2f}, {diff.max():+.2f}]"
            row.append(f"**{text}**" if c == "order_planner" else text)
        lines.append("| " + " | ".join(row) + " |")
    return "\n".join(lines)


UNGUARDED = ("yan", "yan_ppo")  # no resolver guards them


def _label(controller: str) -> str:
    return LABELS.get(controller, controller)


def episodes(d: Data) -> str:
    return str(len(d.episodes))


def guarded(d: Data) -> str:
    """The episodes of the rows on the resolver, TL and NoTL: the rows leaving a trip unfinished or colliding."""
    e = d.episodes[~d.episodes["controller"].isin(UNGUARDED)]
    g = e.groupby("controller")
    unfinished = [_label(c) for c, n in g["n_unfinished"].max().items() if n > 0]
    hits = [
        f"{_label(c)}, {int(n)} collisions over its {g.size()[c]} episodes"
        for c, n in g["collisions"].sum().items()
        if n
    ]
    return (
        f"the {len(e)} of the rows on the resolver, TL or NoTL: "
        + (f"episodes of {', '.join(unfinished)} leave" if unfinished else "none leaves")
        + " a measured vehicle unfinished, and none collides"
        + (f" except {'; '.join(hits)}" if hits else "")
    )


def unguarded_collisions(d: Data) -> str:
    e = d.episodes
    n = [int(e.loc[e["controller"] == c, "collisions"].sum()) for c in UNGUARDED]
    k = {int((e["controller"] == c).sum()) for c in UNGUARDED}
    return f"{n[0]} and {n[1]} times over their " + ("/".join(map(str, sorted(k)))) + " episodes each"


def unguarded_max(d: Data, column: str, intersection: str, unit: str = "") -> str:
    """The largest per-episode value of a column over Yan and Yan (PPO) at one intersection: `503`."""
    e = d.episodes
    v = e.loc[e["controller"].isin(UNGUARDED) & (e["intersection"] == intersection), column].max()
    return f"{v:.0f}{unit}"


def unguarded_lockups(d: Data) -> str:
    """The most episodes of one cell of Yan or Yan (PPO) that locked up: `6 of 9`."""
    e = d.episodes[d.episodes["controller"].isin(UNGUARDED)]
    g = e.groupby(["controller", "intersection", "demand_vph"])["locked_up"]
    n, k = g.sum(), g.size()
    return f"{int(n.max())} of {int(k[n.idxmax()])}"


def unfinished_means(d: Data, controller: str, intersection: str) -> str:
    """The range over cells of a controller's mean unfinished trips per episode: `84-302`."""
    e = d.episodes
    at = e[(e["controller"] == controller) & (e["intersection"] == intersection)]
    return _span(at.groupby("demand_vph")["n_unfinished"].mean(), "", "{:.0f}")


def ablation(d: Data) -> str:
    """Table 6's ranking by travel time: `HGRL 31.0 < GRL_SAT 31.1 < ... = DRL 33.2 s, every trip finished`."""
    t = d.table("table6").sort_values("travel_time_s")
    text = t["model"].iloc[0] + f" {t['travel_time_s'].iloc[0]:.1f}"
    for (_, a), (_, b) in zip(t.iloc[:-1].iterrows(), t.iloc[1:].iterrows(), strict=True):
        sign = "=" if f"{a.travel_time_s:.1f}" == f"{b.travel_time_s:.1f}" else "<"
        text += f" {sign} {b.model} {b.travel_time_s:.1f}"
    return text + " s" + (", every trip finished" if (t["n_unfinished"] == 0).all() else "")


def ablation_span(d: Data) -> str:
    t = d.table("table6")["travel_time_s"]
    return f"{t.max() - t.min():.1f} s"


# ---- the scorecard


def beyond_counts(d: Data) -> str:
    lines = d.card[d.card["source"] == "beyond"]
    return (
        f"{_counts(lines, 'verdict')} of {len(lines)} lines; after Holm's correction {_counts(lines, 'verdict_holm')}"
    )


def versus_holm(d: Data, claim: str) -> str:
    """A line beyond the paper after Holm's correction (travel time): `holds in 1, does not in 1`."""
    n = _beyond(d, claim)["verdict_holm"].value_counts()
    return f"holds in {int(n.get('holds', 0))}, does not in {int(n.get('does not hold', 0))}"


def versus_cells(d: Data, claim: str) -> str:
    """A line beyond the paper (travel time) with the cells that decide and their relative gain."""
    lines = _beyond(d, claim)

    def cells(verdict: str) -> str:
        held = lines[lines["verdict"] == verdict]
        return "; ".join(
            f"{r.intersection}, p {r.penetration:.1f}, {r.demand_vph:.0f} veh/h: {abs(r.gain_pct):.1f} %"
            for r in held.itertuples()
        )

    n = lines["verdict"].value_counts()
    text = f"holds in {int(n.get('holds', 0))} of {len(lines)} cells"
    text += f" ({cells('holds')})" if n.get("holds", 0) else ""
    text += f", does not in {int(n.get('does not hold', 0))}"
    return text + (f" ({cells('does not hold')})" if n.get("does not hold", 0) else "")


def versus_times(d: Data, claim: str) -> str:
    """A line beyond the paper (travel time) against its reference, the cells that decide with both travel
    times and the relative gain: `faster in 2 of 8 cells (II, p 0.7, 900 veh/h: 44.4 vs 46.6 s, 2.4 % [2.2, 2.7];
    ...), slower in 2 (...) and undecided in 4`."""
    lines = _beyond(d, claim)

    def cells(verdict: str) -> str:
        return "; ".join(
            f"{r.intersection}, p {r.penetration:.1f}, {r.demand_vph:.0f} veh/h: {r.ours_model:.1f} vs "
            f"{r.ours_reference:.1f} s, {abs(r.gain_pct):.1f} % [{min(abs(r.gain_pct_lo), abs(r.gain_pct_hi)):.1f}, "
            f"{max(abs(r.gain_pct_lo), abs(r.gain_pct_hi)):.1f}]"
            for r in lines[lines["verdict"] == verdict].itertuples()
        )

    n = lines["verdict"].value_counts()
    text = f"faster in {int(n.get('holds', 0))} of {len(lines)} cells"
    text += f" ({cells('holds')})" if n.get("holds", 0) else ""
    text += f", slower in {int(n.get('does not hold', 0))}"
    text += f" ({cells('does not hold')})" if n.get("does not hold", 0) else ""
    return text + f" and undecided in {int(n.get('undecided', 0))}"


def slower_in(d: Data, claim: str) -> str:
    """A line beyond the paper that does not hold (travel time): `does not hold in 8 of 8 cells (4-29 % slower)`."""
    lines = _beyond(d, claim)
    lost = lines[lines["verdict"] == "does not hold"]
    text = f"does not hold in {len(lost)} of {len(lines)} cells"
    return text + (f" ({_span(-lost['gain_pct'], ' %', '{:.0f}')} slower)" if len(lost) else "")


def paper_not_holding(d: Data) -> str:
    """The paper's claims that do not hold, by what they compare: the lines against Wang per metric, the
    ablation's pairs, and any other."""
    card = d.card
    lost = card[(card["source"] != "beyond") & (card["verdict"] == "does not hold")]
    wang = lost[lost["reference"] == "wang"]
    ablation_ = lost[lost["source"] == "table6"]
    parts = []
    for metric, g in wang.groupby("metric", sort=False):
        text = f"{metric.removesuffix('_s').removesuffix('_ml').replace('_', ' ')} in {len(g)}"
        if metric == "travel_time_s":
            text += ": " + " and ".join(
                f"{r.intersection}, p {r.penetration:.1f}, {r.demand_vph:.0f} veh/h" for r in g.itertuples()
            )
        parts.append(text)
    text = (
        f"of the {len(lost)} that do not hold, {len(wang)} are cells where our HGRL and Wang are in the other "
        f"order from the paper's ({'; '.join(parts)}), and {len(ablation_)} are pairs of the ablation's ranking "
        f"({', '.join(ablation_['claim'])})"
    )
    others = len(lost) - len(wang) - len(ablation_)
    return text + (f", and {others} others" if others else "")


# ---- the stage groups


def network_updates(d: Data, run: str, sep: str = " + ") -> str:
    """The updates of a network training's three runs: `27 + 29 + 28`."""
    return sep.join(map(str, d.updates(f"data/network/logs/{run}")))


def network_update_span(d: Data, method: str) -> str:
    """The range of the updates of a method's network training runs: `27-29`."""
    return _span(
        [n for net in ("corridor", "grid") for n in d.updates(f"data/network/logs/{net}-p1.0-{method}")], "", "{:.0f}"
    )


def network_evaluations(d: Data) -> str:
    """The network study's evaluation stages (rules, zero-shot, trained rows) and their summed time."""
    prefix = GROUPS["network"] + ":network_"
    times = [
        t
        for s, t in d.stage_seconds.items()
        if s.startswith(prefix) and s[len(prefix) :].split("@")[0] in ("rule", "zero_shot", "hgrl", "wang")
    ]
    return f"{len(times)} evaluation stages {clock(sum(times))}"


def stages_time(d: Data, names: tuple[str, ...]) -> str:
    """The summed time of the named stages (each its latest line)."""
    return clock(sum(d.stage_seconds[n] for n in names))


NETWORK_COLUMNS = (
    "TL",
    "TL (green wave)",
    "NoTL",
    "Resolver",
    "HGRL (trained on I)",
    "Wang (trained on I)",
    "Wang (trained on the network)",
    "HGRL (trained on the network)",
)


CAP_COLUMNS = {
    "run": "run (seed 0)",
    "updates": "updates",
    "today_cap": "today's cap",
    "plateau_first_held": "plateau test first held",
    "greedy_cap": "greedy cap",
    "greedy_flat_from": "greedy flat from",
    "greedy_tt_at_today_cap_s": "greedy travel time at today's cap [s]",
    "greedy_tt_at_greedy_cap_s": "at the greedy cap",
    "greedy_tt_at_end_s": "at the end",
}


def cap_table(d: Data) -> str:
    """The cap study's table, data/results/cap-study/caps.csv: per run where the plateau test first held,
    where its greedy travel time stopped improving beyond its interval, and that travel time there."""
    t = pd.read_csv(d.root / "data/results/cap-study/caps.csv")
    lines = ["", "", "| " + " | ".join(CAP_COLUMNS.values()) + " |", "|---" * len(CAP_COLUMNS) + "|"]
    for _, r in t.iterrows():
        cells = []
        for k in CAP_COLUMNS:
            v = r[k]
            cells.append(
                "never"
                if k == "plateau_first_held" and pd.isna(v)
                else f"{v:.1f}"
                if k.endswith("_s")
                else f"{v:.0f}"
                if isinstance(v, float)
                else str(v)
            )
        lines.append("| " + " | ".join(cells) + " |")
    return "\n".join(lines)


def _cap_run(d: Data, run: str) -> tuple[pd.DataFrame, pd.DataFrame, pd.Series]:
    folder = d.root / "data/cap-study" / run
    caps = pd.read_csv(d.root / "data/results/cap-study/caps.csv").set_index("run")
    return pd.read_csv(folder / "log.csv"), pd.read_csv(folder / "probes.csv"), caps.loc[run]


def cap_greedy_after(d: Data, run: str) -> str:
    """A cap-study run's greedy travel time over the probes from its greedy cap on: `58.5-69.4 s`."""
    _, probes, row = _cap_run(d, run)
    means = probes.groupby("update")["travel_time_s"].mean()
    return _span(means[means.index >= row["greedy_cap"]], " s", "{:.1f}")


def cap_value(d: Data, run: str, column: str) -> str:
    """A cap-study run's value in data/results/cap-study/caps.csv: an update (`140`) or a travel time (`62.3 s`)."""
    v = _cap_run(d, run)[2][column]
    return f"{v:.1f} s" if column.endswith("_s") else f"{v:.0f}"


def cap_window_change(d: Data, run: str, column: str, digits: int = 1) -> str:
    """A cap-study run's log column, the mean of its first 20 updates and of its last 20: `-27.7 to -18.0`."""
    log, _, _ = _cap_run(d, run)
    if column == "return":  # a policy learner's episodic return, a DQN's mean agent reward
        column = "charts/episodic_return" if "charts/episodic_return" in log else "charts/mean_reward"
    v = log[column]
    return f"{v.iloc[:20].mean():.{digits}f} to {v.iloc[-20:].mean():.{digits}f}"


def network_table(d: Data) -> str:
    """network.md's table: each row's travel time per network and demand (the IQM), the learned rows' with
    their paired difference to the resolver, from data/results/network/network.md."""
    t = d.network
    lines = [
        "",
        "",
        "| network, veh/h per entrance | " + " | ".join(NETWORK_COLUMNS) + " |",
        "|---" * (len(NETWORK_COLUMNS) + 1) + "|",
    ]
    for (network, demand), g in t.groupby(["network", "demand"], sort=False):
        g = g.set_index("row")
        cells = []
        for row in NETWORK_COLUMNS:
            travel = g.loc[row, "travel time [s]"].split(" [")[0]
            vs = g.loc[row, "travel time vs Resolver [s]"]
            if row == "Resolver":
                cells.append(f"**{travel}**")
            elif row.startswith(("HGRL", "Wang")):
                sign = "" if vs.startswith("-") else "+"
                cells.append(f"{travel} ({sign}{vs})")
            else:
                cells.append(travel)
        lines.append(f"| {network}, {demand} | " + " | ".join(cells) + " |")
    return "\n".join(lines)


def hdv_table(d: Data) -> str:
    """robustness.md's table: HGRL + HDV nodes at 600 / 900 / 1200 veh/h, minus HGRL, and paired minus the resolver."""
    t, vs = d.table("table3"), d.table("table3_vs_resolver")
    rates = sorted(t.loc[t["model"] == "HGRL + HDV nodes", "penetration"])
    demands = [c.removesuffix("_travel_time_s") for c in t.columns if c.endswith("_travel_time_s")]

    def row(model: str, p: float, frame: pd.DataFrame = t) -> pd.Series:
        return frame[(frame["model"] == model) & (frame["penetration"] == p)].iloc[0]

    own = [" / ".join(f"{row('HGRL + HDV nodes', p)[f'{dm}_travel_time_s']:.1f}" for dm in demands) for p in rates]
    minus = [
        " / ".join(
            f"{row('HGRL + HDV nodes', p)[f'{dm}_travel_time_s'] - row('HGRL', p)[f'{dm}_travel_time_s']:+.1f}"
            for dm in demands
        )
        for p in rates
    ]
    paired = []
    for p in rates:
        r = row("HGRL + HDV nodes", p, vs)
        c = [f"{dm}_travel_vs_resolver_s" for dm in demands]
        paired.append(" / ".join(f"{r[x]:+.2f} [{r[x + '_lo']:.2f}, {r[x + '_hi']:.2f}]" for x in c))
    return "\n".join(
        [
            "",
            "",
            "| I, travel time (s) | " + " | ".join(f"p {p:.1f}" for p in rates) + " |",
            "|---" * (len(rates) + 1) + "|",
            "| HGRL + HDV nodes | " + " | ".join(own) + " |",
            "| its IQM minus HGRL's | " + " | ".join(minus) + " |",
            '| paired minus the resolver ("What learning changed") | ' + " | ".join(paired) + " |",
        ]
    )


# ---- network.md's findings (data/results/network/network.md, data/network/rows/, data/network/logs/)

NETWORK_ROWS = {
    "tl": "TL",
    "tl_wave": "TL (green wave)",
    "notl": "NoTL",
    "resolver": "Resolver",
    "hgrl_zero_shot": "HGRL (trained on I)",
    "wang_zero_shot": "Wang (trained on I)",
    "wang": "Wang (trained on the network)",
    "hgrl": "HGRL (trained on the network)",
}
WHERE = {"corridor": "on the corridor", "grid": "in the grid"}


def _net(d: Data, row: str, column: str = "travel time [s]") -> dict[tuple[str, int], float]:
    """A network.md row's leading number per (network, demand): `{("corridor", 600): 38.8, ...}`."""
    t = d.network[d.network["row"] == row]
    return {(n, dm): float(v.split(" [")[0]) for n, dm, v in zip(t["network"], t["demand"], t[column], strict=True)}


def _net_interval(d: Data, row: str, column: str = "travel time vs Resolver [s]") -> dict[tuple[str, int], tuple]:
    """A network.md row's (value, lo, hi) per (network, demand)."""
    t = d.network[d.network["row"] == row]
    out = {}
    for n, dm, v in zip(t["network"], t["demand"], t[column], strict=True):
        m = re.match(r"(-?[\d.]+)(?: \[(-?[\d.]+), (-?[\d.]+)\])?", v)
        out[(n, dm)] = (float(m[1]), float(m[2] or m[1]), float(m[3] or m[1]))
    return out


def resolver_cut(d: Data, row: str, paired: bool = True) -> str:
    """How much of a rule's travel time the resolver takes off (its IQMs): `54-65 % off TL's travel time
    (69-131 s, paired)`."""
    own, res = _net(d, row), _net(d, "Resolver")
    pct = [100 * (own[c] - res[c]) / own[c] for c in own]
    text = f"{_span(pct, ' %', '{:.0f}')} off {row}'s travel time"
    if paired:
        text += f" ({_span([v for v, _, _ in _net_interval(d, row).values()], ' s', '{:.0f}')}, paired)"
    return text


def network_drains(d: Data, controller: str = "resolver") -> str:
    """Whether a row of data/network/rows/ finishes every trip: `finishes every trip of every episode`."""
    e = d.network_rows[d.network_rows["controller"] == controller]
    left = e[e["n_unfinished"] > 0]
    if left.empty:
        return "finishes every trip of every episode"
    return f"leaves {int(left['n_unfinished'].sum())} trips unfinished in {len(left)} of its {len(e)} episodes"


def network_unfinished(d: Data, rows: tuple[str, ...], demand: int = 900) -> str:
    """The unfinished trips (IQM) of rows at one demand, where not 0: `9-16` or `42 in the grid`."""
    values = {c: v for row in rows for c, v in _net(d, row, "unfinished trips").items() if c[1] == demand and v}
    if len(rows) > 1:
        return _span(values.values(), "", "{:.0f}")
    return " and ".join(f"{v:.0f} {WHERE[n]}" for (n, _), v in values.items())


def network_collisions(d: Data, controller: str) -> str:
    """The cells in which any episode of a row collides: `3 of the 4 cells`."""
    e = d.network_rows[d.network_rows["controller"] == controller]
    n = e.groupby(["network", "demand_vph"])["collisions"].sum()
    return f"{int((n > 0).sum())} of the {len(n)} cells"


def behind(d: Data, row: str, pct: bool = False) -> str:
    """A learned row's paired travel-time difference to the resolver over the cells: `0.3-1.5 s (0.8-1.4 %)`."""
    vs, res = _net_interval(d, row), _net(d, "Resolver")
    text = _span([v for v, _, _ in vs.values()])
    return text + (f" ({_span([100 * vs[c][0] / res[c] for c in vs], ' %')})" if pct else "")


def beyond_interval(d: Data, row: str) -> str:
    """In how many cells a row's paired interval to the resolver is above 0: `in 3 of 4 cells`, `in every cell`."""
    vs = _net_interval(d, row).values()
    n = sum(lo > 0 for _, lo, _ in vs)
    return "in every cell" if n == len(vs) else f"in {n} of {len(vs)} cells"


def row_versus(d: Data, row: str, other: str, within: tuple[str, object]) -> str:
    """A row's IQM travel time against another's: within some seconds in the cells of `within`
    (`("demand", 600)` or `("network", "corridor")`), faster or slower in each other cell."""
    a, b = _net(d, row), _net(d, other)
    field = 0 if within[0] == "network" else 1
    inside = [abs(a[c] - b[c]) for c in a if c[field] == within[1]]
    where = WHERE[within[1]] if field == 0 else f"at {within[1]} veh/h"
    parts = []
    for c in [c for c in a if c[field] != within[1]]:
        diff = a[c] - b[c]
        at = f"at {c[1]} veh/h" if field == 0 else f"{WHERE[c[0]]} at {c[1]}"
        parts.append(f"{abs(diff):.1f} s {'faster' if diff < 0 else 'slower'} {at}")
    head = f"within {max(inside):.1f} s {where}"
    if field == 0:
        return f"{head}; {WHERE[[c for c in a if c[0] != within[1]][0][0]]} " + " and ".join(parts)
    return f"{head}, " + " and ".join(parts)


def green_wave(d: Data) -> str:
    """The green wave against TL: `within 2.2 s of TL, inside its interval in every cell`."""
    tl, wave = _net(d, "TL"), _net_interval(d, "TL (green wave)", "travel time [s]")
    inside = sum(lo <= tl[c] <= hi for c, (_, lo, hi) in wave.items())
    where = "in every cell" if inside == len(tl) else f"in {inside} of {len(tl)} cells"
    return f"within {max(abs(wave[c][0] - tl[c]) for c in tl):.1f} s of TL, TL inside its interval {where}"


def _window(frames: list[pd.DataFrame], column: str, end: str, n: int = 3) -> list[float]:
    """Each run's mean of a log column over its first or last `n` updates."""
    return [float((f[column].head(n) if end == "first" else f[column].tail(n)).mean()) for f in frames]


def curve(d: Data, method: str, end: str) -> str:
    """A network training's override rate and travel time over its first or last three updates:
    `override rate 0.30, travel 73-94 s on the corridor and 116-134 s in the grid`."""
    logs = {net: d.network_logs[f"{net}-p1.0-{method}"] for net in WHERE}
    override = [v for frames in logs.values() for v in _window(frames, "train/override_rate", end)]
    travel = [
        f"{_span(_window(frames, 'train/travel_time_s', end), ' s', '{:.0f}')} {WHERE[net]}"
        for net, frames in logs.items()
    ]
    return f"override rate {sum(override) / len(override):.2f}, travel " + " and ".join(travel)


def curve_travel(d: Data, method: str, network: str) -> str:
    """A network training's travel time from its first to its last three updates: `from 63-82 s ... to 56-62 s`."""
    frames = d.network_logs[f"{network}-p1.0-{method}"]
    first, last = (_span(_window(frames, "train/travel_time_s", e), " s", "{:.0f}") for e in ("first", "last"))
    return f"from {first} over its first three updates to {last} over its last three"


def network_entropy(d: Data, method: str = "hgrl") -> str:
    """The entropy of a network training from its first update to its last: `from 0.69 to 0.04-0.07`."""
    frames = [f for net in WHERE for f in d.network_logs[f"{net}-p1.0-{method}"]]
    first = sum(f["losses/entropy"].iloc[0] for f in frames) / len(frames)
    return f"from {first:.2f} to {_span([f['losses/entropy'].iloc[-1] for f in frames], '', '{:.2f}')}"


def network_greedy(d: Data, method: str = "wang") -> str:
    """Wang's greedy action at its last update: against the initial network's on the probe states
    (`losses/greedy_moved`), and the share of the update's observations it changed (`losses/greedy_change`)."""
    frames = [f for net in WHERE for f in d.network_logs[f"{net}-p1.0-{method}"]]
    moved = [100 * f["losses/greedy_moved"].iloc[-1] for f in frames]
    change = [100 * f["losses/greedy_change"].iloc[-1] for f in frames]
    return (
        f"{_span(moved, ' %', '{:.0f}')} of the probe states, and that update changed it on "
        f"{_span(change, ' %', '{:.0f}')} of its observations"
    )


def network_stops(d: Data, controller: str = "wang", demand: int = 600) -> str:
    """A row's median stops per vehicle against the resolver's per network at one demand."""
    e = d.network_rows[d.network_rows["demand_vph"] == demand]
    med = e.groupby(["controller", "network"])["stops_per_vehicle"].median()
    return (
        " and ".join(f"{med[controller, n]:.2f} against {med['resolver', n]:.2f} {WHERE[n]}" for n in WHERE).replace(
            " against", " stops per vehicle against", 1
        )
        + f" (medians at {demand} veh/h)"
    )


LEARNED = ("hgrl", "hgrl_zero_shot", "wang_zero_shot", "wang")


def learned_unfinished(d: Data, demand: int = 900) -> str:
    """The learned rows' episodes at one demand that leave trips unfinished, per row and network, each with
    the upper end of its cell's paired interval (the IQM hides them)."""
    e = d.network_rows[(d.network_rows["demand_vph"] == demand) & (d.network_rows["n_unfinished"] > 0)]
    words = {1: "one", 2: "two", 3: "three"}
    parts = []
    for c in LEARNED:
        row = NETWORK_ROWS[c]
        at = []
        for n in WHERE:
            g = e[(e["controller"] == c) & (e["network"] == n)]
            if g.empty:
                continue
            counts = " and ".join(f"{int(n)}" for n in g["n_unfinished"]) + " trips"
            counts += "".join(f", the {int(r.n_unfinished)} a lock-up," for r in g.itertuples() if r.locked_up)
            hi = _net_interval(d, row)[(n, demand)][2]
            episodes = f"{words.get(len(g), len(g))} episode" + ("s" if len(g) > 1 else "")
            at.append(f"{counts} in {episodes} {WHERE[n]} ({hi:.1f} s)")
        if at:
            parts.append(f"{row.replace(' (', ' ').rstrip(')')}, {' and '.join(at)}")
    return "; ".join(parts)


# ---- robustness.md's study (data/results/robustness/table.csv)

FAULTS = {
    "position_noise_m": ("m position noise", 1),
    "speed_noise_mps": ("m/s speed noise", 1),
    "delay_steps": ("steps of delay", 1),
    "loss_prob": ("% loss", 100),
}
ROBUST_LABELS = {
    "hgrl": "HGRL",
    "wang": "Wang",
    "resolver": "resolver alone",
    "tl": "TL",
    "notl": "NoTL",
    "hgrl_robust": "HGRL trained under the fault",
}


def _robust(d: Data, controller: str, penetration: float, fault: str = "none") -> pd.DataFrame:
    t = d.robustness
    return t[(t["controller"] == controller) & (t["penetration"] == penetration) & (t["fault"] == fault)]


def _levels(d: Data, fault: str) -> str:
    scale = FAULTS[fault][1]
    return " / ".join(f"{v * scale:g}" for v in sorted(set(d.robustness.loc[d.robustness["fault"] == fault, "level"])))


def robust_levels(d: Data, controller: str, penetration: float) -> str:
    """A row's travel time fault-free and at each observation fault's levels: `31.0 fault-free, 31.0 / 31.0
    with 1 / 3 m position noise, ...`."""
    text = f"{_robust(d, controller, penetration)['travel_time_s'].iloc[0]:.1f} fault-free"
    for fault, (label, scale) in FAULTS.items():
        r = _robust(d, controller, penetration, fault).sort_values("level")
        values = " / ".join(f"{v:.1f}" for v in r["travel_time_s"])
        levels = " / ".join(f"{v * scale:g}" for v in r["level"])
        text += f", {values} with {levels} {label}"
    return text


def robust_fault(d: Data, controller: str, fault: str) -> str:
    """A row's travel time at one fault's levels per penetration: `33.2 / 32.9 at p 1.0 and 65.7 / 64.5 at p 0.7`."""
    parts = []
    for p in (1.0, 0.7):
        r = _robust(d, controller, p, fault).sort_values("level")
        parts.append(" / ".join(f"{v:.1f}" for v in r["travel_time_s"]) + f" at p {p:.1f}")
    return " and ".join(parts)


def robust_unchanged(d: Data, controller: str, fault: str) -> str:
    """Whether a fault leaves a row's travel time as fault-free: `unchanged to the last digit (32.6 at p 1.0, ...)`."""
    parts, same = [], True
    for p in (1.0, 0.7):
        free = _robust(d, controller, p)["travel_time_s"].iloc[0]
        same &= bool((_robust(d, controller, p, fault)["travel_time_s"] == free).all())
        parts.append(f"{free:.1f} at p {p:.1f}")
    return ("unchanged to the last digit" if same else "changed") + f" ({', '.join(parts)})"


def robust_worst(d: Data, controller: str, faults: tuple[str, ...] = tuple(FAULTS), detail: bool = False) -> str:
    """The most a row's travel time rises over its fault-free one under the faults: `1.4 s` (`(p 0.7, 50 %
    loss: 66.6)`)."""
    worst = (float("-inf"), None)
    for fault in faults:
        for p in (1.0, 0.7):
            free = _robust(d, controller, p)["travel_time_s"].iloc[0]
            for r in _robust(d, controller, p, fault).itertuples():
                worst = max(worst, (r.travel_time_s - free, (p, fault, r.level, r.travel_time_s)), key=lambda w: w[0])
    cost, (p, fault, level, value) = worst
    label, scale = FAULTS[fault]
    return f"{cost:.1f} s" + (f" (p {p:.1f}, {level * scale:g} {label}: {value:.1f})" if detail else "")


def robust_ttc(d: Data, controller: str, penetration: float | None = None) -> str:
    """The most TTC conflicts per episode (IQM) of a row under any observation fault: `0.2`."""
    t = d.robustness
    t = t[(t["controller"] == controller) & t["fault"].isin(FAULTS)]
    if penetration is not None:
        t = t[t["penetration"] == penetration]
    return f"{t['ttc_conflicts'].max():.1f}"


def robust_free_ttc(d: Data, controller: str, penetration: float) -> str:
    return f"{_robust(d, controller, penetration)['ttc_conflicts'].iloc[0]:.1f}"


def robust_span(d: Data, controller: str, penetration: float) -> str:
    """A row under every observation fault at one penetration: `61.9 fault-free and 60.8-62.8 under every
    observation fault, with 0.4-0.6 TTC conflicts per episode (0.4 fault-free)`."""
    t = d.robustness
    t = t[(t["controller"] == controller) & (t["penetration"] == penetration) & t["fault"].isin(FAULTS)]
    free = _robust(d, controller, penetration).iloc[0]
    return (
        f"{free['travel_time_s']:.1f} fault-free and {_span(t['travel_time_s'], '')} under every observation fault, "
        f"with {_span(t['ttc_conflicts'], '')} TTC conflicts per episode ({free['ttc_conflicts']:.1f} fault-free)"
    )


def robust_hdv_guarded(d: Data, penetration: float = 0.7) -> str:
    """The most HDV variability changes the guarded rows' travel time: `4.1 s for ... (HGRL 61.9 -> 66.0)`."""
    changes = []
    for c in ("hgrl", "wang", "resolver"):
        a = _robust(d, c, penetration)["travel_time_s"].iloc[0]
        b = _robust(d, c, penetration, "hdv_variability")["travel_time_s"].iloc[0]
        changes.append((abs(b - a), c, a, b))
    n, c, a, b = max(changes)
    return f"{n:.1f} s for the controllers the resolver guards ({ROBUST_LABELS[c]} {a:.1f} -> {b:.1f})"


def robust_hdv_ttc(d: Data, penetration: float = 0.7) -> str:
    """TTC conflicts per episode fault-free -> under HDV variability per row, the lowest minimum TTC named."""
    rows = []
    for c in ("hgrl", "resolver", "tl", "wang", "notl"):
        a = _robust(d, c, penetration).iloc[0]
        b = _robust(d, c, penetration, "hdv_variability").iloc[0]
        rows.append((c, a["ttc_conflicts"], b["ttc_conflicts"], b["min_ttc_s"]))
    lowest = min(rows, key=lambda r: r[3])[0]
    return ", ".join(
        f"{a:.1f} -> {b:.1f} ({ROBUST_LABELS[c]}" + (f", minimum TTC {ttc:.2f} s)" if c == lowest else ")")
        for c, a, b, ttc in rows
    )


def robust_trained(d: Data, fault: str = "loss_prob") -> str:
    """HGRL trained under a fault against HGRL, fault-free and at the fault's levels."""

    def at(c: str, p: float, f: str) -> str:
        return " / ".join(f"{v:.1f}" for v in _robust(d, c, p, f).sort_values("level")["travel_time_s"])

    free = {c: [at(c, p, "none") for p in (1.0, 0.7)] for c in ("hgrl_robust", "hgrl")}
    under = {c: [at(c, p, fault) for p in (1.0, 0.7)] for c in ("hgrl_robust", "hgrl")}
    label, _ = FAULTS[fault]
    return (
        f"fault-free {free['hgrl_robust'][0]} s at p 1.0 and {free['hgrl_robust'][1]} at p 0.7 (HGRL: "
        f"{' and '.join(free['hgrl'])}), under {_levels(d, fault)} {label} {' and '.join(under['hgrl_robust'])} "
        f"(HGRL: {' and '.join(under['hgrl'])})"
    )


# ---- robustness.md's surrogate safety (the safety columns of Tables 3 and 4, the per-episode rows)

UNGUARDED_ROWS = ("TL", "NoTL (priority)", "NoTL (all-way stop)", "Yan", "Yan (PPO)")  # not on the resolver


def _n(v: float) -> str:
    """A count per episode as the safety bullets write it: `4.67`, `10`, `4.2`."""
    return f"{round(float(v), 2):g}"


def _zero_span(values) -> str:
    """A range of conflicts per episode: `0-1.0`, its lower end `0` where it is."""
    lo, hi = f"{min(values):.1f}", f"{max(values):.1f}"
    lo = "0" if lo == "0.0" else lo
    return lo if lo == hi else f"{lo}-{hi}"


def _safety(d: Data, table: str = "table3", demand: int = 900) -> pd.DataFrame:
    """A table's safety columns at one demand, named without their demand prefix."""
    t = d.table(table)
    columns = ("min_ttc_s", "ttc_p5_s", "min_pet_s", "pet_p5_s", "ttc_conflicts", "pet_conflicts")
    return t[["model", "penetration"]].assign(**{c: t[f"d{demand}_{c}"] for c in columns})


def _guarded(t: pd.DataFrame) -> pd.DataFrame:
    return t[~t["model"].isin(UNGUARDED_ROWS)]


def safety_guarded_pet(d: Data) -> str:
    """The minimum PET of the rows on the resolver at I, 900 veh/h over every rate, and their PET conflicts."""
    t = _guarded(_safety(d))
    text = f"{_span(t['min_pet_s'], ' s', '{:.2f}')} (2.00 is the cap)"
    most = t["pet_conflicts"].max()
    return text + (" and has no PET conflict at any rate" if most == 0 else f" and up to {_n(most)} PET conflicts")


def safety_pet_rows(d: Data, table: str) -> str:
    """The rows of a table with PET conflicts at 900 veh/h: `NoTL (priority) is the one row with PET conflicts:
    4.67 per episode (minimum PET 0.86 s, minimum TTC 0.79 s)`."""
    t = _safety(d, table)
    t = t[t["pet_conflicts"].round(2) > 0]
    if t.empty:
        return "no row has a PET conflict"
    each = [
        f"{_n(r.pet_conflicts)} per episode ({'' if len(t) == 1 else r.model + ', '}minimum PET {r.min_pet_s:.2f} s, "
        f"minimum TTC {r.min_ttc_s:.2f} s)"
        for r in t.itertuples()
    ]
    head = f"{t['model'].iloc[0]} is the one row" if len(t) == 1 else f"{', '.join(t['model'])} are the rows"
    return f"{head} with PET conflicts: " + "; ".join(each)


def safety_conflicts(d: Data, model: str, table: str) -> str:
    """A row's TTC conflicts per episode at 900 veh/h (p 1.0): `10`."""
    t = _safety(d, table)
    return _n(t.loc[(t["model"] == model) & (t["penetration"] == 1.0), "ttc_conflicts"].iloc[0])


def safety_unguarded(d: Data) -> str:
    """Yan's and Yan (PPO)'s minimum TTC and TTC conflicts at I, 900 veh/h."""
    t = _safety(d).set_index("model").loc[["Yan", "Yan (PPO)"]]
    return (
        f"{' and '.join(f'{v:.2f}' for v in t['min_ttc_s'])} s with "
        f"{' and '.join(_n(v) for v in t['ttc_conflicts'])} TTC conflicts per episode"
    )


def safety_guarded_ttc(d: Data) -> str:
    """The rows on the resolver at I, 900 veh/h: minimum TTC and TTC conflicts over every rate, and per row."""
    t = _guarded(_safety(d))

    def both(g: pd.DataFrame) -> str:
        return f"{_span(g['min_ttc_s'], ' s', '{:.2f}')} and {_zero_span(g['ttc_conflicts'])}"

    rows = ", ".join(f"{label} {both(t[t['model'] == m])}" for m, label in (("HGRL", "HGRL"), ("Wang", "Wang")))
    return f"minimum TTC {both(t)} TTC conflicts per episode ({rows}, the resolver {both(t[t['model'] == 'Resolver'])})"


def safety_closest(d: Data) -> str:
    """The row on the resolver with the lowest minimum TTC at I, 900 veh/h."""
    t = _guarded(_safety(d))
    r = t.loc[t["min_ttc_s"].idxmin()]
    return (
        f"{r['model']} has the lowest, at p {r['penetration']:.1f} ({r['min_ttc_s']:.2f} s, PET "
        f"{r['min_pet_s']:.2f} s, {r['ttc_conflicts']:.1f} conflicts per episode)"
    )


def safety_p5(d: Data, column: str) -> str:
    """The 5th percentile most rows share at I, 900 veh/h, and the rows that differ: `1.60 s in 33 of the 34
    rows (NoTL (all-way stop) 1.53 s)`."""
    t = _safety(d)
    v = t[column].round(2)
    mode = v.mode().iloc[0]
    other = t[v != mode]
    text = f"{mode:.2f} s in {len(t) - len(other)} of the {len(t)} rows"
    return text + (
        " (" + ", ".join(f"{r.model} {getattr(r, column):.2f} s" for r in other.itertuples()) + ")"
        if len(other)
        else ""
    )


def _cells(d: Data, controller: str, intersection: str, penetrations: tuple[float, ...], demand: int | None):
    e = d.episodes
    e = e[(e["controller"] == controller) & (e["intersection"] == intersection)]
    if demand is not None:
        e = e[e["demand_vph"] == demand]
    return [e[e["penetration"] == p] for p in penetrations]


def episode_stat(
    d: Data,
    controller: str,
    column: str,
    stat: str = "mean",
    fmt: str = "{:.0f}",
    scale: float = 1,
    unit: str = "",
    intersection: str = "I",
    penetrations: tuple[float, ...] = (0.5, 0.7),
    demand: int | None = None,
) -> str:
    """A per-episode column's mean, minimum or range per penetration, over a controller's episodes of one
    intersection (at one demand, or all): `67 / 93`, `0.4-4.8 % / 0.2-3.2 %`."""
    parts = []
    for g in _cells(d, controller, intersection, penetrations, demand):
        v = scale * g[column]
        parts.append(_span(v, unit, fmt) if stat == "span" else fmt.format(getattr(v, stat)()) + unit)
    return " / ".join(parts)


def episodes_clean(d: Data, controller: str) -> str:
    """Whether a controller's episodes finish every vehicle without a collision: `Every one of its 54 ...`."""
    e = d.episodes[d.episodes["controller"] == controller]
    left, hits = int((e["n_unfinished"] > 0).sum()), int(e["collisions"].sum())
    if not left and not hits:
        return f"Every one of its {len(e)} episodes finishes every vehicle without a collision"
    return f"Of its {len(e)} episodes, {left} leave a vehicle unfinished, with {hits} collisions in all"


def trained_ends(d: Data, model: str, table: str = "table3") -> str:
    """How a row's runs ended per rate, from its `trained` column: `plateau 49/60/cap 60 at p 0.5, ...`."""
    t = d.table(table)
    t = t[(t["model"] == model)].sort_values("penetration")
    return ", ".join(f"{tr.split(', ')[0]} at p {p:.1f}" for p, tr in zip(t["penetration"], t["trained"], strict=True))


def paired_faster_at(d: Data, model: str, like: str) -> str:
    """In how many of the cells another row has (`like`) a row is faster than the resolver, paired."""
    at = {(c[0], c[1], c[2]) for c in _vs(d, like)}
    mine = [c for c in _vs(d, model) if (c[0], c[1], c[2]) in at]
    return f"{sum(c[5] < 0 for c in mine)} of those {len(mine)} cells"


def paired_gains(d: Data, model: str) -> str:
    """The cells where a row is faster than the resolver, paired, and by how much: `in 4 cells, 0.9-1.4 s`."""
    won = [-c[3] for c in _vs(d, model) if c[5] < 0]
    return f"in {len(won)} cells, {_span(won)}" if won else "in no cell"


def planner_cells(d: Data, model: str = "Planner") -> str:
    return f"{len(list(_vs(d, model)))} cells"


def table_rates(d: Data, model: str, table: str = "table3", descending: bool = False) -> str:
    """The penetration rates a row of a table has: `p 0.5 and 0.7` (`p 1.0 and 0.7` descending)."""
    t = d.table(table)
    rates = [f"{v:.1f}" for v in sorted(t.loc[t["model"] == model, "penetration"], reverse=descending)]
    return "p " + (" and ".join([", ".join(rates[:-1]), rates[-1]]) if len(rates) > 1 else rates[0])


# ---- the training logs, data/logs/<cell>/s<seed>.csv


def train_logs(d: Data, runs: tuple[str, ...]) -> list[pd.DataFrame]:
    """The training logs of the cells' runs (`I-p1.0-hgrl_order`), cell then seed order."""
    folders = [d.root / "data/logs", *(d.root / f"data/{g}/logs" for g in ROW_GROUPS)]
    return [pd.read_csv(f) for run in runs for folder in folders for f in sorted((folder / run).glob("s*.csv"))]


def log_window(d: Data, runs: tuple[str, ...], column: str, n: int = 10, kind: str = "span") -> str:
    """The range over runs of a log column's mean over their last `n` updates: `0.81-0.92`, or
    `6e-5 to 5e-4` for `kind="exp"`."""
    values = [float(f[column].tail(n).mean()) for f in train_logs(d, runs)]
    if kind == "exp":
        lo, hi = (f"{v:.0e}".replace("e-0", "e-") for v in (min(values), max(values)))
        return lo if lo == hi else f"{lo} to {hi}"
    return _span(values, "", "{:.2f}")


def log_trend(d: Data, runs: tuple[str, ...], column: str = "train/travel_time_s", n: int = 10) -> str:
    """The range over runs of a log column's mean over the last `n` updates minus the first `n`: `-4.0 to +1.2 s`."""
    values = [float(f[column].tail(n).mean() - f[column].head(n).mean()) for f in train_logs(d, runs)]
    return f"{min(values):+.1f} to {max(values):+.1f} s"


def log_updates(d: Data, runs: tuple[str, ...]) -> str:
    """The updates of the cells' runs: `60`, or their range."""
    return _span([len(f) for f in train_logs(d, runs)], "", "{:.0f}")


ORDER_RUNS = {x: f"{x}-hgrl_order" for x in ("I-p1.0", "I-p0.7", "II-p1.0", "II-p0.7")}


# ---- results.md: the scorecard's scale and family, Resolver (best order)


def paper_scale(d: Data) -> str:
    """The paper's figures over ours per metric, for every row of its comparable claims (each row and cell once):
    `its travel times 0.9-2.7 times ours (median 1.4), ...`."""
    card = d.card
    lines = card[(card["source"] != "beyond") & (card["verdict"] != "not comparable")]
    keys = ["source", "intersection", "penetration", "demand_vph", "metric"]
    both = pd.concat(
        [
            lines[[*keys, side, f"paper_{end}", f"ours_{end}"]].set_axis([*keys, "row", "paper", "ours"], axis=1)
            for side, end in (("model", "model"), ("reference", "reference"))
        ]
    ).drop_duplicates([*keys, "row"])
    ratio = both["paper"] / both["ours"]
    parts = []
    for metric, label, fmt in (
        ("travel_time_s", "travel times", "{:.1f}"),
        ("waiting_time_s", "waiting times", "{:.2f}"),
        ("fuel_ml", "fuel", "{:.0f}"),
    ):
        r = ratio[both["metric"] == metric]
        parts.append(f"{label} {_span(r, '', fmt)} times ours (median {fmt.format(r.median())})")
    return "its " + ", its ".join(parts[:-1]) + " and its " + parts[-1]


def paper_family(d: Data) -> str:
    """The size of the paper's family for Holm's correction: its comparable claims."""
    card = d.card
    return str(int(((card["source"] != "beyond") & (card["verdict"] != "not comparable")).sum()))


def not_comparable(d: Data) -> str:
    """Which of the paper's claims are not comparable: `every claim against Yan`, if they are all of its."""
    paper = d.card[d.card["source"] != "beyond"]
    lost = paper[paper["verdict"] == "not comparable"]
    refs = sorted(set(lost["reference"]))
    whole = all((paper.loc[paper["reference"] == r, "verdict"] == "not comparable").all() for r in refs)
    names = " and ".join(_label(r) for r in refs)
    return f"every claim against {names} not comparable" if whole else f"{len(lost)} claims against {names}"


def best_order(d: Data) -> str:
    """Resolver (best order) against the resolver per cell, the mean of the paired differences (travel time):
    `faster in 5 of 8 cells (by up to 4.2 s, at I, p 0.7, 1200 veh/h) and slower in 3 (...)`."""
    e = d.episodes
    keys = ["intersection", "penetration", "demand_vph", "seed"]
    best = e[e["controller"] == "resolver_best"][[*keys, "travel_time_s"]]
    res = e[e["controller"] == "resolver"][[*keys, "travel_time_s"]]
    both = best.merge(res, on=keys, suffixes=("", "_res"))
    both["diff"] = both["travel_time_s"] - both["travel_time_s_res"]
    cells = both.groupby(keys[:3])["diff"].mean()

    def side(s: pd.Series) -> str:
        (x, p, dm), v = s.abs().idxmax(), s.abs().max()
        return f" (by up to {v:.1f} s, at {x}, p {p:.1f}, {dm:.0f} veh/h)" if len(s) else ""

    faster, slower = cells[cells.round(1) < 0], cells[cells.round(1) > 0]
    return f"faster in {len(faster)} of {len(cells)} cells{side(faster)} and slower in {len(slower)}{side(slower)}"


# ---- planner.md: the order planner episode by episode


def order_planner_episodes(d: Data) -> str:
    """The order planner against the resolver, Resolver (best order) and the hold planner, episode by episode
    on the same seeds (travel time), each episode where it is not faster named."""
    e = d.episodes
    keys = ["intersection", "penetration", "demand_vph", "seed"]
    plan = e[e["controller"] == "order_planner"][[*keys, "travel_time_s"]]
    res = e[e["controller"] == "resolver"][[*keys, "travel_time_s"]].rename(columns={"travel_time_s": "res"})
    parts = []
    for ref, label in (
        ("resolver", "the resolver"),
        ("resolver_best", "Resolver (best order)"),
        ("planner", "the hold planner"),
    ):
        other = e[e["controller"] == ref][[*keys, "travel_time_s"]].rename(columns={"travel_time_s": "ref"})
        both = plan.merge(other, on=keys).merge(res, on=keys)
        won = int((both["travel_time_s"] < both["ref"]).sum())
        text = f"than {label} in " + (f"all {len(both)}" if won == len(both) else f"{won}")
        lost = both[both["travel_time_s"] >= both["ref"]]
        if len(lost):
            text += (
                " (not at "
                + "; ".join(
                    f"{r.intersection}, p {r.penetration:.1f}, {r.demand_vph:.0f} veh/h, seed {r.seed}: "
                    f"{r.travel_time_s:.2f} s against {r.ref:.2f} s, where that row is {abs(r.res - r.ref):.1f} s "
                    f"{'faster' if r.res > r.ref else 'slower'} than the resolver"
                    for r in lost.itertuples()
                )
                + ")"
            )
        parts.append(text)
    return f"faster {parts[0]} episodes, " + " and ".join(parts[1:])


FIGURES: dict[str, Callable[[Data], str]] = {
    "table.headline": headline_table,
    "study.stages": stages,
    "study.trainings": trainings,
    "robustness.stages": functools.partial(stages, group="robustness"),
    "network.stages": functools.partial(stages, group="network"),
    "yan.stages": functools.partial(stages, group="yan"),
    "variants.stages": functools.partial(stages, group="variants"),
    "order.stages": functools.partial(stages, group="order"),
    "card.paper_counts": paper_counts,
    "card.tl_notl": tl_notl,
    "card.tl_notl_others": tl_notl_others,
    "card.findings": findings,
    "card.hgrl_vs_resolver": functools.partial(versus, claim="HGRL < Resolver"),
    "card.order_planner_vs_resolver": functools.partial(versus, claim="Planner (order) < Resolver"),
    "card.hgrl_order_vs_resolver": functools.partial(versus, claim="HGRL (order) < Resolver"),
    "card.wang_I": functools.partial(wang_below_one, intersection="I"),
    "card.wang_II": functools.partial(wang_below_one, intersection="II"),
    "paired.hgrl_vs_resolver": functools.partial(paired_vs_resolver, model="HGRL"),
    "paired.hgrl_order_vs_resolver": functools.partial(paired_vs_resolver, model="HGRL (order)"),
    "paired.hgrl_hdv_vs_resolver": functools.partial(paired_vs_resolver, model="HGRL + HDV nodes"),
    "paired.wang_vs_resolver": functools.partial(paired_vs_resolver, model="Wang"),
    "card.hold_planner_vs_resolver": functools.partial(versus, claim="Planner < Resolver"),
    "card.order_planner_vs_best": functools.partial(versus, claim="Planner (order) < Resolver (best order)"),
    "rows.order_planner": order_planner,
    "card.beyond_counts": beyond_counts,
    "card.paper_not_holding": paper_not_holding,
    "card.order_planner_vs_planner": functools.partial(versus, claim="Planner (order) < Planner"),
    "card.hgrl_order_vs_resolver_holm": functools.partial(versus_holm, claim="HGRL (order) < Resolver"),
    "card.hgrl_order_vs_resolver_cells": functools.partial(versus_cells, claim="HGRL (order) < Resolver"),
    "card.hgrl_order_vs_best": functools.partial(versus, claim="HGRL (order) < Resolver (best order)"),
    "card.hgrl_order_vs_order_planner": functools.partial(slower_in, claim="HGRL (order) < Planner (order)"),
    "share.hgrl_I": functools.partial(share_span, model="HGRL", table="table3"),
    "share.hgrl_II": functools.partial(share_span, model="HGRL", table="table4"),
    "share.planner": functools.partial(share_span, model="Planner", fmt="{:.2g}"),
    "rows.share_hgrl_order": functools.partial(episode_share, controller="hgrl_order"),
    "rows.share_hgrl_planner": functools.partial(episode_share, controller="hgrl_planner"),
    "trained.hgrl_full": functools.partial(entropy_span, model="HGRL", penetrations="full"),
    "trained.hgrl_below": functools.partial(entropy_span, model="HGRL", penetrations="below"),
    "trained.hgrl_below_capped": functools.partial(capped, model="HGRL", penetrations="below"),
    "trained.hgrl_order": functools.partial(entropy_span, model="HGRL (order)"),
    "trained.hgrl_order_capped": functools.partial(capped, model="HGRL (order)"),
    "trained.hgrl_planner": functools.partial(entropy_span, model="HGRL (planner-taught)"),
    "trained.yan": functools.partial(left_uniform, model="Yan"),
    "trained.yan_ppo": functools.partial(entropy_span, model="Yan (PPO)"),
    "trained.yan_ppo_capped": functools.partial(capped, model="Yan (PPO)"),
    "table.team_within": team_within,
    "table.ablation": ablation,
    "table.ablation_span": ablation_span,
    "table.planner": planner_table,
    "table.hdv": hdv_table,
    "vs.planner_wins": functools.partial(gains, model="Planner", pct=True),
    "vs.planner_most": functools.partial(most_gain, model="Planner"),
    "vs.order_planner_full": functools.partial(gains, model="Planner (order)", penetration=1.0),
    "vs.order_planner_below": functools.partial(gains, model="Planner (order)", penetration=0.7),
    "vs.hgrl_planner": functools.partial(
        vs_value, model="HGRL (planner-taught)", table="table4", column="d900_travel_vs_resolver_s"
    ),
    "vs.hgrl_planner_planner": functools.partial(
        vs_value, model="HGRL (planner-taught)", table="table4", column="d900_travel_vs_planner_s"
    ),
    "rows.episodes": episodes,
    "rows.guarded": guarded,
    "rows.unguarded_collisions": unguarded_collisions,
    "rows.unguarded_unfinished_I": functools.partial(unguarded_max, column="n_unfinished", intersection="I"),
    "rows.unguarded_unfinished_II": functools.partial(unguarded_max, column="n_unfinished", intersection="II"),
    "rows.unguarded_backlog_I": functools.partial(unguarded_max, column="depart_delay_s", intersection="I", unit=" s"),
    "rows.unguarded_backlog_II": functools.partial(
        unguarded_max, column="depart_delay_s", intersection="II", unit=" s"
    ),
    "rows.unguarded_lockups": unguarded_lockups,
    "rows.yan_ppo_unfinished_I": functools.partial(unfinished_means, controller="yan_ppo", intersection="I"),
    "rows.yan_ppo_unfinished_II": functools.partial(unfinished_means, controller="yan_ppo", intersection="II"),
    "table.order_planner": order_planner_table,
    "network.table": network_table,
    "cap.table": cap_table,
    **{
        f"cap.{kind}:{run}": fn
        for run in ("I-p0.7-hgrl", "II-p0.7-hgrl", "I-p0.7-wang")
        for kind, fn in (
            ("greedy_after", functools.partial(cap_greedy_after, run=run)),
            ("greedy_cap", functools.partial(cap_value, run=run, column="greedy_cap")),
            ("flat_from", functools.partial(cap_value, run=run, column="greedy_flat_from")),
            ("plateau", functools.partial(cap_value, run=run, column="plateau_first_held")),
            ("tt_today", functools.partial(cap_value, run=run, column="greedy_tt_at_today_cap_s")),
            ("tt_cap", functools.partial(cap_value, run=run, column="greedy_tt_at_greedy_cap_s")),
            ("return", functools.partial(cap_window_change, run=run, column="return")),
            ("entropy", functools.partial(cap_window_change, run=run, column="losses/entropy", digits=2)),
            ("greedy_change", functools.partial(cap_window_change, run=run, column="losses/greedy_change", digits=3)),
        )
    },
    "cap.stages": functools.partial(stages, group="cap"),
    "network.evaluations": network_evaluations,
    "network.other_stages": functools.partial(
        stages_time, names=tuple(f"{GROUPS['network']}:network_{s}" for s in ("scenarios", "table", "record"))
    ),
    "network.updates_hgrl": functools.partial(network_update_span, method="hgrl"),
    "network.updates_wang": functools.partial(network_update_span, method="wang"),
    "network.updates_corridor_wang_slash": functools.partial(network_updates, run="corridor-p1.0-wang", sep=" / "),
    "network.updates_grid_wang_slash": functools.partial(network_updates, run="grid-p1.0-wang", sep=" / "),
    "network.updates_corridor_hgrl": functools.partial(network_updates, run="corridor-p1.0-hgrl"),
    "network.updates_grid_hgrl": functools.partial(network_updates, run="grid-p1.0-hgrl"),
    "network.updates_corridor_wang": functools.partial(network_updates, run="corridor-p1.0-wang"),
    "network.updates_grid_wang": functools.partial(network_updates, run="grid-p1.0-wang"),
    "network.resolver_vs_tl": functools.partial(resolver_cut, row="TL"),
    "network.resolver_vs_notl": functools.partial(resolver_cut, row="NoTL", paired=False),
    "network.resolver_drains": network_drains,
    "network.tl_unfinished": functools.partial(network_unfinished, rows=("TL", "TL (green wave)")),
    "network.notl_unfinished": functools.partial(network_unfinished, rows=("NoTL",)),
    "network.notl_collisions": functools.partial(network_collisions, controller="notl"),
    "network.hgrl_behind": functools.partial(behind, row="HGRL (trained on the network)", pct=True),
    "network.hgrl_beyond": functools.partial(beyond_interval, row="HGRL (trained on the network)"),
    "network.hgrl_start": functools.partial(curve, method="hgrl", end="first"),
    "network.hgrl_plateau": functools.partial(curve, method="hgrl", end="last"),
    "network.hgrl_entropy": network_entropy,
    "network.learned_unfinished": learned_unfinished,
    "network.zero_shot": functools.partial(
        row_versus, row="HGRL (trained on I)", other="HGRL (trained on the network)", within=("demand", 600)
    ),
    "network.wang_zero_shot_behind": functools.partial(behind, row="Wang (trained on I)"),
    "network.wang_zero_shot_beyond": functools.partial(beyond_interval, row="Wang (trained on I)"),
    "network.wang_behind": functools.partial(behind, row="Wang (trained on the network)"),
    "network.wang_beyond": functools.partial(beyond_interval, row="Wang (trained on the network)"),
    "network.wang_vs_zero_shot": functools.partial(
        row_versus, row="Wang (trained on the network)", other="Wang (trained on I)", within=("network", "corridor")
    ),
    "network.wang_greedy": network_greedy,
    "network.wang_travel_corridor": functools.partial(curve_travel, method="wang", network="corridor"),
    "network.wang_stops": network_stops,
    "network.green_wave": green_wave,
    "robust.hgrl_worst": functools.partial(robust_worst, controller="hgrl"),
    "robust.wang_worst": functools.partial(robust_worst, controller="wang"),
    "robust.hgrl_full": functools.partial(robust_levels, controller="hgrl", penetration=1.0),
    "robust.hgrl_full_ttc": functools.partial(robust_ttc, controller="hgrl", penetration=1.0),
    "robust.hgrl_below": functools.partial(robust_span, controller="hgrl", penetration=0.7),
    "robust.wang_speed": functools.partial(robust_unchanged, controller="wang", fault="speed_noise_mps"),
    "robust.wang_position": functools.partial(robust_fault, controller="wang", fault="position_noise_m"),
    "robust.wang_delay_loss": functools.partial(
        robust_worst, controller="wang", faults=("delay_steps", "loss_prob"), detail=True
    ),
    "robust.wang_ttc": functools.partial(robust_ttc, controller="wang"),
    "robust.wang_free_ttc_below": functools.partial(robust_free_ttc, controller="wang", penetration=0.7),
    "robust.hdv_guarded": robust_hdv_guarded,
    "robust.hdv_ttc": robust_hdv_ttc,
    "robust.trained": robust_trained,
    "rows.order_planner_episodes": order_planner_episodes,
    "card.hgrl_order_vs_resolver_times": functools.partial(versus_times, claim="HGRL (order) < Resolver"),
    "safety.guarded_pet": safety_guarded_pet,
    "safety.pet_I": functools.partial(safety_pet_rows, table="table3"),
    "safety.pet_II": functools.partial(safety_pet_rows, table="table4"),
    "safety.notl_ttc_II": functools.partial(safety_conflicts, model="NoTL (priority)", table="table4"),
    "safety.unguarded": safety_unguarded,
    "safety.guarded_ttc": safety_guarded_ttc,
    "safety.closest": safety_closest,
    "safety.ttc_p5": functools.partial(safety_p5, column="ttc_p5_s"),
    "safety.pet_p5": functools.partial(safety_p5, column="pet_p5_s"),
    "hdv.trained": functools.partial(trained_ends, model="HGRL + HDV nodes"),
    "hdv.hgrl_faster": functools.partial(paired_faster_at, model="HGRL", like="HGRL + HDV nodes"),
    "hdv.holds": functools.partial(episode_stat, controller="hgrl_hdv", column="hold_releases"),
    "hdv.holds_hgrl": functools.partial(episode_stat, controller="hgrl", column="hold_releases"),
    "hdv.share": functools.partial(
        episode_stat,
        controller="hgrl_hdv",
        column="resolver_diff_share",
        stat="span",
        fmt="{:.1f}",
        scale=100,
        unit=" %",
    ),
    "hdv.share_hgrl": functools.partial(
        episode_stat, controller="hgrl", column="resolver_diff_share", stat="span", fmt="{:.1f}", scale=100, unit=" %"
    ),
    "hdv.ttc_conflicts": functools.partial(
        episode_stat, controller="hgrl_hdv", column="ttc_conflicts", fmt="{:.1f}", demand=900
    ),
    "hdv.ttc_conflicts_hgrl": functools.partial(
        episode_stat, controller="hgrl", column="ttc_conflicts", fmt="{:.1f}", demand=900
    ),
    "hdv.min_ttc": functools.partial(
        episode_stat, controller="hgrl_hdv", column="min_ttc_s", stat="min", fmt="{:.2f}", demand=900
    ),
    "hdv.min_ttc_hgrl": functools.partial(
        episode_stat, controller="hgrl", column="min_ttc_s", stat="min", fmt="{:.2f}", demand=900
    ),
    "hdv.clean": functools.partial(episodes_clean, controller="hgrl_hdv"),
    "logs.hgrl_order_entropy_I": functools.partial(log_window, runs=(ORDER_RUNS["I-p1.0"],), column="losses/entropy"),
    "logs.hgrl_order_entropy_II": functools.partial(log_window, runs=(ORDER_RUNS["II-p1.0"],), column="losses/entropy"),
    "logs.hgrl_order_entropy_below": functools.partial(
        log_window, runs=(ORDER_RUNS["I-p0.7"], ORDER_RUNS["II-p0.7"]), column="losses/entropy"
    ),
    "logs.hgrl_order_kl": functools.partial(
        log_window, runs=tuple(ORDER_RUNS.values()), column="losses/approx_kl", kind="exp"
    ),
    "logs.hgrl_order_trend_I": functools.partial(log_trend, runs=(ORDER_RUNS["I-p1.0"],)),
    "logs.hgrl_order_trend_I_below": functools.partial(log_trend, runs=(ORDER_RUNS["I-p0.7"],)),
    "logs.hgrl_order_trend_II": functools.partial(log_trend, runs=(ORDER_RUNS["II-p1.0"], ORDER_RUNS["II-p0.7"])),
    "logs.hgrl_order_updates": functools.partial(log_updates, runs=tuple(ORDER_RUNS.values())),
    "card.paper_scale": paper_scale,
    "card.paper_family": paper_family,
    "card.not_comparable": not_comparable,
    "rows.best_order": best_order,
    "vs.planner_cells": planner_cells,
    "paired.hgrl_gains": functools.partial(paired_gains, model="HGRL"),
    "table.hdv_rates": functools.partial(table_rates, model="HGRL + HDV nodes"),
    "table.planner_rates_I": functools.partial(table_rates, model="Planner (order)", descending=True),
    "table.planner_rates_II": functools.partial(table_rates, model="Planner (order)", table="table4", descending=True),
    "table.hgrl_planner_rates": functools.partial(table_rates, model="HGRL (planner-taught)", table="table4"),
}


def _stage_figure(kind: str, pattern: str) -> Callable[[Data], str]:
    def figure(d: Data) -> str:
        times = [t for s, t in d.stage_seconds.items() if fnmatch.fnmatchcase(s, pattern)]
        if not times:
            raise KeyError(f"no stage of data/stage_times.tsv matches {pattern!r}")
        if kind == "range":
            return _span(times, " s", "{:.0f}")
        return {"time": clock, "seconds": lambda t: f"{t:.0f} s", "count": lambda _: str(len(times))}[kind](sum(times))

    return figure


def figure(name: str) -> Callable[[Data], str] | None:
    """The figure NAME stands for (a key of FIGURES or a stage figure), None if none."""
    kind, _, pattern = name.partition(":")
    if pattern and kind in ("time", "seconds", "count", "range"):
        return _stage_figure(kind, pattern)
    return FIGURES.get(name)


def pages(root: Path = ROOT) -> list[Path]:
    return sorted(p for pattern in PAGES for p in root.glob(pattern))


def drifts(root: Path = ROOT, data: Data | None = None) -> list[str]:
    """Every marked figure whose text differs from the data: `file:line: NAME: quoted '...', the data '...'`."""
    data, out = data or Data(root), []
    for page in pages(root):
        text = page.read_text()
        for m in MARK.finditer(text):
            line = text.count("\n", 0, m.start()) + 1
            name, fig = m["name"], figure(m["name"])
            if fig is None:
                out.append(f"{page.relative_to(root)}:{line}: unknown figure {name!r}")
                continue
            try:
                want = fig(data)
            except KeyError as err:
                out.append(f"{page.relative_to(root)}:{line}: {name}: {err}")
                continue
            if m["text"] != want:
                out.append(f"{page.relative_to(root)}:{line}: {name}: quoted {m['text']!r}, the data {want!r}")
    return out


def write(root: Path = ROOT, data: Data | None = None) -> list[Path]:
    """Rewrite every marked figure from the data; the pages that changed."""
    data, changed = data or Data(root), []
    for page in pages(root):
        text = page.read_text()

        def fill(m: re.Match, page: Path = page) -> str:
            fig = figure(m["name"])
            if fig is None:
                raise SystemExit(f"error: {page}: unknown figure {m['name']!r}")
            return f"<!-- fig {m['name']} -->{fig(data)}<!-- /fig -->"

        new = MARK.sub(fill, text)
        if new != text:
            page.write_text(new)
            changed.append(page)
    return changed


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.docs_figures` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.docs_figures", description=__doc__)
    p.add_argument("--check", action="store_true", help="change nothing; list every figure that differs from the data")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.check:
        found = drifts()
        for line in found:
            print(line)
        print(f"{len(found)} figures differ from the data")
        return 1 if found else 0
    for page in write():
        print(f"wrote {page.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
