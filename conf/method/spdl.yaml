# @package _global_
defaults:
  - override /progression: spdl
  - override /baseline: none
