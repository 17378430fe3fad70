format: hmd_model/1
kind: diffusion
scene: maze2d-xxlarge
obs_dim: 4
action_dim: 2
weights: weights.pt
normalizer:
  kind: limits
  offset: [-1, -1, 0.841133713722229, 0.8417510986328125, -6.5855979919433594, -6.6260814666748047]
  scale: [1, 1, 7.6588179469108582, 10.658485412597656, 6.6302299499511719, 6.6340327262878418]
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
        horizon: 1068
        stride: 1
        include_actions: true
      conditions:
        - [0, 1067]
trainer:
  steps: 3600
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
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-01.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-02.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-03.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-04.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-05.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-06.bag
    - /work/main/data/reproduce-maze2d-xxlarge/pte-linear/round-07.bag
  steps: 3600
  seed: 0
  git_commit: adca624
  train_seconds: 6381.5793808020017
  written: 2026-12-24T14:52:33Z
weights_dtype: fp16
parameters: 997574
