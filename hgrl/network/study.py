"""The network study (params.yaml `network_study`, pipeline/network-study): its episodes, their
controllers (rules, and policies from their files), the evaluation over worker processes, and the
table of IQM, intervals and paired differences to the resolver alone."""

from __future__ import annotations

import math
from concurrent.futures import ProcessPoolExecutor
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from hgrl.config import Config, ConfigError
from hgrl.controllers import seed_episode
from hgrl.network.env import NetworkEnv, agent_id
from hgrl.network.episode import NETWORK_RULES, NetworkController, NetworkPolicy, run_network_episode
from hgrl.sim import worker_context
from hgrl.stats import cell_stats, iqm_interval, score_frame

# The system metrics of a network's table (hgrl.network.episode), with their labels.
NETWORK_METRICS = {
    "travel_time_s": "travel time [s]",
    "delay_s": "delay [s]",
    "stops_per_vehicle": "stops per vehicle",
    "throughput_vph": "throughput [veh/h]",
    "n_unfinished": "unfinished trips",
    "collisions": "collisions",
}
LABELS = {
    "tl": "TL",
    "tl_wave": "TL (green wave)",
    "notl": "NoTL",
    "resolver": "Resolver",
    "wang_zero_shot": "Wang (trained on I)",
    "hgrl_zero_shot": "HGRL (trained on I)",
    "wang": "Wang (trained on the network)",
    "hgrl": "HGRL (trained on the network)",
}
# The learned rows: (method, whose policies: the network's own or zero_shot_from's)
LEARNED_ROWS = {
    "hgrl": ("hgrl", "network"),
    "wang": ("wang", "network"),
    "hgrl_zero_shot": ("hgrl", "zero_shot"),
    "wang_zero_shot": ("wang", "zero_shot"),
}


@dataclass(frozen=True)
class NetworkJob:
    """One evaluation episode of a row on a network cell (a learned row: one training run's policy file)."""

    cfg: Config
    row: str
    network: str
    demand_vph: float
    penetration: float
    seed: int
    policy: Path | None = None
    trained_on: str | None = None  # the site its policy trained on (a network, or an intersection)
    train_seed: int | None = None


def policy_dir(
    network_policies: Path, zero_shot_policies: Path, cfg: Config, row: str, network: str, p: float
) -> tuple[Path, str]:
    """The folder of a learned row's policy files (s<seed>.pt) and the site they trained on."""
    method, whose = LEARNED_ROWS[row]
    if whose == "network":
        return network_policies / f"{network}-p{p}-{method}", network
    site = cfg.network_study.zero_shot_from
    return zero_shot_policies / f"{site}-p{p}-{method}", site


def study_rows(cfg: Config) -> list[str]:
    """The rows of the network study, in the table's order: its rules, its zero-shot rows, Wang
    and HGRL trained on the network."""
    s = cfg.network_study
    return [*s.rules, *(f"{m}_zero_shot" for m in s.zero_shot), "wang", "hgrl"]


def jobs_of(
    cfg: Config, network: str, row: str, network_policies: Path, zero_shot_policies: Path, penetrations
) -> list[NetworkJob]:
    """Every episode of a row on a network: its demand levels x `penetrations` x eval.seeds, and
    for a learned row each of train.seeds."""
    spec = cfg.scenario.networks[network]
    jobs = []
    for d in spec.demand_vph:
        for p in penetrations:
            for s in cfg.eval.seeds:
                if row not in LEARNED_ROWS:
                    jobs.append(NetworkJob(cfg, row, network, d, p, s))
                    continue
                folder, site = policy_dir(network_policies, zero_shot_policies, cfg, row, network, p)
                for t in cfg.train.seeds:
                    jobs.append(NetworkJob(cfg, row, network, d, p, s, folder / f"s{t}.pt", site, t))
    return jobs


class NetworkWang(NetworkController):
    """Wang's Q-network acting greedily at every junction (its observation is a junction's:
    `hgrl.baselines.wang.observations` of the junction's view)."""

    def __init__(self, net, name: str):
        self.net = net.eval()
        self.name = name

    def act(self, env: NetworkEnv) -> dict[str, int]:
        import torch  # noqa: PLC0415

        from hgrl.baselines import wang  # noqa: PLC0415

        obs, names = [], []
        for v in env.views:
            if v.state.agents:
                obs.append(wang.observations(v, v.state.snapshot, list(v.state.agents)))
                names += [agent_id(a, v.id) for a in v.state.agents]
        if not names:
            return {}
        with torch.no_grad():
            actions = self.net(torch.from_numpy(np.concatenate(obs))).argmax(-1).tolist()
        return dict(zip(names, actions, strict=True))


def controller_of(job: NetworkJob, scenario_dir: Path) -> NetworkController:
    """The job's controller: a rule, or its policy file's network wrapped to act on every junction
    (checked against the site it trained on, as any evaluation checks it)."""
    if job.row in NETWORK_RULES:
        return NETWORK_RULES[job.row]()
    from hgrl.learn.policy import load_controller  # noqa: PLC0415

    method, whose = LEARNED_ROWS[job.row]
    width = None
    if whose == "network":  # its own network's junctions (an intersection's: the method's on it)
        from hgrl.network.learn import junction_obs_dim  # noqa: PLC0415

        width = junction_obs_dim(job.cfg.for_site(job.trained_on), job.trained_on, scenario_dir, method)
    loaded = load_controller(job.cfg, job.policy, method, job.trained_on, scenario_dir, width)
    if method == "wang":
        return NetworkWang(loaded.net, job.row)
    return NetworkPolicy(loaded.model, job.row, greedy=job.cfg.eval.greedy)


_WORKER: dict = {}


def _init_worker(scenario_dir: str) -> None:
    import torch  # noqa: PLC0415

    torch.set_num_threads(1)
    _WORKER.clear()
    _WORKER.update(scenario_dir=Path(scenario_dir), controllers={})


def _run(job: NetworkJob) -> dict:
    key = (job.row, job.policy)
    controllers = _WORKER["controllers"]
    if key not in controllers:
        controllers[key] = controller_of(job, _WORKER["scenario_dir"])
    controller = controllers[key]
    seed_episode(controller, job.seed)
    row, _ = run_network_episode(
        job.cfg,
        controller,
        job.network,
        job.demand_vph,
        job.penetration,
        job.seed,
        scenario_dir=_WORKER["scenario_dir"],
    )
    row["train_seed"] = job.train_seed if job.train_seed is not None else -1
    return row


def evaluate(jobs: list[NetworkJob], scenario_dir: Path, workers: int, log=print) -> pd.DataFrame:
    """Per-episode rows of `jobs`, in job order, over `workers` processes (one libsumo each;
    this process runs every `workers`-th job). Every policy file is loaded here first, so a bad
    one fails before any episode runs."""
    if not jobs:
        raise ConfigError("network evaluation: no episodes to run")
    _init_worker(str(scenario_dir))
    for job in {(j.row, j.policy): j for j in jobs}.values():
        controller_of(job, scenario_dir)
    rows: list[dict | None] = [None] * len(jobs)
    workers = max(1, min(workers, len(jobs)))

    def record(k: int, row: dict) -> None:
        rows[k] = row
        n = sum(r is not None for r in rows)
        log(
            f"[{n}/{len(jobs)}] {row['controller']} {row['network']} d={row['demand_vph']:g} p={row['penetration']:g} "
            f"seed={row['seed']}: travel {row['travel_time_s']:.1f} s, stops {row['stops_per_vehicle']:.2f}, "
            f"unfinished {row['n_unfinished']}"
        )

    if workers == 1:
        for k, job in enumerate(jobs):
            record(k, _run(job))
    else:
        with ProcessPoolExecutor(
            workers - 1, mp_context=worker_context(), initializer=_init_worker, initargs=(str(scenario_dir),)
        ) as pool:
            futures = {k: pool.submit(_run, j) for k, j in enumerate(jobs) if k % workers != 0}
            for k in range(0, len(jobs), workers):
                record(k, _run(jobs[k]))
                for j, f in list(futures.items()):
                    if f.done():
                        record(j, futures.pop(j).result())
            for j, f in futures.items():
                record(j, f.result())
    return pd.DataFrame(rows)


def network_table(rows: pd.DataFrame, order: list[str] | None = None) -> pd.DataFrame:
    """One line per (network, demand, penetration, row), rows in `order` (default: as they come):
    IQM and 95 % interval of every system metric over training runs x evaluation seeds
    (`hgrl.stats.cell_stats`), and the travel time and delay minus the resolver alone's, paired
    by evaluation seed (the same scenario)."""
    keys = ["network", "demand_vph", "penetration", "controller"]
    if order is not None:
        rank = {name: k for k, name in enumerate(order)}
        rows = rows.assign(_rank=rows["controller"].map(rank).fillna(len(rank)))
        rows = rows.sort_values(["network", "demand_vph", "penetration", "_rank"], kind="stable").drop(columns="_rank")
    cells = cell_stats(rows, keys, list(NETWORK_METRICS), sort=False)
    for metric in ("travel_time_s", "delay_s"):
        name = f"{metric}_vs_resolver"
        values = []
        for _, cell in cells.iterrows():
            here = rows[
                (rows[keys[0]] == cell[keys[0]])
                & (rows["demand_vph"] == cell["demand_vph"])
                & (rows["penetration"] == cell["penetration"])
            ]
            base = here[here["controller"] == "resolver"].groupby("seed")[metric].mean()
            mine = here[here["controller"] == cell["controller"]]
            if base.empty or cell["controller"] == "resolver":
                values.append((math.nan,) * 3)
                continue
            frame = score_frame(mine, metric)
            diff = frame - base.reindex(frame.columns).to_numpy()[None, :]
            values.append(iqm_interval(diff.to_numpy()))
        cells[name], cells[f"{name}_lo"], cells[f"{name}_hi"] = zip(*values, strict=True)
    return cells


def _cell(value: float, lo: float, hi: float, digits: int) -> str:
    if not math.isfinite(value):
        return "-"
    if not (math.isfinite(lo) and math.isfinite(hi)) or lo == hi:
        return f"{value:.{digits}f}"
    return f"{value:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def to_markdown(cells: pd.DataFrame) -> str:
    """The network table, one section per network, demand and penetration."""
    out = [
        "# The network study",
        "",
        "IQM [95 % stratified bootstrap interval] over training runs x evaluation seeds; a rule has one run. "
        "vs Resolver: the row's minus the resolver alone's, paired by evaluation seed (negative: better).",
        "",
    ]
    digits = {"stops_per_vehicle": 2, "throughput_vph": 0, "n_unfinished": 0, "collisions": 0}
    for (network, d, p), group in cells.groupby(["network", "demand_vph", "penetration"], sort=False):
        out += [f"## {network}, {d:g} veh/h per entrance, CAV penetration {p:g}", ""]
        head = ["row", *NETWORK_METRICS.values(), "travel time vs Resolver [s]", "delay vs Resolver [s]"]
        out += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for _, c in group.iterrows():
            vals = [_cell(c[m], c[f"{m}_lo"], c[f"{m}_hi"], digits.get(m, 1)) for m in NETWORK_METRICS]
            vals += [
                _cell(c[f"{m}_vs_resolver"], c[f"{m}_vs_resolver_lo"], c[f"{m}_vs_resolver_hi"], 1)
                for m in ("travel_time_s", "delay_s")
            ]
            out.append("| " + " | ".join([LABELS.get(c["controller"], c["controller"]), *vals]) + " |")
        out.append("")
    return "\n".join(out)
