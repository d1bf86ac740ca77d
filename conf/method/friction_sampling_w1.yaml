# @package _global_
# Table 3: friction (sampling) with one worker (one interval: domain.friction.min_interval)
defaults:
  - override /progression: friction
  - override /baseline: none
workers: 1
