domain:
  name: hfo
  table:
    label: 2v2 HFO
    unit: '%'
    order: 5
  bench:
    steps: 30000
    target: 20000
  env:
    backend: builtin
  mapping:
    ball_x:
      easy:
      - 0.6
      - 0.8
      hard:
      - 0.0
      - 0.2
    ball_y:
      easy:
      - -0.2
      - 0.2
      hard:
      - -0.8
      - 0.8
    offense_on_ball:
      easy: 1
      hard: 0
      at: 0.2
  performance: success
  initial_performance: 0.0
  target_performance: 0.5
  eval:
    episodes: 100
    metric: goal
    deterministic: false
    threshold: 0.5
  workers: 1
  friction:
    min_interval: 20
  calibration:
    steps: 1000000
    cap: 1000000
    eval_every: 20000
  budgets:
    smoke: 1024
    quick: 1000000
    long: 3000000
  ppo: {}
  plr:
    worker:
      buffer_size: 1000
      min_fill: 500
    shared:
      buffer_size: 1000
      min_fill: 500
progression:
  name: friction
  formulation: sampling
  label: friction_sampling
  title: Friction-based (sampling)
  min_interval: 20
  ratio: null
baseline:
  name: none
noise:
  kind: random
  'n': 8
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
seed: 12
workers: 1
vec_env: dummy
total_steps: 1000000
eval_every: null
eval_episodes: 100
checkpoint_every: null
eval_from: null
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: friction_sampling_noise-random
out_dir: outputs/hfo/friction_sampling_noise-random/seed=12
