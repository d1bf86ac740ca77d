# Predator-prey (SPEC §2).
name: predator_prey
env: {}
mapping:
  food_share: {easy: 0.3, hard: 0.02}   # share of cells holding food (chosen)
  freeze: {easy: 20, hard: 3}           # steps the predator rests after an attack (chosen)
performance: length           # survival time
initial_performance: 100.0    # no food eaten: health 100 lasts 100 steps
target_performance: 175.0     # between fleeing only (~100) and the best reported (~250)
eval:
  episodes: 10
  metric: survival
workers: 8
friction:
  min_interval: 10
budgets:                      # total env steps per run, by budget (conf/budget/)
  smoke: 4096
  quick: 500000
  paper: 5000000
ppo: {}                       # overrides of conf/algo/ppo.yaml for this domain
