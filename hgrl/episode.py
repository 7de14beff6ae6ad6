"""One episode of a controller on one scenario: the loop, the controller and observer protocols,
and the result row computed from SUMO's outputs."""

from __future__ import annotations

import math
import tempfile
from pathlib import Path
from typing import Any, Protocol

import pandas as pd

from hgrl import __version__, metrics, scenario
from hgrl.config import Config
from hgrl.env.core import IntersectionEnv

StepResult = tuple[dict, dict, dict, dict, dict]  # ParallelEnv.step: obs, rewards, terms, truncs, infos


class Controller(Protocol):
    """What acts in an episode: a rule, a trained policy, or a training collector."""

    name: str
    signalized: bool  # runs on the network with the fixed-time signal plan
    controls_cavs: bool  # CAVs in the control zone are agents of this controller
    env_class: type[IntersectionEnv]  # the environment it drives
    junction_type: str | None  # SUMO type of the unsignalized junction; None: scenario.junction_type
    last: dict[str, Any]  # the latest step's graph, Go probabilities, values, attention ({} if none)

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        """Actions of env.agents at the current step."""
        ...

    def observe(self, env: IntersectionEnv, result: StepResult) -> None:
        """What the step it acted on returned (training collectors record it)."""
        ...


class BaseController:
    """Defaults of the protocol: the Stop/Go environment, nothing to observe, no policy outputs."""

    name = "base"
    signalized = False
    controls_cavs = True
    env_class = IntersectionEnv
    junction_type: str | None = None
    last: dict[str, Any] = {}  # never mutated: a controller with outputs assigns its own dict

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        raise NotImplementedError

    def observe(self, env: IntersectionEnv, result: StepResult) -> None:
        return None


class Observer(Protocol):
    """Sees an episode without acting on it (e.g. `hgrl.recording.recorder.EpisodeRecorder`)."""

    def begin(self, env: IntersectionEnv, controller: Controller, scn: scenario.Scenario) -> None:
        """After the reset."""
        ...

    def step(self, env: IntersectionEnv, result: StepResult, controller: Controller) -> None:
        """After every decision step."""
        ...

    def end(self, row: dict) -> None:
        """With the metrics row of a finished episode."""
        ...

    def abort(self) -> None:
        """The episode failed: discard whatever was written."""
        ...


def drive(env, controller, scn, observer=None) -> None:
    """One episode of `env` from its reset to its end, `controller` acting at every decision
    step and `observer` (a recording) seeing each; the simulation closed however it ends (the
    intersection's and the network's episodes alike)."""
    try:
        env.reset()
        if observer is not None:
            observer.begin(env, controller, scn)
        while not env.done:
            result = env.step(controller.act(env))
            controller.observe(env, result)
            if observer is not None:
                observer.step(env, result, controller)
    finally:
        env.close()


def run_episode(
    cfg: Config,
    controller: Controller,
    intersection: str,
    demand_vph: float,
    penetration: float,
    seed: int,
    horizon_s: float | None = None,
    scenario_dir: str | Path = "data/scenarios",
    sumo_dir: str | Path | None = None,
    observer: Observer | None = None,
    ssm: bool = True,
    gui: bool = False,
) -> tuple[dict, pd.DataFrame]:
    """One episode; returns (result row, per-vehicle table). With `ssm` the row has the surrogate
    safety measures (metrics.SAFETY_METRICS; training episodes skip the device, which costs about
    half a simulation). With `gui` it runs in sumo-gui (hgrl.sim). An observer of a failed
    episode is told to abort before the error propagates."""
    if controller.junction_type is not None:
        cfg = cfg.replace("scenario", junction_type=controller.junction_type)
    scn = scenario.build(
        cfg,
        intersection,
        demand_vph,
        penetration,
        seed,
        signalized=controller.signalized,
        horizon_s=horizon_s,
        out_dir=scenario_dir,
    )
    try:
        with tempfile.TemporaryDirectory() as tmp:
            out_dir = Path(sumo_dir) if sumo_dir is not None else Path(tmp)
            env = controller.env_class(
                cfg,
                scn,
                output_dir=out_dir,
                control=controller.controls_cavs,
                ssm=ssm,
                gui=gui,
                read_every_step=observer is not None,  # a recording's map shows the exit lanes too
            )
            drive(env, controller, scn, observer)
            row, vehicles = episode_row(cfg, scn, env, controller.name)
        if observer is not None:
            observer.end(row)
    except BaseException:
        if observer is not None:
            observer.abort()
        raise
    return row, vehicles


def episode_row(
    cfg: Config, scn: scenario.Scenario, env: IntersectionEnv, controller: str
) -> tuple[dict, pd.DataFrame]:
    """The result row (metrics.METRICS and the scenario's parameters) of a closed episode, and its
    per-vehicle table, from SUMO's output files."""
    stats = metrics.read_statistics(env.outputs.statistics)
    vehicles = metrics.vehicle_table(scn.route_file, env.outputs.tripinfo, stats["sim_end_s"])
    row = metrics.episode_metrics(vehicles, cfg.episode.warmup_s, scn.horizon_s)
    counters = env.counters
    row.update(
        collisions=metrics.count_collisions(env.outputs.collisions),
        emergency_brakes=stats["emergency_brakes"],
        teleports=stats["teleports"],
        overrides=counters.overrides,
        decisions=counters.decisions,
        override_rate=counters.overrides / counters.decisions if counters.decisions else 0.0,
        hold_releases=counters.hold_releases,
        resolver_diff_share=(
            (counters.resolver_diff / counters.decisions if counters.decisions else 0.0)
            if env.has_resolver
            else math.nan
        ),
        deadlock_s=counters.deadlock_s,
        locked_up=int(counters.locked_up),
        drain_limit_hit=int(counters.drain_limit_hit),
        sim_end_s=stats["sim_end_s"],
        **env.extra_row(),
    )
    if env.outputs.ssm is not None:
        s = cfg.safety
        row.update(
            metrics.safety_metrics(
                metrics.read_ssm(env.outputs.ssm),
                vehicles,
                cfg.episode.warmup_s,
                scn.horizon_s,
                caps_s=(s.ttc_log_s, s.pet_log_s),
                conflict_s=(s.ttc_conflict_s, s.pet_conflict_s),
            )
        )
    row.update(
        controller=controller,
        intersection=scn.intersection,
        demand_vph=scn.demand_vph,
        penetration=scn.penetration,
        seed=scn.seed,
        horizon_s=scn.horizon_s,
        warmup_s=cfg.episode.warmup_s,
        drain_max_s=cfg.episode.drain_max_s,
        step_length_s=cfg.sumo.step_length_s,
        conflict_source=cfg.env.conflict_source,
        junction_type="traffic_light" if scn.signalized else cfg.scenario.junction_type,
        # the faults of the run (params.yaml `faults`; all 0 / false: the paper's setting)
        fault_position_noise_m=cfg.faults.position_noise_m,
        fault_speed_noise_mps=cfg.faults.speed_noise_mps,
        fault_delay_steps=cfg.faults.delay_steps,
        fault_loss_prob=cfg.faults.loss_prob,
        fault_hdv_variability=int(cfg.faults.hdv_variability),
        sumo_version=scenario.sumo_version(),
        hgrl_version=__version__,
    )
    return row, vehicles
