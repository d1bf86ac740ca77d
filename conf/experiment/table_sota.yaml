# @package _global_
# The comparison with the state of the art (paper Table 5), plus Uniform, target only
# and the two teachers (ALP-GMM, SPDL), 5 seeds each:
#   python train.py -m +experiment=table_sota budget=quick progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
#   make archive && make tables && make figures
# One domain at a time: add domain=<name> (the command line wins over the list below).
# Methods in this order so the cheap ones finish first; HTS-CR costs 10 runs' steps
# (results/README.md says where it runs 5 seeds or 3). RCG on predator-prey and HFO is
# skipped (n/a).
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,predator_prey,hfo
      algorithm: target,uniform,friction,exponential,rcg,alp_gmm,spdl,hts_cr
      seed: range(0,5)
