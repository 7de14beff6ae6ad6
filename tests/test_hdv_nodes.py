"""HDVs as a second node type of the graph (graph.hdv_nodes, the hgrl_hdv variant): off by
default, on a real episode the HDVs near the junction become nodes that send edges to the CAVs,
and the variant trains, loads under the default params and drives with them."""

from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import numpy as np
import pytest
from mcap.reader import make_reader

from hgrl import checkpoint, config
from hgrl.config import ConfigError
from hgrl.controllers import make_controller
from hgrl.env.core import IntersectionEnv
from hgrl.env.features import obs_dim
from hgrl.env.state import GO
from hgrl.episode import run_episode
from hgrl.graph import CONF, COOP, build_graph
from hgrl.learn.train import train
from hgrl.recording.recorder import EpisodeRecorder

pytestmark = pytest.mark.xdist_group("hdv_nodes")  # one worker: the module's traced episode, once

ROOT = Path(__file__).resolve().parent.parent


def _steps(cfg, build, out_dir, steps=40):
    """Every agent always Go at I, 900 veh/h, penetration 0.5: per step the graph input without
    and with HDV nodes, and the snapshot."""
    env = IntersectionEnv(cfg, build(intersection="I", demand=900, penetration=0.5, seed=3), out_dir)
    trace = []
    try:
        env.reset()
        for _ in range(steps):
            if env.done:
                break
            trace.append((env.graph_input(), env.graph_input(hdv_nodes=True), env.snapshot, env.conflicts))
            env.step(dict.fromkeys(env.agents, GO))
    finally:
        env.close()
    return trace


@pytest.fixture(scope="module")
def trace(cfg, build, tmp_path_factory):
    return _steps(cfg, build, tmp_path_factory.mktemp("sumo"))


def test_hdv_nodes_follow_the_cav_nodes_with_a_type_column(cfg, trace):
    near = cfg.graph.node_range_m
    seen = 0
    for plain, with_hdv, snap, _ in trace:
        n = len(plain.ids)
        # the CAV part is the default graph input, plus a 0 in the type column
        assert with_hdv.ids[:n] == plain.ids and with_hdv.agent[:n].tolist() == plain.agent.tolist()
        assert np.array_equal(with_hdv.features[:n, :-1], plain.features)
        assert with_hdv.features.shape[1] == plain.features.shape[1] + 1
        assert (with_hdv.features[:n, -1] == 0).all()
        hdvs = with_hdv.ids[n:]
        expected = sorted(
            v for v, st in snap.vehicles.items() if not st.is_cav and (st.in_box or (st.inbound and st.dist_m <= near))
        )
        assert list(hdvs) == expected
        assert (with_hdv.features[n:, -1] == 1).all() and not with_hdv.agent[n:].any()
        assert all(snap.vehicles[v].movement == m for v, m in zip(hdvs, with_hdv.movements[n:], strict=True))
        seen += len(hdvs)
    assert seen > 20  # the episode has HDVs near the junction to see


def test_hdvs_send_conflict_and_cooperative_edges_to_the_cavs(cfg, trace):
    to_cav = {COOP: 0, CONF: 0}
    for plain, with_hdv, _, conflicts in trace:
        arrays = build_graph(with_hdv, conflicts, cfg.graph.rho_c_m).arrays()
        n_cav = len(plain.ids)
        for rel in to_cav:
            src, dst = arrays[f"{rel}.edge_index"]
            to_cav[rel] += int(((src >= n_cav) & (dst < n_cav)).sum())
    assert to_cav[COOP] > 0 and to_cav[CONF] > 0


def test_the_default_params_hold_no_hdv_keys_and_bad_rates_are_refused(cfg):
    d = cfg.to_dict()
    assert "hdv" not in d and "hdv_nodes" not in d["graph"]  # the paper's checkpoints keep their bytes
    on = cfg.replace("graph", hdv_nodes=True)
    assert on.to_dict()["graph"]["hdv_nodes"] is True and config.from_dict(on.to_dict()) == on
    with pytest.raises(ConfigError, match=r"hdv.penetrations.*no HDV"):
        cfg.replace("hdv", penetrations=(0.7, 1.0))


def test_hgrl_hdv_trains_and_drives_with_hdv_nodes_under_the_default_params(cfg, tmp_path):
    tiny = cfg.replace(
        "ppo", max_iterations=1, workers=0, episodes_per_update=1, horizon_s=40.0, update_epochs=1, compile=False
    )  # uncompiled: one update, where compiling would take longer than the update
    out = tmp_path / "I-p0.5-hgrl_hdv"
    payload = train(tiny, "I", 0.5, "hgrl_hdv", 0, out, scenario_dir=tmp_path / "scn", log=lambda s: None)
    meta = payload["meta"]
    assert meta["config"]["graph"]["hdv_nodes"] is True
    assert meta["obs_dim"] == obs_dim(12) + 1  # Intersection I: 12 movements, and the type column
    policy = checkpoint.load_policy(out)
    assert policy["meta"]["obs_dim"] == meta["obs_dim"]
    # evaluated under the default params (hdv_nodes off): the policy still sees the HDVs
    assert not cfg.graph.hdv_nodes
    controller = make_controller(cfg, "hgrl_hdv", out, "I", tmp_path / "scn")
    sizes = []

    class Watch:
        def begin(self, env, controller, scn):
            pass

        def step(self, env, result, controller):
            inp = controller.last["input"]
            sizes.append((len(inp.ids), int(inp.features[:, -1].sum())))

        def end(self, row):
            pass

        def abort(self):
            pass

    row, _ = run_episode(cfg, controller, "I", 900.0, 0.5, 100, scenario_dir=tmp_path / "scn", observer=Watch())
    assert row["controller"] == "hgrl_hdv" and row["travel_time_s"] > 0
    assert sum(h for _, h in sizes) > 0  # some steps' graphs hold HDV nodes
    # its trace marks the HDV nodes, and their edges reach the CAVs
    trace = tmp_path / "hdv.mcap"
    observer = EpisodeRecorder(cfg, mcap=trace)
    run_episode(cfg, controller, "I", 900.0, 0.5, 100, scenario_dir=tmp_path / "scn", observer=observer)
    schema = json.loads((ROOT / "hgrl/schemas/graph.json").read_text())
    hdv_edges = 0
    with open(trace, "rb") as f:
        for _, _, message in make_reader(f).iter_messages(topics=["/graph"]):
            graph = json.loads(message.data)
            jsonschema.validate(graph, schema)
            nodes = graph["nodes"]
            hdvs = {v for v, h in zip(nodes["id"], nodes["hdv"], strict=True) if h}
            assert not hdvs & {v for v, a in zip(nodes["id"], nodes["agent"], strict=True) if a}
            conflict = graph["edges"].get("conflict", {"source": []})
            hdv_edges += sum(s in hdvs for s in conflict["source"])
    assert hdv_edges > 0
