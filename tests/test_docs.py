"""The docs cannot drift from the code: every shell command of README.md and docs/*.md is parsed.

A `python -m hgrl...` / `python -m pipeline...` command must parse with its module's own
`build_parser()`; a `dvc` command with dvc's own parser, and every target of `dvc repro`,
`dvc exp run` and `dvc status` must be a stage (or stage group file) of the repository; every
repository path a command names must exist, be written by an earlier command of the same page,
or lie under an output of a DVC stage. Nothing runs: no SUMO, no training.
"""

from __future__ import annotations

import contextlib
import fnmatch
import functools
import importlib
import io
import itertools
import os
import re
import shlex
import subprocess
import sys
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml
from dvc.cli import DvcParserError
from dvc.cli.parser import get_main_parser

ROOT = Path(__file__).resolve().parent.parent
SHELL_FENCES = ("bash", "sh", "console")
CLI_PACKAGES = ("hgrl", "pipeline")
# Options whose value is a path the command writes: later commands of the page may read it.
OUTPUT_OPTIONS = ("--out", "--record", "--trace", "--logs", "--state")
PATH_SUFFIXES = (
    ".py",
    ".yaml",
    ".yml",
    ".json",
    ".csv",
    ".md",
    ".pt",
    ".rrd",
    ".mcap",
    ".lock",
    ".toml",
    ".png",
    ".html",
    ".txt",
    ".xml",
)
SHELL_KEYWORDS = {"do", "done", "then", "else", "fi", "time", "!"}
DVC_TARGET_COMMANDS = (("repro",), ("exp", "run"), ("status",))
ASSIGNMENT = re.compile(r"^[A-Za-z_][A-Za-z0-9_]*=")
VARIABLE = re.compile(r"\$\{?([A-Za-z_][A-Za-z0-9_]*)\}?")


def _load_yaml(text: str):
    return yaml.load(text, Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))


@dataclass(frozen=True)
class Command:
    """One simple shell command of a fenced block: where it starts and its words."""

    doc: str
    line: int
    text: str
    words: tuple[str, ...]

    def where(self) -> str:
        return f"{self.doc}:{self.line}: `{self.text}`"


def shell_blocks(text: str) -> Iterator[tuple[str, list[tuple[int, str]]]]:
    """(fence language, [(line number, line)]) of every fenced bash / sh / console block."""
    lang, lines = None, []
    for number, line in enumerate(text.splitlines(), start=1):
        fence = re.match(r"^\s*```\s*([\w-]*)", line)
        if fence and lang is None:
            lang, lines = fence.group(1).lower() or "-", []
        elif fence:
            if lang in SHELL_FENCES:
                yield lang, lines
            lang = None
        elif lang is not None:
            lines.append((number, line))


def logical_lines(lang: str, lines: list[tuple[int, str]]) -> Iterator[tuple[int, str]]:
    """Lines joined over trailing backslashes; in a console block only the `$ ` prompted ones."""
    start, parts = None, []
    for number, line in lines:
        if start is None:
            if lang == "console":
                if not line.lstrip().startswith("$ "):
                    continue  # the command's output
                line = line.lstrip()[2:]
            start = number
        if line.rstrip().endswith("\\"):
            parts.append(line.rstrip()[:-1])
            continue
        parts.append(line)
        yield start, " ".join(parts)
        start, parts = None, []
    if start is not None:
        yield start, " ".join(parts)


def split_commands(line: str) -> list[list[str]]:
    """The simple commands of one logical line, split at `;`, `&&`, `||`, `|` and `&`; comments dropped."""
    lexer = shlex.shlex(line, posix=True, punctuation_chars="&|;")
    lexer.whitespace_split = True
    commands, words = [], []
    for token in lexer:
        if token and set(token) <= set("&|;"):
            commands.append(words)
            words = []
        else:
            words.append(token)
    commands.append(words)
    return [c for c in commands if c]


def _expand(word: str, variables: dict[str, str]) -> str:
    return VARIABLE.sub(lambda m: variables.get(m.group(1), m.group(0)), word)


def commands(doc: str, text: str) -> list[Command]:
    """Every simple command of the page's shell blocks, with `uv run`, environment assignments and
    shell keywords stripped and the variables of `for NAME in VALUES` loops set to their first value."""
    out = []
    for lang, lines in shell_blocks(text):
        loop_vars: dict[str, str] = {}
        for number, line in logical_lines(lang, lines):
            for words in split_commands(line):
                while words and (words[0] in SHELL_KEYWORDS or ASSIGNMENT.match(words[0])):
                    words = words[1:]
                if words[:1] == ["for"] and len(words) >= 4 and words[2] == "in":
                    loop_vars[words[1]] = words[3]
                    continue
                if words[:2] == ["uv", "run"]:
                    words = words[2:]
                    while words and words[0].startswith("--"):
                        words = words[1:]  # uv run's own flags (--frozen, --no-sync)
                if not words:
                    continue
                words = [_expand(w, loop_vars) for w in words]
                out.append(Command(doc, number, " ".join(words), tuple(words)))
    return out


def _parse(parser, argv: list[str], errors: tuple[type[BaseException], ...] = ()) -> str | None:
    """None if `parser` accepts `argv` (or prints its help), else the parser's own message."""
    captured = io.StringIO()
    try:
        with contextlib.redirect_stderr(captured), contextlib.redirect_stdout(io.StringIO()):
            parser.parse_args(argv)
    except SystemExit as e:
        if e.code in (0, None):
            return None
        lines = [x for x in captured.getvalue().splitlines() if x.strip()]
        return lines[-1] if lines else f"exit code {e.code}"
    except errors:
        lines = [x for x in captured.getvalue().splitlines() if x.strip()]
        return lines[-1] if lines else "refused by the parser"
    return None


def check_module_command(cmd: Command) -> list[str]:
    words = list(cmd.words)
    module, argv = words[2], words[3:]
    try:
        build_parser = importlib.import_module(module).build_parser
    except ImportError as e:
        return [f"{cmd.where()}: no module {module} ({e})"]
    except AttributeError:
        return [f"{cmd.where()}: {module} has no build_parser() to check the command with"]
    message = _parse(build_parser(), argv)
    return [] if message is None else [f"{cmd.where()}: {message}"]


def _resolve(value, context: dict):
    """A `${a.b}` reference of a dvc.yaml, looked up in its variables; any other value unchanged."""
    if isinstance(value, str) and (m := re.fullmatch(r"\$\{\s*([\w.-]+)\s*\}", value)):
        value = context
        for key in m.group(1).split("."):
            value = value[key]
    return value


def _to_str(value) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else str(value)


def _composite(value) -> bool:
    return isinstance(value, (list, dict))


def stage_names(dvc_yaml: Path) -> set[str]:
    """The stage names of a dvc.yaml as DVC names them: `name`, and for a `foreach` / `matrix`
    stage its group name and one `name@key` per item (dvc/parsing/__init__.py's rules)."""
    spec = _load_yaml(dvc_yaml.read_text()) or {}
    context: dict = {}
    default = dvc_yaml.parent / "params.yaml"
    if default.is_file():
        context.update(_load_yaml(default.read_text()))
    for entry in spec.get("vars", []):
        if isinstance(entry, dict):
            context.update(entry)
        else:
            context.update(_load_yaml((dvc_yaml.parent / entry.split(":")[0]).read_text()))
    names = set()
    for name, stage in (spec.get("stages") or {}).items():
        names.add(name)
        if "foreach" in stage:
            items = _resolve(stage["foreach"], context)
            if isinstance(items, dict):
                keys = [_to_str(k) for k in items]
            elif any(_composite(v) for v in items):
                keys = [str(i) for i in range(len(items))]
            else:
                keys = [_to_str(v) for v in items]
            names.update(f"{name}@{k}" for k in keys)
        elif "matrix" in stage:
            axes = [(k, _resolve(v, context)) for k, v in stage["matrix"].items()]
            for combination in itertools.product(*(list(enumerate(values)) for _, values in axes)):
                fragments = [
                    f"{k}{i}" if _composite(v) else _to_str(v) for (k, _), (i, v) in zip(axes, combination, strict=True)
                ]
                names.add(f"{name}@{'-'.join(fragments)}")
    return names


@functools.cache
def stage_files() -> tuple[Path, ...]:
    """Every dvc.yaml of the repository: the root's and the stage groups' (hidden folders and data/ aside)."""
    found = []
    for folder, subfolders, files in os.walk(ROOT):
        subfolders[:] = sorted(d for d in subfolders if not d.startswith(".") and Path(folder, d) != ROOT / "data")
        if "dvc.yaml" in files:
            found.append(Path(folder, "dvc.yaml"))
    return tuple(found)


@functools.cache
def stages_by_file() -> dict[str, set[str]]:
    return {f.relative_to(ROOT).as_posix(): stage_names(f) for f in stage_files()}


@functools.cache
def dvc_outputs() -> tuple[str, ...]:
    """The output paths DVC keeps in its cache, not in git (a clone has them after `dvc repro` or
    `dvc pull`), `${...}` as a wildcard, relative to the repository root."""
    outs = []
    for dvc_yaml in stage_files():
        for stage in (_load_yaml(dvc_yaml.read_text()).get("stages") or {}).values():
            wdir = dvc_yaml.parent / stage.get("wdir", ".")
            for out in stage.get("outs", []):
                if isinstance(out, dict):
                    (out, options), *_ = out.items()
                    if (options or {}).get("cache", True) is False:
                        continue  # in git: it must exist
                path = (wdir / re.sub(r"\$\{[^}]*\}", "*", out)).resolve()
                outs.append(path.relative_to(ROOT).as_posix())
    return tuple(outs)


@functools.cache
def stage_written() -> tuple[str, ...]:
    """The files a stage writes beside its output that neither git nor DVC keeps: .dvcignore's
    patterns (the recordings, which `python -m pipeline.record --rrd-only` writes in a clone)."""
    lines = (ROOT / ".dvcignore").read_text().splitlines()
    return tuple(line.strip().lstrip("/") for line in lines if line.strip() and not line.startswith("#"))


@functools.cache
def dvc_parser():
    return get_main_parser()


def check_dvc_command(cmd: Command) -> list[str]:
    stages = stages_by_file()
    argv = list(cmd.words[1:])
    message = _parse(dvc_parser(), argv, errors=(DvcParserError,))
    if message is not None:
        return [f"{cmd.where()}: dvc refuses it: {message}"]
    if not any(tuple(argv[: len(c)]) == c for c in DVC_TARGET_COMMANDS):
        return []
    args = dvc_parser().parse_args(argv)
    if getattr(args, "glob", False):
        return []
    errors = []
    for target in args.targets or []:
        file, _, name = target.rpartition(":") if ":" in target else ("", "", target)
        if not file and name.endswith("dvc.yaml"):
            file, name = name, ""
        file = file or "dvc.yaml"
        if file not in stages:
            errors.append(f"{cmd.where()}: dvc target {target!r}: {file} is not a stage file of the repository")
        elif name and name not in stages[file]:
            errors.append(f"{cmd.where()}: dvc target {target!r} is not a stage of {file}")
    return errors


def path_candidates(words: tuple[str, ...]) -> Iterator[str]:
    """The words that name repository paths: with a `/` or a known file suffix, starting with a
    top-level entry of the repository (the value of `--opt=value` too)."""
    top = {p.name for p in ROOT.iterdir() if p.name != ".git"}
    for word in words:
        if word.startswith("-") and "=" in word:
            word = word.split("=", 1)[1]
        if "://" not in word:
            word = word.split(":")[0]  # a DVC target `dvc.yaml:stage`
        if "://" in word or "<" in word or "$" in word:
            continue  # URLs, placeholders, unset variables
        if ("/" in word or word.endswith(PATH_SUFFIXES)) and word.split("/")[0] in top:
            yield word.rstrip("/")


def _written(path: str, written: set[str]) -> bool:
    return any(path == w or path.startswith(w.rstrip("/") + "/") for w in written)


def check_paths(cmd: Command, written: set[str]) -> list[str]:
    """Paths the command names that are not in the repository; adds the paths it writes to `written`."""
    words = list(cmd.words)
    writes = {words[i + 1] for i, w in enumerate(words[:-1]) if w in OUTPUT_OPTIONS}
    errors = []
    for path in path_candidates(cmd.words):
        if path in writes:
            continue
        exists = any(ROOT.glob(path)) if any(c in path for c in "*?[") else (ROOT / path).exists()
        under_output = any(fnmatch.fnmatch(path, o) or fnmatch.fnmatch(path, o + "/*") for o in dvc_outputs())
        under_output |= any(fnmatch.fnmatch(path, w) for w in stage_written())
        if not (exists or under_output or _written(path, written)):
            errors.append(f"{cmd.where()}: {path} does not exist in the repository")
    written |= writes
    return errors


def check_page(path: Path, doc: str | None = None) -> tuple[list[str], int]:
    """(every problem of the page's shell commands, how many commands were checked)."""
    doc = doc or path.relative_to(ROOT).as_posix()
    errors: list[str] = []
    written: set[str] = set()
    cmds = commands(doc, path.read_text())
    for cmd in cmds:
        w = cmd.words
        if len(w) >= 3 and w[0] in ("python", "python3") and w[1] == "-m" and w[2].split(".")[0] in CLI_PACKAGES:
            errors += check_module_command(cmd)
        elif w[0] == "dvc":
            errors += check_dvc_command(cmd)
        errors += check_paths(cmd, written)
    return errors, len(cmds)


def doc_pages() -> list[Path]:
    return [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]


def test_every_documented_command_parses_and_names_what_exists():
    failures, checked = [], 0
    for page in doc_pages():
        errors, n = check_page(page)
        failures += errors
        checked += n
    assert checked > 20, f"only {checked} shell commands found in the docs: is the fence parsing broken?"
    assert not failures, "the docs have drifted from the code:\n" + "\n".join(failures)


def test_stage_names_expand_as_dvc_names_them():
    """The expansion of foreach / matrix stages gives exactly the stage names DVC lists, and
    every stage of a committed lock is one of them (a lock may lack the stages of a run still
    under way)."""
    files = [str(f.relative_to(ROOT)) for f in stage_files()]
    every = subprocess.run(  # one DVC call for every stage file: a group's names come as `<file>:<name>`
        [sys.executable, "-m", "dvc", "stage", "list", "--name-only", *files],
        cwd=ROOT,
        env={**os.environ, "DVC_NO_ANALYTICS": "1"},
        capture_output=True,
        text=True,
        check=True,
    ).stdout.split()
    by_file: dict[str, set[str]] = {}
    for n in every:
        file, _, name = n.rpartition(":")
        by_file.setdefault(file or "dvc.yaml", set()).add(name)
    assert len(files) > 1 and sorted(by_file) == sorted(files)
    for dvc_yaml, file in zip(stage_files(), files, strict=True):
        names = stage_names(dvc_yaml)
        listed = by_file[file]
        groups = {n.split("@")[0] for n in listed if "@" in n}
        assert names - groups == listed, (
            f"{dvc_yaml}: expanded {sorted(names - groups - listed)}, not {sorted(listed - names)}"
        )
        lock = dvc_yaml.with_name("dvc.lock")
        if lock.is_file():
            # the lock's top-level stage keys (parsing the whole lock, 0.7 MB, would take seconds)
            locked = set(re.findall(r"^  ([^\s#][^:]*):\s*$", lock.read_text(), flags=re.MULTILINE))
            assert locked <= names, (
                f"{dvc_yaml}: {lock.name} holds stages dvc.yaml no longer has: {sorted(locked - names)}"
            )
    assert "train_hgrl@I-1.0" in stage_names(ROOT / "dvc.yaml")


GOOD = """\
Intro text with a path that is not checked: hgrl/nowhere.py

```bash
# a comment naming hgrl/nowhere.py
CI=true uv run python -m hgrl.cli.run --controller tl --intersection I --demand 900 \\
    --penetration 1.0 --seed 0 --out data/runs/x.json    # writes data/runs/x.json
uv run python -m hgrl.cli.train --intersection I --penetration 1.0 --method hgrl --seed 0 --out data/runs/m
uv run python -m hgrl.cli.evaluate --controllers hgrl --checkpoint data/runs/m --intersection I \\
    --demands 600 900 --penetration 1.0 --seeds 100 --out data/runs/m.csv
for p in 0.5 1.0; do
  uv run python -m hgrl.cli.evaluate --controllers resolver --intersection II --demands 900 \\
      --penetration $p --seeds 100 --out data/runs/resolver/II-p$p.csv
done
DVC_NO_ANALYTICS=1 uv run dvc repro --single-item train_hgrl@I-1.0 && dvc status pipeline/robustness-study/dvc.yaml
uv run dvc exp run --queue -S reward.w_v=0.1 -n wv01 evaluate_hgrl@I-0.5 train_wang
uv run dvc repro pipeline/robustness-study/dvc.yaml:robustness_train@0.7
uv run rerun data/recordings/I-p1.0-hgrl-s0-d900-s100.rrd &   # a DVC output
cat params.yaml hgrl/env/resolver.py data/eval/*-yan.csv
```

```console
$ uv run python -m hgrl.cli.conflicts --intersection II
E-L  conflicts with hgrl/not/a/path.py (output, not a command)
```

```python
read_trace("hgrl/nowhere.mcap")   # not a shell block
```
"""

BROKEN = {
    "unknown option": (
        "uv run python -m hgrl.cli.run --controller tl --intersection I --demand 900 \\\n"
        "    --penetration 1.0 --seed 0 --out data/runs/x.json --steps 600",
        "unrecognized arguments: --steps 600",
    ),
    "missing required option": (
        "uv run python -m hgrl.cli.train --intersection I --penetration 1.0 --method hgrl --out data/runs/m",
        "the following arguments are required: --seed",
    ),
    "bad value": (
        "python -m pipeline.evaluate --controller tl --intersection I --penetration high --out data/runs/e.csv",
        "invalid float value: 'high'",
    ),
    "unknown module": ("uv run python -m hgrl.cli.simulate --seed 0", "no module hgrl.cli.simulate"),
    "unknown subcommand": ("uv run python -m hgrl.cli.bench environment", "invalid choice: 'environment'"),
    "unknown stage": ("DVC_NO_ANALYTICS=1 uv run dvc repro train_hgrl@I-0.55", "'train_hgrl@I-0.55' is not a stage"),
    "stage of another group": (
        "uv run dvc exp run pipeline/robustness-study/dvc.yaml:record",
        "'pipeline/robustness-study/dvc.yaml:record' is not a stage",
    ),
    "unknown stage file": ("uv run dvc status pipeline/nothing/dvc.yaml", "is not a stage file"),
    "unknown dvc option": ("uv run dvc repro --only train_hgrl@I-1.0", "dvc refuses it"),
    "missing path": ("cat hgrl/env/resolvers.py", "hgrl/env/resolvers.py does not exist"),
    "missing checkpoint": (
        "uv run python -m hgrl.cli.run --controller hgrl --checkpoint data/policies/I-p1.0-hgrl/s9.pt "
        "--intersection I --demand 900 --penetration 1.0 --seed 100 --out data/runs/x.json",
        "data/policies/I-p1.0-hgrl/s9.pt does not exist",
    ),
}


def test_a_correct_page_passes(tmp_path):
    page = tmp_path / "good.md"
    page.write_text(GOOD)
    errors, n = check_page(page, doc="good.md")
    assert errors == []
    assert n == 11  # the console block's output line and the python block are not commands


@pytest.mark.parametrize("case", sorted(BROKEN))
def test_a_broken_command_or_path_fails_naming_file_line_and_command(tmp_path, case):
    command, message = BROKEN[case]
    page = tmp_path / "broken.md"
    page.write_text(GOOD.replace("```console\n", f"```console\n$ {command}\n", 1))
    line = GOOD[: GOOD.index("```console\n")].count("\n") + 2
    errors, _ = check_page(page, doc="broken.md")
    shown = command.split("\\")[0].replace("uv run ", "").replace("DVC_NO_ANALYTICS=1 ", "").strip()
    assert errors, f"{case}: not caught"
    assert all(e.startswith(f"broken.md:{line}: `{shown}") for e in errors), errors
    assert any(message in e for e in errors), errors
