"""Networks on a two-junction corridor: the generated network and its demand, bad input, the
resolver's invariant at both junctions, one shared policy acting at both (batched exactly as each
junction alone), the green wave, the result row, and a network training killed and resumed."""

from __future__ import annotations

import itertools
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import sumolib
import torch
import yaml

from hgrl import checkpoint, config, conflicts, scenario
from hgrl.config import ConfigError
from hgrl.env.state import GO
from hgrl.graph import build_graph, collate
from hgrl.model import ActorCritic, ModelDims
from hgrl.network import scenario as ns
from hgrl.network import study
from hgrl.network.env import NetworkEnv, split_agent
from hgrl.network.episode import NetworkPolicy, NetworkResolver, run_network_episode
from hgrl.network.learn import junction_obs_dim, train_network
from hgrl.scenario import sumo_binary
from hgrl.sim import Simulation
from tests.conftest import kill_after_first_update

pytestmark = pytest.mark.xdist_group("network")

ROOT = Path(__file__).resolve().parent.parent
PAIR = {
    "layout": "grid",
    "rows": 1,
    "cols": 2,
    "link_m": 200.0,
    "demand_vph": [900.0],
    "turning_ratios": {"R": 0.2, "S": 0.6, "L": 0.2},
}


def _params(tmp_path: Path, **networks) -> Path:
    """params.yaml with the given scenario.networks (and a study of them), written to tmp_path."""
    data = yaml.safe_load((ROOT / "params.yaml").read_text())
    data["scenario"]["networks"] = networks
    data["network_study"] = {**data["network_study"], "networks": list(networks), "recording": None}
    path = tmp_path / "params.yaml"
    path.write_text(yaml.safe_dump(data, sort_keys=False))
    return path


@pytest.fixture(scope="module")
def pair_cfg() -> config.Config:
    cfg = config.load(ROOT / "params.yaml")
    cfg = cfg.replace("episode", horizon_s=120.0, warmup_s=10.0, drain_max_s=120.0)
    cfg = cfg.replace("network_study", networks=(), recording=None)  # a study of the pair only
    cfg = cfg.replace("scenario", networks={"pair": config.NetworkConfig(**PAIR)})
    return cfg.replace("network_study", networks=("pair",))


@pytest.fixture(scope="module")
def pair(pair_cfg, tmp_path_factory):
    out = tmp_path_factory.mktemp("pair")
    scn, net = ns.build(pair_cfg, "pair", 900.0, 1.0, 0, out_dir=out)
    return scn, net, out


def test_every_junction_is_intersection_I(pair_cfg, pair):
    scn, net, out = pair
    assert net.junctions == ("A0", "B0")
    i_net = scenario.build_network(pair_cfg, "I", False, out)
    i_moves = scenario.movements(i_net)
    i_cmap = conflicts.conflict_map(conflicts.derived_relation(i_net), [m.name for m in i_moves])
    derived = ns.conflict_maps(pair_cfg.replace("env", conflict_source="derived"), net)
    for j in net.junctions:
        # I's twelve movements on I's link indices (so I's signal plan applies), one lane each
        assert [(m.name, m.link_index, m.in_lane) for m in net.movements[j]] == [
            (m.name, m.link_index, m.in_lane) for m in i_moves
        ]
        assert derived[j] == i_cmap  # SUMO's foes at each junction are Intersection I's
    sumo_net = sumolib.net.readNet(str(net.net_file))
    assert sumo_net.getEdge("A0-B0").getLength() == pytest.approx(170.0, abs=0.05)  # 200 m less two 15 m cuts
    assert sumo_net.getEdge("A0W-A0").getLength() == pytest.approx(100.0, abs=0.05)  # I's approach
    assert len(net.entrances) == 6 and "A0-B0" not in net.entrances


def test_demand_is_seeded_and_penetration_keeps_the_routes(pair_cfg, pair, tmp_path):
    scn, net, _ = pair
    again, _ = ns.build(pair_cfg, "pair", 900.0, 1.0, 0, out_dir=tmp_path)
    assert again.route_file.read_bytes() == scn.route_file.read_bytes()
    low, _ = ns.build(pair_cfg, "pair", 900.0, 0.5, 0, out_dir=tmp_path)
    full = ns.route_file_vehicles(net, scn.route_file)
    half = ns.route_file_vehicles(net, low.route_file)
    assert ns.route_file_routes(low.route_file) == ns.route_file_routes(scn.route_file)
    assert {v for v, (cav, _) in half.items() if cav} < {v for v, (cav, _) in full.items() if cav}
    crossing_both = [v for v, (_, moves) in full.items() if len(moves) == 2]
    assert len(crossing_both) > 20  # routes cross both junctions
    other, _ = ns.build(pair_cfg, "pair", 900.0, 1.0, 1, out_dir=tmp_path)
    assert other.route_file.read_bytes() != scn.route_file.read_bytes()


def test_netconvert_runs_once_per_process_and_inputs(pair_cfg, tmp_path):
    net_file = ns.build_network(pair_cfg, "pair", tmp_path).net_file
    built = net_file.read_bytes(), net_file.stat().st_mtime_ns
    ns.build_network(pair_cfg, "pair", tmp_path)  # the same inputs: the file is not rewritten
    assert (net_file.read_bytes(), net_file.stat().st_mtime_ns) == built
    net_file.write_text("spoilt")  # touched since: built again, to the same bytes
    ns.build_network(pair_cfg, "pair", tmp_path)
    assert net_file.read_bytes() == built[0]
    longer = pair_cfg.replace("scenario", networks={"pair": config.NetworkConfig(**{**PAIR, "link_m": 250.0})})
    ns.build_network(longer, "pair", tmp_path)  # other inputs, the same file: built again
    assert sumolib.net.readNet(str(net_file)).getEdge("A0-B0").getLength() == pytest.approx(220.0, abs=0.05)


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"junctions": ["A0", "Z9"]}, "scenario.networks.user.junctions: no junction 'Z9'"),
        ({"junctions": ["A0", "A0W"]}, "scenario.networks.user.junctions: junction 'A0W' has no conflicting movements"),
        (
            {"entrances": ["A0W-A0", "A0-B0"]},
            "scenario.networks.user.entrances: edge 'A0-B0' is not a boundary entrance",
        ),
        ({"entrances": ["A0W-A0", "nope"]}, "scenario.networks.user.entrances: no edge 'nope'"),
    ],
)
def test_bad_user_network_exits_2_naming_the_key(pair, tmp_path, capsys, change, message):
    from hgrl.cli import network as cli

    scn, net, _ = pair
    user = {"layout": "file", "net_file": str(net.net_file), "junctions": ["A0", "B0"], "entrances": ["A0W-A0"]}
    user.update(demand_vph=[600.0], turning_ratios={"R": 0.2, "S": 0.6, "L": 0.2}, **change)
    params = _params(tmp_path, user=user)
    assert cli.main(["show", "--network", "user", "--params", str(params), "--out-dir", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert len(err.splitlines()) == 1 and message in err


def test_a_link_shorter_than_the_control_zone_exits_2(tmp_path, capsys):
    from hgrl.cli import network as cli

    params = _params(tmp_path, short={**PAIR, "link_m": 55.0})  # 55 m less two 15 m cuts: 25 m < 30 m
    assert cli.main(["show", "--network", "short", "--params", str(params), "--out-dir", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error: scenario.networks.short.link_m: the link") and "control zone" in err


def test_a_layout_missing_its_keys_is_refused(pair_cfg):
    with pytest.raises(ConfigError, match="scenario.networks.x.link_m: missing key"):
        config.from_dict(
            {
                **pair_cfg.to_dict(),
                "scenario": {
                    **pair_cfg.to_dict()["scenario"],
                    "networks": {"x": {k: v for k, v in PAIR.items() if k != "link_m"}},
                },
            }
        )


def _conflicting_in_box(view) -> list[tuple[str, str]]:
    box = {st.movement for st in view.state.snapshot.vehicles.values() if st.in_box}
    return [(a, b) for a, b in itertools.combinations(sorted(box), 2) if b in view.conflicts[a]]


def test_the_resolver_keeps_each_junction_apart_when_everyone_goes(pair_cfg, pair, tmp_path):
    scn, net, _ = pair
    env = NetworkEnv(pair_cfg, scn, net, tmp_path / "sumo")
    env.reset()
    violations, agents_at, overrides = [], {"A0": 0, "B0": 0}, 0
    while not env.done:
        for a in env.agents:
            agents_at[split_agent(a)[1]] += 1
        _, _, _, _, infos = env.step(dict.fromkeys(env.agents, GO))
        overrides += sum(1 for i in infos.values() if i.get("override"))
        for v in env.views:
            violations += _conflicting_in_box(v)
    env.close()
    assert violations == []
    assert min(agents_at.values()) > 100  # both junctions had agents throughout
    assert overrides == env.counters()["overrides"] > 0  # and their resolvers acted
    assert env.counters()["locked_up"] == 0


def test_a_decision_reads_what_a_subscription_of_every_variable_reads(pair_cfg, pair, tmp_path, monkeypatch):
    """The reader subscribes the step variables and reads the rest at decision steps only; here
    every vehicle is subscribed to every variable as well, and each decision step's snapshot of
    every junction must hold exactly what those subscriptions returned."""
    import hgrl.network.env as network_env
    from hgrl.sim import DECISION_VARS, STEP_VARS

    monkeypatch.setattr(network_env, "STEP_VARS", STEP_VARS + DECISION_VARS)
    acc, xy, angle, wait, acc_wait = DECISION_VARS
    scn, net, _ = pair
    env = NetworkEnv(pair_cfg, scn, net, tmp_path / "sumo")
    env.reset()
    checked = 0
    while not env.done:
        results = env.sim.fast.results()
        for v in env.views:
            snap = v.state.snapshot
            assert snap.queue_veh is not None  # a decision is made on it: complete
            cx, cy = v.centre
            for vid, st in snap.vehicles.items():
                d = results[vid]
                assert (st.x_m, st.y_m) == (d[xy][0] - cx, d[xy][1] - cy)
                assert (st.acc_mps2, st.waiting_s, st.accumulated_waiting_s, st.heading_deg) == (
                    d[acc],
                    d[wait],
                    d[acc_wait],
                    d[angle],
                )
                checked += 1
        env.step(dict.fromkeys(env.agents, GO))
    env.close()
    assert checked > 1000


def test_one_policy_acts_at_both_junctions_batched_as_each_alone(pair_cfg, pair, tmp_path):
    scn, net, _ = pair
    torch.manual_seed(0)
    model = ActorCritic("hgrl", ModelDims.from_config(pair_cfg, junction_obs_dim(pair_cfg, "pair", tmp_path)))
    policy = NetworkPolicy(model, "hgrl")
    env = NetworkEnv(pair_cfg, scn, net, tmp_path / "sumo")
    env.reset()
    both = 0
    while not env.done:
        actions = policy.act(env)
        assert set(actions) == set(env.agents)
        inputs = env.graph_inputs()
        if len(inputs) == 2:
            both += 1
            alone = []
            for v, inp in inputs:
                g = build_graph(inp, v.conflicts, pair_cfg.graph.rho_c_m).arrays()
                with torch.no_grad():
                    logits, _, _ = model(collate([g]))
                alone.append(torch.softmax(logits, -1)[:, 1])
            torch.testing.assert_close(policy.last["go_prob"], torch.cat(alone), atol=1e-6, rtol=0)
        env.step(actions)
    env.close()
    assert both > 20


def test_the_green_wave_offsets_each_junction_by_a_link(pair_cfg, tmp_path):
    scn, net = ns.build(pair_cfg, "pair", 600.0, 1.0, 0, signalized=True, green_wave=True, out_dir=tmp_path)
    sim = Simulation([sumo_binary("sumo"), "-n", str(net.net_file), "--no-step-log", "true", "--end", "300"])
    try:
        starts: dict[str, list[float]] = {"A0": [], "B0": []}
        last = {}
        for _ in range(600):
            sim.step()
            t = sim.time_s()
            for j in starts:
                phase = sim.trafficlight.getPhase(j)
                if j in last and last[j] != phase and phase == 6:  # the W approach's green begins
                    starts[j].append(t)
                last[j] = phase
    finally:
        sim.close()
    assert starts["A0"] and starts["B0"]
    cycle = 4 * (pair_cfg.tl.green_s + pair_cfg.tl.yellow_s)
    lag = (starts["B0"][0] - starts["A0"][0]) % cycle
    assert lag == pytest.approx(200.0 / 13.89, abs=1.0)


def test_the_episode_row_is_seeded_and_has_every_junction(pair_cfg, tmp_path):
    rows = [
        run_network_episode(pair_cfg, NetworkResolver(), "pair", 900.0, 1.0, 0, scenario_dir=tmp_path)[0]
        for _ in range(2)
    ]
    assert rows[0] == rows[1]
    row = rows[0]
    for j in ("A0", "B0"):
        assert row[f"{j}.decisions"] > 0 and row[f"{j}.collisions"] == 0 and f"{j}.ttc_conflicts" in row
    assert row["decisions"] == row["A0.decisions"] + row["B0.decisions"]
    assert row["n_unfinished"] == 0 and row["collisions"] == 0
    assert 0 < row["stops_per_vehicle"] < 3 and row["throughput_vph"] > 0 and row["delay_s"] > 0


def test_the_network_table_pairs_rows_with_the_resolver(pair_cfg, tmp_path):
    cfg = pair_cfg.replace("eval", seeds=(100, 101))
    jobs = [j for r in ("resolver", "notl") for j in study.jobs_of(cfg, "pair", r, tmp_path, tmp_path, (1.0,))]
    rows = study.evaluate(jobs, tmp_path / "scn", workers=2, log=lambda s: None)
    cells = study.network_table(rows, study.study_rows(cfg))
    assert list(cells["controller"]) == ["notl", "resolver"]  # the study's order
    resolver = cells[cells["controller"] == "resolver"].iloc[0]
    notl = cells[cells["controller"] == "notl"].iloc[0]
    assert np.isnan(resolver["travel_time_s_vs_resolver"])
    paired = (
        rows[rows.controller == "notl"].set_index("seed")["travel_time_s"]
        - rows[rows.controller == "resolver"].set_index("seed")["travel_time_s"]
    )
    assert notl["travel_time_s_vs_resolver"] == pytest.approx(paired.mean())  # IQM of two = their mean
    text = study.to_markdown(cells)
    assert "## pair, 900 veh/h per entrance, CAV penetration 1" in text and "| NoTL |" in text


def test_a_run_holds_its_network_and_no_study(pair_cfg):
    d = pair_cfg.for_site("pair").to_dict()
    assert list(d["scenario"]["networks"]) == ["pair"] and "network_study" not in d
    single = pair_cfg.for_site("I").to_dict()
    assert "networks" not in single["scenario"]  # an intersection's run: the paper layout's bytes


def _tiny(pair_cfg, tmp_path, workers: int = 2, compile: bool = True) -> tuple[config.Config, Path]:
    cfg = pair_cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace("ppo", max_iterations=2, workers=workers, episodes_per_update=2, horizon_s=40.0)
    cfg = cfg.replace("ppo", update_epochs=2, minibatches=2, compile=compile)
    cfg = cfg.replace("train", min_updates=2).replace("wang", epsilon_updates=2)
    path = tmp_path / "params.yaml"
    data = cfg.to_dict()
    data["network_study"] = {"networks": ["pair"], "penetrations": [1.0]}
    path.write_text(yaml.safe_dump(data))
    return cfg, path


def test_a_killed_network_training_resumes_identically(pair_cfg, tmp_path):
    """The uninterrupted run rolls out in two worker processes; the killed and resumed one in its
    own process (`ppo.workers` 0, its params file): where the episodes run changes nothing. Eager
    (`ppo.compile` off), as tests/test_train.py's killed run: the compiled path is test_ppo's."""
    cfg, params = _tiny(pair_cfg, tmp_path, workers=0, compile=False)
    reference = tmp_path / "uninterrupted"
    train_network(cfg.replace("ppo", workers=2), "pair", 1.0, 0, reference, tmp_path / "scn", log=lambda s: None)
    out = tmp_path / "killed"
    cmd = [sys.executable, "-m", "hgrl.cli.network", "train", "--network", "pair", "--penetration", "1.0"]
    cmd += ["--seed", "0", "--out", str(out), "--params", str(params), "--scenario-dir", str(tmp_path / "scn2")]
    proc = subprocess.Popen(
        cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, start_new_session=True
    )
    kill_after_first_update(proc, out)
    partial = checkpoint.load(out)
    assert partial["iteration"] == 1 and not partial["complete"]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "resuming after update 1 of at most 2" in done.stdout
    pd.testing.assert_frame_equal(pd.read_csv(out / checkpoint.LOG_FILE), pd.read_csv(reference / checkpoint.LOG_FILE))
    resumed, uninterrupted = checkpoint.load(out)["learner"]["model"], checkpoint.load(reference)["learner"]["model"]
    assert all(torch.equal(resumed[k], uninterrupted[k]) for k in uninterrupted)
    assert checkpoint.load(out)["meta"]["intersection"] == "pair"


def test_a_recorded_network_episode_verifies_and_a_failed_one_leaves_nothing(pair_cfg, tmp_path):
    from hgrl.recording.network_log import NetworkRecorder

    torch.manual_seed(0)
    model = ActorCritic("hgrl", ModelDims.from_config(pair_cfg, junction_obs_dim(pair_cfg, "pair", tmp_path)))
    cfg = pair_cfg.replace("episode", horizon_s=40.0, drain_max_s=40.0)
    out = tmp_path / "rec" / "pair.rrd"
    row, _ = run_network_episode(
        cfg,
        NetworkPolicy(model, "hgrl"),
        "pair",
        900.0,
        1.0,
        0,
        scenario_dir=tmp_path,
        observer=NetworkRecorder(out, {"controller": "hgrl"}),
    )
    assert out.stat().st_size > 10_000 and row["decisions"] > 0
    done = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(out)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert list(out.parent.iterdir()) == [out]  # no partial file left

    class Failing(NetworkPolicy):
        def act(self, env):
            if env.time_s > 20:
                raise RuntimeError("controller failed")
            return super().act(env)

    failed = tmp_path / "rec2" / "pair.rrd"
    with pytest.raises(RuntimeError, match="controller failed"):
        run_network_episode(
            cfg,
            Failing(model, "hgrl"),
            "pair",
            900.0,
            1.0,
            0,
            scenario_dir=tmp_path,
            observer=NetworkRecorder(failed, {}),
        )
    assert not failed.exists() and list(failed.parent.iterdir()) == []


@pytest.mark.filterwarnings("error")  # the API test reports most mistakes as warnings
def test_the_network_env_keeps_the_pettingzoo_api(pair_cfg, tmp_path):
    from pettingzoo.test import parallel_api_test

    scn, net = ns.build(pair_cfg, "pair", 600.0, 0.5, 1, out_dir=tmp_path)
    env = NetworkEnv(pair_cfg, scn, net, tmp_path / "sumo")
    env.action_space("any").seed(0)
    parallel_api_test(env, num_cycles=300)
    env.close()


def test_bench_network_measures_each_grid(pair_cfg):
    from hgrl.cli.bench import bench_network

    rows = bench_network(pair_cfg, [(1, 1), (1, 2)], 600.0, 0, 30.0)
    assert [r["junctions"] for r in rows] == [1, 2]
    assert rows[1]["vehicles"] > rows[0]["vehicles"] > 0
    for r in rows:
        assert r["raw_sim_s_per_s"] > 0 and r["env_sim_s_per_s"] > 0 and r["decisions"] > 0 and r["env_rss_mb"] > 0


def test_the_record_stage_reproduces_its_committed_episode(tmp_path):
    """The network_record stage's command on the committed policies: the episode's JSON is the
    committed one (so a clone need not rebuild it), the recording verifies, an earlier run's files go."""
    committed = sorted((ROOT / "data/network/recordings").glob("*.json"))
    assert len(committed) == 1
    out = tmp_path / "recordings"
    out.mkdir()
    (out / "stale.rrd").write_text("an earlier run's")
    cmd = [sys.executable, "-m", "pipeline.network", "record", "--scenarios", "data/network/scenarios"]
    cmd += ["--policies", "data/network/policies", "--out", str(out)]
    done = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    written = out / committed[0].name
    assert sorted(f.name for f in out.iterdir()) == sorted([written.name, written.with_suffix(".rrd").name])
    assert written.read_text() == committed[0].read_text()
    assert json.loads(written.read_text())["row"]["decisions"] > 0
    verify = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(written.with_suffix(".rrd"))])
    assert verify.returncode == 0


def test_wang_trains_on_the_network_one_q_network_at_both_junctions(pair_cfg, tmp_path):
    from hgrl.network.learn import TRAINED, NetworkWangCollector

    cfg = _tiny(pair_cfg, tmp_path)[0].replace("wang", max_iterations=2)
    with pytest.raises(ConfigError, match="--method: 'yan' is not trained on a network"):
        train_network(cfg, "pair", 1.0, 0, tmp_path / "yan", tmp_path / "scn", log=lambda s: None, method="yan")
    out = tmp_path / "wang"
    payload = train_network(cfg, "pair", 1.0, 0, out, tmp_path / "scn", log=lambda s: None, method="wang")
    assert set(TRAINED) == {"hgrl", "wang"}
    assert (
        payload["iteration"] == 2 and payload["meta"]["method"] == "wang" and payload["meta"]["intersection"] == "pair"
    )
    assert all(r["global_step"] > 0 for r in payload["log"])
    # the trained Q-network as the row "Wang (trained on the network)": one network at both junctions
    job = study.NetworkJob(cfg, "wang", "pair", 900.0, 1.0, 0, out / checkpoint.POLICY_FILE, "pair", 0)
    controller = study.controller_of(job, tmp_path / "scn")
    assert isinstance(controller, study.NetworkWang)
    row, _ = run_network_episode(cfg, controller, "pair", 900.0, 1.0, 0, scenario_dir=tmp_path / "scn")
    assert row["A0.decisions"] > 0 and row["B0.decisions"] > 0 and row["collisions"] == 0
    # its collector: one transition per agent and step at every junction, seeded
    runs = []
    for _ in range(2):
        collector = NetworkWangCollector(controller.net, 0.5, 7)
        again, _ = run_network_episode(cfg, collector, "pair", 900.0, 1.0, 0, scenario_dir=tmp_path / "scn")
        runs.append(collector)
    assert len(runs[0].transitions) == again["decisions"] == again["A0.decisions"] + again["B0.decisions"]
    assert [t[1] for t in runs[0].transitions] == [t[1] for t in runs[1].transitions]
    assert {t[1] for t in runs[0].transitions} == {0, 1}  # epsilon 0.5 explores both actions


@pytest.mark.parametrize("method", ["hgrl", "wang"])
def test_a_policy_trained_on_i_acts_zero_shot_at_every_junction(pair_cfg, method, tmp_path):
    """The study's zero-shot rows: a committed Intersection-I policy (data/policies/I-p1.0-<method>)
    drives both junctions of the pair unchanged; its row is seeded, decided at both junctions, and
    pairs with the resolver's by seed in the network table."""
    cfg = pair_cfg.replace("eval", seeds=(100,)).replace("train", seeds=(0,))
    row = f"{method}_zero_shot"
    (job,) = study.jobs_of(cfg, "pair", row, tmp_path, ROOT / "data/policies", (1.0,))
    assert job.policy == ROOT / f"data/policies/I-p1.0-{method}/s0.pt" and job.trained_on == "I"
    jobs = [job, *study.jobs_of(cfg, "pair", "resolver", tmp_path, tmp_path, (1.0,))]
    rows = study.evaluate(jobs, tmp_path / "scn", workers=1, log=lambda s: None)
    again = study.evaluate([job], tmp_path / "scn", workers=1, log=lambda s: None)
    pd.testing.assert_frame_equal(rows[rows.controller == row].reset_index(drop=True), again)
    zero_shot = rows[rows.controller == row].iloc[0]
    assert zero_shot["train_seed"] == 0 and zero_shot["n_unfinished"] == 0
    assert min(zero_shot["A0.decisions"], zero_shot["B0.decisions"]) > 50  # it decided at both junctions
    cells = study.network_table(rows, study.study_rows(cfg))
    label = study.LABELS[row]
    mine = cells[cells["controller"] == row].iloc[0]
    resolver = rows[rows.controller == "resolver"].iloc[0]
    assert mine["travel_time_s_vs_resolver"] == pytest.approx(zero_shot["travel_time_s"] - resolver["travel_time_s"])
    assert f"| {label} |" in study.to_markdown(cells)


def test_the_3x3_grid_is_nine_intersections_i_and_the_resolver_keeps_each_apart(pair_cfg, tmp_path):
    """The network study's grid: nine junctions, each Intersection I's movements, the inner links
    between them; every junction's resolver keeps its box free of conflicting movements."""
    grid = {**PAIR, "rows": 3, "cols": 3, "demand_vph": [600.0]}
    cfg = pair_cfg.replace("network_study", networks=())
    cfg = cfg.replace("scenario", networks={"grid3": config.NetworkConfig(**grid)})
    cfg = cfg.replace("episode", horizon_s=90.0, drain_max_s=90.0)
    scn, net = ns.build(cfg, "grid3", 600.0, 1.0, 0, out_dir=tmp_path / "grid")
    assert len(net.junctions) == len(set(net.junctions)) == 9
    i_moves = scenario.movements(scenario.build_network(cfg, "I", False, tmp_path / "i"))
    for j in net.junctions:
        assert [(m.name, m.link_index) for m in net.movements[j]] == [(m.name, m.link_index) for m in i_moves]
    assert len(net.entrances) == 12  # three per side, no inner link among them
    env = NetworkEnv(cfg, scn, net, tmp_path / "sumo")
    env.reset()
    violations, seen = [], set()
    while not env.done:
        seen |= {split_agent(a)[1] for a in env.agents}
        env.step(dict.fromkeys(env.agents, GO))
        for v in env.views:
            violations += _conflicting_in_box(v)
    env.close()
    assert violations == [] and seen == set(net.junctions)  # every junction had agents
    assert env.counters()["locked_up"] == 0
