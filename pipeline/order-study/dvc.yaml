# Beyond the paper: the order study, a stage group of its own so that the default `dvc repro` keeps
# the paper's study and its time:
#   uv run dvc repro pipeline/order-study/dvc.yaml
# The hold planner and the order planner (clairvoyant references: docs/planner.md), HGRL (order)
# and HGRL (planner-taught), tabled beside the default graph's resolver, Resolver (best order), HGRL
# and Wang rows of their cells (from data/eval and data/logs), paired by evaluation seed, with the
# scorecard lines on the planners and the learned orders (pipeline/beyond.py). The order planner
# runs under the order the default graph's select_order chose (data/orders). Every stage runs from
# the repository root (wdir), so paths and params.yaml are the root's.
vars:
  - ../../params.yaml
stages:
  evaluate_planner:  # beyond the paper: the lookahead planner over the resolver, a clairvoyant reference row
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${planner.penetrations}
    cmd: python -m pipeline.evaluate --controller planner --intersection ${item.intersection} --penetration ${item.penetration} --out data/order-study/eval/${item.intersection}-p${item.penetration}-planner.csv --metrics data/order-study/metrics/${item.intersection}-p${item.penetration}-planner.json
    deps:
      - data/scenarios
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/evaluate.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/order_planner.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    params:
      - scale
      - smoke
      - sumo
      - scenario
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode
      - eval
      - ablation
      - safety
      - planner.horizon_s
      - planner.candidates
      - planner.waiting_m
      - planner.movements
    outs:
      - data/order-study/eval/${item.intersection}-p${item.penetration}-planner.csv:
          cache: false
    metrics:
      - data/order-study/metrics/${item.intersection}-p${item.penetration}-planner.json:
          cache: false
  evaluate_order_planner:  # beyond the paper: the order planner over the cell's best order rule, a clairvoyant reference row
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${order_planner.penetrations}
    cmd: python -m pipeline.evaluate --controller order_planner --intersection ${item.intersection} --penetration ${item.penetration} --order data/orders/${item.intersection}-p${item.penetration}.json --out data/order-study/eval/${item.intersection}-p${item.penetration}-order_planner.csv --metrics data/order-study/metrics/${item.intersection}-p${item.penetration}-order_planner.json
    deps:
      - data/scenarios
      - data/orders/${item.intersection}-p${item.penetration}.json
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/evaluate.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/order_planner.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    params:
      - scale
      - smoke
      - sumo
      - scenario
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode
      - eval
      - ablation
      - safety
      - order_planner
    outs:
      - data/order-study/eval/${item.intersection}-p${item.penetration}-order_planner.csv:
          cache: false
    metrics:
      - data/order-study/metrics/${item.intersection}-p${item.penetration}-order_planner.json:
          cache: false
  train_hgrl_order:  # beyond the paper: HGRL's network choosing each agent's priority level in the resolver's order
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${hgrl_order.penetrations}
    cmd: python -m pipeline.train --method hgrl_order --intersection ${item.intersection} --penetration ${item.penetration} --out data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_order --logs data/order-study/logs/${item.intersection}-p${item.penetration}-hgrl_order --state data/runs/train/${item.intersection}-p${item.penetration}-hgrl_order
    deps:
      - scenarios
      - pipeline/__init__.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/plateau.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
    params:
      - scale
      - train
      - smoke
      - sumo
      - scenario.demand_vph
      - scenario.turning_ratios
      - scenario.junction_type
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode.warmup_s
      - episode.drain_max_s
      - model
      - ppo
      - team
      - hgrl_order
    outs:
      - data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_order:
          cache: false
      - data/order-study/logs/${item.intersection}-p${item.penetration}-hgrl_order:
          cache: false
  evaluate_hgrl_order:  # beyond the paper: HGRL (order), at its cells
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${hgrl_order.penetrations}
    cmd: python -m pipeline.evaluate --controller hgrl_order --intersection ${item.intersection} --penetration ${item.penetration} --checkpoint data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_order --out data/order-study/eval/${item.intersection}-p${item.penetration}-hgrl_order.csv --metrics data/order-study/metrics/${item.intersection}-p${item.penetration}-hgrl_order.json
    deps:
      - data/scenarios
      - data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_order
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/evaluate.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/order_planner.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    params:
      - train.seeds
      - scale
      - smoke
      - sumo
      - scenario
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode
      - eval
      - ablation
      - safety
      - hgrl_order
    outs:
      - data/order-study/eval/${item.intersection}-p${item.penetration}-hgrl_order.csv:
          cache: false
    metrics:
      - data/order-study/metrics/${item.intersection}-p${item.penetration}-hgrl_order.json:
          cache: false
  train_hgrl_planner:  # beyond the paper: HGRL's network taught by the lookahead planner (DAgger), then PPO
    wdir: ../..
    matrix:
      intersection: ${hgrl_planner.intersections}
      penetration: ${hgrl_planner.penetrations}
    cmd: python -m pipeline.train --method hgrl_planner --intersection ${item.intersection} --penetration ${item.penetration} --out data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_planner --logs data/order-study/logs/${item.intersection}-p${item.penetration}-hgrl_planner --state data/runs/train/${item.intersection}-p${item.penetration}-hgrl_planner
    deps:
      - scenarios
      - pipeline/__init__.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/plateau.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
    params:
      - scale
      - train
      - smoke
      - sumo
      - scenario.demand_vph
      - scenario.turning_ratios
      - scenario.junction_type
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode.warmup_s
      - episode.drain_max_s
      - model
      - ppo
      - team
      - planner.horizon_s
      - planner.candidates
      - planner.waiting_m
      - planner.movements
      - hgrl_planner
    outs:
      - data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_planner:
          cache: false
      - data/order-study/logs/${item.intersection}-p${item.penetration}-hgrl_planner:
          cache: false
  evaluate_hgrl_planner:  # beyond the paper: HGRL taught by the planner, at its cells
    wdir: ../..
    matrix:
      intersection: ${hgrl_planner.intersections}
      penetration: ${hgrl_planner.penetrations}
    cmd: python -m pipeline.evaluate --controller hgrl_planner --intersection ${item.intersection} --penetration ${item.penetration} --checkpoint data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_planner --out data/order-study/eval/${item.intersection}-p${item.penetration}-hgrl_planner.csv --metrics data/order-study/metrics/${item.intersection}-p${item.penetration}-hgrl_planner.json
    deps:
      - data/scenarios
      - data/order-study/policies/${item.intersection}-p${item.penetration}-hgrl_planner
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/evaluate.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/order_planner.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/execution.py
      - hgrl/env/ordering.py
      - hgrl/env/reader.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dagger.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/order.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/split.py
      - hgrl/learn/yan_ppo.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/model.py
      - hgrl/ray_pool.py
      - hgrl/scenario.py
      - hgrl/sim.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    params:
      - train.seeds
      - scale
      - smoke
      - sumo
      - scenario
      - vehicles
      - env
      - resolver
      - faults
      - reward
      - graph
      - episode
      - eval
      - ablation
      - safety
    outs:
      - data/order-study/eval/${item.intersection}-p${item.penetration}-hgrl_planner.csv:
          cache: false
    metrics:
      - data/order-study/metrics/${item.intersection}-p${item.penetration}-hgrl_planner.json:
          cache: false

  order_table:  # the group's rows beside the default graph's, and its scorecard lines
    wdir: ../..
    cmd: python -m pipeline.beyond --title "The order study (the planners and the learned orders beside the rows they are judged against)" --rows data/order-study/eval --reference-rows data/eval --references resolver resolver_best hgrl wang --logs data/order-study/logs data/logs --scorecard --out data/results/order-study
    deps:
      - data/order-study/eval
      - data/eval
      - data/order-study/logs
      - data/logs
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/config.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/scorecard.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
      - pipeline/__init__.py
      - pipeline/beyond.py
      - pipeline/common.py
      - pipeline/tables.py
    params:
      - scale
      - train.seeds
      - eval.seeds
    outs:
      - data/results/order-study:
          cache: false
