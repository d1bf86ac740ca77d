# SPDL, self-paced deep RL (Klink, Abdulsamad, Belousov, D'Eramo, Peters, Pajarinen,
# NeurIPS 2020 / JMLR 2021) over c with a Beta distribution, one teacher per worker with
# its own seed (curriculum.teachers.SPDL; docs/design.md, "Teachers"). Each value is the
# library's default (a test keeps them equal); the update, trust region and zeta are
# the authors' point-mass PPO settings (40 episodes, KL <= 0.05, zeta 1.45):
name: spdl
label: spdl
title: SPDL
shared: false         # one teacher per worker; true: one fed by every worker's episodes
                      # (vec_env: dummy). The choice: docs/design.md, "Teachers"
update_every: 40      # episodes between two updates of the distribution
kl_bound: 0.05        # the KL trust region between successive distributions
zeta: 1.45            # alpha = zeta x mean performance / KL(p || target) once active
perf_threshold: 0.5   # alpha stays 0 until the batch's mean normalised performance reaches this
init_a: 1.0           # the start: Beta(1, 10), mean 0.09, near c = 0
init_b: 10.0
target_a: 50.0        # the target: Beta(50, 1), mean 0.98, narrow near c = 1 (a point mass
target_b: 1.0         # would make the KL infinite)
min_std: null         # the distribution's standard deviation stays >= this (null: the
                      # target's own, 0.019), as the authors' point-mass settings bound it
                      # below by the target's (4e-3 on both context dimensions)
