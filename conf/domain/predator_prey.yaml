# Predator-prey (docs/design.md, "Domains").
name: predator_prey
table:                        # display only; % = a rate x 100
  label: Pred. Prey
  unit: steps
  order: 6
  range: [9.41, 1000]         # steps mapped to the aggregate's [0, 1]: a random policy's mean
                              # survival on the target to the episode cap (docs/design.md, "Tables")
bench: {steps: 50000, target: 50000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  food_share: {easy: 0.3, hard: 0.02}   # share of cells holding food (chosen)
  freeze: {easy: 20, hard: 3}           # steps the predator rests after an attack (chosen)
performance: length           # survival time
initial_performance: 7.8      # steps; measured (docs/design.md, "Starting performances")
target_performance: 175.0     # between fleeing only (~100) and the best reported (~250)
eval:
  episodes: 30                # episodes of the target task; 30 so that one evaluation's noise
                              # decides nothing (docs/design.md, "Evaluation")
  metric: survival
  deterministic: false        # the policy's own stochastic actions (docs/design.md, "Evaluation")
  threshold: 175                # sample efficiency: env steps to first reach this
workers: 8
friction:
  min_interval: 10
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 2000000
  cap: 2000000                   # trained to; the first length tested is steps
  eval_every: 50000
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 4096
  quick: 2000000              # env steps: the calibration rule (docs/design.md, "Budgets";
                                # results/calibration/budgets.txt)
  long: 5000000
ppo:                          # overrides of conf/ppo/ppo.yaml, the same for every method
                              # (docs/design.md, "PPO", with the measurements behind them)
  gamma: 0.95                 # discount: a catch that kills costs less the later it comes
  features_extractor: {name: small_cnn, features_dim: 128}   # the 3 x 11 x 11 grid
plr:          # PLR's buffer, levels, per teacher (scripts/plr_buffer.py)
  worker: {buffer_size: 192, min_fill: 96}   # one per worker (method=plr)
  shared: {buffer_size: 1000, min_fill: 500}   # one for all workers (method=plr_shared)
