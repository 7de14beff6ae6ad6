"""The recording's writer process: the episode hands each step's data to it and goes on.

Encoding and writing the rerun recording (`rerun_log`) and the MCAP trace (`trace_writer`) is
most of what recording costs. A child process (`python -m hgrl.recording.writer`) does it beside
the episode, on the machine's other core: the episode's process only assembles the step's plain
data (`steps.RawStep`: references and numpy arrays), pickles it and queues the bytes; a thread
writes them into the child's stdin, so the episode never waits for the child. Messages are
written in the order they were queued, so the trace is the same bytes as one written in the
episode's own process.

The child is a fresh interpreter that imports rerun, mcap and sumolib but neither libsumo nor
torch, so it starts in a fraction of an episode's warm-up. It writes to the temporary paths it is
given and answers `("done", "")` on its stdout once both files are complete; the caller renames
them into place only then. A writer that fails or dies is a `WriterError` at `finish`, with the
child's traceback: never a silently short file.
"""

from __future__ import annotations

import contextlib
import os
import pickle
import queue
import subprocess
import sys
import threading
import traceback
from dataclasses import dataclass
from pathlib import Path

from hgrl.config import Config
from hgrl.recording.steps import RawStep, StepAssembler
from hgrl.scenario import Scenario

_PACKAGE_ROOT = Path(__file__).resolve().parent.parent.parent  # the folder that holds `hgrl`


@dataclass(frozen=True)
class WriterSpec:
    """What the writer needs to open its outputs (all picklable)."""

    cfg: Config
    scn: Scenario
    meta: dict[str, str]
    lanes: list[str]
    conflicts: dict[str, list[str]]
    relations: tuple[str, ...]  # the graph's edge types (hgrl.graph.RELATIONS)
    conflict_relation: str  # the one whose edges carry attention (hgrl.graph.CONF)
    rrd: Path | None  # temporary path of the rerun recording
    mcap: Path | None  # temporary path of the trace
    connect: str | None  # rerun URL to stream to


class WriterError(RuntimeError):
    """The writer process failed; the message holds its traceback."""


class WriterProcess:
    """One episode's writer: started early (its imports overlap the episode's start), then
    `open` with the episode's spec, `step` per decision step, and `finish` or `discard`."""

    def __init__(self):
        env = dict(os.environ)
        env["PYTHONPATH"] = os.pathsep.join(p for p in (str(_PACKAGE_ROOT), env.get("PYTHONPATH")) if p)
        self._proc = subprocess.Popen(
            [sys.executable, "-m", "hgrl.recording.writer"], stdin=subprocess.PIPE, stdout=subprocess.PIPE, env=env
        )
        self._queue: queue.SimpleQueue = queue.SimpleQueue()
        self._feeder = threading.Thread(target=self._feed, name="hgrl-writer-feed", daemon=True)
        self._feeder.start()

    def open(self, spec: WriterSpec) -> None:
        """The episode's outputs and what they need; the child opens them."""
        self._put(spec)

    @property
    def pid(self) -> int:
        return self._proc.pid

    def step(self, raw: RawStep) -> None:
        """Queue one decision step (pickled now: what it refers to may change after the call)."""
        self._put(("step", raw))

    def finish(self, final: dict, last: RawStep) -> None:
        """The episode's result (`final`) and its last state (`last`, no decision); returns once
        both files are complete."""
        self._put(("end", (final, last)))
        self._queue.put(None)
        self._feeder.join()
        try:
            status, detail = pickle.load(self._proc.stdout)
        except EOFError:
            status, detail = "died", "the writer process exited without a reply"
        code = self._proc.wait()
        if status != "done" or code != 0:
            raise WriterError(f"the recording writer failed (exit code {code}):\n{detail}")

    def discard(self) -> None:
        """Stop the writer without finishing its files (the episode failed); returns once it has
        exited, so the caller can remove the temporary files."""
        self._proc.kill()
        self._proc.wait()
        self._queue.put(None)
        self._feeder.join()

    def _put(self, message) -> None:
        self._queue.put(pickle.dumps(message, protocol=pickle.HIGHEST_PROTOCOL))

    def _feed(self) -> None:
        """Write queued messages into the child's stdin until the sentinel (or a dead child)."""
        pipe, open_ = self._proc.stdin, True
        while (message := self._queue.get()) is not None:
            if open_:
                try:
                    pipe.write(message)
                except (BrokenPipeError, ValueError):  # the child is gone: `finish` reports why
                    open_ = False
        with contextlib.suppress(BrokenPipeError, ValueError):
            pipe.close()


def serve(inbox, outbox) -> int:
    """The child: read the spec, open the outputs, write every step, finish on "end"."""
    # Imported here, in the child only: the episode's process does not need rerun or mcap.
    from hgrl.recording.rerun_log import RerunLog  # noqa: PLC0415
    from hgrl.recording.trace_writer import TraceWriter  # noqa: PLC0415

    trace = rerun = None
    try:
        spec: WriterSpec = pickle.load(inbox)
        steps = StepAssembler(spec.lanes, spec.relations, spec.conflict_relation)
        if spec.mcap is not None:
            trace = TraceWriter(spec.mcap, spec.meta)
        if spec.rrd is not None or spec.connect is not None:
            rerun = RerunLog(spec.rrd, spec.cfg, spec.scn, spec.meta, spec.lanes, spec.conflicts, connect=spec.connect)
        while True:
            kind, body = pickle.load(inbox)
            if kind == "step":
                t = body.time_s
                decisions, graph, metrics, edge_rows = steps.assemble(body)
                if trace is not None:
                    for d in decisions:
                        trace.message("/decisions", t, d)
                    trace.message("/graph", t, graph)
                    trace.message("/metrics", t, metrics)
                if rerun is not None:
                    rerun.log_step(t, body.vehicles, decisions, graph, metrics, edge_rows)
            elif kind == "end":
                final, last = body
                if trace is not None:
                    trace.message("/metrics", last.time_s, {**steps.metrics(last, 0), "result": final})
                    trace.close()
                    trace = None
                if rerun is not None:
                    rerun.finish(final)
                    rerun = None
                pickle.dump(("done", ""), outbox)
                return 0
            else:
                raise ValueError(f"unknown writer message {kind!r}")
    except BaseException:  # reported to the episode's process, which raises it
        pickle.dump(("error", traceback.format_exc()), outbox)
        return 1
    finally:
        outbox.flush()
        if trace is not None:
            trace.discard()
        if rerun is not None:
            rerun.discard()


if __name__ == "__main__":
    # Replies go to the original stdout; anything a library prints goes to stderr instead.
    replies = os.fdopen(os.dup(sys.stdout.fileno()), "wb")
    os.dup2(sys.stderr.fileno(), sys.stdout.fileno())
    sys.exit(serve(sys.stdin.buffer, replies))
