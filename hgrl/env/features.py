"""Observation features of eq. 2-3 and the graph input of one step, from a snapshot."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from hgrl.config import Config
from hgrl.env.state import SPEED_LIMIT_MPS, Snapshot, VehicleState

EGO_DIM = 4  # {x, y, speed, acc}


@dataclass(frozen=True)
class GraphInput:
    """The CAVs in the driving loop at one decision step, agents first (then, with HDV nodes,
    the HDVs of the driving loop)."""

    ids: tuple[str, ...]
    movements: tuple[str, ...]
    xy_m: np.ndarray  # (N, 2) positions relative to the junction centre
    features: np.ndarray  # (N, F) node features = the agent observation of each CAV (+ the HDV flag)
    agent: np.ndarray  # (N,) bool, True for the agents of this step

    @property
    def ego(self) -> np.ndarray:
        return self.features[:, :EGO_DIM]


def obs_dim(n_lanes: int) -> int:
    """Ego features plus (queue, wait) per inbound lane."""
    return EGO_DIM + 2 * n_lanes


def lane_features(cfg: Config, snap: Snapshot, inbound_lanes: list[str]) -> np.ndarray:
    """(queue / queue_norm, min(wait / waiting_norm, 1)) per inbound lane, in lane order (eq. 3)."""
    e = cfg.env
    out = np.empty(2 * len(inbound_lanes), dtype=np.float32)
    for i, lane in enumerate(inbound_lanes):
        out[2 * i] = snap.queue_veh[lane] / e.queue_norm_veh
        out[2 * i + 1] = min(snap.queue_wait_s[lane] / e.waiting_norm_s, 1.0)
    return out


def ego_features(cfg: Config, st: VehicleState) -> np.ndarray:
    """{x, y, speed, acc}, normalised (eq. 2)."""
    e, v = cfg.env, cfg.vehicles
    return np.array(
        [
            st.x_m / e.position_norm_m,
            st.y_m / e.position_norm_m,
            st.speed_mps / SPEED_LIMIT_MPS,
            st.acc_mps2 / v.accel_mps2,
        ],
        dtype=np.float32,
    )


def observations(cfg: Config, snap: Snapshot, inbound_lanes: list[str], agents: list[str]) -> dict[str, np.ndarray]:
    """Each agent's observation: its ego features and the lane features; zeros for the ego of an
    agent that has left the junction's neighbourhood."""
    lanes = lane_features(cfg, snap, inbound_lanes)
    obs = {}
    for a in agents:
        st = snap.vehicles.get(a)
        ego = ego_features(cfg, st) if st is not None else np.zeros(EGO_DIM, dtype=np.float32)
        obs[a] = np.concatenate([ego, lanes])
    return obs


_PENDING = object()  # an observation not built yet


class Observations(dict):
    """agent -> observation (`observations`), each array built when it is first read: the
    PettingZoo API returns every agent's observation, and the graph controllers read none of them
    (they read the graph input). A plain dict to its readers (iterating, `items()`, `dict(...)`,
    pickling build what is missing)."""

    def __init__(self, cfg: Config, inbound_lanes: list[str]):
        super().__init__()
        self._cfg = cfg
        self._lanes = inbound_lanes
        self._of: dict[str, list] = {}  # pending agent -> [policy snapshot, its lane features or None]

    def add(self, env, agents: list[str]) -> None:
        """`agents`' observations at `env`'s current step, as its policy sees them (the policy
        snapshot is taken now: the fault layer draws its view at the same steps as ever)."""
        group = [env.policy_snapshot(agents), None]
        for a in agents:
            super().__setitem__(a, _PENDING)
            self._of[a] = group

    def __getitem__(self, agent: str) -> np.ndarray:
        value = super().__getitem__(agent)
        if value is _PENDING:
            group = self._of.pop(agent)
            snap = group[0]
            if group[1] is None:
                group[1] = lane_features(self._cfg, snap, self._lanes)
            st = snap.vehicles.get(agent)
            ego = ego_features(self._cfg, st) if st is not None else np.zeros(EGO_DIM, dtype=np.float32)
            value = np.concatenate([ego, group[1]])
            super().__setitem__(agent, value)
        return value

    def get(self, agent, default=None):
        return self[agent] if agent in self else default

    def __iter__(self):
        return iter(list(self.keys()))

    def keys(self):
        return super().keys()

    def values(self):
        return [self[a] for a in self.keys()]

    def items(self):
        return [(a, self[a]) for a in self.keys()]

    def copy(self) -> dict:
        return dict(self.items())

    def __eq__(self, other) -> bool:
        return dict(self.items()) == other

    __hash__ = None

    def __repr__(self) -> str:
        return repr(dict(self.items()))

    def __reduce__(self):
        return (dict, (dict(self.items()),))


def graph_input(
    cfg: Config, snap: Snapshot, inbound_lanes: list[str], agents: list[str], hdv_nodes: bool = False
) -> GraphInput:
    """The CAVs in the driving loop, the given agents first, then the other CAVs by id; node
    features = observations. With `hdv_nodes` (beyond the paper), the HDVs of the driving loop
    follow by id as a second node type: the same features of the HDV (its ego, the lanes) and
    one more column for every node, 1 for an HDV and 0 for a CAV.

    Decision: the driving loop is the box plus the last `graph.node_range_m` metres of the
    inbound lanes. Vehicles queued further back are summarised by the lane features; with
    whole 100 m approaches a jammed junction holds over a hundred CAVs, and the conflict
    relation alone then gives thousands of edges per step."""
    chosen = set(agents)
    near = cfg.graph.node_range_m
    loop = [vid for vid, st in snap.vehicles.items() if st.in_box or (st.inbound and st.dist_m <= near)]
    others = sorted(vid for vid in loop if snap.vehicles[vid].is_cav and vid not in chosen)
    ids = [a for a in agents if a in snap.vehicles] + others
    hdvs = sorted(vid for vid in loop if not snap.vehicles[vid].is_cav) if hdv_nodes else []
    n_cav = len(ids)
    ids += hdvs
    lanes = lane_features(cfg, snap, inbound_lanes)
    width = obs_dim(len(inbound_lanes))
    features = np.zeros((len(ids), width + (1 if hdv_nodes else 0)), dtype=np.float32)
    for i, vid in enumerate(ids):
        features[i, :EGO_DIM] = ego_features(cfg, snap.vehicles[vid])
        features[i, EGO_DIM:width] = lanes
    if hdv_nodes:
        features[n_cav:, width] = 1.0
    return GraphInput(
        ids=tuple(ids),
        movements=tuple(snap.vehicles[v].movement for v in ids),
        xy_m=np.array([(snap.vehicles[v].x_m, snap.vehicles[v].y_m) for v in ids]).reshape(-1, 2),
        features=features,
        agent=np.array([v in chosen for v in ids], dtype=bool),
    )
