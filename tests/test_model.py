"""Top-K conflict attention and the actor-critic variants."""

from __future__ import annotations

import dataclasses
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import torch

from hgrl.graph import collate
from hgrl.methods import VARIANTS
from hgrl.model import ActorCritic, ModelDims, TopKConflictAttention, _DynamoPlaceholder, topk_mask

ROOT = Path(__file__).resolve().parent.parent


def _random_edges(n, e, seed):
    g = torch.Generator().manual_seed(seed)
    src = torch.randint(0, n, (e,), generator=g)
    dst = torch.randint(0, n, (e,), generator=g)
    keep = src != dst
    pairs = torch.unique(torch.stack([src[keep], dst[keep]]), dim=1)
    return pairs


def test_topk_mask_keeps_min_k_degree_per_node_and_the_best():
    edges = _random_edges(30, 400, 0)
    score = torch.randn(edges.size(1), generator=torch.Generator().manual_seed(1))
    for k in (1, 3, 8, 100):
        mask = topk_mask(score, edges[1], k)
        for node in range(30):
            incoming = edges[1] == node
            degree = int(incoming.sum())
            assert int((mask & incoming).sum()) == min(k, degree)
            if degree:
                kept = score[mask & incoming]
                dropped = score[~mask & incoming]
                assert dropped.numel() == 0 or kept.min() >= dropped.max()


@pytest.mark.parametrize("k", [2, 5, 50])
def test_sparse_attention_equals_the_dense_reference(k):
    torch.manual_seed(0)
    n = 25
    att = TopKConflictAttention(16, 8, k)
    h = torch.randn(n, 16)
    edges = _random_edges(n, 120, 3)
    adjacency = torch.zeros(n, n, dtype=torch.bool)
    adjacency[edges[1], edges[0]] = True  # row = target, column = source
    sparse, kept, alpha = att(h, edges)
    dense = att.forward_dense(h, adjacency)[0]
    assert torch.allclose(sparse, dense, atol=1e-5)
    degree = adjacency.sum(1)
    assert kept.size(1) == int(torch.clamp(degree, max=k).sum())
    # weights of each node's kept edges sum to 1
    sums = torch.zeros(n).index_add_(0, kept[1], alpha)
    assert torch.allclose(sums[degree > 0], torch.ones(int((degree > 0).sum())), atol=1e-6)


@pytest.mark.parametrize("method", sorted(VARIANTS))
def test_every_variant_gives_per_agent_outputs(method, random_graphs):
    torch.manual_seed(0)
    model = ActorCritic(method, ModelDims(obs_dim=28))
    graphs = random_graphs([1, 4, 12], VARIANTS[method].graph != "homogeneous")
    batch = collate([g.arrays() for g in graphs])
    n_agents = 1 + 2 + 6
    logits, value, extras = model(batch)
    assert logits.shape == (n_agents, 2) and value.shape == (n_agents,)
    action, logp, entropy, value2, probs, _ = model.get_action_and_value(batch)
    assert action.shape == logp.shape == entropy.shape == (n_agents,)
    assert torch.allclose(probs.sum(-1), torch.ones(n_agents))
    assert torch.equal(value, value2)
    assert ("attention" in extras) == VARIANTS[method].sparse_attention
    # a graph's agents do not depend on the other graphs of the batch
    alone, _, _ = model(collate([g.arrays() for g in graphs[2:]]))
    assert torch.allclose(alone, logits[3:], atol=1e-5)


def test_unknown_method_is_refused():
    with pytest.raises(ValueError, match="unknown method 'hgrl2'"):
        ActorCritic("hgrl2", ModelDims(obs_dim=28))


# In a fresh process: hgrl.model imports PyG without torch._dynamo, which loads on first use.
DYNAMO_ON_FIRST_USE = """
import sys
import torch
import hgrl.cli.train, hgrl.learn.train, pipeline.train, pipeline.evaluate  # a learned stage's imports
assert "torch_geometric" in sys.modules
assert "torch._dynamo" not in sys.modules and "_dynamo" not in vars(torch), "PyG imported torch._dynamo"
import torch_geometric
compiled = torch.compile(torch.nn.Linear(2, 2))
assert torch_geometric.is_torch_instance(compiled, torch.nn.Linear)
assert type(sys.modules["torch._dynamo"]) is type(sys) and torch._dynamo is sys.modules["torch._dynamo"]
"""


def test_pyg_imports_without_torch_dynamo_which_still_loads_on_first_use():
    """A learned controller's training or evaluation stage does not pay for torch._dynamo (2.3 s)
    when PyG imports; torch.compile and PyG's is_torch_instance find the real module afterwards."""
    done = subprocess.run(
        [sys.executable, "-W", "ignore", "-c", DYNAMO_ON_FIRST_USE], cwd=ROOT, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    with pytest.raises(RuntimeError, match="torch._dynamo.OptimizedModule used while PyTorch Geometric imports"):
        _DynamoPlaceholder("torch._dynamo").OptimizedModule  # noqa: B018


def test_each_variant_builds_the_layers_its_ablation_row_names():
    from torch_geometric.nn import GATv2Conv, GCNConv

    for name, v in VARIANTS.items():
        model = ActorCritic(name, ModelDims(28))
        kinds = {type(m) for m in model.modules()}
        assert (GATv2Conv in kinds) == (v.encoder == "gat"), name
        assert (GCNConv in kinds) == (v.encoder == "gcn"), name
        assert (TopKConflictAttention in kinds) == v.sparse_attention, name
    params = {m: sum(p.numel() for p in ActorCritic(m, ModelDims(28)).parameters()) for m in VARIANTS}
    assert len(set(params.values())) == len(params)  # six different networks from one class


def test_the_graph_less_variant_ignores_the_edges(random_graphs):
    torch.manual_seed(0)
    (graph,) = random_graphs([6], heterogeneous=True)
    none = np.zeros_like(graph.coop)
    bare = dataclasses.replace(graph, coop=none, conf=none)
    for name, v in VARIANTS.items():
        if v.graph != "heterogeneous":
            continue
        model = ActorCritic(name, ModelDims(28))
        a, _, _ = model(collate([graph.arrays()]))
        b, _, _ = model(collate([bare.arrays()]))
        assert not torch.allclose(a, b), f"{name} should read its edges"
    drl = ActorCritic("drl", ModelDims(28))
    a, _, _ = drl(collate([graph.arrays()]))
    b, _, _ = drl(collate([bare.arrays()]))
    assert torch.equal(a, b)


@pytest.mark.parametrize("method", sorted(VARIANTS))
@pytest.mark.parametrize("heads", [1, 2])
def test_the_dense_single_graph_path_equals_the_batched_sparse_one(method, heads, random_graphs):
    """Acting reads one graph densely, the update reads batches sparsely: the same function."""
    torch.manual_seed(0)
    model = ActorCritic(method, ModelDims(28, gat_heads=heads))
    heterogeneous = VARIANTS[method].graph != "homogeneous"
    graphs = random_graphs([1, 2, 7, 20, 37], heterogeneous, seed=3)
    graphs += random_graphs([9, 16], heterogeneous, seed=4, twins=True)  # ties in the Top-K scores
    with torch.no_grad():
        for g in graphs:
            dense_logits, dense_value, dense_extras = model(g)
            sparse_logits, sparse_value, sparse_extras = model(collate([g.arrays()]))
            assert dense_logits.shape == (int(g.agent.sum()), 2)
            assert torch.allclose(dense_logits, sparse_logits, atol=1e-5)
            assert torch.allclose(dense_value, sparse_value, atol=1e-5)
            if VARIANTS[method].sparse_attention:
                assert torch.equal(dense_extras["attention_edges"], sparse_extras["attention_edges"])
                assert torch.allclose(dense_extras["attention"], sparse_extras["attention"], atol=1e-6)


def _pyg_encoder_sum(model: ActorCritic, batch) -> torch.Tensor:
    """The encoder's output as PyG's own layers compute it: the reference of the batched path."""
    x, v = batch.x, model.variant
    if v.graph == "homogeneous":
        return model.encoder(x, batch.edges["interacts"][0])
    if v.encoder == "gat":
        return sum(conv(x, *batch.edges[rel]) for rel, conv in model.encoder.items())
    return sum(conv(x, batch.edges[rel][0]) for rel, conv in model.encoder.items())


@pytest.mark.parametrize("method", [m for m, v in sorted(VARIANTS.items()) if v.encoder != "mlp"])
@pytest.mark.parametrize("heads", [1, 2])
def test_the_batched_path_computes_pyg_s_layers(method, heads, random_graphs):
    """The update's batched path computes GATv2Conv and GCNConv itself (no PyG call, no shape that
    depends on the data, so that it compiles to one graph): the same outputs as PyG's forward of
    the same layers, self loops and their mean-filled values included, on a batch of graphs."""
    from hgrl.model import _sparse_gatv2, _sparse_gcn, batch_inputs

    torch.manual_seed(1)
    model = ActorCritic(method, ModelDims(28, gat_heads=heads))
    heterogeneous = VARIANTS[method].graph != "homogeneous"
    batch = collate([g.arrays() for g in random_graphs([1, 3, 8, 21, 30], heterogeneous, seed=7)])
    t = batch_inputs(batch, model.variant)
    with torch.no_grad():
        reference = _pyg_encoder_sum(model, batch)
        if VARIANTS[method].graph == "homogeneous":
            ours = _sparse_gcn(model.encoder, t["x"], t["interacts.src"], t["interacts.dst"], t["interacts.norm"])
        elif VARIANTS[method].encoder == "gat":
            ours = sum(
                _sparse_gatv2(conv, t["x"], t[f"{r}.src"], t[f"{r}.dst"], t[f"{r}.attr"], t.get(f"{r}.attr_index"))
                for r, conv in model.encoder.items()
            )
        else:
            ours = sum(
                _sparse_gcn(conv, t["x"], t[f"{r}.src"], t[f"{r}.dst"], t[f"{r}.norm"])
                for r, conv in model.encoder.items()
            )
    assert reference.abs().max() > 0.1  # a real signal to compare
    assert torch.allclose(ours, reference, atol=1e-5), float((ours - reference).abs().max())


def test_acting_draws_what_the_categorical_distribution_draws(random_graphs):
    """The rollout's `act` (no Categorical, no extras) gives the actions, log-probabilities and
    values of `get_action_and_value` bit for bit, draw for draw from the same generator."""
    torch.manual_seed(2)
    model = ActorCritic("hgrl", ModelDims(28)).eval()
    graphs = random_graphs([1, 2, 5, 13, 26], True, seed=11)
    mine, theirs = torch.Generator().manual_seed(5), torch.Generator().manual_seed(5)
    for g in graphs:
        action, logp, value, greedy = model.act(g, mine)
        with torch.no_grad():
            ref_action, ref_logp, _, ref_value, _, _ = model.get_action_and_value(g, generator=theirs)
            ref_greedy = model.get_action_and_value(g, greedy=True)[0]
        assert torch.equal(action, ref_action) and torch.equal(logp, ref_logp) and torch.equal(value, ref_value)
        assert torch.equal(greedy, ref_greedy)
        assert torch.equal(model.values(g), ref_value)


def test_the_compiled_acting_path_matches_the_eager_one_and_repeats(random_graphs):
    """Compiled (`ActorCritic.compile_acting`), acting gives the eager path's values to float tolerance,
    the same greedy actions, and the same numbers again in a second compiled model."""
    from hgrl.model import _agent_index, _dense_tensors

    torch.manual_seed(3)
    eager = ActorCritic("hgrl", ModelDims(28)).eval()
    graphs = random_graphs([1, 2, 3, 6, 17, 31], True, seed=12)
    runs = []
    for _ in range(2):
        compiled = ActorCritic("hgrl", ModelDims(28)).eval()
        compiled.load_state_dict(eager.state_dict())
        compiled.compile_acting()
        gen = torch.Generator().manual_seed(9)
        runs.append([compiled.act(g, gen) for g in graphs])
    gen = torch.Generator().manual_seed(9)
    for g, (a, logp, value, _), (a2, logp2, value2, _) in zip(graphs, runs[0], runs[1], strict=True):
        ref_a, ref_logp, ref_value, _ = eager.act(g, gen)
        assert torch.allclose(value, ref_value, atol=1e-5) and torch.allclose(logp, ref_logp, atol=1e-5)
        assert torch.equal(a, a2) and torch.equal(logp, logp2) and torch.equal(value, value2)  # bit for bit
    inputs = [(*_dense_tensors(g), _agent_index(g)) for g in graphs]
    with torch.no_grad():
        greedy = [compiled._act_compiled(*i)[0].argmax(-1) for i in inputs]
        assert all(torch.equal(a, eager(g)[0].argmax(-1)) for a, g in zip(greedy, graphs, strict=True))
