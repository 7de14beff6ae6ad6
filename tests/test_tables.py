"""The table builder on fixed per-episode input."""

from __future__ import annotations

import warnings

import numpy as np
import pandas as pd
import pytest

from hgrl import tables
from hgrl.config import ConfigError
from hgrl.methods import LEARNED
from hgrl.metrics import SAFETY_METRICS
from hgrl.stats import iqm_interval

PENETRATIONS = (0.5, 1.0)


@pytest.fixture
def rows() -> pd.DataFrame:
    """Three evaluation seeds per cell, two training runs per learned cell; values depend on
    controller, demand, rate, run and seed in a fixed way."""
    rng = np.random.default_rng(0)
    out = []
    base = {
        "resolver": 35.0,
        "tl": 70.0,
        "notl": 60.0,
        "notl_allway": 55.0,
        "yan": 50.0,
        "wang": 40.0,
        "hgrl": 30.0,
        "drl": 45.0,
        "gnn": 42.0,
        "grl": 38.0,
        "grl_a": 35.0,
        "grl_sat": 33.0,
    }
    for intersection, demands in (("I", (600.0, 900.0, 1200.0)), ("II", (900.0,))):
        for controller, b in base.items():
            rates = PENETRATIONS if controller in ("resolver", "wang", "hgrl") else (1.0,)
            for p in rates:
                for d in demands:
                    for run in (0, 1) if controller in LEARNED else (None,):
                        for seed in (100, 101, 102):
                            t = b + d / 100.0 - 10.0 * p + 3.0 * (run or 0) + rng.normal(0, 2)
                            out.append(
                                {
                                    "train_seed": run,
                                    "controller": controller,
                                    "intersection": intersection,
                                    "demand_vph": d,
                                    "penetration": p,
                                    "seed": seed,
                                    "travel_time_s": round(t, 3),
                                    "waiting_time_s": round(t / 2, 3),
                                    "fuel_ml": round(t * 0.8, 3),
                                    "depart_delay_s": round(d / 300.0 + seed - 100, 3),
                                    "n_unfinished": (seed - 100) * int(controller == "yan"),
                                    "deadlock_s": 10.0 * (seed - 100) * int(controller == "yan"),
                                    "drain_limit_hit": int(controller == "yan" and seed == 102),
                                    "resolver_diff_share": 0.0
                                    if controller == "resolver"
                                    else 0.1 + 0.01 * (seed - 100),
                                    "min_ttc_s": round(3.0 - p - 0.001 * d + 0.1 * (seed - 100), 3),
                                    "ttc_p5_s": round(3.1 - p + 0.1 * (seed - 100), 3),
                                    "min_pet_s": round(2.0 - 0.5 * p + 0.05 * (run or 0), 3),
                                    "pet_p5_s": round(2.0 - 0.2 * p, 3),
                                    "ttc_conflicts": int(d // 300) * int(controller == "notl"),
                                    "pet_conflicts": (seed - 100) * int(controller == "notl"),
                                }
                            )
    return pd.DataFrame(out)


def _cell(rows, controller, penetration, demand, intersection="I"):
    sel = rows[
        (rows.controller == controller)
        & (rows.penetration == penetration)
        & (rows.demand_vph == demand)
        & (rows.intersection == intersection)
    ]
    return sel.pivot_table(index=sel["train_seed"].fillna(-1), columns="seed", values="travel_time_s")


def test_table3(rows, dataframe_regression):
    t3 = tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    assert list(t3["model"]) == [
        *("Resolver", "Wang", "HGRL") * 2,
        *("TL", "NoTL (priority)", "NoTL (all-way stop)", "Yan"),
    ]
    assert list(t3["penetration"]) == [0.5] * 3 + [1.0] * 7
    assert {"d1200_travel_time_s_lo", "d1200_travel_time_s_hi"} <= set(t3.columns) and "controller" not in t3.columns
    # one cell by hand: HGRL, p 1.0, 600 veh/h: 2 runs x 3 seeds, IQM = mean of the middle half
    cell = np.sort(_cell(rows, "hgrl", 1.0, 600.0).to_numpy().reshape(-1))
    row = t3[(t3.model == "HGRL") & (t3.penetration == 1.0)].iloc[0]
    assert row["d600_travel_time_s"] == pytest.approx(cell[1:5].mean())  # 6 values, 1 cut from each end
    assert row["d600_travel_time_s_lo"] <= row["d600_travel_time_s"] <= row["d600_travel_time_s_hi"]
    dataframe_regression.check(t3)


def test_table4(rows, dataframe_regression):
    t4 = tables.main_table(rows, "II", (900.0,), PENETRATIONS)
    metrics = ("travel_time_s", "waiting_time_s", "fuel_ml", "depart_delay_s", "n_unfinished", "deadlock_s")
    assert [c for c in t4.columns if c.startswith("d")] == [
        f"d900_{m}{b}" for m in (*metrics, "drain_limit_hit", *SAFETY_METRICS) for b in ("", "_lo", "_hi")
    ]
    yan = t4[t4.model == "Yan"].iloc[0]
    # per run, seeds 100-102 leave 0, 1, 2 trips unfinished: IQM of (0, 0, 1, 1, 2, 2) = 1
    assert yan["d900_n_unfinished"] == pytest.approx(1.0)
    # one episode of three hit the drain limit in each run: IQM of (0, 0, 0, 0, 1, 1) = 0.25
    assert yan["d900_drain_limit_hit"] == pytest.approx(0.25)
    dataframe_regression.check(t4)


def test_table6(rows, dataframe_regression):
    t6 = tables.ablation_table(rows)
    assert list(t6["model"]) == ["DRL", "GNN", "GRL", "GRL_A", "GRL_SAT", "HGRL"]
    assert (t6["episodes"] == 6).all() and (t6["runs"] == 2).all()
    dataframe_regression.check(t6)


def test_markdown_cells_show_iqm_and_interval(rows):
    md = tables.to_markdown(tables.ablation_table(rows))
    header, rule, first = md.splitlines()[:3]
    assert header.startswith("| model | travel_time_s | waiting_time_s | fuel_ml | depart_delay_s | n_unfinished |")
    assert first.startswith("| DRL | ") and " [" in first and "runs" not in header


def test_vs_resolver_pairs_each_learned_row_with_the_resolver_by_seed(rows):
    effect = tables.vs_resolver(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    assert list(effect["model"]) == ["Wang", "Wang", "HGRL", "HGRL", "Yan"]  # the rows the tables show
    assert list(effect["penetration"]) == [0.5, 1.0, 0.5, 1.0, 1.0]
    hgrl = _cell(rows, "hgrl", 1.0, 900.0)
    resolver = _cell(rows, "resolver", 1.0, 900.0)
    diff = hgrl.to_numpy() - resolver.to_numpy()  # (runs, seeds) minus (1, seeds): paired by seed
    row = effect[(effect.model == "HGRL") & (effect.penetration == 1.0)].iloc[0]
    iqm, lo, hi = iqm_interval(diff)
    assert (row["d900_travel_vs_resolver_s"], row["d900_travel_vs_resolver_s_lo"]) == pytest.approx((iqm, lo))
    assert row["d900_travel_vs_resolver_s_hi"] == pytest.approx(hi)
    assert row["d900_resolver_diff_share"] == pytest.approx(0.11)  # seeds 100-102: 0.10, 0.11, 0.12 per run


def test_a_row_without_the_resolver_has_no_share_and_no_warning(rows):
    """Yan drives without the resolver: its share of decisions that differ from the resolver's
    is NaN in every episode, so its row has none (not a bootstrap over no values)."""
    rows = rows.copy()
    rows.loc[rows["controller"] == "yan", "resolver_diff_share"] = np.nan
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        effect = tables.vs_resolver(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    yan = effect[effect.model == "Yan"].iloc[0]
    assert pd.isna(yan[["d900_resolver_diff_share", "d900_resolver_diff_share_lo"]]).all()
    diff = _cell(rows, "yan", 1.0, 900.0).to_numpy() - _cell(rows, "resolver", 1.0, 900.0).to_numpy()
    assert yan["d900_travel_vs_resolver_s"] == pytest.approx(iqm_interval(diff)[0])  # still paired by seed


def test_penetration_curves_are_long_with_bands_and_references(rows):
    curves = tables.penetration_curves(rows, "I", "travel_time_s")
    assert list(dict.fromkeys(curves["model"])) == [
        "Resolver",
        "Wang",
        "HGRL",
        "TL",
        "NoTL (priority)",
        "NoTL (all-way stop)",
    ]
    # demands ascending within a model, references at full penetration only
    assert list(curves[curves.model == "HGRL"]["demand"].unique()) == ["600 veh/h", "900 veh/h", "1200 veh/h"]
    assert set(curves[curves.model == "TL"]["penetration"]) == {1.0}
    row = curves[(curves.series == "HGRL, 900 veh/h") & (curves.penetration == 0.5)].iloc[0]
    iqm, lo, hi = iqm_interval(_cell(rows, "hgrl", 0.5, 900.0).to_numpy())
    assert (row["travel_time_s"], row["lo"], row["hi"]) == pytest.approx((iqm, lo, hi))
    assert lo < iqm < hi


def test_training_curves_name_each_run_its_method_and_seed():
    log = pd.DataFrame(
        {"iteration": [1, 2], "charts/mean_reward": [-0.5, -0.4], "losses/entropy": [0.69, 0.6], "plateau": [0, 1]}
    )
    wang = pd.DataFrame({"iteration": [1], "charts/mean_reward": [-0.3], "train/travel_time_s": [50.0]})
    curves = tables.training_curves({"I-p1.0-grl_sat-s2": log, "II-p0.5-wang-s0": wang})
    assert list(curves["run"]) == ["I-p1.0-grl_sat-s2", "I-p1.0-grl_sat-s2", "II-p0.5-wang-s0"]
    assert list(curves["method"]) == ["grl_sat", "grl_sat", "wang"]
    assert list(curves["train_seed"]) == [2, 2, 0] and list(curves["plateau"].iloc[:2]) == [0, 1]
    assert curves["entropy"].iloc[2] != curves["entropy"].iloc[2]  # DQN has no entropy: nan
    assert curves["travel_time_s"].iloc[2] == 50.0 and curves["reward"].iloc[1] == -0.4


def test_each_method_gets_a_training_figure_of_its_cells_with_where_each_run_ended(tmp_path):
    from matplotlib import image

    from pipeline.tables import method_training_figures, run_ends

    def log(n: int, plateau_at: int | None, settle: str) -> pd.DataFrame:
        it = np.arange(1, n + 1)
        return pd.DataFrame(
            {
                "iteration": it,
                "charts/mean_reward": -1.0 / it,
                settle: 0.7 / it,
                "train/travel_time_s": 60.0 - it,
                "plateau": (it >= plateau_at).astype(int) if plateau_at else 0,
            }
        )

    entropy, greedy = "losses/entropy", "losses/greedy_change"
    runs = {
        "I-p1.0-hgrl-s0": log(25, 22, entropy),
        "I-p1.0-hgrl-s1": log(30, None, entropy),  # ended by its cap
        "II-p1.0-hgrl-s0": log(21, 21, entropy),
        "I-p0.7-wang-s0": log(24, 20, greedy),
    }
    curves = tables.training_curves(runs)
    assert run_ends(curves[curves["run"].str.startswith("I-p1.0-hgrl")]) == {0: (22, True), 1: (30, False)}
    paths = method_training_figures(tmp_path, curves)
    assert [p.name for p in paths] == ["training_hgrl.png", "training_wang.png"]
    hgrl, wang = (image.imread(p) for p in paths)
    assert hgrl.shape[0] > 1.5 * wang.shape[0]  # a row per cell: two for HGRL, one for Wang
    assert wang[..., :3].std() > 0.05  # drawn, not blank


def test_return_curves_average_the_runs_of_each_variant():
    runs = [
        pd.DataFrame({"iteration": [1, 2, 3], "charts/mean_reward": [-0.6, -0.4, -0.2]}),
        pd.DataFrame({"iteration": [1, 2], "charts/mean_reward": [-0.4, -0.2]}),  # stopped at its plateau
    ]
    curves = tables.return_curves({"hgrl": runs})
    assert list(curves["iteration"]) == [1, 2, 3]
    assert list(curves["HGRL"]) == pytest.approx([-0.5, -0.3, -0.2])


def test_the_tables_stage_refuses_rows_and_logs_of_an_earlier_layout(rows, tmp_path):
    from hgrl.config import ConfigError
    from pipeline.tables import read_rows

    ok = tmp_path / "ok"
    ok.mkdir()
    rows.to_csv(ok / "rows.csv", index=False)
    assert len(read_rows(ok)) == len(rows)
    stale = tmp_path / "stale"
    stale.mkdir()
    rows[rows.controller == "hgrl"].drop(columns="train_seed").to_csv(stale / "I-p1.0-hgrl.csv", index=False)
    with pytest.raises(ConfigError, match="I-p1.0-hgrl.csv has learned-controller rows without `train_seed`"):
        read_rows(stale)


def test_the_markdown_puts_the_safety_measures_in_a_block_of_their_own(rows):
    from pipeline.tables import _split_safety

    frame = tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    general, safety = _split_safety(frame)
    assert "d900_min_ttc_s" in frame and "d900_min_ttc_s" not in general and "d900_travel_time_s" in general
    assert list(safety.columns[:2]) == ["model", "penetration"]
    assert {f"d{d}_{m}" for d in (600, 900, 1200) for m in SAFETY_METRICS} <= set(safety.columns)
    assert "d900_travel_time_s" not in safety
    assert len(general.columns) + len(safety.columns) == len(frame.columns) + 2


def test_rows_that_leave_trips_unfinished_are_named_under_the_table():
    from pipeline.tables import unfinished_note

    frame = pd.DataFrame(
        {
            "model": ["HGRL", "Yan"],
            "penetration": [1.0, 1.0],
            "d600_n_unfinished": [0.0, 176.0],
            "d900_n_unfinished": [0.0, 0.0],
            "d1200_n_unfinished": [0.0, 499.5],
        }
    )
    note = unfinished_note(frame)
    assert "Yan at p 1 (176 at 600 veh/h, 499.5 at 1200 veh/h)" in note and "HGRL" not in note
    assert unfinished_note(frame.assign(d600_n_unfinished=0.0, d1200_n_unfinished=0.0)) == ""
    ablation = pd.DataFrame({"model": ["DRL", "HGRL"], "n_unfinished": [3.0, 0.0]})  # Table 6: one cell
    assert "DRL (3)" in unfinished_note(ablation)


def _planner_rows(rows: pd.DataFrame, base: float = 33.0) -> pd.DataFrame:
    """The fixture's resolver rows at Intersection I, p 1.0 (every demand) as planner rows: one
    run, the same seeds, travel time shifted to `base` plus the resolver's per-seed offsets."""
    planner = rows[(rows.controller == "resolver") & (rows.intersection == "I") & (rows.penetration == 1.0)].copy()
    planner["controller"] = "planner"
    planner["travel_time_s"] += base - 35.0
    planner["planner_changed"] = planner["seed"] - 99
    return pd.concat([rows, planner], ignore_index=True)


def test_the_planner_row_is_shown_at_the_cells_it_was_evaluated_at_only(rows):
    with_planner = _planner_rows(rows)
    t3 = tables.main_table(with_planner, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    at = list(zip(t3["model"], t3["penetration"], strict=True))
    assert ("Planner", 1.0) in at and ("Planner", 0.5) not in at
    assert at[at.index(("HGRL", 1.0)) + 1] == ("Planner", 1.0)  # after the rows of every rate, before TL
    assert len(t3) == len(tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)) + 1
    row = t3[t3.model == "Planner"].iloc[0]
    assert row["d900_travel_time_s"] == pytest.approx(iqm_interval(_cell(with_planner, "planner", 1.0, 900.0))[0])
    assert "Planner" not in set(tables.main_table(with_planner, "II", (900.0,), PENETRATIONS)["model"])
    effect = tables.vs_resolver(with_planner, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    assert list(effect.loc[effect.model == "Planner", "penetration"]) == [1.0]  # the last row: after the learned
    assert effect["model"].iloc[-1] == "Planner"
    assert "Planner" not in set(tables.vs_resolver(with_planner, "II", (900.0,), PENETRATIONS)["model"])


def test_the_planners_difference_to_the_resolver_is_paired_by_seed():
    """A tiny table: the resolver and the planner at one cell, four seeds (one run each)."""
    resolver = [30.0, 28.0, 32.0, 29.0]
    planner = [30.5, 27.0, 34.0, 30.0]  # minus the resolver, seed by seed: +0.5, -1.0, +2.0, +1.0
    out = []
    for controller, travel, share in (("resolver", resolver, 0.0), ("planner", planner, 0.01)):
        for i, t in enumerate(travel):
            rec = {"controller": controller, "intersection": "I", "demand_vph": 900.0, "penetration": 1.0}
            out.append(rec | {"seed": 100 + i, "travel_time_s": t, "resolver_diff_share": share * (i + 1)})
    effect = tables.vs_resolver(pd.DataFrame(out), "I", (900.0,), (1.0,))
    assert list(effect["model"]) == ["Planner"]
    row = effect.iloc[0]
    # IQM of (-1.0, 0.5, 1.0, 2.0): the middle two, (0.5 + 1.0) / 2
    assert row["d900_travel_vs_resolver_s"] == pytest.approx(0.75)
    assert -1.0 <= row["d900_travel_vs_resolver_s_lo"] < 0.75 < row["d900_travel_vs_resolver_s_hi"] <= 2.0
    # the interval over the seeds of the paired differences (one run: the seeds resampled)
    assert (row["d900_travel_vs_resolver_s_lo"], row["d900_travel_vs_resolver_s_hi"]) == pytest.approx(
        iqm_interval(np.array([[0.5, -1.0, 2.0, 1.0]]))[1:]
    )
    assert row["d900_resolver_diff_share"] == pytest.approx(0.025)  # IQM of 0.01 ... 0.04


@pytest.mark.parametrize(
    ("controller", "penetration", "message"),
    [
        ("hgrl_team", 0.5, "'hgrl_team' at penetration 0.5 has rows but no place in Tables 3/4"),
        ("new_method", 1.0, "'new_method' at penetration 1 has rows but no place in Tables 3/4"),
    ],
)
def test_a_method_with_rows_and_no_place_in_the_order_fails(rows, controller, penetration, message):
    extra = rows[(rows.controller == "resolver") & (rows.intersection == "I") & (rows.penetration == 0.5)].copy()
    extra["controller"], extra["penetration"] = controller, penetration
    with pytest.raises(ConfigError, match=message):
        tables.main_table(pd.concat([rows, extra]), "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    # the ablation variants at the tables' cells belong to Table 6: not an error, not a row
    assert not set(tables.ABLATION_ONLY) & set(
        tables.main_table(rows, "I", (900.0,), PENETRATIONS)["model"].str.lower()
    )


def _log(updates: int, plateau_at: int | None, entropy: float | None = None, greedy: float | None = None):
    """A training log of `updates` rows whose plateau test first holds at `plateau_at`."""
    log = pd.DataFrame({"iteration": range(1, updates + 1), "charts/mean_reward": -0.3})
    log["plateau"] = [int(plateau_at is not None and i >= plateau_at) for i in log["iteration"]]
    if entropy is not None:
        log["losses/entropy"] = np.linspace(0.69, entropy, updates)
    if greedy is not None:
        log["losses/greedy_change"] = np.linspace(0.3, greedy, updates)
    return log


def test_trained_says_where_each_run_ended_and_its_final_entropy():
    at_plateau = [_log(38, 38, 0.04), _log(41, 41, 0.051), _log(45, 45, 0.04)]
    assert tables.trained(at_plateau) == "plateau 38/41/45, entropy 0.04/0.05/0.04"
    mixed = [_log(38, 38, 0.04), _log(80, None, 0.2)]
    assert tables.trained(mixed) == "plateau 38/cap 80, entropy 0.04/0.20"
    capped = [_log(10, None, 0.62), _log(10, None, 0.6)]
    assert tables.trained(capped) == "cap 10, entropy 0.62/0.60"
    # trained on past its plateau (stop_at_plateau off): where the test first held
    assert tables.trained([_log(10, 7, 0.5)]) == "plateau 7, entropy 0.50"
    # Wang has no entropy: the share of greedy actions its last update changed
    assert tables.trained([_log(30, 30, greedy=0.01), _log(80, None, greedy=0.05)]) == (
        "plateau 30/cap 80, greedy change 0.01/0.05"
    )


def test_tables_with_logs_carry_the_training_of_every_learned_row(rows):
    logs = {}
    for x in ("I", "II"):
        for c, ps in (("hgrl", PENETRATIONS), ("wang", PENETRATIONS), ("yan", (1.0,))):
            for p in ps:
                for s in (0, 1):
                    kind = {"greedy": 0.01} if c == "wang" else {"entropy": 0.05 + 0.01 * s}
                    logs[f"{x}-p{p}-{c}-s{s}"] = _log(30 + s, 30 + s if c != "yan" else None, **kind)
    for c in ("drl", "gnn", "grl", "grl_a", "grl_sat"):
        for s in (0, 1):
            logs[f"I-p1.0-{c}-s{s}"] = _log(80, None, 0.3)
    t3 = tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS, logs)
    by_model = dict(zip(zip(t3["model"], t3["penetration"], strict=True), t3["trained"], strict=True))
    assert by_model[("HGRL", 0.5)] == "plateau 30/31, entropy 0.05/0.06"
    assert by_model[("Wang", 1.0)] == "plateau 30/31, greedy change 0.01/0.01"
    assert by_model[("Yan", 1.0)] == "cap 30/31, entropy 0.05/0.06"
    assert by_model[("Resolver", 1.0)] == by_model[("TL", 1.0)] == ""  # no training
    assert list(t3.columns[:3]) == ["model", "penetration", "trained"]
    without = tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    pd.testing.assert_frame_equal(t3.drop(columns="trained"), without)  # the figures are the same
    md = tables.to_markdown(t3)
    assert "| model | penetration | trained |" in md and "| HGRL | 1 | plateau 30/31, entropy 0.05/0.06 |" in md
    t6 = tables.ablation_table(rows, logs=logs)
    assert list(t6["trained"]) == ["cap 80, entropy 0.30/0.30"] * 5 + ["plateau 30/31, entropy 0.05/0.06"]
    del logs["I-p1.0-grl-s1"]
    with pytest.raises(ConfigError, match=r"--logs: no training log of I-p1.0-grl-s1"):
        tables.ablation_table(rows, logs=logs)


def test_hgrl_taught_by_the_planner_is_paired_with_the_resolver_and_the_planner(rows):
    """Its row beside the planner's in Tables 3 and 4, and in "What learning changed" its travel
    time minus the resolver's and minus the planner's, seed by seed; the planner column only at
    the cells the planner has."""
    with_planner = _planner_rows(rows)
    taught = with_planner[(with_planner.controller == "hgrl") & (with_planner.intersection == "I")]
    taught = taught[taught.penetration == 1.0].assign(controller="hgrl_planner")
    taught["travel_time_s"] += 1.5
    both = pd.concat([with_planner, taught], ignore_index=True)
    t3 = tables.main_table(both, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    at = list(zip(t3["model"], t3["penetration"], strict=True))
    assert at[at.index(("Planner", 1.0)) + 1] == ("HGRL (planner-taught)", 1.0)
    effect = tables.vs_resolver(both, "I", (600.0, 900.0, 1200.0), PENETRATIONS).set_index(["model", "penetration"])
    row = effect.loc[("HGRL (planner-taught)", 1.0)]
    mine = _cell(both, "hgrl_planner", 1.0, 900.0).to_numpy()
    for ref, col in (("resolver", "d900_travel_vs_resolver_s"), ("planner", "d900_travel_vs_planner_s")):
        diff = mine - _cell(both, ref, 1.0, 900.0).to_numpy()  # (runs, seeds) minus (1, seeds)
        iqm, lo, hi = iqm_interval(diff)
        assert (row[col], row[f"{col}_lo"], row[f"{col}_hi"]) == pytest.approx((iqm, lo, hi))
    assert effect.loc[("HGRL", 1.0), "d900_travel_vs_planner_s"] == pytest.approx(
        iqm_interval(_cell(both, "hgrl", 1.0, 900.0).to_numpy() - _cell(both, "planner", 1.0, 900.0).to_numpy())[0]
    )
    assert pd.isna(effect.loc[("HGRL", 0.5), "d900_travel_vs_planner_s"])  # no planner at 0.5
    assert pd.isna(effect.loc[("Planner", 1.0), "d900_travel_vs_planner_s"])
    columns = [c for c in effect.columns if c.startswith("d600_") and not c.endswith(("_lo", "_hi"))]
    assert columns == ["d600_resolver_diff_share", "d600_travel_vs_resolver_s", "d600_travel_vs_planner_s"]
    md = tables.to_markdown(effect.reset_index(), digits=2)
    assert "| HGRL | 0.5 |" in md and md.split("| HGRL | 0.5 |")[1].splitlines()[0].rstrip().endswith("– |")
