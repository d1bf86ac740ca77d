# Per-worker slopes spread over [s_min, s_max] (curriculum.parallel); one worker: s = 1.
name: exponential
label: exponential
title: Exponential              # display only: the row's name in tables and figures
t_end_fraction: 0.8
s_min: 0.2
s_max: 2.0
