"""Read an MCAP decision trace back: one row per decision, and the episode's metadata."""

from __future__ import annotations

import json
from pathlib import Path

import pandas as pd
from mcap.reader import make_reader

from hgrl.config import ConfigError


def read_trace(path: str | Path) -> pd.DataFrame:
    """An MCAP trace as one row per (time, agent) decision: time_s, vehicle, movement, go_prob,
    value, action, executed, override, reward, one `r_*`/`p_*` column per reward term, and the
    observation as a list in `observation`."""
    path = Path(path)
    if not path.is_file():
        raise ConfigError(f"trace: {path} does not exist")
    rows = []
    with open(path, "rb") as f:
        for _, _, message in make_reader(f).iter_messages(topics=["/decisions"]):
            d = json.loads(message.data)
            terms = d.pop("reward_terms")
            rows.append({**d, **terms})
    columns = ["time_s", "vehicle", "movement", "go_prob", "value", "action", "executed", "override", "reward"]
    frame = pd.DataFrame(rows)
    if frame.empty:
        return pd.DataFrame(columns=columns + ["observation"])
    rest = [c for c in frame.columns if c not in columns]
    return frame[columns + rest]


def trace_metadata(path: str | Path) -> dict[str, str]:
    """The `episode` metadata record of an MCAP trace."""
    with open(path, "rb") as f:
        for record in make_reader(f).iter_metadata():
            if record.name == "episode":
                return dict(record.metadata)
    return {}
