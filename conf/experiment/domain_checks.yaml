# @package _global_
# Each domain checked before its five-seed sweep: target only and friction at the quick
# budget on one seed outside the evaluation seeds 0-4, into checks/ (never read by the
# tables); the note shows each curve and trace:
#   python train.py -m +experiment=domain_checks domain=predator_prey progress_bar=false hydra/launcher=joblib hydra.launcher.n_jobs=2
#   python -m analysis.plot_run checks/predator_prey/friction_sampling/seed=1234
defaults:
  - override /budget: quick
seed: 1234
hydra:
  sweep:
    dir: checks
  sweeper:
    params:
      domain: directional_point_maze,ant_maze,predator_prey,hfo
      method: target,friction_sampling
