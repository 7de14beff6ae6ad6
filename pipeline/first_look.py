"""A first look at the whole pipeline in a few minutes: `python -m pipeline.first_look --out DIR`
builds a fresh git + DVC project in DIR holding the project's code, pipeline and params (not
dvc.lock, not the committed results), writes smoke-scale params with one stage of every stage
kind of dvc.yaml's default graph (Intersection II at 900 veh/h, penetration 1.0, one training
seed, one ablation variant, one HDV rate; one PPO update of a 40 s episode without torch.compile,
80 s evaluation episodes on two seeds), runs `dvc repro`
there and prints where its tables, scorecard and recording are. The workspace is left alone.

A scratch project rather than `dvc exp run --temp`: each stage of an experiment reads and
rewrites the committed dvc.lock of the full study (hundreds of entries), which costs DVC more
time than the smoke stage itself. The test suite builds its pipeline projects with
`build_project` too."""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parent.parent
# What a project needs to run the pipeline: code, stage definitions (pipeline/robustness-study
# included), params, the scenarios' sources and the paper's figures (an input of `tables`).
COPIED_DIRS = ("hgrl", "pipeline", "scenarios", "data/paper")
COPIED_FILES = ("dvc.yaml", "params.yaml", ".gitignore", ".dvcignore")
# A commit needs an identity; the environment's (GIT_AUTHOR_NAME, ...) wins over these.
GIT_IDENTITY = ("-c", "user.name=hgrl", "-c", "user.email=hgrl@localhost")

# The first look's params: the `smoke` budgets and one stage per kind. evaluate_baseline is a
# matrix over the three rules (tl, notl, notl_allway) in dvc.yaml, so it keeps three stages.
FIRST_LOOK = {
    "scale": "smoke",
    "scenario": {"intersections": ["II"], "penetrations": [1.0], "demand_vph": {"I": [900], "II": [900]}},
    "ppo": {"compile": False},  # one update: compiling it would cost more than it saves
    "smoke": {  # the smoke budgets with shorter episodes (as the test suite's reduced study)
        "episode": {"horizon_s": 80.0, "warmup_s": 10.0, "drain_max_s": 80.0},
        "ppo": {"max_iterations": 1, "horizon_s": 40.0, "workers": 0, "episodes_per_update": 1},
        "wang": {"max_iterations": 1, "learning_starts": 50, "epsilon_updates": 1},
        "yan": {"max_iterations": 1},
        "train": {"min_updates": 1},
        "eval": {"seeds": [100, 101], "workers": 1},
    },
    "ablation": {"intersection": "II", "penetration": 1.0, "demand_vph": 900, "methods": ["drl"]},
    "hdv": {"intersection": "II", "penetrations": [0.5]},
    "record": {"controller": "hgrl", "intersection": "II", "penetration": 1.0, "demand_vph": 900, "seeds": [100]},
    "train": {"seeds": [0]},
    "planner": {"horizon_s": 5.0, "penetrations": [1.0]},
    "best_order": {"penetrations": [1.0], "episodes_per_seed": 1},
    "order_planner": {"horizon_s": 10.0, "penetrations": [1.0]},
    "hgrl_order": {"penetrations": [1.0]},
}


class ProjectError(Exception):
    """A project cannot be built where asked."""


def _run(cwd: Path, *args: str, env: dict[str, str] | None = None) -> None:
    done = subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True)
    if done.returncode != 0:
        raise ProjectError(f"{' '.join(args)} failed ({done.returncode}):\n{done.stdout}\n{done.stderr}")


def stage_env() -> dict[str, str]:
    """The environment of DVC and its stages: this interpreter's `python` first on PATH, no analytics."""
    bindir = str(Path(sys.executable).parent)
    return {**os.environ, "DVC_NO_ANALYTICS": "1", "PATH": os.pathsep.join([bindir, os.environ.get("PATH", "")])}


def build_project(dest: Path, root: Path = ROOT, env: dict[str, str] | None = None) -> Path:
    """A fresh git + DVC repository at `dest` (absent or empty) with the pipeline, code and params of `root`
    (the default study and its robustness group; the network study's and the cap study's groups, studies of
    their own, are left out)."""
    dest = Path(dest)
    if dest.exists() and (not dest.is_dir() or any(dest.iterdir())):
        raise ProjectError(f"--out {dest}: exists and is not an empty folder; give a new one")
    env = env or stage_env()
    dest.mkdir(parents=True, exist_ok=True)
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", "dvc.lock", "network-study", "cap-study")
    for name in COPIED_DIRS:
        shutil.copytree(root / name, dest / name, ignore=ignore)
    for name in COPIED_FILES:
        shutil.copy(root / name, dest / name)
    _run(dest, "git", "init", "-q", env=env)
    _run(dest, sys.executable, "-m", "dvc", "init", "-q", env=env)
    _run(dest, "git", "add", "-A", env=env)
    _run(dest, "git", *GIT_IDENTITY, "commit", "-qm", "pipeline", env=env)
    return dest


def write_params(repo: Path, changes: dict) -> None:
    """Merge `changes` into the project's params.yaml, one level deep (a section's keys replace its keys)."""
    params = yaml.safe_load((repo / "params.yaml").read_text())
    for section, values in changes.items():
        params[section] = {**params[section], **values} if isinstance(values, dict) else values
    (repo / "params.yaml").write_text(yaml.safe_dump(params, sort_keys=False))


def stages_run(out: str) -> list[str]:
    """The stages a `dvc repro` (or `dvc repro --dry`) output says it runs, in order."""
    return [line.split("'")[1] for line in out.splitlines() if line.startswith("Running stage '")]


def stage_kind(stage: str) -> str:
    """`train_hgrl@II-1.0` -> `train_hgrl`: a stage's name before its matrix item."""
    return stage.split("@")[0]


def dvc_stage_kinds(root: Path = ROOT) -> set[str]:
    """The stage kinds of dvc.yaml's default graph (its `stages` keys)."""
    return set(yaml.safe_load((root / "dvc.yaml").read_text())["stages"])


def prepare(out: Path) -> Path:
    """The first look's project at `out`, its params written (not run)."""
    repo = build_project(out)
    write_params(repo, FIRST_LOOK)
    return repo


def report(repo: Path) -> str:
    """Where the first look's results are and the commands to look at them."""
    res = repo / "data" / "results"
    lines = [
        f"tables:     {res / 'tables'} (table4.md: Intersection II; table6.md: the ablation)",
        f"scorecard:  {res / 'scorecard.md'}",
        f"metrics:    {res / 'metrics.json'}",
        "look at them:",
        f"  less {res / 'scorecard.md'}",
        f"  less {res / 'tables' / 'table4.md'}",
        f"  cd {repo} && {sys.executable} -m dvc metrics show",
    ]
    for rrd in sorted((repo / "data" / "recordings").glob("*.rrd")):
        lines += [f"recording:  {rrd}", f"  uv run rerun {rrd}"]
    return "\n".join(lines)


def build_parser() -> argparse.ArgumentParser:
    """The parser of `python -m pipeline.first_look` (tests/test_docs.py checks the documented commands with it)."""
    p = argparse.ArgumentParser(prog="python -m pipeline.first_look", description=__doc__)
    p.add_argument("--out", type=Path, required=True, help="a new (absent or empty) folder for the scratch project")
    return p


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    try:
        repo = prepare(args.out.resolve())
    except ProjectError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    print(f"project: {repo}; running `dvc repro` (smoke scale, one stage of every kind)", flush=True)
    done = subprocess.run([sys.executable, "-m", "dvc", "repro"], cwd=repo, env=stage_env())
    if done.returncode != 0:
        print(f"error: dvc repro failed ({done.returncode}) in {repo}", file=sys.stderr)
        return done.returncode
    print(report(repo))
    return 0


if __name__ == "__main__":
    sys.exit(main())
