"""What every stage script shares: loading params.yaml and turning user errors into exit code 2."""

from __future__ import annotations

import sys
from collections.abc import Callable

from hgrl.config import ConfigError


def run_stage(name: str, body: Callable[[], None]) -> int:
    """Run a stage body; a ConfigError (bad parameter or argument) prints `error: <stage>: ...` and exits 2."""
    try:
        body()
    except ConfigError as err:
        print(f"error: stage {name}: {err}", file=sys.stderr)
        return 2
    return 0
