"""The controllers without a model: fixed-time signal, SUMO's own junction, the resolver alone."""

from __future__ import annotations

from hgrl.env.core import IntersectionEnv
from hgrl.env.state import GO
from hgrl.episode import BaseController


class FixedTimeSignal(BaseController):
    """TL: the fixed-time plan of scenarios/<X>/<X>.tll.xml (one phase per approach,
    tl.green_s green and tl.yellow_s yellow each); SUMO drives every vehicle."""

    name = "tl"
    signalized = True
    controls_cavs = False

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        return {}


class Unsignalized(BaseController):
    """NoTL: the unsignalized junction of `scenario.junction_type` (default `priority`, W-E
    major); SUMO drives every vehicle by its own right-of-way rules."""

    name = "notl"
    controls_cavs = False

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        return {}


class UnsignalizedAllWayStop(Unsignalized):
    """NoTL on SUMO's `allway_stop` junction: every approach stops, then first come first
    served. The paper does not say which junction its NoTL used; the tables report both."""

    name = "notl_allway"
    junction_type = "allway_stop"


class ResolverOnly(BaseController):
    """Every agent always chooses Go: the conflict resolver alone orders the box. The control
    that shows what learning adds over the execution rule it runs on (SPEC section 8)."""

    name = "resolver"

    def act(self, env: IntersectionEnv) -> dict[str, int]:
        return dict.fromkeys(env.agents, GO)


class ResolverBestOrder(ResolverOnly):
    """The resolver alone under the passing order chosen for its cell on training scenario seeds
    (stage `select_order`; its params' `resolver.order`, set by `pipeline.evaluate --order`)."""

    name = "resolver_best"


RULES: dict[str, type[BaseController]] = {
    c.name: c for c in (FixedTimeSignal, Unsignalized, UnsignalizedAllWayStop, ResolverOnly, ResolverBestOrder)
}
