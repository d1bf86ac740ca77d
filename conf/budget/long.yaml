# The long scale: ours, per domain (the paper gives no budgets).
name: long
folder_suffix: _long           # its runs' folders: <method>_long
eval_every: null
evals: 50
