"""Controllers behind one interface: the episode runner asks each for the actions of the agents."""

from __future__ import annotations

from typing import Protocol

from hgrl.env import GO, IntersectionEnv


class Controller(Protocol):
    name: str
    signalized: bool  # runs on the network with the fixed-time signal plan
    controls_cavs: bool  # CAVs in the control zone are agents of this controller

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        """Actions of env.agents at the current step."""
        ...


class FixedTimeSignal:
    """TL: the fixed-time plan of scenarios/<X>/<X>.tll.xml (one phase per approach,
    tl.green_s green and tl.yellow_s yellow each); SUMO drives every vehicle."""

    name = "tl"
    signalized = True
    controls_cavs = False

    def act(self, env):
        return {}


class Unsignalized:
    """NoTL: the unsignalized (priority) junction; SUMO drives every vehicle by its own
    right-of-way rules."""

    name = "notl"
    signalized = False
    controls_cavs = False

    def act(self, env):
        return {}


class AlwaysGo:
    """Every agent always chooses Go: the conflict resolver alone orders the box."""

    name = "always_go"
    signalized = False
    controls_cavs = True

    def act(self, env):
        return dict.fromkeys(env.agents, GO)


CONTROLLERS = {c.name: c for c in (FixedTimeSignal, Unsignalized, AlwaysGo)}
