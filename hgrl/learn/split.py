"""Wall time of the named sections of a training update, summed over calls (`bench train`'s split)."""

from __future__ import annotations

import time
from collections import defaultdict
from collections.abc import Iterator
from contextlib import contextmanager, nullcontext


class Split:
    """`with split("backward"): ...` adds the block's wall time to its section."""

    def __init__(self) -> None:
        self.seconds: dict[str, float] = defaultdict(float)

    @contextmanager
    def __call__(self, section: str) -> Iterator[None]:
        start = time.perf_counter()
        try:
            yield
        finally:
            self.seconds[section] += time.perf_counter() - start


def untimed(section: str) -> nullcontext:
    """The stand-in for a `Split` where nothing is timed."""
    return nullcontext()
