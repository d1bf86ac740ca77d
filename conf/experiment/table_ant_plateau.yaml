# @package _global_
# The ant at its plateau budget (beyond the paper): Table 5's methods trained to the length at which Uniform's calibration plateaus
# Every row on every domain, seeds 0-4 (a reused row's runs are skipped as
# finished; results/plans/ has the seeds each cell runs, and the rows run on some
# domains only). Written by
# `python -m analysis.plans` from analysis/layout.py (edit that):
#   python train.py -m +experiment=table_ant_plateau budget=plateau progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
hydra:
  sweeper:
    params:
      domain: ant_maze
      method: friction_sampling,exponential,rcg,uniform
      seed: range(0,5)
