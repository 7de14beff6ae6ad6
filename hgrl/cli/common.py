"""What the command-line mains share: output checks and the JSON writer."""

from __future__ import annotations

import json
import os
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
