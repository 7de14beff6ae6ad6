"""What the command-line mains share: output checks, the JSON writer, a free port, a rerun process."""

from __future__ import annotations

import json
import os
import socket
import subprocess
import sys
import time
from pathlib import Path

from hgrl.atomic import atomic_write
from hgrl.config import ConfigError


def write_json_atomic(path: Path, data: dict) -> None:
    def write(tmp: str) -> None:
        with open(tmp, "w") as f:
            json.dump(data, f, indent=2, sort_keys=True)
            f.write("\n")

    atomic_write(path, write)


def check_output_path(path: Path, key: str = "--out") -> None:
    """A clear error before any work if `path` cannot be written as a file."""
    if path.is_dir():
        raise ConfigError(f"{key}: {path} is a directory")
    parent = path.parent
    while not parent.exists():
        parent = parent.parent
    if not parent.is_dir():
        raise ConfigError(f"{key}: {parent} is a file, not a folder")
    if not os.access(parent, os.W_OK):
        raise ConfigError(f"{key}: {path.parent} is not writable")


def act_on_one_thread() -> None:
    """A single episode acts as the evaluation workers do: on one torch thread (the graphs are
    small; two threads beside a busy core slow each forward pass manyfold). Call after the
    controller is made; a controller without torch leaves torch unimported."""
    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(1)


def free_port() -> int:
    """A TCP port of 127.0.0.1 that nothing listens on now."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def start_rerun(args: list[str], port: int, timeout_s: float = 30.0) -> subprocess.Popen:
    """`python -m rerun <args>` in a session of its own (it outlives this process unless stopped;
    the wrapper starts the viewer binary as a child, so stop its process group), once it listens
    on `port` of 127.0.0.1; a ConfigError if it exits or does not listen within `timeout_s`."""
    proc = subprocess.Popen(
        [sys.executable, "-m", "rerun", *args],
        start_new_session=True,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    deadline = time.monotonic() + timeout_s
    while True:
        try:
            socket.create_connection(("127.0.0.1", port), timeout=1.0).close()
            return proc
        except OSError:
            if proc.poll() is not None:
                raise ConfigError(f"rerun {args[0]}: exited with code {proc.returncode}") from None
            if time.monotonic() > deadline:
                proc.kill()
                raise ConfigError(
                    f"rerun {' '.join(args)}: not listening on port {port} after {timeout_s:g} s"
                ) from None
            time.sleep(0.2)
