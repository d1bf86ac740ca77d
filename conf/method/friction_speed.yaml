# @package _global_
# Table 2: friction's speed formulation
defaults:
  - override /progression: friction
  - override /baseline: none
progression: {formulation: speed}
