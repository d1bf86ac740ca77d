# Seconds: for tests.
name: smoke
eval_every: null
evals: 2
eval_episodes: 2
