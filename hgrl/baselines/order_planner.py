"""Planner (order): a lookahead controller over the passing order of platoons, a clairvoyant
reference row rather than a controller one could deploy (schedule-driven intersection control:
Xie, Smith and Barlow's platoon schedules; a rollout algorithm in Bertsekas' sense).

At a decision step where the platoons in view (`hgrl.env.order_plan.platoons`: every vehicle of
an agent movement's inbound lane) include two of conflicting movements, it searches their passing
orders by branch and bound over a crossing-time model (`best_orders`), and simulates, each
`order_planner.horizon_s` ahead in the lookahead (`PlannerEnv.lookahead_plans`, the route file's
future arrivals included): no plan at all (the resolver under the cell's own order rule, the base
policy), with `order_planner.rules` the resolver under each other order rule, the choice it is
executing, and the `order_planner.top_k` best orders of the model. It executes the one with the
least total time in the network or waiting for insertion (ties: no plan, then the earlier
candidate) until it re-plans: when the plan has passed or a platoon in view is not in it, at most
every `order_planner.replan_s` and at least every `order_planner.replan_max_s`. With the rules
among its candidates it is a rollout over several base policies (Chang, Givan and Chong's parallel
rollout): in its own lookahead never worse than the best of them.

A plan is executed through the resolver (`hgrl.env.order_plan.plan_actions`): the agents of a
platoon not yet due Stop, the due ones ask Go and are admitted earlier platoons first; so the
resolver's invariant, the hold bound and the watchdog stay, and every safety column.
"""

from __future__ import annotations

import math
from pathlib import Path

from hgrl.config import RESOLVER_ORDERS, Config, ConfigError
from hgrl.env import order_plan, planning
from hgrl.env.lookahead import PlannerEnv, branch_score
from hgrl.env.order_plan import NO_PLAN, Choice, CrossingModel
from hgrl.episode import BaseController


def crossing_model(cfg: Config) -> CrossingModel:
    o = cfg.order_planner
    return CrossingModel(cfg.vehicles.accel_mps2, o.headway_s, o.clearance_s, o.platoon_gap_s)


class OrderPlanner(BaseController):
    """The order planner (module docstring)."""

    name = "order_planner"
    env_class = PlannerEnv

    def __init__(self, cfg: Config, intersection: str, scenario_dir: str | Path):
        if cfg.faults.observation_faults or cfg.faults.hdv_variability:
            raise ConfigError("faults: the order planner runs on the true state only; turn every fault off")
        episode_s = cfg.episode.horizon_s + cfg.episode.drain_max_s
        if cfg.order_planner.horizon_s > episode_s:
            raise ConfigError(
                f"order_planner.horizon_s: must not exceed the episode (episode.horizon_s + episode.drain_max_s = "
                f"{episode_s:g} s), got {cfg.order_planner.horizon_s:g}"
            )
        self.model = crossing_model(cfg)
        self._episode: object | None = None  # the EpisodeState of the episode being planned
        self._planned_s = -math.inf
        self._seen: set[str] = set()  # the vehicles of the platoons in view at the last plan

    def act(self, env: PlannerEnv) -> dict[str, int]:
        if self._episode is not env.state:  # a new episode (reset makes a new state)
            self._episode, self._planned_s, self._seen = env.state, -math.inf, set()
        if self._replan_due(env):
            env.state.order_rule, env.state.order_plan = self.plan(env)
            self._planned_s = env.snapshot.time_s
            self._seen = {v for p in self._platoons(env) for v in p.vehicles}
        return env.plan_actions()

    def candidates(self, env: PlannerEnv) -> list[Choice]:
        """The choices compared at this step: no plan (the resolver under the cell's order rule)
        first; with `order_planner.rules` each other order rule; the choice being executed while
        its plan has platoons to pass; then the crossing-time model's best orders, each a
        different precedence of conflicting platoons. One candidate: nothing to order."""
        o = env.cfg.order_planner
        found = self._platoons(env)
        if not _any_conflict(found, env.conflicts):
            return [NO_PLAN]
        out: list[Choice] = [NO_PLAN]
        if o.rules:
            out += [(r, ()) for r in RESOLVER_ORDERS if r != env.cfg.resolver.order]
        s = env.state
        current = (s.order_rule, s.order_plan)
        if current[0] is not None and not current[1]:
            current = NO_PLAN  # a rule alone: among the rules already
        plans = [
            (None, order_plan.as_plan(order))
            for _, order in order_plan.best_orders(found, env.conflicts, self.model, o.top_k)
        ]
        if current[1] and order_plan.plan_pending(current[1], env.snapshot):
            plans.insert(0, current)
        seen: set[tuple] = set()
        for rule, plan in plans:
            key = (rule, order_plan.precedence(plan, env.conflicts))
            if key not in seen:
                seen.add(key)
                out.append((rule, plan))
        return out

    def plan(self, env: PlannerEnv) -> Choice:
        """The choice to execute from this step (module docstring)."""
        choices = self.candidates(env)
        if len(choices) == 1:
            return choices[0]
        branches = env.lookahead_plans(choices, env.cfg.order_planner.horizon_s)
        k = planning.best([branch_score(b) for b in branches])
        env.record_choice(k)
        return choices[k]

    def _platoons(self, env: PlannerEnv) -> list[order_plan.PlannedPlatoon]:
        o = env.cfg.order_planner
        movements = sorted(env.agent_movements)
        return order_plan.platoons(env.snapshot, env.movement_lane, movements, self.model, o.max_platoons)

    def _replan_due(self, env: PlannerEnv) -> bool:
        """At most every replan_s, at least every replan_max_s; between, when the plan has passed
        or a platoon is in view none of whose vehicles was in view at the last plan."""
        o = env.cfg.order_planner
        since = env.snapshot.time_s - self._planned_s
        if since < o.replan_s:
            return False
        plan = env.state.order_plan
        if since >= o.replan_max_s or (plan and not order_plan.plan_pending(plan, env.snapshot)):
            return True
        return any(not self._seen.intersection(p.vehicles) for p in self._platoons(env))


def _any_conflict(found: list[order_plan.PlannedPlatoon], conflicts) -> bool:
    movements = {p.movement for p in found}
    return any(conflicts[m] & movements for m in movements)
