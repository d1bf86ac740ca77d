# Grid-world maze (docs/design.md, "Domains"). Layout and rewards as read from the paper.
name: gridworld
table: {label: GW Maze, unit: "%", order: 1}   # display only; % = a rate x 100
bench: {steps: 50000, target: 50000}   # make bench: random-action steps, target steps/s (2 cores)
env: {}                       # keyword overrides for envs.make (e.g. layout: [...])
mapping:                      # curriculum.mapping: easy at c = 0, hard at c = 1
  start_distance: {easy: 1.0, hard: 14.0}   # path distance to the treasure
performance: clipped_return   # the return clipped below at 0
initial_performance: 0.0      # measured (docs/design.md, "Starting performances")
target_performance: 151.0     # smallest return of a successful episode (200 - 49)
eval:
  episodes: 50                # from S, with the policy's own stochastic actions
  metric: success             # the paper tables the probability of solving the maze
  deterministic: false        # the policy's own stochastic actions (docs/design.md, "Evaluation")
  threshold: 0.8                # sample efficiency: env steps to first reach this
workers: 4                    # the paper's grid world used 4 workers
friction:
  min_interval: 20            # episodes; chosen (the paper gives none)
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 500000                 # the first length tested (then 1M, then the cap)
  cap: 4000000                  # env steps each calibration run trains (seeds 100-105)
  eval_every: 10000
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 2048
  quick: 500000                # env steps: the calibration rule (docs/design.md, "Budgets";
                                # results/calibration/budgets.txt)
  long: 1000000
ppo: {}                       # overrides of conf/ppo/ppo.yaml for this domain
rcg:
  episode_length: 50           # the cap: iterations are sized as if every episode ran to it
  walk_action_repeat: 1         # one move per decision: walks cover the grid already
plr:          # PLR's buffer, levels, per teacher (scripts/plr_buffer.py)
  worker: {buffer_size: 468, min_fill: 234}   # one per worker (method=plr)
  shared: {buffer_size: 1000, min_fill: 500}   # one for all workers (method=plr_shared)
