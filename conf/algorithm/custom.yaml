# @package _global_
# The default: the progression and baseline groups as given. The other files in this
# group name one method of the paper's tables, so a sweep can list methods on one axis:
#   python train.py -m algorithm=friction,exponential,hts_cr,rcg,target
