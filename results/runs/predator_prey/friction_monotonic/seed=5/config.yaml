domain:
  name: predator_prey
  table:
    label: Pred. Prey
    unit: steps
    order: 6
    range:
    - 9.41
    - 1000
  bench:
    steps: 50000
    target: 50000
  env: {}
  mapping:
    food_share:
      easy: 0.3
      hard: 0.02
    freeze:
      easy: 20
      hard: 3
  performance: length
  initial_performance: 7.8
  target_performance: 175.0
  eval:
    episodes: 30
    metric: survival
    deterministic: false
    threshold: 175
  workers: 8
  friction:
    min_interval: 10
  calibration:
    steps: 2000000
    cap: 2000000
    eval_every: 50000
  budgets:
    smoke: 4096
    quick: 2000000
    long: 5000000
  ppo:
    gamma: 0.95
    features_extractor:
      name: small_cnn
      features_dim: 128
  plr:
    worker:
      buffer_size: 192
      min_fill: 96
    shared:
      buffer_size: 1000
      min_fill: 500
progression:
  name: friction
  formulation: monotonic
  label: friction_monotonic
  title: Friction-based (monotonic)
  min_interval: 10
  ratio: null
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
seed: 5
workers: 8
vec_env: dummy
total_steps: 2000000
eval_every: null
eval_episodes: 30
checkpoint_every: null
eval_from: null
progress_bar: false
torch_threads: 1
torch_mkldnn: true
replace: false
method: friction_monotonic
out_dir: outputs/predator_prey/friction_monotonic/seed=5
