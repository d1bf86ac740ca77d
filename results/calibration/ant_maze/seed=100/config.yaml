domain:
  name: ant_maze
  table:
    label: Ant Maze
    unit: '%'
    order: 4
  bench:
    steps: 5000
    target: 2000
  env: {}
  mapping:
    start_distance:
      easy: 1.0
      hard: 6.0
  performance: return
  initial_performance: 0.0
  target_performance: 0.5
  eval:
    episodes: 30
    metric: success
    deterministic: false
    threshold: 0.8
  workers: 8
  friction:
    min_interval: 5
  calibration:
    steps: 4000000
    cap: 12000000
    eval_every: 200000
    episodes: 30
  budgets:
    smoke: 4096
    quick: 3850000
    long: 10000000
    plateau: null
  ppo: {}
  rcg:
    episode_length: 2000
    walk_action_repeat: 5
  plr:
    worker:
      buffer_size: 26
      min_fill: 13
    shared:
      buffer_size: 214
      min_fill: 107
progression:
  name: uniform
  label: uniform
  title: Uniform
baseline:
  name: none
noise:
  kind: none
budget:
  name: quick
  folder_suffix: ''
  eval_every: null
  evals: 20
ppo:
  learning_rate: 0.00025
  n_steps: 256
  batch_size: 256
  n_epochs: 4
  gamma: 0.99
  gae_lambda: 0.95
  clip_range: 0.2
  ent_coef: 0.01
  vf_coef: 0.5
  max_grad_norm: 0.5
  net_arch:
  - 64
  - 64
  activation: tanh
  features_extractor: null
  normalize_reward: true
schema: 2
seed: 100
workers: 8
vec_env: dummy
total_steps: 12000000
eval_every: 200000
eval_episodes: 30
checkpoint_every: null
eval_from: null
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: uniform
out_dir: outputs/ant_maze/uniform/seed=100
