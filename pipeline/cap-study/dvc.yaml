# Beyond the paper's tables: the cap study (docs/method.md), a stage group of its own:
#   uv run dvc repro pipeline/cap-study/dvc.yaml
# Each run of params.yaml here (beside this file) trains training seed 0 far past its method's cap,
# its greedy policy probed every few updates on training-scenario seeds; cap_table says where each
# run's greedy travel time stopped improving and where the plateau test first held. Every stage
# runs from the repository root (wdir), so paths and the root params.yaml are the root's.
vars:
  - ../../params.yaml
  - params.yaml
stages:
  cap_run:
    foreach: ${runs}
    do:
      wdir: ../..
      cmd: python -m pipeline.cap_study run --method ${item.method} --intersection ${item.intersection} --penetration ${item.penetration} --updates ${updates} --every ${every} --probe-episodes ${probe_episodes} --out data/cap-study/${key} --state data/runs/cap-study/${key}
      deps:
        - scenarios
        - hgrl/__init__.py
        - hgrl/atomic.py
        - hgrl/baselines/__init__.py
        - hgrl/baselines/planner.py
        - hgrl/baselines/wang.py
        - hgrl/baselines/yan.py
        - hgrl/checkpoint.py
        - hgrl/config.py
        - hgrl/conflicts.py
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
        - hgrl/learn/rollout.py
        - hgrl/learn/split.py
        - hgrl/learn/train.py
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
        - pipeline/__init__.py
        - pipeline/cap_study.py
        - pipeline/common.py
      params:
        - scale
        - train
        - smoke
        - quick
        - sumo
        - scenario
        - vehicles
        - env
        - resolver
        - faults
        - reward
        - graph
        - episode
        - model
        - ppo
        - wang
        - pipeline/cap-study/params.yaml:
            - updates
            - every
            - probe_episodes
      outs:
        - data/cap-study/${key}:
            cache: false
  cap_table:
    wdir: ../..
    cmd: python -m pipeline.cap_study table --runs data/cap-study --out data/results/cap-study
    deps:
      - data/cap-study
      - hgrl/__init__.py
      - hgrl/atomic.py
      - hgrl/baselines/__init__.py
      - hgrl/baselines/planner.py
      - hgrl/baselines/wang.py
      - hgrl/baselines/yan.py
      - hgrl/checkpoint.py
      - hgrl/config.py
      - hgrl/conflicts.py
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
      - hgrl/learn/rollout.py
      - hgrl/learn/split.py
      - hgrl/learn/train.py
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
      - pipeline/__init__.py
      - pipeline/cap_study.py
      - pipeline/common.py
    params:
      - ppo.max_iterations
      - wang.max_iterations
      - yan.max_iterations
    outs:
      - data/results/cap-study:
          cache: false
