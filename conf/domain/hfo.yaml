# Half Field Offense 2v2 (docs/design.md, "Domains"). backend: builtin (HFO's rules re-implemented in
# Python, hand-written defenders; absolute goal rates differ from the paper's) or real
# (LARG/HFO through hfo_py, for those who have it built): domain.env.backend=real
name: hfo
table: {label: 2v2 HFO, unit: "%", order: 5}   # display only; % = a rate x 100
bench: {steps: 30000, target: 20000}   # make bench: random-action steps, target steps/s (2 cores)
env:
  backend: builtin
mapping:
  ball_x: {easy: [0.6, 0.8], hard: [0.0, 0.2]}      # share of the half's length; hard = HFO's default
  ball_y: {easy: [-0.2, 0.2], hard: [-0.8, 0.8]}    # share of the half-width: middle -> sidelines
  offense_on_ball: {easy: 1, hard: 0, at: 0.2}      # the attacker starts on the ball while c <= 0.2
performance: success          # 1 for a goal, else 0
initial_performance: 0.0      # measured (docs/design.md, "Starting performances")
target_performance: 0.5
eval:
  episodes: 100
  metric: goal
  deterministic: false        # the policy's own stochastic actions; greedy is unstable here
                              # (docs/design.md, "Evaluation")
  threshold: 0.5                # sample efficiency: env steps to first reach this
workers: 1                    # the paper ran HFO without multiprocessing
friction:
  min_interval: 20
calibration:                  # Uniform's long runs that set budgets.quick (conf/experiment/calibrate_budget.yaml)
  steps: 1000000
  cap: 1000000                   # trained to; the first length tested is steps
  eval_every: 20000
budgets:
  smoke: 1024
  quick: 1000000              # env steps: the calibration rule (docs/design.md, "Budgets";
                                # results/calibration/budgets.txt)
  long: 3000000
ppo: {}
plr:          # PLR's buffer, levels, per teacher (scripts/plr_buffer.py)
  worker: {buffer_size: 1000, min_fill: 500}   # one per worker (method=plr)
  shared: {buffer_size: 1000, min_fill: 500}   # one for all workers (method=plr_shared)
