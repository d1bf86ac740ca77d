# Directional-point G maze (docs/design.md, "Domains"); physics in envs/maze.py's docstring.
name: directional_point_maze
table: {label: Dir. P. M., unit: "%", order: 3}   # display only; % = a rate x 100
bench: {steps: 30000, target: 20000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  start_distance: {easy: 1.0, hard: 16.0}   # cells along the corridor to the goal
performance: return           # 1 on reaching the goal, else 0
initial_performance: 0.0      # measured (docs/design.md, "Starting performances")
target_performance: 0.5       # half of the optimal performance
eval:
  episodes: 30                # starts uniform over the free space
  metric: success
  deterministic: false        # the policy's own stochastic actions (docs/design.md, "Evaluation")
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
  quick: 2700000              # env steps: the calibration rule (docs/design.md, "Budgets";
                                # results/calibration/budgets.txt)
  long: 5000000
ppo: {}                       # overrides of conf/ppo/ppo.yaml for this domain
rcg:
  episode_length: 300          # the cap: iterations are sized as if every episode ran to it
  walk_action_repeat: 3         # env steps per random decision of a walk (docs/design.md, "Reverse curriculum")
plr:          # PLR's buffer, levels, per teacher (scripts/plr_buffer.py)
  worker: {buffer_size: 336, min_fill: 168}   # one per worker (method=plr)
  shared: {buffer_size: 1000, min_fill: 500}   # one for all workers (method=plr_shared)
