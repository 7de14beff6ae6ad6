# Beyond the paper: the robustness study (README "The robustness study"), a stage group of its
# own so that the default `dvc repro` stays the paper's study within its budget:
#   uv run dvc repro pipeline/robustness-study/dvc.yaml
# It evaluates the models trained without faults (the root dvc.yaml's data/policies) under one
# fault at a time, and trains HGRL under one fault level (params.yaml `robustness`, `faults`).
# Every stage runs from the repository root (wdir), so paths and params.yaml are the root's.
vars:
  - ../../params.yaml
stages:
  robustness_baseline:  # the fault-free rows of the same cells (level 0 of every fault)
    wdir: ../..
    cmd: python -m pipeline.robustness evaluate --fault none --out data/robustness/rows/none.csv
    deps:
      - data/scenarios
      - data/policies
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/robustness.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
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
      - faults
      - reward
      - graph
      - episode
      - eval
      - train.seeds
      - tl
      - safety
      - robustness
    outs:
      - data/robustness/rows/none.csv:
          cache: false
  robustness_evaluate:
    wdir: ../..
    matrix:
      fault: ${robustness.faults}
    cmd: python -m pipeline.robustness evaluate --fault ${item.fault} --out data/robustness/rows/${item.fault}.csv
    deps:
      - data/scenarios
      - data/policies
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/robustness.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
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
      - faults
      - reward
      - graph
      - episode
      - eval
      - train.seeds
      - tl
      - safety
      - robustness
    outs:
      - data/robustness/rows/${item.fault}.csv:
          cache: false
  robustness_train:
    wdir: ../..
    matrix:
      penetration: ${robustness.penetrations}
    cmd: python -m pipeline.robustness train --penetration ${item.penetration} --out data/robustness/policies/${robustness.intersection}-p${item.penetration}-hgrl_robust --logs data/robustness/logs/${robustness.intersection}-p${item.penetration}-hgrl_robust --state data/runs/train/${robustness.intersection}-p${item.penetration}-hgrl_robust
    deps:
      - scenarios
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/robustness.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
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
      - train
      - smoke
      - sumo
      - scenario.demand_vph
      - scenario.turning_ratios
      - scenario.junction_type
      - vehicles
      - env
      - faults
      - reward
      - graph
      - episode.warmup_s
      - episode.drain_max_s
      - model
      - ppo
      - robustness
    outs:
      - data/robustness/policies/${robustness.intersection}-p${item.penetration}-hgrl_robust:
          cache: false
      - data/robustness/logs/${robustness.intersection}-p${item.penetration}-hgrl_robust:
          cache: false
  robustness_trained:
    wdir: ../..
    matrix:
      penetration: ${robustness.penetrations}
    cmd: python -m pipeline.robustness trained --penetration ${item.penetration} --checkpoint data/robustness/policies/${robustness.intersection}-p${item.penetration}-hgrl_robust --out data/robustness/rows/trained-p${item.penetration}.csv
    deps:
      - data/scenarios
      - data/robustness/policies/${robustness.intersection}-p${item.penetration}-hgrl_robust
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/robustness.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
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
      - faults
      - reward
      - graph
      - episode
      - eval
      - train.seeds
      - safety
      - robustness
    outs:
      - data/robustness/rows/trained-p${item.penetration}.csv:
          cache: false
  robustness_table:
    wdir: ../..
    cmd: python -m pipeline.robustness table --robustness data/robustness/rows --out data/results/robustness
    deps:
      - data/robustness/rows
      - pipeline/__init__.py
      - pipeline/common.py
      - pipeline/robustness.py
      - pipeline/train.py
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/rules.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/cli/__init__.py
      - hgrl/cli/train.py
      - hgrl/config.py
      - hgrl/conflicts.py
      - hgrl/controllers.py
      - hgrl/env/__init__.py
      - hgrl/env/core.py
      - hgrl/env/faults.py
      - hgrl/env/features.py
      - hgrl/env/lookahead.py
      - hgrl/env/planning.py
      - hgrl/env/resolver.py
      - hgrl/env/reward.py
      - hgrl/env/state.py
      - hgrl/episode.py
      - hgrl/evaluation.py
      - hgrl/graph.py
      - hgrl/learn/__init__.py
      - hgrl/learn/dqn.py
      - hgrl/learn/jobs.py
      - hgrl/learn/policy.py
      - hgrl/learn/ppo.py
      - hgrl/learn/registry.py
      - hgrl/learn/reinforce.py
      - hgrl/learn/rollout.py
      - hgrl/learn/train.py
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
      - eval.seeds
      - robustness
    outs:
      - data/results/robustness:
          cache: false
