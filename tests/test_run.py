"""Episodes through the runner: determinism, the metrics JSON, and user mistakes."""

from __future__ import annotations

import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from hgrl.baselines.rules import FixedTimeSignal, ResolverOnly, Unsignalized
from hgrl.cli import run as run_cli
from hgrl.episode import run_episode
from hgrl.metrics import SAFETY_METRICS

ROOT = Path(__file__).resolve().parent.parent
REQUIRED = {
    "travel_time_s",
    "waiting_time_s",
    "fuel_ml",
    "depart_delay_s",
    "n_vehicles",
    "n_unfinished",
    "collisions",
    "emergency_brakes",
    "teleports",
    "overrides",
    "sumo_version",
    "seed",
    "intersection",
    "demand_vph",
    "penetration",
    "horizon_s",
    "controller",
    *SAFETY_METRICS,
}


@pytest.mark.parametrize("controller", [Unsignalized, FixedTimeSignal, ResolverOnly])
def test_same_seed_same_metrics(cfg, scenario_dir, controller):
    a, va = run_episode(cfg, controller(), "I", 900, 0.6, seed=5, scenario_dir=scenario_dir)
    b, vb = run_episode(cfg, controller(), "I", 900, 0.6, seed=5, scenario_dir=scenario_dir)
    assert a == b
    assert va.equals(vb)
    assert a["n_vehicles"] > 50 and a["travel_time_s"] > 10


def test_other_seed_other_episode(cfg, scenario_dir):
    a, va = run_episode(cfg, ResolverOnly(), "I", 900, 0.6, seed=5, scenario_dir=scenario_dir)
    b, vb = run_episode(cfg, ResolverOnly(), "I", 900, 0.6, seed=6, scenario_dir=scenario_dir)
    assert list(va["scheduled_s"]) != list(vb["scheduled_s"])
    assert a["travel_time_s"] != b["travel_time_s"]


def test_episode_row_is_complete_and_consistent(cfg, scenario_dir):
    row, vehicles = run_episode(cfg, ResolverOnly(), "II", 900, 1.0, seed=0, scenario_dir=scenario_dir)
    assert REQUIRED <= set(row)
    assert row["sumo_version"] == "1.28.0"
    measured = vehicles[(vehicles.scheduled_s >= 10.0) & (vehicles.scheduled_s < 120.0)]
    assert row["n_vehicles"] == len(measured)
    assert row["n_unfinished"] == int((~measured.arrived).sum())
    assert row["decisions"] > 0 and 0 <= row["override_rate"] <= 1
    assert row["teleports"] == 0


def _trips(path: Path) -> list[str]:
    """tripinfo.xml without its header (which names the run's own files) and the device list."""
    lines = path.read_text().splitlines()
    return [re.sub(r' devices="[^"]*"', "", x) for x in lines if "<tripinfo " in x or "<emissions" in x]


def test_the_ssm_device_measures_without_changing_the_episode(cfg, scenario_dir, tmp_path):
    """Surrogate safety measures come from SUMO's ssm device, which must not touch the traffic:
    the same trips with and without it, and values within the logging caps."""
    on, off = tmp_path / "on", tmp_path / "off"
    a, _ = run_episode(cfg, Unsignalized(), "I", 1200, 1.0, seed=3, scenario_dir=scenario_dir, sumo_dir=on)
    b, _ = run_episode(cfg, Unsignalized(), "I", 1200, 1.0, seed=3, scenario_dir=scenario_dir, sumo_dir=off, ssm=False)
    assert _trips(on / "tripinfo.xml") == _trips(off / "tripinfo.xml") and len(_trips(on / "tripinfo.xml")) > 50
    assert {k: v for k, v in a.items() if k not in SAFETY_METRICS} == b
    assert not (off / "ssm.xml").exists() and (on / "ssm.xml").stat().st_size > 0
    s = cfg.safety
    assert 0 < a["min_ttc_s"] <= a["ttc_p5_s"] <= s.ttc_log_s
    assert 0 <= a["min_pet_s"] <= a["pet_p5_s"] <= s.pet_log_s
    # SUMO's own right of way lets crossing vehicles come close at 1200 veh/h
    assert a["ttc_conflicts"] + a["pet_conflicts"] > 0


def _run_cli(args, cwd=ROOT):
    return subprocess.run([sys.executable, "-m", "hgrl.cli.run", *args], capture_output=True, text=True, cwd=cwd)


def _refused(capsys, args) -> str:
    """`hgrl.cli.run.main(args)` in-process on a user mistake: exit code 2 and an `error: ...`
    without a traceback; returns what it printed to stderr."""
    code = run_cli.main(args)
    err = capsys.readouterr().err
    assert code == 2, err
    assert err.startswith("error: ") and "Traceback" not in err
    return err


BASE = [
    "--controller",
    "tl",
    "--intersection",
    "I",
    "--demand",
    "600",
    "--penetration",
    "1.0",
    "--seed",
    "0",
    "--horizon-s",
    "120",
]


def test_cli_writes_the_metrics_json(tmp_path):
    """The one end-to-end run of `python -m hgrl.cli.run` as its own process (the module entry point).
    Run from a project folder without --scenario-dir, it builds its scenario in data/runs/scenarios,
    never in the `scenarios` stage's output data/scenarios (so `dvc status` stays clean after it)."""
    out = tmp_path / "runs" / "x.json"
    project = tmp_path / "project"
    project.mkdir()
    done = _run_cli([*BASE, "--out", str(out), "--params", str(ROOT / "params.yaml")], cwd=project)
    assert done.returncode == 0, done.stderr
    assert any((project / "data/runs/scenarios").rglob("*.rou.xml")) and not (project / "data/scenarios").exists()
    row = json.loads(out.read_text())
    assert REQUIRED <= set(row)
    assert row["controller"] == "tl" and row["seed"] == 0 and row["horizon_s"] == 120.0
    assert "travel_time_s" in done.stdout
    assert list(out.parent.iterdir()) == [out]  # no temporary file left beside it


def _with(change):
    args = list(BASE)
    i = args.index(change[0])
    args[i + 1] = change[1]
    return args


@pytest.mark.parametrize(
    ("change", "message"),
    [
        (("--controller", "hgrl2"), "--controller: unknown controller 'hgrl2'"),
        (("--intersection", "III"), "--intersection: unknown intersection 'III'"),
        (("--penetration", "1.5"), "--penetration: penetration must be in [0, 1], got 1.5"),
        (("--demand", "-100"), "--demand: demand must be in (0, 3600] veh/h per entrance, got -100"),
        (("--demand", "inf"), "--demand: demand must be in (0, 3600] veh/h per entrance, got inf"),
        (("--demand", "nan"), "--demand: demand must be in (0, 3600] veh/h per entrance, got nan"),
        (("--demand", "1e9"), "--demand: demand must be in (0, 3600] veh/h per entrance, got 1000000000.0"),
        (("--seed", "-1"), "--seed: must be >= 0"),
        (("--horizon-s", "5"), "--horizon-s: must be > episode.warmup_s"),
    ],
)
def test_cli_rejects_bad_arguments(tmp_path, capsys, monkeypatch, change, message):
    monkeypatch.chdir(ROOT)  # the default --params params.yaml, as from the project folder
    out = tmp_path / "x.json"
    assert message in _refused(capsys, [*_with(change), "--out", str(out)])
    assert not out.exists()


def test_cli_rejects_a_malformed_number(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    out = tmp_path / "x.json"
    with pytest.raises(SystemExit) as exit_:  # argparse's own error exits rather than returns
        run_cli.main([*_with(("--seed", "zero")), "--out", str(out)])
    assert exit_.value.code == 2
    err = capsys.readouterr().err
    assert "argument --seed: invalid int value: 'zero'" in err and "Traceback" not in err
    assert not out.exists()


@pytest.mark.parametrize(
    ("edit", "message"),
    [
        (
            ("  penetrations: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]", "  penetrations: [0.5, 1.5]"),
            "scenario.penetrations: penetration must be in [0, 1], got 1.5",
        ),
        (("    I: [600, 900, 1200]", "    I: [600, -900]"), "scenario.demand_vph.I: demand must be in (0, 3600]"),
        (("  conflict_source: paper", "  conflict_source: magic"), "env.conflict_source: must be one of"),
        (("  w_v: 0.3", "  w_v: 0.3\n  w_x: 1.0"), "reward.w_x: unknown key"),
        (("  intersections: [I, II]", "  intersections: [I, III]"), "unknown intersection 'III'"),
        (("  control_zone_m: 30.0", "  control_zone_m: thirty"), "env.control_zone_m: must be a number"),
        (
            ("  junction_type: priority", "  junction_type: right_before_left"),
            "scenario.junction_type: must be one of priority, allway_stop",
        ),
    ],
)
def test_cli_rejects_bad_params(tmp_path, capsys, edit, message):
    text = (ROOT / "params.yaml").read_text()
    assert edit[0] in text
    params = tmp_path / "params.yaml"
    params.write_text(text.replace(edit[0], edit[1]))
    out = tmp_path / "x.json"
    err = _refused(capsys, [*BASE, "--out", str(out), "--params", str(params)])
    assert message in err and str(params) in err
    assert not out.exists()


def test_cli_rejects_an_unwritable_or_directory_out(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    folder = tmp_path / "runs"
    folder.mkdir()
    assert f"--out: {folder} is a directory" in _refused(capsys, [*BASE, "--out", str(folder)])
    assert list(folder.iterdir()) == []
    # below a file: refused before the episode, and the file is left as it was
    blocker = tmp_path / "f.txt"
    blocker.write_text("keep")
    assert f"--out: {blocker} is a file, not a folder" in _refused(capsys, [*BASE, "--out", str(blocker / "x.json")])
    assert f"--out: {blocker} is a file" in _refused(capsys, [*BASE, "--out", str(blocker / "sub" / "x.json")])
    assert blocker.read_text() == "keep"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["f.txt", "runs"]


@pytest.mark.parametrize("controller", [Unsignalized, ResolverOnly])
@pytest.mark.parametrize("intersection", ["I", "II"])
def test_unsignalized_junction_runs_the_full_horizon_at_1200_without_deadlock(scenario_dir, controller, intersection):
    from hgrl import config

    full = config.load(ROOT / "params.yaml")  # the default (longest) episode, not the tiny one
    row, _ = run_episode(full, controller(), intersection, 1200, 1.0, seed=0, scenario_dir=scenario_dir)
    assert row["horizon_s"] == full.episode.horizon_s
    assert row["teleports"] == 0
    # with --time-to-teleport -1 a deadlock would keep vehicles in the network until the drain
    # limit; every measured vehicle has left instead
    assert row["n_unfinished"] == 0
    assert row["sim_end_s"] < full.episode.horizon_s + full.episode.drain_max_s


def test_episode_metrics_regression(cfg, scenario_dir, data_regression):
    rows = {}
    for controller in (Unsignalized, FixedTimeSignal, ResolverOnly):
        row, _ = run_episode(cfg, controller(), "I", 900, 0.6, seed=5, scenario_dir=scenario_dir)
        rows[controller.name] = {
            k: round(v, 6) if isinstance(v, float) else v
            for k, v in row.items()
            if k not in ("sumo_version", "hgrl_version")
        }
    data_regression.check(rows)


def test_notl_runs_both_junction_types(cfg, scenario_dir):
    from hgrl.baselines.rules import UnsignalizedAllWayStop

    priority, _ = run_episode(cfg, Unsignalized(), "I", 600, 1.0, seed=0, scenario_dir=scenario_dir)
    allway, _ = run_episode(cfg, UnsignalizedAllWayStop(), "I", 600, 1.0, seed=0, scenario_dir=scenario_dir)
    assert (priority["junction_type"], allway["junction_type"]) == ("priority", "allway_stop")
    assert allway["controller"] == "notl_allway" and allway["n_vehicles"] == priority["n_vehicles"]
    assert allway["travel_time_s"] != priority["travel_time_s"]  # another junction, another episode
    assert (scenario_dir / "nets" / "I.allway_stop.net.xml").is_file()
    assert (scenario_dir / "nets" / "I.priority.net.xml").is_file()


@pytest.fixture(scope="module")
def display():
    """A virtual X display (Xvfb) for the watching options; the environment variables that use it."""
    if shutil.which("Xvfb") is None:
        pytest.skip("no Xvfb on this machine (Debian: apt-get install xvfb)")
    read, write = os.pipe()
    server = subprocess.Popen(
        ["Xvfb", "-displayfd", str(write), "-screen", "0", "1280x800x24", "-nolisten", "tcp"], pass_fds=(write,)
    )
    os.close(write)
    with os.fdopen(read) as f:
        number = f.readline().strip()
    env = {**os.environ, "DISPLAY": f":{number}", "WGPU_BACKEND": "vulkan", "XDG_RUNTIME_DIR": tempfile.mkdtemp()}
    yield env
    server.terminate()
    server.wait(timeout=10)


class _SeesTheSimulation:
    """An observer that notes which API the episode's simulation runs on."""

    def begin(self, env, controller, scn):
        self.api = env.sim.api.__name__

    def step(self, env, result, controller):
        pass

    def end(self, row):
        pass

    def abort(self):
        pass


def test_gui_runs_the_episode_in_sumo_gui_with_the_same_metrics(cfg, scenario_dir, display, monkeypatch):
    monkeypatch.setenv("DISPLAY", display["DISPLAY"])
    seen = _SeesTheSimulation()
    gui, _ = run_episode(cfg, ResolverOnly(), "I", 900, 1.0, seed=1, scenario_dir=scenario_dir, observer=seen, gui=True)
    assert seen.api == "traci"
    plain, _ = run_episode(cfg, ResolverOnly(), "I", 900, 1.0, seed=1, scenario_dir=scenario_dir, observer=seen)
    assert seen.api == "libsumo"
    assert gui == plain and gui["n_vehicles"] > 20


def test_gui_and_spawn_without_a_display_are_refused(tmp_path, capsys, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    for flag in ("--gui", "--spawn"):
        err = _refused(capsys, [*BASE, "--out", str(tmp_path / "m.json"), flag])
        assert f"{flag}: needs a display and DISPLAY is unset" in err
    assert not (tmp_path / "m.json").exists()


def test_spawn_starts_a_viewer_and_streams_the_episode_to_it(tmp_path, display):
    if not list(Path("/usr/share/vulkan/icd.d").glob("lvp_icd*.json")):
        pytest.skip("no software Vulkan for the viewer under Xvfb (Debian: apt-get install mesa-vulkan-drivers)")
    out = tmp_path / "m.json"
    res = subprocess.run(
        [sys.executable, "-m", "hgrl.cli.run", *BASE, "--out", str(out), "--scenario-dir", str(tmp_path), "--spawn"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        env=display,
        timeout=120,
    )
    assert res.returncode == 0, res.stderr[-2000:]
    assert json.loads(out.read_text())["controller"] == "tl"
    pid = int(re.search(r"rerun viewer \(pid (\d+)\) listening", res.stdout).group(1))
    try:
        time.sleep(2.0)
        os.kill(pid, 0)  # the viewer took the whole stream and stays open for the person watching
    finally:
        os.kill(pid, signal.SIGTERM)
