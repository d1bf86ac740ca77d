# @package _global_
# Per-worker or shared teachers (docs/design.md, "Teachers"): both variants of both
# teachers on the point maze at the quick budget, on seeds that are not the evaluation
# seeds 0-4, into calibration/ (never read by the tables), so choosing the variant the
# table uses looks at no evaluation seed:
#   python train.py -m +experiment=teacher_variant hydra/launcher=joblib hydra.launcher.n_jobs=2
defaults:
  - override /domain: point_maze
  - override /budget: quick
hydra:
  sweep:
    dir: calibration
    subdir: ${domain.name}/${method}_shared-${progression.shared}/seed=${seed}
  sweeper:
    params:
      method: alp_gmm,spdl
      progression.shared: false,true
      seed: 100,101,102
