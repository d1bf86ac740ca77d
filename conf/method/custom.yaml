# @package _global_
# The default: the progression, baseline and noise groups as given. Every other file in
# this group is one named method of the tables, and its name is the folder its runs get
# (outputs/<domain>/<method>/seed=<n>; a test composes each and checks), so a sweep lists
# methods on one axis:
#   python train.py -m method=friction_sampling,exponential,hts_cr,rcg,target
