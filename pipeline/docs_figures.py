"""The figures the README and docs quote from the committed results, written from the data:
`python -m pipeline.docs_figures` rewrites every marked figure of README.md and docs/*.md from
data/ (the scorecard, the tables, the per-episode rows, data/stage_times.tsv); `--check` changes
nothing and lists every figure whose text differs from the data (exit 1), naming its file, line
and both texts. tests/test_docs_figures.py runs the check, so a quoted figure cannot drift.

A figure is marked in the Markdown as `<!-- fig NAME -->text<!-- /fig -->` (the comments do not
render); the text may span lines (a table). NAME is a key of FIGURES, or a stage figure over the
stages whose name matches a glob, by their latest lines of data/stage_times.tsv: `time:GLOB`
(their summed time, `1 h 54 min`), `seconds:GLOB` (`6883 s`), `count:GLOB` (`23`); a stage of a
group is named `pipeline/<group>/dvc.yaml:<stage>`. After a re-run of the study,
run this module and commit the pages with the results."""

from __future__ import annotations

import argparse
import fnmatch
import functools
import re
import sys
from collections.abc import Callable
from pathlib import Path

import pandas as pd

from hgrl.stats import iqm

ROOT = Path(__file__).resolve().parent.parent
PAGES = ("README.md", "docs/*.md")
MARK = re.compile(r"<!-- fig (?P<name>\S+) -->(?P<text>.*?)<!-- /fig -->", re.DOTALL)
GROUPS = {"robustness": "pipeline/robustness-study/dvc.yaml", "network": "pipeline/network-study/dvc.yaml"}
SEEDS = ["seed"]


class Data:
    """The committed results under `root`, each file read once."""

    def __init__(self, root: Path = ROOT):
        self.root = root

    @functools.cached_property
    def card(self) -> pd.DataFrame:
        return pd.read_csv(self.root / "data/results/scorecard.csv")

    @functools.cached_property
    def stage_seconds(self) -> dict[str, float]:
        """Each stage's seconds in its latest line of data/stage_times.tsv."""
        times = pd.read_csv(self.root / "data/stage_times.tsv", sep="\t")
        return {s: float(t) for s, t in zip(times["stage"], times["seconds"], strict=True)}

    def table(self, name: str) -> pd.DataFrame:
        return pd.read_csv(self.root / f"data/results/tables/{name}.csv")

    def rows(self, cell: str) -> pd.DataFrame:
        return pd.read_csv(self.root / f"data/eval/{cell}.csv")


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


def stage_time(d: Data, stage: str) -> str:
    return clock(d.stage_seconds[stage])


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


def _span(values: list[float], unit: str = " s") -> str:
    lo, hi = f"{min(values):.1f}", f"{max(values):.1f}"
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
    for path in sorted((d.root / "data/eval").glob("*-order_planner.csv")):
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


def headline_row(d: Data, model: str, table: str = "table3", penetration: float = 0.7) -> str:
    """A row's travel time at I p 0.7 / II p 0.7 as docs/results.md's headline table prints it."""
    t = d.table(table)
    r = t[(t["model"] == model) & (t["penetration"] == penetration)].iloc[0]
    return " | ".join(f"{r[c]:.1f}" for c in t.columns if c.endswith("_travel_time_s"))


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


FIGURES: dict[str, Callable[[Data], str]] = {
    "table.headline": headline_table,
    "study.stages": stages,
    "study.trainings": trainings,
    "study.tables_time": functools.partial(stage_time, stage="tables"),
    "robustness.stages": functools.partial(stages, group="robustness"),
    "network.stages": functools.partial(stages, group="network"),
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
}


def _stage_figure(kind: str, pattern: str) -> Callable[[Data], str]:
    def figure(d: Data) -> str:
        times = [t for s, t in d.stage_seconds.items() if fnmatch.fnmatchcase(s, pattern)]
        if not times:
            raise KeyError(f"no stage of data/stage_times.tsv matches {pattern!r}")
        return {"time": clock, "seconds": lambda t: f"{t:.0f} s", "count": lambda _: str(len(times))}[kind](sum(times))

    return figure


def figure(name: str) -> Callable[[Data], str] | None:
    """The figure NAME stands for (a key of FIGURES or a stage figure), None if none."""
    kind, _, pattern = name.partition(":")
    if pattern and kind in ("time", "seconds", "count"):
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
