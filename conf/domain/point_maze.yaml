# Point-mass G maze (docs/design.md, "Domains"); physics in envs/maze.py's docstring.
name: point_maze
table: {label: Point Maze, unit: "%", order: 2}   # display only; % = a rate x 100
bench: {steps: 30000, target: 20000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  start_distance: {easy: 1.0, hard: 16.0}   # cells along the corridor to the goal
performance: return           # 1 on reaching the goal, else 0
initial_performance: 0.0      # measured, exact: the zero action never reaches the goal
                              # (python scripts/initial_performance.py)
target_performance: 0.5       # half of the optimal performance
eval:
  episodes: 30                # starts uniform over the free space
  metric: success
  deterministic: false        # the policy's own stochastic actions. Measured (scripts/eval_modes.py,
                              # 5 evaluation seeds) on the Uniform calibration policies: seed 100
                              # at 1.64M greedy 0.93 sd 0.04, stochastic 0.95 sd 0.03; seed 101
                              # both 1.00: equally stable here, so the rule of every domain
  threshold: 0.8                # sample efficiency: env steps to first reach this
workers: 8
friction:
  min_interval: 10
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 3000000
  cap: 3000000                   # trained to; the first length tested is steps
  eval_every: 50000
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 4096
  quick: 2050000              # the calibration rule (docs/design.md, "Budgets"): Uniform's mean
                                # (seeds 100-102, 3M each) first reaches 90% of its final 0.989
                                # at 1,024,000 steps: analysis/calibrate_budget.py
  long: 5000000
ppo: {}                       # overrides of conf/ppo/ppo.yaml for this domain
rcg:
  episode_length: 300          # the cap: iterations are sized as if every episode ran to it
  walk_action_repeat: 2         # env steps per random decision of a walk: walks average 1.05 cells (0.52 at 1): scripts/rcg_walks.py
