# HTS-CR (Foglino et al. 2019): a search over curricula of source tasks Phi(c), each
# scored by training PPO through it, then a final run of the best; the split, the ties
# and what 10 T buys: docs/design.md, "HTS-CR", and python -m runner.hts_cr_plan
name: hts_cr
title: HTS-CR                # display only: the row's name in tables and figures
sources: [0.0, 0.25, 0.5, 0.75]
max_length: 4
runs_per_evaluation: 5       # a score: the mean final target evaluation of this many runs
budget_multiplier: 10        # the search and the final run within 10 T (the paper's "10 times")
source_fraction: 0.0125      # s: a score's steps per source, a share of T
target_fraction: 0.045       # g: a score's steps on the target
final_phases: scored         # the final run's phases: a score's proportions scaled to T
                             # (scored), or s T a source and the rest the target (fixed)
score_scale: 1               # every score's phases and the search's budget times this
                             # (5: conf/method/hts_cr_scores_x5.yaml)
