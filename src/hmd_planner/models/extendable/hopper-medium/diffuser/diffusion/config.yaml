format: hmd_model/1
kind: diffusion
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.039991259225325142, 0.24904409873494526, 0.072401030889839985, 1.2560611666588146, -0.0037397522045350623, -0.49303661182523134, -0.14292685906186581, 0.20606103143227161, 2.2244564550351043, -0.10001841604024674, -0.0063192699729601818, -0.30288271052950155, -0.10596614707153661, -0.46309239914145606]
  scale: [0.40839667543583136, 0.57921070009390629, 0.72480708096471913, 0.13604018934609544, 0.063637931230751871, 0.24500662760223182, 0.19015861195490985, 0.55919841960889227, 0.77046440981634912, 1.3060462755350588, 0.96838253377965477, 2.038527507299996, 2.7489174648396952, 5.8294986971505818]
network:
  unet:
    transition_dim: 14
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    num_levels: 0
  diffusion:
    n_steps: 20
    predict_epsilon: false
    clip_denoised: false
    action_dim: 3
    action_weight: 10
  condition: start
  level_batches: single
  levels:
    - level: 0
      window:
        horizon: 8
        stride: 1
        include_actions: true
      conditions: []
trainer:
  steps: 71000
  batch: 32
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
    - /work/main/data/reproduce-hopper-medium/d0.bag
  steps: 71000
  seed: 0
  git_commit: 3047baa
  train_seconds: 4760.8050258650001
  written: 2026-12-17T22:52:12Z
weights_dtype: fp16
parameters: 999374
