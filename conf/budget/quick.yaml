# Minutes on a laptop; steps per domain in conf/domain/<name>.yaml (budgets.quick).
name: quick
folder_suffix: ""              # the tables' budget: its runs' folders carry no suffix
eval_every: null
evals: 20
