# @package _global_
defaults:
  - override /progression: friction
  - override /baseline: none
