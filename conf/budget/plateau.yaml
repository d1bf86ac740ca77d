# The plateau scale: the length at which Uniform's budget calibration plateaus (or its
# cap), for a table of its own beside Table 5 (analysis/layout.py, "ant_plateau"). Steps
# per domain in conf/domain/<name>.yaml (budgets.plateau), set from that domain's
# calibration (results/plans/calibrations.md); a domain that gives none has no plateau
# budget, and a run asking for one stops with a config error.
name: plateau
folder_suffix: _plateau        # its runs' folders: <method>_plateau
eval_every: null
evals: 20
