# Ant U maze (docs/design.md, "Domains"): gymnasium-robotics AntMaze v5, 4 m cells, success radius 1 m.
name: ant_maze
table: {label: Ant Maze, unit: "%", order: 4}   # display only; % = a rate x 100
bench: {steps: 5000, target: 2000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  start_distance: {easy: 1.0, hard: 6.0}    # cells along the corridor to the goal
performance: return
initial_performance: 0.0      # measured, exact: the zero action never reaches the goal
                              # (python scripts/initial_performance.py)
target_performance: 0.5
eval:
  episodes: 30                # 10 gave a success rate with a standard error of 0.17 per
                              # evaluation (the calibration's Uniform run, from the scatter
                              # of neighbouring evaluations): the highest of 20 such points
                              # sits well above the curve. 30: about 0.09, as the mazes
  metric: success
  deterministic: false        # the policy's own stochastic actions, the rule of every domain
                              # (scripts/eval_modes.py, Uniform seed 100 at 614k: greedy 0.187
                              # sd 0.034, stochastic 0.133 sd 0.056; docs/design.md, "Evaluation")
  threshold: 0.8                # sample efficiency: env steps to first reach this
workers: 8
friction:
  min_interval: 5
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 4000000               # the first length tested (then 8M, then the cap)
  cap: 12000000                # trained to (one seed, ~2.5 h here)
  eval_every: 200000
  episodes: 30                 # so that one evaluation's noise (10 episodes: +-0.15) decides nothing
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 4096
  quick: 3850000              # the calibration rule (docs/design.md, "Budgets"): Uniform
                                # (seed 100 alone, 4M) first reaches 90% of its final 0.567
                                # at 1,906,688 steps: analysis/calibrate_budget.py
  long: 10000000
ppo: {}                       # overrides of conf/ppo/ppo.yaml for this domain
rcg:
  episode_length: 2000          # the cap: iterations are sized as if every episode ran to it
  walk_action_repeat: 5         # env steps per random decision of a walk: as far as random
                                # torques go, 0.53 cells (0.21 at 1, 0.37-0.39 at 20-60)
