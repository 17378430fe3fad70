format: hmd_model/1
kind: diffusion
scene: maze2d-giant
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.84023535251617432, 0.84019017219543457, -6.6585540771484375, -6.6688299179077148]
  scale: [1, 1, 4.6592356562614441, 6.6590293645858765, 6.6857337951660156, 6.6741824150085449]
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
        horizon: 852
        stride: 1
        include_actions: true
      conditions:
        - [0, 851]
trainer:
  steps: 4800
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
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-05.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-06.bag
    - /work/main/data/reproduce-maze2d-giant/pte-linear/round-07.bag
  steps: 4800
  seed: 0
  git_commit: 6a67b69
  train_seconds: 5410.5226221870007
  written: 2026-12-24T20:41:26Z
weights_dtype: fp16
parameters: 997574
