# @package _global_
defaults:
  - override /progression: none
  - override /baseline: none
