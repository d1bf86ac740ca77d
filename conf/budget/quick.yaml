# Minutes on a laptop; steps per domain in conf/domain/<name>.yaml (budgets.quick).
name: quick
eval_every: null
evals: 20
