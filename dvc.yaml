# The reproduction (SPEC section 8): scenarios -> one training per run -> evaluation of every
# controller on every cell it is reported on -> tables, metrics and plots.
#   uv run dvc repro                       the default scale (see README for the wall time)
#   uv run dvc exp run -S scale=smoke      the whole graph with tiny budgets
# The robustness study (beyond the paper) is its own stage group, on the models trained here:
#   uv run dvc repro pipeline/robustness-study/dvc.yaml
# Command lines carry only paths, ids and seeds; every parameter lives in params.yaml and each
# stage lists the keys it reads and the code it runs (the lists are spelled out per stage),
# except `runtime`: where the episodes run (this machine or a Ray cluster) changes nothing they
# compute, so switching backends re-runs nothing (`dvc repro --force` regenerates on a cluster).
stages:
  scenarios:
    cmd: python -m pipeline.scenarios --out data/scenarios
    deps:
      - scenarios
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/scenarios.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/config.py
      - hgrl/methods.py
      - hgrl/scenario.py
      - hgrl/study.py
    params:
      - scale
      - smoke
      - scenario
      - vehicles
      - tl
      - episode.horizon_s
      - eval.seeds
      - ablation
      - hdv
    outs:
      - data/scenarios:  # in git (about 5 MB): a fresh clone evaluates without regenerating them
          cache: false

  train_hgrl:
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${scenario.penetrations}
    cmd: python -m pipeline.train --method hgrl --intersection ${item.intersection} --penetration ${item.penetration} --out data/policies/${item.intersection}-p${item.penetration}-hgrl --logs data/logs/${item.intersection}-p${item.penetration}-hgrl --state data/runs/train/${item.intersection}-p${item.penetration}-hgrl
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
      - quick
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
    outs:
      - data/policies/${item.intersection}-p${item.penetration}-hgrl:
          cache: false
      - data/logs/${item.intersection}-p${item.penetration}-hgrl:
          cache: false

  train_wang:
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${scenario.penetrations}
    cmd: python -m pipeline.train --method wang --intersection ${item.intersection} --penetration ${item.penetration} --out data/policies/${item.intersection}-p${item.penetration}-wang --logs data/logs/${item.intersection}-p${item.penetration}-wang --state data/runs/train/${item.intersection}-p${item.penetration}-wang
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
      - quick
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
      - ppo.workers
      - ppo.episodes_per_update
      - ppo.horizon_s
      - ppo.drain_s
      - ppo.torch_threads
      - wang
    outs:
      - data/policies/${item.intersection}-p${item.penetration}-wang:
          cache: false
      - data/logs/${item.intersection}-p${item.penetration}-wang:
          cache: false

  train_yan:
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.train --method yan --intersection ${item.intersection} --penetration 1.0 --out data/policies/${item.intersection}-p1.0-yan --logs data/logs/${item.intersection}-p1.0-yan --state data/runs/train/${item.intersection}-p1.0-yan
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
      - quick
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
      - ppo.workers
      - ppo.episodes_per_update
      - ppo.horizon_s
      - ppo.drain_s
      - ppo.torch_threads
      - yan
    outs:
      - data/policies/${item.intersection}-p1.0-yan:
          cache: false
      - data/logs/${item.intersection}-p1.0-yan:
          cache: false

  train_ablation:
    matrix:
      method: ${ablation.methods}
    cmd: python -m pipeline.train --method ${item.method} --intersection ${ablation.intersection} --penetration ${ablation.penetration} --out data/policies/${ablation.intersection}-p${ablation.penetration}-${item.method} --logs data/logs/${ablation.intersection}-p${ablation.penetration}-${item.method} --state data/runs/train/${ablation.intersection}-p${ablation.penetration}-${item.method}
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
      - quick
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
    outs:
      - data/policies/${ablation.intersection}-p${ablation.penetration}-${item.method}:
          cache: false
      - data/logs/${ablation.intersection}-p${ablation.penetration}-${item.method}:
          cache: false

  evaluate_hgrl:
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${scenario.penetrations}
    cmd: python -m pipeline.evaluate --controller hgrl --intersection ${item.intersection} --penetration ${item.penetration} --checkpoint data/policies/${item.intersection}-p${item.penetration}-hgrl --out data/eval/${item.intersection}-p${item.penetration}-hgrl.csv --metrics data/metrics/${item.intersection}-p${item.penetration}-hgrl.json
    deps:
      - data/scenarios
      - data/policies/${item.intersection}-p${item.penetration}-hgrl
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
      - data/eval/${item.intersection}-p${item.penetration}-hgrl.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p${item.penetration}-hgrl.json:
          cache: false

  evaluate_wang:
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${scenario.penetrations}
    cmd: python -m pipeline.evaluate --controller wang --intersection ${item.intersection} --penetration ${item.penetration} --checkpoint data/policies/${item.intersection}-p${item.penetration}-wang --out data/eval/${item.intersection}-p${item.penetration}-wang.csv --metrics data/metrics/${item.intersection}-p${item.penetration}-wang.json
    deps:
      - data/scenarios
      - data/policies/${item.intersection}-p${item.penetration}-wang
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
      - data/eval/${item.intersection}-p${item.penetration}-wang.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p${item.penetration}-wang.json:
          cache: false

  evaluate_yan:
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.evaluate --controller yan --intersection ${item.intersection} --penetration 1.0 --checkpoint data/policies/${item.intersection}-p1.0-yan --out data/eval/${item.intersection}-p1.0-yan.csv --metrics data/metrics/${item.intersection}-p1.0-yan.json
    deps:
      - data/scenarios
      - data/policies/${item.intersection}-p1.0-yan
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
      - data/eval/${item.intersection}-p1.0-yan.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p1.0-yan.json:
          cache: false

  evaluate_ablation:
    matrix:
      method: ${ablation.methods}
    cmd: python -m pipeline.evaluate --controller ${item.method} --intersection ${ablation.intersection} --penetration ${ablation.penetration} --checkpoint data/policies/${ablation.intersection}-p${ablation.penetration}-${item.method} --out data/eval/${ablation.intersection}-p${ablation.penetration}-${item.method}.csv --metrics data/metrics/${ablation.intersection}-p${ablation.penetration}-${item.method}.json
    deps:
      - data/scenarios
      - data/policies/${ablation.intersection}-p${ablation.penetration}-${item.method}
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
      - data/eval/${ablation.intersection}-p${ablation.penetration}-${item.method}.csv:
          cache: false
    metrics:
      - data/metrics/${ablation.intersection}-p${ablation.penetration}-${item.method}.json:
          cache: false

  evaluate_baseline:
    matrix:
      intersection: ${scenario.intersections}
      controller: [tl, notl, notl_allway]
    cmd: python -m pipeline.evaluate --controller ${item.controller} --intersection ${item.intersection} --penetration 1.0 --out data/eval/${item.intersection}-p1.0-${item.controller}.csv --metrics data/metrics/${item.intersection}-p1.0-${item.controller}.json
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
      - tl
      - safety
    outs:
      - data/eval/${item.intersection}-p1.0-${item.controller}.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p1.0-${item.controller}.json:
          cache: false

  evaluate_resolver:  # the resolver alone (every CAV always Go): the control of every learned row
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${scenario.penetrations}
    cmd: python -m pipeline.evaluate --controller resolver --intersection ${item.intersection} --penetration ${item.penetration} --out data/eval/${item.intersection}-p${item.penetration}-resolver.csv --metrics data/metrics/${item.intersection}-p${item.penetration}-resolver.json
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
      - tl
      - safety
    outs:
      - data/eval/${item.intersection}-p${item.penetration}-resolver.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p${item.penetration}-resolver.json:
          cache: false

  select_order:  # beyond the paper: the passing order of Resolver (best order), chosen on training scenario seeds
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${best_order.penetrations}
    cmd: python -m pipeline.select_order --intersection ${item.intersection} --penetration ${item.penetration} --out data/orders/${item.intersection}-p${item.penetration}.json --scenario-dir data/runs/select/${item.intersection}-p${item.penetration}
    deps:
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
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/order_plan.py
      - hgrl/env/ordering.py
      - hgrl/env/planning.py
      - hgrl/env/reader.py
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
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/select_order.py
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
      - train.seeds
      - best_order
      - ablation
      - tl
      - safety
    outs:
      - data/orders/${item.intersection}-p${item.penetration}.json:
          cache: false

  evaluate_resolver_best:  # beyond the paper: the resolver alone under the order select_order chose for the cell
    matrix:
      intersection: ${scenario.intersections}
      penetration: ${best_order.penetrations}
    cmd: python -m pipeline.evaluate --controller resolver_best --intersection ${item.intersection} --penetration ${item.penetration} --order data/orders/${item.intersection}-p${item.penetration}.json --out data/eval/${item.intersection}-p${item.penetration}-resolver_best.csv --metrics data/metrics/${item.intersection}-p${item.penetration}-resolver_best.json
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
      - tl
      - safety
    outs:
      - data/eval/${item.intersection}-p${item.penetration}-resolver_best.csv:
          cache: false
    metrics:
      - data/metrics/${item.intersection}-p${item.penetration}-resolver_best.json:
          cache: false

  tables:
    cmd: python -m pipeline.tables --eval data/eval --logs data/logs --paper data/paper --out data/results
    deps:
      - data/eval
      - data/logs
      - data/paper  # the paper's published figures (input, in git), for the scorecard
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/tables.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/config.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/scorecard.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    params:
      - scale
      - scenario.intersections
      - scenario.demand_vph
      - scenario.penetrations
      - eval.seeds
      - train.seeds
      - ablation
      - safety
    outs:
      - data/results/tables:
          cache: false
      - data/results/figures:
          cache: false
      - data/results/plots:
          cache: false
      - data/results/scorecard.md:  # the paper's claims, one verdict each
          cache: false
      - data/results/scorecard.csv:
          cache: false
    metrics:
      - data/results/metrics.json:
          cache: false
  curves:  # every training run's curves, logged with DVCLive from the training logs
    cmd: python -m pipeline.curves --logs data/logs --out data/results/curves
    deps:
      - data/logs
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/curves.py
      - hgrl/__init__.py
      - hgrl/config.py
      - hgrl/methods.py
      - hgrl/metrics.py
      - hgrl/stats.py
      - hgrl/study.py
      - hgrl/tables.py
    metrics:
      - data/results/curves/metrics.json:
          cache: false
    plots:
      - data/results/curves/plots/metrics:
          cache: false
          x: step
  record:
    cmd: python -m pipeline.record --policies data/policies --eval data/eval --out data/recordings
    deps:
      - data/scenarios
      - data/eval/${record.intersection}-p${record.penetration}-${record.controller}.csv
      - data/policies/${record.intersection}-p${record.penetration}-${record.controller}
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/record.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/order_planner.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/cli/__init__.py
      - hgrl/cli/common.py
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
      - hgrl/recording/__init__.py
      - hgrl/recording/recorder.py
      - hgrl/recording/rerun_log.py
      - hgrl/recording/steps.py
      - hgrl/recording/trace_writer.py
      - hgrl/recording/writer.py
      - hgrl/scenario.py
      - hgrl/sim.py
      - hgrl/study.py
      - hgrl/schemas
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
      - eval.greedy
      - record
      - safety
    outs:
      # The traces (.mcap) only: .dvcignore leaves the recordings (.rrd) out, their bytes differ
      # from run to run. In git, not in DVC's cache (cache: false): a trace's bytes hold the
      # network's probabilities to their last bit, which depend on the CPU's kernels, so a clone
      # must not rebuild it; `python -m pipeline.record --rrd-only` writes the recordings beside
      # the committed traces. persist: DVC does not delete the folder before the stage (the stage
      # clears it itself).
      - data/recordings:
          persist: true
          cache: false

plots:
  # one long-format file per figure; the templates draw one panel per demand, every model a colour
  - data/results/plots/I_travel_time_s.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: travel_time_s
      x_label: CAV penetration rate
      y_label: travel time [s]
      title: Intersection I, travel time vs CAV penetration (IQM, 95 % bootstrap interval)
  - data/results/plots/I_waiting_time_s.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: waiting_time_s
      x_label: CAV penetration rate
      y_label: waiting time [s]
      title: Intersection I, waiting time vs CAV penetration (IQM, 95 % bootstrap interval)
  - data/results/plots/I_fuel_ml.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: fuel_ml
      x_label: CAV penetration rate
      y_label: fuel [mL]
      title: Intersection I, fuel vs CAV penetration (IQM, 95 % bootstrap interval)
  - data/results/plots/II_travel_time_s.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: travel_time_s
      x_label: CAV penetration rate
      y_label: travel time [s]
      title: Intersection II, travel time vs CAV penetration (IQM, 95 % bootstrap interval)
  - data/results/plots/II_waiting_time_s.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: waiting_time_s
      x_label: CAV penetration rate
      y_label: waiting time [s]
      title: Intersection II, waiting time vs CAV penetration (IQM, 95 % bootstrap interval)
  - data/results/plots/II_fuel_ml.csv:
      template: pipeline/plots/penetration.json
      x: penetration
      y: fuel_ml
      x_label: CAV penetration rate
      y_label: fuel [mL]
      title: Intersection II, fuel vs CAV penetration (IQM, 95 % bootstrap interval)
  - training_reward:
      template: pipeline/plots/training.json
      x: iteration
      y:
        data/results/plots/training.csv: reward
      x_label: update
      y_label: mean agent reward
      title: Training of every model, mean agent reward
  - training_entropy:
      template: pipeline/plots/training.json
      x: iteration
      y:
        data/results/plots/training.csv: entropy
      x_label: update
      y_label: policy entropy
      title: Training of every model, policy entropy
  - training_travel_time_s:
      template: pipeline/plots/training.json
      x: iteration
      y:
        data/results/plots/training.csv: travel_time_s
      x_label: update
      y_label: training travel time [s]
      title: Training of every model, training travel time [s]
