# @package _global_
defaults:
  - override /progression: none
  - override /baseline: hts_cr
