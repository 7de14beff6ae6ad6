"""Shared fixtures: the project's params, tiny real scenarios built through hgrl.scenario, and
helpers of the training tests (a resumed run next to a straight one, state-dict comparison); the
order the xdist workers take the tests in, and `--cpu-times` (each test's wall and CPU seconds)."""

from __future__ import annotations

import os
import resource
import time
from pathlib import Path

import numpy as np
import pytest

from hgrl import config, scenario
from hgrl.conflicts import conflict_map, paper_relation
from hgrl.env.features import GraphInput
from hgrl.env.state import Snapshot, VehicleState
from hgrl.graph import build_graph

ROOT = Path(__file__).resolve().parent.parent

# The longest tests and test groups first (`uv run pytest --durations=30`): the xdist workers take
# them in this order (pyproject's addopts), the short tests fill in behind them, and both workers
# end together. A module of one group (`pytestmark = pytest.mark.xdist_group(...)`) runs on one
# worker, its module-scoped fixtures once.
LONGEST_FIRST = (
    "test_pipeline.py::test_reduced_pipeline_runs_end_to_end_and_tracks_its_params",
    "test_train.py",
    "test_recording.py",
    "test_ray.py",
    "test_network.py",
    "test_docs_example.py",
    "test_pipeline.py::test_queued_experiments_run_in_parallel_without_clobbering_each_other",
    "test_run.py",
    "test_tables.py",
    "test_hdv_nodes.py",
    "test_order_planner.py",
    "test_hgrl_planner.py",
    "test_ppo.py::test_the_compiled_update_is_reproducible_and_matches_the_eager_one",
    "test_faults.py",
)


def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    def rank(item: pytest.Item) -> int:
        name = item.nodeid.rpartition("tests/")[2]
        return next((i for i, first in enumerate(LONGEST_FIRST) if name.startswith(first)), len(LONGEST_FIRST))

    items.sort(key=rank)  # stable: within a rank, the collection order


# Skips: where HGRL_EXPECTED_SKIPS is set (.ci/run sets it, to the tests whose system packages it
# could not install, comma-separated node ids), a test that skips and is not in it fails the session.
_SKIPPED: list[str] = []


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    if report.skipped and report.when in ("setup", "call"):
        _SKIPPED.append(report.nodeid)


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    expected = os.environ.get("HGRL_EXPECTED_SKIPS")
    if expected is None or hasattr(session.config, "workerinput"):  # not asked for, or an xdist worker
        return
    unexpected = sorted(set(_SKIPPED) - {s for s in expected.split(",") if s})
    if unexpected:
        print(f"\nerror: {len(unexpected)} tests skipped that HGRL_EXPECTED_SKIPS does not list:")
        for nodeid in unexpected:
            print(f"  {nodeid}")
        session.exitstatus = pytest.ExitCode.TESTS_FAILED


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption(
        "--cpu-times",
        type=Path,
        metavar="TSV",
        help="append each test's wall and CPU seconds (this process and the subprocesses it waited "
        "for: stages, CLIs, browsers) to TSV; `-n 0` for figures free of the other worker",
    )


def _cpu_s() -> float:
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem):
    out = item.config.getoption("cpu_times")
    wall, cpu = time.monotonic(), _cpu_s()
    yield
    if out is not None:  # setup, call and teardown of the test
        with open(out, "a") as f:
            f.write(f"{time.monotonic() - wall:.1f}\t{_cpu_s() - cpu:.1f}\t{item.nodeid}\n")


@pytest.fixture(scope="session")
def cfg() -> config.Config:
    """params.yaml with a short episode: 120 s of demand, 10 s warm-up, at most 120 s drain."""
    base = config.load(ROOT / "params.yaml")
    return base.replace("episode", horizon_s=120.0, warmup_s=10.0, drain_max_s=120.0)


@pytest.fixture(scope="session")
def scenario_dir(tmp_path_factory) -> Path:
    return tmp_path_factory.mktemp("scenarios")


@pytest.fixture(scope="session")
def build(cfg, scenario_dir):
    def _build(intersection="I", demand=900.0, penetration=1.0, seed=0, signalized=False, horizon_s=None):
        return scenario.build(
            cfg,
            intersection,
            demand,
            penetration,
            seed,
            signalized=signalized,
            horizon_s=horizon_s,
            out_dir=scenario_dir,
        )

    return _build


@pytest.fixture
def make_state():
    """A hand-made CAV state: on its movement's inbound lane `dist_m` before the line, or in the box."""

    def _make(movement, dist_m, speed=0.0, waiting=0.0, in_box=False, acc=0.0) -> VehicleState:
        return VehicleState(
            movement=movement,
            is_cav=True,
            x_m=0.0,
            y_m=0.0,
            speed_mps=speed,
            acc_mps2=acc,
            lane="" if in_box else f"{movement[0]}_in_x",
            dist_m=dist_m,
            waiting_s=waiting,
            in_box=in_box,
            inbound=not in_box,
        )

    return _make


@pytest.fixture
def make_snapshot():
    """A hand-made snapshot of `env`'s junction: `waits` gives movement -> (one queued vehicle, its wait)."""

    def _make(env, vehicles, waits) -> Snapshot:
        queue = dict.fromkeys(env.inbound_lanes, 0)
        wait = dict.fromkeys(env.inbound_lanes, 0.0)
        for m, w in waits.items():
            lane = env.move_by_name[m].lane_id
            queue[lane], wait[lane] = 1, w
        return Snapshot(0.0, vehicles, queue, wait)

    return _make


@pytest.fixture
def assert_same_state():
    """Asserts two nested state dicts (tensors, arrays, numbers, lists, dicts; logs too) are identical."""
    import torch  # only the training tests need torch

    def _same(a, b, where="state"):
        assert type(a) is type(b), f"{where}: {type(a).__name__} != {type(b).__name__}"
        if isinstance(a, dict):
            assert a.keys() == b.keys(), f"{where}: keys {sorted(a)} != {sorted(b)}"
            for k in a:
                _same(a[k], b[k], f"{where}.{k}")
        elif isinstance(a, list | tuple):
            assert len(a) == len(b), f"{where}: length {len(a)} != {len(b)}"
            for i, (x, y) in enumerate(zip(a, b, strict=True)):
                _same(x, y, f"{where}[{i}]")
        elif isinstance(a, torch.Tensor):
            assert a.dtype == b.dtype and torch.equal(a, b), f"{where}: tensors differ"
        elif isinstance(a, np.ndarray):
            assert a.dtype == b.dtype and np.array_equal(a, b), f"{where}: arrays differ"
        elif isinstance(a, float) and a != a:  # nan (a log's figure before its window is full) is nan
            assert b != b, f"{where}: nan != {b!r}"
        else:
            assert a == b, f"{where}: {a!r} != {b!r}"

    return _same


class Interrupted(Exception):
    """Raised by a training's log callback: the run stops as a killed one does, its checkpoint on disk."""


def kill_after_first_update(proc, out: Path, timeout_s: float = 300) -> None:
    """SIGKILLs a training process group (started with `start_new_session`) as soon as its first
    update is on disk: the policy file, written right after the checkpoint."""
    import os
    import signal

    from hgrl import checkpoint

    deadline = time.time() + timeout_s
    while not (out / checkpoint.POLICY_FILE).exists():
        assert proc.poll() is None, proc.communicate()
        assert time.time() < deadline, f"no update on disk in {out} after {timeout_s} s"
        time.sleep(0.2)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()


@pytest.fixture
def train_resumed(tmp_path):
    """Trains `tiny` (a cap of 2 updates in `section`) twice: straight through, and interrupted
    after its first update (its checkpoint written, as a killed run leaves it), then resumed by a
    second call of `train` in the same folder. Returns (straight payload, resumed payload, log
    lines of the resuming call)."""
    from hgrl import checkpoint
    from hgrl.learn.train import train

    def _run(tiny: config.Config, section: str, method: str, seed: int, intersection: str = "I"):
        assert getattr(tiny, section).max_iterations == 2
        scn = tmp_path / "scn"
        straight = train(tiny, intersection, 1.0, method, seed, tmp_path / "straight", scn, log=lambda s: None)

        def stop_after_the_first(line: str) -> None:
            if line.startswith("update 1/"):
                raise Interrupted

        with pytest.raises(Interrupted):
            train(tiny, intersection, 1.0, method, seed, tmp_path / "resumed", scn, log=stop_after_the_first)
        half = checkpoint.load(tmp_path / "resumed")
        assert (half["iteration"], half["complete"]) == (1, False)
        lines: list[str] = []
        resumed = train(tiny, intersection, 1.0, method, seed, tmp_path / "resumed", scn, log=lines.append)
        return straight, resumed, lines

    return _run


@pytest.fixture
def random_graphs():
    """Random interaction graphs of Intersection I's movements (paper conflict table): one per
    entry of `n_nodes`, 28 features per node, the first half of the nodes (at least one) agents;
    with `twins` the last two nodes are identical."""
    cmap = conflict_map(paper_relation(), [f"{leg}-{t}" for leg in "NESW" for t in "RSL"])

    def _make(n_nodes, heterogeneous, seed=0, twins=False):
        rng = np.random.default_rng(seed)
        out = []
        for n in n_nodes:
            moves = rng.choice(sorted(cmap), n)
            xy = rng.uniform(-60, 60, (n, 2))
            features = rng.normal(size=(n, 28)).astype(np.float32)
            if twins:  # the last node a copy of the one before: equal scores everywhere
                moves[-1], xy[-1], features[-1] = moves[-2], xy[-2], features[-2]
            inp = GraphInput(
                ids=tuple(str(i) for i in range(n)),
                movements=tuple(moves),
                xy_m=xy,
                features=features,
                agent=np.arange(n) < max(1, n // 2),
            )
            out.append(build_graph(inp, cmap, 50.0, heterogeneous=heterogeneous))
        return out

    return _make
