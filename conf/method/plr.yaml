# @package _global_
# PLR, one teacher per worker (method=plr_shared: one for all workers)
defaults:
  - override /progression: plr
  - override /baseline: none
progression:      # the buffer scaled to the domain's episodes per worker (scripts/plr_buffer.py)
  buffer_size: ${domain.plr.worker.buffer_size}
  min_fill: ${domain.plr.worker.min_fill}
