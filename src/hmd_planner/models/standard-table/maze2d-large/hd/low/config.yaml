format: hmd_model/1
kind: diffusion
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84109026193618774, 0.840861976146698, -5.2262554168701172, -5.2262554168701172]
  scale: [1, 1, 3.1590768992900848, 4.6590539515018463, 5.2262554168701172, 5.2262554168701172]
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
        horizon: 20
        stride: 1
        include_actions: false
      conditions:
        - [0, 15]
trainer:
  steps: 51600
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
    - /work/main/data/reproduce-maze2d-large-standard/d0.bag
  steps: 51600
  seed: 0
  git_commit: 4378009
  train_seconds: 2660.0568850420018
  written: 2026-12-23T22:49:30Z
weights_dtype: fp16
parameters: 997124
