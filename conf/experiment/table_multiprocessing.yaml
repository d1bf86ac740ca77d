# @package _global_
# Multi- vs single-worker (paper Table 3): workers=1 is the single-process variant
# (s = 1; one interval); the domain's worker count is the multi-process one.
#   python train.py -m +experiment=table_multiprocessing budget=quick && make tables
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,predator_prey
      progression: friction,exponential
      # the domain's own count, resolved in each job: `$\{...\}` is Hydra's escape, as
      # `${domain.workers}` here would resolve once, for the first domain, before the sweep
      workers: 1,$\{domain.workers\}
      seed: range(0,5)
