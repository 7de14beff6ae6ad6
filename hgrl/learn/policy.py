"""A trained policy as a controller, checked against the scenario it is asked to drive."""

from __future__ import annotations

from pathlib import Path

from hgrl import checkpoint, config
from hgrl.config import Config, ConfigError
from hgrl.episode import Controller
from hgrl.learn.registry import METHODS, obs_dim_of
from hgrl.model import ModelDims


def load_controller(
    cfg: Config,
    directory: str | Path,
    method: str,
    intersection: str,
    scenario_dir: str | Path,
    obs_dim: int | None = None,
) -> Controller:
    """The controller of the policy file `directory` (or a run folder's policy.pt) for the
    scenarios of `cfg`; a CheckpointError if the file is missing, corrupted, unfinished, or was
    trained for another method, intersection (a run's site) or feature size (`obs_dim`; default
    the method's on the intersection). The network is built from the run's own params."""
    payload = checkpoint.load_policy(directory)
    meta = payload["meta"]
    if obs_dim is None:
        obs_dim = obs_dim_of(cfg, method, intersection, scenario_dir)
    checkpoint.check_matches(payload, method, intersection, obs_dim)
    try:
        trained = config.from_dict(meta["config"])
    except ConfigError as err:
        raise checkpoint.CheckpointError(
            f"--checkpoint: {directory} was trained with params this version does not read ({err}); retrain it"
        ) from None
    entry = METHODS[method]
    net = entry.network(trained, ModelDims.from_config(trained, meta["obs_dim"]))
    try:
        net.load_state_dict(payload["weights"])
    except RuntimeError as err:
        raise checkpoint.CheckpointError(f"--checkpoint: weights do not fit the model ({err})") from None
    net.eval()
    return entry.controller(net, cfg)
