# Per-worker slopes spread over [s_min, s_max] (curriculum.parallel); one worker: s = 1.
name: exponential
label: exponential
t_end_fraction: 0.8
s_min: 0.2
s_max: 2.0
