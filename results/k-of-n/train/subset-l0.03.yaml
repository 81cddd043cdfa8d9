# The PPO subset policy: any set of sensors per step (MultiBinary(N), independent per-sensor
# Bernoulli), reward = information − λ·energy (marinabench/envs/subset.py). The paper's PPO settings
# (configs/paper.yaml) on a short budget for a 2-core machine: 6×10^5 steps, a rollout of 50 envs × 200 steps.
total_timesteps: 600000
n_envs: 50
learning_rate: {initial: 1.0e-3, final: 5.0e-5}
ent_coef: {initial: 2.0e-2, final: 2.0e-3}
gamma: 0.995
gae_lambda: 0.95
clip_range: 0.2
n_steps: 200
batch_size: 2500
n_epochs: 10
vf_coef: 0.5
max_grad_norm: 0.5
target_kl: 0.03
net_arch: {pi: [128, 128], vf: [128, 128]}
activation: tanh
normalize_obs: true
eval_every_steps: 200000
eval_routes: 100
eval_seed: 0
action: subset                    # 'sensor' (the paper's Discrete(N)) or 'subset'
energy_lambda_bits_per_j: 0.03    # λ: bits of information one joule of sensor energy must buy
power_budget_w: null              # per-step budget mask (W); null: none
