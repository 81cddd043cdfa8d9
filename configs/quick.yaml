# Same structure as paper.yaml, tiny budget: for `make demo` and the tests.
total_timesteps: 6000
n_envs: 8
learning_rate: {initial: 1.0e-3, final: 5.0e-5}
ent_coef: {initial: 2.0e-2, final: 2.0e-3}
gamma: 0.995
gae_lambda: 0.95
clip_range: 0.2
n_steps: 250
batch_size: 500
n_epochs: 4
vf_coef: 0.5
max_grad_norm: 0.5
target_kl: 0.03
net_arch: {pi: [128, 128], vf: [128, 128]}
activation: tanh
normalize_obs: true
eval_every_steps: 2000
eval_routes: 10
eval_seed: 0
