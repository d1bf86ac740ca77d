name: linear
label: linear
title: Linear              # display only: the row's name in tables and figures
t_end_fraction: 0.8      # t_end = this share of each worker's steps
