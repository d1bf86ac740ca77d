# @package _global_
# ALP-GMM and SPDL beside the other methods (docs/design.md, "Teachers"), evaluation
# seeds 0-4, at the quick budget, one domain at a time:
#   python train.py -m +experiment=teachers domain=gridworld budget=quick progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
#   make tables && make figures
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze
      method: alp_gmm,spdl
      seed: range(0,5)
