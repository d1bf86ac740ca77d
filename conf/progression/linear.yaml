name: linear
label: linear
t_end_fraction: 0.8      # t_end = this share of each worker's steps
