# Beyond the paper: two variants of HGRL, a stage group of their own so that the default `dvc repro`
# keeps the paper's study and its time:
#   uv run dvc repro pipeline/variants-study/dvc.yaml
# HGRL + team reward (the cooperative reward, team.w_team) at full penetration and HGRL + HDV nodes
# (graph.hdv_nodes) at hdv.penetrations, each tabled beside the default graph's resolver, HGRL and
# Wang rows of its cells (from data/eval and data/logs, where the default graph has them), paired
# by evaluation seed (pipeline/beyond.py). Every stage runs from the repository root (wdir), so paths and params.yaml
# are the root's.
vars:
  - ../../params.yaml
stages:
  train_team:  # beyond the paper: HGRL with the cooperative reward (team.w_team)
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.train --method hgrl_team --intersection ${item.intersection} --penetration 1.0 --out data/variants-study/policies/${item.intersection}-p1.0-hgrl_team --logs data/variants-study/logs/${item.intersection}-p1.0-hgrl_team --state data/runs/train/${item.intersection}-p1.0-hgrl_team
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
      - team
    outs:
      - data/variants-study/policies/${item.intersection}-p1.0-hgrl_team:
          cache: false
      - data/variants-study/logs/${item.intersection}-p1.0-hgrl_team:
          cache: false
  evaluate_team:
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.evaluate --controller hgrl_team --intersection ${item.intersection} --penetration 1.0 --checkpoint data/variants-study/policies/${item.intersection}-p1.0-hgrl_team --out data/variants-study/eval/${item.intersection}-p1.0-hgrl_team.csv --metrics data/variants-study/metrics/${item.intersection}-p1.0-hgrl_team.json
    deps:
      - data/scenarios
      - data/variants-study/policies/${item.intersection}-p1.0-hgrl_team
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
      - data/variants-study/eval/${item.intersection}-p1.0-hgrl_team.csv:
          cache: false
    metrics:
      - data/variants-study/metrics/${item.intersection}-p1.0-hgrl_team.json:
          cache: false
  train_hdv:  # beyond the paper: HGRL with the HDVs near the junction as graph nodes (graph.hdv_nodes)
    wdir: ../..
    matrix:
      penetration: ${hdv.penetrations}
    cmd: python -m pipeline.train --method hgrl_hdv --intersection ${hdv.intersection} --penetration ${item.penetration} --out data/variants-study/policies/${hdv.intersection}-p${item.penetration}-hgrl_hdv --logs data/variants-study/logs/${hdv.intersection}-p${item.penetration}-hgrl_hdv --state data/runs/train/${hdv.intersection}-p${item.penetration}-hgrl_hdv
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
      - hdv
    outs:
      - data/variants-study/policies/${hdv.intersection}-p${item.penetration}-hgrl_hdv:
          cache: false
      - data/variants-study/logs/${hdv.intersection}-p${item.penetration}-hgrl_hdv:
          cache: false
  evaluate_hdv:
    wdir: ../..
    matrix:
      penetration: ${hdv.penetrations}
    cmd: python -m pipeline.evaluate --controller hgrl_hdv --intersection ${hdv.intersection} --penetration ${item.penetration} --checkpoint data/variants-study/policies/${hdv.intersection}-p${item.penetration}-hgrl_hdv --out data/variants-study/eval/${hdv.intersection}-p${item.penetration}-hgrl_hdv.csv --metrics data/variants-study/metrics/${hdv.intersection}-p${item.penetration}-hgrl_hdv.json
    deps:
      - data/scenarios
      - data/variants-study/policies/${hdv.intersection}-p${item.penetration}-hgrl_hdv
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
      - data/variants-study/eval/${hdv.intersection}-p${item.penetration}-hgrl_hdv.csv:
          cache: false
    metrics:
      - data/variants-study/metrics/${hdv.intersection}-p${item.penetration}-hgrl_hdv.json:
          cache: false

  team_table:  # HGRL + team reward beside the default graph's rows, per intersection
    wdir: ../..
    matrix:
      intersection: ${scenario.intersections}
    cmd: python -m pipeline.beyond --title "The variants study (HGRL + team reward beside the rows it is judged against)" --rows data/variants-study/eval/${item.intersection}-p1.0-hgrl_team.csv --reference-rows data/eval --references resolver hgrl wang --logs data/variants-study/logs/${item.intersection}-p1.0-hgrl_team data/logs --out data/results/variants-study/team-${item.intersection}
    deps:
      - data/variants-study/eval/${item.intersection}-p1.0-hgrl_team.csv
      - data/eval
      - data/variants-study/logs/${item.intersection}-p1.0-hgrl_team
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
      - data/results/variants-study/team-${item.intersection}:
          cache: false
  hdv_table:  # HGRL + HDV nodes beside the default graph's rows, per penetration
    wdir: ../..
    matrix:
      penetration: ${hdv.penetrations}
    cmd: python -m pipeline.beyond --title "The variants study (HGRL + HDV nodes beside the rows it is judged against)" --rows data/variants-study/eval/${hdv.intersection}-p${item.penetration}-hgrl_hdv.csv --reference-rows data/eval --references resolver hgrl wang --logs data/variants-study/logs/${hdv.intersection}-p${item.penetration}-hgrl_hdv data/logs --out data/results/variants-study/hdv-${item.penetration}
    deps:
      - data/variants-study/eval/${hdv.intersection}-p${item.penetration}-hgrl_hdv.csv
      - data/eval
      - data/variants-study/logs/${hdv.intersection}-p${item.penetration}-hgrl_hdv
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
      - data/results/variants-study/hdv-${item.penetration}:
          cache: false
