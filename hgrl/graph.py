"""Traffic snapshot -> heterogeneous interaction graph (eq. 8-11), a pure function testable without SUMO.

One step's graph is a `StepGraph`: dense (N, N) relation masks in numpy, which the policy reads
directly when it acts on a single graph. Its sparse form (`StepGraph.arrays`: edge lists and
values, plain numpy) is what rollouts store and send between processes; `collate` joins many
into one `GraphBatch` of tensors for the batched PPO update.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
import torch

from hgrl.env.features import EGO_DIM, GraphInput

if TYPE_CHECKING:
    from hgrl.env.core import IntersectionEnv

COOP = "cooperative"  # eq. 9: CAVs closer than rho_c, value d_ij / rho_c
CONF = "conflict"  # eq. 10: conflicting movements, value = ego obs of the source
HOMO = "interacts"  # the homogeneous graph of the GNN ablation: D_coop + D_conf, no values
RELATIONS = (COOP, CONF, HOMO)


def _pairs(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(source, target) of the True entries of an (N, N) mask, row-major: deterministic order
    (sorted by target, then source)."""
    tgt, src = np.nonzero(mask)  # mask[target, source]
    return src, tgt


@dataclass(frozen=True, eq=False)
class StepGraph:
    """The interaction graph of one step, relations as (N, N) masks indexed [target, source].

    Shapes: x (N, F) float32 node features; agent (N,) bool; coop, conf (N, N) bool;
    coop_value (N, N) float32 = d_ij / rho_c.
    """

    x: np.ndarray
    agent: np.ndarray
    coop: np.ndarray
    coop_value: np.ndarray
    conf: np.ndarray
    heterogeneous: bool = True

    @property
    def n(self) -> int:
        return len(self.x)

    @property
    def ego(self) -> np.ndarray:
        return self.x[:, :EGO_DIM]

    def arrays(self) -> dict[str, np.ndarray]:
        """The sparse form: x, agent and per relation `<name>.edge_index` (2, E) source -> target
        and `<name>.edge_attr` (cooperative (E, 1), conflict (E, 4); the homogeneous relation
        has no values)."""
        out = {"x": self.x, "agent": self.agent}
        if self.heterogeneous:
            src, tgt = _pairs(self.coop)
            out[f"{COOP}.edge_index"] = np.stack([src, tgt]).astype(np.int64).reshape(2, -1)
            out[f"{COOP}.edge_attr"] = self.coop_value[tgt, src].astype(np.float32).reshape(-1, 1)
            src, tgt = _pairs(self.conf)
            out[f"{CONF}.edge_index"] = np.stack([src, tgt]).astype(np.int64).reshape(2, -1)
            out[f"{CONF}.edge_attr"] = self.ego[src].astype(np.float32).reshape(-1, EGO_DIM)
        else:
            src, tgt = _pairs(self.coop | self.conf)
            out[f"{HOMO}.edge_index"] = np.stack([src, tgt]).astype(np.int64).reshape(2, -1)
        return out


def build_graph(
    inp: GraphInput,
    conflicts: dict[str, frozenset[str]],
    rho_c_m: float,
    heterogeneous: bool = True,
) -> StepGraph:
    """The interaction graph of one step.

    Cooperative edges join CAVs i != j with d_ij <= rho_c, in both directions; their value
    is d_ij / rho_c. Conflict edges join CAVs whose movements conflict, in both directions;
    the value of the edge j -> i is the ego observation {x, y, speed, acc} of j. With
    `heterogeneous=False` the two relations are merged into one edge type without values.
    """
    n = len(inp.ids)
    xy = np.asarray(inp.xy_m, dtype=np.float64).reshape(n, 2)
    dist = np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(-1))
    off_diag = ~np.eye(n, dtype=bool)
    # the relation between the step's distinct movements (at most a dozen), then looked up per pair
    names, of_node = np.unique(np.asarray(inp.movements, dtype=str), return_inverse=True)
    between = np.array([[b in conflicts.get(a, ()) for b in names] for a in names], dtype=bool)
    conf = between.reshape(len(names), len(names))[of_node.reshape(-1, 1), of_node.reshape(1, -1)].reshape(n, n)
    return StepGraph(
        x=np.ascontiguousarray(inp.features, dtype=np.float32).reshape(n, -1),
        agent=np.asarray(inp.agent, dtype=bool).reshape(n),
        coop=(dist <= rho_c_m) & off_diag,
        coop_value=(dist / rho_c_m).astype(np.float32),
        conf=conf & off_diag,
        heterogeneous=heterogeneous,
    )


def graph_of(
    env: IntersectionEnv, heterogeneous: bool, agents: list[str] | None = None, hdv_nodes: bool = False
) -> StepGraph:
    """The interaction graph of the environment's current step, `agents` (default: the current
    ones) as the first nodes; with `hdv_nodes`, the HDVs near the junction too."""
    return input_and_graph_of(env, heterogeneous, agents, hdv_nodes)[1]


def input_and_graph_of(
    env: IntersectionEnv, heterogeneous: bool, agents: list[str] | None = None, hdv_nodes: bool = False
) -> tuple[GraphInput, StepGraph]:
    """`graph_of` with the graph input it was built from (its nodes' ids, movements, positions)."""
    inp = env.graph_input(agents, hdv_nodes)
    return inp, build_graph(inp, env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=heterogeneous)


@dataclass(frozen=True, eq=False)
class GraphBatch:
    """Graphs joined into one disjoint graph of tensors (nodes renumbered graph after graph).

    x (N, F); agent (N,) bool; batch (N,) the graph of each node; edges: relation name ->
    (edge_index (2, E), edge_attr (E, D) or None).
    """

    x: torch.Tensor
    agent: torch.Tensor
    batch: torch.Tensor
    num_graphs: int
    edges: dict[str, tuple[torch.Tensor, torch.Tensor | None]]


def collate(graphs: list[dict[str, np.ndarray]]) -> GraphBatch:
    """One GraphBatch from graphs in their sparse form (`StepGraph.arrays`)."""
    sizes = np.array([len(g["x"]) for g in graphs], dtype=np.int64)
    offsets = np.cumsum(sizes) - sizes
    edges: dict[str, tuple[torch.Tensor, torch.Tensor | None]] = {}
    for rel in RELATIONS:
        key = f"{rel}.edge_index"
        if key not in graphs[0]:
            continue
        index = np.concatenate([g[key] + off for g, off in zip(graphs, offsets, strict=True)], axis=1)
        attr = None
        if f"{rel}.edge_attr" in graphs[0]:
            attr = torch.from_numpy(np.concatenate([g[f"{rel}.edge_attr"] for g in graphs]))
        edges[rel] = (torch.from_numpy(index), attr)
    return GraphBatch(
        x=torch.from_numpy(np.concatenate([g["x"] for g in graphs])),
        agent=torch.from_numpy(np.concatenate([g["agent"] for g in graphs])),
        batch=torch.from_numpy(np.repeat(np.arange(len(graphs), dtype=np.int64), sizes)),
        num_graphs=len(graphs),
        edges=edges,
    )
