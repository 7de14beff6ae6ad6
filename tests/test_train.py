"""Training end to end on a tiny budget: determinism, kill-and-resume, checkpoints in evaluation."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
import torch
import torch_geometric
import yaml

from hgrl import checkpoint, config
from hgrl.cli import run as run_cli
from hgrl.learn import plateau
from hgrl.learn.train import train

pytestmark = pytest.mark.xdist_group("train")  # one worker: the module's training run, once

ROOT = Path(__file__).resolve().parent.parent


@pytest.fixture(scope="module")
def tiny(tmp_path_factory) -> tuple[config.Config, Path]:
    """A cap of two updates of two 40 s episodes (no plateau: its window is longer), rolled out in
    the training process (`ppo.workers` 0: no worker start-up; the subprocess rollout is checked
    against it below) and eager (`ppo.compile` off: a clean clone compiles from a cold inductor
    cache, over a minute; the compiled update and acting are tests/test_ppo.py's and
    tests/test_model.py's), written as a params file too (the plateau's minimum and Wang's
    exploration within the cap, as `load` wants)."""
    cfg = config.load(ROOT / "params.yaml")
    cfg = cfg.replace("episode", warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace("scenario", demand_vph={"I": (600.0, 900.0), "II": (900.0,)})
    cfg = cfg.replace("ppo", max_iterations=2, workers=0, episodes_per_update=2, horizon_s=40.0)
    cfg = cfg.replace("ppo", update_epochs=2, minibatches=2, compile=False)
    cfg = cfg.replace("train", min_updates=2).replace("wang", epsilon_updates=2)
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


def _train_args(params: Path, out: Path, scenario_dir: Path) -> list[str]:
    """`hgrl.cli.train`'s arguments for the tiny run of seed 0 at I, p 1.0."""
    return [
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


def _train_cli(params: Path, out: Path, scenario_dir: Path, **popen):
    cmd = [sys.executable, "-m", "hgrl.cli.train", *_train_args(params, out, scenario_dir)]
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
    # and narrowed to its site: no network, no network study (the paper layout's bytes)
    assert payload["meta"]["config"] == trained_with.for_site("I").to_dict()
    assert "networks" not in payload["meta"]["config"]["scenario"] and "network_study" not in payload["meta"]["config"]
    assert payload["meta"]["versions"]["sumo"] == "1.28.0" and "torch" in payload["meta"]["versions"]
    assert payload["meta"]["versions"]["torch_geometric"] == torch_geometric.__version__  # the installed one
    assert payload["meta"]["obs_dim"] == 28


KILLED_AFTER_THE_LOG = """
import os, signal, sys
from hgrl import checkpoint
from hgrl.cli import train

save, calls = checkpoint.save_atomic, []


def save_or_die(path, payload):
    calls.append(path)
    if len(calls) == 3:  # update 2's checkpoint: its log row is on disk, its checkpoint is not
        os.kill(os.getpid(), signal.SIGKILL)
    save(path, payload)


checkpoint.save_atomic = save_or_die
sys.exit(train.main(sys.argv[1:]))
"""


def test_same_seed_same_training_and_a_run_killed_between_its_log_and_its_checkpoint_resumes_identically(
    trained, tiny, tmp_path, capsys
):
    """A second run of the module's seed, SIGKILLed after update 2's log row is written and before
    its checkpoint: the folder holds the log of the same rows as the first run, one row ahead of
    its checkpoint (update 1, not complete, not offered for evaluation). The checkpoint is what the
    run resumes from; the resumed run rewrites the log and ends as the uninterrupted one, byte for
    byte, log and weights."""
    _, params = tiny
    out = tmp_path / "killed"
    proc = subprocess.Popen(  # no pipes, its own session: nothing it started outlives it
        [sys.executable, "-c", KILLED_AFTER_THE_LOG, *_train_args(params, out, tmp_path / "scn")],
        cwd=ROOT,
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    proc.wait(timeout=300)
    if _group_alive(proc.pid):
        os.killpg(proc.pid, signal.SIGKILL)  # anything it started too
    assert proc.returncode == -signal.SIGKILL
    reference = pd.read_csv(trained / checkpoint.LOG_FILE)
    assert pd.read_csv(out / checkpoint.LOG_FILE).equals(reference)  # the same seed, the same rows so far
    partial = checkpoint.load(out)
    assert partial["iteration"] == 1 and not partial["complete"]
    # a half-trained model is not offered for evaluation
    code, err, x = _run(
        ["--controller", "hgrl", "--checkpoint", str(out), "--intersection", "I"], tmp_path, params, capsys
    )
    assert code == 2 and "training stopped at update 1 of 2" in err
    assert not x.exists()
    # the same command again resumes and ends exactly where an uninterrupted run ends
    done = _train_cli(params, out, tmp_path / "scn")
    stdout, stderr = done.communicate(timeout=300)
    assert done.returncode == 0, stderr
    assert "resuming after update 1 of at most 2" in stdout
    assert (out / checkpoint.LOG_FILE).read_bytes() == (trained / checkpoint.LOG_FILE).read_bytes()
    resumed, uninterrupted = checkpoint.load(out)["learner"]["model"], checkpoint.load(trained)["learner"]["model"]
    assert all(torch.equal(resumed[k], uninterrupted[k]) for k in uninterrupted)


def _group_alive(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return False
    return True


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
    """Workers only say how many of an update's `ppo.episodes_per_update` episodes run at once, and
    where: two rollout subprocesses running one episode each give the log and weights of the
    training process running both itself."""
    cfg, _ = tiny
    assert cfg.ppo.workers == 0
    two = tmp_path / "two"
    train(cfg.replace("ppo", workers=2), "I", 1.0, "hgrl", 0, two, scenario_dir=tmp_path / "scn", log=lambda s: None)
    assert pd.read_csv(two / checkpoint.LOG_FILE).equals(pd.read_csv(trained / checkpoint.LOG_FILE))
    a, b = checkpoint.load_policy(two)["weights"], checkpoint.load_policy(trained)["weights"]
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)


def test_a_run_ends_at_its_plateau_before_its_cap_and_is_then_complete(tiny, tmp_path):
    """A short window and minimum (4 updates) under a cap of 5, any greedy change settled and any
    entropy drop enough to count as moved: the plateau test first holds at update 4 and the run
    stops there, before its cap, its log line saying so; its checkpoint is complete and its log
    ends there; the same command again trains nothing. Judged as the study judges it (a drop of 0.1 nats to have
    moved), the same real log never moved."""
    cfg, _ = tiny
    cfg = cfg.replace("ppo", max_iterations=5, compile=False)
    cfg = cfg.replace(
        "train", min_updates=4, plateau_window=4, plateau_min_entropy_drop=0.0, plateau_policy_action_tol=1.0
    )
    lines: list[str] = []
    out = tmp_path / "I-p1.0-hgrl-s0"
    payload = train(cfg, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=lines.append)
    log = pd.read_csv(out / checkpoint.LOG_FILE)
    flags = list(log["plateau"])
    stopped = payload["iteration"]
    assert payload["complete"] and checkpoint.load_policy(out)["complete"]
    assert list(log["iteration"]) == list(range(1, stopped + 1)) and len(payload["log"]) == stopped
    # at update 4 (min_updates, the first full window) the last window is the first: a drop of 0,
    # moved at a minimum drop of 0, any greedy change settled, and the return over 4 updates beside
    # the drawn demand (1 dof) not shown rising: the test holds there, first, and the run stops at
    # its plateau, one update short of its cap
    assert stopped == 4 and flags == [0, 0, 0, 1] and log[plateau.MOVED].iloc[-1] == 1
    assert [line.split(" | ")[0] for line in lines] == [f"update {i}/5" for i in range(1, 5)]
    assert lines[-1].endswith(" | plateau: stopping") and not any("plateau" in line for line in lines[:-1])
    for col in plateau.COLUMNS[plateau.POLICY]:
        assert log[col].iloc[:3].isna().all() and log[col].iloc[3:].notna().all()  # from a full window on
    study = cfg.train.model_copy(update={"plateau_min_entropy_drop": 0.1})
    judged = [plateau.assess(payload["log"][: i + 1], study, plateau.POLICY) for i in range(stopped)]
    assert [j[plateau.FLAG] for j in judged] == [0] * stopped and not plateau.ever_moved(judged)
    before = (out / checkpoint.FILE).read_bytes(), (out / checkpoint.LOG_FILE).read_bytes()
    again: list[str] = []
    train(cfg, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=again.append)
    assert again == [f"{out}: already trained (4 updates, at its plateau (update 4))"]
    assert ((out / checkpoint.FILE).read_bytes(), (out / checkpoint.LOG_FILE).read_bytes()) == before
    # a larger cap: the run is complete (its cap did not end it), not trained again
    again.clear()
    train(cfg.replace("ppo", max_iterations=8), "I", 1.0, "hgrl", 0, out, tmp_path / "scn", log=again.append)
    assert again == [f"{out}: already trained (4 updates, at its plateau (update 4))"]
    # with stop_at_plateau off it goes on to its cap from where it stopped
    again.clear()
    go_on = cfg.replace("train", stop_at_plateau=False)
    payload = train(go_on, "I", 1.0, "hgrl", 0, out, scenario_dir=tmp_path / "scn", log=again.append)
    assert again[0] == f"{out}: resuming after update 4 of at most 5"
    assert (payload["iteration"], payload["complete"]) == (5, True)
    assert pd.read_csv(out / checkpoint.LOG_FILE).iloc[:4].equals(log)


def test_a_resumed_run_keeps_its_cap(trained, tiny, tmp_path):
    """The learning rate is annealed over the cap, so a run that ended at its cap, or one
    interrupted, is not continued under another; other learners' caps and the seed list do not
    matter."""
    cfg, _ = tiny
    with pytest.raises(config.ConfigError, match=r"holds a run of ppo.max_iterations 2, not 3 \(the schedules span"):
        train(cfg.replace("ppo", max_iterations=3), "I", 1.0, "hgrl", 0, trained, log=lambda s: None)
    lines: list[str] = []
    other = cfg.replace("wang", max_iterations=99).replace("yan", max_iterations=7).replace("train", seeds=(0, 5))
    train(other, "I", 1.0, "hgrl", 0, trained, log=lines.append)
    assert lines == [f"{trained}: already trained (2 updates)"]
    with pytest.raises(config.ConfigError, match="trained with other params"):
        train(cfg.replace("ppo", lr_final_frac=0.5), "I", 1.0, "hgrl", 0, trained, log=lambda s: None)
    with pytest.raises(config.ConfigError, match="trained with other params"):  # the stopping rule is the run's
        train(cfg.replace("train", min_updates=1), "I", 1.0, "hgrl", 0, trained, log=lambda s: None)


def test_the_learning_rate_anneals_over_the_cap_to_its_floor(tiny):
    from hgrl.learn.ppo import PPOLearner
    from hgrl.model import ModelDims

    cfg, _ = tiny
    cfg = cfg.replace("ppo", max_iterations=80, lr_final_frac=0.1, compile=False)
    learner = PPOLearner(cfg, "hgrl", ModelDims.from_config(cfg, 28), 0)
    rates = [learner.learning_rate(i) for i in range(80)]
    assert rates[0] == cfg.ppo.learning_rate and all(a > b for a, b in zip(rates, rates[1:], strict=False))
    assert rates[-1] == pytest.approx(cfg.ppo.learning_rate * (0.1 + 0.9 / 80))  # never below 10 % before the cap
    assert learner.learning_rate(40) == pytest.approx(cfg.ppo.learning_rate * 0.55)
    flat = PPOLearner(cfg.replace("ppo", anneal_lr=False), "hgrl", ModelDims.from_config(cfg, 28), 0)
    assert flat.learning_rate(79) == cfg.ppo.learning_rate
