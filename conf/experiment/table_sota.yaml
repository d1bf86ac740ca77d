# @package _global_
# The comparison with the state of the art (paper Table 5), plus target only:
#   python train.py -m +experiment=table_sota budget=quick && make tables
# HFO joins the domain list when its issue lands. RCG on predator-prey is skipped (n/a).
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,predator_prey
      algorithm: friction,exponential,hts_cr,rcg,target
      seed: range(0,5)
