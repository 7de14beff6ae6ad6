"""The MCAP decision trace of one episode: JSON-schema channels /decisions, /graph, /metrics
(schemas in `hgrl/schemas/`), log times = simulated time, byte-identical for the same seed."""

from __future__ import annotations

from pathlib import Path

import orjson
from mcap.writer import CompressionType, Writer

from hgrl import __version__

SCHEMA_DIR = Path(__file__).resolve().parent.parent / "schemas"
CHANNELS = {"/decisions": "decision", "/graph": "graph", "/metrics": "metrics"}


def _schema(name: str) -> bytes:
    return (SCHEMA_DIR / f"{name}.json").read_bytes()


def _json(data: dict) -> bytes:
    """Compact JSON with sorted keys; the same bytes for the same data. orjson writes NaN and
    infinity as null, which every schema's `number` field refuses (the schema test reads them)."""
    return orjson.dumps(data, option=orjson.OPT_SORT_KEYS)


class TraceWriter:
    """Writes one trace to `path` (the caller renames it into place when complete)."""

    def __init__(self, path: Path, meta: dict[str, str]):
        self._file = open(path, "wb")  # closed in close() or discard()
        self.writer = Writer(self._file, compression=CompressionType.ZSTD)
        self.writer.start(profile="", library=f"hgrl {__version__}")
        self.channels = {}
        for topic, schema in CHANNELS.items():
            sid = self.writer.register_schema(name=f"hgrl.{schema}", encoding="jsonschema", data=_schema(schema))
            self.channels[topic] = self.writer.register_channel(topic=topic, message_encoding="json", schema_id=sid)
        self.writer.add_metadata("episode", dict(sorted(meta.items())))
        self.seq = 0

    def message(self, topic: str, t: float, data: dict) -> None:
        ns = round(t * 1e9)
        self.writer.add_message(self.channels[topic], log_time=ns, data=_json(data), publish_time=ns, sequence=self.seq)
        self.seq += 1

    def close(self) -> None:
        """Finish the file: summary, index and footer."""
        self.writer.finish()
        self._file.close()

    def discard(self) -> None:
        """Close without finishing (the episode failed)."""
        self._file.close()
