# The full scale (the paper gives no budgets; these are ours, per domain).
name: paper
eval_every: null
evals: 50
