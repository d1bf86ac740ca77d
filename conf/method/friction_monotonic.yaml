# @package _global_
# Table 2: friction's monotonic formulation
defaults:
  - override /progression: friction
  - override /baseline: none
progression: {formulation: monotonic}
