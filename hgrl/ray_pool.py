"""Ray, and the one module that imports it: a pool of actors, one libsumo simulation each
(`runtime.backend: ray`), for the rollout workers and the evaluation episodes."""

from __future__ import annotations

import os
from collections.abc import Callable, Iterator
from typing import Any

from hgrl.config import RuntimeConfig


class _Actor:
    """One Ray worker process (libsumo holds one simulation per process): it keeps what
    `setup(*args)` returns (a network, a controller) and runs its calls one after another, in the
    order they were submitted."""

    def __init__(self, cwd: str, setup: Callable[..., Any], args: tuple) -> None:
        if os.path.isdir(cwd):  # relative data paths as the driver sees them (the same checkout on every node)
            os.chdir(cwd)
        self.state = setup(*args)

    def call(self, fn: Callable[..., Any], *args: Any) -> Any:
        return fn(self.state, *args)


def _ray(runtime: RuntimeConfig, actors: int):
    """The ray module, connected: to `runtime.ray_address`, or to a local instance started here
    with a CPU per actor at least, so `actors` may exceed the cores."""
    import ray  # noqa: PLC0415  (start-up cost: only the ray backend needs Ray)

    if not ray.is_initialized():
        if runtime.ray_address is None:
            ray.init(num_cpus=max(actors, os.cpu_count() or 1), include_dashboard=False)
        else:
            ray.init(address=runtime.ray_address)
    return ray


class ActorPool:
    """`n` Ray actors, each set up by `setup(*args)`; `submit(w, fn, ...)` runs
    `fn(state, ...)` on actor `w`. Each actor takes one CPU, or a share of the cluster's CPUs
    when there are more actors than CPUs (the actors then take turns on the cores)."""

    def __init__(self, runtime: RuntimeConfig, n: int, setup: Callable[..., Any], args: tuple) -> None:
        self.ray = _ray(runtime, n)
        cpus = min(1.0, float(self.ray.cluster_resources().get("CPU", 1.0)) / n)
        cls = self.ray.remote(num_cpus=cpus)(_Actor)
        self.actors = [cls.remote(os.getcwd(), setup, args) for _ in range(n)]

    def put(self, value: Any):
        """A value shared by several calls, sent to the object store once."""
        return self.ray.put(value)

    def submit(self, w: int, fn: Callable[..., Any], *args: Any):
        return self.actors[w].call.remote(fn, *args)

    def get(self, refs: list) -> list:
        return self.ray.get(refs)

    def as_completed(self, refs: list) -> Iterator[tuple[int, Any]]:
        """(index in `refs`, result) as each call finishes."""
        index = {ref: k for k, ref in enumerate(refs)}
        pending = list(refs)
        while pending:
            done, pending = self.ray.wait(pending, num_returns=1)
            for ref in done:
                yield index[ref], self.ray.get(ref)

    def close(self, teardown: Callable[[Any], None] | None = None) -> None:
        """Run `teardown(state)` on every actor (if given), then end the actors (Ray itself stays
        up for the rest of this process: starting it costs seconds)."""
        try:
            if teardown is not None:
                self.ray.get([a.call.remote(teardown) for a in self.actors])
        finally:
            for a in self.actors:
                self.ray.kill(a)
            self.actors = []
