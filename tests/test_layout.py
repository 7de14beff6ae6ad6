"""The package layout: no import cycle, lazy imports included; every DVC stage depends on exactly
the code it imports."""

from __future__ import annotations

import ast
import json
import os
import subprocess
import sys
from pathlib import Path

import yaml

from hgrl.methods import CLAIRVOYANT, RULE_BASED

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("hgrl", "pipeline")


def _module_file(name: str) -> Path | None:
    path = ROOT / Path(*name.split("."))
    if (path / "__init__.py").is_file():
        return path / "__init__.py"
    if path.with_suffix(".py").is_file():
        return path.with_suffix(".py")
    return None


def _is_type_checking(node: ast.If) -> bool:
    test = node.test
    return (isinstance(test, ast.Name) and test.id == "TYPE_CHECKING") or (
        isinstance(test, ast.Attribute) and test.attr == "TYPE_CHECKING"
    )


def _imported(tree: ast.AST) -> set[str]:
    """Every project module an AST imports, inside functions too, outside `if TYPE_CHECKING:`."""
    out: set[str] = set()

    def visit(node: ast.AST) -> None:
        if isinstance(node, ast.If) and _is_type_checking(node):
            for child in node.orelse:
                visit(child)
            return
        if isinstance(node, ast.Import):
            out.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            out.add(node.module)
            out.update(f"{node.module}.{a.name}" for a in node.names if _module_file(f"{node.module}.{a.name}"))
        for child in ast.iter_child_nodes(node):
            visit(child)

    visit(tree)
    return {m for m in out if m.split(".")[0] in PACKAGES and _module_file(m)}


def import_graph() -> dict[str, set[str]]:
    """module -> the project modules it imports, and the packages above it (Python runs their
    __init__ first)."""
    graph = {}
    for package in PACKAGES:
        for f in sorted((ROOT / package).rglob("*.py")):
            parts = f.relative_to(ROOT).with_suffix("").parts
            name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
            deps = _imported(ast.parse(f.read_text()))
            deps |= {".".join(parts[:k]) for k in range(1, len(parts) - (parts[-1] == "__init__"))}
            graph[name] = deps - {name}
    return graph


def closure(graph: dict[str, set[str]], start: str) -> set[str]:
    seen, todo = set(), [start]
    while todo:
        m = todo.pop()
        if m not in seen:
            seen.add(m)
            todo += graph[m]
    return seen


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    state: dict[str, int] = {}  # 1 on the stack, 2 done
    stack: list[str] = []

    def dfs(m: str) -> list[str] | None:
        state[m] = 1
        stack.append(m)
        for d in sorted(graph[m]):
            if state.get(d) == 1:
                return stack[stack.index(d) :] + [d]
            if d not in state and (found := dfs(d)):
                return found
        stack.pop()
        state[m] = 2
        return None

    for m in sorted(graph):
        if m not in state and (found := dfs(m)):
            return found
    return None


def stage_code(graph: dict[str, set[str]], module: str) -> set[str]:
    """The files of the project a stage's `python -m <module>` runs."""
    return {_module_file(m).relative_to(ROOT).as_posix() for m in closure(graph, module)}


def test_the_walker_sees_lazy_imports_and_skips_type_checking_ones():
    tree = ast.parse(
        "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from hgrl.env.core import IntersectionEnv\n"
        "def f():\n    from hgrl.learn import policy\n    import hgrl.tables\n"
    )
    assert _imported(tree) == {"hgrl.learn", "hgrl.learn.policy", "hgrl.tables"}
    graph = {"a": {"b"}, "b": {"c"}, "c": {"a"}, "d": set()}
    assert find_cycle(graph) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b"}, "b": set()}) is None


def test_no_import_cycle_in_the_package():
    graph = import_graph()
    assert "hgrl.learn.policy" in graph["hgrl.controllers"]  # a lazy import is an edge too
    assert find_cycle(graph) is None


def test_the_tables_stage_runs_without_libsumo_or_torch():
    graph = import_graph()
    code = closure(graph, "pipeline.tables")
    assert not code & {"hgrl.sim", "hgrl.env.core", "hgrl.model", "hgrl.learn.ppo", "hgrl.evaluation"}


# What only a learned controller (torch, PyTorch Geometric) or the tables (scipy.stats) need.
HEAVY = ("torch", "torch_geometric", "scipy.stats")
# A controller's evaluation stage as dvc.yaml runs it (`python -m pipeline.evaluate`), each
# controller in turn in one process; then the heavy modules it loaded, as JSON on the last line.
EVALUATE_IN_TURN = """
import json, runpy, sys
heavy, controllers, out, common = json.loads(sys.argv[1])
for c in controllers:
    extra = ["--order", f"{out}/order.json"] if c in ("resolver_best", "order_planner") else []
    sys.argv = ["pipeline.evaluate", "--controller", c, "--out", f"{out}/{c}.csv", "--metrics", f"{out}/{c}.json"]
    sys.argv += [*extra, *common]
    try:
        runpy.run_module("pipeline.evaluate", run_name="__main__", alter_sys=True)
    except SystemExit as done:
        assert done.code == 0, (c, done.code)
print(json.dumps(sorted(m for m in heavy if m in sys.modules)))
"""


def test_a_rule_stage_runs_without_torch_pyg_or_scipy_stats(tmp_path):
    """A rule's or the planner's evaluation stage (a real episode each, its rows and its cell's
    metrics written) imports neither torch nor PyTorch Geometric (about 6 s of start-up), nor
    scipy.stats (1.5 s): they load only where a learned controller is chosen, or in the tables."""
    params = yaml.safe_load((ROOT / "params.yaml").read_text())
    params["scenario"]["demand_vph"] = {"I": [600], "II": [600]}
    params["episode"] = {**params["episode"], "horizon_s": 40.0, "warmup_s": 10.0, "drain_max_s": 40.0}
    params["eval"] = {**params["eval"], "seeds": [100], "workers": 1}
    params["planner"] = {**params["planner"], "horizon_s": 5.0}
    params["order_planner"] = {**params["order_planner"], "horizon_s": 10.0}
    (tmp_path / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))
    (tmp_path / "order.json").write_text(json.dumps({"order": "nearest"}))  # resolver_best's select_order file
    common = ["--intersection", "I", "--penetration", "1.0", "--params", str(tmp_path / "params.yaml")]
    common += ["--scenario-dir", str(tmp_path / "scenarios")]
    controllers = [*RULE_BASED, *CLAIRVOYANT]
    done = subprocess.run(
        [sys.executable, "-c", EVALUATE_IN_TURN, json.dumps([HEAVY, controllers, str(tmp_path), common])],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    assert all((tmp_path / f"{c}.csv").is_file() and (tmp_path / f"{c}.json").is_file() for c in controllers)
    for c in ("resolver_best", "order_planner"):
        assert c in controllers and (tmp_path / f"{c}.csv").read_text().count("nearest") == 1
    assert json.loads(done.stdout.splitlines()[-1]) == []


def test_every_stage_lists_exactly_the_code_it_imports():
    graph = import_graph()
    # the study and its stage groups
    files = (ROOT / "dvc.yaml", *sorted(ROOT.glob("pipeline/*/dvc.yaml")))
    stages = {name: st for f in files for name, st in yaml.safe_load(f.read_text())["stages"].items()}
    assert any(name.startswith("robustness_") for name in stages) and "record" in stages
    for name, st in stages.items():
        st = st.get("do", st)  # a foreach stage: its template
        module = st["cmd"].split()[2]
        deps = {d if isinstance(d, str) else next(iter(d)) for d in st["deps"]}
        listed = {d for d in deps if d.split("/")[0] in PACKAGES and d.endswith(".py")}
        code = stage_code(graph, module)
        assert listed == code, (
            f"{name}: lists {sorted(listed - code)} it does not import, misses {sorted(code - listed)}"
        )
        if "hgrl/recording/trace_writer.py" in code:
            assert "hgrl/schemas" in deps, f"{name}: writes traces, so it depends on hgrl/schemas"


# The README's layer list ("How the code is laid out"), bottom first: a module imports only from
# its own layer or the layers before it.
LAYERS = [
    ("hgrl", "hgrl.methods", "hgrl.atomic", "hgrl.config"),
    ("hgrl.metrics", "hgrl.stats", "hgrl.study"),
    ("hgrl.scenario", "hgrl.conflicts", "hgrl.sim", "hgrl.ray_pool", "hgrl.network", "hgrl.network.scenario"),
    (
        "hgrl.env",
        "hgrl.env.state",
        "hgrl.env.resolver",
        "hgrl.env.reward",
        "hgrl.env.features",
        "hgrl.env.faults",
        "hgrl.env.planning",
        "hgrl.env.order_plan",
        "hgrl.env.reader",
        "hgrl.env.execution",
    ),
    ("hgrl.env.core", "hgrl.env.lookahead", "hgrl.env.ordering", "hgrl.network.env"),
    ("hgrl.graph", "hgrl.model", "hgrl.checkpoint"),
    ("hgrl.episode", "hgrl.network.episode"),
    (
        "hgrl.baselines",
        "hgrl.baselines.rules",
        "hgrl.baselines.wang",
        "hgrl.baselines.yan",
        "hgrl.baselines.planner",
        "hgrl.baselines.order_planner",
    ),
    (
        "hgrl.learn",
        "hgrl.learn.jobs",
        "hgrl.learn.split",
        "hgrl.learn.plateau",
        "hgrl.learn.ppo",
        "hgrl.learn.dqn",
        "hgrl.learn.reinforce",
        "hgrl.learn.dagger",
        "hgrl.learn.yan_ppo",
        "hgrl.learn.order",
    ),
    ("hgrl.learn.registry",),
    ("hgrl.learn.rollout", "hgrl.learn.policy", "hgrl.learn.train", "hgrl.network.learn"),
    ("hgrl.controllers", "hgrl.evaluation", "hgrl.tables", "hgrl.scorecard", "hgrl.network.study"),
    (
        "hgrl.recording",
        "hgrl.recording.recorder",
        "hgrl.recording.rerun_log",
        "hgrl.recording.steps",
        "hgrl.recording.trace_writer",
        "hgrl.recording.writer",
        "hgrl.recording.trace_reader",
        "hgrl.recording.network_log",
    ),
    (
        "hgrl.cli",
        "hgrl.cli.common",
        "hgrl.cli.run",
        "hgrl.cli.train",
        "hgrl.cli.evaluate",
        "hgrl.cli.conflicts",
        "hgrl.cli.bench",
        "hgrl.cli.shots",
        "hgrl.cli.scaleout",
        "hgrl.cli.network",
    ),
]


def test_each_module_imports_only_its_own_layer_or_those_below():
    graph = import_graph()
    layer = {m: k for k, names in enumerate(LAYERS) for m in names}
    package = {m for m in graph if m.startswith("hgrl")}
    assert package == set(layer), f"modules not in LAYERS: {sorted(package - set(layer))}"
    upward = [(m, d, layer[m], layer[d]) for m in package for d in graph[m] if layer[d] > layer[m]]
    assert upward == [], upward


def test_cpu_times_lists_each_test_with_its_wall_and_cpu_seconds(tmp_path):
    """`pytest --cpu-times FILE` (tests/conftest.py): one line per test, wall and CPU seconds."""
    out = tmp_path / "cpu.tsv"
    target = "tests/test_stats.py"
    done = subprocess.run(
        [sys.executable, "-m", "pytest", "-n", "0", "-q", "-p", "no:cacheprovider", "--cpu-times", str(out), target],
        cwd=ROOT,
        capture_output=True,
        text=True,
    )
    assert done.returncode == 0, done.stdout + done.stderr
    rows = [line.split("\t") for line in out.read_text().splitlines()]
    assert len(rows) == int(done.stdout.split(" passed")[0].split()[-1]) > 0
    assert all(float(wall) >= 0 and float(cpu) >= 0 and node.startswith(target) for wall, cpu, node in rows)


def test_a_skip_that_ci_does_not_expect_fails_the_suite(tmp_path):
    """tests/conftest.py: with HGRL_EXPECTED_SKIPS set (as .ci/run sets it), a skip it does not list
    fails the run and is named; one it lists passes (unset, outside CI, a skip is only reported:
    every other test of the suite runs so)."""
    (tmp_path / "test_x.py").write_text(
        "import pytest\n\ndef test_runs():\n    pass\n\ndef test_skips():\n    pytest.skip('no package')\n"
    )

    def suite(expected: str | None) -> subprocess.CompletedProcess:
        env = {**os.environ, "PYTHONPATH": str(ROOT)}
        env.pop("HGRL_EXPECTED_SKIPS", None)
        if expected is not None:
            env["HGRL_EXPECTED_SKIPS"] = expected
        cmd = [sys.executable, "-m", "pytest", "-p", "tests.conftest", "-p", "no:cacheprovider", "test_x.py"]
        return subprocess.run(cmd, cwd=tmp_path, env=env, capture_output=True, text=True)

    unexpected = suite("")
    assert unexpected.returncode == 1 and "1 tests skipped that HGRL_EXPECTED_SKIPS does not list" in unexpected.stdout
    assert "  test_x.py::test_skips" in unexpected.stdout
    assert suite("test_x.py::test_skips,tests/other.py::t").returncode == 0
