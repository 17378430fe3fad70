format: hmd_model/1
kind: diffusion
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84112411737442017, 0.84183388948440552, -6.7228317260742188, -6.7357597351074219]
  scale: [1, 1, 3.1590239703655243, 4.6584511697292328, 6.7339181900024414, 6.7362575531005859]
network:
  unet:
    transition_dim: 4
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 3
  diffusion:
    n_steps: 256
    predict_epsilon: false
    clip_denoised: true
    action_dim: 0
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 1
      window:
        horizon: 40
        stride: 1
        include_actions: false
      conditions:
        - [0, 26]
        - [0, 32]
        - [0, 38]
        - [0, 5, 10, 15, 20, 25, 30, 35]
        - [0, 5, 10, 15, 20, 25, 30, 35]
        - [0, 5, 10, 15, 20, 25, 30, 35]
    - level: 2
      window:
        horizon: 40
        stride: 5
        include_actions: false
      conditions:
        - [0, 26]
        - [0, 32]
        - [0, 38]
        - [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39]
        - [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39]
        - [0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 33, 36, 39]
    - level: 3
      window:
        horizon: 40
        stride: 15
        include_actions: false
      conditions:
        - [0, 26]
        - [0, 32]
        - [0, 38]
trainer:
  steps: 85200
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
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-large/pte-linear/round-05.bag
  steps: 85200
  seed: 0
  git_commit: 01a6c72
  train_seconds: 4866.0368215710023
  written: 2026-12-24T02:22:38Z
weights_dtype: fp16
parameters: 1001764
