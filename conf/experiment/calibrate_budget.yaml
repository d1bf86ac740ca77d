# @package _global_
# The quick budgets' calibration (docs/design.md, "Budgets"): long runs of the Uniform
# reference, on seeds that are not the evaluation seeds 0-4, into calibration/ (not
# outputs/, so the tables never read them):
#   python train.py -m +experiment=calibrate_budget domain=gridworld hydra/launcher=joblib hydra.launcher.n_jobs=2
#   python scripts/calibrate_budget.py calibration/gridworld/uniform
# The ant: one seed (seed=100), capped as its domain file says.
defaults:
  - override /method: uniform
total_steps: ${domain.calibration.steps}
eval_every: ${domain.calibration.eval_every}
hydra:
  sweep:
    dir: calibration
  sweeper:
    params:
      seed: 100,101,102
