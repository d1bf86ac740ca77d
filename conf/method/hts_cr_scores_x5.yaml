# @package _global_
# HTS-CR with the paper's "trained 10 times the amount" read per run of a score: every
# score's phases 5 times longer (s = 6.25%, g = 22.5% of T), the same curricula scored,
# at 5 times the search's compute (46 T in all); a sensitivity check, its own row
defaults:
  - override /progression: none
  - override /baseline: hts_cr
baseline:
  label: hts_cr_scores_x5
  title: HTS-CR (scores x5)
  score_scale: 5
