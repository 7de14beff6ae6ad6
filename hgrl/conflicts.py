"""Movement conflict relation: the paper's table, and the one derived from the network's junction foes."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import sumolib

from hgrl.config import ConfigError
from hgrl.scenario import JUNCTION_ID, movements

# Paper Table 1 (Intersection I), as printed. `X-L` is the left turn of the vehicles arriving
# from X, `X-S` their through movement. Right turns are non-conflicting in the paper.
PAPER_TABLE: dict[str, tuple[str, ...]] = {
    "N-L": ("E-S", "E-L", "S-S", "W-L"),
    "N-S": ("E-S", "W-L", "S-L", "W-S"),
    "E-L": ("E-S", "N-L", "S-S", "W-S"),
    "E-S": ("W-L", "N-S", "N-L", "S-S"),
    "S-L": ("N-S", "E-L", "W-S", "W-L"),
    "S-S": ("N-L", "E-S", "E-L", "W-S"),
    "W-L": ("S-L", "N-S", "E-S", "N-L"),
    "W-S": ("N-S", "E-L", "S-L", "S-S"),
}

Relation = frozenset[frozenset[str]]  # unordered pairs of movement names


def symmetric(table: dict[str, tuple[str, ...]]) -> Relation:
    """i conflicts with j if either row lists the other (the printed table is not symmetric)."""
    return frozenset(frozenset((a, b)) for a, row in table.items() for b in row if a != b)


def paper_relation() -> Relation:
    return symmetric(PAPER_TABLE)


def derived_relation(net_file: str | Path) -> Relation:
    """Movements i, j conflict if SUMO's junction logic marks their links as foes (paths that
    cross or merge), read from the `<request foes=...>` rows of the network via sumolib."""
    return _derived(str(net_file))


@cache
def _derived(net_file: str) -> Relation:
    node = sumolib.net.readNet(net_file, withFoes=True).getNode(JUNCTION_ID)
    moves = movements(net_file)
    return frozenset(
        frozenset((a.name, b.name))
        for a in moves
        for b in moves
        if a.link_index < b.link_index and node.areFoes(a.link_index, b.link_index)
    )


def relation(source: str, net_file: str | Path) -> Relation:
    if source == "paper":
        return paper_relation()
    if source == "derived":
        return derived_relation(net_file)
    raise ConfigError(f"env.conflict_source: unknown source {source!r} (paper, derived)")


def conflict_map(rel: Relation, names: list[str] | tuple[str, ...]) -> dict[str, frozenset[str]]:
    """movement -> the movements of `names` it conflicts with (every name gets an entry).
    Pairs naming a movement the network does not have are dropped: the paper's table is for
    the four-leg junction, and on the T only its pairs among the T's movements apply."""
    out: dict[str, set[str]] = {n: set() for n in names}
    for pair in rel:
        a, b = tuple(pair)
        if a in out and b in out:
            out[a].add(b)
            out[b].add(a)
    return {k: frozenset(v) for k, v in out.items()}


def differences(a: Relation, b: Relation) -> tuple[set[frozenset[str]], set[frozenset[str]]]:
    """(pairs only in a, pairs only in b)."""
    return set(a - b), set(b - a)


def pair_name(p: frozenset[str]) -> str:
    return " x ".join(sorted(p))


def format_relation(rel: Relation, names: list[str]) -> str:
    cmap = conflict_map(rel, names)
    width = max(len(n) for n in names)
    return "\n".join(f"  {n:<{width}} | {', '.join(sorted(cmap[n])) or '-'}" for n in names)
