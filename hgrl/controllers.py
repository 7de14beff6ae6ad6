"""Any controller by name: a rule from `hgrl.baselines.rules`, the lookahead planner, or a learned one from its
checkpoint."""

from __future__ import annotations

from pathlib import Path

from hgrl.baselines.order_planner import OrderPlanner
from hgrl.baselines.planner import Planner
from hgrl.baselines.rules import RULES
from hgrl.config import Config, ConfigError
from hgrl.episode import Controller
from hgrl.methods import CONTROLLERS, LEARNED

# The references built from the scenario (methods.CLAIRVOYANT), by name: made from the params and
# checked against the intersection they run on.
CLAIRVOYANT_CONTROLLERS = {c.name: c for c in (Planner, OrderPlanner)}


def make_controller(
    cfg: Config, name: str, checkpoint_dir: Path | None, intersection: str, scenario_dir: str | Path
) -> Controller:
    """A rule by name, the planner from the params, or a learned controller from its checkpoint,
    checked against the scenario."""
    if name not in CONTROLLERS:
        raise ConfigError(f"--controller: unknown controller {name!r} (one of {', '.join(CONTROLLERS)})")
    if name in CLAIRVOYANT_CONTROLLERS:
        return CLAIRVOYANT_CONTROLLERS[name](cfg, intersection, scenario_dir)
    if name not in LEARNED:
        return RULES[name]()
    if checkpoint_dir is None:
        raise ConfigError(f"--checkpoint: required for the learned controller {name!r}")
    # Lazy for start-up cost: torch and PyTorch Geometric load only for a learned controller.
    from hgrl.learn.policy import load_controller  # noqa: PLC0415

    return load_controller(cfg, checkpoint_dir, name, intersection, scenario_dir)


def seed_episode(controller: Controller, seed: int) -> None:
    """Start a sampling controller's draws of an episode from the episode's seed (a controller
    with a torch `generator`: a learned policy with `eval.greedy: false`). A controller is loaded
    once per worker and plays many episodes, so without this an episode's actions would depend
    on which episodes the same worker played before it; a greedy controller draws nothing."""
    generator = getattr(controller, "generator", None)
    if generator is not None:
        generator.manual_seed(seed)
