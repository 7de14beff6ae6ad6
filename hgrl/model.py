"""Encoders (MLP, GCN, H-GAT), Top-K sparse conflict attention, the shared actor-critic (SPEC 5)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import torch
from torch import nn
from torch_geometric.nn import GATv2Conv, GCNConv, HeteroConv, global_mean_pool
from torch_geometric.utils import softmax

from hgrl.config import Config
from hgrl.graph import CONF, COOP, EGO_DIM, HOMO, NODE
from hgrl.methods import VARIANTS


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

    def dense(self, h: torch.Tensor, adjacency: torch.Tensor) -> torch.Tensor:
        """Reference: full N x N scores, masked to the adjacency (adjacency[i, j]: j -> i) and
        to each row's top K. O(N^2) time and memory."""
        q, key, v = self.q(h), self.key(h), self.v(h)
        score = (q @ key.T) * self.scale
        score = score.masked_fill(~adjacency, float("-inf"))
        k = min(self.k, h.size(0))
        kth = torch.topk(score, k, dim=1).values[:, -1:]
        score = score.masked_fill(score < kth, float("-inf"))
        alpha = torch.softmax(score, dim=1).nan_to_num(0.0)  # rows without neighbours: 0
        return alpha @ v + self.skip(h)


@dataclass(frozen=True)
class ModelDims:
    obs_dim: int
    hidden_dim: int = 128
    attention_dim: int = 32
    fc_dim: int = 64
    top_k: int = 4
    gat_heads: int = 1

    @classmethod
    def from_config(cls, cfg: Config, obs_dim: int) -> ModelDims:
        m = cfg.model
        return cls(obs_dim, m.hidden_dim, m.attention_dim, m.fc_dim, m.top_k, m.gat_heads)


class ActorCritic(nn.Module):
    """Shared-parameter actor-critic over the interaction graph.

    Decision (SPEC section 5): the paper pools the graph into one vector z but acts per
    CAV; each agent's heads read [h_i || z], its own node embedding and the pooled context,
    so one forward pass gives every agent of the step its own action distribution and value.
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
        elif v.encoder == "gcn":
            self.encoder = HeteroConv({COOP: GCNConv(f, h), CONF: GCNConv(f, h)}, aggr="sum")
        else:  # H-GAT: a^T LeakyReLU(W [h_i || h_j]) per edge type (GATv2), with edge values
            heads = dims.gat_heads
            self.encoder = HeteroConv(
                {
                    COOP: GATv2Conv(f, h // heads, heads=heads, edge_dim=1, add_self_loops=True),
                    CONF: GATv2Conv(f, h // heads, heads=heads, edge_dim=EGO_DIM, add_self_loops=True),
                },
                aggr="sum",
            )
        if v.sparse_attention:
            self.attention = TopKConflictAttention(h, dims.attention_dim, dims.top_k)
        else:
            self.project = nn.Linear(h, dims.attention_dim)  # "a fully connected layer instead"
        # FC 64 then the heads; actor and critic each have their own FC layer so the value
        # regression does not swamp the policy gradient in the shared layers below
        self.actor = nn.Sequential(nn.Linear(2 * dims.attention_dim, dims.fc_dim), nn.Tanh(), nn.Linear(dims.fc_dim, 2))
        self.critic = nn.Sequential(
            nn.Linear(2 * dims.attention_dim, dims.fc_dim), nn.Tanh(), nn.Linear(dims.fc_dim, 1)
        )
        nn.init.orthogonal_(self.actor[2].weight, 0.01)
        nn.init.zeros_(self.actor[2].bias)
        nn.init.orthogonal_(self.critic[2].weight, 1.0)
        nn.init.zeros_(self.critic[2].bias)

    def encode(self, data) -> tuple[torch.Tensor, dict]:
        """Node embeddings H (N, hidden) and, for the sparse variants, (N, attention_dim)."""
        x = data[NODE].x
        v = self.variant
        extras: dict = {}
        if v.encoder == "mlp":
            h = self.encoder(x)
        elif v.graph == "homogeneous":
            h = self.encoder(x, data[HOMO].edge_index)
        else:
            edge_index = {COOP: data[COOP].edge_index, CONF: data[CONF].edge_index}
            if v.encoder == "gat":
                edge_attr = {COOP: data[COOP].edge_attr, CONF: data[CONF].edge_attr}
                h = self.encoder({NODE: x}, edge_index, edge_attr_dict=edge_attr)[NODE]
            else:
                h = self.encoder({NODE: x}, edge_index)[NODE]
        h = torch.relu(h + self.residual(x))  # residual aggregation into H (N x 128)
        if v.sparse_attention:
            out, kept, alpha = self.attention(h, data[CONF].edge_index)
            extras["attention_edges"], extras["attention"] = kept, alpha
            h = torch.relu(out)
        else:
            h = torch.relu(self.project(h))
        return h, extras

    def forward(self, data) -> tuple[torch.Tensor, torch.Tensor, dict]:
        """Logits (A, 2) and values (A,) of the agent nodes, in node order."""
        h, extras = self.encode(data)
        store = data[NODE]
        batch = store.batch if "batch" in store else torch.zeros(h.size(0), dtype=torch.long)
        z = global_mean_pool(h, batch)  # (B, attention_dim)
        agent = store.agent
        features = torch.cat([h[agent], z[batch[agent]]], dim=-1)
        return self.actor(features), self.critic(features).squeeze(-1), extras

    def get_action_and_value(
        self,
        data,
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
