# @package _global_
# Table 4: friction (sampling) with random noise on the mapping
defaults:
  - override /progression: friction
  - override /baseline: none
  - override /noise: random
