"""The interaction graph on a hand-made snapshot (no SUMO)."""

from __future__ import annotations

import numpy as np
import pytest
import torch

from hgrl.conflicts import conflict_map, paper_relation
from hgrl.env.features import GraphInput
from hgrl.graph import CONF, COOP, HOMO, build_graph, collate

MOVES = [f"{leg}-{t}" for leg in "NESW" for t in "RSL"]
CMAP = conflict_map(paper_relation(), MOVES)


def _input():
    # a: N-S at (0, 40); b: E-S at (30, 0), 50 m from a; c: N-S at (0, 20), 20 m from a;
    # d: W-R at (-95, 0), far from everyone. N-S conflicts with E-S; right turns with nothing.
    features = np.arange(4 * 6, dtype=np.float32).reshape(4, 6)
    return GraphInput(
        ids=("a", "b", "c", "d"),
        movements=("N-S", "E-S", "N-S", "W-R"),
        xy_m=np.array([[0.0, 40.0], [30.0, 0.0], [0.0, 20.0], [-95.0, 0.0]]),
        features=features,
        agent=np.array([True, True, False, False]),
    )


def _edges(arrays, rel):
    return {(int(s), int(t)) for s, t in arrays[f"{rel}.edge_index"].T}


def test_nodes_and_features():
    g = build_graph(_input(), CMAP, rho_c_m=50.0)
    assert g.x.shape == (4, 6) and g.x.dtype == np.float32
    assert np.array_equal(g.x, np.arange(24, dtype=np.float32).reshape(4, 6))
    assert g.agent.tolist() == [True, True, False, False]


def test_cooperative_edges_within_rho_c_with_distance_values():
    data = build_graph(_input(), CMAP, rho_c_m=50.0).arrays()
    # a-b 50 m (kept: d <= rho_c), a-c 20 m, b-c sqrt(30^2 + 20^2) = 36.06 m; d is beyond 50 m of all
    assert _edges(data, COOP) == {(0, 1), (1, 0), (0, 2), (2, 0), (1, 2), (2, 1)}
    ei, attr = data[f"{COOP}.edge_index"], data[f"{COOP}.edge_attr"]
    assert attr.shape == (6, 1)
    values = {(int(s), int(t)): float(v) for (s, t), v in zip(ei.T, attr[:, 0], strict=True)}
    assert values[(0, 1)] == pytest.approx(50.0 / 50.0)
    assert values[(2, 0)] == pytest.approx(20.0 / 50.0)
    assert values[(1, 2)] == pytest.approx(np.hypot(30, 20) / 50.0)
    tighter = build_graph(_input(), CMAP, rho_c_m=30.0).arrays()
    assert _edges(tighter, COOP) == {(0, 2), (2, 0)}


def test_conflict_edges_only_between_conflicting_movements():
    g = build_graph(_input(), CMAP, rho_c_m=50.0)
    data = g.arrays()
    # N-S x E-S: a-b and c-b; a and c share a movement; d turns right
    assert _edges(data, CONF) == {(0, 1), (1, 0), (2, 1), (1, 2)}
    for (s, t), value in zip(data[f"{CONF}.edge_index"].T.tolist(), data[f"{CONF}.edge_attr"], strict=True):
        assert g.x[s, :4].tolist() == value.tolist()  # value = ego obs of the source
        assert CMAP[_input().movements[t]] >= {_input().movements[s]}
    # edges sorted by target, then source: the order both forward paths rely on
    ei = data[f"{CONF}.edge_index"]
    assert sorted(zip(ei[1], ei[0], strict=True)) == list(zip(ei[1], ei[0], strict=True))


def test_homogeneous_graph_merges_both_relations_without_values():
    data = build_graph(_input(), CMAP, rho_c_m=30.0, heterogeneous=False).arrays()
    assert _edges(data, HOMO) == {(0, 2), (2, 0), (0, 1), (1, 0), (2, 1), (1, 2)}
    assert f"{COOP}.edge_index" not in data and f"{CONF}.edge_index" not in data
    assert f"{HOMO}.edge_attr" not in data


def test_single_node_graph():
    inp = GraphInput(("a",), ("N-L",), np.zeros((1, 2)), np.ones((1, 6), np.float32), np.array([True]))
    data = build_graph(inp, CMAP, 50.0).arrays()
    assert data[f"{COOP}.edge_index"].shape == (2, 0) and data[f"{CONF}.edge_attr"].shape == (0, 4)


@pytest.mark.parametrize("heterogeneous", [True, False])
def test_collate_renumbers_the_nodes_of_each_graph(heterogeneous):
    one = build_graph(_input(), CMAP, rho_c_m=50.0, heterogeneous=heterogeneous).arrays()
    batch = collate([one, one])
    assert batch.num_graphs == 2 and batch.batch.tolist() == [0] * 4 + [1] * 4
    assert torch.equal(batch.x, torch.from_numpy(np.concatenate([one["x"], one["x"]])))
    for rel, (index, attr) in batch.edges.items():
        e = one[f"{rel}.edge_index"].shape[1]
        assert torch.equal(index[:, :e], torch.from_numpy(one[f"{rel}.edge_index"]))
        assert torch.equal(index[:, e:], torch.from_numpy(one[f"{rel}.edge_index"]) + 4)
        assert (attr is None) == (f"{rel}.edge_attr" not in one)
    assert set(batch.edges) == ({COOP, CONF} if heterogeneous else {HOMO})
