# Every parameter of hgrl. Stage command lines carry only paths, ids and seeds.
sumo:
  step_length_s: 0.5            # simulation step [s]
  emergency_brake_threshold: 0.5  # fraction of emergencyDecel that SUMO reports as emergency braking
                                  # (0.5 x 9.0 = 4.5 m/s^2, the vehicles' normal maximum decel)
scenario:
  intersections: [I, II]
  demand_vph:                   # vehicles per hour per entrance
    I: [600, 900, 1200]
    II: [900]
  penetrations: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0]
  turning_ratios: null          # null: demand split equally over an entrance's movements;
                                # else e.g. {R: 0.2, S: 0.6, L: 0.2} (renormalised per entrance)
  junction_type: priority        # SUMO type of the unsignalized junction: priority | allway_stop
  networks:                     # beyond the paper: networks of unsignalized Intersection-I junctions, each a grid
                                # of rows x cols junctions link_m apart (centre to centre), or layout: file with
                                # net_file, junctions and entrances; the same penetrations (pipeline/network-study)
    corridor: {layout: grid, rows: 1, cols: 3, link_m: 200.0, demand_vph: [600, 900], turning_ratios: {R: 0.2, S: 0.6, L: 0.2}}
    grid: {layout: grid, rows: 3, cols: 3, link_m: 200.0, demand_vph: [600, 900], turning_ratios: {R: 0.2, S: 0.6, L: 0.2}}
vehicles:
  accel_mps2: 2.6               # a_max, IDM maximum acceleration
  decel_mps2: 4.5               # IDM comfortable / normal maximum deceleration
  emergency_decel_mps2: 9.0
  max_speed_mps: 15.0           # vehicle limit; the lanes' limit is 13.89 m/s (50 km/h)
  length_m: 5.0
  min_gap_m: 2.5
  tau_s: 1.0                    # IDM desired time headway
  emission_class: HBEFA4/PC_petrol_Euro-4
env:
  control_zone_m: 30.0          # last metres before the stop line where CAVs are agents
  decision_interval_s: 1.0      # one decision step = this many simulated seconds
  right_turn_agents: false      # right-turning CAVs are not agents (paper: non-conflicting)
  conflict_source: paper        # paper | derived
  stop_gap_m: 0.5               # IDM jam distance to the stop line when stopping
  entry_ready_m: 3.0            # resolver: a vehicle SUMO drives this close to its line may enter any moment,
  entry_lookahead_s: 1.0        # or one that, keeping its speed this long, could no longer stop before it
  waiting_norm_s: 60.0          # waiting times are divided by this (and clipped to 1) in obs/reward
  queue_norm_veh: 13.0          # queue lengths are divided by this (100 m lane / 7.5 m per vehicle)
  position_norm_m: 130.0        # x, y relative to the junction centre are divided by this
  max_hold_s: 10.0              # execution level, beyond the paper: a CAV standing this long under its own Stop
                                # is released, its Stops executed as Go (the resolver still checks every Go)
                                # until it enters the box; 0 = the paper's unbounded Stop
resolver:                       # the conflict resolver's passing order among conflicting Go requests of a step
  order: longest_wait           # longest_wait (the paper's: the lane's mean queue wait) | fcfs (entry into the
                                # control zone) | longest_queue | largest_platoon | nearest (to the line)
  platoon_m: 50.0               # largest_platoon: the lane's vehicles within this of its line [m]
best_order:                     # beyond the paper: the row Resolver (best order), the resolver alone under the order
  penetrations: [0.7, 1.0]      # that did best on training scenario seeds (stages select_order, evaluate_resolver_best)
  episodes_per_seed: 2          # per order: the first this many training episodes of each of train.seeds
reward:                         # eq. 4-7: r = w_w r_w + w_v r_v + w_j p_j + p_c
  w_w: 1.0
  w_v: 0.3
  w_j: -1.0
  jerk_norm_mps2: 7.1           # J_max: |a_t - a_{t-1}| is divided by this (accel + decel)
  conflict_penalty: -1.0        # p_c when the resolver overrides the agent's Go
  w_team: 0.0                   # beyond the paper: weight of r_team = -(mean normalised queue wait of the
                                # movements conflicting with the agent's); 0 = the paper's reward
graph:
  rho_c_m: 50.0                 # cooperative edge range
  node_range_m: 30.0            # graph nodes: CAVs in the box and in the last this-many metres of the approaches
  hdv_nodes: false              # beyond the paper: HDVs of the same range as a second node type (on for hgrl_hdv only)
episode:
  horizon_s: 600.0              # demand is inserted during [0, horizon_s)
  warmup_s: 60.0                # vehicles scheduled before this are not measured
  drain_max_s: 600.0            # after the horizon, run until the measured vehicles leave, at most this
  lockup_s: 120.0               # watchdog: the box standing still (occupied, nobody moving) this long ends
                                # the episode, flagged `locked_up` in its row
safety:                         # surrogate safety measures of every evaluation row (SUMO's ssm device on every vehicle)
  range_m: 50.0                 # encounters closer than this are traced (SUMO's default)
  ttc_log_s: 3.0                # SUMO logs an encounter once its time-to-collision falls below this (SUMO's default)
  pet_log_s: 2.0                # or its post-encroachment time below this; a vehicle with no logged value counts
                                # as these caps in the minimum and 5th percentile
  ttc_conflict_s: 1.5           # a TTC conflict: a vehicle pair whose minimum TTC fell below this
  pet_conflict_s: 1.0           # a PET conflict: a pair whose PET fell below this
tl:
  green_s: 30.0
  yellow_s: 3.0
model:                          # SPEC section 5; the variant (hgrl, drl, gnn, grl, grl_a, grl_sat) is --method
  hidden_dim: 128               # H-GAT output
  attention_dim: 32             # Top-K attention output / pooled z
  fc_dim: 64                    # policy network FC
  top_k: 4                      # conflict neighbours kept per node by the sparse attention
  gat_heads: 1
ppo:                            # SPEC section 6
  max_iterations: 40            # the cap: a run ends at its plateau (train) or after this many PPO updates
                                # (the cap study: HGRL's greedy travel time flat from update 10 at I and II
                                # p 0.7 through 200 updates; docs/method.md)
  workers: 2                    # rollout subprocesses or Ray actors (one libsumo each; on Ray, more than the cores)
  episodes_per_update: 2        # episodes per update (the algorithm's batch); the workers share them, so more workers
                                # run them sooner and change no result (a worker beyond this many idles)
  horizon_s: 300.0              # demand horizon of a training episode (demand level drawn per episode)
  drain_s: 120.0                # a training episode ends at most this long after its horizon (episode.drain_max_s
                                # is for evaluation); agents still acting are truncated, their return bootstrapped
  learning_rate: 3.0e-4
  anneal_lr: true               # linearly over max_iterations, from learning_rate to learning_rate x lr_final_frac
  lr_final_frac: 0.1            # > 0: the step cannot vanish before the cap (so a run learns until its plateau)
  gamma: 0.99
  gae_lambda: 0.95
  clip_coef: 0.2
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 0.5
  update_epochs: 4
  minibatches: 16
  norm_adv: true
  reward_scale: 0.1             # rewards x this for the critic and GAE (returns of -30 would swamp the update)
  torch_threads: 1              # update threads (1: compiled kernels sum in a fixed order, bit-reproducible)
  compile: true                 # torch.compile the update's forward/backward and the rollout's acting (first use compiles)
wang:                           # the Wang baseline: distributional dueling double DQN with prioritized replay
                                # (rollouts as ppo.workers / episodes / horizon)
  max_iterations: 50            # the cap, as ppo.max_iterations (an update after ppo.episodes_per_update episodes).
                                # the cap study: Wang's greedy travel time flat from update 20 at I p 0.7 through
                                # 200 updates, while its greedy change stays above 0.04 below p 1.0
  hidden: [512, 512, 512]       # MLP of their RLlib run
  learning_rate: 5.0e-4
  gamma: 0.99
  buffer_size: 50000
  batch_size: 64
  learning_starts: 1000         # transitions in the buffer before the first gradient step
  train_every: 32               # one gradient step per this many new transitions (replay ratio 2 at batch 64)
  target_update: 500            # gradient steps between target syncs
  epsilon_start: 1.0
  epsilon_end: 0.02
  epsilon_updates: 10           # epsilon decays linearly to epsilon_end over this many updates, whatever the cap
                                # (<= train.min_updates: the plateau test wants epsilon at its floor)
  max_grad_norm: 10.0
  num_atoms: 51                 # distributional DQN (C51) over this many return atoms, as their RLlib run (1: expected value)
  v_min: -10.0                  # the atoms' support (RLlib's defaults)
  v_max: 10.0
  prioritized_replay_alpha: 0.5  # their MultiAgentPrioritizedReplayBuffer (0: uniform replay)
  prioritized_replay_beta: 0.4  # importance-sampling exponent (RLlib's default)
  prioritized_replay_eps: 1.0e-6
  torch_threads: 1              # update threads: one, so that a training stage overlaps its seeds (on two
                                # threads the update is 1.2-1.5x faster and leaves the rollout's cores idle)
yan:                            # the Yan baseline: the original's policy gradient, full penetration only (rollouts as ppo.*)
  max_iterations: 60            # the cap, as ppo.max_iterations (the original: 200 updates of 256 episodes)
  hidden: [64, 64]              # MLP, tanh (the original's FFN)
  accelerations: [-3.5, 0.0, 1.5]  # the three levels [m/s^2]
  learning_rate: 1.0e-3         # RMSprop, as the original
  gamma: 0.98                   # per 1 s decision step: the original's 0.99 per 0.5 s step (a 50 s horizon)
  ent_coef: 0.0                 # the original has no entropy bonus
  minibatches: 1                # one gradient step on the whole update batch (the original's n_gds = 1)
  collision_weight: 5.0         # reward per step = arrivals - this x collisions, centred and normalised
team:                           # beyond the paper: the hgrl_team variant, HGRL trained with reward.w_team = w_team,
  w_team: 1.0                   # at penetration 1.0 on every intersection (pipeline/variants-study: train_team, evaluate_team)
hdv:                            # beyond the paper: the hgrl_hdv variant, HGRL trained with graph.hdv_nodes on,
  intersection: I               # on every demand of this intersection at these penetrations (pipeline/variants-study:
  penetrations: [0.5, 0.7]      # train_hdv, evaluate_hdv)
train:                          # the training runs of every learned cell
  seeds: [0, 1, 2]              # one model per seed; tables give IQM and a bootstrap interval over them
  min_updates: 20               # the plateau test (hgrl/learn/plateau.py) holds after this many updates at the
                                # earliest (a flat start is a policy that has not begun to learn)
  plateau_window: 10            # all three: the return no longer rising (the 95 % interval of its fitted change
                                # over the last third of the run, at least this many updates, the drawn demand
                                # a covariate, not above 0); the policy moved from its start (a run that never
                                # moved trains to its cap):
  plateau_min_entropy_drop: 0.1 # PPO, PG: the window's mean entropy this many nats below the first window's;
  plateau_min_moved: 0.05       # DQN: the greedy action changed on this share of a fixed probe set of states;
                                # and the greedy actions settled over the last this-many updates: the share of
  plateau_policy_action_tol: 0.02 # the update's decisions whose argmax it changed (losses/greedy_change) at most
                                # this on average, PPO and PG (HGRL at I p 0.7: 0.02-0.04 to update 27, then
  plateau_action_tol: 0.05      # 0.016-0.019), and at most this, DQN (near-tie states flip: docs/method.md);
  plateau_loss_tol: 0.1         # DQN also: epsilon at its floor, TD-loss slope not significant or its fitted
                                # change within this share of its mean
  stop_at_plateau: true         # end a run at its plateau; off: train every run to its cap (the flag still logged)
  hold_bound: false             # training episodes with the hold bound (env.max_hold_s) too; off: it is a
                                # shield of evaluation only. Trained with it, HGRL learns to Stop and be released
                                # (I p1.0, 15 updates: 40.1 / 59.6 / 87.5 s for all three seeds, the resolver 22.9 / 31.0 / 47.1)
eval:
  greedy: true                  # learned policies take the most probable action in evaluation
  seeds: [100, 101, 102]        # scenario seeds of every evaluated cell (training uses seeds >= 1e6)
  workers: 2                    # evaluation episodes run in this many processes (or Ray actors) at once
ablation:                       # paper Table 6: the variants trained and evaluated at one cell
  intersection: I
  penetration: 1.0
  demand_vph: 900
  methods: [drl, gnn, grl, grl_a, grl_sat]   # HGRL's row comes from its main run
record:                         # evaluation episodes written as rerun recording + MCAP trace (stage `record`)
  controller: hgrl              # its policy: data/policies/<intersection>-p<penetration>-<controller>/s<train_seed>.pt
  intersection: I
  penetration: 1.0
  demand_vph: 900
  seeds: [100]
  train_seed: 0                 # the training run whose model is recorded
robustness:                     # beyond the paper: the models trained without faults, evaluated under each fault
  intersection: I               # alone at each level (stages robustness_*, table data/results/robustness)
  demand_vph: 900
  penetrations: [1.0, 0.7]
  learned: [hgrl, wang]         # they observe: evaluated under every fault level
  rules: [resolver, tl, notl]   # the truth drives them: evaluated under HDV variability only
  faults: [position_noise_m, speed_noise_mps, delay_steps, loss_prob, hdv_variability]   # a stage each
  levels:                       # per fault; level 0 (stage robustness_baseline) is fault-free;
                                # hdv_variability (faults.hdv) is on or off
    position_noise_m: [1.0, 3.0]
    speed_noise_mps: [1.0, 3.0]
    delay_steps: [1, 3]
    loss_prob: [0.2, 0.5]
  train_fault: loss_prob        # HGRL also trained under this fault (train.seeds), and evaluated at its levels
  train_level: 0.5
network_study:                  # beyond the paper: the networks of scenario.networks, a stage group of its own
                                # (pipeline/network-study/dvc.yaml, docs/network.md); eval.seeds, train.seeds
  networks: [corridor, grid]
  penetrations: [1.0]           # the rows' CAV penetration (of scenario.penetrations)
  rules: [tl, tl_wave, notl, resolver]   # tl_wave: each junction's plan offset by a link's travel time along W-E
  zero_shot: [hgrl, wang]       # rows <method>_zero_shot: the policies trained on zero_shot_from (stages train_*),
  zero_shot_from: I             # used unchanged at every junction; HGRL and Wang trained on the network: always rows
  recording: corridor           # one HGRL episode of this network recorded (its first demand, eval seed)
runtime:                        # where training and evaluation episodes run; never what they compute
  backend: local                # local: subprocesses of this machine | ray: one Ray actor per libsumo simulation
  ray_address: null             # ray: null starts a local instance (a CPU per worker); else a cluster's address
faults:                         # beyond the paper: what the policy observes is faulted, never what SUMO, the
                                # resolver, the reward or the metrics use; all off = the paper's setting
  position_noise_m: 0.0         # std of Gaussian noise on every observed x, y [m] (ego and V2X messages)
  speed_noise_mps: 0.0          # std of Gaussian noise on every observed speed [m/s] (clipped at 0)
  delay_steps: 0                # V2X latency: other vehicles and the lane queues are observed as they were
                                # this many decision intervals (env.decision_interval_s) ago; the ego is not delayed
  loss_prob: 0.0                # a vehicle's V2X message is lost at a decision step with this probability, in
                                # [0, 1); its last received state is used (none received yet: not observed)
  hdv_variability: false        # each HDV draws its IDM accel, decel, tau and SUMO's driver imperfection sigma
  hdv:                          # at departure, from these truncated normals (mean null = the vehicles.* value)
    accel_mps2: {std: 0.3, low: 1.5, high: 3.5}
    decel_mps2: {std: 0.5, low: 3.0, high: 6.0}
    tau_s: {std: 0.2, low: 0.5, high: 2.0}
    speed_factor: {mean: 1.0, std: 0.1, low: 0.8, high: 1.2}   # desired speed / lane limit (IDM's v0)
    sigma: {mean: 0.5, std: 0.1, low: 0.0, high: 1.0}   # SUMO's driver imperfection; set, but SUMO's IDM
                                                        # has no dawdling and ignores it (Krauss uses it)
planner:                        # beyond the paper: the lookahead planner over the resolver (controller `planner`),
                                # a clairvoyant reference: its lookahead knows the route file's future arrivals
  horizon_s: 20.0               # each candidate is simulated this far ahead [s], the resolver alone after its first step
  candidates: [resolver, hold_each]   # resolver: its own action (always one); hold_each: each granted movement held
                                # back in turn (a Stop for its agents) while a conflicting movement has CAVs waiting
  waiting_m: 30.0               # branch only where a conflicting movement has a CAV within this of its line [m]
  movements: null               # per intersection, the movements it may hold back, e.g. {I: [N-S, S-S]}; null: all
  penetrations: [1.0, 0.7]      # its evaluate_planner stages (pipeline/order-study): these rates on every intersection of `scenario`
order_planner:                  # beyond the paper: the order planner (controller order_planner, row Planner (order)), a
                                # clairvoyant reference: it searches the passing order of the platoons in view by
                                # branch and bound over a crossing-time model and checks the best orders in the lookahead
  horizon_s: 120.0              # each candidate simulated this far ahead [s] (I 1200 veh/h p 1.0, seeds 100-102: at
                                # 60 s it lost to the best rule on one seed, at 120 s it beat every rule on all three)
  top_k: 3                      # the model's best orders checked in the lookahead, beside the choice being executed and
                                # no plan (the resolver under the cell's best order rule); 0 and rules off: that rule alone
  rules: true                   # the resolver under each other order rule of resolver.order checked too (a rollout
                                # over several base policies: in its lookahead never worse than the best of them)
  max_platoons: 6               # the branching limit: the platoons ordered (the first to arrive); the rest pass after
  platoon_gap_s: 3.0            # a lane's next vehicle arriving this much later than the last starts a new platoon [s]
  headway_s: 2.0                # the crossing-time model: a lane's vehicles cross its line at least this far apart [s]
  clearance_s: 2.0              # and a conflicting platoon starts this long after the last crossing [s]
  replan_s: 2.0                 # re-planned when the plan has passed or a new platoon is in view, at most this often [s]
  replan_max_s: 10.0            # and at the latest this long after the last plan [s]
  penetrations: [1.0, 0.7]      # its evaluate_order_planner stages: these rates (of best_order.penetrations) on every
                                # intersection of `scenario`, under the passing order select_order chose for the cell
hgrl_order:                     # beyond the paper: HGRL (order), HGRL's network choosing each agent's priority level in
                                # place of Stop/Go; every agent asks Go, the resolver admits the highest level first
  levels: 3                     # priority levels per agent (the resolver's own order among equal levels)
  team_reward: true             # trained with reward.w_team = team.w_team (alone, every agent would want to go first)
  penetrations: [1.0, 0.7]      # its stages train_hgrl_order, evaluate_hgrl_order: these rates on every intersection
  greedy_by: score              # evaluated greedily (eval.greedy), an agent's priority is its expected level under the
                                # policy (score: agents tie only where the policy cannot tell them apart) or its most
                                # probable level (level: the same for every agent in every committed run until 2026-12-24,
                                # so the resolver's own order)
hgrl_planner:                   # beyond the paper: HGRL's network taught by the planner (DAgger), then PPO from there
  intersections: [II]           # its cells (stages train_hgrl_planner, evaluate_hgrl_planner): these intersections of
  penetrations: [1.0]           # `scenario` at these rates of planner.penetrations (II: where the planner beats the resolver)
  imitation_updates: 3          # DAgger updates first (ppo.episodes_per_update episodes each, with the planner's
                                # lookahead), then PPO updates to the plateau (ppo.max_iterations at most)
  planner_updates: 1            # the first this many imitation updates the planner acts (DAgger's beta = 1),
                                # then the student (beta = 0); every decision is labelled with the planner's action
  imitation_epochs: 4           # passes over the aggregated dataset (every imitation update's steps) per update
  imitation_minibatches: 16     # minibatches of decision steps per pass
  learning_rate: 3.0e-4         # Adam step of the imitation updates (the same optimizer; PPO's: ppo.learning_rate)
  stop_weight: 1.0              # weight of a Stop label in the cross-entropy (the planner's holds are rare; 1: plain)
  team_reward: false            # the whole run with reward.w_team = team.w_team (as hgrl_team); off: the paper's reward
scale: default                  # default (every run to its plateau) | quick | smoke: `dvc exp run -S scale=quick`
                                # applies the section of that name below over the rest
quick:                          # the short budget for a small machine: 10 updates per run, not converged (tables say so)
  ppo: {max_iterations: 10}
  wang: {max_iterations: 10, epsilon_updates: 5}
  yan: {max_iterations: 10}
  train: {min_updates: 10, stop_at_plateau: false}
smoke:                          # tiny budgets: the whole pipeline in a few minutes, results not meaningful
  episode: {horizon_s: 120.0, warmup_s: 10.0, drain_max_s: 120.0}
  ppo: {max_iterations: 1, horizon_s: 60.0, workers: 0, episodes_per_update: 1}   # episodes in the trainer: no worker start-up
  wang: {max_iterations: 1, learning_starts: 100, epsilon_updates: 1}
  yan: {max_iterations: 1}
  train: {min_updates: 1}
  hgrl_planner: {imitation_updates: 1}
  eval: {seeds: [100, 101], workers: 1}
