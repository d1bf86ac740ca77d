# @package _global_
# PLR, one teacher fed by every worker's episodes (vec_env: dummy)
defaults:
  - override /progression: plr
  - override /baseline: none
progression:      # the buffer scaled to a run's episodes, all workers (scripts/plr_buffer.py)
  label: plr_shared
  shared: true
  buffer_size: ${domain.plr.shared.buffer_size}
  min_fill: ${domain.plr.shared.min_fill}
