# Ant U maze (docs/design.md, "Domains"): gymnasium-robotics AntMaze v5, 4 m cells, success radius 1 m.
name: ant_maze
table: {label: Ant Maze, unit: "%", order: 4}   # display only; % = a rate x 100
bench: {steps: 5000, target: 2000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}
mapping:
  start_distance: {easy: 1.0, hard: 6.0}    # cells along the corridor to the goal
performance: return
initial_performance: 0.0      # measured (docs/design.md, "Starting performances")
target_performance: 0.5
eval:
  episodes: 30                # starts uniform over the free space; 30 so that one evaluation's
                              # noise decides nothing (docs/design.md, "Evaluation")
  metric: success
  deterministic: false        # the policy's own stochastic actions (docs/design.md, "Evaluation")
  threshold: 0.8                # sample efficiency: env steps to first reach this
workers: 8
friction:
  min_interval: 5
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 4000000               # the first length tested (then 8M, then the cap)
  cap: 12000000                # trained to (one seed: 0.4M-12M in 2 h 20 min here, beside another run)
  eval_every: 200000
  episodes: 30                 # so that one evaluation's noise (10 episodes: +-0.15) decides nothing
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 4096
  quick: 3850000              # env steps: the calibration rule on the earlier 4M calibration,
                                # which had not plateaued (results/archive/calibration_v1/ant_maze);
                                # Table 5's ant cells stay at it (docs/design.md, "Budgets")
  long: 10000000
  plateau: 12000000           # the calibration's plateau: 4M and 8M fail the test (8M: 95%
                                # upper rise +0.155 against 0.049), 12M passes (-0.020 against
                                # 0.042; Uniform peaks at 0.733 at 5.2M, ends at 0.422); the
                                # rule's quick on it would be 5.65M (results/calibration/budgets.txt)
ppo: {}                       # overrides of conf/ppo/ppo.yaml for this domain
rcg:
  episode_length: 2000          # the cap: iterations are sized as if every episode ran to it
  walk_action_repeat: 5         # env steps per random decision of a walk: as far as random
                                # torques go, 0.53 cells (0.21 at 1, 0.37-0.39 at 20-60)
plr:          # PLR's buffer, levels, per teacher (scripts/plr_buffer.py)
  worker: {buffer_size: 26, min_fill: 13}   # one per worker (method=plr)
  shared: {buffer_size: 214, min_fill: 107}   # one for all workers (method=plr_shared)
