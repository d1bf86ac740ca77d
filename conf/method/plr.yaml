# @package _global_
defaults:
  - override /progression: plr
  - override /baseline: none
progression:      # the buffer scaled to the domain's episodes per worker (scripts/plr_buffer.py)
  buffer_size: ${domain.plr.buffer_size}
  min_fill: ${domain.plr.min_fill}
