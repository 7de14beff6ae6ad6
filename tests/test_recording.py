"""Recordings and traces of real episodes: content, determinism, no effect on the episode, bad paths."""

from __future__ import annotations

import json
import os
import shlex
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import jsonschema
import numpy as np
import pandas as pd
import pytest
import rerun.chunk as rc
import torch
import yaml
from mcap.reader import make_reader

from hgrl import config
from hgrl.baselines.rules import ResolverOnly
from hgrl.cli import run as cli_run
from hgrl.cli.common import free_port, start_rerun
from hgrl.controllers import make_controller
from hgrl.episode import run_episode
from hgrl.learn.train import train
from hgrl.recording import recorder, trace_reader, trace_writer, writer

pytestmark = pytest.mark.xdist_group("recording")  # one worker: the module's trained model and recording, once

ROOT = Path(__file__).resolve().parent.parent
CELL = ("I", 900.0, 1.0, 100)


@pytest.fixture(scope="module")
def setup(tmp_path_factory):
    """A one-update HGRL model and a short episode configuration (also as a params file)."""
    cfg = config.load(ROOT / "params.yaml")
    cfg = cfg.replace("episode", horizon_s=60.0, warmup_s=10.0, drain_max_s=60.0)
    cfg = cfg.replace(
        "ppo", max_iterations=1, workers=0, horizon_s=40.0, update_epochs=1, minibatches=2, compile=False
    )  # one update: compiling it would take longer than running it
    cfg = cfg.replace("train", min_updates=1).replace("wang", epsilon_updates=1)  # a params file `load` accepts
    base = tmp_path_factory.mktemp("rec")
    params = base / "params.yaml"
    params.write_text(yaml.safe_dump(cfg.to_dict()))
    model = base / "I-p1.0-hgrl"
    train(cfg, "I", 1.0, "hgrl", 0, model, scenario_dir=base / "scn", log=lambda s: None)
    return cfg, params, model, base / "scn"


def episode(setup, rrd=None, mcap=None):
    cfg, _, model, scn = setup
    controller = make_controller(cfg, "hgrl", model, "I", scn)
    observer = None
    if rrd is not None or mcap is not None:
        observer = recorder.EpisodeRecorder(cfg, rrd=rrd, mcap=mcap, overwrite=True, checkpoint=model)
    row, _ = run_episode(cfg, controller, *CELL, scenario_dir=scn, observer=observer)
    return row


@pytest.fixture(scope="module")
def recorded(setup, tmp_path_factory):
    out = tmp_path_factory.mktemp("out")
    row = episode(setup, out / "a.rrd", out / "a.mcap")
    return row, out / "a.rrd", out / "a.mcap"


def test_recording_does_not_change_the_episode(setup, recorded):
    row, _, _ = recorded
    plain = episode(setup)
    assert row == plain
    assert row["decisions"] > 20


def test_trace_is_byte_identical_for_the_same_seed(setup, recorded, tmp_path):
    _, _, mcap = recorded
    episode(setup, mcap=tmp_path / "b.mcap")
    assert (tmp_path / "b.mcap").read_bytes() == mcap.read_bytes()
    assert not list(tmp_path.glob(".*.partial"))  # temporary files renamed into place


def test_two_replays_of_an_episode_write_the_same_record_lock_entry(setup, tmp_path):
    """The `record` stage's output as the project declares it (dvc.yaml's `outs` and .dvcignore):
    the same episode recorded by two processes, each `dvc repro` of a scratch DVC project, gives
    the same lock entry, the traces' listing; each run's rerun recording is beside its trace and
    loads. The recordings' bytes differ (the SDK stamps ids from the clock), which is what the
    .dvcignore entry keeps out of the lock."""
    _, params, model, scn = setup
    outs = yaml.safe_load((ROOT / "dvc.yaml").read_text())["stages"]["record"]["outs"]
    name = "data/recordings/I-p1.0-hgrl-s0-d900-s100"
    cmd = [sys.executable, "-m", "hgrl.cli.run", "--controller", "hgrl", "--checkpoint", str(model)]
    cmd += ["--intersection", "I", "--demand", "900", "--penetration", "1.0", "--seed", "100", "--out", "row.json"]
    cmd += ["--params", str(params), "--scenario-dir", str(scn), "--record", f"{name}.rrd", "--trace", f"{name}.mcap"]
    env = {**os.environ, "DVC_NO_ANALYTICS": "1"}
    locks = []
    for run in ("a", "b"):
        repo = tmp_path / run
        repo.mkdir()
        shutil.copy(ROOT / ".dvcignore", repo / ".dvcignore")
        (repo / "dvc.yaml").write_text(yaml.safe_dump({"stages": {"record": {"cmd": shlex.join(cmd), "outs": outs}}}))
        for args in (["init", "-q", "--no-scm"], ["repro", "-q"]):
            done = subprocess.run(
                [sys.executable, "-m", "dvc", *args], cwd=repo, env=env, capture_output=True, text=True
            )
            assert done.returncode == 0, done.stdout + done.stderr
        locks.append(yaml.safe_load((repo / "dvc.lock").read_text())["stages"]["record"]["outs"])
    assert locks[0] == locks[1]
    assert [(o["path"], o["nfiles"]) for o in locks[0]] == [("data/recordings", 1)]  # the trace
    a, b = (tmp_path / run / f"{name}.rrd" for run in ("a", "b"))
    assert a.read_bytes() != b.read_bytes(), "rerun now writes reproducible recordings: track them in the lock"
    done = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(b)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "a" / f"{name}.mcap").read_bytes() == (tmp_path / "b" / f"{name}.mcap").read_bytes()


def _cli_episode(setup, out: Path, **env: str) -> tuple[dict, Path]:
    """The module's episode by `hgrl.cli.run` in a process of its own (environment `env` added):
    its row and its trace."""
    _, params, model, scn = setup
    cmd = [sys.executable, "-m", "hgrl.cli.run", "--controller", "hgrl", "--checkpoint", str(model)]
    cmd += ["--intersection", "I", "--demand", "900", "--penetration", "1.0", "--seed", "100", "--out", "row.json"]
    cmd += ["--params", str(params), "--scenario-dir", str(scn), "--trace", "x.mcap"]
    out.mkdir()
    done = subprocess.run(cmd, cwd=out, env={**os.environ, **env}, capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    return json.loads((out / "row.json").read_text()), out / "x.mcap"


def test_another_cpus_kernels_give_the_same_decisions_and_metrics(setup, recorded, tmp_path):
    """What docs/recordings.md promises across machines: torch's CPU kernels (the module's episode
    on this machine's own, against another kernel set in a process of its own: the portable
    `default`, or AVX2 where the machine has no more) change a trace's probabilities in their last
    bits, never an action or a metric (on one machine and one kernel set the bytes repeat: the two
    replays above). That is why the record stage's traces are committed, not rebuilt by a clone."""
    row_a, _, mcap_a = recorded
    native = torch.backends.cpu.get_cpu_capability().lower()
    other = "avx2" if native == "default" else "default"
    row_b, mcap_b = _cli_episode(setup, tmp_path / other, ATEN_CPU_CAPABILITY=other)
    assert row_b.pop("checkpoint") == str(setup[2])  # the command's row names its policy
    assert mcap_a.read_bytes() != mcap_b.read_bytes()  # the kernels did differ: their last bits are in the trace
    assert row_a == row_b and row_a["decisions"] > 20
    a, b = trace_reader.read_trace(mcap_a), trace_reader.read_trace(mcap_b)
    decided = ["time_s", "vehicle", "action", "executed", "override", "reward"]
    pd.testing.assert_frame_equal(a[decided], b[decided])
    np.testing.assert_allclose(a["go_prob"], b["go_prob"], rtol=0, atol=1e-5)


def test_trace_messages_follow_their_schemas_and_metadata(setup, recorded):
    row, _, mcap = recorded
    schemas = {
        t: json.loads((trace_writer.SCHEMA_DIR / f"{n}.json").read_text()) for t, n in trace_writer.CHANNELS.items()
    }
    counts = dict.fromkeys(schemas, 0)
    with open(mcap, "rb") as f:
        reader = make_reader(f)
        for schema, channel, message in reader.iter_messages():
            assert schema.encoding == "jsonschema" and channel.message_encoding == "json"
            jsonschema.validate(json.loads(message.data), schemas[channel.topic])
            counts[channel.topic] += 1
    assert counts["/decisions"] == row["decisions"]
    assert counts["/graph"] == counts["/metrics"] - 1 > 0  # the last /metrics carries the result
    meta = trace_reader.trace_metadata(mcap)
    assert meta["controller"] == "hgrl" and meta["seed"] == "100" and meta["intersection"] == "I"
    assert meta["checkpoint"].endswith("I-p1.0-hgrl") and meta["version.sumo"]


def test_read_trace_one_row_per_time_and_agent(recorded):
    row, _, mcap = recorded
    trace = trace_reader.read_trace(mcap)
    assert len(trace) == row["decisions"]
    assert not trace.duplicated(["time_s", "vehicle"]).any()
    assert trace["go_prob"].between(0, 1).all()
    # greedy evaluation: the chosen action is the more probable one
    assert ((trace["go_prob"] > 0.5).astype(int) == trace["action"]).all()
    overridden = trace[trace["override"].notna()]
    assert len(overridden) == row["overrides"]
    assert (overridden["action"] == 1).all() and (overridden["executed"] == 0).all()
    assert {"r_w", "r_v", "p_j", "p_c"} <= set(trace.columns)
    assert (overridden["p_c"] < 0).all()
    assert trace["time_s"].is_monotonic_increasing


def test_rrd_holds_the_map_graph_decisions_on_sim_time(recorded):
    import rerun.chunk as rc

    _, rrd, mcap = recorded
    (entry,) = rc.RrdReader(rrd).recordings()
    assert entry.application_id == "hgrl" and entry.recording_id == "hgrl-I-d900-p1-s100"
    chunks = rc.RrdReader(rrd).store().stream().to_chunks()
    entities = {str(c.entity_path) for c in chunks}
    for e in (
        "/map/lanes",
        "/map/box",
        "/map/vehicles",
        "/map/graph/conflict",
        "/map/graph/cooperative",
        "/graph/conflict",
        "/graph/cooperative",
        "/decisions",
        "/conflicts",
        "/episode",
        "/agents",
        "/metrics/cumulative/decisions",
        "/metrics/counts/agents",
        "/metrics/speed/mean_speed_mps",
    ):
        assert e in entities, e
    assert not any(e.startswith("/agents/") for e in entities)  # no series per agent: one table per step
    logs = []
    for c in chunks:
        if str(c.entity_path) == "/decisions":
            batch = c.to_record_batch().to_pydict()
            assert "sim_time" in batch
            logs += [
                (t.total_seconds(), text[0]) for t, text in zip(batch["sim_time"], batch["TextLog:text"], strict=True)
            ]
    # the graph views: one row of nodes and edges per decision step, on the timeline
    graph_rows = [
        c.to_record_batch().to_pydict()
        for c in chunks
        if str(c.entity_path) == "/graph/conflict" and "GraphNodes:node_ids" in c.to_record_batch().to_pydict()
    ]
    steps = sorted(trace_reader.read_trace(mcap)["time_s"].unique())
    times = sorted(t.total_seconds() for b in graph_rows for t in b["sim_time"])
    assert times == steps and all(len(ids) > 0 for b in graph_rows for ids in b["GraphNodes:node_ids"])
    first = trace_reader.read_trace(mcap).iloc[0]
    want = f"{first['vehicle']} ({first['movement']}): P(Go)={first['go_prob']:.2f}"
    assert any(t == first["time_s"] and want in text for t, text in logs)
    done = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr


def _views(container) -> list:
    """Every view of a blueprint container, depth first."""
    out = []
    for item in container.contents:
        out += _views(item) if hasattr(item, "contents") and not hasattr(item, "origin") else [item]
    return out


def test_the_default_layout_names_only_what_the_recording_holds(recorded):
    """What a person would see without eyes: every view of the blueprint shows entities that the
    recording holds, and no text-document view is given two documents (the viewer then shows an
    error instead of the text)."""
    import rerun.blueprint as rrb
    import rerun.chunk as rc

    from hgrl.recording import rerun_log

    _, rrd, _ = recorded
    chunks = rc.RrdReader(rrd).store().stream().to_chunks()
    components: dict[str, set[str]] = {}
    for c in chunks:
        components.setdefault(str(c.entity_path), set()).update(c.to_record_batch().to_pydict())
    views = _views(rerun_log.blueprint(((-120.0, -120.0), (120.0, 120.0))).root_container)
    assert len(views) >= 9
    for view in views:
        origin = str(view.origin).rstrip("/")
        below = [e for e in components if e == origin or e.startswith(origin + "/")]
        assert below, f"view {view.name} shows {origin}, which the recording does not hold"
        if isinstance(view, rrb.TextDocumentView):
            documents = [e for e in below if any(k.startswith("TextDocument:") for k in components[e])]
            assert len(documents) == 1, f"view {view.name} is given {documents}"
    # the map fits the network; its cooperative and conflict layers are in the recording, hidden
    # by default (the attention layer shows)
    (spatial,) = [v for v in views if isinstance(v, rrb.Spatial2DView)]
    assert "VisualBounds2D" in spatial.properties
    hidden = set(spatial.visualizer_overrides)
    assert {"/map/graph/cooperative", "/map/graph/conflict"} <= hidden and "/map/graph/attention" not in hidden
    assert all(f"/map/graph/{k}" in components for k in ("cooperative", "conflict", "attention"))
    # the viewer opens paused at the first decision, its time field on the bottom row (where
    # hgrl.cli.shots types a time); the graph view's nodes fill its panel (scene units, centred)
    panel = rerun_log.blueprint(((-1.0, -1.0), (1.0, 1.0))).time_panel
    assert (str(panel.state), str(panel.timeline), str(panel.play_state)) == ("collapsed", "sim_time", "paused")
    rows = [
        row
        for c in chunks
        if str(c.entity_path) == "/graph/conflict"
        for row in c.to_record_batch().to_pydict().get("GraphNodes:positions", [])
    ]
    xy = np.array([p for row in rows if row for p in row], dtype=float)
    span = np.abs(xy).max() / rerun_log.GRAPH_SCALE  # metres from the junction centre
    assert 20.0 < span < 250.0


def run_cli(setup, tmp_path, capsys, *extra):
    """`hgrl.cli.run.main` in-process on the model of `setup`: (exit code, stderr)."""
    _, params, model, scn = setup
    code = cli_run.main(
        [
            "--controller",
            "hgrl",
            "--checkpoint",
            str(model),
            "--intersection",
            "I",
            "--demand",
            "900",
            "--penetration",
            "1.0",
            "--seed",
            "100",
            "--out",
            str(tmp_path / "row.json"),
            "--params",
            str(params),
            "--scenario-dir",
            str(scn),
            *extra,
        ]
    )
    return code, capsys.readouterr().err


@pytest.mark.parametrize(
    ("name", "message"),
    [("exists.rrd", "exists (pass --overwrite"), ("file.txt/x.rrd", "not a writable folder"), ("x.mp4", "end in .rrd")],
)
def test_bad_recording_paths_fail_before_the_episode(setup, tmp_path, capsys, name, message):
    (tmp_path / "exists.rrd").write_text("old")
    (tmp_path / "file.txt").write_text("")
    code, err = run_cli(setup, tmp_path, capsys, "--record", str(tmp_path / name))
    assert code == 2 and message in err
    assert "Traceback" not in err
    assert not (tmp_path / "row.json").exists()
    assert (tmp_path / "exists.rrd").read_text() == "old"


def test_each_decision_carries_its_own_agents_value(recorded):
    _, _, mcap = recorded
    trace = trace_reader.read_trace(mcap)
    crowded = trace.groupby("time_s").filter(lambda g: len(g) >= 3)
    assert len(crowded) > 0 and crowded["value"].notna().all()
    # one critic value per agent: a step with several agents holds several distinct values
    assert (crowded.groupby("time_s")["value"].nunique() > 1).mean() > 0.9


@pytest.mark.parametrize("controller", ["tl", "notl"])
def test_rule_based_episodes_record_the_map_and_metrics_per_step(setup, tmp_path, controller):
    cfg, _, _, scn = setup
    rrd, mcap = tmp_path / "x.rrd", tmp_path / "x.mcap"
    observer = recorder.EpisodeRecorder(cfg, rrd=rrd, mcap=mcap)
    row, _ = run_episode(
        cfg, make_controller(cfg, controller, None, "I", scn), *CELL, scenario_dir=scn, observer=observer
    )
    assert row["decisions"] == 0 and len(trace_reader.read_trace(mcap)) == 0
    with open(mcap, "rb") as f:
        metrics = [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(topics=["/metrics"])]
    # one /metrics message per decision interval (1 s) of the episode, then the result
    assert len(metrics) == pytest.approx(row["sim_end_s"], abs=2)
    assert max(m["vehicles"] for m in metrics) > 10 and metrics[-1]["result"]["controller"] == controller
    done = subprocess.run([sys.executable, "-m", "rerun", "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert done.returncode == 0, done.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["x.mcap", "x.rrd"]


class _FailsMidway(ResolverOnly):
    """A controller that breaks after 20 s of an episode."""

    name = "broken"

    def act(self, env):
        if env.snapshot.time_s > 20.0:
            raise RuntimeError("controller failed")
        return super().act(env)


def test_a_failed_recorded_episode_leaves_nothing_behind(setup, tmp_path):
    cfg, _, _, scn = setup
    observer = recorder.EpisodeRecorder(cfg, rrd=tmp_path / "x.rrd", mcap=tmp_path / "x.mcap")
    with pytest.raises(RuntimeError, match="controller failed"):
        run_episode(cfg, _FailsMidway(), *CELL, scenario_dir=scn, observer=observer)
    assert list(tmp_path.iterdir()) == []


def test_a_writer_that_dies_is_an_error_and_leaves_nothing_behind(setup, tmp_path):
    """The writer process killed mid-episode: the episode ends with an error naming it, and no
    output (complete or partial) is left."""
    cfg, _, _, scn = setup
    observer = recorder.EpisodeRecorder(cfg, rrd=tmp_path / "x.rrd", mcap=tmp_path / "x.mcap")

    class KillsTheWriter(ResolverOnly):
        killed = False

        def act(self, env):
            if env.snapshot.time_s > 20.0 and not self.killed:
                os.kill(observer.writer.pid, signal.SIGKILL)
                self.killed = True
            return super().act(env)

    with pytest.raises(writer.WriterError, match=r"exit code -9"):
        run_episode(cfg, KillsTheWriter(), *CELL, scenario_dir=scn, observer=observer)
    assert list(tmp_path.iterdir()) == []


def test_the_writer_process_imports_neither_torch_nor_libsumo():
    """What keeps the writer's start-up within the episode's first steps."""
    code = (
        "import sys, hgrl.recording.writer as w; w.serve; import hgrl.recording.rerun_log, "
        "hgrl.recording.trace_writer; print(sorted(m for m in ('torch', 'libsumo', 'traci') if m in sys.modules))"
    )
    done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True)
    assert done.stdout.strip() == "[]"


@pytest.mark.skipif(shutil.which("chromium") is None, reason="needs Debian's chromium (apt-get install chromium)")
def test_the_recording_renders_in_a_browser_without_viewer_errors(recorded, tmp_path):
    """The recording served on 127.0.0.1 and opened in headless Chromium (`hgrl.cli.shots`):
    the screenshot is a drawn page, not a blank one, and the console shows no viewer error."""
    from hgrl.cli import shots

    _, rrd, mcap = recorded
    t = float(sorted(trace_reader.read_trace(mcap)["time_s"].unique())[10])
    lines = shots.shoot(rrd, [t], tmp_path, wait_s=60.0, size=(960, 600))  # small: software GL draws it sooner
    (png,) = tmp_path.glob("*.png")
    assert png.stat().st_size > 50_000  # a blank page is a few kB
    assert any("Wasm loaded" in line for line in lines)  # the viewer started
    assert shots.viewer_errors(lines) == []


def _download(url: str, out: Path, timeout_s: float = 120.0) -> Path:
    """What a rerun server holds, by `rerun download`: it writes the stream into a file as it
    arrives and stays on the open stream (a server keeps it for late viewers), so it is stopped
    once the file has stopped growing for 3 s."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "rerun", "download", url, "-o", str(out)],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    deadline, size, still = time.monotonic() + timeout_s, -1, 0.0
    try:
        while time.monotonic() < deadline and still < 3.0 and proc.poll() is None:
            time.sleep(0.5)
            now = sum(f.stat().st_size for f in out.glob("*.rrd")) if out.is_dir() else 0
            still = still + 0.5 if now == size and now > 0 else 0.0
            size = now
    finally:
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGINT)
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:  # a loaded machine: the client may not act on SIGINT in time
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=30)
    (rrd,) = out.glob("*.rrd")
    return rrd


def test_connect_streams_the_episode_step_by_step_to_a_rerun_server(setup, tmp_path):
    """`--connect` sends each decision step as it happens to a running rerun gRPC server; what
    the server holds afterwards (`rerun download`) is the whole episode."""
    port = free_port()
    url = f"rerun+http://127.0.0.1:{port}/proxy"
    server = start_rerun(["--serve-grpc", "--port", str(port)], port)
    try:
        # its own process, as a person runs it: the SDK closes the stream when the process ends
        _, params, model, scn = setup
        command = [sys.executable, "-m", "hgrl.cli.run", "--controller", "hgrl", "--checkpoint", str(model)]
        command += ["--intersection", "I", "--demand", "900", "--penetration", "1.0", "--seed", "100"]
        command += ["--out", str(tmp_path / "row.json"), "--params", str(params), "--scenario-dir", str(scn)]
        done = subprocess.run([*command, "--connect", url], capture_output=True, text=True, timeout=300)
        assert done.returncode == 0, done.stderr
        row = json.loads((tmp_path / "row.json").read_text())
        rrd = _download(url, tmp_path / "dl")
    finally:
        os.killpg(server.pid, signal.SIGTERM)
        server.wait(timeout=30)
    chunks: dict[str, int] = {}
    rows: dict[str, int] = {}
    for c in rc.RrdReader(rrd).stream().to_chunks():
        name, batch = str(c.entity_path), c.to_record_batch()
        chunks[name] = chunks.get(name, 0) + 1
        rows[name] = rows.get(name, 0) + batch.num_rows
    assert rows["/decisions"] == row["decisions"] > 20  # one log line per decision
    assert chunks["/map/vehicles"] > 10  # sent during the episode, not as one batch at its end
    assert "/episode" in rows and "/graph/conflict" in rows


def test_connect_to_nothing_fails_before_the_episode(setup, tmp_path, capsys):
    code, err = run_cli(setup, tmp_path, capsys, "--connect", f"rerun+http://127.0.0.1:{free_port()}/proxy")
    assert code == 2 and "nothing listens at 127.0.0.1" in err
    code, err = run_cli(setup, tmp_path, capsys, "--connect", "http://127.0.0.1:9876")
    assert code == 2 and "is not a rerun URL" in err
    assert not (tmp_path / "row.json").exists()
