# @package _global_
# Comparison with the state of the art (paper Table 5), plus three teachers (ALP-GMM, SPDL, PLR), Uniform and target only
# Every row on every domain, seeds 0-4 (a reused row's runs are skipped as
# finished; results/plans/ has the seeds each cell runs, and the rows run on some
# domains only). Written by
# `python -m analysis.plans` from analysis/layout.py (edit that):
#   python train.py -m +experiment=table_sota budget=quick progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,hfo,predator_prey
      method: friction_sampling,exponential,hts_cr,rcg,alp_gmm,spdl,plr_shared,uniform,target
      seed: range(0,5)
