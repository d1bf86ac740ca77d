# HTS-CR (Foglino et al. 2019), SPEC §3. A curriculum is a sequence of source tasks
# Phi(c) followed by the target Phi(1). Each score trains a fresh PPO through the
# curriculum, source_fraction * total_steps env steps per source task and then
# target_fraction * total_steps on the target, and takes the final target evaluation;
# the mean over runs_per_evaluation runs (seeds shared across curricula). The search
# stops when the next score would pass budget_multiplier * total_steps env steps. The
# best curriculum is then trained once more with total_steps on the target, evaluated
# every eval_every steps: that run's eval.csv is HTS-CR's learning curve (first point
# after the sources), written to the run folder.
name: hts_cr
sources: [0.0, 0.25, 0.5, 0.75]
max_length: 4
runs_per_evaluation: 5
budget_multiplier: 10
source_fraction: 0.05
target_fraction: 0.1
