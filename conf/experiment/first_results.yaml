# @package _global_
# The first real results (the comparison table on grid world and point maze):
#   python train.py -m +experiment=first_results budget=quick hydra/launcher=joblib hydra.launcher.n_jobs=2
#   make tables && make figures
# Methods in this order so the cheap ones finish first; HTS-CR costs 10 runs' steps.
# One domain at a time: add domain=gridworld (the command line wins over the list below).
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze
      method: target,uniform,friction_sampling,exponential,rcg,hts_cr
      seed: range(0,5)
