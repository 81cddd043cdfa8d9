layouts: layouts/generated-large
routes: routes/generated-large
seed: 0
sim_version: 4
train:
  total_timesteps: 20000000
  n_envs: 50
  env_workers: 1
  learning_rate:
    initial: 0.001
    final: 5.0e-05
  ent_coef:
    initial: 0.02
    final: 0.002
  gamma: 0.995
  gae_lambda: 0.95
  clip_range: 0.2
  n_steps: 1000
  batch_size: 2500
  n_epochs: 10
  vf_coef: 0.5
  max_grad_norm: 0.5
  target_kl: 0.03
  net_arch:
    pi:
    - 128
    - 128
    vf:
    - 128
    - 128
  activation: tanh
  normalize_obs: false
  clip_obs: 10.0
  eval_every_steps: 500000
  eval_routes: 200
  eval_seed: 0
  torch_threads: 1
  collect_torch_threads: 1
  pipeline_update: false
  device: cpu
  architecture: set
  set_policy:
    n_max: 40
    encoder_arch:
    - 32
    - 32
    head_arch:
    - 32
    value_arch:
    - 32
    pooling: mean
    n_attention_layers: 0
    n_heads: 2
    share_encoder: false
    gauss_info: true
  checkpoint_reference: eig
