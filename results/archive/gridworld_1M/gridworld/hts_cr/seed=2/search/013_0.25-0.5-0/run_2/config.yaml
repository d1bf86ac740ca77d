domain:
  name: gridworld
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
    steps: 1000000
    eval_every: 10000
  budgets:
    smoke: 2048
    quick: 1000000
    paper: 1000000
  ppo: {}
  rcg:
    episode_length: 50
    walk_action_repeat: 1
progression:
  name: schedule
  label: schedule
  complexities:
  - 0.25
  - 0.5
  - 0.0
  - 1.0
  starts:
  - 0
  - 12500
  - 25000
  - 37500
baseline:
  name: none
noise:
  kind: none
budget:
  name: quick
  eval_every: null
  evals: 20
algo:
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
  normalize_reward: true
seed: 1340026844
workers: 4
vec_env: dummy
total_steps: 82500
eval_every: 82500
eval_episodes: 50
checkpoint_every: null
progress_bar: false
torch_threads: 1
replace: false
method: hts_cr
out_dir: outputs/gridworld/hts_cr/seed=2
eval_from: 82500
