"""Encoders (MLP, GCN, H-GAT), Top-K sparse conflict attention, the shared actor-critic (SPEC 5)."""

from __future__ import annotations

import math
import sys
import types
from dataclasses import dataclass

import numpy as np
import torch
from torch import nn
from torch.nn import functional as F

from hgrl.config import Config
from hgrl.graph import CONF, COOP, EGO_DIM, HOMO, GraphBatch, StepGraph
from hgrl.methods import VARIANTS, Variant


class _DynamoPlaceholder(types.ModuleType):
    """`torch._dynamo` in sys.modules while PyTorch Geometric imports: any use of it fails loudly."""

    def __getattr__(self, name: str):
        raise RuntimeError(f"torch._dynamo.{name} used while PyTorch Geometric imports (hgrl.model._import_pyg)")


def _import_pyg():
    """PyTorch Geometric's layers (the compiled batched path computes their forward itself),
    without the import of `torch._dynamo` (1.5 s of a 2.2 s PyG import) that
    `torch_geometric.isinstance` makes at import time only so that its `is_torch_instance` can
    name `torch._dynamo.OptimizedModule` when called. torch itself loads `torch._dynamo` lazily,
    on first use: while PyG imports, a placeholder stands in for it in sys.modules, removed
    afterwards, so `torch.compile` or `is_torch_instance` later import the real module as they
    would have. A process that already has PyG or `torch._dynamo` imports as usual."""
    placeholder = None
    if "torch_geometric" not in sys.modules and "torch._dynamo" not in sys.modules:
        placeholder = sys.modules["torch._dynamo"] = _DynamoPlaceholder("torch._dynamo")
    try:
        from torch_geometric.nn import GATv2Conv, GCNConv  # noqa: PLC0415  (behind the placeholder)
        from torch_geometric.utils import softmax  # noqa: PLC0415
    finally:
        if placeholder is not None and sys.modules.get("torch._dynamo") is placeholder:
            del sys.modules["torch._dynamo"]
    return GATv2Conv, GCNConv, softmax


GATv2Conv, GCNConv, softmax = _import_pyg()


def group_starts(group: torch.Tensor, n: int) -> torch.Tensor:
    """(n,) the position of each group's first entry once the entries are sorted by group."""
    counts = torch.bincount(group, minlength=n)
    return torch.cumsum(counts, 0) - counts


def topk_mask(score: torch.Tensor, group: torch.Tensor, k: int, starts: torch.Tensor | None = None) -> torch.Tensor:
    """True for the k highest-scoring entries of every group (ties: the earlier entry).

    Two stable sorts order the entries by group, then by descending score; an entry's rank
    is its position minus its group's start (`starts`: `group_starts`, computed here if not
    given; given, every shape follows the input sizes only, as `torch.compile` wants them).
    """
    if starts is None:
        starts = group_starts(group, int(group.max()) + 1 if group.numel() else 0)
    order = torch.argsort(score, descending=True, stable=True)
    order = order[torch.argsort(group[order], stable=True)]
    rank = torch.arange(score.numel(), device=score.device) - starts[group[order]]
    return torch.zeros(score.numel(), dtype=torch.bool, device=score.device).scatter(0, order, rank < k)


class TopKConflictAttention(nn.Module):
    r"""Transformer-style attention over each node's conflict neighbours, keeping the K best.

    .. math::
        s_{ij} = (W_q h_i)^\top (W_k h_j) / \sqrt{d}, \quad
        \alpha_{ij} = \mathrm{softmax}_{j \in \mathrm{TopK}_i}(s_{ij}), \quad
        h'_i = W_s h_i + \sum_{j \in \mathrm{TopK}_i} \alpha_{ij} W_v h_j

    Only the conflict edges are scored, so the cost is O(|E_conf|) scores plus the sort
    for the top K, against O(N^2) for dense attention.

    Shapes: h (N, in_dim), edge_index (2, E) source -> target; returns (N, out_dim), the
    kept edges (2, E_kept) and their weights (E_kept,).
    """

    def __init__(self, in_dim: int, out_dim: int, k: int):
        super().__init__()
        self.k = k
        self.scale = 1.0 / math.sqrt(out_dim)
        self.q = nn.Linear(in_dim, out_dim, bias=False)
        self.key = nn.Linear(in_dim, out_dim, bias=False)
        self.v = nn.Linear(in_dim, out_dim, bias=False)
        self.skip = nn.Linear(in_dim, out_dim)

    def forward(self, h: torch.Tensor, edge_index: torch.Tensor):
        src, dst = edge_index
        q, key, v = self.q(h), self.key(h), self.v(h)
        score = (q[dst] * key[src]).sum(-1) * self.scale
        keep = topk_mask(score, dst, self.k)
        src, dst, score = src[keep], dst[keep], score[keep]
        alpha = softmax(score, dst, num_nodes=h.size(0))
        out = torch.zeros(h.size(0), v.size(1), dtype=h.dtype, device=h.device)
        out.index_add_(0, dst, alpha.unsqueeze(-1) * v[src])
        return out + self.skip(h), torch.stack([src, dst]), alpha

    def forward_masked(self, h: torch.Tensor, src: torch.Tensor, dst: torch.Tensor, starts: torch.Tensor):
        """`forward` with shapes that follow the input sizes only (for `torch.compile`): a keep
        mask over the edges and a weight per edge (0 where not kept) in place of the kept edges;
        `starts` (N,) is `group_starts(dst, N)`."""
        q, key, v = self.q(h), self.key(h), self.v(h)
        score = (q[dst] * key[src]).sum(-1) * self.scale
        keep = topk_mask(score, dst, self.k, starts)
        alpha = _segment_softmax(score.masked_fill(~keep, float("-inf")), dst, h.size(0))
        out = torch.zeros(h.size(0), v.size(1), dtype=h.dtype).index_add_(0, dst, alpha.unsqueeze(-1) * v[src])
        return out + self.skip(h), keep, alpha

    def forward_dense(self, h: torch.Tensor, adjacency: torch.Tensor):
        """`forward` on one graph given as an (N, N) mask [target, source], with full N x N scores
        (O(N^2) time and memory, against O(|E_conf|) for the sparse path): the same kept edges
        (ties: the smaller source index, as the edge order of the sparse form gives), weights and
        output, with the kept edges in the sparse form's order (by target, then source)."""
        out, keep, alpha = self.dense_masked(h, adjacency)
        dst, src = keep.nonzero(as_tuple=True)
        return out, torch.stack([src, dst]), alpha[dst, src]

    def dense_masked(self, h: torch.Tensor, adjacency: torch.Tensor):
        """`forward_dense` with the kept edges as an (N, N) mask and the weights as an (N, N)
        matrix (0 where not kept): shapes that follow N only, for `torch.compile`."""
        q, key, v = self.q(h), self.key(h), self.v(h)
        score = (q @ key.T) * self.scale
        masked = score.masked_fill(~adjacency, float("-inf"))
        order = torch.argsort(masked, dim=1, descending=True, stable=True)
        # each entry's place in its row's order (not `order[:, :k]`, whose size min(k, N) would
        # make dynamo compile N < k apart)
        rank = torch.empty_like(order).scatter_(1, order, torch.arange(order.size(1)).expand_as(order))
        keep = (rank < self.k) & adjacency
        alpha = torch.softmax(score.masked_fill(~keep, float("-inf")), dim=1).nan_to_num(0.0)
        return alpha @ v + self.skip(h), keep, alpha


@dataclass(frozen=True)
class ModelDims:
    obs_dim: int
    hidden_dim: int = 128
    attention_dim: int = 32
    fc_dim: int = 64
    top_k: int = 4
    gat_heads: int = 1
    hdv_nodes: bool = False  # the graph holds the HDVs near the junction as nodes (graph.hdv_nodes)
    actions: int = 2  # the actor's outputs per agent: Stop/Go; HGRL (order): its priority levels

    @classmethod
    def from_config(cls, cfg: Config, obs_dim: int) -> ModelDims:
        m = cfg.model
        return cls(obs_dim, m.hidden_dim, m.attention_dim, m.fc_dim, m.top_k, m.gat_heads, cfg.graph.hdv_nodes)


class ActorCritic(nn.Module):
    """Shared-parameter actor-critic over the interaction graph.

    Decision (SPEC section 5): the paper pools the graph into one vector z but acts per
    CAV; each agent's heads read [h_i || z], its own node embedding and the pooled context,
    so one forward pass gives every agent of the step its own action distribution and value.

    Two forward paths compute the same function: a `GraphBatch` (many graphs, sparse edge
    lists, PyG's layers) for the PPO update, and a single `StepGraph` (dense N x N masks,
    the same weights) for acting, where a graph of a few dozen nodes costs less as a dozen
    dense tensor operations than as sparse message passing.
    """

    def __init__(self, method: str, dims: ModelDims):
        super().__init__()
        if method not in VARIANTS:
            raise ValueError(f"unknown method {method!r} (one of {', '.join(VARIANTS)})")
        self.method = method
        self.variant = v = VARIANTS[method]
        self.dims = dims
        f, h = dims.obs_dim, dims.hidden_dim
        self.residual = nn.Linear(f, h)
        if v.encoder == "mlp":
            self.encoder = nn.Sequential(nn.Linear(f, h), nn.ReLU(), nn.Linear(h, h))
        elif v.graph == "homogeneous":
            self.encoder = GCNConv(f, h)
        elif v.encoder == "gcn":  # one layer per edge type, outputs summed
            self.encoder = nn.ModuleDict({COOP: GCNConv(f, h), CONF: GCNConv(f, h)})
        else:  # H-GAT: a^T LeakyReLU(W [h_i || h_j]) per edge type (GATv2), with edge values
            heads = dims.gat_heads
            self.encoder = nn.ModuleDict(
                {
                    COOP: GATv2Conv(f, h // heads, heads=heads, edge_dim=1, add_self_loops=True),
                    CONF: GATv2Conv(f, h // heads, heads=heads, edge_dim=EGO_DIM, add_self_loops=True),
                }
            )
        if v.sparse_attention:
            self.attention = TopKConflictAttention(h, dims.attention_dim, dims.top_k)
        else:
            self.project = nn.Linear(h, dims.attention_dim)  # "a fully connected layer instead"
        # FC 64 then the heads; actor and critic each have their own FC layer so the value
        # regression does not swamp the policy gradient in the shared layers below
        self.actor = nn.Sequential(
            nn.Linear(2 * dims.attention_dim, dims.fc_dim), nn.Tanh(), nn.Linear(dims.fc_dim, dims.actions)
        )
        self.critic = nn.Sequential(
            nn.Linear(2 * dims.attention_dim, dims.fc_dim), nn.Tanh(), nn.Linear(dims.fc_dim, 1)
        )
        nn.init.orthogonal_(self.actor[2].weight, 0.01)
        nn.init.zeros_(self.actor[2].bias)
        nn.init.orthogonal_(self.critic[2].weight, 1.0)
        nn.init.zeros_(self.critic[2].bias)
        # the batched path (update) and the acting path compiled (`compile_update`, `compile_acting`)
        self._compiled = self._act_compiled = None

    # -- the batched, sparse path -------------------------------------------------------------

    def encode(self, g: GraphBatch) -> tuple[torch.Tensor, dict]:
        """Node embeddings (N, attention_dim) of a batch by PyG's layers and, for the sparse
        variants, the kept conflict edges and their attention weights: the eager batched path
        (a network's junctions acting at once, an uncompiled update)."""
        x = g.x
        v = self.variant
        extras: dict = {}
        if v.encoder == "mlp":
            h = self.encoder(x)
        elif v.graph == "homogeneous":
            h = self.encoder(x, g.edges[HOMO][0])
        elif v.encoder == "gat":
            h = sum(conv(x, g.edges[rel][0], g.edges[rel][1]) for rel, conv in self.encoder.items())
        else:
            h = sum(conv(x, g.edges[rel][0]) for rel, conv in self.encoder.items())
        h = torch.relu(h + self.residual(x))  # residual aggregation into H (N x 128)
        if v.sparse_attention:
            out, kept, alpha = self.attention(h, g.edges[CONF][0])
            extras["attention_edges"], extras["attention"] = kept, alpha
            h = torch.relu(out)
        else:
            h = torch.relu(self.project(h))
        return h, extras

    def _encode_sparse(self, t: dict[str, torch.Tensor]):
        """`encode` on `batch_inputs`: plain tensor operations whose shapes follow the input sizes
        only (no PyG call, no data-dependent shape), so that `torch.compile` makes it one graph.
        Returns h and, for the sparse variants, a keep mask over the conflict edges and the
        attention weight of every edge (0 where not kept)."""
        x = t["x"]
        v = self.variant
        if v.encoder == "mlp":
            h = self.encoder(x)
        elif v.graph == "homogeneous":
            h = _sparse_gcn(self.encoder, x, t[f"{HOMO}.src"], t[f"{HOMO}.dst"], t[f"{HOMO}.norm"])
        elif v.encoder == "gat":
            h = sum(
                _sparse_gatv2(conv, x, t[f"{rel}.src"], t[f"{rel}.dst"], t[f"{rel}.attr"], t.get(f"{rel}.attr_index"))
                for rel, conv in self.encoder.items()
            )
        else:
            h = sum(
                _sparse_gcn(conv, x, t[f"{rel}.src"], t[f"{rel}.dst"], t[f"{rel}.norm"])
                for rel, conv in self.encoder.items()
            )
        h = torch.relu(h + self.residual(x))  # residual aggregation into H (N x 128)
        if not v.sparse_attention:
            return torch.relu(self.project(h)), None, None
        src, dst = t["attention_edges"]
        out, keep, alpha = self.attention.forward_masked(h, src, dst, t["attention_start"])
        return torch.relu(out), keep, alpha

    def _batched(self, t: dict[str, torch.Tensor], num_graphs: int):
        """Logits, values, Top-K keep mask and weights of a batch from its `batch_inputs`: the
        function `compile` compiles."""
        h, keep, alpha = self._encode_sparse(t)
        logits, value = self._heads(h, t["agent_index"], t["batch"], t["nodes_per_graph"], num_graphs)
        return logits, value, keep, alpha

    def compile_update(self) -> None:
        """Compile the batched path on `batch_inputs` (the update's forward and, through autograd,
        its backward) with dynamic shapes, at its first call. Past dynamo's recompile limit a
        function would silently run eagerly, with other float sums: fail instead, so a run's
        numbers never depend on how often it recompiled."""
        torch._dynamo.config.fail_on_recompile_limit_hit = True
        self._compiled = torch.compile(self._batched, dynamic=True)

    def compile_acting(self) -> None:
        """Compile the rollout's one-graph acting path (`act`, `values`), as `compile_update`.
        `forward` on one graph (evaluation, recordings) stays eager, so a committed policy acts
        as it always did."""
        torch._dynamo.config.fail_on_recompile_limit_hit = True
        self._act_compiled = torch.compile(self._act, dynamic=True)

    def _heads(self, h: torch.Tensor, agent: torch.Tensor, batch: torch.Tensor, counts: torch.Tensor, num_graphs: int):
        """Per agent, [h_i || z]: its embedding and its graph's mean embedding, then the heads."""
        z = torch.zeros(num_graphs, h.size(1), dtype=h.dtype).index_add_(0, batch, h) / counts[:, None]
        features = torch.cat([h[agent], z[batch[agent]]], dim=-1)
        return self.actor(features), self.critic(features).squeeze(-1)

    # -- one graph, dense ---------------------------------------------------------------------

    def encode_dense(self, g: StepGraph) -> tuple[torch.Tensor, dict]:
        """Node embeddings of one graph from its dense relation masks and, for the sparse
        variants, the kept conflict edges and their attention weights (as the batched path's)."""
        h, keep, alpha = self._dense(*_dense_tensors(g))
        extras: dict = {}
        if keep is not None:
            dst, src = keep.nonzero(as_tuple=True)
            extras["attention_edges"], extras["attention"] = torch.stack([src, dst]), alpha[dst, src]
        return h, extras

    def _dense(self, x: torch.Tensor, coop: torch.Tensor, coop_value: torch.Tensor, conf: torch.Tensor):
        """The dense path on tensors: h and, for the sparse variants, the Top-K keep mask and
        weights (N, N); shapes follow N only, so that `torch.compile` makes it one graph."""
        v = self.variant
        if v.encoder == "mlp":
            h = self.encoder(x)
        elif v.graph == "homogeneous":
            h = _dense_gcn(self.encoder, x, coop | conf)
        elif v.encoder == "gat":
            h = _dense_gatv2(self.encoder[COOP], x, coop, _coop_values(coop, coop_value), None)
            h = h + _dense_gatv2(self.encoder[CONF], x, conf, None, x[:, :EGO_DIM])
        else:
            h = _dense_gcn(self.encoder[COOP], x, coop)
            h = h + _dense_gcn(self.encoder[CONF], x, conf)
        h = torch.relu(h + self.residual(x))
        if not v.sparse_attention:
            return torch.relu(self.project(h)), None, None
        out, keep, alpha = self.attention.dense_masked(h, conf)
        return torch.relu(out), keep, alpha

    def _act(self, x, coop, coop_value, conf, agent_index) -> tuple[torch.Tensor, torch.Tensor]:
        """Logits and values of one graph's agents on the dense path (what `compile` compiles
        for acting)."""
        h, _, _ = self._dense(x, coop, coop_value, conf)
        n = h.size(0)
        return self._heads(h, agent_index, torch.zeros(n, dtype=torch.long), torch.full((1,), float(n)), 1)

    def act(
        self, g: StepGraph, generator: torch.Generator
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """(action, its log-probability, value, greedy action) per agent of one graph, the action
        sampled: the rollout's step, on the compiled acting path after `compile`, without
        gradients and without the attention extras (`get_action_and_value` gives them). The same
        draws as `torch.distributions.Categorical` makes, without its argument checks. The greedy
        action (the argmax) is what the plateau test compares after the update (`ppo_update`)."""
        with torch.no_grad():
            logits, value = (self._act_compiled or self._act)(*_dense_tensors(g), _agent_index(g))
            logits = logits - logits.logsumexp(dim=-1, keepdim=True)
            action = torch.multinomial(torch.softmax(logits, dim=-1), 1, generator=generator)
            return action.squeeze(-1), logits.gather(-1, action).squeeze(-1), value, logits.argmax(-1)

    def values(self, g: StepGraph) -> torch.Tensor:
        """V of one graph's agents (the rollout's bootstrap), as `act` computes them."""
        with torch.no_grad():
            return (self._act_compiled or self._act)(*_dense_tensors(g), _agent_index(g))[1]

    def forward(self, g: GraphBatch | StepGraph) -> tuple[torch.Tensor, torch.Tensor, dict]:
        """Logits (A, dims.actions) and values (A,) of the agent nodes, in node order."""
        if isinstance(g, StepGraph):
            h, extras = self.encode_dense(g)
            n = h.size(0)
            counts = torch.full((1,), float(max(n, 1)))
            logits, value = self._heads(h, _agent_index(g), torch.zeros(n, dtype=torch.long), counts, 1)
            return logits, value, extras
        if self._compiled is None:  # eager: PyG's layers
            h, extras = self.encode(g)
            logits, value = self._heads(h, g.agent.nonzero().squeeze(-1), g.batch, _node_counts(g), g.num_graphs)
            return logits, value, extras
        inputs = batch_inputs(g, self.variant)
        logits, value, keep, alpha = self._compiled(inputs, g.num_graphs)
        extras: dict = {}
        if keep is not None:
            src, dst = inputs["attention_edges"]
            extras["attention_edges"] = torch.stack([src[keep], dst[keep]])
            extras["attention"] = alpha[keep]
        return logits, value, extras

    def get_action_and_value(
        self,
        data: GraphBatch | StepGraph,
        action: torch.Tensor | None = None,
        generator: torch.Generator | None = None,
        greedy: bool = False,
    ):
        logits, value, extras = self(data)
        dist = torch.distributions.Categorical(logits=logits)
        if action is None:
            if greedy:
                action = logits.argmax(-1)
            else:
                action = torch.multinomial(dist.probs, 1, generator=generator).squeeze(-1)
        return action, dist.log_prob(action), dist.entropy(), value, dist.probs, extras


def _dense_tensors(g: StepGraph) -> tuple[torch.Tensor, ...]:
    """x, coop, coop_value, conf of one graph as tensors (no copy)."""
    return tuple(torch.from_numpy(a) for a in (g.x, g.coop, g.coop_value, g.conf))


def _agent_index(g: StepGraph) -> torch.Tensor:
    return torch.from_numpy(np.flatnonzero(g.agent))


def _node_counts(g: GraphBatch) -> torch.Tensor:
    """(num_graphs,) each graph's node count as a float, at least 1 (the pooled mean's divisor)."""
    return torch.bincount(g.batch, minlength=g.num_graphs).to(g.x.dtype).clamp(min=1)


def batch_inputs(g: GraphBatch, variant: Variant) -> dict[str, torch.Tensor]:
    """What the batched path reads of a batch, built from its data alone (no weight), outside the
    compiled function: per relation the edges with the self loops its layer adds appended
    (`<rel>.src`, `<rel>.dst`), their values (GATv2: the loops' the mean of the node's incoming
    edges' values, PyG's `fill_value="mean"`) or GCN's symmetric normalisation (`<rel>.norm`);
    the agent nodes' indices; each graph's node count; for the Top-K attention the conflict
    edges and each one's group start (its target's first edge)."""
    n = g.x.size(0)
    t: dict[str, torch.Tensor] = {"x": g.x, "batch": g.batch, "agent_index": g.agent.nonzero().squeeze(-1)}
    t["nodes_per_graph"] = _node_counts(g)
    loops = torch.arange(n)
    for rel, (edge_index, attr) in g.edges.items():
        src, dst = edge_index
        t[f"{rel}.src"], t[f"{rel}.dst"] = torch.cat([src, loops]), torch.cat([dst, loops])
        if variant.encoder == "gat":
            degree = torch.bincount(dst, minlength=n).to(attr.dtype).clamp(min=1)
            loop_attr = torch.zeros(n, attr.size(1), dtype=attr.dtype).index_add_(0, dst, attr) / degree[:, None]
            if rel == CONF:  # an edge's value is its source's ego observation: one row per node, gathered
                t[f"{rel}.attr"] = torch.cat([g.x[:, :EGO_DIM], loop_attr])
                t[f"{rel}.attr_index"] = torch.cat([src, n + loops])
            else:
                t[f"{rel}.attr"] = torch.cat([attr, loop_attr])
        else:  # GCN: self loops of weight 1, D^-1/2 (A + I) D^-1/2
            d = torch.bincount(t[f"{rel}.dst"], minlength=n).to(g.x.dtype).rsqrt()
            t[f"{rel}.norm"] = d[t[f"{rel}.src"]] * d[t[f"{rel}.dst"]]
    if variant.sparse_attention:
        src, dst = g.edges[CONF][0]
        t["attention_edges"] = torch.stack([src, dst])
        t["attention_start"] = group_starts(dst, n)
    return t


def _segment_softmax(score: torch.Tensor, index: torch.Tensor, n: int) -> torch.Tensor:
    """Softmax of `score` (E, ...) over the entries of each `index` (E,), as PyG's `softmax`
    computes it (max subtracted, 1e-16 added to the sum); -inf entries get weight 0."""
    shape = (n, *score.shape[1:])
    expanded = index.view(-1, *([1] * (score.dim() - 1))).expand_as(score)
    high = torch.full(shape, float("-inf"), dtype=score.dtype).scatter_reduce(0, expanded, score, "amax")
    ex = (score - high[index]).exp()
    total = torch.zeros(shape, dtype=score.dtype).index_add_(0, index, ex)
    return ex / (total[index] + 1e-16)


def _sparse_gatv2(
    conv: GATv2Conv,
    x: torch.Tensor,
    src: torch.Tensor,
    dst: torch.Tensor,
    attr: torch.Tensor,
    attr_index: torch.Tensor | None = None,
) -> torch.Tensor:
    """GATv2Conv on edges source -> target that include the self loops, with their values (one
    row per edge, or rows gathered by `attr_index`):
    alpha_ij = softmax_j a^T LeakyReLU(W_r x_i + W_l x_j + W_e e_ij), out_i = sum_j alpha_ij W_l x_j + b."""
    n, heads, c = x.size(0), conv.heads, conv.out_channels
    xl = conv.lin_l(x).view(n, heads, c)
    xr = conv.lin_r(x).view(n, heads, c)
    weight = conv.lin_edge.weight  # (heads * c, edge_dim), no bias
    # one value per edge: a product, not a (E, 1) x (1, heads * c) matrix product (slow on CPU)
    edge = attr * weight.view(1, -1) if weight.size(1) == 1 else attr @ weight.T
    edge = (edge if attr_index is None else edge[attr_index]).view(-1, heads, c)
    score = (F.leaky_relu(xr[dst] + xl[src] + edge, conv.negative_slope) * conv.att).sum(-1)  # (E, heads)
    alpha = _segment_softmax(score, dst, n)
    # sum_j alpha_ij (W_l x_j + b_l) = W_l (sum_j alpha_ij x_j) + b_l, a node's weights summing to
    # 1 (its self loop makes every node a target): the messages carry the F input features, not
    # the heads x c projected ones, and no gradient flows back to them (x is the input)
    f = x.size(1)
    mixed = torch.zeros(n, heads, f, dtype=x.dtype).index_add_(0, dst, x[src].unsqueeze(1) * alpha.unsqueeze(-1))
    out = torch.einsum("nhf,hcf->nhc", mixed, conv.lin_l.weight.view(heads, c, f)) + conv.lin_l.bias.view(heads, c)
    return out.reshape(n, heads * c) + conv.bias


def _sparse_gcn(conv: GCNConv, x: torch.Tensor, src: torch.Tensor, dst: torch.Tensor, norm: torch.Tensor):
    """GCNConv on edges (self loops included) with their normalisation d_i^-1/2 d_j^-1/2:
    sum_j norm_ij W x_j = W sum_j norm_ij x_j, so the messages carry the F input features."""
    mixed = torch.zeros_like(x).index_add_(0, dst, norm.unsqueeze(-1) * x[src])
    return conv.lin(mixed) + conv.bias


def _coop_values(adjacency: torch.Tensor, value: torch.Tensor) -> torch.Tensor:
    """Edge values (N, N, 1) of the cooperative relation, the diagonal holding each node's
    self-loop value: the mean of its incoming edges' values (0 without any), as PyG's
    `add_self_loops(fill_value="mean")` gives."""
    a = adjacency.to(value.dtype)
    degree = a.sum(1)
    loop = (a * value).sum(1) / degree.clamp(min=1)
    out = value.clone()
    out.diagonal().copy_(loop)
    return out.unsqueeze(-1)


def _dense_gatv2(
    conv: GATv2Conv,
    x: torch.Tensor,
    adjacency: torch.Tensor,
    pair_values: torch.Tensor | None,
    source_values: torch.Tensor | None,
) -> torch.Tensor:
    """GATv2Conv (self loops with mean-filled values) on one graph given as an (N, N) mask
    [target, source]. Edge values are either per pair (N, N, D), the diagonal holding the
    loops' values, or those of the edge's source node (N, D) (the conflict relation)."""
    n, heads, c = x.size(0), conv.heads, conv.out_channels
    xl = conv.lin_l(x).view(n, heads, c)
    xr = conv.lin_r(x).view(n, heads, c)
    z = xr[:, None] + xl[None, :]  # (target, source, heads, c): x_i + x_j
    if pair_values is not None:
        z = z + conv.lin_edge(pair_values).view(n, n, heads, c)
    else:
        a = adjacency.to(x.dtype)
        loop = (a @ source_values) / a.sum(1, keepdim=True).clamp(min=1)
        term = conv.lin_edge(source_values).view(1, n, heads, c).expand(n, n, heads, c).clone()
        term.diagonal(0, 0, 1).copy_(conv.lin_edge(loop).view(n, heads, c).permute(1, 2, 0))
        z = z + term
    score = (F.leaky_relu(z, conv.negative_slope) * conv.att).sum(-1)  # (N, N, heads)
    mask = adjacency | torch.eye(n, dtype=torch.bool)
    alpha = torch.softmax(score.masked_fill(~mask[..., None], float("-inf")), dim=1)
    out = torch.einsum("ijh,jhc->ihc", alpha, xl).reshape(n, heads * c)
    return out + conv.bias


def _dense_gcn(conv: GCNConv, x: torch.Tensor, adjacency: torch.Tensor) -> torch.Tensor:
    """GCNConv (self loops, symmetric normalisation) on one graph given as an (N, N) mask."""
    a = (adjacency | torch.eye(x.size(0), dtype=torch.bool)).to(x.dtype)
    d = a.sum(1).rsqrt()
    return (d[:, None] * a * d[None, :]) @ conv.lin(x) + conv.bias
