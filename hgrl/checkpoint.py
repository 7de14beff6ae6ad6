"""Training checkpoints and the policies they ship: written atomically, read back with clear
errors, matched to the scenario.

A training run writes two files per update: `checkpoint.pt`, its whole resumable state (the
learner's weights and optimizer, a replay buffer), and `policy.pt`, the weights alone with the
run's metadata, which evaluation and recording load and the pipeline keeps in git. Neither
holds a wall time, so a retrained run writes both byte for byte again."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import torch

from hgrl.atomic import atomic_write
from hgrl.config import ConfigError

FORMAT = 2  # 2: weights and optimizer under "learner" (PPO, DQN or PG state)
FILE = "checkpoint.pt"
LOG_FILE = "train_log.csv"
POLICY_FORMAT = "hgrl-policy-1"
POLICY_FILE = "policy.pt"


class CheckpointError(ConfigError):
    """A checkpoint is missing, corrupted, or does not fit the scenario it is asked to drive."""


def save_atomic(path: Path, payload: dict[str, Any]) -> None:
    """torch.save through memory: a file target would name the archive's records after the
    temporary file, so two identical payloads would differ in bytes."""
    buffer = io.BytesIO()
    torch.save(payload, buffer)
    atomic_write(path, lambda tmp: Path(tmp).write_bytes(buffer.getvalue()))


def _read(path: str | Path, name: str, fmt: int | str, kind: str) -> dict[str, Any]:
    """The payload of file `path` (or of `path`/`name` for a folder), if it is an hgrl `kind`."""
    path = Path(path)
    if path.is_dir():
        path = path / name
    if not path.is_file():
        raise CheckpointError(f"--checkpoint: no {kind} at {path}")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as err:  # any failure to read means the file is unusable
        raise CheckpointError(f"--checkpoint: {path} is corrupted or not a {kind} ({err})") from None
    if not isinstance(payload, dict) or payload.get("format") != fmt:
        raise CheckpointError(f"--checkpoint: {path} is not an hgrl {kind} (format {fmt})")
    return payload


def load(directory: str | Path) -> dict[str, Any]:
    """A training checkpoint, or that of a run folder (its `checkpoint.pt`)."""
    return _read(directory, FILE, FORMAT, "checkpoint")


def policy_of(payload: dict[str, Any], weights: dict[str, Any] | None = None) -> dict[str, Any]:
    """The shipped part of a training checkpoint: the acting network's weights (`weights`, the
    learner's own by default; a method may ship them in fewer bytes) and the metadata."""
    return {
        "format": POLICY_FORMAT,
        "meta": payload["meta"],
        "iteration": payload["iteration"],
        "complete": payload["complete"],
        "weights": payload["learner"]["model"] if weights is None else weights,
    }


def load_policy(path: str | Path) -> dict[str, Any]:
    """A policy file, or the policy of a run folder (its `policy.pt`)."""
    return _read(path, POLICY_FILE, POLICY_FORMAT, "policy file")


def check_matches(payload: dict[str, Any], method: str, intersection: str, obs_dim: int) -> None:
    meta = payload["meta"]
    if meta["method"] != method:
        raise CheckpointError(f"--checkpoint: the checkpoint holds a {meta['method']!r} model, not {method!r}")
    if meta["intersection"] != intersection:
        raise CheckpointError(
            f"--checkpoint: trained for intersection {meta['intersection']}, asked to drive {intersection}"
        )
    if meta["obs_dim"] != obs_dim:
        raise CheckpointError(
            f"--checkpoint: the model takes {meta['obs_dim']} observation features, the scenario gives {obs_dim}"
        )
    if not payload.get("complete", False):
        raise CheckpointError(
            f"--checkpoint: training stopped at update {payload['iteration']} of "
            f"{meta['iterations']}; finish it first (run the same train command again)"
        )
