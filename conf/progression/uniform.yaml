# c ~ U(0, 1) afresh at every episode, each worker with its own seed: domain
# randomisation over the mapping (the reference of automatic-curriculum work; not in
# the paper). Also the neutral reference the quick budgets are calibrated on.
name: uniform
label: uniform
title: Uniform              # display only: the row's name in tables and figures
