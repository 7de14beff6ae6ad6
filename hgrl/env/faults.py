"""Sensing and V2X faults of what the policy observes, and HDV variability (issue 16, beyond the paper).

The faults act on a copy of the snapshot that the policy's observation and graph input are built
from; the snapshot SUMO, the resolver, the reward and the metrics use is never touched. Each fault
draws from a numpy Generator of its own, seeded from the episode seed and the fault's stream
number, so switching one on changes neither the scenario's draws, SUMO's, nor another fault's.

What the policy sees of the traffic at a decision step, with every fault on:
- its own vehicle (the ego): the current state, measured with noise (local sensing, never
  delayed or lost); a position error moves the along-lane readings (distance to the line, box
  progress) with it;
- every other vehicle: its V2X message, the state measured with noise `delay_steps` decision
  intervals ago, or, if this step's message is lost, the last one received (a vehicle from which
  nothing was received yet is not observed);
- the lane queues and waits (V2I): as they were `delay_steps` decision intervals ago.

Decision: a message is lost for every receiver at once (a lost broadcast): the graph input is one
graph shared by all agents, whose node features cannot differ per observer.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Callable
from typing import NamedTuple

import numpy as np

from hgrl.config import FaultsConfig, Spread, VehiclesConfig
from hgrl.env.state import Snapshot, VehicleState

# Stream numbers: each fault draws from np.random.SeedSequence([seed, FAULTS_TAG, stream]), apart
# from the scenario's SeedSequence(seed).spawn(...) streams and from each other.
FAULTS_TAG = 16
NOISE_STREAM, LOSS_STREAM, HDV_STREAM = 0, 1, 2


def fault_rng(seed: int, stream: int, *key: int) -> np.random.Generator:
    """The Generator of one fault stream of one episode seed (and optional sub-key, e.g. a time)."""
    return np.random.default_rng(np.random.SeedSequence([seed, FAULTS_TAG, stream, *key]))


def noisy_snapshot(
    snap: Snapshot, position_std_m: float, speed_std_mps: float, seed: int, lane_length_m: Callable[[str], float]
) -> Snapshot:
    """The snapshot as measured: x, y + N(0, position_std_m) each, speed + N(0, speed_std_mps)
    clipped at 0. The draw is a function of (seed, time, vehicle set) alone, so the state a vehicle
    measured at time t is the same whether it is read as the ego at t or as a V2X message later.

    The along-lane readings move with the position: the error's component along the direction of
    travel shortens the distance to the stop line `dist_m` (clipped at 0) and advances the box
    progress (by that component over the internal lane's length, `lane_length_m(lane)`; clipped
    to [0, 1]). Decision: the lane a vehicle reports is exact (map matching), so `inbound` and
    `in_box` are not changed, nor are the lanes' queues and waits (V2I counts)."""
    ids = sorted(snap.vehicles)
    rng = fault_rng(seed, NOISE_STREAM, round(snap.time_s * 1000))
    noise = rng.standard_normal((len(ids), 3))
    vehicles = {}
    for vid, (nx, ny, nv) in zip(ids, noise, strict=True):
        st = snap.vehicles[vid]
        dx, dy = position_std_m * float(nx), position_std_m * float(ny)
        heading = math.radians(st.heading_deg)
        along = dx * math.sin(heading) + dy * math.cos(heading)  # metres further along the lane
        vehicles[vid] = st._replace(
            x_m=st.x_m + dx,
            y_m=st.y_m + dy,
            speed_mps=max(0.0, st.speed_mps + speed_std_mps * float(nv)),
            dist_m=max(0.0, st.dist_m - along) if st.inbound else st.dist_m,
            box_progress=min(max(st.box_progress + along / lane_length_m(st.lane), 0.0), 1.0)
            if st.in_box
            else st.box_progress,
        )
    return Snapshot(snap.time_s, vehicles, snap.queue_veh, snap.queue_wait_s)


class ObservationFaults:
    """Noise, delay and loss of one episode, applied to the snapshots the env records.

    `record` takes every simulation step's true snapshot (the delay buffer); `observe` is called
    once per decision step and returns the policy's view of it, with the ego states to overlay."""

    def __init__(self, cfg: FaultsConfig, seed: int, delay_sim_steps: int, lane_length_m: Callable[[str], float]):
        self.cfg = cfg
        self.seed = seed
        self.lane_length_m = lane_length_m
        self.history: deque[Snapshot] = deque(maxlen=delay_sim_steps + 1)
        self.loss_rng = fault_rng(seed, LOSS_STREAM)
        self.received: dict[str, VehicleState] = {}  # vehicle -> its last message received

    def record(self, snap: Snapshot) -> None:
        self.history.append(snap)

    def _measured(self, snap: Snapshot) -> Snapshot:
        c = self.cfg
        if not (c.position_noise_m or c.speed_noise_mps):
            return snap
        return noisy_snapshot(snap, c.position_noise_m, c.speed_noise_mps, self.seed, self.lane_length_m)

    def observe(self, snap: Snapshot) -> tuple[Snapshot, dict[str, VehicleState]]:
        """(the V2X view of the other vehicles and the lanes, the measured current states for the
        egos) at the current true snapshot `snap`."""
        sent = self._measured(self.history[0] if self.history else snap)  # delay_steps old (or now)
        q = self.cfg.loss_prob
        view: dict[str, VehicleState] = {}
        for vid in sorted(sent.vehicles):  # sorted: the loss draws do not depend on dict order
            if q and self.loss_rng.random() < q:
                if vid in self.received:
                    view[vid] = self.received[vid]
            else:
                view[vid] = sent.vehicles[vid]
        self.received = dict(view)  # vehicles out of range are forgotten
        ego = self._measured(snap).vehicles
        return Snapshot(snap.time_s, view, sent.queue_veh, sent.queue_wait_s), ego


def policy_snapshot(view: Snapshot, ego: dict[str, VehicleState], agents: list[str]) -> Snapshot:
    """The view with the agents' own (measured, current) states in place of their messages."""
    vehicles = dict(view.vehicles)
    vehicles.update({a: ego[a] for a in agents if a in ego})
    return Snapshot(view.time_s, vehicles, view.queue_veh, view.queue_wait_s)


# -- HDV variability ------------------------------------------------------------------------


class HDVParams(NamedTuple):
    """The car-following parameters one HDV drives with."""

    accel_mps2: float
    decel_mps2: float
    tau_s: float
    speed_factor: float
    sigma: float  # SUMO's IDM ignores it (getImperfection reports -1); a Krauss vType would dawdle


def truncated_normal(rng: np.random.Generator, spread: Spread, mean: float, n: int) -> np.ndarray:
    """n draws of N(mean, spread.std) redrawn until in [spread.low, spread.high]."""
    if spread.std == 0:
        return np.full(n, min(max(mean, spread.low), spread.high))
    out = rng.normal(mean, spread.std, n)
    bad = (out < spread.low) | (out > spread.high)
    for _ in range(1000):
        if not bad.any():
            return out
        out[bad] = rng.normal(mean, spread.std, int(bad.sum()))
        bad = (out < spread.low) | (out > spread.high)
    return np.clip(out, spread.low, spread.high)  # bounds far in a tail: clip what is left


def hdv_parameters(cfg: FaultsConfig, vehicles: VehiclesConfig, seed: int, ids: list[str]) -> dict[str, HDVParams]:
    """The parameters of each vehicle of `ids` (route-file order), a function of (seed, ids) only:
    drawn for every vehicle of the file, so a vehicle keeps its values at any penetration."""
    h = cfg.hdv
    rng = fault_rng(seed, HDV_STREAM)
    n = len(ids)
    cols = (
        truncated_normal(rng, h.accel_mps2, vehicles.accel_mps2 if h.accel_mps2.mean is None else h.accel_mps2.mean, n),
        truncated_normal(rng, h.decel_mps2, vehicles.decel_mps2 if h.decel_mps2.mean is None else h.decel_mps2.mean, n),
        truncated_normal(rng, h.tau_s, vehicles.tau_s if h.tau_s.mean is None else h.tau_s.mean, n),
        truncated_normal(rng, h.speed_factor, h.speed_factor.mean, n),
        truncated_normal(rng, h.sigma, h.sigma.mean, n),
    )
    return {vid: HDVParams(*(float(c[i]) for c in cols)) for i, vid in enumerate(ids)}
