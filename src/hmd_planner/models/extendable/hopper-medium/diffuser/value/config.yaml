format: hmd_model/1
kind: value
scene: hopper
obs_dim: 11
action_dim: 3
weights: weights.pt
normalizer:
  kind: gaussian
  offset: [0.039991259225325142, 0.24904409873494526, 0.072401030889839985, 1.2560611666588146, -0.0037397522045350623, -0.49303661182523134, -0.14292685906186581, 0.20606103143227161, 2.2244564550351043, -0.10001841604024674, -0.0063192699729601818, -0.30288271052950155, -0.10596614707153661, -0.46309239914145606]
  scale: [0.40839667543583136, 0.57921070009390629, 0.72480708096471913, 0.13604018934609544, 0.063637931230751871, 0.24500662760223182, 0.19015861195490985, 0.55919841960889227, 0.77046440981634912, 1.3060462755350588, 0.96838253377965477, 2.038527507299996, 2.7489174648396952, 5.8294986971505818]
network:
  value:
    transition_dim: 14
    horizon: 8
    base_dim: 32
    dim_mults: [1, 2, 4]
    kernel_size: 5
    stride: 1
    include_actions: true
  diffusion:
    n_steps: 20
  discount: 0.997
  termination_penalty: -100
  target_mean: 28.514262323186852
  target_std: 8.2624685362165025
trainer:
  steps: 59500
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
  steps: 59500
  seed: 0
  git_commit: 903a3de
  train_seconds: 1614.2363572150005
  written: 2026-12-17T23:19:11Z
weights_dtype: fp16
parameters: 584865
