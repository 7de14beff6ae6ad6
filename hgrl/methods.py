"""Every controller the project knows, by name, without importing torch or libsumo.

One list, looked up everywhere: the rule-based controllers, the HGRL family (HGRL and its
ablation variants, paper Table 5) and the learned baselines, with their table labels. What a
learned method *is* (network, learner, collector, controller, observation size) lives in
`hgrl.learn.registry`, keyed by these names.
"""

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


# HGRL and its ablation variants: one actor-critic over the interaction graph, trained by PPO.
VARIANTS: dict[str, Variant] = {
    "drl": Variant("none", "mlp", False),
    "gnn": Variant("homogeneous", "gcn", False),
    "grl": Variant("heterogeneous", "gcn", False),
    "grl_a": Variant("heterogeneous", "gat", False),
    "grl_sat": Variant("heterogeneous", "gcn", True),
    "hgrl": Variant("heterogeneous", "gat", True),
}
# Beyond the paper (SPEC section 9): HGRL's network trained with the cooperative reward term, with
# the HDVs near the junction as a second node type of its graph, taught by the lookahead
# planner (imitation with DAgger, then PPO), and choosing each agent's priority level in the
# resolver's passing order in place of Stop/Go (HGRL (order)).
EXTENSIONS = ("hgrl_team", "hgrl_hdv", "hgrl_planner", "hgrl_order")
# Learned baselines (SPEC section 7), trained by the same command with their own learners; and,
# beyond the paper, Yan's formulation trained by PPO with a critic (`yan_ppo`).
LEARNED_BASELINES = ("wang", "yan", "yan_ppo")
LEARNED = (*VARIANTS, *EXTENSIONS, *LEARNED_BASELINES)
# Controllers without a model: fixed-time signal, SUMO's unsignalized junction (priority, and
# all-way stop), and the conflict resolver alone (every agent always Go), under the paper's passing
# order or (beyond the paper) the order chosen on training seeds (`resolver_best`).
RULE_BASED = ("tl", "notl", "notl_allway", "resolver", "resolver_best")
# Beyond the paper: references built from the scenario itself, not controllers one could deploy
# (their lookaheads know the route file's future arrivals): the planner that holds a movement the
# resolver grants, and the order planner that chooses the passing order of the platoons in view.
CLAIRVOYANT = ("planner", "order_planner")
CONTROLLERS = (*RULE_BASED, *CLAIRVOYANT, *LEARNED)
# Methods that control every vehicle and so only run at full CAV penetration.
FULL_PENETRATION_ONLY = frozenset({"yan", "yan_ppo"})

LABELS = {
    "tl": "TL",
    "notl": "NoTL (priority)",
    "notl_allway": "NoTL (all-way stop)",
    "resolver": "Resolver",
    "resolver_best": "Resolver (best order)",
    "planner": "Planner",
    "order_planner": "Planner (order)",
    "yan": "Yan",
    "yan_ppo": "Yan (PPO)",
    "wang": "Wang",
    "hgrl": "HGRL",
    "hgrl_team": "HGRL + team reward",
    "hgrl_hdv": "HGRL + HDV nodes",
    "hgrl_planner": "HGRL (planner-taught)",
    "hgrl_order": "HGRL (order)",
    "drl": "DRL",
    "gnn": "GNN",
    "grl": "GRL",
    "grl_a": "GRL_A",
    "grl_sat": "GRL_SAT",
}
