# @package _global_
defaults:
  - override /progression: exponential
  - override /baseline: none
