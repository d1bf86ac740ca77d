# @package _global_
# Noise on the mapping (paper Table 4), friction with unchanged parameters:
#   python train.py -m +experiment=table_noise budget=quick && make tables
defaults:
  - override /progression: friction
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,predator_prey,hfo
      noise: none,local,global,random
      seed: range(0,5)
