"""The Python examples of docs/environment.md run as written, on their tiny scenario."""

from __future__ import annotations

import math
import re
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
DOC = ROOT / "docs" / "environment.md"


def example(name: str) -> str:
    """The ```python block right after the `<!-- example: NAME ... -->` marker of the page."""
    found = re.findall(rf"<!-- example: {re.escape(name)}(?: [^>]*)?-->\n```python\n(.*?)\n```", DOC.read_text(), re.S)
    assert len(found) == 1, f"{DOC.name}: expected one example {name!r}, found {len(found)}"
    return found[0]


def run_example(names: list[str], tmp_path: Path, monkeypatch) -> dict:
    """Runs the examples in order in one namespace, each continuing the one before, from the
    repository root (they read params.yaml), their temporary folders in tmp_path."""
    monkeypatch.chdir(ROOT)
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    namespace: dict = {"__name__": "docs_example_" + "_".join(n.replace("-", "_") for n in names)}
    for name in names:
        exec(compile(example(name), f"{DOC.name}:{name}", "exec"), namespace)  # the page's own code
    return namespace


def test_network_loop_example(tmp_path, monkeypatch, capsys):
    ns = run_example(["network-loop"], tmp_path, monkeypatch)
    env, seen, row = ns["env"], ns["junctions_seen"], ns["row"]
    assert env.done and env.agents == []
    assert seen == {"A0", "B0", "C0"}  # agents at every junction of the corridor
    assert row["decisions"] == sum(row[f"{j}.decisions"] for j in seen) > 0
    assert math.isfinite(row["travel_time_s"]) and row["n_unfinished"] == 0
    assert "A0" in capsys.readouterr().out


def test_environment_loop_example(tmp_path, monkeypatch, capsys):
    ns = run_example(["env-loop"], tmp_path, monkeypatch)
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


def test_rllib_wrapper_example(tmp_path, monkeypatch):
    ns = run_example(["rllib"], tmp_path, monkeypatch)
    env = ns["env"]
    assert env.par_env.done and ns["steps"] > 10
    assert ns["terminateds"]["__all__"] and not ns["truncateds"]["__all__"]
    late = env.par_env.possible_agents[-1]  # a CAV that is not an agent at the first reset
    assert late in env.observation_space.spaces and env.get_action_space(late).n == 2
    assert env.par_env.scn.seed == 0  # the reset with RLlib's seed kept the scenario


def test_rllib_ppo_example(tmp_path, monkeypatch):
    import ray  # lazy: only this test starts Ray

    try:
        ns = run_example(["rllib", "rllib-ppo"], tmp_path, monkeypatch)
    finally:
        ray.shutdown()
    runners = ns["result"]["env_runners"]
    assert runners["num_env_steps_sampled_lifetime"] >= 200 and runners["num_episodes_lifetime"] >= 1
    assert math.isfinite(runners["episode_return_mean"])
