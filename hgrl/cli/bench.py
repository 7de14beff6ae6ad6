"""Benchmarks that print figures:
`python -m hgrl.cli.bench env|train|attention|record|planner|network|convergence|cores`."""

from __future__ import annotations

import argparse
import dataclasses
import math
import resource
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from hgrl import config, scenario
from hgrl.baselines.order_planner import OrderPlanner
from hgrl.baselines.planner import Planner
from hgrl.baselines.rules import ResolverOnly
from hgrl.cli.common import act_on_one_thread
from hgrl.config import ConfigError
from hgrl.env.core import IntersectionEnv
from hgrl.env.lookahead import PlannerEnv
from hgrl.env.state import GO
from hgrl.episode import run_episode
from hgrl.learn.jobs import episode_jobs, play
from hgrl.sim import HotPath, Simulation, SumoOutputs, sumo_args


class _LoggedSimulation(Simulation):
    """A simulation that logs every call the environment makes of SUMO's hot path (`HotPath`),
    by the number of steps simulated before it: the environment's own traffic and reading, to
    replay in raw libsumo."""

    def __init__(self, args: list[str], log: list[list[tuple[str, tuple]]]):
        super().__init__(args)
        fast = self.fast

        def logged(name: str):
            f = getattr(fast, name)

            def call(*a):
                if name == "step":
                    log.append([])
                else:
                    log[-1].append((name, a))
                return f(*a)

            return call

        self.fast = HotPath(**{f.name: logged(f.name) for f in dataclasses.fields(HotPath)})


class _LoggedEnv(IntersectionEnv):
    def __init__(self, *args, **kwargs):
        super().__init__(*args, **kwargs)
        self.log: list[list[tuple[str, tuple]]] = [[]]

    def _start_simulation(self, args: list[str]) -> Simulation:
        return _LoggedSimulation(args, self.log)


_COMMANDS = ("set_speed", "set_speed_mode")
# pipeline/<group>/dvc.yaml: the stage groups beside dvc.yaml (the cap study, a study of the method, apart)
STAGE_GROUPS = ("robustness-study", "network-study", "order-study", "yan-study", "variants-study")


def _replay(scn: scenario.Scenario, cfg: config.Config, log: list, out_dir: Path, reading: bool) -> float:
    """Raw libsumo driving the logged traffic: the logged speed commands before each step (with
    `reading`, every logged call: the clock, the departures, the subscriptions, their results and
    the decision steps' reads too, as the environment makes them); wall seconds of the stepping.
    The HDVs' own parameters (`faults.hdv_variability`) are not replayed: bench them off."""
    out = SumoOutputs(*(out_dir / n for n in ("trip.xml", "coll.xml", "stat.xml")))
    out_dir.mkdir(parents=True, exist_ok=True)
    raw = Simulation(sumo_args(scn, cfg.sumo.step_length_s, cfg.sumo.emergency_brake_threshold, out))
    fast = raw.fast
    calls = [[(getattr(fast, n), a) for n, a in k if reading or n in _COMMANDS] for k in log]
    step = fast.step
    start = time.perf_counter()
    for k in calls[:-1]:
        for f, a in k:
            f(*a)
        step(0.0)
    wall = time.perf_counter() - start
    raw.close()
    return wall


def _own_split(env: IntersectionEnv) -> list[tuple[str, float]]:
    """cProfile of one all-Go episode: the share of its time per module of ours and per SUMO call."""
    import cProfile  # noqa: PLC0415
    import pstats  # noqa: PLC0415

    prof = cProfile.Profile()
    prof.enable()
    _all_go(env)
    prof.disable()
    by: dict[str, float] = {}
    for (file, _, name), (_, _, tottime, _, _) in pstats.Stats(prof).stats.items():  # type: ignore[attr-defined]
        if "libsumo" in name:
            key = "SUMO " + name.split("_libsumo.")[-1].split(" ")[-1].rstrip(">}")
        elif "/hgrl/" in file:
            key = "hgrl/" + file.rsplit("/hgrl/", 1)[1]
        else:
            key = "other (Python, numpy)"
        by[key] = by.get(key, 0.0) + tottime
    total = sum(by.values())
    return sorted(((k, v / total) for k, v in by.items()), key=lambda kv: -kv[1])


def _all_go(env: IntersectionEnv) -> tuple[int, int]:
    """One episode with every agent Go: (decision steps, decisions)."""
    env.reset()
    decisions = steps = 0
    while not env.done:
        decisions += len(env.agents)
        env.step(dict.fromkeys(env.agents, GO))
        steps += 1
    env.close()
    return steps, decisions


def bench_env(
    cfg: config.Config, intersection: str, demand: float, penetration: float, seed: int, repeats: int = 3
) -> dict:
    """The environment with every agent Go (observations, rewards, resolver, speed commands)
    against raw libsumo driving the same traffic: SUMO replaying, step by step, the commands the
    environment sent (the same vehicles on the same trajectories), without and with what the
    environment reads of SUMO (its subscriptions and reads, their results unused); and SUMO
    driving every vehicle itself (its own junction rules: other traffic). Best of `repeats`."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        scn = scenario.build(cfg, intersection, demand, penetration, seed, out_dir=tmp / "scn")
        logged = _LoggedEnv(cfg, scn, output_dir=tmp / "log")
        _all_go(logged)
        log = logged.log
        env = IntersectionEnv(cfg, scn, output_dir=tmp / "env")
        env_wall, raw_wall, read_wall, own_wall = [], [], [], []
        for i in range(repeats):
            start = time.perf_counter()
            env_steps, decisions = _all_go(env)
            env_wall.append(time.perf_counter() - start)
            raw_wall.append(_replay(scn, cfg, log, tmp / f"raw{i}", reading=False))
            read_wall.append(_replay(scn, cfg, log, tmp / f"read{i}", reading=True))
            own_out = SumoOutputs(*(tmp / f"own{i}" / n for n in ("trip.xml", "coll.xml", "stat.xml")))
            own_out.tripinfo.parent.mkdir()
            own = Simulation(sumo_args(scn, cfg.sumo.step_length_s, cfg.sumo.emergency_brake_threshold, own_out))
            start = time.perf_counter()
            for _ in range(len(log) - 1):
                own.step()
            own_wall.append(time.perf_counter() - start)
            own.close()
        split = _own_split(env)
    n_steps = len(log) - 1
    sim_s = n_steps * cfg.sumo.step_length_s
    env_s, raw_s, read_s, own_s = (min(w) for w in (env_wall, raw_wall, read_wall, own_wall))
    return {
        "scenario": f"{intersection} {demand:g} veh/h p={penetration:g} seed={seed}",
        "simulated_s": sim_s,
        "sim_steps": n_steps,
        "commands": sum(n in _COMMANDS for k in log for n, _ in k),
        "sumo_calls": sum(len(k) for k in log) + len(log) - 1,
        "raw_steps_per_s": n_steps / raw_s,
        "read_steps_per_s": n_steps / read_s,
        "own_steps_per_s": n_steps / own_s,
        "env_sim_steps_per_s": n_steps / env_s,
        "env_steps_per_s": env_steps / env_s,
        "decisions_per_s": decisions / env_s,
        "ratio_env_to_raw": raw_s / env_s,
        "ratio_env_to_read": read_s / env_s,
        "ratio_read_to_raw": raw_s / read_s,
        "split": split,
    }


def _all_go_episode(args) -> tuple[int, float]:
    """One training episode with every agent always Go (the resolver alone, no policy), as the
    rollout plays it (scenario files included): (decisions, wall s)."""
    cfg_dict, intersection, penetration, job = args
    with tempfile.TemporaryDirectory() as tmp:
        start = time.perf_counter()
        row = play(config.from_dict(cfg_dict), ResolverOnly(), intersection, penetration, job, Path(tmp))
        return row["decisions"], time.perf_counter() - start


def _training(cfg: config.Config, method: str, intersection: str, penetration: float, seed: int):
    """(the run's params, its learner, its rollout workers) as `hgrl.learn.train` sets them up."""
    # Lazy for start-up cost: torch only for the learning benchmarks.
    import torch  # noqa: PLC0415

    from hgrl.learn.registry import METHODS, obs_dim_of  # noqa: PLC0415
    from hgrl.learn.rollout import RolloutWorkers  # noqa: PLC0415
    from hgrl.learn.train import training_config  # noqa: PLC0415
    from hgrl.model import ModelDims  # noqa: PLC0415

    cfg = training_config(cfg, method)
    with tempfile.TemporaryDirectory() as tmp:
        dims = ModelDims.from_config(cfg, obs_dim_of(cfg, method, intersection, tmp))
    torch.set_num_threads(cfg.ppo.torch_threads)
    return cfg, METHODS[method].learner(cfg, dims, seed), RolloutWorkers(cfg, method, dims, intersection, penetration)


# The functions timed in an in-process training episode, by section: (module or class, attribute).
# A section's nested calls (`observations` calling `observation`) count once.
def _acting_sections(method: str) -> dict[str, list[tuple[object, str]]]:
    # Lazy for start-up cost: torch only for the learning benchmarks.
    from hgrl.baselines import wang  # noqa: PLC0415
    from hgrl.graph import StepGraph  # noqa: PLC0415
    from hgrl.learn import ppo  # noqa: PLC0415
    from hgrl.methods import VARIANTS  # noqa: PLC0415
    from hgrl.model import ActorCritic  # noqa: PLC0415

    if method == "wang":
        return {
            "observations": [(wang, "observations"), (wang, "observation")],
            "policy forward": [(wang.DuelingQNetwork, "forward")],
        }
    if method in VARIANTS:
        return {
            "graph building": [(ppo, "graph_of"), (StepGraph, "arrays")],
            "policy forward": [(ActorCritic, "act"), (ActorCritic, "values")],
        }
    return {}


class _Timers:
    """Wraps the section functions for the duration of a `with` block, adding their wall time."""

    def __init__(self, sections: dict[str, list[tuple[object, str]]]):
        self.sections = sections
        self.seconds = dict.fromkeys(sections, 0.0)
        self._depth = dict.fromkeys(sections, 0)
        self._saved: list[tuple[object, str, object]] = []

    def _wrap(self, section: str, fn):
        def timed(*args, **kwargs):
            self._depth[section] += 1
            start = time.perf_counter()
            try:
                return fn(*args, **kwargs)
            finally:
                self._depth[section] -= 1
                if self._depth[section] == 0:
                    self.seconds[section] += time.perf_counter() - start

        return timed

    def __enter__(self) -> _Timers:
        for section, targets in self.sections.items():
            for owner, name in targets:
                fn = owner.__dict__[name] if isinstance(owner, type) else getattr(owner, name)
                self._saved.append((owner, name, fn))
                setattr(owner, name, self._wrap(section, fn))
        return self

    def __exit__(self, *exc) -> None:
        for owner, name, fn in reversed(self._saved):
            setattr(owner, name, fn)
        self._saved = []


def _rollout_split(
    cfg: config.Config, method: str, net, dims, intersection: str, penetration: float, jobs: list
) -> dict:
    """One update's episodes played in this process on one thread, as a worker plays them, with
    the method's acting sections timed: seconds per section, the environment the rest."""
    import torch  # noqa: PLC0415

    from hgrl.learn.registry import METHODS  # noqa: PLC0415
    from hgrl.learn.rollout import _network  # noqa: PLC0415

    local = _network(cfg, method, dims)
    local.load_state_dict(net.state_dict())
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    try:
        with tempfile.TemporaryDirectory() as tmp:
            for job in jobs:  # warm-up: compilation of the acting path, SUMO's start
                METHODS[method].episode(cfg, local, intersection, penetration, job, Path(tmp))
            with _Timers(_acting_sections(method)) as timers:
                start = time.perf_counter()
                for job in jobs:
                    METHODS[method].episode(cfg, local, intersection, penetration, job, Path(tmp))
                total = time.perf_counter() - start
    finally:
        torch.set_num_threads(threads)
    split = dict(timers.seconds)
    split["environment (the rest)"] = total - sum(split.values())
    return split


def bench_train(
    cfg: config.Config,
    intersection: str,
    penetration: float,
    method: str,
    seed: int,
    updates: int = 2,
    warmup: int = 1,
    split: bool = True,
) -> dict:
    """Training as `hgrl.learn.train` runs it (rollouts in the worker subprocesses or Ray actors of
    `cfg.runtime.backend`, the learner's update, compiled if configured), timed over `updates`
    updates after `warmup` updates (worker start-up, compilation); and the same episodes with
    every agent Go and no policy, in as many processes, for comparison. With `split`, the timed
    updates' sections (`Split`) and one update's episodes replayed in this process with the
    acting sections timed (`_rollout_split`)."""
    import multiprocessing as mp  # noqa: PLC0415

    from hgrl.learn.split import Split  # noqa: PLC0415

    cfg, learner, workers = _training(cfg, method, intersection, penetration, seed)
    rollout_s = update_s = warmup_s = 0.0
    decisions = 0
    jobs = []
    update_split: dict[str, float] = {}
    try:
        for it in range(warmup + updates):
            its_jobs = episode_jobs(cfg, intersection, seed, it, learner.epsilon(it))
            learner.split = Split() if it >= warmup else None
            t0 = time.perf_counter()
            results = workers.run(learner.net, its_jobs)
            t1 = time.perf_counter()
            learner.update(results, it)
            t2 = time.perf_counter()
            if it < warmup:
                warmup_s += t2 - t0
                continue
            jobs += its_jobs
            rollout_s += t1 - t0
            update_s += t2 - t1
            decisions += sum(r["decisions"] for r in results)
            for section, seconds in learner.split.seconds.items():
                update_split[section] = update_split.get(section, 0.0) + seconds
    finally:
        workers.close()
    learner.split = None
    rollout_split = {}
    if split:
        rollout_split = _rollout_split(cfg, method, learner.net, workers.dims, intersection, penetration, its_jobs)
    processes = max(cfg.ppo.workers, 1)
    with mp.get_context("spawn").Pool(processes) as pool:
        args = [(cfg.to_dict(), intersection, penetration, j) for j in jobs]
        pool.map(_all_go_episode, args[:processes])  # warm-up: imports, SUMO start-up
        start = time.perf_counter()
        go = pool.map(_all_go_episode, args)
        env_s = time.perf_counter() - start
    return {
        "updates": updates,
        "warmup": warmup,
        "episodes": len(jobs),
        "workers": cfg.ppo.workers,
        "decisions": decisions,
        "warmup_s": warmup_s,
        "rollout_s": rollout_s,
        "update_s": update_s,
        "rollout_per_s": decisions / rollout_s,
        "update_per_s": decisions / update_s,
        "end_to_end_per_s": decisions / (rollout_s + update_s),
        "env_per_s": sum(d for d, _ in go) / env_s,
        "update_ms_per_sample_epoch": 1000 * update_s / (decisions * cfg.ppo.update_epochs),
        "update_split_s": {k: v / updates for k, v in update_split.items()},  # per update
        "rollout_split_s": rollout_split,  # one update's episodes, in one process
    }


def bench_pg_noise(
    cfg: config.Config,
    intersection: str,
    seed: int,
    halves: tuple[int, ...] = (1, 4),
    updates: int = 0,
    batch: int | None = None,
    pairs: int = 1,
) -> list[dict]:
    """How much signal Yan's policy-gradient step has at a batch size: the cosine between the
    gradients of two disjoint half-batches of episodes (each `h` episodes, the learner's own loss
    and normaliser), at the initial policy of `seed` or after `updates` updates of `batch`
    episodes each (the study's `ppo.episodes_per_update` if None; the original's is 256). The
    measured batch is `pairs` pairs of the largest half, so every smaller half has more pairs.
    Near 0 the step is noise; near 1 the halves agree. One row per half size: the cosines of its
    disjoint pairs, their mean and spread (standard deviation; nan for one pair)."""
    cfg, learner, workers = _training(cfg, "yan", intersection, 1.0, seed)
    pre = cfg if batch is None else cfg.replace("ppo", episodes_per_update=batch)
    try:
        for it in range(updates):
            learner.update(workers.run(learner.net, episode_jobs(pre, intersection, seed, it)), it)
        n = 2 * max(halves) * pairs
        big = cfg.replace("ppo", episodes_per_update=n)
        results = workers.run(learner.net, episode_jobs(big, intersection, seed, updates))
    finally:
        workers.close()
    rows = []
    for h in halves:
        cosines = []
        for k in range(n // (2 * h)):
            a = learner.gradient(results[2 * k * h : (2 * k + 1) * h])
            b = learner.gradient(results[(2 * k + 1) * h : (2 * k + 2) * h])
            cosines.append(float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b))))
        rows.append(
            {
                "episodes_per_half": h,
                "pairs": len(cosines),
                "cosine": float(np.mean(cosines)),
                "spread": float(np.std(cosines, ddof=1)) if len(cosines) > 1 else math.nan,
                "cosines": cosines,
            }
        )
    return rows


class _ProbeEnv(PlannerEnv):
    """The planner's environment recording, every SUMO step of the real episode, the vehicles in
    the network or waiting for insertion and the arrivals (what a lookahead predicts); with
    `state_args` () the state is saved with SUMO's default options (2 decimals, no RNG)."""

    state_args = PlannerEnv.extra_sumo_args

    def reset(self, seed=None, options=None):
        self.extra_sumo_args = self.state_args
        self.real: list[tuple[float, int, int]] = []  # (time, in network + pending, arrived)
        self.timings: list[tuple[int, float]] = []  # (candidates, wall s) per lookahead
        self.probes: list[tuple[float, list]] = []  # (time, branches) per lookahead
        return super().reset(seed, options)

    def _sim_step(self, decision: bool = False) -> None:
        super()._sim_step(decision)
        self.real.append(
            (self.sim.time_s(), self.sim.vehicle_count() + self.sim.pending_count(), self.sim.arrived_number())
        )

    def _simulate(self, candidates, horizon_s):
        start = time.perf_counter()
        branches = super()._simulate(candidates, horizon_s)
        self.timings.append((len(candidates), time.perf_counter() - start))
        self.probes.append((self.snapshot.time_s, branches))
        return branches


class _Probe(Planner):
    """Branches where the planner would and simulates every candidate ahead, but executes the
    resolver's own action: the real episode is the resolver's, the truth of its lookahead."""

    name = "resolver"
    env_class = _ProbeEnv

    def act(self, env):
        self.env = env
        candidates = env.candidates(self.holdable)
        if len(candidates) > 1:
            env.lookahead(candidates)
        return candidates[0]


class _OrderProbe(OrderPlanner):
    """Plans where the order planner would and simulates every candidate order ahead, but
    executes no plan: the real episode is the resolver's, the truth of its lookahead of no plan."""

    name = "resolver"
    env_class = _ProbeEnv

    def plan(self, env):
        self.env = env
        plans = self.candidates(env)
        if len(plans) > 1:
            env.lookahead_plans(plans, env.cfg.order_planner.horizon_s)
        return ()


PROBES = {"planner": _Probe, "order_planner": _OrderProbe}


def bench_planner(
    cfg: config.Config,
    intersection: str,
    demand: float,
    penetration: float,
    seed: int,
    horizon_s: float | None,
    state_args: tuple[str, ...] | None = None,
    controller: str = "planner",
) -> dict:
    """The lookahead of the resolver's own action (the planner's first candidate, or the order
    planner's: no plan) against the real continuation of the same (resolver) episode, over the
    same window: total vehicle-seconds and arrivals; the spread of the candidates' scores it has
    to tell apart; and what a lookahead costs."""
    with tempfile.TemporaryDirectory() as tmp:
        probe = PROBES[controller](cfg, intersection, Path(tmp) / "scn")
        if state_args is not None:
            probe.env_class = type("ProbeEnv", (_ProbeEnv,), {"state_args": state_args})
        start = time.perf_counter()
        row, _ = run_episode(
            cfg, probe, intersection, demand, penetration, seed, horizon_s, Path(tmp) / "scn", ssm=False
        )
        wall = time.perf_counter() - start
        plain = time.perf_counter()
        ref, _ = run_episode(
            cfg, ResolverOnly(), intersection, demand, penetration, seed, horizon_s, Path(tmp) / "scn", ssm=False
        )
        resolver_wall = time.perf_counter() - plain
    env = probe.env
    dt = cfg.sumo.step_length_s
    t = np.array([r[0] for r in env.real])
    total = np.array([r[1] for r in env.real]) * dt
    arrived = np.array([r[2] for r in env.real])
    err_total, err_arr, rel, spread = [], [], [], []
    for t0, branches in env.probes:
        b = branches[0]
        window = (t > t0 + 1e-9) & (t <= t0 + b.sim_s + 1e-9)
        real_total, real_arrived = float(total[window].sum()), int(arrived[window].sum())
        err_total.append(b.total_s - real_total)
        err_arr.append(b.arrived - real_arrived)
        rel.append(abs(b.total_s - real_total) / max(real_total, 1e-9))
        spread.extend(abs(o.total_s - b.total_s) for o in branches[1:])
    cands = sum(n for n, _ in env.timings)
    look_wall = sum(w for _, w in env.timings)
    same = {k: row[k] for k in ("travel_time_s", "waiting_time_s", "n_arrived", "decisions")}
    return {
        "scenario": f"{intersection} {demand:g} veh/h p={penetration:g} seed={seed}",
        "lookaheads": len(env.probes),
        "candidates": cands,
        "mean_abs_total_err_s": float(np.mean(np.abs(err_total))) if err_total else math.nan,
        "mean_total_err_s": float(np.mean(err_total)) if err_total else math.nan,
        "mean_rel_total_err": float(np.mean(rel)) if rel else math.nan,
        "mean_abs_arrived_err": float(np.mean(np.abs(err_arr))) if err_arr else math.nan,
        "exact_share": float(np.mean([e == 0 for e in err_total])) if err_total else math.nan,
        "mean_candidate_spread_s": float(np.mean(spread)) if spread else math.nan,
        "real_unchanged": same == {k: ref[k] for k in same},
        "decisions": row["decisions"],
        "episode_wall_s": wall,
        "resolver_wall_s": resolver_wall,
        "decisions_per_s": row["decisions"] / wall,
        "resolver_decisions_per_s": ref["decisions"] / resolver_wall,
        "ms_per_candidate": 1e3 * look_wall / cands if cands else math.nan,
        "ms_per_lookahead_s": 1e3 * look_wall / row["lookahead_sim_s"] if cands else math.nan,
        "horizon_s": cfg.order_planner.horizon_s if controller == "order_planner" else cfg.planner.horizon_s,
        "controller": controller,
    }


def _timed(fn, repeats: int) -> float:
    fn()  # warm-up
    start = time.perf_counter()
    for _ in range(repeats):
        fn()
    return (time.perf_counter() - start) / repeats


def bench_attention(sizes=(10, 100, 1000, 10000), degree: int = 8, k: int = 4, repeats: int = 5) -> list[dict]:
    """Forward time of the Top-K sparse conflict attention against the dense N x N reference on
    random conflict graphs with `degree` incoming edges per node."""
    import torch  # noqa: PLC0415  (start-up cost, as above)

    from hgrl.model import TopKConflictAttention  # noqa: PLC0415

    torch.manual_seed(0)
    att = TopKConflictAttention(128, 32, k)
    rows = []
    for n in sizes:
        dst = torch.arange(n).repeat_interleave(degree)
        src = (dst + torch.randint(1, n, (n * degree,))) % n if n > 1 else dst
        edges = torch.stack([src, dst])
        h = torch.randn(n, 128)
        adjacency = torch.zeros(n, n, dtype=torch.bool)
        adjacency[dst, src] = True
        with torch.no_grad():
            sparse_s = _timed(lambda: att(h, edges), repeats)  # noqa: B023  (called right here)
            dense_s = _timed(lambda: att.forward_dense(h, adjacency)[0], repeats)  # noqa: B023
        rows.append({"n": n, "edges": int(edges.size(1)), "sparse_ms": 1000 * sparse_s, "dense_ms": 1000 * dense_s})
    return rows


def bench_record(
    cfg: config.Config,
    checkpoint: Path,
    intersection: str,
    demand: float,
    penetration: float,
    seed: int,
    out: Path,
    repeats: int = 2,
) -> dict:
    """One evaluation episode without and with recording (both files): best wall times, the CPU
    time of each (this process and its children: SUMO tools, the recording's writer process)
    for the best-wall run, and the files' sizes."""
    # Lazy for start-up cost: torch, rerun and mcap only for the recording benchmark.
    from hgrl.controllers import make_controller  # noqa: PLC0415
    from hgrl.episode import run_episode  # noqa: PLC0415
    from hgrl.recording.recorder import EpisodeRecorder  # noqa: PLC0415

    with tempfile.TemporaryDirectory() as scn:
        controller = make_controller(cfg, "hgrl", checkpoint, intersection, scn)
        act_on_one_thread()
        run_episode(cfg, controller, intersection, demand, penetration, seed, scenario_dir=scn)  # warm-up

        def plain() -> None:
            run_episode(cfg, controller, intersection, demand, penetration, seed, scenario_dir=scn)

        def recorded() -> None:
            observer = EpisodeRecorder(
                cfg, rrd=out / "bench.rrd", mcap=out / "bench.mcap", overwrite=True, checkpoint=checkpoint
            )
            run_episode(cfg, controller, intersection, demand, penetration, seed, scenario_dir=scn, observer=observer)

        plain_s, plain_cpu_s = min(_wall_and_cpu(plain) for _ in range(repeats))
        recorded_s, recorded_cpu_s = min(_wall_and_cpu(recorded) for _ in range(repeats))
    return {
        "plain_s": plain_s,
        "recorded_s": recorded_s,
        "overhead": recorded_s / plain_s - 1.0,
        "plain_cpu_s": plain_cpu_s,
        "recorded_cpu_s": recorded_cpu_s,
        "cpu_overhead": recorded_cpu_s / plain_cpu_s - 1.0,
        "rrd_mb": (out / "bench.rrd").stat().st_size / 1e6,
        "mcap_mb": (out / "bench.mcap").stat().st_size / 1e6,
    }


def bench_convergence(root: Path, locks: list[Path], times: Path) -> list[dict]:
    """Per training stage of the committed run: each run's updates, where its plateau held (or
    "cap"), its last entropy (Wang: greedy change), whether its policy moved from its start
    ("yes", "never moved", or "-" for a log from before the test logged it), whether it ended with
    its return still rising (`hgrl.learn.plateau.rising` over its last third, at the checkout's
    params.yaml), and the stage's wall time from `data/stage_times.tsv` (its latest line; none if
    the stage has not run stage by stage)."""
    import pandas as pd  # noqa: PLC0415  (start-up cost: only this benchmark reads tables)
    import yaml  # noqa: PLC0415

    from hgrl.learn import plateau  # noqa: PLC0415

    train_cfg = config.load(root / "params.yaml").train
    seconds = {}
    if times.exists():
        for r in pd.read_csv(times, sep="\t").itertuples():
            seconds[r.stage] = int(r.seconds)
    rows = []
    for lock in locks:
        group = lock.parent.relative_to(root).as_posix()
        prefix = "" if group == "." else f"{group}/dvc.yaml:"  # how data/stage_times.tsv names its stages
        for stage, entry in (yaml.safe_load(lock.read_text()) or {}).get("stages", {}).items():
            logs = [o["path"] for o in entry.get("outs", []) if "/logs/" in o["path"]]
            words = stage.split("@")[0].split("_")
            if "train" not in words or not logs:  # train_<method>, network_train, network_train_<method>
                continue
            runs = sorted((root / logs[0]).glob("s*.csv"), key=lambda f: int(f.stem[1:]))
            updates, ended, last, moved, rising = [], [], [], [], []
            for f in runs:
                log = pd.read_csv(f)
                records = log.to_dict("records")
                reached = plateau.first_plateau(records)
                rising.append("rising" if plateau.rising(records, train_cfg) else "no")
                updates.append(int(log["iteration"].iloc[-1]))
                ended.append(str(reached) if reached is not None else "cap")
                col = "losses/entropy" if "losses/entropy" in log else "losses/greedy_change"
                last.append(float(log[col].iloc[-1]) if col in log else math.nan)
                if plateau.MOVED not in log:
                    moved.append("-")
                else:
                    moved.append("yes" if plateau.ever_moved(log.to_dict("records")) else "never moved")
            rows.append(
                {
                    "stage": stage,
                    "updates": updates,
                    "plateau": ended,
                    "last": last,
                    "moved": moved,
                    "rising": rising,
                    "seconds": seconds.get(prefix + stage),
                }
            )
    return rows


def _network_run(args: tuple) -> dict:
    """One measurement of `bench_network` in a fresh process (its peak memory its own): SUMO
    driving every vehicle itself (raw libsumo), or the network environment with every agent Go."""
    cfg_dict, name, demand, seed, horizon_s, kind = args
    from hgrl.network import scenario as ns  # noqa: PLC0415  (the network code only where it is measured)
    from hgrl.network.env import NetworkEnv  # noqa: PLC0415

    cfg = config.from_dict(cfg_dict)
    with tempfile.TemporaryDirectory() as tmp:
        scn, net = ns.build(cfg, name, demand, 1.0, seed, horizon_s=horizon_s, out_dir=Path(tmp) / "scn")
        decisions = 0
        if kind == "raw":  # SUMO alone: its own junction rules, nothing read
            out = SumoOutputs(*(Path(tmp) / n for n in ("trip.xml", "coll.xml", "stat.xml")))
            sim = Simulation(sumo_args(scn, cfg.sumo.step_length_s, cfg.sumo.emergency_brake_threshold, out))
            start = time.perf_counter()
            end_s = horizon_s + cfg.episode.drain_max_s
            while True:
                sim.fast.step(0.0)
                sim_s = sim.fast.time()
                if sim_s >= end_s or (sim_s >= horizon_s and sim.min_expected() == 0):
                    break
            wall = time.perf_counter() - start
            sim.close()
        else:
            env = NetworkEnv(cfg, scn, net, Path(tmp) / "sumo")
            start = time.perf_counter()
            env.reset()
            while not env.done:
                decisions += len(env.agents)
                env.step(dict.fromkeys(env.agents, GO))
            wall = time.perf_counter() - start
            sim_s = env.time_s
            env.close()
        vehicles = scn.route_file.read_text().count("<vehicle ")
    rss_mb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    return {
        "wall_s": wall,
        "sim_s": sim_s,
        "decisions": decisions,
        "rss_mb": rss_mb,
        "vehicles": vehicles,
    }


def bench_network(
    cfg: config.Config, grids: list[tuple[int, int]], demand: float, seed: int, horizon_s: float
) -> list[dict]:
    """Simulated seconds per wall second, decisions per second and peak memory against the number
    of junctions: grids of Intersection-I junctions (`scenario.networks`' generator, 200 m links),
    each entrance at `demand`, all CAVs, SUMO alone (its priority junctions) and the environment
    (every junction's resolver, every agent Go). Each run in a fresh process."""
    from hgrl.sim import worker_context  # noqa: PLC0415

    out = []
    for rows, cols in grids:
        name = f"bench-{rows}x{cols}"
        spec = config.NetworkConfig(
            layout="grid",
            rows=rows,
            cols=cols,
            link_m=200.0,
            demand_vph=(demand,),
            turning_ratios={"R": 0.2, "S": 0.6, "L": 0.2},
        )
        grid_cfg = cfg.with_networks({name: spec})
        rec = {"junctions": rows * cols, "grid": f"{rows}x{cols}"}
        for kind in ("raw", "env"):
            with worker_context().Pool(1) as pool:
                r = pool.apply(_network_run, ((grid_cfg.to_dict(), name, demand, seed, horizon_s, kind),))
            rec[f"{kind}_sim_s_per_s"] = r["sim_s"] / r["wall_s"]
            rec[f"{kind}_rss_mb"] = r["rss_mb"]
            rec["vehicles"] = r["vehicles"]
            if kind == "env":
                rec["decisions_per_s"] = r["decisions"] / r["wall_s"]
                rec["decisions"] = r["decisions"]
        rec["env_to_raw"] = rec["env_sim_s_per_s"] / rec["raw_sim_s_per_s"]
        out.append(rec)
    return out


def _wall_and_cpu(fn) -> tuple[float, float]:
    """Wall and CPU seconds of `fn()`; CPU counts this process and the children it waited for."""

    def cpu() -> float:
        own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
        return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime

    c0 = cpu()
    wall = _wall(fn)
    return wall, cpu() - c0


def _wall(fn) -> float:
    t0 = time.perf_counter()
    fn()
    return time.perf_counter() - t0


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m hgrl.cli.bench` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m hgrl.cli.bench", description=__doc__)
    sub = p.add_subparsers(dest="what", required=True)
    e = sub.add_parser("env", help="libsumo vs environment steps per second")
    e.add_argument("--intersection", default="I")
    e.add_argument("--demand", type=float, default=900.0)
    e.add_argument("--penetration", type=float, default=1.0)
    e.add_argument("--seed", type=int, default=0)
    e.add_argument("--repeats", type=int, default=3, help="timed runs of each; the best is printed")
    e.add_argument("--params", default="params.yaml")
    t = sub.add_parser("train", help="training decisions/s: rollout, update, end to end; the environment alone")
    t.add_argument("--intersection", default="I")
    t.add_argument("--penetration", type=float, default=1.0)
    t.add_argument("--method", default="hgrl")
    t.add_argument("--seed", type=int, default=0)
    t.add_argument("--updates", type=int, default=2, help="timed updates after the warm-up ones")
    t.add_argument("--warmup", type=int, default=1, help="updates before the timed ones (start-up, compilation)")
    t.add_argument("--params", default="params.yaml")
    t.add_argument(
        "--backend", choices=config.BACKENDS, default="local", help="rollout workers: subprocesses or Ray actors"
    )
    a = sub.add_parser("attention", help="Top-K sparse vs dense attention forward time")
    a.add_argument("--sizes", type=int, nargs="+", default=[10, 100, 1000, 10000])
    a.add_argument("--degree", type=int, default=8)
    a.add_argument("--k", type=int, default=4)
    r = sub.add_parser("record", help="an evaluation episode's wall time without and with recording, file sizes")
    r.add_argument("--checkpoint", type=Path, required=True, help="an HGRL policy file or run folder")
    r.add_argument("--intersection", default="I")
    r.add_argument("--demand", type=float, default=900.0)
    r.add_argument("--penetration", type=float, default=1.0)
    r.add_argument("--seed", type=int, default=100)
    r.add_argument("--out", type=Path, default=Path("data/runs/bench"))
    r.add_argument("--params", default="params.yaml")
    q = sub.add_parser("planner", help="the planner's lookahead: its error against the real run, its cost")
    q.add_argument("--intersection", default="I")
    q.add_argument("--demand", type=float, default=900.0)
    q.add_argument("--penetration", type=float, default=1.0)
    q.add_argument("--seed", type=int, default=100)
    q.add_argument("--horizon-s", type=float, default=None, help="demand horizon (default episode.horizon_s)")
    q.add_argument("--state", choices=("precise", "default"), default="precise", help="SUMO's state-saving options")
    q.add_argument("--controller", choices=tuple(PROBES), default="planner", help="whose lookahead")
    q.add_argument("--params", default="params.yaml")
    g = sub.add_parser("pg-noise", help="Yan's policy gradient: cosine between the gradients of two half-batches")
    g.add_argument("--intersection", default="I")
    g.add_argument("--seed", type=int, default=0)
    g.add_argument("--halves", type=int, nargs="+", default=[1, 4], help="episodes per half-batch")
    g.add_argument("--updates", type=int, default=0, help="measure after this many updates (of --batch episodes)")
    g.add_argument(
        "--batch", type=int, help="episodes per update before measuring (default: the study's; original 256)"
    )
    g.add_argument("--pairs", type=int, default=1, help="pairs of the largest half measured (its spread needs 2)")
    g.add_argument("--params", default="params.yaml")
    n = sub.add_parser("network", help="a network's cost against its junctions: simulated s per s, decisions/s, memory")
    n.add_argument("--grids", nargs="+", default=["1x1", "1x3", "3x3", "5x5"], help="rows x columns of junctions")
    n.add_argument("--demand", type=float, default=600.0, help="veh/h per boundary entrance")
    n.add_argument("--horizon-s", type=float, default=300.0, help="demand horizon of each run")
    n.add_argument("--seed", type=int, default=0)
    n.add_argument("--params", default="params.yaml")
    c = sub.add_parser("convergence", help="the committed training runs: updates to plateau, stage wall time")
    c.add_argument("--root", type=Path, default=Path("."), help="the project (its dvc.lock files and data/)")
    m = sub.add_parser("cores", help="the committed run's stage time estimated on more cores (hgrl/cli/scaleout.py)")
    m.add_argument("--cores", type=int, nargs="+", default=[16, 64])
    m.add_argument("--start-s", type=float, default=15.0, help="a stage's start: its process, imports and DVC's check")
    m.add_argument("--root", type=Path, default=Path("."), help="the project (its dvc.lock files and data/)")
    return p


def _print_cores(root: Path, cores: list[int], start_s: float) -> int:
    import yaml  # noqa: PLC0415

    from hgrl.cli import scaleout  # noqa: PLC0415

    tsv = root / "data/stage_times.tsv"
    if any(n < 1 for n in cores):
        print("error: --cores must be at least 1", file=sys.stderr)
        return 2
    if not tsv.exists():
        print(f"error: no {tsv}", file=sys.stderr)
        return 2
    times = scaleout.read_times(tsv)
    files = {"default run": ("dvc.lock", "")} | {
        f"{group.replace('-', ' ')}": (f"pipeline/{group}/dvc.lock", f"pipeline/{group}/dvc.yaml:")
        for group in STAGE_GROUPS
    }
    print(f"{'':<18} {'kind':<9} {'stages':>6} {'here (2) h':>10}" + "".join(f" {f'{n} cores h':>11}" for n in cores))
    for title, (lock, prefix) in files.items():
        if not (root / lock).exists():
            continue
        stages = scaleout.stage_times(root, yaml.safe_load((root / lock).read_text()) or {}, times, prefix)
        if not stages:
            continue
        lone = scaleout.lone_update_times(stages)
        groups = ", ".join(f"{g} {v:.1f}" for g, v in sorted(lone.items()))
        for kind in ("train", "evaluate", "other", "all"):
            of = [s for s in stages if kind in (s.kind, "all")]
            est = [sum(scaleout.estimate(s, n, lone, start_s) for s in of) / 3600 for n in cores]
            here = sum(s.seconds for s in of) / 3600
            print(f"{title:<18} {kind:<9} {len(of):>6} {here:>10.2f}" + "".join(f" {e:>11.2f}" for e in est))
            title = ""
        print(f"{'':<18} a training update with one run left, s: {groups or 'none timed'}")
    return 0


def _print_network(args) -> int:
    try:
        cfg = config.load(args.params)
        config.check_demand(args.demand, "--demand")
        grids = []
        for g in args.grids:
            rows, _, cols = g.partition("x")
            if not (rows.isdigit() and cols.isdigit() and 1 <= int(rows) <= 9 and 1 <= int(cols) <= 26):
                raise ConfigError(f"--grids: {g!r} is not rows x columns (1-9 x 1-26), e.g. 3x3")
            grids.append((int(rows), int(cols)))
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(
        f"grids of Intersection-I junctions, 200 m links, {args.demand:g} veh/h per entrance, all CAVs, "
        f"{args.horizon_s:g} s of demand, seed {args.seed}; each run in a fresh process"
    )
    head = f"{'grid':>5} {'junctions':>9} {'vehicles':>8} {'SUMO sim s/s':>12} {'env sim s/s':>11} {'env/SUMO':>8}"
    print(head + f" {'decisions/s':>11} {'SUMO MB':>8} {'env MB':>7}")
    for r in bench_network(cfg, grids, args.demand, args.seed, args.horizon_s):
        print(
            f"{r['grid']:>5} {r['junctions']:>9} {r['vehicles']:>8} {r['raw_sim_s_per_s']:>12.1f} "
            f"{r['env_sim_s_per_s']:>11.1f} {r['env_to_raw']:>8.2f} {r['decisions_per_s']:>11.0f} "
            f"{r['raw_rss_mb']:>8.0f} {r['env_rss_mb']:>7.0f}",
            flush=True,
        )
    return 0


def _print_convergence(root: Path) -> int:
    locks = [root / "dvc.lock", *(root / f"pipeline/{group}/dvc.lock" for group in STAGE_GROUPS)]
    rows = bench_convergence(root, [f for f in locks if f.exists()], root / "data/stage_times.tsv")
    if not rows:
        print(f"error: no training stage in the dvc.lock files of {root}", file=sys.stderr)
        return 2
    print(
        f"{'stage':<28} {'updates':<14} {'plateau at':<16} {'entropy|greedy':<20} {'moved':<24} "
        f"{'return at end':<20} {'stage s':>8} {'s/update':>9}"
    )
    total = 0
    for r in rows:
        secs = r["seconds"]
        per = f"{secs / sum(r['updates']):9.1f}" if secs and sum(r["updates"]) else f"{'-':>9}"
        total += secs or 0
        print(
            f"{r['stage']:<28} {'/'.join(map(str, r['updates'])):<14} {'/'.join(r['plateau']):<16} "
            f"{'/'.join(f'{v:.3f}' for v in r['last']):<20} {'/'.join(r['moved']):<24} "
            f"{'/'.join(r['rising']):<20} {secs if secs is not None else '-':>8} {per}"
        )
    timed = sum(r["seconds"] is not None for r in rows)
    print(f"{timed} of {len(rows)} stages timed stage by stage: {total} s ({total / 3600:.2f} h) of training")
    still = [r["stage"] for r in rows if "rising" in r["rising"]]
    print(f"{len(still)} of {len(rows)} stages have a run that ended with its return still rising: {' '.join(still)}")
    return 0


def _print_pg_noise(args) -> int:
    try:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        if any(h < 1 for h in args.halves) or args.updates < 0:
            raise ConfigError("--halves must be at least 1 and --updates at least 0")
        if args.batch is not None and args.batch < 1:
            raise ConfigError(f"--batch: must be at least 1, got {args.batch}")
        if args.pairs < 1:
            raise ConfigError(f"--pairs: must be at least 1, got {args.pairs}")
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    rows = bench_pg_noise(cfg, args.intersection, args.seed, tuple(args.halves), args.updates, args.batch, args.pairs)
    batch = args.batch or cfg.ppo.episodes_per_update
    print(
        f"Yan's policy gradient on {args.intersection} p=1, seed {args.seed}, "
        f"after {args.updates} updates of {batch} episodes:"
    )
    print(f"{'episodes per half':>18} {'pairs':>6} {'mean cosine':>12} {'spread':>7}  cosines")
    for r in rows:
        each = " ".join(f"{c:+.3f}" for c in r["cosines"])
        print(f"{r['episodes_per_half']:>18} {r['pairs']:>6} {r['cosine']:>+12.3f} {r['spread']:>7.3f}  {each}")
    return 0


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    if args.what == "convergence":
        return _print_convergence(args.root)
    if args.what == "cores":
        return _print_cores(args.root, args.cores, args.start_s)
    if args.what == "attention":
        print(f"conflict attention forward, {args.degree} conflict neighbours per node, K = {args.k}")
        print(f"{'N':>7} {'|E_conf|':>9} {'sparse ms':>10} {'dense ms':>10} {'dense/sparse':>13}")
        for r in bench_attention(tuple(args.sizes), args.degree, args.k):
            ratio = r["dense_ms"] / r["sparse_ms"]
            print(f"{r['n']:>7} {r['edges']:>9} {r['sparse_ms']:>10.3f} {r['dense_ms']:>10.3f} {ratio:>13.1f}")
        return 0
    if args.what == "pg-noise":
        return _print_pg_noise(args)
    if args.what == "network":
        return _print_network(args)
    try:
        cfg = config.load(args.params)
        config.check_intersection(args.intersection, "--intersection")
        config.check_penetration(args.penetration, "--penetration")
        if args.what in ("env", "planner"):
            config.check_demand(args.demand, "--demand")
    except ConfigError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    if args.what == "record":
        r = bench_record(cfg, args.checkpoint, args.intersection, args.demand, args.penetration, args.seed, args.out)
        print(f"episode {args.intersection} d={args.demand:g} p={args.penetration:g} seed={args.seed} (best of 2)")
        print(f"  without recording {r['plain_s']:6.2f} s wall")
        print(f"  with .rrd + .mcap {r['recorded_s']:6.2f} s wall  (overhead {100 * r['overhead']:.0f} %)")
        cpu = f"{r['plain_cpu_s']:.2f} s without, {r['recorded_cpu_s']:.2f} s with"
        print(f"  CPU (all processes) {cpu}  (overhead {100 * r['cpu_overhead']:.0f} %)")
        print(f"  sizes: rrd {r['rrd_mb']:.2f} MB, mcap {r['mcap_mb']:.2f} MB")
        return 0
    if args.what == "planner":
        try:
            r = bench_planner(
                cfg,
                args.intersection,
                args.demand,
                args.penetration,
                args.seed,
                args.horizon_s,
                None if args.state == "precise" else (),
                args.controller,
            )
        except ConfigError as err:
            print(f"error: {err}", file=sys.stderr)
            return 2
        print(f"{r['controller']} lookahead on {r['scenario']}, horizon {r['horizon_s']:g} s, state {args.state}")
        print(
            f"  {r['lookaheads']} lookaheads, {r['candidates']} candidates simulated; "
            f"real run unchanged: {r['real_unchanged']}"
        )
        print(
            f"  resolver's own action vs the real continuation: total time error {r['mean_total_err_s']:+.1f} s "
            f"(mean |error| {r['mean_abs_total_err_s']:.1f} s, {100 * r['mean_rel_total_err']:.2f} %, exact in "
            f"{100 * r['exact_share']:.0f} %), arrivals |error| {r['mean_abs_arrived_err']:.2f}"
        )
        print(
            f"  candidates' score spread to tell apart: mean |score - resolver's| {r['mean_candidate_spread_s']:.1f} s"
        )
        print(
            f"  cost: {r['ms_per_candidate']:.0f} ms per candidate ({r['ms_per_lookahead_s']:.2f} ms per simulated s); "
            f"episode {r['episode_wall_s']:.1f} s wall, {r['decisions_per_s']:.0f} decisions/s "
            f"(resolver alone {r['resolver_wall_s']:.1f} s, {r['resolver_decisions_per_s']:.0f} decisions/s)"
        )
        return 0
    if args.what == "train":
        cfg = cfg.replace("runtime", backend=args.backend)
        r = bench_train(cfg, args.intersection, args.penetration, args.method, args.seed, args.updates, args.warmup)
        print(
            f"{args.method} on {args.intersection} p={args.penetration:g}: {r['updates']} updates after "
            f"{r['warmup']} warm-up ({r['warmup_s']:.1f} s), {r['episodes']} episodes on {r['workers']} workers "
            f"({args.backend}), "
            f"{r['decisions']} decisions"
        )
        print(f"  rollout     {r['rollout_per_s']:8.0f} decisions/s  ({r['rollout_s']:.1f} s)")
        print(
            f"  update      {r['update_per_s']:8.0f} decisions/s  ({r['update_s']:.1f} s, "
            f"{r['update_ms_per_sample_epoch']:.3f} ms per sample and epoch)"
        )
        print(f"  end to end  {r['end_to_end_per_s']:8.0f} decisions/s  (rollout + update)")
        print(
            f"  all-Go environment alone, same episodes and processes {r['env_per_s']:8.0f} decisions/s "
            f"(rollout / that = {r['rollout_per_s'] / r['env_per_s']:.2f})"
        )
        per_update = r["update_s"] / r["updates"]
        if r["update_split_s"]:
            rest = per_update - sum(r["update_split_s"].values())
            parts = ", ".join(f"{k} {v:.2f}" for k, v in r["update_split_s"].items())
            print(f"  split of an update ({per_update:.2f} s): {parts}, other {rest:.2f} s")
        if r["rollout_split_s"]:
            total = sum(r["rollout_split_s"].values())
            parts = ", ".join(f"{k} {v:.2f}" for k, v in r["rollout_split_s"].items())
            print(f"  split of an update's episodes in one process ({total:.2f} s): {parts} s")
        return 0
    r = bench_env(cfg, args.intersection, args.demand, args.penetration, args.seed, args.repeats)
    print(
        f"scenario: {r['scenario']}, {r['simulated_s']:.0f} simulated s, {r['sim_steps']} SUMO steps "
        f"(best of {args.repeats})"
    )
    print(f"  the environment's traffic: {r['commands']} speed commands in {r['sumo_calls']} calls of SUMO")
    for label, key in (
        ("raw libsumo, the same traffic (its commands)", "raw"),
        ("  + the environment's subscriptions and reads", "read"),
        ("environment (all Go)", "env_sim"),
        ("raw libsumo, SUMO driving itself (other traffic)", "own"),
    ):
        steps = r[f"{key}_steps_per_s"]
        print(f"  {label:<50} {steps:8.0f} steps/s {steps * r['simulated_s'] / r['sim_steps']:7.0f} sim s/wall s")
    print(f"    env steps/s {r['env_steps_per_s']:.0f}, decisions/s {r['decisions_per_s']:.0f}")
    print(f"  ratio env / raw                    {r['ratio_env_to_raw']:.2f}")
    print(f"  ratio env / raw with our reading   {r['ratio_env_to_read']:.2f}")
    print(f"  ratio raw with our reading / raw   {r['ratio_read_to_raw']:.2f}")
    print("  where the environment's time goes (cProfile of one episode, share of its time):")
    for name, share in r["split"][:12]:
        print(f"    {100 * share:5.1f} %  {name}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
