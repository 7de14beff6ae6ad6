"""Traffic snapshot -> heterogeneous interaction graph (eq. 8-11), a pure function testable without SUMO."""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
import torch
from torch_geometric.data import HeteroData

from hgrl.env.features import EGO_DIM, GraphInput

if TYPE_CHECKING:
    from hgrl.env.core import IntersectionEnv

NODE = "cav"
COOP = (NODE, "cooperative", NODE)  # eq. 9: CAVs closer than rho_c, value d_ij
CONF = (NODE, "conflict", NODE)  # eq. 10: conflicting movements, value = ego obs of the source
HOMO = (NODE, "interacts", NODE)  # the homogeneous graph of the GNN ablation: D_coop + D_conf


def _pairs(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """(source, target) of the True entries of an (N, N) mask, row-major: deterministic order."""
    tgt, src = np.nonzero(mask)  # mask[target, source]
    return src, tgt


def build_graph(
    inp: GraphInput,
    conflicts: dict[str, frozenset[str]],
    rho_c_m: float,
    heterogeneous: bool = True,
) -> HeteroData:
    """The interaction graph of one step.

    Cooperative edges join CAVs i != j with d_ij <= rho_c, in both directions; their value
    is d_ij / rho_c. Conflict edges join CAVs whose movements conflict, in both directions;
    the value of the edge j -> i is the ego observation {x, y, speed, acc} of j. With
    `heterogeneous=False` the two relations are merged into one edge type without values.

    Shapes: x (N, F); cooperative edge_attr (E_coop, 1); conflict edge_attr (E_conf, 4);
    agent (N,) bool.
    """
    n = len(inp.ids)
    data = HeteroData()
    data[NODE].x = torch.as_tensor(inp.features, dtype=torch.float32).reshape(n, -1)
    data[NODE].agent = torch.as_tensor(inp.agent, dtype=torch.bool).reshape(n)
    xy = np.asarray(inp.xy_m, dtype=np.float64).reshape(n, 2)
    dist = np.sqrt(((xy[:, None, :] - xy[None, :, :]) ** 2).sum(-1))
    off_diag = ~np.eye(n, dtype=bool)
    coop = (dist <= rho_c_m) & off_diag
    moves = list(inp.movements)
    conf = np.array([[mj in conflicts.get(mi, ()) for mj in moves] for mi in moves], dtype=bool).reshape(n, n)
    conf &= off_diag
    if heterogeneous:
        src, tgt = _pairs(coop)
        data[COOP].edge_index = torch.as_tensor(np.stack([src, tgt]), dtype=torch.long).reshape(2, -1)
        data[COOP].edge_attr = torch.as_tensor(dist[tgt, src] / rho_c_m, dtype=torch.float32).reshape(-1, 1)
        src, tgt = _pairs(conf)
        data[CONF].edge_index = torch.as_tensor(np.stack([src, tgt]), dtype=torch.long).reshape(2, -1)
        data[CONF].edge_attr = torch.as_tensor(inp.ego[src], dtype=torch.float32).reshape(-1, EGO_DIM)
    else:
        src, tgt = _pairs(coop | conf)
        data[HOMO].edge_index = torch.as_tensor(np.stack([src, tgt]), dtype=torch.long).reshape(2, -1)
    return data


def graph_of(env: IntersectionEnv, heterogeneous: bool, agents: list[str] | None = None) -> HeteroData:
    """The interaction graph of the environment's current step, `agents` (default: the current
    ones) as the first nodes."""
    return build_graph(env.graph_input(agents), env.conflicts, env.cfg.graph.rho_c_m, heterogeneous=heterogeneous)


def to_arrays(data: HeteroData) -> dict[str, np.ndarray]:
    """The graph as plain numpy arrays: compact to store and to send between processes."""
    out = {"x": data[NODE].x.numpy(), "agent": data[NODE].agent.numpy()}
    for rel in data.edge_types:
        name = rel[1]
        out[f"{name}.edge_index"] = data[rel].edge_index.numpy()
        if "edge_attr" in data[rel]:
            out[f"{name}.edge_attr"] = data[rel].edge_attr.numpy()
    return out


def from_arrays(arrays: dict[str, np.ndarray]) -> HeteroData:
    data = HeteroData()
    data[NODE].x = torch.from_numpy(arrays["x"])
    data[NODE].agent = torch.from_numpy(arrays["agent"])
    for rel in (COOP, CONF, HOMO):
        key = f"{rel[1]}.edge_index"
        if key in arrays:
            data[rel].edge_index = torch.from_numpy(arrays[key])
            if f"{rel[1]}.edge_attr" in arrays:
                data[rel].edge_attr = torch.from_numpy(arrays[f"{rel[1]}.edge_attr"])
    return data
