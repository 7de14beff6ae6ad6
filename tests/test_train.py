"""Training end to end on a tiny budget: determinism, kill-and-resume, checkpoints in evaluation."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest
import torch
import yaml

from hgrl import checkpoint, config
from hgrl.cli import run as run_cli
from hgrl.learn.train import train

pytestmark = pytest.mark.xdist_group("train")  # one worker: the module's training run, once

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> tuple[config.Config, Path]:
    """A budget of two updates of two 40 s episodes, written as a params file too."""
    cfg = config.load(ROOT / "params.yaml")
    cfg = cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace("scenario", demand_vph={"I": (600.0, 900.0), "II": (900.0,)})
    cfg = cfg.replace(
        "ppo", iterations=2, workers=2, episodes_per_update=2, horizon_s=40.0, update_epochs=2, minibatches=2
    )
    path = tmp_path_factory.mktemp("params") / "params.yaml"
    path.write_text(yaml.safe_dump(cfg.to_dict()))
    assert config.load(path) == cfg
    return cfg, path


@pytest.fixture(scope="module")
def trained(tiny, tmp_path_factory) -> Path:
    cfg, _ = tiny
    out = tmp_path_factory.mktemp("models") / "I-p1.0-hgrl-s0"
    train(cfg, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path_factory.mktemp("scn"), log=lambda s: None)
    return out


def _train_cli(params: Path, out: Path, scenario_dir: Path, **popen):
    cmd = [
        sys.executable,
        "-m",
        "hgrl.cli.train",
        "--intersection",
        "I",
        "--penetration",
        "1.0",
        "--method",
        "hgrl",
        "--seed",
        "0",
        "--out",
        str(out),
        "--params",
        str(params),
        "--scenario-dir",
        str(scenario_dir),
    ]
    return subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **popen)


def test_training_writes_checkpoint_and_log(trained, tiny):
    cfg, _ = tiny
    log = pd.read_csv(trained / checkpoint.LOG_FILE)
    assert list(log["iteration"]) == [1, 2]
    for col in (
        "global_step",
        "charts/episodic_return",
        "reward/r_w",
        "reward/r_v",
        "reward/p_j",
        "reward/p_c",
        "losses/policy_loss",
        "losses/value_loss",
        "losses/entropy",
        "losses/approx_kl",
        "losses/clipfrac",
    ):
        assert col in log.columns and log[col].notna().all()
    assert (log["global_step"].diff().dropna() > 0).all()
    payload = checkpoint.load(trained)
    assert payload["complete"] and payload["iteration"] == 2
    # trained without the hold bound (train.hold_bound off): a shield of evaluation only
    assert cfg.env.max_hold_s == 10.0 and not cfg.train.hold_bound
    # and with the training drain (ppo.drain_s) in place of the evaluation's
    trained_with = cfg.replace("env", max_hold_s=0.0).replace("episode", drain_max_s=cfg.ppo.drain_s)
    assert payload["meta"]["config"] == trained_with.to_dict()
    assert payload["meta"]["versions"]["sumo"] == "1.28.0" and "torch" in payload["meta"]["versions"]
    assert payload["meta"]["obs_dim"] == 28


def test_same_seed_same_training_and_killed_run_resumes_identically(trained, tiny, tmp_path, capsys):
    _, params = tiny
    reference = pd.read_csv(trained / checkpoint.LOG_FILE)
    # kill a second run of the same seed as soon as its first update is on disk
    out = tmp_path / "killed"
    proc = _train_cli(params, out, tmp_path / "scn", start_new_session=True)
    deadline = time.time() + 300
    while not (out / checkpoint.POLICY_FILE).exists():  # written right after the checkpoint
        assert proc.poll() is None, proc.communicate()
        assert time.time() < deadline
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    partial = checkpoint.load(out)
    assert partial["iteration"] == 1 and not partial["complete"]
    assert pd.read_csv(out / checkpoint.LOG_FILE).equals(reference.iloc[:1])
    # a half-trained model is not offered for evaluation
    code, err, x = _run(
        ["--controller", "hgrl", "--checkpoint", str(out), "--intersection", "I"], tmp_path, params, capsys
    )
    assert code == 2 and "training stopped at update 1 of 2" in err
    assert not x.exists()
    # the same command again resumes and ends exactly where an uninterrupted run ends
    proc = _train_cli(params, out, tmp_path / "scn")
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr
    assert "resuming after update 1 of 2" in stdout
    pd.testing.assert_frame_equal(pd.read_csv(out / checkpoint.LOG_FILE), reference)
    resumed, uninterrupted = checkpoint.load(out)["learner"]["model"], checkpoint.load(trained)["learner"]["model"]
    assert all(torch.equal(resumed[k], uninterrupted[k]) for k in uninterrupted)


def _run(args, tmp_path, params, capsys):
    """`hgrl.cli.run.main` in-process on a 60 s episode: (exit code, stderr, the metrics JSON path)."""
    out = tmp_path / "x.json"
    code = run_cli.main(
        [
            *args,
            "--demand",
            "600",
            "--penetration",
            "1.0",
            "--seed",
            "100",
            "--horizon-s",
            "60",
            "--out",
            str(out),
            "--params",
            str(params),
            "--scenario-dir",
            str(tmp_path / "scn"),
        ]
    )
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, err, out


def test_evaluate_a_checkpoint(trained, tiny, tmp_path, capsys):
    _, params = tiny
    code, err, out = _run(
        ["--controller", "hgrl", "--checkpoint", str(trained), "--intersection", "I"], tmp_path, params, capsys
    )
    assert code == 0, err
    row = json.loads(out.read_text())
    assert row["controller"] == "hgrl" and row["decisions"] > 0 and row["n_vehicles"] > 0
    assert row["checkpoint"] == str(trained)


def test_checkpoint_that_does_not_fit_is_refused(trained, tiny, tmp_path, capsys):
    _, params = tiny

    def refused(*args) -> str:
        code, err, out = _run(list(args), tmp_path, params, capsys)
        assert code == 2, err
        assert not out.exists()
        return err

    assert "trained for intersection I, asked to drive II" in refused(
        "--controller", "hgrl", "--checkpoint", str(trained), "--intersection", "II"
    )
    assert "holds a 'hgrl' model, not 'drl'" in refused(
        "--controller", "drl", "--checkpoint", str(trained), "--intersection", "I"
    )
    # other feature size: the same weights labelled for the T (16 features)
    payload = checkpoint.load_policy(trained)
    payload["meta"]["intersection"] = "II"
    relabelled = tmp_path / "relabelled"
    checkpoint.save_atomic(relabelled / checkpoint.POLICY_FILE, payload)
    assert "takes 28 observation features, the scenario gives 16" in refused(
        "--controller", "hgrl", "--checkpoint", str(relabelled), "--intersection", "II"
    )
    # trained by a version with a parameter this one does not have
    payload = checkpoint.load_policy(trained)
    payload["meta"]["config"]["yan"]["platoon_gap_m"] = 10.0
    older = tmp_path / "older.pt"  # a policy file given by its own name
    checkpoint.save_atomic(older, payload)
    assert "trained with params this version does not read (yan.platoon_gap_m: unknown key" in refused(
        "--controller", "hgrl", "--checkpoint", str(older), "--intersection", "I"
    )
    # a corrupted file
    broken = tmp_path / "broken"
    broken.mkdir()
    data = (trained / checkpoint.POLICY_FILE).read_bytes()
    (broken / checkpoint.POLICY_FILE).write_bytes(data[: len(data) // 2])
    assert "is corrupted or not a policy file" in refused(
        "--controller", "hgrl", "--checkpoint", str(broken), "--intersection", "I"
    )
    assert "--checkpoint: required" in refused("--controller", "hgrl", "--intersection", "I")


def test_other_params_in_the_same_folder_are_refused(trained, tiny):
    cfg, _ = tiny
    with pytest.raises(config.ConfigError, match="trained with other params"):
        train(cfg.replace("reward", w_v=0.5), "I", 1.0, "hgrl", 0, trained, log=lambda s: None)


def test_a_retrained_checkpoint_is_byte_identical(trained, tiny, tmp_path):
    """No wall time and no temporary file name inside the file: retraining a cell reproduces the
    checkpoint DVC recorded, so its lock entry matches."""
    cfg, _ = tiny
    again = tmp_path / "again"
    train(cfg, "I", 1.0, "hgrl", 0, again, scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert (again / checkpoint.FILE).read_bytes() == (trained / checkpoint.FILE).read_bytes()
    assert (again / checkpoint.POLICY_FILE).read_bytes() == (trained / checkpoint.POLICY_FILE).read_bytes()
    policy = checkpoint.load_policy(trained)
    assert set(policy) == {"format", "meta", "iteration", "complete", "weights"}  # no optimizer
    assert policy["weights"].keys() == checkpoint.load(trained)["learner"]["model"].keys()


def test_the_worker_count_changes_no_result(trained, tiny, tmp_path):
    """Workers only say how many of an update's `ppo.episodes_per_update` episodes run at once:
    one worker running both gives the same log and weights as two."""
    cfg, _ = tiny
    one = tmp_path / "one"
    train(cfg.replace("ppo", workers=1), "I", 1.0, "hgrl", 0, one, scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert pd.read_csv(one / checkpoint.LOG_FILE).equals(pd.read_csv(trained / checkpoint.LOG_FILE))
    a, b = checkpoint.load_policy(one)["weights"], checkpoint.load_policy(trained)["weights"]
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_plateau_needs_a_flat_return_and_a_flat_entropy():
    from hgrl.learn.train import plateaued

    cfg = config.TrainConfig(plateau_window=5, plateau_return_tol=0.05, plateau_entropy_tol=0.02)

    def log(returns, entropies=None):
        rows = [{"charts/mean_reward": r} for r in returns]
        for row, e in zip(rows, entropies or [], strict=False):
            row["losses/entropy"] = e
        return rows

    noisy = [-0.30, -0.20, -0.25, -0.35, -0.22, -0.28, -0.21, -0.33, -0.26, -0.24]
    assert plateaued(log(noisy, [0.1] * 10), cfg)  # the return moves within its noise
    assert not plateaued(log(noisy[:9], [0.1] * 9), cfg)  # fewer than two windows
    rising = [-0.50 + 0.04 * i for i in range(10)]
    assert not plateaued(log(rising, [0.1] * 10), cfg)  # still improving, beyond noise and tolerance
    falling_entropy = [0.5 - 0.03 * i for i in range(10)]
    assert not plateaued(log(noisy, falling_entropy), cfg)  # the policy still sharpening
    assert plateaued(log(noisy), cfg)  # no entropy (the DQN): the return alone
    assert not plateaued(log(noisy), cfg, exploring=True)  # epsilon still decaying


def test_a_run_can_end_at_its_plateau(tiny, tmp_path):
    cfg, _ = tiny
    cfg = cfg.replace("ppo", iterations=3, compile=False)
    # windows of one update and wide tolerances: the plateau is reached at update 2 of 3
    cfg = cfg.replace("train", plateau_window=1, plateau_return_tol=1e9, plateau_entropy_tol=1e9, stop_at_plateau=True)
    lines: list[str] = []
    out = tmp_path / "I-p1.0-hgrl-s0"
    payload = train(cfg, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=lines.append)
    assert (payload["iteration"], payload["complete"]) == (2, True)
    assert [r["plateau"] for r in payload["log"]] == [0, 1]
    assert "plateau: stopping" in lines[-1]
    again: list[str] = []
    train(cfg, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=again.append)
    assert again == [f"{out}: already trained (2 updates)"]
