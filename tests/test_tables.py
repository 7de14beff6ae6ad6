"""The table builder on fixed per-episode input."""

from __future__ import annotations

import numpy as np
import pandas as pd
import pytest

from hgrl import tables

PENETRATIONS = (0.5, 1.0)


@pytest.fixture
def rows() -> pd.DataFrame:
    """Three seeds per cell; values depend on controller, demand, rate and seed in a fixed way."""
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
                    for seed in (100, 101, 102):
                        t = b + d / 100.0 - 10.0 * p + rng.normal(0, 2)
                        out.append(
                            {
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
                                "resolver_diff_share": 0.0 if controller == "resolver" else 0.1 + 0.01 * (seed - 100),
                            }
                        )
    return pd.DataFrame(out)


def test_table3(rows, dataframe_regression):
    t3 = tables.main_table(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    assert list(t3["model"]) == [
        *("Resolver", "Wang", "HGRL") * 2,
        *("TL", "NoTL (priority)", "NoTL (all-way stop)", "Yan"),
    ]
    assert list(t3["penetration"]) == [0.5] * 3 + [1.0] * 7
    assert "d1200_travel_time_s_ci95" in t3.columns and "controller" not in t3.columns
    # one cell by hand: HGRL, p 1.0, 600 veh/h
    cell = rows[
        (rows.controller == "hgrl") & (rows.penetration == 1.0) & (rows.demand_vph == 600) & (rows.intersection == "I")
    ]["travel_time_s"]
    mean = cell.mean()
    half = 4.302652729911275 * cell.std(ddof=1) / np.sqrt(3)  # t(0.975, 2)
    row = t3[(t3.model == "HGRL") & (t3.penetration == 1.0)].iloc[0]
    assert row["d600_travel_time_s"] == pytest.approx(mean)
    assert row["d600_travel_time_s_ci95"] == pytest.approx(half)
    dataframe_regression.check(t3)


def test_table4(rows, dataframe_regression):
    t4 = tables.main_table(rows, "II", (900.0,), PENETRATIONS)
    assert [c for c in t4.columns if c.startswith("d")] == [
        "d900_travel_time_s",
        "d900_travel_time_s_ci95",
        "d900_waiting_time_s",
        "d900_waiting_time_s_ci95",
        "d900_fuel_ml",
        "d900_fuel_ml_ci95",
        "d900_depart_delay_s",
        "d900_depart_delay_s_ci95",
        "d900_n_unfinished",
        "d900_n_unfinished_ci95",
        "d900_deadlock_s",
        "d900_deadlock_s_ci95",
        "d900_drain_limit_hit",
        "d900_drain_limit_hit_ci95",
    ]
    yan = t4[t4.model == "Yan"].iloc[0]
    assert yan["d900_n_unfinished"] == pytest.approx(1.0)  # seeds 100-102 leave 0, 1, 2 trips unfinished
    assert yan["d900_drain_limit_hit"] == pytest.approx(1 / 3)  # one episode of three hit the drain limit
    dataframe_regression.check(t4)


def test_table6(rows, dataframe_regression):
    t6 = tables.ablation_table(rows)
    assert list(t6["model"]) == ["DRL", "GNN", "GRL", "GRL_A", "GRL_SAT", "HGRL"]
    assert (t6["episodes"] == 3).all()
    dataframe_regression.check(t6)


def test_markdown_cells_show_mean_and_ci(rows):
    md = tables.to_markdown(tables.ablation_table(rows))
    header, rule, first = md.splitlines()[:3]
    assert header.startswith("| model | travel_time_s | waiting_time_s | fuel_ml | depart_delay_s | n_unfinished |")
    assert first.startswith("| DRL | ") and " ± " in first


def test_vs_resolver_pairs_each_learned_row_with_the_resolver_by_seed(rows):
    effect = tables.vs_resolver(rows, "I", (600.0, 900.0, 1200.0), PENETRATIONS)
    assert list(effect["model"]) == ["Wang", "Wang", "HGRL", "HGRL"]
    assert list(effect["penetration"]) == [0.5, 1.0, 0.5, 1.0]
    sel = rows[(rows.intersection == "I") & (rows.penetration == 1.0) & (rows.demand_vph == 900)]
    hgrl = sel[sel.controller == "hgrl"].set_index("seed")["travel_time_s"]
    resolver = sel[sel.controller == "resolver"].set_index("seed")["travel_time_s"]
    diff = hgrl - resolver
    row = effect[(effect.model == "HGRL") & (effect.penetration == 1.0)].iloc[0]
    assert row["d900_travel_vs_resolver_s"] == pytest.approx(diff.mean())
    assert row["d900_travel_vs_resolver_s_ci95"] == pytest.approx(4.302652729911275 * diff.std(ddof=1) / np.sqrt(3))
    assert row["d900_resolver_diff_share"] == pytest.approx(0.11)  # seeds 100-102: 0.10, 0.11, 0.12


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
    cell = rows[
        (rows.controller == "hgrl") & (rows.intersection == "I") & (rows.penetration == 0.5) & (rows.demand_vph == 900)
    ]
    assert row["travel_time_s"] == pytest.approx(cell["travel_time_s"].mean())
    assert row["hi"] - row["travel_time_s"] == pytest.approx(row["travel_time_s_ci95"])
    assert row["travel_time_s"] - row["lo"] == pytest.approx(row["travel_time_s_ci95"])


def test_training_curves_name_each_run_and_its_method():
    log = pd.DataFrame({"iteration": [1, 2], "charts/mean_reward": [-0.5, -0.4], "losses/entropy": [0.69, 0.6]})
    wang = pd.DataFrame({"iteration": [1], "charts/mean_reward": [-0.3], "train/travel_time_s": [50.0]})
    curves = tables.training_curves({"I-p1.0-grl_sat": log, "II-p0.5-wang": wang})
    assert list(curves["run"]) == ["I-p1.0-grl_sat", "I-p1.0-grl_sat", "II-p0.5-wang"]
    assert list(curves["method"]) == ["grl_sat", "grl_sat", "wang"]
    assert curves["entropy"].iloc[2] != curves["entropy"].iloc[2]  # DQN has no entropy: nan
    assert curves["travel_time_s"].iloc[2] == 50.0 and curves["reward"].iloc[1] == -0.4
