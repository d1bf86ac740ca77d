# @package _global_
# PLR per worker or shared, plain or robust (docs/design.md, "Teachers"): the four variants
# on the point maze at the quick budget, on seeds that are not the evaluation seeds 0-4,
# into calibration/ (never read by the tables); the table's variant is the one with the
# highest mean area under the evaluation curve, the rule teacher_variant used:
#   python train.py -m +experiment=plr_variant hydra/launcher=joblib hydra.launcher.n_jobs=2
#   python scripts/compare_groups.py calibration/point_maze/plr*
defaults:
  - override /domain: point_maze
  - override /budget: quick
hydra:
  sweep:
    dir: calibration
    subdir: ${domain.name}/${method}_robust-${progression.robust}/seed=${seed}
  sweeper:
    params:
      method: plr,plr_shared
      progression.robust: false,true
      seed: 100,101,102
