# A short PPO run with day and night on: the paper's hyperparameters (paper.yaml), a
# 1e6-step budget instead of 2e7, and episodes starting at a uniform time over 24 h UTC on the
# default date (2026-03-20, the March equinox). The observation then has 58 entries (11 + 9N + the
# two time-of-day features), so this policy runs only in comparisons with --time-of-day on.
total_timesteps: 1000000
n_envs: 50
learning_rate: {initial: 1.0e-3, final: 5.0e-5}   # linear
ent_coef: {initial: 2.0e-2, final: 2.0e-3}        # linear, via a callback
gamma: 0.995
gae_lambda: 0.95
clip_range: 0.2
n_steps: 1000
batch_size: 2500
n_epochs: 10
vf_coef: 0.5
max_grad_norm: 0.5
target_kl: 0.03
net_arch: {pi: [128, 128], vf: [128, 128]}
activation: tanh
normalize_obs: true
eval_every_steps: 500000
eval_routes: 50
eval_seed: 0
daynight: {time_of_day: uniform}
