# Predator-prey (docs/design.md, "Domains").
name: predator_prey
table:                        # display only; % = a rate x 100
  label: Pred. Prey
  unit: steps
  order: 6
  range: [9.41, 1000]         # the cross-domain aggregate's [0, 1]: a random policy's mean
                              # survival on the target (9.41 +- 0.92, 100 episodes:
                              # python scripts/initial_performance.py --domains predator_prey --c 1)
                              # to the episode cap
bench: {steps: 50000, target: 50000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  food_share: {easy: 0.3, hard: 0.02}   # share of cells holding food (chosen)
  freeze: {easy: 20, hard: 3}           # steps the predator rests after an attack (chosen)
performance: length           # survival time
initial_performance: 7.8      # measured: an agent held still at c = 0 is caught when the
                              # predator arrives (7.83 +- 0.71 steps over 100 episodes; a
                              # random policy 20.3): python scripts/initial_performance.py
target_performance: 175.0     # between fleeing only (~100) and the best reported (~250)
eval:
  episodes: 30                # 10 gave a standard error of 40-130 steps per evaluation (the
                              # calibration's Uniform runs, from the scatter of neighbouring
                              # evaluations), more than the gaps the table is to separate;
                              # 30 divides it by 1.7. The checks in results/checks/ used 10
  metric: survival
  deterministic: false        # the policy's own stochastic actions, the rule of every domain
                              # (scripts/eval_modes.py, Uniform seed 100 at 600k: greedy 95.5
                              # sd 1.9, stochastic 97.1 sd 3.1 steps; docs/design.md, "Evaluation")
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
  quick: 2000000              # the calibration rule (docs/design.md, "Budgets"): Uniform's mean
                                # (seeds 100-102, 2M each, γ 0.95 and the CNN) first reaches 90%
                                # of its final 354.0 steps at 1,689,600; twice that is past the
                                # calibration's 2M, the cap: analysis/calibrate_budget.py
  long: 5000000
ppo:                          # overrides of conf/ppo/ppo.yaml for this domain, the same
                              # for every method (docs/design.md, "PPO"): measured at the
                              # easiest task, seed 1234, 200k steps, training episode length
                              # over the five 40k fifths: MLP 0.99 22.8 -> 19.4, MLP 0.95
                              # 24.0 -> 25.7, CNN 0.99 23.3 -> 23.7, CNN 0.95 23.3 -> 32.5,
                              # CNN 0.9 22.5 -> 184.5 (results/calibration/predator_prey_ppo/)
  gamma: 0.95                 # at 0.99 a catch that kills is worth -100 whenever it comes;
                              # 0.9, faster at the easiest task, is no better for target-only
                              # PPO on the target (500k: 87.4 vs 96.7 steps; docs/design.md)
  features_extractor: {name: small_cnn, features_dim: 128}   # the 3 x 11 x 11 grid
