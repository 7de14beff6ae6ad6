"""The DVC pipeline: its stage graph, a reduced end-to-end `dvc repro`, and bad parameters."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import torch
import yaml

from hgrl import checkpoint, config, tables
from hgrl.recording import trace_reader
from pipeline import first_look
from pipeline.first_look import build_project, stages_run, write_params

ROOT = Path(__file__).resolve().parent.parent
ENV = {
    **os.environ,
    "DVC_NO_ANALYTICS": "1",
    "GIT_AUTHOR_NAME": "t",
    "GIT_AUTHOR_EMAIL": "t@t",
    "GIT_COMMITTER_NAME": "t",
    "GIT_COMMITTER_EMAIL": "t@t",
}


def run(cwd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    done = subprocess.run(args, cwd=cwd, env=ENV, capture_output=True, text=True)
    if check and done.returncode != 0:
        raise AssertionError(f"{' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")
    return done


def dvc(cwd: Path, *args: str, check: bool = True) -> subprocess.CompletedProcess:
    return run(cwd, sys.executable, "-m", "dvc", *args, check=check)


@pytest.fixture
def project(tmp_path) -> Path:
    """A fresh git + DVC repository holding the project's pipeline, code and params."""
    return build_project(tmp_path / "repo", ROOT, env=ENV)


def expected_stages(params: dict) -> set[str]:
    xs, ps = params["scenario"]["intersections"], params["scenario"]["penetrations"]
    methods = params["ablation"]["methods"]
    out = {"scenarios", "tables", "curves", "record"}
    for kind in ("train", "evaluate"):  # one stage per cell; its training seeds run inside it
        out |= {f"{kind}_{m}@{x}-{p}" for m in ("hgrl", "wang") for x in xs for p in ps}
        out |= {f"{kind}_yan@{x}" for x in xs}
        out |= {f"{kind}_ablation@{m}" for m in methods}
    out |= {f"evaluate_baseline@{x}-{c}" for x in xs for c in ("tl", "notl", "notl_allway")}
    out |= {f"evaluate_resolver@{x}-{p}" for x in xs for p in ps}
    out |= {f"{k}@{x}-{p}" for k in ("select_order", "evaluate_resolver_best") for x in xs for p in best_rates(params)}
    return out


ORDER = "pipeline/order-study/dvc.yaml"  # the planners, HGRL (order), HGRL (planner-taught)


def order_stages(params: dict) -> set[str]:
    xs = params["scenario"]["intersections"]
    out = {"order_table"}
    out |= {f"evaluate_planner@{x}-{p}" for x in xs for p in params["planner"]["penetrations"]}
    out |= {f"evaluate_order_planner@{x}-{p}" for x in xs for p in params["order_planner"]["penetrations"]}
    out |= {
        f"{k}_hgrl_order@{x}-{p}"
        for k in ("train", "evaluate")
        for x in xs
        for p in params["hgrl_order"]["penetrations"]
    }
    taught = params["hgrl_planner"]
    out |= {
        f"{k}_hgrl_planner@{x}-{p}"
        for k in ("train", "evaluate")
        for x in taught["intersections"]
        for p in taught["penetrations"]
    }
    return {f"{ORDER}:{name}" for name in out}


def best_rates(params: dict) -> list[float]:
    return params.get("best_order", {}).get("penetrations", [0.7, 1.0])


ROBUSTNESS = "pipeline/robustness-study/dvc.yaml"  # the robustness study's stage group
YAN = "pipeline/yan-study/dvc.yaml"  # the Yan study's: Yan (PPO) beside the default graph's rows


VARIANTS = "pipeline/variants-study/dvc.yaml"  # HGRL + team reward, HGRL + HDV nodes


def variants_stages(params: dict) -> set[str]:
    xs, hdv = params["scenario"]["intersections"], params["hdv"]["penetrations"]
    out = {f"{k}@{x}" for k in ("train_team", "evaluate_team", "team_table") for x in xs}
    out |= {f"{k}@{p}" for k in ("train_hdv", "evaluate_hdv", "hdv_table") for p in hdv}
    return {f"{VARIANTS}:{name}" for name in out}


def yan_stages(params: dict) -> set[str]:
    xs = params["scenario"]["intersections"]
    out = {f"{k}@{x}" for k in ("train_yan_ppo", "evaluate_yan_ppo", "yan_table") for x in xs}
    return {f"{YAN}:{name}" for name in out}


def robustness_stages(params: dict) -> set[str]:
    rob = params["robustness"]
    out = {"robustness_baseline", "robustness_table"} | {f"robustness_evaluate@{f}" for f in rob["faults"]}
    out |= {f"robustness_{k}@{p}" for k in ("train", "trained") for p in rob["penetrations"]}
    return {f"{ROBUSTNESS}:{name}" for name in out}


def test_dry_run_lists_every_stage_of_the_study(project):
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    listed = stages_run(dvc(project, "repro", "--dry", "--force").stdout)
    assert set(listed) == expected_stages(params)
    assert len(params["train"]["seeds"]) == 3
    assert len(listed) == len(set(listed)) == 4 + 2 * (2 * 12 + 2 + 5) + 6 + 12 + 2 * 2 * 2 == 92
    assert listed[0] == "scenarios"
    # every training precedes the evaluation of its checkpoints
    assert listed.index("train_hgrl@I-0.7") < listed.index("evaluate_hgrl@I-0.7")
    # the robustness study is its own target: it needs the scenarios and the fault-free models
    listed = stages_run(dvc(project, "repro", "--dry", "--force", ROBUSTNESS).stdout)
    rob = robustness_stages(params)
    assert len(rob) == 2 + 5 + 2 * 2 and listed[-1] == f"{ROBUSTNESS}:robustness_table"
    trainings = {name for name in expected_stages(params) if name.startswith("train_")}
    assert set(listed) - rob == {"scenarios"} | trainings  # it reads data/policies, every training's output


def test_first_look_runs_one_stage_of_every_kind_and_refuses_a_used_folder(tmp_path):
    repo = first_look.prepare(tmp_path / "look")
    assert not (repo / "dvc.lock").exists() and not (repo / "data" / "results").exists()
    assert run(repo, "git", "log", "--format=%s").stdout.split() == ["pipeline"]
    listed = stages_run(dvc(repo, "repro", "--dry", "--force").stdout)  # --force: no outputs yet to check
    kinds = [first_look.stage_kind(name) for name in listed]
    every = first_look.dvc_stage_kinds(ROOT)
    assert set(kinds) == every and len(every) == 16
    # one stage of each kind, but the three rules of evaluate_baseline's literal matrix
    assert {k: kinds.count(k) for k in every if kinds.count(k) > 1} == {"evaluate_baseline": 3}
    assert len(listed) == len(every) + 2 == 18
    cfg = config.load(repo / "params.yaml")  # the smoke budgets applied, torch.compile off
    assert cfg.scale == "smoke" and not cfg.ppo.compile and cfg.ppo.max_iterations == 1
    assert cfg.scenario.intersections == ("II",) and cfg.episode.horizon_s == 80.0
    # a used folder is refused, before anything is written into it
    done = subprocess.run(
        [sys.executable, "-m", "pipeline.first_look", "--out", str(repo)], cwd=ROOT, env=ENV, capture_output=True
    )
    err = done.stderr.decode()
    assert done.returncode == 2 and err.count("\n") == 1 and f"--out {repo}: exists and is not an empty folder" in err
    assert not (repo / "dvc.lock").exists()
    (tmp_path / "file").write_text("x")
    with pytest.raises(first_look.ProjectError, match="not an empty folder"):
        build_project(tmp_path / "file")


REDUCED = {
    "scenario": {"intersections": ["II"], "penetrations": [1.0], "demand_vph": {"I": [600], "II": [900]}},
    "episode": {"horizon_s": 60.0, "warmup_s": 10.0, "drain_max_s": 60.0},
    "ppo": {"max_iterations": 1, "horizon_s": 40.0, "workers": 0, "compile": False},
    "wang": {"max_iterations": 1, "learning_starts": 50, "epsilon_updates": 1},
    "yan": {"max_iterations": 1},
    "eval": {"seeds": [100, 101], "workers": 1},  # in the stage process: no worker start-up
    "ablation": {"intersection": "II", "penetration": 1.0, "demand_vph": 900, "methods": ["drl"]},
    "record": {"controller": "hgrl", "intersection": "II", "penetration": 1.0, "demand_vph": 900, "seeds": [101]},
    "train": {"seeds": [0], "min_updates": 1},  # one run per cell; the --jobs 2 identity trains two below
    "hdv": {"intersection": "II", "penetrations": [0.5]},
    "planner": {"horizon_s": 10.0, "penetrations": [1.0]},
    "hgrl_planner": {"imitation_updates": 1},  # then one PPO update (ppo.iterations)
    "best_order": {"penetrations": [1.0], "episodes_per_seed": 1},
    "order_planner": {"horizon_s": 10.0, "penetrations": [1.0]},
    "hgrl_order": {"penetrations": [1.0]},
    "robustness": {
        "intersection": "II",
        "penetrations": [1.0],
        "faults": ["loss_prob"],
        "levels": {"loss_prob": [0.5]},
        "train_fault": "loss_prob",
        "train_level": 0.5,
    },
}


def test_reduced_pipeline_runs_end_to_end_and_tracks_its_params(project):
    write_params(project, REDUCED)
    done = dvc(project, "repro")
    params = yaml.safe_load((project / "params.yaml").read_text())
    assert set(stages_run(done.stdout)) == expected_stages(params)  # the default graph's, no group's
    # the groups beyond the paper (robustness among them): in one call, each runs its own stages on the
    # default graph's outputs
    groups = robustness_stages(params) | yan_stages(params) | variants_stages(params) | order_stages(params)
    assert set(stages_run(dvc(project, "repro", ROBUSTNESS, YAN, VARIANTS, ORDER).stdout)) == groups
    beside = pd.read_csv(project / "data/results/yan-study/II/II.csv")
    assert list(beside["model"]) == ["Resolver", "Wang", "HGRL", "Yan", "Yan (PPO)"]
    default_rows = pd.read_csv(project / "data/results/tables/table4.csv").set_index("model")
    for model in ("Resolver", "Wang", "HGRL", "Yan"):  # the default graph's own rows, read from its outputs
        assert beside.set_index("model").loc[model, "d900_travel_time_s"] == pytest.approx(
            default_rows.loc[model, "d900_travel_time_s"], abs=1e-3
        )
    team = pd.read_csv(project / "data/results/variants-study/team-II/II.csv")
    assert list(team["model"]) == ["Resolver", "Wang", "HGRL", "HGRL + team reward"]
    hdv = pd.read_csv(project / "data/results/variants-study/hdv-0.5/II.csv")  # no default row at p 0.5 here
    assert list(hdv["model"]) == ["HGRL + HDV nodes"] and list(hdv["penetration"]) == [0.5]
    paired = pd.read_csv(project / "data/results/yan-study/II/II_vs_resolver.csv")
    assert list(paired["model"]) == ["Wang", "HGRL", "Yan", "Yan (PPO)"]
    assert (project / "data/results/yan-study/II/training_yan_ppo.png").stat().st_size > 1000
    res = project / "data" / "results"
    table4 = pd.read_csv(res / "tables" / "table4.csv")
    assert list(table4["model"]) == [
        *("Resolver", "Wang", "HGRL", "Resolver (best order)"),
        *("TL", "NoTL (priority)", "NoTL (all-way stop)", "Yan"),
    ]
    assert set(table4["penetration"]) == {1.0}
    assert table4["d900_depart_delay_s"].ge(0).all() and table4["d900_n_unfinished"].ge(0).all()
    assert table4["d900_travel_time_s"].gt(0).all()
    assert (table4["d900_travel_time_s_lo"] <= table4["d900_travel_time_s"]).all()
    assert (table4["d900_travel_time_s"] <= table4["d900_travel_time_s_hi"]).all()
    md = (res / "tables" / "table4.md").read_text()
    assert "Scale: default" in md and "interquartile mean" in md and "## What learning changed" in md
    chosen = json.loads((project / "data/orders/II-p1.0.json").read_text())
    assert chosen["order"] in chosen["orders"] and all(s >= 1_000_000 for s in chosen["seeds"])  # training seeds
    assert f"p 1: `{chosen['order']}`" in md  # the chosen order under the table
    effect = pd.read_csv(res / "tables" / "table4_vs_resolver.csv")
    assert list(effect["model"]) == ["Wang", "HGRL", "Yan"]
    # the order study: the planners and the learned orders beside the default graph's rows, their lines
    order = res / "order-study"
    rows4 = pd.read_csv(order / "II.csv")
    assert list(rows4["model"]) == [
        *("Resolver", "Wang", "HGRL", "Planner", "HGRL (planner-taught)", "Resolver (best order)"),
        *("Planner (order)", "HGRL (order)"),
    ]
    paired4 = pd.read_csv(order / "II_vs_resolver.csv")
    assert list(paired4["model"]) == [
        "Wang",
        "HGRL",
        "HGRL (planner-taught)",
        "HGRL (order)",
        "Planner",
        "Planner (order)",
    ]
    at_planner = paired4[paired4["penetration"] == 1.0].set_index("model")["d900_travel_vs_planner_s"]
    assert at_planner.drop("Planner").notna().all() and pd.isna(at_planner["Planner"])  # paired with the planner
    lines = pd.read_csv(order / "scorecard.csv")
    assert set(lines["source"]) == {"beyond"} and "Planner < Resolver" in set(lines["claim"])
    assert "HGRL (order) < Resolver (best order)" in set(lines["claim"]) and lines["p_holm"].notna().any()
    assert (order / "scorecard.md").read_text().startswith("# The order study's scorecard lines")
    share = effect.set_index("model")["d900_resolver_diff_share"]
    yans = ["Yan"]
    assert share.drop(yans).between(0, 1).all() and share[yans].isna().all()  # Yan drives without the resolver
    # the scorecard: Table 4 at p 1.0 (the one rate here) and the lines beyond the paper; Tables 3 and 6 are
    # of Intersection I, not in this study
    card = pd.read_csv(res / "scorecard.csv")
    assert set(card["source"]) == {"table4", "beyond"} and set(card["intersection"]) == {"II"}
    assert not card["claim"].str.contains("Planner").any()  # the planners' lines are the order study's
    assert set(card["penetration"]) == {1.0} and len(card[card["source"] == "table4"]) == 12
    # each comparable line's verdict is the side of 0 its difference's interval lies on, read by hand
    for r in card[card["verdict"] != "not comparable"].itertuples():
        sign = 1 if " < " in r.claim else -1  # the paper's side: reference - model above 0 for "<"
        lo, hi = sorted((sign * r.difference_lo, sign * r.difference_hi))
        if r.difference_lo == r.difference_hi == 0:
            want = "does not hold"  # equal on every run and seed
        else:
            want = "holds" if lo > 0 else "does not hold" if hi < 0 else "undecided"
        assert r.verdict == want, (r.claim, r.difference_lo, r.difference_hi, r.verdict)
        assert r.verdict_holm in (r.verdict, "undecided") and (r.verdict_holm == r.verdict) == (
            r.verdict == "undecided" or r.p_holm <= 0.05
        )
    # a line is not comparable exactly where its note names what a row failed (unfinished trips, ...)
    failed = card["note"].fillna("") != ""
    assert ((card["verdict"] == "not comparable") == failed).all()
    assert "not scored: their cells are not in this study" in (res / "scorecard.md").read_text()
    table6 = pd.read_csv(res / "tables" / "table6.csv")
    assert list(table6["model"]) == ["DRL", "HGRL"] and (table6["runs"] == 1).all()
    # robustness: the fault-free rows and the fault's levels, the rules only where a fault reaches them
    rob = pd.read_csv(res / "robustness" / "table.csv")
    at = {(f, c) for f, c in zip(rob["fault"], rob["controller"], strict=True)}
    assert at == {(f, c) for f in ("none", "loss_prob") for c in ("hgrl", "wang", "hgrl_robust")} | {
        ("none", c) for c in ("resolver", "tl", "notl")
    }
    assert rob["min_ttc_s"].gt(0).all() and (res / "robustness" / "figures" / "loss_prob.png").stat().st_size > 1000
    faulted = checkpoint.load_policy(project / "data/robustness/policies/II-p1.0-hgrl_robust/s0.pt")
    assert faulted["meta"]["config"]["faults"]["loss_prob"] == 0.5
    assert "faults" not in checkpoint.load_policy(project / "data/policies/II-p1.0-hgrl/s0.pt")["meta"]["config"]
    metrics = json.loads((res / "metrics.json").read_text())
    rows = pd.read_csv(project / "data" / "eval" / "II-p1.0-hgrl.csv")
    assert list(rows["seed"]) == [100, 101] and list(rows["train_seed"]) == [0, 0]
    # the cell's runs: a policy file and a log each, in git; the resumable state outside DVC
    logs, policies = project / "data/logs/II-p1.0-hgrl", project / "data/policies/II-p1.0-hgrl"
    assert sorted(p.name for p in logs.iterdir()) == ["s0.csv"]
    assert sorted(p.name for p in policies.iterdir()) == ["s0.pt"]
    for s in (0,):
        state = project / f"data/runs/train/II-p1.0-hgrl/s{s}"
        assert (logs / f"s{s}.csv").read_bytes() == (state / "train_log.csv").read_bytes()
        assert (policies / f"s{s}.pt").stat().st_size < (state / "checkpoint.pt").stat().st_size
    # the seeds trained at once, one process each, are the stage's (one after another), byte for byte
    side = project / "data/runs/side"
    cell = ("--method", "hgrl", "--intersection", "II", "--penetration", "1.0")
    folders = ("--out", str(side / "out"), "--logs", str(side / "logs"), "--state", str(side / "state"))
    two = yaml.safe_load((project / "params.yaml").read_text())
    two["train"]["seeds"] = [0, 1]
    (side / "params.yaml").parent.mkdir(parents=True)
    (side / "params.yaml").write_text(yaml.safe_dump(two))
    run(
        project,
        sys.executable,
        "-m",
        "pipeline.train",
        *cell,
        *folders,
        "--jobs",
        "2",
        "--params",
        str(side / "params.yaml"),
    )
    assert (side / "logs" / "s0.csv").read_bytes() == (logs / "s0.csv").read_bytes()  # s0 beside s1: s0 alone
    beside, alone = (checkpoint.load_policy(f / "s0.pt") for f in (side / "out", policies))
    assert beside["weights"].keys() == alone["weights"].keys()
    assert all(torch.equal(beside["weights"][k], alone["weights"][k]) for k in alone["weights"])
    assert beside["meta"]["config"]["train"]["seeds"] == [0, 1]  # the policy names its params: all else equal
    beside["meta"]["config"]["train"]["seeds"] = alone["meta"]["config"]["train"]["seeds"]
    assert beside["meta"] == alone["meta"]
    assert (side / "logs" / "s1.csv").read_bytes() != (logs / "s0.csv").read_bytes()  # and s1 another run
    # IQM of 1 run x 2 seeds: their mean
    assert metrics["II_p1p0_d900_hgrl_travel_time_s"] == pytest.approx(rows["travel_time_s"].mean(), abs=1e-3)
    assert (res / "figures" / "II_travel_time_s.png").stat().st_size > 1000
    assert (res / "figures" / "training.png").stat().st_size > 1000
    # dvc plots: every plot once, every model and demand a series of its penetration plot
    plots = json.loads(dvc(project, "plots", "show", "--json").stdout)["data"]
    assert sorted(k for k in plots if k.startswith("training_")) == [
        "training_entropy",
        "training_reward",
        "training_travel_time_s",
    ]
    (plot,) = plots["data/results/plots/II_travel_time_s.csv"]
    series = {r["series"] for r in plot["content"]["data"]["values"]}
    models = ["Resolver", "Wang", "HGRL", "TL", "NoTL (priority)", "NoTL (all-way stop)"]  # the planner is not drawn
    assert series == {f"{m}, 900 veh/h" for m in models}
    assert plot["content"]["spec"]["layer"][0]["mark"]["type"] == "area"  # the 95 % CI band
    assert plot["content"]["facet"]["column"]["field"] == "demand"  # one panel per demand
    # DVCLive: every run's curves as DVC metrics (dvc exp show) and plots (dvc plots diff)
    curves = json.loads((res / "curves" / "metrics.json").read_text())
    names = {f"II-p1.0-{m}-s{s}" for m in ("hgrl", "wang", "yan", "drl") for s in (0,)}
    assert names <= set(curves) and curves["step"] == 0  # one update per run at this scale
    taught = pd.read_csv(project / "data/order-study/logs/II-p1.0-hgrl_planner/s0.csv")
    assert taught["losses/imitation_loss"].notna().tolist() == [True, False]  # imitation, then PPO
    assert (order / "training_hgrl_planner.png").stat().st_size > 1000
    log = pd.read_csv(project / "data/logs/II-p1.0-hgrl/s0.csv")
    assert curves["II-p1.0-hgrl-s0"]["reward"] == pytest.approx(log["charts/mean_reward"].iloc[-1])
    shown = json.loads(dvc(project, "metrics", "show", "--json").stdout)
    assert "II-p1.0-wang-s0" in json.dumps(shown) and "data/results/curves/metrics.json" in json.dumps(shown)
    assert "data/results/curves/plots/metrics/II-p1.0-hgrl-s0/reward.tsv" in plots
    (training,) = plots["training_reward"]
    runs = {r["run"] for r in training["content"]["data"]["values"]}
    learned = ("hgrl", "wang", "yan", "drl")
    assert runs == {f"II-p1.0-{m}-s0" for m in learned}

    # A fresh clone (no DVC cache, no training state) re-runs nothing: every output is in git, the
    # traces too (their bytes depend on the CPU's kernels), the recordings (.rrd) are not. (So the
    # project was up to date: a stale stage would run in the clone.)
    name = "data/recordings/II-p1.0-hgrl-s0-d900-s101"
    run(project, "git", "add", "-A")
    run(project, "git", "commit", "-qm", "results")
    assert run(project, "git", "ls-files", "data/recordings").stdout.split() == [f"{name}.mcap"]
    fresh = project.parent / "fresh"
    run(project.parent, "git", "clone", "-q", str(project), str(fresh))
    assert stages_run(dvc(fresh, "repro", "dvc.yaml", ROBUSTNESS, YAN, VARIANTS, ORDER).stdout) == []
    # the recordings beside the committed traces, which stay as they are
    committed = (fresh / f"{name}.mcap").read_bytes()
    run(fresh, sys.executable, "-m", "pipeline.record", "--rrd-only")
    assert (fresh / f"{name}.rrd").stat().st_size > 10_000 and (fresh / f"{name}.mcap").read_bytes() == committed
    assert "up to date" in dvc(fresh, "status").stdout
    assert run(fresh, "git", "status", "--porcelain").stdout == ""
    trace = trace_reader.read_trace(project / "data" / "recordings" / "II-p1.0-hgrl-s0-d900-s101.mcap")
    recorded = rows[(rows["seed"] == 101) & (rows["train_seed"] == 0)]
    assert len(trace) == int(recorded["decisions"].iloc[0])
    assert (project / "data" / "recordings" / "II-p1.0-hgrl-s0-d900-s101.rrd").stat().st_size > 10_000

    # A reward weight is read by the trainings and evaluations, not by scenarios or tables' inputs.
    write_params(project, {"reward": {"w_v": 0.5}})
    dry = set(stages_run(dvc(project, "repro", "--dry", "dvc.yaml", VARIANTS).stdout))
    assert "scenarios" not in dry
    assert {"train_hgrl@II-1.0", "train_wang@II-1.0", "train_yan@II", "train_ablation@drl"} <= dry
    assert f"{VARIANTS}:train_team@II" in dry
    diff = dvc(project, "params", "diff").stdout
    assert "reward.w_v" in diff and "0.3" in diff and "0.5" in diff

    # One cell's diff: the experiment runs that cell's trainings and evaluation only, and `dvc metrics
    # diff` reads the cell's metrics file, old (committed) against new (the experiment's rows).
    run(project, "git", "checkout", "params.yaml")
    cell_file = "data/metrics/II-p1.0-hgrl.json"
    committed = json.loads((project / cell_file).read_text())
    assert committed == tables.flat_metrics(rows)  # the stage's metrics are the tables' values of its rows
    done = dvc(project, "exp", "run", "-S", "reward.w_v=0.5", "evaluate_hgrl@II-1.0")
    assert set(stages_run(done.stdout)) == {"train_hgrl@II-1.0", "evaluate_hgrl@II-1.0"}
    new_rows = pd.read_csv(project / "data" / "eval" / "II-p1.0-hgrl.csv")
    cell = json.loads(dvc(project, "metrics", "diff", "--all", "--json").stdout)[cell_file]
    key = "II_p1p0_d900_hgrl_travel_time_s"
    assert cell[key]["old"] == committed[key]
    assert cell[key]["new"] == tables.flat_metrics(new_rows)[key] == json.loads((project / cell_file).read_text())[key]
    assert sorted(cell) == sorted(committed)  # every tracked metric of the cell


def test_record_stage_clears_only_the_recordings_of_an_earlier_run(tmp_path):
    """DVC keeps `data/recordings` while the stage runs (persist): the stage removes an earlier
    selection's recordings, traces and unfinished files itself, and nothing else."""
    from pipeline.record import clear_recordings

    for name in ("old.rrd", "old.mcap", ".new.rrd.partial", "notes.txt"):
        (tmp_path / name).write_text("x")
    (tmp_path / "sub.rrd").mkdir()
    clear_recordings(tmp_path)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["notes.txt", "sub.rrd"]
    clear_recordings(tmp_path / "missing")  # a first run: no folder yet


def test_bad_parameter_fails_the_first_stage_clearly(project):
    write_params(project, {**REDUCED, "ppo": {**REDUCED["ppo"], "learning_rate": -1.0}})
    done = dvc(project, "repro", check=False)
    assert done.returncode != 0
    assert len(stages_run(done.stdout)) == 1  # every stage reads the whole params: the first one DVC runs stops
    assert "ppo.learning_rate" in done.stderr + done.stdout
    assert not (project / "data" / "scenarios" / "routes").exists()


TOY_STAGE = """\
stages:
  square:
    cmd: python square.py
    deps: [square.py]
    params: [w]
    metrics:
      - out.json:
          cache: false
"""


TOY_SCRIPT = """\
import json, time, yaml
w = yaml.safe_load(open("params.yaml"))["w"]
time.sleep(2)  # both workers hold an experiment at once
json.dump({"w2": w * w}, open("out.json", "w"))
"""


def test_queued_experiments_run_in_parallel_without_clobbering_each_other(tmp_path):
    """A sweep on DVC's queue, as docs/scale-out.md runs one: two experiments of a one-stage
    project, queued with different params and run by two workers at once (`dvc queue start -j
    2`), each in its own workspace copy; `dvc exp show` lists both, each with its own param and
    the output of that param."""
    repo = tmp_path / "toy"
    repo.mkdir()
    run(repo, "git", "init", "-q")
    dvc(repo, "init", "-q")
    (repo / "params.yaml").write_text("w: 1\n")
    (repo / "dvc.yaml").write_text(TOY_STAGE)
    (repo / "square.py").write_text(TOY_SCRIPT)
    run(repo, "git", "add", "-A")
    run(repo, "git", "commit", "-qm", "toy")
    for name, w in (("low", "3"), ("high", "7")):
        dvc(repo, "exp", "run", "--queue", "-S", f"w={w}", "-n", name)
    dvc(repo, "queue", "start", "-j", "2")
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline:
        status = dvc(repo, "queue", "status").stdout
        if "Running" not in status and "Queued" not in status:
            break
        time.sleep(1)
    assert status.count("Success") == 2, status
    shown = json.loads(dvc(repo, "exp", "show", "--json").stdout)
    revs = {r["name"]: r for c in shown for e in c.get("experiments") or [] for r in e["revs"]}
    assert set(revs) == {"low", "high"}
    for name, exp in revs.items():
        w = exp["data"]["params"]["params.yaml"]["data"]["w"]
        assert w == {"low": 3, "high": 7}[name]
        out = json.loads(run(repo, "git", "show", f"{exp['rev']}:out.json").stdout)
        assert out == {"w2": w * w} == exp["data"]["metrics"]["out.json"]["data"]
    assert (repo / "params.yaml").read_text() == "w: 1\n" and not (repo / "out.json").exists()  # the workspace


def test_train_stage_overlaps_seeds_only_where_the_update_leaves_a_core_idle():
    from pipeline.train import OVERLAP_FROM, default_jobs

    cfg = config.load(ROOT / "params.yaml")
    assert default_jobs(cfg, "hgrl") == default_jobs(cfg, "yan") == default_jobs(cfg, "wang") == 3
    assert default_jobs(cfg.replace("wang", torch_threads=2), "wang") == 1  # its update uses both cores
    assert default_jobs(cfg.replace("wang", max_iterations=OVERLAP_FROM - 1), "wang") == 1
    assert default_jobs(cfg.replace("ppo", max_iterations=OVERLAP_FROM - 1), "hgrl") == 1  # compilation dominates
    assert default_jobs(cfg.replace("runtime", backend="ray"), "hgrl") == 1
