# @package _global_
defaults:
  - override /progression: alp_gmm
  - override /baseline: none
