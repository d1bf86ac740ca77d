# Per-worker intervals from min_interval to ratio * min_interval (ratio null: 10 with
# more than 4 workers, 3 otherwise). Target and initial performance come from the domain.
name: friction
formulation: sampling    # sampling | monotonic | speed
label: friction_${progression.formulation}
title: Friction-based (${progression.formulation})   # display only
min_interval: ${domain.friction.min_interval}
ratio: null
