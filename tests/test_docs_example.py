"""The Python examples of docs/environment.md run as written, on their tiny scenario."""

from __future__ import annotations

import importlib.util
import math
import re
import tempfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "environment.md"


def example(name: str) -> str:
    """The ```python block right after the `<!-- example: NAME ... -->` marker of the page."""
    found = re.findall(rf"<!-- example: {re.escape(name)}\b[^>]*-->\n```python\n(.*?)\n```", DOC.read_text(), re.S)
    assert len(found) == 1, f"{DOC.name}: expected one example {name!r}, found {len(found)}"
    return found[0]


def run_example(name: str, tmp_path: Path, monkeypatch) -> dict:
    """Runs the example from the repository root (it reads params.yaml), its temporary folders in tmp_path."""
    monkeypatch.chdir(ROOT)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    namespace: dict = {"__name__": f"docs_example_{name.replace('-', '_')}"}
    exec(compile(example(name), f"{DOC.name}:{name}", "exec"), namespace)  # the page's own code
    return namespace


def test_environment_loop_example(tmp_path, monkeypatch, capsys):
    ns = run_example("env-loop", tmp_path, monkeypatch)
    env, seen, first, entered, returns, row = (ns[k] for k in ("env", "seen", "first", "entered", "returns", "row"))
    assert env.done and env.agents == []
    assert first and seen - first, "agents must join after the first decision step"
    assert entered == seen, "every agent of the short episode leaves the control zone into the box"
    assert set(returns) == seen and all(math.isfinite(r) for r in returns.values())
    assert any(r != 0.0 for r in returns.values())
    assert row["n_unfinished"] == 0 and row["collisions"] == 0
    assert row["decisions"] > len(seen) and math.isfinite(row["travel_time_s"]) and row["travel_time_s"] > 0
    assert env.snapshot.time_s < ns["cfg"].episode.horizon_s + ns["cfg"].episode.drain_max_s
    assert f"{len(seen)} agents, {len(entered)} entered the box" in capsys.readouterr().out


@pytest.mark.skipif(
    not all(importlib.util.find_spec(m) for m in ("tree", "ormsgpack")),
    reason="RLlib needs dm-tree and ormsgpack, which the project does not lock (docs/environment.md)",
)
def test_rllib_wrapper_example(tmp_path, monkeypatch):
    ns = run_example("rllib", tmp_path, monkeypatch)
    env = ns["env"]
    assert env.par_env.done and ns["steps"] > 10
    assert ns["terminateds"]["__all__"] and not ns["truncateds"]["__all__"]
    late = env.par_env.possible_agents[-1]  # a CAV that is not an agent at the first reset
    assert env.get_observation_space(late) == env.par_env.observation_space(late)
    assert env.get_action_space(late).n == 2
