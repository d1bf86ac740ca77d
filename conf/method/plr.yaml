# @package _global_
defaults:
  - override /progression: plr
  - override /baseline: none
