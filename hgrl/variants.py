"""The learned methods: HGRL and its ablation variants (paper Table 5), without importing torch."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Variant:
    """One row of the ablation table (paper Table 5)."""

    graph: str  # "none" | "homogeneous" | "heterogeneous"
    encoder: str  # "mlp" | "gcn" | "gat"
    sparse_attention: bool

    @property
    def heterogeneous(self) -> bool:
        return self.graph == "heterogeneous"


METHODS: dict[str, Variant] = {
    "drl": Variant("none", "mlp", False),
    "gnn": Variant("homogeneous", "gcn", False),
    "grl": Variant("heterogeneous", "gcn", False),
    "grl_a": Variant("heterogeneous", "gat", False),
    "grl_sat": Variant("heterogeneous", "gcn", True),
    "hgrl": Variant("heterogeneous", "gat", True),
}

# Learned baselines trained by the same command (SPEC section 7).
BASELINE_METHODS = ("wang", "yan")
LEARNED = tuple(METHODS) + BASELINE_METHODS
