"""Planner: a lookahead controller over the conflict resolver (the rollout algorithm), a
clairvoyant reference row rather than a controller one could deploy.

At a decision step where the resolver would admit CAVs while a conflicting movement has CAVs
at its line, it simulates each candidate joint action (the resolver's own, and each granted
movement held back in turn; `hgrl.env.planning.candidates`) `planner.horizon_s` ahead from the
current SUMO state, with the resolver alone as the policy after the first step
(`hgrl.env.lookahead`), and executes the one with the least total time in the network or waiting
for insertion (ties: the resolver's). Its lookahead knows the future arrivals of the route file.
The resolver still executes every action, so the watchdog and every safety column stay.
"""

from __future__ import annotations

from pathlib import Path

from hgrl import scenario
from hgrl.config import Config, ConfigError
from hgrl.env import planning
from hgrl.env.lookahead import PlannerEnv, branch_score
from hgrl.episode import BaseController


def holdable_movements(cfg: Config, intersection: str, scenario_dir: str | Path) -> frozenset[str] | None:
    """The movements `planner.movements` lets the planner hold back at `intersection` (None: any
    agent movement), checked against the intersection's network."""
    wanted = cfg.planner.movements
    if cfg.faults.observation_faults or cfg.faults.hdv_variability:
        raise ConfigError("faults: the planner runs on the true state only; turn every fault off")
    if wanted is None:
        return None
    if intersection not in wanted:
        raise ConfigError(
            f"planner.movements: no movements for intersection {intersection} (given for {', '.join(sorted(wanted))})"
        )
    net = scenario.build_network(cfg, intersection, False, Path(scenario_dir))
    moves = {m.name: m for m in scenario.movements(net)}
    for m in wanted[intersection]:
        if m not in moves:
            raise ConfigError(
                f"planner.movements.{intersection}: {m!r} is not a movement of intersection {intersection} "
                f"(its movements: {', '.join(moves)})"
            )
        if moves[m].turn == "R" and not cfg.env.right_turn_agents:
            raise ConfigError(f"planner.movements.{intersection}: {m!r} is a right turn, never an agent")
    return frozenset(wanted[intersection])


class Planner(BaseController):
    """The lookahead planner over the resolver (module docstring)."""

    name = "planner"
    env_class = PlannerEnv

    def __init__(self, cfg: Config, intersection: str, scenario_dir: str | Path):
        self.holdable = holdable_movements(cfg, intersection, scenario_dir)

    def act(self, env: PlannerEnv) -> dict[str, int]:
        candidates, k = choose(env, self.holdable)
        if len(candidates) > 1:
            env.record_choice(k)
        return candidates[k]


def choose(env: PlannerEnv, holdable: frozenset[str] | None) -> tuple[list[dict[str, int]], int]:
    """The planner's candidates at the current step and the index of the one it executes: with
    one candidate (nothing to branch on) the resolver's action, without a lookahead; else the
    best-scored in the lookahead (`planning.best`). What `Planner.act` executes, and what
    `hgrl_planner`'s imitation labels (`hgrl.learn.dagger`)."""
    candidates = env.candidates(holdable)
    if len(candidates) == 1:
        return candidates, 0
    return candidates, planning.best([branch_score(b) for b in env.lookahead(candidates)])
