"""Encoders (MLP, GCN, H-GAT), Top-K sparse conflict attention, the shared actor-critic (SPEC 5)."""

from __future__ import annotations

import math
import sys
import types
from dataclasses import dataclass

import torch
from torch import nn
from torch.nn import functional as F

from hgrl.config import Config
from hgrl.graph import CONF, COOP, EGO_DIM, HOMO, GraphBatch, StepGraph
from hgrl.methods import VARIANTS


class _DynamoPlaceholder(types.ModuleType):
    """`torch._dynamo` in sys.modules while PyTorch Geometric imports: any use of it fails loudly."""

    def __getattr__(self, name: str):
        raise RuntimeError(f"torch._dynamo.{name} used while PyTorch Geometric imports (hgrl.model._import_pyg)")


def _import_pyg():
    """PyTorch Geometric's layers, without the import of `torch._dynamo` (1.5 s of a 2.2 s PyG
    import) that `torch_geometric.isinstance` makes at import time only so that its
    `is_torch_instance` can name `torch._dynamo.OptimizedModule` when called. torch itself loads
    `torch._dynamo` lazily, on first use: while PyG imports, a placeholder stands in for it in
    sys.modules, removed afterwards, so `torch.compile` or `is_torch_instance` later import the
    real module as they would have. A process that already has PyG or `torch._dynamo` imports
    as usual."""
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


def topk_mask(score: torch.Tensor, group: torch.Tensor, k: int) -> torch.Tensor:
    """True for the k highest-scoring entries of every group (ties: the earlier entry).

    Two stable sorts order the entries by group, then by descending score; an entry's rank
    is its position minus its group's start.
    """
    e = score.numel()
    if e == 0:
        return torch.zeros(0, dtype=torch.bool, device=score.device)
    order = torch.argsort(score, descending=True, stable=True)
    order = order[torch.argsort(group[order], stable=True)]
    g = group[order]
    counts = torch.bincount(g)
    starts = torch.cumsum(counts, 0) - counts
    rank = torch.arange(e, device=score.device) - starts[g]
    mask = torch.zeros(e, dtype=torch.bool, device=score.device)
    mask[order] = rank < k
    return mask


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

    def forward_dense(self, h: torch.Tensor, adjacency: torch.Tensor):
        """`forward` on one graph given as an (N, N) mask [target, source], with full N x N scores
        (O(N^2) time and memory, against O(|E_conf|) for the sparse path): the same kept edges
        (ties: the smaller source index, as the edge order of the sparse form gives), weights and
        output, with the kept edges in the sparse form's order (by target, then source)."""
        n = h.size(0)
        q, key, v = self.q(h), self.key(h), self.v(h)
        score = (q @ key.T) * self.scale
        masked = score.masked_fill(~adjacency, float("-inf"))
        order = torch.argsort(masked, dim=1, descending=True, stable=True)[:, : min(self.k, n)]
        keep = torch.zeros(n, n, dtype=torch.bool).scatter_(1, order, True) & adjacency
        alpha = torch.softmax(score.masked_fill(~keep, float("-inf")), dim=1).nan_to_num(0.0)
        dst, src = keep.nonzero(as_tuple=True)
        return alpha @ v + self.skip(h), torch.stack([src, dst]), alpha[dst, src]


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

    # -- the batched, sparse path -------------------------------------------------------------

    def encode(self, g: GraphBatch) -> tuple[torch.Tensor, dict]:
        """Node embeddings (N, attention_dim) of a batch and, for the sparse variants, the kept
        conflict edges and their attention weights."""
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

    def _heads(self, h: torch.Tensor, agent: torch.Tensor, batch: torch.Tensor, num_graphs: int):
        counts = torch.zeros(num_graphs, dtype=h.dtype).index_add_(0, batch, torch.ones_like(batch, dtype=h.dtype))
        z = torch.zeros(num_graphs, h.size(1), dtype=h.dtype).index_add_(0, batch, h) / counts.clamp(min=1)[:, None]
        features = torch.cat([h[agent], z[batch[agent]]], dim=-1)
        return self.actor(features), self.critic(features).squeeze(-1)

    # -- one graph, dense ---------------------------------------------------------------------

    def encode_dense(self, g: StepGraph) -> tuple[torch.Tensor, dict]:
        """As `encode`, for one graph from its dense relation masks."""
        x = torch.from_numpy(g.x)
        v = self.variant
        extras: dict = {}
        if v.encoder == "mlp":
            h = self.encoder(x)
        elif v.graph == "homogeneous":
            h = _dense_gcn(self.encoder, x, torch.from_numpy(g.coop | g.conf))
        elif v.encoder == "gat":
            coop, conf = torch.from_numpy(g.coop), torch.from_numpy(g.conf)
            h = _dense_gatv2(self.encoder[COOP], x, coop, _coop_values(coop, torch.from_numpy(g.coop_value)), None)
            h = h + _dense_gatv2(self.encoder[CONF], x, conf, None, x[:, :EGO_DIM])
        else:
            h = _dense_gcn(self.encoder[COOP], x, torch.from_numpy(g.coop))
            h = h + _dense_gcn(self.encoder[CONF], x, torch.from_numpy(g.conf))
        h = torch.relu(h + self.residual(x))
        if v.sparse_attention:
            out, kept, alpha = self.attention.forward_dense(h, torch.from_numpy(g.conf))
            extras["attention_edges"], extras["attention"] = kept, alpha
            h = torch.relu(out)
        else:
            h = torch.relu(self.project(h))
        return h, extras

    def forward(self, g: GraphBatch | StepGraph) -> tuple[torch.Tensor, torch.Tensor, dict]:
        """Logits (A, dims.actions) and values (A,) of the agent nodes, in node order."""
        if isinstance(g, StepGraph):
            h, extras = self.encode_dense(g)
            n = h.size(0)
            logits, value = self._heads(h, torch.from_numpy(g.agent), torch.zeros(n, dtype=torch.long), 1)
        else:
            h, extras = self.encode(g)
            logits, value = self._heads(h, g.agent, g.batch, g.num_graphs)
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
