domain:
  name: directional_point_maze
  table:
    label: Dir. P. M.
    unit: '%'
    order: 3
  bench:
    steps: 30000
    target: 20000
  env: {}
  mapping:
    start_distance:
      easy: 1.0
      hard: 16.0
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
    min_interval: 10
  calibration:
    steps: 3000000
    cap: 3000000
    eval_every: 50000
  budgets:
    smoke: 4096
    quick: 2700000
    long: 5000000
  ppo: {}
  rcg:
    episode_length: 300
    walk_action_repeat: 3
  plr:
    worker:
      buffer_size: 336
      min_fill: 168
    shared:
      buffer_size: 1000
      min_fill: 500
progression:
  name: exponential
  label: exponential
  title: Exponential
  t_end_fraction: 0.8
  s_min: 0.2
  s_max: 2.0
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
seed: 14
workers: 8
vec_env: dummy
total_steps: 2700000
eval_every: null
eval_episodes: 30
checkpoint_every: null
eval_from: null
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: exponential
out_dir: outputs/directional_point_maze/exponential/seed=14
