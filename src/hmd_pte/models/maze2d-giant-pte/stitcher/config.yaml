format: hmd_model/1
kind: diffusion
scene: maze2d-giant
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84023535251617432, 0.84019017219543457, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 4.6592680811882019, 6.6596888303756714, 5.2262554168701172, 5.2262554168701172]
network:
  unet:
    transition_dim: 4
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 256
    predict_epsilon: false
    clip_denoised: true
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 80
        stride: 1
        include_actions: false
      conditions:
        - [0]
        - [0, 79]
        - [0, 76, 77, 78, 79]
        - [0, 72, 73, 74, 75, 76, 77, 78, 79]
        - [0, 64, 65, 66, 67, 68, 69, 70, 71, 72, 73, 74, 75, 76, 77, 78, 79]
trainer:
  steps: 60000
  batch: 64
  learning_rate: 0.00050000000000000001
  ema_decay: 0.995
  ema_start: 1000
  ema_every: 10
  grad_clip: 1
  log_every: 100
  checkpoint_every: 2000
  seed: 0
  threads: 1
  precision: fp32
provenance:
  datasets:
    - /work/main/data/reproduce-maze2d-giant/d0.bag
  steps: 60000
  seed: 0
  git_commit: 7d976e4
  restarted_from_weights_at: [20000]
  train_seconds: 8892.2265346090098
  written: 2026-12-24T14:22:11Z
weights_dtype: fp16
parameters: 997124
