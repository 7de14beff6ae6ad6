"""hgrl/atomic.py: a reader sees the old file or the new one, never a half-written one, even when
the writer fails or is killed mid-write; nothing of the temporary file is left where a reader looks."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from hgrl import checkpoint
from hgrl.atomic import atomic_write

ROOT = Path(__file__).resolve().parent.parent


def test_the_new_content_replaces_the_old_and_no_temporary_file_stays(tmp_path):
    path = tmp_path / "sub" / "x.csv"
    atomic_write(path, lambda tmp: Path(tmp).write_text("old\n"))
    atomic_write(path, lambda tmp: Path(tmp).write_text("new\n"))
    assert path.read_text() == "new\n"
    assert sorted(p.name for p in path.parent.iterdir()) == ["x.csv"]


def test_a_writer_that_fails_leaves_the_old_file_and_raises(tmp_path):
    path = tmp_path / "x.csv"
    path.write_text("old\n")

    def half(tmp: str) -> None:
        Path(tmp).write_text("ne")
        raise RuntimeError("disk full")

    with pytest.raises(RuntimeError, match="disk full"):
        atomic_write(path, half)
    assert path.read_text() == "old\n" and sorted(p.name for p in tmp_path.iterdir()) == ["x.csv"]


WRITER = """
import os, signal, sys
from pathlib import Path
from hgrl.atomic import atomic_write

def half(tmp):
    Path(tmp).write_text("half of the new")
    os.kill(os.getpid(), signal.SIGKILL)

atomic_write(sys.argv[1], half)
"""


def test_a_writer_killed_mid_write_leaves_the_old_file_whole(tmp_path):
    path = tmp_path / "checkpoint.pt"
    checkpoint.save_atomic(path, {"format": checkpoint.FORMAT, "iteration": 1})
    before = path.read_bytes()
    done = subprocess.run([sys.executable, "-c", WRITER, str(path)], env={**os.environ, "PYTHONPATH": str(ROOT)})
    assert done.returncode == -signal.SIGKILL
    assert path.read_bytes() == before and checkpoint.load(path)["iteration"] == 1
    # the killed writer's temporary file is hidden beside it, never the file a reader opens
    assert [p.name for p in tmp_path.iterdir() if p.name != "checkpoint.pt"][0].startswith(".checkpoint.pt.")
