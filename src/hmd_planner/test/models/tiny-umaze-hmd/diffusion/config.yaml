format: hmd_model/1
kind: diffusion
scene: maze2d-umaze
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84203451871871948, 0.84145772457122803, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 1.1566168367862701, 1.1589964032173157, 5.2262554168701172, 5.2262554168701172]
network:
  unet:
    transition_dim: 4
    base_dim: 16
    dim_mults: [1, 2]
    kernel_size: 5
    num_levels: 3
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: true
    action_dim: 0
    action_weight: 1
  condition: start_goal
  levels:
    - level: 1
      window:
        horizon: 8
        stride: 1
        include_actions: false
      conditions:
        - [0, 6]
        - [0, 2, 4, 6]
    - level: 2
      window:
        horizon: 8
        stride: 2
        include_actions: false
      conditions:
        - [0, 6]
        - [0, 2, 4, 6]
    - level: 3
      window:
        horizon: 8
        stride: 4
        include_actions: false
      conditions:
        - [0, 6]
trainer:
  steps: 1500
  batch: 64
  learning_rate: 0.001
  ema_decay: 0.995
  ema_start: 200
  ema_every: 10
  grad_clip: 0
  log_every: 100
  checkpoint_every: 1500
  seed: 0
  threads: 1
provenance:
  datasets:
    - data/maze2d-umaze-standard.bag
  steps: 1500
  seed: 0
  git_commit: 01bfa95
  train_seconds: 23.711507820000001
  written: 2026-12-14T21:33:17Z
