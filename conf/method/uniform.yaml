# @package _global_
defaults:
  - override /progression: uniform
  - override /baseline: none
