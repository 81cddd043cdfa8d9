# One policy for any site: the paper's PPO settings with the sensor-set network over the
# site-invariant token observation, trained on many generated sites (`train --sites DIR`).
# Fields: marinabench/training/config.py (TrainConfig, SetPolicyConfig, SitesConfig).
# The committed set-sites policy (results/any-site/set-sites) was trained with a shorter variant,
# results/any-site/set-sites/train_config.yaml, to fit about half an hour on two cores: total_timesteps
# 7e6, set_policy networks 32 wide (encoder, head, value), sites validated on 10 sites x 4 routes,
# torch_threads 1.
total_timesteps: 20000000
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
set_policy: {n_max: 8, encoder_arch: [64, 64], head_arch: [64], value_arch: [64], pooling: mean,
             n_attention_layers: 0, share_encoder: false}
sites: {groups: 5, site_episodes: 20, train_routes: 40, val_routes: 10, route_seed: 0,
        eval_sites: 20, eval_routes_per_site: 5}
