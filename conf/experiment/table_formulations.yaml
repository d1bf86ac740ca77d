# @package _global_
# Friction formulations (paper Table 2)
# Every row on every domain, seeds 0-4 (a reused row's runs are skipped as
# finished; results/plans/ has the seeds each cell runs, and the rows run on some
# domains only). Written by
# `python -m analysis.plans` from analysis/layout.py (edit that):
#   python train.py -m +experiment=table_formulations budget=quick progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,hfo,predator_prey
      method: friction_speed,friction_sampling,friction_monotonic
      seed: range(0,5)
