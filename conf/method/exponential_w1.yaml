# @package _global_
# Table 3: exponential with one worker (s = 1)
defaults:
  - override /progression: exponential
  - override /baseline: none
workers: 1
