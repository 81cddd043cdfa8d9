# The set-sites run: configs/anysite.yaml sized to train in about 30-35 min on a 2-core x86_64 machine
# beside another training job: a 7e6-step budget (about 3.9k steps/s), a smaller set network (32-wide
# encoder, head and value head: a PPO minibatch of 2500 takes 105 ms instead of 196 ms on one thread),
# torch on one thread in the update too (two threads beside the other job: 1560 ms per minibatch against
# 212 ms), and validation on 10 of the 20 val sites, 4 routes each.
# Fields: marinabench/training/train.py (TrainConfig, SetPolicyConfig, SitesConfig).
total_timesteps: 7000000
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
activation: tanh
normalize_obs: false      # required for `set`: the token features are in [0, 1]; VecNormalize would break equivariance
eval_every_steps: 500000
eval_seed: 0
architecture: set
torch_threads: 1
set_policy: {n_max: 8, encoder_arch: [32, 32], head_arch: [32], value_arch: [32], pooling: mean,
             n_attention_layers: 0, share_encoder: false}
sites: {groups: 5, site_episodes: 20, train_routes: 40, val_routes: 10, route_seed: 0,
        eval_sites: 10, eval_routes_per_site: 4}
