# Prioritized Level Replay (Jiang, Grefenstette, Rocktaschel, ICML 2021) over c: a buffer of
# scored levels replayed by rank and staleness (curriculum.plr.PLR; docs/design.md,
# "Teachers"). Each value is the library's default (a test keeps them equal).
name: plr
label: plr
title: PLR
shared: false         # one teacher per worker; true: one fed by every worker's episodes (vec_env: dummy)
buffer_size: 1000     # levels kept (the authors' continuous-parameter runs)
replay_prob: 0.5      # chance of a replay once min_fill levels are scored
min_fill: 500         # levels scored before any replay
temperature: 0.1      # beta of the rank weights (1 / rank)^(1 / beta)
staleness: 0.5        # rho: the staleness term's share of the replay distribution
score: positive_value_loss   # or l1_value_loss: the mean |advantage| over the episode
robust: false        # robust PLR: PPO updates on replayed levels only (new ones are only scored)
