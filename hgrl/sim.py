"""The only module that imports libsumo: start, step, subscriptions and close of one simulation."""

from __future__ import annotations

import multiprocessing as mp
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.context import BaseContext
from pathlib import Path

import libsumo
from libsumo import _libsumo  # the functions libsumo's Python wrappers call: the hot path calls them directly
from libsumo import constants as tc  # re-exported: the variable ids of subscription results

from hgrl.scenario import Scenario, sumo_binary

# Speed modes (SUMO TraCI "speed mode" bit set): bit0 safe speed, bit1 max accel, bit2 max decel,
# bit3 right of way at intersections, bit4 brake hard for red lights.
SPEED_MODE_DEFAULT = 31
SPEED_MODE_GO = 0b10111  # safe speed, accel/decel limits kept; junction right of way ignored
SPEED_MODE_SAFE_SPEED = 0b00001  # safe speed only (car following); no accel/decel bounds, no right of way
SPEED_MODE_STOP = 0b10011  # as GO, and a commanded stop may brake harder than `decel`

# Vehicle variables of every step (subscribed per vehicle from its departure, hgrl.env.reader).
STEP_VARS = (tc.VAR_LANE_ID, tc.VAR_LANEPOSITION, tc.VAR_SPEED)
# And of a decision step (read then only, unless every step needs them: hgrl.env.reader).
DECISION_VARS = (
    tc.VAR_ACCELERATION,
    tc.VAR_POSITION,
    tc.VAR_ANGLE,
    tc.VAR_WAITING_TIME,
    tc.VAR_ACCUMULATED_WAITING_TIME,
)

# What a saved state holds beyond SUMO's defaults: the random number generators, and positions
# and speeds to 10 decimals (the default 2 rounds them to cm), so that a simulation loading it
# continues as close to the saving one as SUMO's state files allow.
STATE_ARGS = ("--save-state.rng", "true", "--save-state.precision", "10")
# What a simulation that loads such a state needs: the whole route file read at the start. With
# SUMO's incremental reading the loaded run inserts route-file vehicles the saving run does not
# (measured: 27 vehicles against 21 one step after loading at t = 25 s, I 900 veh/h, 60 s of demand); with it, the
# counts are the saving run's.
LOAD_ARGS = ("--route-steps", "0")

_active: Simulation | None = None


class SimulationFailed(RuntimeError):
    """SUMO could not be started."""


class SimulationAlreadyRunning(RuntimeError):
    """libsumo holds one simulation per process; a second start would silently replace the first."""


def worker_context() -> BaseContext:
    """The start method of processes that run simulations (rollout and evaluation workers).
    Fork where the OS has it: the child starts with this process's imports (PyTorch and PyTorch
    Geometric take about 10 s to import; a spawned worker pays that again). Fork copies a
    running libsumo simulation too, so this process must not hold one."""
    if _active is not None:
        raise SimulationAlreadyRunning("start worker processes before this process starts a simulation")
    return mp.get_context("fork" if "fork" in mp.get_all_start_methods() else "spawn")


@dataclass(frozen=True)
class SumoOutputs:
    tripinfo: Path
    collisions: Path
    statistics: Path
    ssm: Path | None = None  # surrogate safety measures (SUMO's ssm device), None: no device


@dataclass(frozen=True)
class SsmDevice:
    """SUMO's ssm device on every vehicle: an encounter within `range_m` is logged once its
    time-to-collision falls below `ttc_s` or its post-encroachment time below `pet_s`, with the
    extreme values only (no trajectories). It measures and never acts: trajectories are the same
    with and without it (a test checks it)."""

    range_m: float
    ttc_s: float
    pet_s: float


def sumo_args(
    scn: Scenario,
    step_length_s: float,
    emergency_threshold: float,
    out: SumoOutputs,
    ssm: SsmDevice | None = None,
) -> list[str]:
    """SUMO command line for one episode (SPEC section 2); with `ssm` (and `out.ssm`), the
    surrogate safety measures of every vehicle."""
    return _base_args(scn, step_length_s, emergency_threshold, out) + _ssm_args(ssm, out.ssm)


def episode_args(cfg, scn, output_dir: Path, ssm: bool) -> tuple[SumoOutputs, list[str]]:
    """The output files of one episode in `output_dir` (made if missing) and its SUMO command
    line, with the ssm device of `cfg.safety` on every vehicle when `ssm` (both environments
    start their episodes with it)."""
    output_dir.mkdir(parents=True, exist_ok=True)
    outputs = SumoOutputs(
        tripinfo=output_dir / "tripinfo.xml",
        collisions=output_dir / "collisions.xml",
        statistics=output_dir / "statistics.xml",
        ssm=output_dir / "ssm.xml" if ssm else None,
    )
    safety = cfg.safety
    device = SsmDevice(safety.range_m, safety.ttc_log_s, safety.pet_log_s) if ssm else None
    return outputs, sumo_args(scn, cfg.sumo.step_length_s, cfg.sumo.emergency_brake_threshold, outputs, device)


def _ssm_args(ssm: SsmDevice | None, file: Path | None) -> list[str]:
    if ssm is None:
        return []
    if file is None:
        raise ValueError("sumo_args: an ssm device needs SumoOutputs.ssm, the file it writes")
    return [
        "--device.ssm.probability",
        "1",  # its equipment draw has an RNG of its own: the scenario's randomness is untouched
        "--device.ssm.measures",
        "TTC PET",
        "--device.ssm.thresholds",
        f"{ssm.ttc_s} {ssm.pet_s}",
        "--device.ssm.range",
        str(ssm.range_m),
        "--device.ssm.trajectories",
        "false",
        "--device.ssm.write-na",
        "false",
        "--device.ssm.file",
        str(file),
    ]


def _base_args(scn: Scenario, step_length_s: float, emergency_threshold: float, out: SumoOutputs) -> list[str]:
    return [
        sumo_binary("sumo"),
        "--net-file",
        str(scn.net_file),
        "--route-files",
        str(scn.route_file),
        "--step-length",
        str(step_length_s),
        "--seed",
        str(scn.seed),
        "--time-to-teleport",
        "-1",
        "--collision.check-junctions",
        "true",
        "--collision.action",
        "warn",
        "--collision-output",
        str(out.collisions),
        "--device.emissions.probability",
        "1",
        "--emissions.volumetric-fuel",
        "true",  # fuel in mL
        "--tripinfo-output",
        str(out.tripinfo),
        "--tripinfo-output.write-unfinished",
        "true",
        "--statistic-output",
        str(out.statistics),
        "--emergencydecel.warning-threshold",
        str(emergency_threshold),
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--duration-log.disable",
        "true",
    ]


@dataclass
class HotPath:
    """The SUMO calls of every step, as plain functions: libsumo's own (`_libsumo`), without the
    Python wrapper each of libsumo's calls goes through (a frame and its argument handling, a
    measurable share of a step at tens of thousands of calls an episode); TraCI's for sumo-gui."""

    step: Callable[[float], None]
    time: Callable[[], float]
    departed: Callable[[], tuple[str, ...]]
    results: Callable[[], dict]
    subscribe: Callable[[str, tuple[int, ...]], None]
    unsubscribe: Callable[[str], None]
    set_speed: Callable[[str, float], None]
    set_speed_mode: Callable[[str, int], None]
    acceleration: Callable[[str], float]
    position: Callable[[str], tuple[float, float]]
    angle: Callable[[str], float]
    waiting: Callable[[str], float]
    accumulated_waiting: Callable[[str], float]

    @classmethod
    def of(cls, api) -> HotPath:
        if api is libsumo:
            f = _libsumo
            return cls(
                f.simulation_step,  # libsumo's simulationStep also runs step listeners: we have none
                f.simulation_getTime,
                f.simulation_getDepartedIDList,
                f.vehicle_getAllSubscriptionResults,
                f.vehicle_subscribe,
                f.vehicle_unsubscribe,
                f.vehicle_setSpeed,
                f.vehicle_setSpeedMode,
                f.vehicle_getAcceleration,
                f.vehicle_getPosition,
                f.vehicle_getAngle,
                f.vehicle_getWaitingTime,
                f.vehicle_getAccumulatedWaitingTime,
            )
        v, sim = api.vehicle, api.simulation
        return cls(
            api.simulationStep,
            sim.getTime,
            sim.getDepartedIDList,
            v.getAllSubscriptionResults,
            v.subscribe,
            v.unsubscribe,
            v.setSpeed,
            v.setSpeedMode,
            v.getAcceleration,
            v.getPosition,
            v.getAngle,
            v.getWaitingTime,
            v.getAccumulatedWaitingTime,
        )


class Simulation:
    """One running SUMO simulation in this process, through libsumo; with `gui`, in sumo-gui
    through TraCI instead (same API, a socket per call: for watching an episode, not for speed)."""

    def __init__(self, args: list[str], gui: bool = False):
        global _active
        if _active is not None:
            raise SimulationAlreadyRunning(
                "a SUMO simulation is already running in this process; libsumo holds only one. "
                "Close it first, or run parallel environments in subprocesses."
            )
        if gui:
            import traci  # noqa: PLC0415  (start-up cost: only a watched episode talks TraCI)

            # sumo-gui starts playing at once and closes at the end (its toolbar's delay slows it).
            args = [sumo_binary("sumo-gui"), *args[1:], "--start", "--quit-on-end"]
            try:
                traci.start(args)
            except (traci.exceptions.FatalTraCIError, OSError) as err:
                raise SimulationFailed(
                    f"sumo-gui did not start (it needs a display: DISPLAY is unset?): {err}"
                ) from None
            api = traci
        else:
            libsumo.start(args)
            api = libsumo
        self.api = api
        self.vehicle, self.lane = api.vehicle, api.lane
        self.simulation, self.trafficlight = api.simulation, api.trafficlight
        self.fast = HotPath.of(api)
        _active = self
        self.closed = False

    def subscribe_vehicle(self, vid: str, variables: tuple[int, ...]) -> None:
        """Subscribe `variables` of one vehicle; its results come with `vehicle_results`."""
        self.fast.subscribe(vid, variables)

    def unsubscribe_vehicle(self, vid: str) -> None:
        self.fast.unsubscribe(vid)

    def vehicle_results(self) -> dict[str, dict[int, object]]:
        """Every subscribed vehicle's variables after the last step, by id in sorted order."""
        return self.fast.results()

    def departed_ids(self) -> tuple[str, ...]:
        """Vehicles inserted in the last step."""
        return self.fast.departed()

    def vehicle_ids(self) -> tuple[str, ...]:
        """Vehicles in the network."""
        return self.vehicle.getIDList()

    def step(self, until_s: float = 0.0) -> None:
        self.fast.step(until_s)

    def time_s(self) -> float:
        return self.fast.time()

    def arrived_number(self) -> int:
        """Vehicles that left the network in the last step."""
        return self.simulation.getArrivedNumber()

    def collision_number(self) -> int:
        """Collisions SUMO detected in the last step."""
        return len(self.simulation.getCollisions())

    def min_expected(self) -> int:
        """Vehicles in the network plus those still waiting to be inserted."""
        return self.simulation.getMinExpectedNumber()

    def save_state(self, path: str | Path) -> None:
        """Write the simulation state to `path` (SUMO's `saveState`; start with STATE_ARGS)."""
        self.simulation.saveState(str(path))

    def load_state(self, path: str | Path) -> None:
        """Replace the simulation by the state saved at `path`. SUMO drops the subscriptions and
        every vehicle's speed mode and commanded speed: the caller sets them again."""
        try:
            self.simulation.loadState(str(path))
        except self.api.TraCIException as err:
            raise SimulationFailed(f"cannot load the saved state {path}: {err}") from None

    def vehicle_count(self) -> int:
        """Vehicles in the network."""
        return self.vehicle.getIDCount()

    def pending_count(self) -> int:
        """Vehicles due to be inserted that SUMO could not insert yet."""
        return len(self.simulation.getPendingVehicles())

    def close(self) -> None:
        global _active
        if not self.closed:
            self.api.close()
            self.closed = True
            if _active is self:
                _active = None

    def __enter__(self) -> Simulation:
        return self

    def __exit__(self, *exc) -> None:
        self.close()
