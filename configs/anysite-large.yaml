# One policy for any site, up to 40 sensors: configs/anysite.yaml with set_policy.n_max: 40,
# for training on sites of 5-40 sensors with clusters of near-identical ones (layouts/generated-large,
# `layout generate --n-sensors 5-40 --lidar-share 0.25-0.4 --cluster-share 0.5`), so that the policy has
# to rank many similar sensors (the 3-8-sensor anysite policy leaves the extra ones unused at N = 10-40).
# A site with more than n_max sensors is refused in one line, by `train --sites` and by `compare`.
#   marinabench train --sites layouts/generated-large --config anysite-large --out results/any-site/set-large/policy
# Fields: marinabench/training/config.py (TrainConfig, SetPolicyConfig, SitesConfig).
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
# also test each validation against EIG-SS per zone (TOST, as the zero-shot table) and keep the checkpoint
# whose worst test is best in best_tost_model.zip (best_model.zip: lowest RMSE). Turned on at 1.2e7 steps of
# the committed run, results/any-site/set-large/policy (it is not part of the run's identity).
checkpoint_reference: eig
architecture: set
torch_threads: 1          # runs beside another training job on a 2-core machine (no oversubscription)
# gauss_info: each token's linear-Gaussian expected information gain (docs/tutorials/any-site.md), the
# feature that ranks near-identical sensors as EIG-SS does.
# 32-wide (as the first any-site run, results/any-site/set-sites): with the packed forward pass (present sensors only) a PPO
# update of 50,000 samples on sites of 5-40 sensors takes about 14 s on one thread against 35 s for the
# 64-wide network (60 s before packing), so 2e7 steps fit in about 2.5 h instead of 10-11 h.
set_policy: {n_max: 40, encoder_arch: [32, 32], head_arch: [32], value_arch: [32], pooling: mean,
             n_attention_layers: 0, share_encoder: false, gauss_info: true}
sites: {groups: 5, site_episodes: 20, train_routes: 40, val_routes: 10, route_seed: 0,
        eval_sites: 20, eval_routes_per_site: 5}
