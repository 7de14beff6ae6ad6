"""The cap study (pipeline/cap_study.py): its probe seeds, its snapshots, its cap rule, and one
tiny real run through its stage command and table."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from hgrl import checkpoint, config
from hgrl.learn.jobs import TRAIN_SEED_BASE, episode_jobs
from pipeline import cap_study

ROOT = Path(__file__).resolve().parent.parent


def _probes(curves: dict[int, list[float]]) -> pd.DataFrame:
    """Probe rows of updates whose episodes (demand 900, seeds 0..) took these travel times."""
    return pd.DataFrame(
        [
            {"update": u, "demand_vph": 900.0, "seed": k, "travel_time_s": t}
            for u, times in curves.items()
            for k, t in enumerate(times)
        ]
    )


def test_the_greedy_cap_is_the_first_update_no_later_one_beats_beyond_its_interval():
    noise = [0.3, -0.2, 0.1, -0.3, 0.2, -0.1]
    flat = [50 + e for e in noise]
    # 10 -> 20 improves by 5 s on every episode; 20 -> 30 by 0.1 s give or take the noise: 20
    probes = _probes({10: [55 + e for e in noise], 20: flat, 30: [49.9 + e for e in noise[::-1]]})
    assert cap_study.greedy_cap(probes) == 20
    # a late, clear improvement moves the cap to the update before it is reached
    late = _probes({10: flat, 20: flat, 30: [45 + e for e in noise]})
    assert cap_study.greedy_cap(late) == 30
    # nothing improves: the first probe
    assert cap_study.greedy_cap(_probes({10: flat, 20: [51 + e for e in noise]})) == 10
    with pytest.raises(config.ConfigError, match="no probed update"):
        cap_study.greedy_cap(_probes({}).reindex(columns=["update", "demand_vph", "seed", "travel_time_s"]))


def test_the_greedy_curve_is_flat_from_the_first_update_the_later_ones_together_do_not_beat():
    noise = [0.3, -0.2, 0.1, -0.3, 0.2, -0.1]
    flat = [50 + e for e in noise]
    # flat from 20, with one lucky snapshot at 60 (3 s better on every episode) and one unlucky at
    # 80: `greedy_cap` follows the lucky one to 60, `greedy_flat_from` stays at 20
    lucky = {10: [55 + e for e in noise], **{u: flat[::-1] if u % 20 else flat for u in (20, 30, 40, 50)}}
    lucky |= {60: [47 + e for e in noise], 70: flat, 80: [53 + e for e in noise], 90: flat}
    probes = _probes(lucky)
    assert cap_study.greedy_cap(probes) == 60 and cap_study.greedy_flat_from(probes) == 20
    # a clear improvement that lasts moves it: from 30 on every snapshot is 5 s better
    lasting = _probes({10: flat, 20: flat, **{u: [45 + e for e in noise] for u in (30, 40, 50)}})
    assert cap_study.greedy_flat_from(lasting) == 30
    assert cap_study.greedy_flat_from(_probes({10: flat})) == 10  # the last probe: nothing later


def test_probe_seeds_are_training_scenarios_no_run_draws_and_the_same_for_every_snapshot():
    cfg = config.load(ROOT / "params.yaml")
    snaps = [Path("u0010.pt"), Path("u0020.pt")]
    jobs = cap_study.probe_jobs(cfg, "I", snaps, episodes=12)
    assert len(jobs) == 24 and {d for _, d, _ in jobs} == {600.0, 900.0, 1200.0}
    first, second = ([(d, s) for snap, d, s in jobs if snap == x] for x in snaps)
    assert first == second  # episode by episode comparable
    seeds = {s for _, _, s in jobs}
    assert min(seeds) >= TRAIN_SEED_BASE and not seeds & set(cfg.eval.seeds)
    drawn = {j.seed for s in cfg.train.seeds for it in range(1000) for j in episode_jobs(cfg, "I", s, it)}
    assert not seeds & drawn
    assert len(cap_study.probe_jobs(cfg, "II", snaps, episodes=12)) == 24  # one demand level: 12 seeds


def test_a_snapshot_is_kept_at_every_kth_update_only(tmp_path):
    def policy_at(n: int) -> None:
        payload = {"meta": {"iterations": 200}, "iteration": n, "complete": False, "learner": {"model": {}}}
        checkpoint.save_atomic(tmp_path / checkpoint.POLICY_FILE, checkpoint.policy_of(payload))

    cap_study._snapshot(tmp_path, 10)  # no policy yet: nothing
    for n in (9, 10, 11, 20):
        policy_at(n)
        cap_study._snapshot(tmp_path, 10)
    kept = sorted(p.name for p in (tmp_path / cap_study.SNAPSHOTS).iterdir())
    assert kept == ["u0010.pt", "u0020.pt"]
    assert checkpoint.load_policy(tmp_path / cap_study.SNAPSHOTS / "u0010.pt")["iteration"] == 10


def test_a_tiny_run_trains_probes_and_tables_and_bad_options_are_refused(tmp_path):
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    params["scale"] = "smoke"
    params["ppo"]["compile"] = False  # two updates: compiling them would cost more than it saves
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params))
    out, state, res = tmp_path / "runs" / "II-p1.0-hgrl", tmp_path / "state", tmp_path / "res"
    cell = (
        "--method",
        "hgrl",
        "--intersection",
        "II",
        "--penetration",
        "1.0",
        "--params",
        str(tmp_path / "params.yaml"),
    )
    base = [sys.executable, "-m", "pipeline.cap_study", "run", *cell, "--out", str(out), "--state", str(state)]
    bad = subprocess.run(
        [*base, "--updates", "2", "--every", "3", "--probe-episodes", "2"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "--every: 3 is more than --updates 2" in bad.stderr and not state.exists()
    bad = subprocess.run(
        [*base, "--updates", "0", "--every", "1", "--probe-episodes", "2"], capture_output=True, text=True
    )
    assert bad.returncode == 2 and "--updates: must be >= 1, got 0" in bad.stderr
    done = subprocess.run(
        [*base, "--updates", "2", "--every", "1", "--probe-episodes", "2"], capture_output=True, text=True, cwd=ROOT
    )
    assert done.returncode == 0, done.stderr
    log, probes = pd.read_csv(out / "log.csv"), pd.read_csv(out / "probes.csv")
    assert list(log["iteration"]) == [1, 2]  # past smoke's cap of 1, not stopped at any plateau
    assert sorted(probes["update"]) == [1, 1, 2, 2] and (probes["seed"] >= TRAIN_SEED_BASE).all()
    assert (
        probes.groupby("update")["seed"].apply(list).tolist()
        == [[cap_study.PROBE_SEED_BASE, cap_study.PROBE_SEED_BASE + 1]] * 2
    )
    assert np.isfinite(probes["travel_time_s"]).all()
    table = subprocess.run(
        [sys.executable, "-m", "pipeline.cap_study", "table", "--runs", str(tmp_path / "runs"), "--out", str(res)],
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    assert table.returncode == 0, table.stderr
    caps = pd.read_csv(res / "caps.csv")
    assert list(caps["run"]) == ["II-p1.0-hgrl"] and caps["greedy_cap"].iloc[0] == cap_study.greedy_cap(probes)
    today = config.load(ROOT / "params.yaml").ppo.max_iterations
    assert caps["today_cap"].iloc[0] == today and caps["updates"].iloc[0] == 2
    assert "| II-p1.0-hgrl | HGRL |" in (res / "caps.md").read_text() and (res / "curves.png").stat().st_size > 5000
