format: hmd_model/1
kind: diffusion
scene: maze2d-large
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84112411737442017, 0.84183388948440552, -6.7228317260742188, -6.735748291015625]
  scale: [1, 1, 3.1590239703655243, 4.6584511697292328, 6.7339181900024414, 6.7362518310546875]
network:
  unet:
    transition_dim: 6
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 256
    predict_epsilon: false
    clip_denoised: true
    action_dim: 2
    action_weight: 1
  condition: start_goal
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 528
        stride: 1
        include_actions: true
      conditions:
        - [0, 527]
trainer:
  steps: 7800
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
  steps: 7800
  seed: 0
  git_commit: 12bfd9f
  train_seconds: 19091.427633003004
  written: 2026-12-18T02:06:03Z
weights_dtype: fp16
parameters: 997574
