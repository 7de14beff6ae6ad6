"""Which episodes the study evaluates: every (controller, intersection, demand, penetration, seed)
cell of Tables 3, 4 and 6 (SPEC section 8), from params.yaml alone."""

from __future__ import annotations

import json
import re
from dataclasses import dataclass
from pathlib import Path

from hgrl import config
from hgrl.config import RESOLVER_ORDERS, Config, ConfigError


@dataclass(frozen=True)
class Cell:
    """One evaluation episode: a controller on (intersection, demand, penetration, seed)."""

    intersection: str
    demand_vph: float
    penetration: float
    seed: int


RUN_NAME = re.compile(r"[A-Za-z]+-p[0-9.]+-[a-z_]+-s[0-9]+")  # what run_name gives


def cell_name(intersection: str, penetration: float, method: str) -> str:
    """The name of one method's cell: its folder of policy files under data/policies (one
    s<seed>.pt each) and data/logs (one s<seed>.csv each), its rows under data/eval."""
    return f"{intersection}-p{penetration}-{method}"


def run_name(intersection: str, penetration: float, method: str, train_seed: int) -> str:
    """The name of one trained model: <cell>-s<seed> (cell_name; its folder <cell>/s<seed>)."""
    return f"{cell_name(intersection, penetration, method)}-s{train_seed}"


def study_cells(cfg: Config, controller: str, intersection: str, penetration: float) -> list[Cell]:
    """The episodes the reproduction evaluates for one controller (SPEC section 8): a main model
    (HGRL, Wang) on every demand of its intersection at its rate, a baseline (TL, NoTL, Yan) on
    every demand at penetration 1.0, an ablation variant at the ablation cell only."""
    config.check_intersection(intersection, "--intersection")
    config.check_penetration(penetration, "--penetration")
    if controller in cfg.ablation.methods:
        a = cfg.ablation
        if (intersection, penetration) != (a.intersection, a.penetration):
            raise ConfigError(
                f"--intersection/--penetration: the ablation variant {controller!r} is evaluated at "
                f"{a.intersection}, p {a.penetration:g} (ablation.*), not {intersection}, p {penetration:g}"
            )
        demands: tuple[float, ...] = (a.demand_vph,)
    else:
        if intersection not in cfg.scenario.demand_vph:
            raise ConfigError(f"scenario.demand_vph: no demand levels for intersection {intersection!r}")
        demands = cfg.scenario.demand_vph[intersection]
    return [Cell(intersection, d, penetration, s) for d in demands for s in cfg.eval.seeds]


def all_study_cells(cfg: Config) -> list[Cell]:
    """Every (intersection, demand, penetration, seed) that some evaluation of the study runs."""
    cells = []
    for x in cfg.scenario.intersections:
        for p in sorted(set(cfg.scenario.penetrations) | {1.0}):
            cells += study_cells(cfg, "hgrl", x, p)
    a = cfg.ablation
    if a.methods:
        cells += study_cells(cfg, a.methods[0], a.intersection, a.penetration)
    for p in cfg.hdv.penetrations:  # the hgrl_hdv cells (at the study's rates by default)
        cells += study_cells(cfg, "hgrl_hdv", cfg.hdv.intersection, p)
    return sorted(set(cells), key=lambda c: (c.intersection, c.demand_vph, c.penetration, c.seed))


def read_order(path: Path) -> str:
    """The passing order a `select_order` file chose for its cell (pipeline/select_order.py), checked."""
    try:
        order = json.loads(Path(path).read_text())["order"]
    except (OSError, ValueError, KeyError, TypeError) as err:
        raise ConfigError(f"--order: {path} is not a select_order file ({err})") from None
    if order not in RESOLVER_ORDERS:
        raise ConfigError(f"--order: {path} names the order {order!r}, not one of {', '.join(RESOLVER_ORDERS)}")
    return order
