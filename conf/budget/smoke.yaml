# Seconds: for tests.
name: smoke
folder_suffix: ""              # the tests' budget: no suffix
eval_every: null
evals: 2
eval_episodes: 2
