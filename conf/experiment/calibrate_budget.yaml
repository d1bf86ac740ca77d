# @package _global_
# The quick budgets' calibration (docs/design.md, "Budgets"): long runs of the Uniform
# reference, on seeds that are not the evaluation seeds 0-4, into calibration/ (not
# outputs/, so the tables never read them):
#   python train.py -m +experiment=calibrate_budget domain=gridworld hydra/launcher=joblib hydra.launcher.n_jobs=2
#   python -m analysis.calibrate_budget calibration/gridworld/uniform
# Each run trains to the domain's calibration.cap; the script finds the shortest length
# (calibration.steps, doubled, ..., the cap) at which Uniform plateaus. The ant: one seed.
defaults:
  - override /method: uniform
total_steps: ${domain.calibration.cap}
eval_every: ${domain.calibration.eval_every}
eval_episodes: ${oc.select:domain.calibration.episodes,${domain.eval.episodes}}
hydra:
  sweep:
    dir: calibration
  sweeper:
    params:
      seed: 100,101,102
