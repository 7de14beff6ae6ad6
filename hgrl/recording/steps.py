"""One decision step's messages from the plain data the episode hands over (numpy only).

The episode's process (`recorder`) gathers what the step was decided on and what happened as
references and numpy arrays (`RawStep`); the writer process (`writer`) turns them into the
trace's three messages (hgrl/schemas/*.json) and the rerun log's inputs here, so that building
the columns costs the episode nothing.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Nodes:
    """The graph input's nodes (the CAVs in the driving loop, agents first)."""

    ids: tuple[str, ...]
    movements: tuple[str, ...]
    xy_m: np.ndarray  # (N, 2)
    agent: np.ndarray  # (N,) bool
    hdv: np.ndarray  # (N,) bool: an HDV node (graph.hdv_nodes), else a CAV


@dataclass(frozen=True)
class RawStep:
    """One decision step as the episode saw it (all picklable without torch)."""

    time_s: float
    agents: list[str]  # the agents of the step, in the policy's node order
    acting: list[str]  # those that decided (in `agents` order)
    infos: dict[str, dict]  # per acting agent: movement, chosen, executed, override, released, reward_terms
    rewards: dict[str, float]
    observations: dict[str, np.ndarray]  # per acting agent, what it decided on
    go_prob: np.ndarray | None  # per node of the policy's input (None: the controller has none)
    value: np.ndarray | None
    nodes: Nodes | None  # None: no agent this step
    arrays: dict[str, np.ndarray]  # the graph's "<relation>.edge_index" / "<relation>.edge_attr"
    attention: tuple[np.ndarray, np.ndarray] | None  # kept conflict edges (2, K) and their weights (K,)
    vehicles: tuple[
        list[str], np.ndarray, list[bool], np.ndarray
    ]  # every vehicle (snapshot order): id, SUMO xy, CAV, speed
    queue_veh: dict[str, int]
    queue_wait_s: dict[str, float]


def num(x) -> float | None:
    """A finite float, or None (JSON null) for None, NaN and infinity."""
    if x is None:
        return None
    x = float(x)
    return x if np.isfinite(x) else None


class StepAssembler:
    """Turns `RawStep`s into trace messages, counting decisions and overrides on the way."""

    def __init__(self, lanes: list[str], relations: tuple[str, ...], conflict: str):
        self.lanes, self.relations, self.conflict = list(lanes), relations, conflict
        self.decisions = 0
        self.overrides = 0

    def assemble(self, raw: RawStep) -> tuple[list[dict], dict, dict, dict[str, np.ndarray]]:
        """The step's decision messages, graph message, metrics message, and per relation its
        (2, E) node-row index (which the rerun log draws from)."""
        t = raw.time_s
        movement_of = {} if raw.nodes is None else dict(zip(raw.nodes.ids, raw.nodes.movements, strict=True))
        go_prob, value = self._per_agent(raw, raw.go_prob), self._per_agent(raw, raw.value)
        decisions = []
        for k, a in enumerate(raw.acting):
            info = raw.infos[a]
            self.decisions += 1
            self.overrides += info["override"] is not None
            decisions.append(
                {
                    "time_s": t,
                    "vehicle": a,
                    "movement": info["movement"] or movement_of.get(a, ""),
                    "observation": [float(x) for x in raw.observations[a]],
                    "go_prob": go_prob[k],
                    "value": value[k],
                    "action": int(info["chosen"]),
                    "executed": int(info["executed"]),
                    "override": info["override"],
                    "released": bool(info.get("released", False)),
                    "reward": float(raw.rewards[a]),
                    "reward_terms": {n: float(v) for n, v in sorted(info["reward_terms"].items())},
                }
            )
        graph, rows = self.graph(raw)
        return decisions, graph, self.metrics(raw, len(raw.acting)), rows

    def _per_agent(self, raw: RawStep, out: np.ndarray | None) -> list[float | None]:
        """Each acting agent's own entry of a per-node policy output (the agents come first)."""
        if out is None or raw.nodes is None:
            return [None] * len(raw.acting)
        flat = np.asarray(out, dtype=np.float64).reshape(-1)
        index = {a: i for i, a in enumerate(raw.agents)}
        return [num(flat[index[a]]) if index[a] < len(flat) else None for a in raw.acting]

    def graph(self, raw: RawStep) -> tuple[dict, dict[str, np.ndarray]]:
        """The step's graph as columns (hgrl/schemas/graph.json): nodes, and per relation its
        edges' sources, targets and values (conflict edges: also their Top-K attention)."""
        nodes = raw.nodes
        if nodes is None:
            empty = {"id": [], "movement": [], "x_m": [], "y_m": [], "agent": [], "hdv": []}
            return {"time_s": raw.time_s, "nodes": empty, "edges": {}}, {}
        ids = np.asarray(nodes.ids, dtype=object)
        xy = np.asarray(nodes.xy_m, dtype=np.float64).reshape(-1, 2)
        columns = {
            "id": list(nodes.ids),
            "movement": list(nodes.movements),
            "x_m": xy[:, 0].tolist(),
            "y_m": xy[:, 1].tolist(),
            "agent": np.asarray(nodes.agent, dtype=bool).tolist(),
            "hdv": np.asarray(nodes.hdv, dtype=bool).tolist(),
        }
        attention = {}
        if raw.attention is not None:
            kept, alpha = raw.attention
            weights = np.asarray(alpha, dtype=np.float64).tolist()
            attention = dict(zip(zip(kept[0].tolist(), kept[1].tolist(), strict=True), weights, strict=True))
        edges, rows = {}, {}
        for rel in self.relations:
            if f"{rel}.edge_index" not in raw.arrays:
                continue
            index = np.asarray(raw.arrays[f"{rel}.edge_index"], dtype=np.int64).reshape(2, -1)
            values = raw.arrays.get(f"{rel}.edge_attr")
            values = np.zeros((index.shape[1], 0)) if values is None else np.asarray(values, dtype=np.float64)
            if values.ndim == 1:
                values = values[:, None]
            rel_columns = {
                "source": ids[index[0]].tolist(),
                "target": ids[index[1]].tolist(),
                "value": values.tolist(),
            }
            if rel == self.conflict:
                rel_columns["attention"] = [
                    attention.get(e) for e in zip(index[0].tolist(), index[1].tolist(), strict=True)
                ]
            edges[rel], rows[rel] = rel_columns, index
        return {"time_s": raw.time_s, "nodes": columns, "edges": edges}, rows

    def metrics(self, raw: RawStep, agents: int) -> dict:
        _, _, is_cav, speeds = raw.vehicles
        return {
            "time_s": raw.time_s,
            "vehicles": len(is_cav),
            "cavs": int(sum(is_cav)),
            "agents": agents,
            "decisions": self.decisions,
            "overrides": self.overrides,
            "mean_speed_mps": float(np.mean(speeds)) if len(speeds) else 0.0,
            "queue_veh": {lane: int(raw.queue_veh.get(lane, 0)) for lane in self.lanes},
            "wait_s": {lane: float(raw.queue_wait_s.get(lane, 0.0)) for lane in self.lanes},
        }
