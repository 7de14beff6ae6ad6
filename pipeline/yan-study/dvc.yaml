# Beyond the paper: the Yan study, a stage group of its own so that the default `dvc repro` keeps
# the paper's study and its time:
#   uv run dvc repro pipeline/yan-study/dvc.yaml
# Yan (PPO), Yan's formulation trained by PPO with a critic (hgrl/learn/yan_ppo.py), and its table
# beside the default graph's resolver, Yan, HGRL and Wang rows at full penetration (their CSVs and
# logs, named one by one), paired by evaluation seed (pipeline/beyond.py). Every stage runs from the
# repository root (wdir), so paths and params.yaml are the root's.
vars:
  - ../../params.yaml
stages:
  train_yan_ppo:  # beyond the paper: Yan's formulation trained by PPO with a critic (hgrl/learn/yan_ppo.py)
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.train --method yan_ppo --intersection ${item.intersection} --penetration 1.0 --out data/yan-study/policies/${item.intersection}-p1.0-yan_ppo --logs data/yan-study/logs/${item.intersection}-p1.0-yan_ppo --state data/runs/train/${item.intersection}-p1.0-yan_ppo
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
      - ppo
      - yan
    outs:
      - data/yan-study/policies/${item.intersection}-p1.0-yan_ppo:
          cache: false
      - data/yan-study/logs/${item.intersection}-p1.0-yan_ppo:
          cache: false
  evaluate_yan_ppo:  # beyond the paper: Yan (PPO)
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.evaluate --controller yan_ppo --intersection ${item.intersection} --penetration 1.0 --checkpoint data/yan-study/policies/${item.intersection}-p1.0-yan_ppo --out data/yan-study/eval/${item.intersection}-p1.0-yan_ppo.csv --metrics data/yan-study/metrics/${item.intersection}-p1.0-yan_ppo.json
    deps:
      - data/scenarios
      - data/yan-study/policies/${item.intersection}-p1.0-yan_ppo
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
      - data/yan-study/eval/${item.intersection}-p1.0-yan_ppo.csv:
          cache: false
    metrics:
      - data/yan-study/metrics/${item.intersection}-p1.0-yan_ppo.json:
          cache: false

  yan_table:  # Yan (PPO) beside the default graph's rows, per intersection
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.beyond --title "The Yan study (Yan (PPO) beside the rows it is judged against)" --rows data/yan-study/eval/${item.intersection}-p1.0-yan_ppo.csv --reference-rows data/eval/${item.intersection}-p1.0-resolver.csv data/eval/${item.intersection}-p1.0-yan.csv data/eval/${item.intersection}-p1.0-hgrl.csv data/eval/${item.intersection}-p1.0-wang.csv --logs data/yan-study/logs/${item.intersection}-p1.0-yan_ppo data/logs/${item.intersection}-p1.0-yan data/logs/${item.intersection}-p1.0-hgrl data/logs/${item.intersection}-p1.0-wang --out data/results/yan-study/${item.intersection}
    deps:
      - data/yan-study/eval/${item.intersection}-p1.0-yan_ppo.csv
      - data/eval/${item.intersection}-p1.0-resolver.csv
      - data/eval/${item.intersection}-p1.0-yan.csv
      - data/eval/${item.intersection}-p1.0-hgrl.csv
      - data/eval/${item.intersection}-p1.0-wang.csv
      - data/yan-study/logs/${item.intersection}-p1.0-yan_ppo
      - data/logs/${item.intersection}-p1.0-yan
      - data/logs/${item.intersection}-p1.0-hgrl
      - data/logs/${item.intersection}-p1.0-wang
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
      - data/results/yan-study/${item.intersection}:
          cache: false
