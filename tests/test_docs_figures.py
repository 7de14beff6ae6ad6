"""The figures the README and docs quote are the data's: every marked figure
(`<!-- fig NAME -->text<!-- /fig -->`, pipeline/docs_figures.py) equals what its function computes
from the committed results, and the drifts found in the docs before these marks fail when planted
back. The README's first screen holds what a newcomer needs. No SUMO, no training."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from pipeline import docs_figures
from pipeline.docs_figures import MARK, Data, clock, drifts, figure, write

ROOT = Path(__file__).resolve().parent.parent
DATA = Data(ROOT)


def test_every_marked_figure_is_the_datas():
    assert drifts(ROOT, DATA) == []


def test_every_page_marks_figures_and_the_readme_marks_its_results():
    names = {m["name"] for p in docs_figures.pages(ROOT) for m in MARK.finditer(p.read_text())}
    readme = {m["name"] for m in MARK.finditer((ROOT / "README.md").read_text())}
    assert {"study.stages", "card.paper_counts", "card.tl_notl", "card.findings", "paired.hgrl_vs_resolver"} <= readme
    assert {"table.headline", "card.wang_I", "paired.hgrl_order_vs_resolver", "time:tables"} <= names
    assert all(figure(n) is not None for n in names)


def pages_copy(tmp_path: Path) -> Path:
    for page in docs_figures.pages(ROOT):
        dest = tmp_path / page.relative_to(ROOT)
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(page, dest)
    return tmp_path


def plant(root: Path, name: str, text: str) -> set[str]:
    """Replace the text of every mark of NAME in the copied pages; the pages it was planted in."""
    planted = set()
    for page in docs_figures.pages(root):
        old = page.read_text()
        new = re.sub(
            rf"<!-- fig {re.escape(name)} -->.*?<!-- /fig -->",
            f"<!-- fig {name} -->{text}<!-- /fig -->",
            old,
            flags=re.S,
        )
        if new != old:
            page.write_text(new)
            planted.add(str(page.relative_to(root)))
    assert planted, f"no page marks {name}"
    return planted


# The drifts found in the docs (issue 52), each as the text the docs had: it must fail now.
OLD_TEXTS = [
    ("card.tl_notl", "23 of 24"),  # the count before the study's re-run under the plateau test: 24 of 24 now
    ("paired.hgrl_vs_resolver", "faster in 4 of 24 cells (by 0.9-1.4 s), slower in 12"),  # the scorecard's 12
    ("card.hgrl_vs_resolver", "holds in 4 of 24 cells, does not in 10"),  # the paired difference's 10
    ("paired.hgrl_order_vs_resolver", "faster in 0 of 8 cells, slower in 0"),  # "its difference is 0 in every cell"
    (
        "card.wang_I",
        "holds at p 0.5 / 600, p 0.6 / 600, p 0.7 / 600, p 0.8 / 600, p 0.9 / 600 of 15 cells",
    ),  # "gone at 900, 1200"
    ("study.stages", "92 stages, 5 h 0 min"),  # rounded up
    ("time:tables", "57 s"),  # an earlier run's line
    ("network.stages", "23 stages, 1 h 55 min"),
    ("time:pipeline/network-study/dvc.yaml:network_train@*", "33 min"),  # HGRL's network trainings, rounded up
    ("range:pipeline/network-study/dvc.yaml:network_[rzhw]*@grid-*", "5-6 min"),  # the grid's evaluations
    ("range:pipeline/robustness-study/dvc.yaml:robustness_evaluate@*", "149-242 s"),  # the fault-free stage's 149 s
    ("vs.order_planner_full", "1.0-4.2 s"),  # the order planner's gains at p 1.0
    ("time:pipeline/yan-study/dvc.yaml:train_yan_ppo@I", "18 min"),  # rounded up
]


@pytest.mark.parametrize(("name", "old"), OLD_TEXTS, ids=[n for n, _ in OLD_TEXTS])
def test_a_figure_the_docs_once_had_wrong_fails(tmp_path, name, old):
    root = pages_copy(tmp_path)
    planted = plant(root, name, old)
    found = drifts(root, DATA)
    assert {f.split(":")[0] for f in found} == planted
    assert all(f": {name}: quoted {old!r}, the data " in f for f in found)


def test_the_headline_row_of_hgrl_order_is_the_tables(tmp_path):
    table = figure("table.headline")(DATA)
    (row,) = [r for r in table.splitlines() if r.startswith("| HGRL (order) |")]
    assert row.startswith("| HGRL (order) | 23.5 [23.4, 23.6] | 30.9 [30.7, 31.2] | 51.3 [50.4, 52.2] |  | 62.0")
    root = pages_copy(tmp_path)
    plant(root, "table.headline", table.replace(row, "| HGRL (order) | 22.8 | 30.6 | 50.8 | | 62.3 | 30.0 | |"))
    assert len(drifts(root, DATA)) == 1


def test_the_wang_lead_and_the_tl_notl_exception_name_their_cells():
    lead = figure("card.wang_I")(DATA)
    assert "p 0.5 / 900" in lead and "p 0.9 / 900" in lead  # cells where the line holds ...
    assert "p 0.7 / 900" not in lead and "/ 1200" not in lead  # ... and none where it does not
    assert figure("card.tl_notl_others")(DATA) == "none"  # every claim against TL and NoTL holds


def test_write_fills_every_mark_and_an_unknown_name_is_named(tmp_path):
    root = pages_copy(tmp_path)
    plant(root, "card.tl_notl", "…")
    assert [p.name for p in write(root, DATA)] == ["README.md", "results.md"]
    assert drifts(root, DATA) == []
    (root / "docs" / "new.md").write_text(
        "x <!-- fig no.such -->1<!-- /fig --> and <!-- fig time:no_stage@* -->1<!-- /fig -->\n"
    )
    assert drifts(root, DATA) == [
        "docs/new.md:1: unknown figure 'no.such'",
        "docs/new.md:1: time:no_stage@*: \"no stage of data/stage_times.tsv matches 'no_stage@*'\"",
    ]


def test_a_stage_figure_sums_the_latest_line_of_each_matching_stage(tmp_path):
    (tmp_path / "data").mkdir()
    (tmp_path / "data/stage_times.tsv").write_text(
        "stage\tstart_utc\tend_utc\tseconds\thost\n"
        "train_a@1\t-\t-\t100\th\ntrain_a@2\t-\t-\t3000\th\ntrain_a@1\t-\t-\t700\th\nevaluate_a\t-\t-\t30\th\n"
        "pipeline/network-study/dvc.yaml:network_x\t-\t-\t50\th\n"
    )
    d = Data(tmp_path)
    assert figure("seconds:train_a@*")(d) == "3700 s" and figure("count:train_a@*")(d) == "2"
    assert figure("time:train_*")(d) == "1 h 1 min"
    assert figure("study.stages")(d) == "3 stages, 1 h 2 min"  # the group's stage is not the study's
    assert figure("network.stages")(d) == "1 stages, 50 s"
    assert [clock(s) for s in (59, 119, 120, 3599, 3600, 31_359)] == [
        "59 s",
        "119 s",
        "2 min",
        "59 min",
        "1 h 0 min",
        "8 h 42 min",
    ]


def _paragraphs(text: str) -> list[tuple[str, str]]:
    """(paragraph, the block after it) of a page's prose, code fences removed."""
    blocks = [b.strip() for b in re.split(r"\n\s*\n", re.sub(r"```.*?```", "```", text, flags=re.S))]
    return list(zip(blocks, [*blocks[1:], ""], strict=True))


def test_no_prose_paragraph_stops_mid_sentence():
    """A paragraph ends as a sentence does, or leads into the list or code below it."""
    cut = []
    for page in docs_figures.pages(ROOT):
        for para, after in _paragraphs(page.read_text()):
            if not para or para[0] in "#|!<-*`" or re.match(r"\d+\.", para) or re.match(r"(\d+\.|- |\* |```)", after):
                continue
            if not re.search(r"[.:;!?)\]`*>]$", para.splitlines()[-1].rstrip()):
                cut.append(f"{page.relative_to(ROOT)}: ...{para[-60:]!r}")
    assert cut == []


def test_the_readme_is_one_screen_to_start_and_120_lines_in_all():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 120
    first = " ".join(lines[:40])
    assert "*Cooperative decision-making in mixed traffic via conflict-aware Heterogeneous Graph Reinforcement" in first
    for command in ("uv sync --frozen", "uv run dvc repro", "uv run pytest"):
        assert command in first, command
    assert "here: 2 cores" in first  # the machine the times are for
    found = lines.index("## What we found")
    end = next(i for i in range(found + 1, len(lines)) if lines[i].startswith("## "))
    assert sum(1 for line in lines[found + 1 : end] if line.strip()) <= 12
    assert "docs/results.md" in " ".join(lines[found:end])
