"""Stage group pipeline/cap-study: a learned method trained well past its cap, its greedy policy
probed every few updates, so that each method's cap is set from evidence (docs/method.md).

`python -m pipeline.cap_study run --method M --intersection X --penetration P --updates U
--every K --probe-episodes E --out data/cap-study/<cell> --state data/runs/cap-study/<cell>`
trains training seed 0 for U updates (the learner's cap set to U, `train.stop_at_plateau` off:
the plateau test's flag is still logged every update) in <--state>, resumable, keeping the
policy of every K-th update (<--state>/snapshots/u<N>.pt). Then it plays each snapshot's
greedy policy on E probe episodes spread evenly over the intersection's demand levels, as
training episodes run (`ppo.horizon_s`, `ppo.drain_s`, no safety device), on the probe seeds:
training-scenario seeds (>= 1e6) that no training run draws, never the evaluation seeds. It
writes <--out>/log.csv (the run's training log) and <--out>/probes.csv (a row per snapshot,
demand and seed).

`python -m pipeline.cap_study table --runs data/cap-study --out data/results/cap-study` reads
every run and writes caps.csv, caps.md and curves.png: per run the update where the greedy travel
time stops improving beyond its interval (`greedy_cap`), the update where the plateau test
first held, and the curves of return, entropy and greedy travel time against updates.

A run of cap U anneals PPO's learning rate over U updates (`ppo.anneal_lr`), so its update 60 is
not a run of cap 60's last update: the curve says how far learning goes on, not what today's
cap gave.
"""

from __future__ import annotations

import argparse
import math
import shutil
import sys
import tempfile
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import pandas as pd

from hgrl import checkpoint, config
from hgrl.atomic import atomic_write
from hgrl.config import Config, ConfigError
from hgrl.learn.jobs import TRAIN_SEED_BASE
from hgrl.learn.plateau import first_plateau
from hgrl.methods import LABELS, LEARNED
from hgrl.stats import mean_ci95
from pipeline.common import run_stage

# Probe episodes: training-scenario seeds far above any run's own (a run of seed s draws
# TRAIN_SEED_BASE + s * 100_000 + its episode index), far from the evaluation seeds (< 10_000).
PROBE_SEED_BASE = TRAIN_SEED_BASE + 8_000_000
SEED = 0  # the training seed of every run of the study
SNAPSHOTS = "snapshots"
CAP_KEYS = {"wang": "wang", "yan": "yan"}  # the params section of a learner's cap; the rest: ppo


def run_config(cfg: Config, method: str, updates: int) -> Config:
    """The params of a cap-study run: the learner's cap set to `updates`, never stopped at its
    plateau."""
    cfg = cfg.replace(CAP_KEYS.get(method, "ppo"), max_iterations=updates)
    return cfg.replace("train", stop_at_plateau=False)


def _snapshot(state: Path, every: int) -> None:
    """Keep the run's current policy if its update is a multiple of `every` (not kept yet)."""
    policy = state / checkpoint.POLICY_FILE
    if not policy.exists():
        return
    n = int(checkpoint.load_policy(policy)["iteration"])
    target = state / SNAPSHOTS / f"u{n:04d}.pt"
    if n % every == 0 and not target.exists():
        target.parent.mkdir(parents=True, exist_ok=True)
        atomic_write(target, lambda tmp: shutil.copyfile(policy, tmp))


def train_run(
    cfg: Config, method: str, intersection: str, penetration: float, updates: int, every: int, state: Path, log=print
) -> list[Path]:
    """Train (or resume) the run in `state`, a snapshot every `every` updates; the snapshots."""
    from hgrl.learn.train import train  # noqa: PLC0415  (torch: only where a run trains)

    _snapshot(state, every)  # a run killed between its policy and its snapshot

    def logged(line: str) -> None:
        log(line)
        _snapshot(state, every)

    train(run_config(cfg, method, updates), intersection, penetration, method, SEED, state, log=logged)
    return sorted((state / SNAPSHOTS).glob("u*.pt"))


def probe_jobs(cfg: Config, intersection: str, snapshots: list[Path], episodes: int) -> list[tuple[Path, float, int]]:
    """(snapshot, demand, seed) of every probe episode: `episodes` per snapshot, spread evenly
    over the intersection's demand levels, the same seeds for every snapshot (so that two
    snapshots are compared episode by episode)."""
    levels = cfg.demand_levels(intersection)
    per_level = max(1, episodes // len(levels))
    return [(s, float(d), PROBE_SEED_BASE + k) for s in snapshots for d in levels for k in range(per_level)]


_WORKER: dict = {}


def _init_worker() -> None:
    import torch  # noqa: PLC0415

    torch.set_num_threads(1)
    _WORKER.update(controllers={}, tmp=tempfile.mkdtemp(prefix="hgrl-probe-"))


def _controller(cfg: Config, method: str, snapshot: Path):
    """The greedy controller of a snapshot: a run's policy before its end, which evaluation
    refuses as unfinished (`checkpoint.check_matches`); here it is a point of a curve."""
    from hgrl.learn.registry import METHODS  # noqa: PLC0415
    from hgrl.model import ModelDims  # noqa: PLC0415

    loaded = _WORKER["controllers"]
    if snapshot not in loaded:
        payload = checkpoint.load_policy(snapshot)
        trained = config.from_dict(payload["meta"]["config"])
        entry = METHODS[method]
        net = entry.network(trained, ModelDims.from_config(trained, payload["meta"]["obs_dim"]))
        net.load_state_dict(payload["weights"])
        net.eval()
        loaded.clear()  # the jobs come snapshot after snapshot
        loaded[snapshot] = entry.controller(net, cfg)
    return loaded[snapshot]


def _probe(args: tuple) -> dict:
    from hgrl.episode import run_episode  # noqa: PLC0415
    from hgrl.learn.train import training_config  # noqa: PLC0415

    cfg_dict, method, intersection, penetration, snapshot, demand, seed = args
    cfg = training_config(config.from_dict(cfg_dict), method, intersection)
    row, _ = run_episode(
        cfg,
        _controller(cfg, method, snapshot),
        intersection,
        demand,
        penetration,
        seed,
        horizon_s=cfg.ppo.horizon_s,
        scenario_dir=_WORKER["tmp"],
        ssm=False,
    )
    update = int(snapshot.stem[1:])
    return {"update": update, **row}


def probe(
    cfg: Config, method: str, intersection: str, penetration: float, snapshots: list[Path], episodes: int, workers: int
) -> pd.DataFrame:
    """The probe episodes of every snapshot, in job order, over `workers` processes."""
    from hgrl.sim import worker_context  # noqa: PLC0415

    jobs = [
        (cfg.to_dict(), method, intersection, penetration, s, d, seed)
        for s, d, seed in probe_jobs(cfg, intersection, snapshots, episodes)
    ]
    with ProcessPoolExecutor(workers, mp_context=worker_context(), initializer=_init_worker) as pool:
        rows = list(pool.map(_probe, jobs))
    return pd.DataFrame(rows)


def greedy_cap(probes: pd.DataFrame, metric: str = "travel_time_s") -> int:
    """The first probed update that no later one improves on beyond its interval: for every
    later update, the 95 % interval of the paired difference (this update's episode minus the
    later one's, on the same demand and seed) reaches 0 or below."""
    wide = probes.pivot_table(index=["demand_vph", "seed"], columns="update", values=metric)
    updates = sorted(wide.columns)
    for i, u in enumerate(updates):
        improved = False
        for v in updates[i + 1 :]:
            mean, half = mean_ci95((wide[u] - wide[v]).to_numpy())
            if not math.isnan(half) and mean - half > 0:
                improved = True
                break
        if not improved:
            return int(u)
    raise ConfigError("--runs: a run has no probed update")


def greedy_flat_from(probes: pd.DataFrame, metric: str = "travel_time_s") -> int:
    """The first probed update that the later ones, taken together, do not improve on beyond
    the interval: the 95 % interval of the paired difference between this update's episode and
    the mean of every later update's (on the same demand and seed) reaches 0 or below. Unlike
    `greedy_cap`, one lucky later snapshot among many does not move it (with 19 later updates, one
    beyond its own 95 % interval is what chance alone gives)."""
    wide = probes.pivot_table(index=["demand_vph", "seed"], columns="update", values=metric)
    updates = sorted(wide.columns)
    for i, u in enumerate(updates):
        later = updates[i + 1 :]
        if not later:
            return int(u)
        mean, half = mean_ci95((wide[u] - wide[later].mean(axis=1)).to_numpy())
        if math.isnan(half) or mean - half <= 0:
            return int(u)
    raise ConfigError("--runs: a run has no probed update")


def _greedy_curve(probes: pd.DataFrame, metric: str = "travel_time_s") -> pd.DataFrame:
    out = []
    for u, g in probes.groupby("update"):
        mean, half = mean_ci95(g[metric].to_numpy())
        out.append({"update": int(u), "mean": mean, "lo": mean - half, "hi": mean + half})
    return pd.DataFrame(out)


def read_runs(runs: Path) -> dict[str, tuple[pd.DataFrame, pd.DataFrame]]:
    """Each run folder of `runs` (its log and probes), by folder name."""
    out = {}
    for folder in sorted(p for p in runs.iterdir() if p.is_dir()):
        log, probes = folder / "log.csv", folder / "probes.csv"
        if not (log.exists() and probes.exists()):
            raise ConfigError(f"--runs: {folder} lacks log.csv or probes.csv (run its cap_run stage first)")
        out[folder.name] = (pd.read_csv(log), pd.read_csv(probes))
    if not out:
        raise ConfigError(f"--runs: {runs} holds no run")
    return out


def caps_table(runs: dict[str, tuple[pd.DataFrame, pd.DataFrame]], today: dict[str, int]) -> pd.DataFrame:
    """A row per run: where its greedy travel time stopped improving, where the plateau test
    first held, and its greedy travel time at today's cap, at that update and at the end."""
    rows = []
    for name, (log, probes) in runs.items():
        method = name.rsplit("-", 1)[1]
        curve = _greedy_curve(probes).set_index("update")
        cap = greedy_cap(probes)
        reached = first_plateau(log.to_dict("records"))
        at_today = curve["mean"].get(today[method], math.nan)
        rows.append(
            {
                "run": name,
                "model": LABELS[method],
                "updates": int(log["iteration"].max()),
                "today_cap": today[method],
                "greedy_cap": cap,
                "greedy_flat_from": greedy_flat_from(probes),
                "plateau_first_held": reached if reached is not None else math.nan,
                "greedy_tt_at_today_cap_s": at_today,
                "greedy_tt_at_greedy_cap_s": curve["mean"][cap],
                "greedy_tt_at_end_s": curve["mean"].iloc[-1],
                "greedy_tt_best_s": curve["mean"].min(),
                "greedy_tt_best_at": int(curve["mean"].idxmin()),
                "probe_episodes": int(len(probes) / len(curve)),
            }
        )
    return pd.DataFrame(rows)


def to_markdown(table: pd.DataFrame) -> str:
    from hgrl.tables import to_markdown as md  # noqa: PLC0415

    return (
        "# The cap study\n\n"
        "Each run trained far past its method's cap (seed 0; the plateau test logged, not obeyed); its greedy "
        "policy probed every few updates on training-scenario seeds. `greedy_cap`: the first probed update that "
        "no later one improves on beyond the 95 % interval of their paired difference (same demand and seed). "
        "`greedy_flat_from`: the first probed update that the mean of all later ones does not improve on "
        "beyond that interval. "
        "`plateau_first_held`: where the plateau test first held (empty: never). Travel times in s.\n\n"
        + md(table, digits=1)
        + "\n"
    )


def return_column(log: pd.DataFrame) -> str:
    """A log's training return: a policy learner's episodic return, a DQN's mean agent reward."""
    return "charts/episodic_return" if "charts/episodic_return" in log else "charts/mean_reward"


def figure(runs: dict[str, tuple[pd.DataFrame, pd.DataFrame]], table: pd.DataFrame, out: Path) -> None:
    import matplotlib  # noqa: PLC0415

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: PLC0415

    fig, axes = plt.subplots(3, len(runs), figsize=(4.5 * len(runs), 8), squeeze=False, sharex="col")
    caps = table.set_index("run")
    for j, (name, (log, probes)) in enumerate(runs.items()):
        x = log["iteration"]
        axes[0, j].plot(x, log[return_column(log)], lw=0.8)
        axes[0, j].set_title(name)
        if "losses/entropy" in log:
            axes[1, j].plot(x, log["losses/entropy"], lw=0.8)
        elif "losses/greedy_change" in log:
            axes[1, j].plot(x, log["losses/greedy_change"], lw=0.8)
        curve = _greedy_curve(probes)
        axes[2, j].plot(curve["update"], curve["mean"], marker="o", ms=3)
        axes[2, j].fill_between(curve["update"], curve["lo"], curve["hi"], alpha=0.25)
        for ax in axes[:, j]:
            ax.axvline(caps.loc[name, "greedy_cap"], color="tab:green", ls="--", lw=1)
            ax.axvline(caps.loc[name, "today_cap"], color="tab:gray", ls=":", lw=1)
            if not math.isnan(caps.loc[name, "plateau_first_held"]):
                ax.axvline(caps.loc[name, "plateau_first_held"], color="tab:red", ls="-.", lw=1)
        axes[2, j].set_xlabel("update")
    axes[0, 0].set_ylabel("training return (Wang: mean reward)")
    axes[1, 0].set_ylabel("entropy (Wang: greedy change)")
    axes[2, 0].set_ylabel("greedy travel time [s]")
    fig.suptitle("green: greedy cap; grey: today's cap; red: the plateau test first held")
    fig.tight_layout()

    def write(tmp: str) -> None:
        fig.savefig(tmp, format="png", dpi=90)

    atomic_write(out, write)
    plt.close(fig)


def _write_csv(frame: pd.DataFrame, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    atomic_write(path, lambda tmp: frame.to_csv(tmp, index=False))


def _positive(name: str, value: int) -> None:
    if value < 1:
        raise ConfigError(f"{name}: must be >= 1, got {value}")


def _run(args: argparse.Namespace) -> None:
    cfg = config.load(args.params)
    config.check_intersection(args.intersection, "--intersection")
    config.check_penetration(args.penetration, "--penetration")
    if args.method not in LEARNED:
        raise ConfigError(f"--method: unknown method {args.method!r} (one of {', '.join(LEARNED)})")
    config.check_method_penetration(args.method, args.penetration)
    for name in ("updates", "every", "probe_episodes", "workers"):
        _positive(f"--{name.replace('_', '-')}", getattr(args, name))
    if args.every > args.updates:
        raise ConfigError(f"--every: {args.every} is more than --updates {args.updates}")
    snapshots = train_run(
        cfg, args.method, args.intersection, args.penetration, args.updates, args.every, args.state, log=_print
    )
    rows = probe(cfg, args.method, args.intersection, args.penetration, snapshots, args.probe_episodes, args.workers)
    _write_csv(pd.read_csv(args.state / checkpoint.LOG_FILE), args.out / "log.csv")
    _write_csv(rows, args.out / "probes.csv")
    print(f"wrote {args.out} ({len(snapshots)} snapshots, {len(rows)} probe episodes)")


def _table(args: argparse.Namespace) -> None:
    cfg = config.load(args.params)
    runs = read_runs(args.runs)
    today = {m: getattr(cfg, CAP_KEYS.get(m, "ppo")).max_iterations for m in LEARNED}
    table = caps_table(runs, today)
    _write_csv(table, args.out / "caps.csv")
    args.out.mkdir(parents=True, exist_ok=True)
    atomic_write(args.out / "caps.md", lambda tmp: Path(tmp).write_text(to_markdown(table)))
    figure(runs, table, args.out / "curves.png")
    print(f"wrote {args.out} ({len(runs)} runs)")


def _print(line: str) -> None:
    print(line, flush=True)


def build_parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python -m pipeline.cap_study", description=__doc__)
    sub = p.add_subparsers(dest="command", required=True)
    r = sub.add_parser("run", help="train one run past its cap and probe its snapshots")
    r.add_argument("--method", required=True)
    r.add_argument("--intersection", required=True)
    r.add_argument("--penetration", type=float, required=True)
    r.add_argument("--updates", type=int, required=True)
    r.add_argument("--every", type=int, required=True)
    r.add_argument("--probe-episodes", type=int, required=True)
    r.add_argument("--workers", type=int, default=2)
    r.add_argument("--out", type=Path, required=True, help="the run's folder of results (log.csv, probes.csv)")
    r.add_argument("--state", type=Path, required=True, help="its resumable training state and snapshots")
    r.add_argument("--params", default="params.yaml")
    t = sub.add_parser("table", help="the caps, the table and the figure of every run")
    t.add_argument("--runs", type=Path, required=True)
    t.add_argument("--out", type=Path, required=True)
    t.add_argument("--params", default="params.yaml")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    body = {"run": _run, "table": _table}[args.command]
    return run_stage(f"cap_study {args.command}", lambda: body(args))


if __name__ == "__main__":
    sys.exit(main())
