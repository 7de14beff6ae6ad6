"""The reproduction scorecard: the paper's tables as data, and verdicts that follow the rows."""

from __future__ import annotations

import math
import shutil
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from hgrl import scorecard
from hgrl.config import ConfigError
from hgrl.methods import CONTROLLERS, LEARNED
from hgrl.metrics import TABLE_METRICS
from hgrl.scorecard import paired_iqm_replicates
from hgrl.stats import iqm_interval

PAPER = Path(__file__).resolve().parent.parent / "data" / "paper"


def test_the_papers_tables_load_and_name_only_our_models_and_metrics():
    paper = scorecard.read_paper(PAPER)
    assert set(paper["controller"]) <= set(CONTROLLERS) and set(paper["metric"]) <= set(TABLE_METRICS)
    assert paper.groupby("source").size().to_dict() == {"table3": 135, "table4": 45, "table6": 18}
    hgrl = paper[(paper.source == "table3") & (paper.controller == "hgrl") & (paper.penetration == 1.0)]
    assert hgrl.set_index(["metric", "demand_vph"])["value"][("travel_time_s", 900.0)] == 61.82
    claims = scorecard.claims(paper)
    by_source = pd.Series([c.source for c in claims]).value_counts().to_dict()
    # Table 3: 9 (metric, demand) cells x (5 rates with Wang + 4 models at 1.0); Table 4: 3 x 9;
    # Table 6: 3 metrics x 5 adjacent pairs; beyond: the resolver at every HGRL cell, all-way NoTL at 1.0
    assert by_source == {"table3": 81, "table4": 27, "table6": 15, "beyond": 72 + 12}
    travel = [c for c in claims if c.source == "table6" and c.metric == "travel_time_s"]
    assert [(c.model, c.reference) for c in travel] == [
        ("hgrl", "grl_sat"),
        ("grl_sat", "gnn"),
        ("gnn", "grl"),
        ("grl", "grl_a"),
        ("grl_a", "drl"),
    ]  # the paper's ranking 61.82 < 62.38 < 65.19 < 67.57 < 67.92 < 69.26
    wang = next(c for c in claims if c.source == "table3" and c.metric == "waiting_time_s" and c.penetration == 0.5)
    assert (wang.reference, wang.direction) == ("wang", -1)  # the paper prints HGRL above Wang there (5.24 vs 3.92)


def _copy(tmp_path: Path) -> Path:
    out = tmp_path / "paper"
    shutil.copytree(PAPER, out)
    return out


@pytest.mark.parametrize(
    ("file", "old", "new", "message"),
    [
        ("table4.csv", "1.0,Yan,", "1.0,Yang,", r"table4.csv: model 'Yang' is not one of the paper's"),
        ("table3.csv", "fuel_600", "speed_600", r"table3.csv column 'speed_600': metric 'speed' is not one of"),
        ("table6.csv", "GRL_SAT", "GRL_X", r"table6.csv column: model 'GRL_X'"),
        ("table4.csv", "44.42", "n/a", r"table4.csv: column 'tt' has a value that is missing or not a number"),
    ],
)
def test_a_name_the_mapping_does_not_know_fails_naming_it_and_its_file(tmp_path, file, old, new, message):
    paper = _copy(tmp_path)
    path = paper / file
    assert old in path.read_text()
    path.write_text(path.read_text().replace(old, new, 1))
    with pytest.raises(ConfigError, match=message):
        scorecard.read_paper(paper)


def test_a_missing_table_is_named(tmp_path):
    paper = _copy(tmp_path)
    (paper / "table6.csv").unlink()
    with pytest.raises(ConfigError, match="table6.csv is missing"):
        scorecard.read_paper(paper)


BASE = {"hgrl": 30.0, "tl": 60.0, "notl": 50.0, "notl_allway": 45.0, "yan": 40.0, "wang": 35.0, "resolver": 32.0}


def _rows(base: dict[str, float]) -> pd.DataFrame:
    """Intersection II, 900 veh/h, p 1.0: two training runs per learned row, three evaluation seeds;
    each value its base plus a per-seed and a per-run offset (travel, waiting, fuel alike)."""
    out = []
    for controller, b in base.items():
        for run in (0, 1) if controller in LEARNED else (None,):
            for seed in (100, 101, 102):
                t = b + 2.0 * (seed - 100) + 1.0 * (run or 0)
                rec = {"controller": controller, "intersection": "II", "demand_vph": 900.0, "penetration": 1.0}
                rec |= {"train_seed": run, "seed": seed, "n_unfinished": 3 * int(controller == "yan")}
                out.append(rec | {"travel_time_s": t, "waiting_time_s": t / 3, "fuel_ml": t / 2})
    return pd.DataFrame(out)


def _line(card: pd.DataFrame, reference: str, metric: str = "travel_time_s") -> pd.Series:
    sel = card[(card.source == "table4") & (card.reference == reference) & (card.metric == metric)]
    assert len(sel) == 1
    return sel.iloc[0]


def test_the_verdict_follows_the_papers_figure_and_our_rows(tmp_path):
    paper = scorecard.read_paper(PAPER)
    card, missing = scorecard.scorecard(paper, _rows(BASE))
    assert missing == 123 - 12  # only Table 4 at p 1.0 has cells here (4 models x 3 metrics)
    tl = _line(card, "tl")
    assert (tl["claim"], tl["verdict"]) == ("HGRL < TL", "holds")
    assert tl["paper_gain_pct"] == pytest.approx(100 * (107.27 - 44.42) / 107.27)
    # ours: TL 60 + 2 per seed (IQM of 60, 62, 64 = 62); HGRL the IQM over 2 runs x 3 seeds
    assert tl["ours_reference"] == pytest.approx(62.0) and tl["ours_model"] == pytest.approx(32.5)
    assert tl["gain_pct"] == pytest.approx(100 * (62.0 - 32.5) / 62.0)
    assert tl["gain_pct_lo"] <= tl["gain_pct"] <= tl["gain_pct_hi"] and tl["gain_pct_lo"] > 0
    yan = _line(card, "yan")
    assert (yan["note"], yan["verdict"]) == ("Yan: 3 trips unfinished", "not comparable")
    # one row of the paper's Table 4 changed: its TL now below its HGRL, so our ordering contradicts it
    flipped = _copy(tmp_path)
    text = (flipped / "table4.csv").read_text()
    (flipped / "table4.csv").write_text(text.replace("1.0,TL,107.27", "1.0,TL,40.00"))
    card2, _ = scorecard.scorecard(scorecard.read_paper(flipped), _rows(BASE))
    tl2 = _line(card2, "tl")
    assert (tl2["claim"], tl2["verdict"]) == ("HGRL > TL", "does not hold")
    assert _line(card2, "tl", "fuel_ml")["verdict"] == "holds"  # the other columns of the row unchanged
    # our TL row moved onto HGRL's: the intervals overlap, the claim is undecided
    card3, _ = scorecard.scorecard(paper, _rows(BASE | {"tl": 30.5}))
    tl3 = _line(card3, "tl")
    assert tl3["verdict"] == "undecided" and tl3["difference_lo"] < 0 < tl3["difference_hi"]
    assert tl3["ours_model_lo"] < tl3["ours_reference"] < tl3["ours_model_hi"]
    # and below it on every run and seed: the claim does not hold
    assert _line(scorecard.scorecard(paper, _rows(BASE | {"tl": 20.0}))[0], "tl")["verdict"] == "does not hold"


def test_lines_beyond_the_paper_claim_hgrl_below_the_resolver_and_the_all_way_stop():
    card, _ = scorecard.scorecard(scorecard.read_paper(PAPER), _rows(BASE))
    beyond = card[card.source == "beyond"]
    assert sorted(set(beyond["claim"])) == ["HGRL < NoTL (all-way stop)", "HGRL < Resolver"]
    assert len(beyond) == 6 and beyond["paper_model"].isna().all()
    # HGRL 30 (+1 for run 1) against the resolver's 32, seed by seed: holds
    assert (beyond["verdict"] == "holds").all()


def test_verdict_on_the_interval_of_the_difference():
    assert scorecard.verdict(1.0, 3.0, 1) == "holds" and scorecard.verdict(1.0, 3.0, -1) == "does not hold"
    assert scorecard.verdict(-3.0, -1.0, -1) == "holds" and scorecard.verdict(-1.0, 2.0, 1) == "undecided"
    assert scorecard.verdict(0.0, 0.0, 1) == "does not hold"  # equal on every run and seed: no ordering
    assert scorecard.verdict(float("nan"), float("nan"), 1) == "undecided"


def test_two_rules_are_compared_seed_by_seed():
    rng = np.random.default_rng(1)
    b = rng.normal(50.0, 10.0, size=(1, 5))  # a wide spread over the seeds
    boot = paired_iqm_replicates(b + 5.0, b)
    assert np.ptp(boot[:, 0]) > 5.0  # each side alone spreads over the resampled seeds
    assert boot[:, 0] - boot[:, 1] == pytest.approx(np.full(len(boot), 5.0))  # the same draw for both
    learned = np.vstack([b[0], b[0] + 2.0])  # two runs against the rule: the rule stays as it is
    boot = paired_iqm_replicates(learned, b)
    assert np.ptp(boot[:, 1]) == 0.0
    # the learned side is resampled over its runs as the tables' interval is (the same draw)
    assert tuple(np.percentile(boot[:, 0], [2.5, 97.5])) == pytest.approx(iqm_interval(learned)[1:])
    with pytest.raises(ValueError, match="same tasks"):
        paired_iqm_replicates(b, b[:, :3])


def test_a_learned_row_equal_to_the_rule_episode_by_episode_gains_nothing():
    """A rule has one episode per seed, a learned row one per run and seed: compared with the rule's
    episode standing for every run, a row equal to it episode by episode gains exactly 0 (the IQM
    of the rule's three episodes alone is their mean, here 37, against 35.5 for the same values
    twice over)."""
    rows = _rows(BASE)
    skewed = {100: 30.0, 101: 31.0, 102: 50.0}
    for controller in ("resolver", "hgrl"):
        sel = rows.controller == controller
        rows.loc[sel, "travel_time_s"] = rows.loc[sel, "seed"].map(skewed)
    card = scorecard.scorecard(scorecard.read_paper(PAPER), rows)[0]
    line = card[(card.claim == "HGRL < Resolver") & (card.metric == "travel_time_s")].iloc[0]
    assert (line["gain_pct"], line["difference_lo"], line["difference_hi"]) == (0.0, 0.0, 0.0)
    assert line["verdict"] == "does not hold"  # equal on every run and seed: no ordering
    assert line["ours_reference"] == pytest.approx(37.0)  # the table's IQM of the rule's three episodes
    rule = np.array([[30.0, 31.0, 50.0]])
    assert scorecard.paired_iqms(np.vstack([rule, rule]), rule) == (35.5, 35.5)
    assert np.all(paired_iqm_replicates(np.vstack([rule, rule]), rule) == 35.5)


def test_lines_beyond_the_paper_on_the_planner_at_the_cells_it_has():
    rows = _rows(BASE | {"planner": 33.0})
    # the planner and the resolver also at II, p 0.7 (no HGRL rows there), and the planner at
    # 600 veh/h on II (not a cell of Table 4)
    other = rows[rows.controller.isin(["planner", "resolver"])].assign(penetration=0.7)
    off_table = rows[rows.controller == "planner"].assign(demand_vph=600.0)
    card = scorecard.group_scorecard(pd.concat([rows, other, off_table]))  # the order study's lines
    default, missing = scorecard.scorecard(scorecard.read_paper(PAPER), pd.concat([rows, other, off_table]))
    assert missing == 123 - 12 and not (default.model == "planner").any()  # none in the default scorecard
    planner = card[(card.source == "beyond") & ((card.model == "planner") | (card.reference == "planner"))]
    cells = list(zip(planner["penetration"], planner["claim"], planner["metric"], strict=True))
    assert cells == [
        (0.7, "Planner < Resolver", "travel_time_s"),
        (0.7, "Planner < Resolver", "waiting_time_s"),
        (0.7, "Planner < Resolver", "fuel_ml"),
        (1.0, "Planner < Resolver", "travel_time_s"),
        (1.0, "Planner < Resolver", "waiting_time_s"),
        (1.0, "Planner < Resolver", "fuel_ml"),
        (1.0, "HGRL < Planner", "travel_time_s"),  # only where both rows exist
        (1.0, "HGRL < Planner", "waiting_time_s"),
        (1.0, "HGRL < Planner", "fuel_ml"),
    ]
    assert (planner["demand_vph"] == 900.0).all() and planner["paper_model"].isna().all()
    # the planner 33 + 2 per seed against the resolver's 32 + 2: above it on every seed
    assert set(planner.loc[planner.claim == "Planner < Resolver", "verdict"]) == {"does not hold"}
    # HGRL 30 (+1 for run 1) against the planner's 33, seed by seed
    assert set(planner.loc[planner.claim == "HGRL < Planner", "verdict"]) == {"holds"}
    travel = planner[(planner.claim == "HGRL < Planner") & (planner.metric == "travel_time_s")].iloc[0]
    assert travel["ours_reference"] == pytest.approx(35.0)  # IQM of 33, 35, 37
    md = scorecard.to_markdown(card, 0, "", group=True)
    assert md.startswith("# The order study's scorecard lines") and "The paper's claims" not in md
    assert "| II | 0.7 | 900 | travel time | Planner < Resolver | – |" in md


def test_lines_beyond_the_paper_on_hgrl_taught_by_the_planner():
    """HGRL taught by the planner against the resolver alone and the planner, where its rows are."""
    rows = _rows(BASE | {"planner": 33.0, "hgrl_planner": 31.0})
    card = scorecard.group_scorecard(rows)
    taught = card[(card.source == "beyond") & (card.model == "hgrl_planner")]
    assert list(zip(taught["claim"], taught["metric"], strict=True)) == [
        (claim, m)
        for claim in ("HGRL (planner-taught) < Resolver", "HGRL (planner-taught) < Planner")
        for m in ("travel_time_s", "waiting_time_s", "fuel_ml")
    ]
    # 31 (+1 for run 1) against the resolver's 32 and the planner's 33, seed by seed
    travel = taught.set_index(["reference", "metric"]).loc[("planner", "travel_time_s")]
    assert travel["ours_model"] == pytest.approx(33.5) and travel["verdict"] == "holds"
    assert set(taught.loc[taught.reference == "resolver", "verdict"]) == {"undecided"}  # 31 or 32 vs 32
    # without its rows, no line (and none counted as missing: the lines are beyond the paper)
    card = scorecard.group_scorecard(_rows(BASE | {"planner": 33.0}))
    assert not (card.model == "hgrl_planner").any() and (card.model == "planner").any()


def test_a_row_that_does_not_finish_its_trips_gives_no_verdict_whatever_its_travel_time():
    """Yan leaves 3 trips unfinished per episode: against it no claim holds or fails, neither with
    its travel time far above HGRL's nor below it; a row with an episode at the drain limit or
    locked up likewise (named in the note), and the other rows' verdicts stand."""
    paper = scorecard.read_paper(PAPER)
    for yan in (100.0, 10.0):
        card, _ = scorecard.scorecard(paper, _rows(BASE | {"yan": yan}))
        line = _line(card, "yan")
        assert line["verdict"] == line["verdict_holm"] == "not comparable"
        assert line["note"] == "Yan: 3 trips unfinished" and np.isnan(line["p_holm"])
    rows = _rows(BASE).assign(drain_limit_hit=0, locked_up=0)
    rows.loc[(rows.controller == "wang") & (rows.seed == 101), "drain_limit_hit"] = 1
    rows.loc[(rows.controller == "tl") & (rows.seed == 100), "locked_up"] = 1
    card, _ = scorecard.scorecard(paper, rows)
    assert _line(card, "wang")["verdict"] == "not comparable"
    assert _line(card, "wang")["note"] == "Wang: hit the drain limit in 2 of 6 episodes"
    assert _line(card, "tl")["note"] == "TL: locked up in 1 of 3 episodes"
    assert _line(card, "notl")["verdict"] == "holds"  # 30 against 50 on every seed
    assert "not comparable" in scorecard.to_markdown(card, 0, "")
    # and from the other side: HGRL's own rows leave trips unfinished, so no line of it decides
    rows = _rows(BASE)
    rows.loc[(rows.controller == "hgrl") & (rows.seed == 102), "n_unfinished"] = 4
    card, _ = scorecard.scorecard(paper, rows)
    for ref in ("tl", "notl", "wang"):
        line = _line(card, ref)
        assert (line["verdict"], line["verdict_holm"]) == ("not comparable", "not comparable"), ref
        assert line["note"].startswith("HGRL: ") and "unfinished" in line["note"], line["note"]


def test_holms_adjusted_p_values():
    p = np.array([0.01, 0.04, 0.03, 0.5])
    # sorted 0.01, 0.03, 0.04, 0.5 times 4, 3, 2, 1 = 0.04, 0.09, 0.08, 0.5; made monotone
    assert scorecard.holm(p) == pytest.approx([0.04, 0.09, 0.09, 0.5])
    assert (scorecard.holm(p) >= p).all() and scorecard.holm(np.array([0.9, 0.6])).tolist() == [1.0, 1.0]
    assert scorecard.two_sided_p(np.array([1.0, 2.0, 3.0]), 1.0, 3.0) == pytest.approx(0.5)  # 2 x 1/4
    assert scorecard.two_sided_p(np.zeros(5), 0.0, 0.0) == 0.0  # equal rows: no sampling in it


def _holm_by_hand(p: list[float]) -> list[float]:
    """Holm's step-down adjusted p-values as Holm (1979) defines them: the i-th smallest of m,
    p_(i), becomes max over j <= i of min(1, (m - j + 1) p_(j))."""
    m = len(p)
    ranked = sorted(range(m), key=lambda i: p[i])
    out = [0.0] * m
    for i, at in enumerate(ranked):
        out[at] = max(min(1.0, (m - j) * p[ranked[j]]) for j in range(i + 1))
    return out


def test_holm_adjusts_a_family_and_undecides_exactly_above_the_family_alpha():
    """p 0.01, 0.04, 0.03, 0.005, each line decided: sorted 0.005, 0.01, 0.03, 0.04 times 4, 3, 2,
    1 = 0.02, 0.03, 0.06, 0.04, made monotone 0.02, 0.03, 0.06, 0.06 (the last 0.04 raised to the
    0.06 before it: a step-down stops at the first rejection it cannot make). So the lines at 0.04
    and 0.03 become undecided, those at 0.01 and 0.005 keep their verdict; an adjusted p of exactly
    0.05 keeps it, an undecided line stays undecided whatever its p."""
    p = [0.01, 0.04, 0.03, 0.005]
    assert _holm_by_hand(p) == pytest.approx([0.03, 0.06, 0.06, 0.02])
    card = pd.DataFrame({"source": ["table3"] * 4, "p_value": p, "verdict": ["holds", "does not hold"] * 2})
    card = scorecard.with_holm(card)
    assert card.p_holm.tolist() == pytest.approx([0.03, 0.06, 0.06, 0.02])
    assert card.verdict_holm.tolist() == ["holds", "undecided", "undecided", "does not hold"]
    ranked = card.p_holm[np.argsort(p)].to_numpy()
    assert (np.diff(ranked) >= 0).all()  # monotone in the raw p-values
    # the edge: 2 x 0.025 = 0.05 exactly (at most FAMILY_ALPHA) keeps the verdict, 2 x 0.0251 does not
    for p_edge, kept in ((0.025, "holds"), (0.0251, "undecided")):
        edge = pd.DataFrame({"source": ["beyond"] * 2, "p_value": [p_edge, 0.5], "verdict": ["holds", "undecided"]})
        edge = scorecard.with_holm(edge)
        assert edge.p_holm.tolist() == pytest.approx([2 * p_edge, 0.5])
        assert edge.verdict_holm.tolist() == [kept, "undecided"]


def test_holm_corrects_each_family_apart():
    """A family of nine comparable claims, six decided at 95 % of which three only just (p 0.02-0.04):
    after Holm's correction those three are undecided, the clear ones keep their verdict, the
    "not comparable" line is in no family, and the beyond-the-paper lines are corrected apart;
    on the card of our rows, each family's adjusted p-values are Holm's by hand (the lines not
    comparable in none) and a decided verdict is kept exactly where its adjusted p-value is at most
    0.05 (there, every one: two runs and three seeds give no p-value near it)."""
    p = [0.001, 0.002, 0.003, 0.02, 0.03, 0.04, 0.3, 0.6, 0.9, math.nan, 0.001, 0.04]
    verdicts = ["holds", "does not hold", "holds", "holds", "holds", "does not hold"] + ["undecided"] * 3
    verdicts += ["not comparable", "holds", "holds"]
    card = pd.DataFrame({"source": ["table3"] * 10 + ["beyond"] * 2, "p_value": p, "verdict": verdicts})
    card = scorecard.with_holm(card)
    paper_lines = card[card.source != "beyond"]
    before, after = scorecard.counts(paper_lines), scorecard.counts(paper_lines, "verdict_holm")
    assert before == {"holds": 4, "does not hold": 2, "undecided": 3, "not comparable": 1}
    assert after == {"holds": 2, "does not hold": 1, "undecided": 6, "not comparable": 1}
    assert paper_lines.verdict_holm.tolist()[:6] == ["holds", "does not hold", "holds"] + ["undecided"] * 3
    assert card.p_holm[:9].tolist() == pytest.approx(_holm_by_hand(p[:9]))
    assert np.isnan(card.p_holm[9]) and card.p_holm[4] == pytest.approx(0.03 * 5)  # 5th smallest of 9
    # the beyond family has two lines: 0.001 x 2 and 0.04 x 1 (its own m, not the paper's 9)
    assert card.p_holm[10:].tolist() == pytest.approx([0.002, 0.04])
    assert card.verdict_holm[10:].tolist() == ["holds", "holds"]
    # and on the card of our rows
    real, _ = scorecard.scorecard(scorecard.read_paper(PAPER), _rows(BASE | {"tl": 32.6, "notl": 32.8}))
    for beyond in (False, True):
        family = real[(real.source == "beyond") == beyond]
        tested = family[(family.verdict != "not comparable") & family.p_value.notna()]
        assert len(tested) > 1 and family.drop(tested.index).p_holm.isna().all()
        assert tested.p_holm.tolist() == pytest.approx(_holm_by_hand(tested.p_value.tolist()))
        for _, line in family.iterrows():
            decided = line.verdict in scorecard.DECIDED
            keeps = not decided or line.p_holm <= scorecard.FAMILY_ALPHA
            assert line.verdict_holm == (line.verdict if keeps else "undecided")
