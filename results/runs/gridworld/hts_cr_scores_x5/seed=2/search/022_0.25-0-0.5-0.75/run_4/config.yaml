domain:
  name: gridworld
  table:
    label: GW Maze
    unit: '%'
    order: 1
  bench:
    steps: 50000
    target: 50000
  env: {}
  mapping:
    start_distance:
      easy: 1.0
      hard: 14.0
  performance: clipped_return
  initial_performance: 0.0
  target_performance: 151.0
  eval:
    episodes: 50
    metric: success
    deterministic: false
    threshold: 0.8
  workers: 4
  friction:
    min_interval: 20
  calibration:
    steps: 500000
    cap: 4000000
    eval_every: 10000
  budgets:
    smoke: 2048
    quick: 500000
    long: 1000000
  ppo: {}
  rcg:
    episode_length: 50
    walk_action_repeat: 1
  plr:
    worker:
      buffer_size: 468
      min_fill: 234
    shared:
      buffer_size: 1000
      min_fill: 500
progression:
  name: schedule
  label: schedule
  complexities:
  - 0.25
  - 0.0
  - 0.5
  - 0.75
  - 1.0
  starts:
  - 0
  - 31250
  - 62500
  - 93750
  - 125000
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
seed: 1861392446
workers: 4
vec_env: dummy
total_steps: 237500
eval_every: 237500
eval_episodes: 50
checkpoint_every: null
eval_from: 237500
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: hts_cr_scores_x5
out_dir: outputs/gridworld/hts_cr_scores_x5/seed=2
