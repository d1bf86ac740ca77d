# @package _global_
# Friction formulations (paper Table 2):
#   python train.py -m +experiment=table_formulations budget=quick && make tables
defaults:
  - override /progression: friction
hydra:
  sweeper:
    params:
      domain: gridworld,point_maze,directional_point_maze,ant_maze,predator_prey,hfo
      progression.formulation: speed,sampling,monotonic
      seed: range(0,5)
