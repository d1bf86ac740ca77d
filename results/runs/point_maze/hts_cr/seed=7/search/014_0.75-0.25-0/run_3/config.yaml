domain:
  name: point_maze
  table:
    label: Point Maze
    unit: '%'
    order: 2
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
    quick: 2050000
    long: 5000000
  ppo: {}
  rcg:
    episode_length: 300
    walk_action_repeat: 2
  plr:
    worker:
      buffer_size: 85
      min_fill: 42
    shared:
      buffer_size: 683
      min_fill: 341
progression:
  name: schedule
  label: schedule
  complexities:
  - 0.75
  - 0.25
  - 0.0
  - 1.0
  starts:
  - 0
  - 25625
  - 51250
  - 76875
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
seed: 1318712413
workers: 8
vec_env: dummy
total_steps: 169125
eval_every: 169125
eval_episodes: 30
checkpoint_every: null
eval_from: 169125
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: hts_cr
out_dir: outputs/point_maze/hts_cr/seed=7
