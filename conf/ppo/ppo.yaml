# stable-baselines3 PPO. After Stable-Baselines 2 PPO2's defaults (docs/design.md, "PPO")
# with n_steps 256 / batch 256 (far faster learning on the point maze than 2048).
# A domain overrides any key in its own `ppo:` block, the same for every method.
learning_rate: 2.5e-4
n_steps: 256
batch_size: 256
n_epochs: 4
gamma: 0.99
gae_lambda: 0.95
clip_range: 0.2
ent_coef: 0.01
vf_coef: 0.5
max_grad_norm: 0.5
net_arch: [64, 64]            # separate policy and value networks of this shape
activation: tanh
features_extractor: null      # null: the observation flattened (SB3's default); or e.g.
                              # {name: small_cnn, features_dim: 128} (runner/networks.py)
normalize_reward: true        # VecNormalize on rewards only: the grid world's -2500 pit
                              # otherwise swamps the clipped gradient (measured: no learning)
