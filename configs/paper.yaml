# PPO as in the paper's Table I (IG-RLSS). Fields: marinabench/training/config.py (TrainConfig).
# The committed paper seeds (results/paper/policy) are this preset with torch_threads 1
# (`--torch-threads 1`: two seeds trained at once on two cores, `make reproduce`).
total_timesteps: 20000000
n_envs: 50
learning_rate: {initial: 1.0e-3, final: 5.0e-5}   # linear
ent_coef: {initial: 2.0e-2, final: 2.0e-3}        # linear, via a callback
gamma: 0.995
gae_lambda: 0.95
clip_range: 0.2
n_steps: 1000
batch_size: 2500
n_epochs: 10              # paper silent: SB3 default
vf_coef: 0.5
max_grad_norm: 0.5
target_kl: 0.03
net_arch: {pi: [128, 128], vf: [128, 128]}
activation: tanh
normalize_obs: true
update_kernels: aten      # torch's default kernels, as the committed paper seeds (results/paper/policy) were trained.
                          # --update-kernels onednn: the update 1.3x faster on AVX-512 CPUs, other rounding (docs/performance.md)
eval_every_steps: 1000000
eval_routes: 200
eval_seed: 0
